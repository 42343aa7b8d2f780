/**
 * Hermite: cubic Hermite curves and splines in any dimension — basis matrices, segments, splines with automatic
 * tangents and continuity control. This file is the public API: everything a user may import is exported here.
 * @module hermite
 */

export {
  Clip,
  type ClipJSON,
  type ClipOptions,
  type ClipTrackJSON,
  type ClipTracks,
  parseTrackName,
  TARGET_PATHS,
  type TargetPath,
  type TrackTarget,
} from './animation/clip.ts';
export {
  type CSSLinearEasing,
  cssLinearStops,
  DEFAULT_EASING_TOLERANCE,
  type EasingStop,
  MAX_EASING_PIECES,
  MAX_EASING_STOPS,
  toCSSLinear,
} from './animation/css-easing.ts';
export { cubicBezierTrack, toCSSCubicBezier } from './animation/cubic-bezier.ts';
export {
  type ExportGLTFOptions,
  exportGLTF,
  GLTF_GENERATOR,
  type GLTFAsset,
  type GLTFDocument,
} from './animation/gltf-export.ts';
export { type ImportGLTFOptions, importGLTF } from './animation/gltf-import.ts';
export { KeyframeTrack } from './animation/keyframe-track.ts';
export { MAX_TRACK_KEYS, TRACK_JSON_FORMAT, TRACK_JSON_VERSION, type TrackJSON } from './animation/track-json.ts';
export {
  DEFAULT_WEIGHT,
  INTERPOLATIONS,
  type Interpolation,
  type KeyframeTrackOptions,
  type KeyVectors,
  MIN_KEY_SPACING,
  MIN_QUATERNION_NORM,
  QUATERNION_NORM_TOLERANCE,
  TANGENT_MODES,
  type TangentMode,
  TRACK_KINDS,
  type TrackKind,
  type TrackWrap,
  WRAP_MODES,
  type WrapMode,
} from './animation/track-options.ts';
export {
  toWebAnimationKeyframes,
  type WebAnimationKeyframe,
  type WebAnimationTiming,
  webAnimationTiming,
} from './animation/web-animations.ts';
export { solveWeightedTime } from './animation/weighted.ts';
export { MAX_APPROXIMATION_SEGMENTS } from './approximate/cubic-list.ts';
export { DEFAULT_CORNER_ANGLE, type FitPointsOptions, MAX_FIT_POINTS } from './approximate/fit-points.ts';
export { MAX_FLATTEN_POINTS } from './approximate/flatten.ts';
export type { OffsetCusp } from './approximate/offset.ts';
export { DEFAULT_MITER_LIMIT, STROKE_CAPS, STROKE_JOINS, type StrokeOptions } from './approximate/stroke.ts';
export {
  fitPoints,
  type OffsetOptions,
  type OffsetReport,
  offset,
  offsetReport,
  simplify,
  strokeOutline,
} from './approximations.ts';
export { DEFAULT_ACCURACY, DEFAULT_TOLERANCE, MAX_COORDINATE, MAX_POINTS, MAX_SAMPLES } from './base/constants.ts';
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
} from './core/basis.ts';
export { CONTINUITIES, type Continuity, DEFAULT_CONTINUITY_TOLERANCE } from './core/continuity.ts';
export type { PathSink, PolylineSink } from './core/path-sink.ts';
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
} from './core/segment.ts';
export type { Location } from './core/spline-data.ts';
// Free functions over any spline (a HermiteSpline or the light value of `interpolate`), for small bundles.
export { derivative, point, sample } from './core/spline-functions.ts';
export type { SplineHandle } from './core/spline-handle.ts';
export { JOIN_CONNECTIONS, type JoinConnection, type JoinOptions } from './core/spline-join.ts';
export {
  createDocument,
  documentToJSON,
  type HermiteDocument,
  type HermiteDocumentEntry,
  type HermiteDocumentEntryInit,
  parseDocument,
  splineFromJSON,
} from './hermite-document.ts';
export {
  type FillRule,
  HermitePath,
  type HermitePathOptions,
  type HermitePathSVGOptions,
  intersections,
  type PathNearestResult,
  parseSVG,
  type SVGDocument,
} from './hermite-path.ts';
export { HermiteSegment, type HermiteSegmentInit, type SegmentNearestResult } from './hermite-segment.ts';
export { MAX_GLB_BYTES, MAX_GLTF_BYTES } from './io/glb.ts';
export { MAX_GLTF_ACCESSOR_VALUES, type ResolveURI } from './io/gltf-read.ts';
export { JSON_VERSION, SPLINE_FORMAT, type SplineJSON, type SplineJSONOptions } from './io/json.ts';
export {
  DOCUMENT_FORMAT,
  type DocumentEntryInit,
  type DocumentOf,
  type DocumentOptions,
  type DocumentPathEntryInit,
  type HermiteDocumentEntryJSON,
  type HermiteDocumentJSON,
  type HermiteDocumentPathEntryJSON,
  type JSONExtensions,
  type JSONMeta,
  type JSONPrimitive,
  type JSONValue,
  type SplineInterpolation,
} from './io/json-document.ts';
export { PATH_FORMAT, type PathJSON } from './io/json-path.ts';
export {
  type HermiteJSONError,
  HermiteJSONRangeError,
  HermiteJSONSyntaxError,
  HermiteJSONTypeError,
  JSON_LIMITS,
  type JSONLimits,
} from './io/json-read.ts';
export { toSplineJSON, toSVGPath } from './io/spline-functions.ts';
export {
  MAX_SVG_DEPTH,
  MAX_SVG_DOCUMENT_LENGTH,
  MAX_SVG_ELEMENTS,
  type SVGDocumentOptions,
} from './io/svg-document.ts';
export {
  MAX_SVG_COORDINATE,
  MAX_SVG_PATH_LENGTH,
  MAX_SVG_SEGMENTS,
  type SVGParseOptions,
} from './io/svg-parse.ts';
export { formatSVGNumber, MAX_SVG_DIGITS, SVGPathBuilder, type SVGPathOptions } from './io/svg-write.ts';
export {
  fromLottie,
  LOTTIE_LIMITS,
  LOTTIE_SPATIAL_TOLERANCE,
  type LottieDocumentInput,
  type LottieImport,
  type LottieJSON,
  type LottieLayerInfo,
  type LottiePathInput,
  type LottieProperty,
  type LottieShape,
  type LottieSkipped,
  type LottieTrackInfo,
  type LottieTrackReport,
  lottieLayerTransform,
  type ToLottieOptions,
  toLottie,
} from './lottie.ts';
export type { Bounds, Extrema } from './measure/bounds.ts';
export type { Intersection, IntersectionKind } from './measure/intersect-results.ts';
export type { SplitPieces } from './measure/intersect-split.ts';
export type { NearestResult } from './measure/nearest.ts';
export {
  bounds,
  curvature,
  length,
  nearest,
  parameterAtLength,
  pointAtLength,
  sampleByLength,
} from './measure/spline-functions.ts';
export { DEFAULT_INTERSECTION_ACCURACY, type IntersectionOptions } from './measure/spline-intersections.ts';
export { FILL_RULES } from './path/path-data.ts';
export type { PathHandle } from './path/path-handle.ts';
export {
  fromSVGPath,
  HermiteSpline,
  type HermiteSplineOptions,
  splitAtIntersections,
  type TangentSide,
} from './spline.ts';
export { type ExtrudeOptions, extrude, type LatheOptions, lathe } from './sweep/extrude.ts';
export {
  type FrameClosure,
  type Frames,
  type RotationMinimizingFrameOptions,
  rotationMinimizingFrames,
} from './sweep/frames.ts';
export { FRENET_PARALLEL, frenetFrames } from './sweep/frenet.ts';
export { parseGLB, toGLB } from './sweep/glb-mesh.ts';
export { MAX_MESH_VERTICES, type Mesh } from './sweep/mesh.ts';
export { formatFloat32, MAX_OBJ_LENGTH, parseOBJ, toOBJ } from './sweep/obj.ts';
export { type CornerVectors, HermitePatch, type HermitePatchInit } from './sweep/patch.ts';
export { CORNER_SINE, DEFAULT_PROFILE_PIECES, MAX_SWEEP_SAMPLES } from './sweep/profile.ts';
export {
  HermiteSurface,
  type HermiteSurfaceOptions,
  type SurfaceDirectionOptions,
  type SurfaceTessellateOptions,
} from './sweep/surface.ts';
export { DEFAULT_RINGS_PER_SEGMENT, type SweepOptions, sweep } from './sweep/sweep.ts';
export type { PathTrack } from './sweep/track.ts';
export { RMF_MAX_TURN, RMF_STEPS_PER_SEGMENT } from './sweep/transport.ts';
export { akimaTangents } from './tangents/akima.ts';
export { cardinalTangents } from './tangents/cardinal.ts';
export { catmullRomTangents } from './tangents/catmull-rom.ts';
export { finiteDifferenceTangents } from './tangents/finite-difference.ts';
export { TANGENT_METHODS, TANGENT_RULES, type TangentMethod } from './tangents/index.ts';
export { alphaKnots, type EndSpec, type Ends, type InterpolateOptions } from './tangents/interpolate.ts';
export { interpolate } from './tangents/interpolate-spline.ts';
export { kochanekBartelsTangents } from './tangents/kochanek-bartels.ts';
export { monotoneTangents } from './tangents/monotone.ts';
export { naturalTangents } from './tangents/natural.ts';
export type {
  ClampedEnds,
  EndCondition,
  PerEnds,
  PhantomEnds,
  PlainEnds,
  ResolvedEnds,
  TangentProblem,
  TangentRule,
  Tangents,
} from './tangents/types.ts';
