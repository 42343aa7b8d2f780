/**
 * `hermite/path`: compound paths and whole SVG documents, intersections, and the approximations with proven bounds
 * (offsets, stroke outlines, fitting, simplification). The same bindings as the root `hermite` exports under these
 * names, for applications that import by area; both entries tree-shake alike.
 * @module
 */
export { MAX_APPROXIMATION_SEGMENTS } from '../approximate/cubic-list.ts';
export { DEFAULT_CORNER_ANGLE, type FitPointsOptions, MAX_FIT_POINTS } from '../approximate/fit-points.ts';
export type { OffsetCusp } from '../approximate/offset.ts';
export { DEFAULT_MITER_LIMIT, STROKE_CAPS, STROKE_JOINS, type StrokeOptions } from '../approximate/stroke.ts';
export {
  fitPoints,
  type OffsetOptions,
  type OffsetReport,
  offset,
  offsetReport,
  simplify,
  strokeOutline,
} from '../approximations.ts';
export {
  type FillRule,
  HermitePath,
  type HermitePathOptions,
  type HermitePathSVGOptions,
  intersections,
  type PathNearestResult,
  parseSVG,
  type SVGDocument,
} from '../hermite-path.ts';
export { DEFAULT_INTERSECTION_ACCURACY, type IntersectionOptions } from '../measure/spline-intersections.ts';
export { FILL_RULES } from '../path/path-data.ts';
export { splitAtIntersections } from '../spline.ts';
