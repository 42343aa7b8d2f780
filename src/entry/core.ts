/**
 * `hermite/core`: basis matrices, segment functions, tangent rules, continuity, and the free functions over a spline
 * (interpolate, point, sample). The same bindings as the root `hermite` exports under these names, for applications
 * that import by area; both entries tree-shake alike.
 * @module
 */
export { MAX_FLATTEN_POINTS } from '../approximate/flatten.ts';
export { DEFAULT_ACCURACY, DEFAULT_TOLERANCE } from '../base/constants.ts';
export {
  B_SPLINE,
  type BasisMatrix,
  type BasisName,
  BEZIER,
  basisConversionMatrix,
  blend,
  CATMULL_ROM,
  cardinal,
  constraintMatrix,
  convertBasis,
  HERMITE,
  powerCoefficients,
  powerDerivative,
  powerPoint,
} from '../core/basis.ts';
export { CONTINUITIES, type Continuity, DEFAULT_CONTINUITY_TOLERANCE } from '../core/continuity.ts';
export type { PathSink, PolylineSink } from '../core/path-sink.ts';
export {
  bezierToHermite,
  type Geometry,
  hermitePowerCoefficients,
  hermiteToBezier,
  MAX_QUADRATICS,
  type QuadraticApproximation,
  reverseSegment,
  segmentDerivative,
  segmentPoint,
  segmentPointBlend,
  segmentPointMatrix,
  segmentQuadraticCount,
  segmentToQuadratics,
  splitSegment,
  subsegment,
} from '../core/segment.ts';
export type { Location } from '../core/spline-data.ts';
export { derivative, point, sample } from '../core/spline-functions.ts';
export type { SplineHandle } from '../core/spline-handle.ts';
export { HermiteSegment, type HermiteSegmentInit, type SegmentNearestResult } from '../hermite-segment.ts';
export { HermiteSpline, type HermiteSplineOptions, type TangentSide } from '../spline.ts';
export { akimaTangents } from '../tangents/akima.ts';
export { cardinalTangents } from '../tangents/cardinal.ts';
export { catmullRomTangents } from '../tangents/catmull-rom.ts';
export { finiteDifferenceTangents } from '../tangents/finite-difference.ts';
export { TANGENT_METHODS, TANGENT_RULES, type TangentMethod } from '../tangents/index.ts';
export { alphaKnots, type Ends, type InterpolateOptions } from '../tangents/interpolate.ts';
export { interpolate } from '../tangents/interpolate-spline.ts';
export { kochanekBartelsTangents } from '../tangents/kochanek-bartels.ts';
export { monotoneTangents } from '../tangents/monotone.ts';
export { naturalTangents } from '../tangents/natural.ts';
export type { ClampedEnds, PlainEnds, ResolvedEnds, TangentProblem, TangentRule, Tangents } from '../tangents/types.ts';
