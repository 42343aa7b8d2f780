/**
 * The exact winding number of a compound path around a point, and the fill-rule inside test built on it
 * (docs/formulas.md F21). No sampling and no flattening: each cubic is cut where y′ vanishes into y-monotone pieces,
 * and each piece's crossing of the horizontal line through q is solved as a cubic root.
 * @module
 */
import type { SplineData } from '../core/spline-data.ts';
import { segmentCountOf } from '../core/spline-data.ts';
import { polynomialRoots, solveQuadratic } from '../math/poly-roots.ts';
import type { PathData } from './path-data.ts';

const critical = new Float64Array(2);
const roots = new Float64Array(6);
const cubic = new Float64Array(4);
// Piece ends of one segment: t and y at 0, up to two interior extrema of y, 1.
const endT = new Float64Array(4);
const endY = new Float64Array(4);

/**
 * Signed crossings of one cubic segment with the ray {(x, qy) : x > qx}: +1 per upward crossing (y increasing), −1
 * per downward one, under the half-open rule below.
 */
function segmentCrossings(data: SplineData, s: number, qx: number, qy: number): number {
  const c = data.coefficients;
  const j = s * 8; // 2-D: x coefficients at 8s, y at 8s + 4
  const x0 = c[j]!;
  const x1 = c[j + 1]!;
  const x2 = c[j + 2]!;
  const x3 = c[j + 3]!;
  const y0 = c[j + 4]!;
  const y1 = c[j + 5]!;
  const y2 = c[j + 6]!;
  const y3 = c[j + 7]!;
  const next = s + 1 < data.count ? s + 1 : 0;
  // The end values are the stored points themselves, so consecutive segments share them bit for bit.
  const yEnd = data.points[2 * next + 1]!;
  // Quick rejects: the curve lies in the hull of its Bézier control points.
  const by1 = y0 + y1 / 3;
  const by2 = by1 + (y1 + y2) / 3;
  const bx1 = x0 + x1 / 3;
  const bx2 = bx1 + (x1 + x2) / 3;
  const xEnd = data.points[2 * next]!;
  if (Math.max(y0, by1, by2, yEnd) < qy || Math.min(y0, by1, by2, yEnd) > qy) return 0;
  if (Math.max(x0, bx1, bx2, xEnd) < qx) return 0;
  let n = 0;
  endT[n] = 0;
  endY[n++] = y0;
  const found = solveQuadratic(critical, y1, 2 * y2, 3 * y3);
  for (let i = 0; i < found; i++) {
    const t = critical[i]!;
    if (t > 0 && t < 1 && t > endT[n - 1]!) {
      endT[n] = t;
      endY[n++] = y0 + t * (y1 + t * (y2 + t * y3));
    }
  }
  endT[n] = 1;
  endY[n++] = yEnd;
  let w = 0;
  for (let p = 0; p + 1 < n; p++) {
    const ya = endY[p]!;
    const yb = endY[p + 1]!;
    let dir: number;
    if (ya <= qy && qy < yb) dir = 1;
    else if (yb <= qy && qy < ya) dir = -1;
    else continue;
    const ta = endT[p]!;
    const tb = endT[p + 1]!;
    // The crossing: the root of y(t) − qy in [ta, tb] (unique: y is monotone there, and it changes sign).
    cubic[0] = y0 - qy;
    cubic[1] = y1;
    cubic[2] = y2;
    cubic[3] = y3;
    const count = polynomialRoots(roots, cubic, ta, tb);
    // Rounding may report none (a root within an ulp of an end) or a cluster: take the first, else the end whose y is
    // nearer qy.
    const t = count > 0 ? roots[0]! : Math.abs(ya - qy) <= Math.abs(yb - qy) ? ta : tb;
    const x = t === 1 ? xEnd : x0 + t * (x1 + t * (x2 + t * x3));
    if (x > qx) w += dir;
  }
  return w;
}

/** Signed crossing of the straight line from (xa, ya) to (xb, yb) with the ray, under the same half-open rule. */
function lineCrossing(xa: number, ya: number, xb: number, yb: number, qx: number, qy: number): number {
  let dir: number;
  if (ya <= qy && qy < yb) dir = 1;
  else if (yb <= qy && qy < ya) dir = -1;
  else return 0;
  // x at the crossing, interpolated from the nearer end's side: the sign of (x − qx) is what matters.
  const x = xa + ((qy - ya) / (yb - ya)) * (xb - xa);
  return x > qx ? dir : 0;
}

/**
 * The winding number of one subpath around (qx, qy); an open subpath counts as closed by the straight line from its
 * end back to its start (SVG's fill rule for open subpaths).
 */
export function subpathWinding(data: SplineData, qx: number, qy: number): number {
  const segments = segmentCountOf(data);
  let w = 0;
  for (let s = 0; s < segments; s++) w += segmentCrossings(data, s, qx, qy);
  if (!data.closed) {
    const p = data.points;
    const last = 2 * (data.count - 1);
    w += lineCrossing(p[last]!, p[last + 1]!, p[0]!, p[1]!, qx, qy);
  }
  return w;
}

/**
 * The winding number of the compound path around q = (qx, qy): the sum over subpaths of the signed crossings of the
 * ray from q towards +x (docs/formulas.md F21). Positive for a subpath that turns counter-clockwise around q in a
 * y-up frame (clockwise on a y-down screen, as SVG draws it); open subpaths are closed by a straight line.
 *
 * Method, exact and without sampling: every cubic segment is cut at the roots of y′(t) (a quadratic) into pieces on
 * which y is monotone; a piece from y_a to y_b counts +1 when y_a ≤ qy < y_b and −1 when y_b ≤ qy < y_a (the
 * half-open rule, so a crossing at a piece end is counted once, a horizontal piece or a tangential touch never), and
 * only if the curve's x at its crossing, the root of y(t) = qy in the piece (`polynomialRoots`), is > qx. Piece ends
 * at segment ends are the stored points, shared bit for bit by consecutive segments, so the count is consistent
 * along the whole closed loop.
 *
 * Robustness: exact for every q farther from the curve than the rounding of the curve's evaluation (a few ulps of the
 * coordinate scale). For q on the curve (or within those ulps) the answer is that of a point just beside it, on one
 * side or the other: an integer, never NaN, never an error. Cost O(segments), no allocation.
 * @example
 * ```ts
 * windingNumber(unitSquareCCW, 0.5, 0.5); // 1
 * windingNumber(unitSquareCCW, 2, 0.5);   // 0
 * ```
 */
export function windingNumber(path: PathData, qx: number, qy: number): number {
  let w = 0;
  for (const s of path.subpaths) w += subpathWinding(s, qx, qy);
  return w;
}

/**
 * Whether q = (qx, qy) is inside the path under its fill rule: winding ≠ 0 for `'nonzero'`, odd for `'evenodd'`
 * (SVG 2 §13.2). Exact, as {@link windingNumber}, with its behaviour for q on the curve.
 * @example
 * ```ts
 * containsPoint(squareWithHole, 0.5, 0.5); // false inside the hole with 'evenodd'
 * ```
 */
export function containsPoint(path: PathData, qx: number, qy: number): boolean {
  const w = windingNumber(path, qx, qy);
  return path.fillRule === 'evenodd' ? (w & 1) !== 0 : w !== 0;
}
