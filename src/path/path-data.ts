/**
 * Compound paths as data: ordered 2-D subpaths (each the {@link SplineData} of an open or closed spline) and a fill
 * rule, with the pure functions over them that `HermitePath` delegates to: bounds, length, drawing, SVG path data and
 * the exact affine image.
 *
 * Fill semantics follow SVG 2 §9 (painting) and Canvas 2D: a closed subpath is filled as it is; an open subpath is
 * filled as if a straight line joined its end back to its start (that implicit line is not drawn and not measured).
 * @module
 */
import { describe, oneOf } from '../base/validate.ts';
import { checkSink, drawTo, type PathSink } from '../core/path-sink.ts';
import type { SplineData } from '../core/spline-data.ts';
import { splineLength } from '../measure/arc-length.ts';
import { type Bounds, bounds as splineBounds } from '../measure/bounds.ts';
import { svgMatrixData } from './affine.ts';

/** How a compound path is filled: SVG's `fill-rule` (SVG 2 §13.2, "Winding rules"). */
export type FillRule = 'nonzero' | 'evenodd';

/** The two fill rules, `'nonzero'` (the default, as in SVG) first. */
export const FILL_RULES: readonly FillRule[] = Object.freeze(['nonzero', 'evenodd']);

/** A compound path: ordered 2-D subpaths and a fill rule. Validated once; the arrays are never modified. */
export interface PathData {
  /** The subpaths in drawing order, each 2-D spline data. May be empty (a path that draws nothing). */
  readonly subpaths: readonly SplineData[];
  /** The fill rule for {@link containsPoint}. */
  readonly fillRule: FillRule;
}

/**
 * Builds path data from subpath data, checking that every subpath is 2-D and the fill rule is known.
 * @throws RangeError naming `subpaths[i]` and its dimension when it is not 2; RangeError naming `fillRule` and the
 *   value when it is neither `'nonzero'` nor `'evenodd'`.
 * @example
 * ```ts
 * createPathData([squareData, holeData], 'evenodd');
 * ```
 */
export function createPathData(subpaths: readonly SplineData[], fillRule: unknown = 'nonzero'): PathData {
  subpaths.forEach((s, i) => {
    if (s.dimension !== 2) {
      throw new RangeError(`subpaths[${i}] must be a 2-dimensional spline, got dimension ${describe(s.dimension)}`);
    }
  });
  return Object.freeze({
    subpaths: Object.freeze(subpaths.slice()),
    fillRule: oneOf(fillRule, 'fillRule', FILL_RULES),
  });
}

/**
 * The exact axis-aligned bounds of every subpath together, each subpath's as `bounds` in measure/ (the end points
 * and the roots of x′ and y′ inside each segment; a few ulps). An empty path gives the empty box
 * min = (+∞, +∞), max = (−∞, −∞), so that uniting it with any box is that box.
 * @example
 * ```ts
 * pathBounds(createPathData([unitSquare])); // { min: [0, 0], max: [1, 1] }
 * ```
 */
export function pathBounds(path: PathData): Bounds {
  const min = new Float64Array([Number.POSITIVE_INFINITY, Number.POSITIVE_INFINITY]);
  const max = new Float64Array([Number.NEGATIVE_INFINITY, Number.NEGATIVE_INFINITY]);
  const box: Bounds = { min: new Float64Array(2), max: new Float64Array(2) };
  for (const s of path.subpaths) {
    splineBounds(s, box);
    for (let k = 0; k < 2; k++) {
      if (box.min[k]! < min[k]!) min[k] = box.min[k]!;
      if (box.max[k]! > max[k]!) max[k] = box.max[k]!;
    }
  }
  return { min, max };
}

/**
 * The total arc length of the drawn subpaths (the implicit closing line of an open subpath is not drawn, so it is not
 * counted), length units. Each subpath's length is within `accuracy/subpaths` (absolute; default
 * `DEFAULT_ACCURACY` overall), so the sum is within `accuracy`. An empty path has length 0.
 * @throws RangeError for an accuracy that is not a positive finite number (as `HermiteSpline.length`).
 * @example
 * ```ts
 * pathLength(createPathData([unitSquare])); // 4
 * ```
 */
export function pathLength(path: PathData, accuracy?: number): number {
  const n = path.subpaths.length;
  let sum = 0;
  for (const s of path.subpaths) sum += accuracy === undefined ? splineLength(s) : splineLength(s, accuracy / n);
  return sum;
}

/**
 * Draws every subpath into `sink` in order, exactly: per subpath `moveTo`, one `bezierCurveTo` per segment and
 * `closePath` when it is closed (docs/formulas.md F2), so a canvas fills it with the path's rule when given
 * `ctx.fill(fillRule)`. An empty path draws nothing.
 * @throws TypeError naming the first missing method of `sink`.
 * @example
 * ```ts
 * drawPath(path, ctx); ctx.fill(path.fillRule);
 * ```
 */
export function drawPath(path: PathData, sink: PathSink): void {
  checkSink(sink, ['moveTo', 'bezierCurveTo', 'closePath']);
  for (const s of path.subpaths) drawTo(s, sink);
}

/**
 * The exact image of the path under the SVG matrix `[a, b, c, d, e, f]` (x′ = a·x + c·y + e, y′ = b·x + d·y + f):
 * every subpath through `svgMatrixData` (points by the whole map, tangents by its linear part; the same cubic
 * curves, no refit). The fill rule is kept. A reflection (ad − bc < 0) reverses the orientation of every subpath,
 * so winding numbers change sign; `contains` is unchanged under both rules.
 * @throws RangeError for a matrix that is not 6 finite numbers (naming `matrix[i]` and its value), or an overflow.
 * @example
 * ```ts
 * transformPath(path, [1, 0, 0, 1, -20, -30]); // translate(-20, -30)
 * ```
 */
export function transformPath(path: PathData, matrix: ArrayLike<number>): PathData {
  checkMatrix(matrix);
  return createPathData(
    path.subpaths.map((s) => svgMatrixData(s, matrix)),
    path.fillRule,
  );
}

/**
 * Throws unless `matrix` is an SVG matrix `[a, b, c, d, e, f]`: an array-like of 6 finite numbers.
 * @throws TypeError when `matrix` is not an array-like of 6 entries; RangeError naming `matrix[i]` and its value
 *   when an entry is not a finite number.
 * @example
 * ```ts
 * checkMatrix([1, 0, 0, 1, 0, 0]); // ok
 * ```
 */
export function checkMatrix(matrix: unknown): asserts matrix is ArrayLike<number> {
  if (matrix === null || typeof matrix !== 'object' || (matrix as ArrayLike<unknown>).length !== 6) {
    throw new TypeError(`matrix must be [a, b, c, d, e, f] (6 numbers), got ${describe(matrix)}`);
  }
  for (let i = 0; i < 6; i++) {
    const v = (matrix as ArrayLike<unknown>)[i];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new RangeError(`matrix[${i}] must be a finite number, got ${describe(v)}`);
    }
  }
}
