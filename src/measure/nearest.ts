/**
 * The exact nearest point of a spline to a query point q, in any dimension (docs/design.md §7.4, docs/formulas.md F19).
 *
 * On segment s, D(t) = |P(t) − q|² is a sextic in t ∈ [0, 1]; its stationary points are the roots of the quintic
 * D′(t)/2 = (P(t) − q)·P′(t). The nearest point is at one of those roots or at an end t = 0, t = 1. The roots come
 * from `polynomialRoots` (isolation by derivative roots, then safeguarded Newton), so nothing is sampled; each is then
 * polished by Newton steps on the factored form (P − q)·P′, which is accurate where the expanded quintic is not (at
 * slow points of the curve).
 *
 * Culling: the segments are cut into equal dyadic pieces (so each piece's box is small compared to the curve, see
 * `splitDepths` in nearest-pieces.ts); each piece's box is the padded hull of its Bézier control points, a cheap
 * enclosure (see `BOX_PADDING` there). A bounding-volume hierarchy of those boxes (Morton order, about linear time,
 * `buildBoxTree`) is built once per spline data and memoized in a `WeakMap`. A query walks it branch-and-bound: the
 * nearer child first, and a box is skipped when its distance to q already exceeds the best distance found. Only the
 * pieces that survive are solved exactly.
 * @module
 */

import { nextIndex } from '../base/cyclic.ts';
import { arrayLike, checkOutVector, describe, finiteNumber } from '../base/validate.ts';
import { evaluateSegment, type SplineData, segmentCountOf } from '../core/spline-data.ts';
import { boxDistanceSq } from '../math/bbox.ts';
import { polynomialRoots } from '../math/poly-roots.ts';
import { compoundHierarchyOf, type Hierarchy, hierarchyOf } from './nearest-pieces.ts';

/** The nearest point of a spline to a query, with where it lies. */
export interface NearestResult {
  /** Spline parameter of the nearest point, in [u_0, u_N]. */
  u: number;
  /** The nearest point P(u), `dimension` coordinates. */
  point: Float64Array;
  /** |P(u) − q|, in the units of the points. */
  distance: number;
  /** The segment holding the nearest point (at a shared knot, the segment that starts there). */
  segment: number;
  /** Local parameter on that segment, t ∈ [0, 1]. */
  t: number;
}

/**
 * Newton steps that polish each root of the expanded quintic on the factored form (see `polish`). Each step squares
 * the relative error of an already accurate root, so two reach the rounding floor.
 */
const POLISH_STEPS = 2;

// Per-query scratch, grown to the dimension on demand: nothing is allocated per query.
let query = new Float64Array(3);
const quintic = new Float64Array(6);
const roots = new Float64Array(6);
let stackNode = new Int32Array(64);
let stackBound = new Float64Array(64);

// The best candidate of the running query.
let bestSq = Number.POSITIVE_INFINITY;
let bestU = Number.POSITIVE_INFINITY;
let bestSegment = 0;
let bestT = 0;
let bestCurve = 0;
// The curve whose pieces are being solved (its index in the list the hierarchy was built over).
let curveIndex = 0;

/** Offers P(t) of segment s as a candidate; t = 1 is mapped to the start of the next segment (docs/design.md §4). */
function offer(data: SplineData, s: number, t: number, q: Float64Array, segments: number): void {
  const { dimension: d, coefficients: c, knots } = data;
  let sum = 0;
  if (t === 1) {
    const next = nextIndex(s, data.count);
    for (let k = 0; k < d; k++) {
      const e = data.points[next * d + k]! - q[k]!;
      sum += e * e;
    }
  } else {
    for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
      const e = c[j]! - q[k]! + t * (c[j + 1]! + t * (c[j + 2]! + t * c[j + 3]!));
      sum += e * e;
    }
  }
  if (sum > bestSq) return;
  let seg = s;
  let local = t;
  if (t === 1 && (s + 1 < segments || data.closed)) {
    seg = nextIndex(s, segments);
    local = 0;
  }
  const u = local === 0 ? knots[seg]! : knots[seg]! + local * (knots[seg + 1]! - knots[seg]!);
  // Exact ties go to the smaller curve index, then the smaller u, so the answer does not depend on the traversal order.
  if (sum < bestSq || curveIndex < bestCurve || (curveIndex === bestCurve && u < bestU)) {
    bestSq = sum;
    bestU = u;
    bestSegment = seg;
    bestT = local;
    bestCurve = curveIndex;
  }
}

/** Solves piece [t0, t1] of segment s exactly: its ends and the roots of (P − q)·P′ inside. */
function solvePiece(data: SplineData, s: number, t0: number, t1: number, q: Float64Array, segments: number): void {
  const { dimension: d, coefficients: c } = data;
  // (P − q)·P′ with P − q = a0 + a1 t + a2 t² + a3 t³ (a0 = c0 − q) and P′ = c1 + 2c2 t + 3c3 t².
  let e0 = 0;
  let e1 = 0;
  let e2 = 0;
  let e3 = 0;
  let e4 = 0;
  let e5 = 0;
  for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
    const a0 = c[j]! - q[k]!;
    const a1 = c[j + 1]!;
    const a2 = c[j + 2]!;
    const a3 = c[j + 3]!;
    const b1 = 2 * a2;
    const b2 = 3 * a3;
    e0 += a0 * a1;
    e1 += a0 * b1 + a1 * a1;
    e2 += a0 * b2 + a1 * b1 + a2 * a1;
    e3 += a1 * b2 + a2 * b1 + a3 * a1;
    e4 += a2 * b2 + a3 * b1;
    e5 += a3 * b2;
  }
  quintic[0] = e0;
  quintic[1] = e1;
  quintic[2] = e2;
  quintic[3] = e3;
  quintic[4] = e4;
  quintic[5] = e5;
  offer(data, s, t0, q, segments);
  offer(data, s, t1, q, segments);
  const found = polynomialRoots(roots, quintic, t0, t1);
  for (let i = 0; i < found; i++) {
    const t = roots[i]!;
    offer(data, s, t, q, segments);
    const polished = polish(data, s, t, q);
    if (polished !== t) offer(data, s, polished, q, segments);
  }
}

/**
 * Newton steps on g(t) = (P(t) − q)·P′(t) in factored form, g′ = |P′|² + (P − q)·P″. The expanded quintic carries a
 * rounding of ε·Σ|e_j| ≈ ε·|P − q|_max·|P′|_max in every coefficient, which near a slow point (|P′| ≪ the segment's
 * scale S) moves the root by up to ε·S·|c1|/|P′|²; the factored form errs by only ε·S·|P′|, so after this polish the
 * distance is within a few ε·S of the minimum. Steps that leave [0, 1] or where g′ ≤ 0 (not a minimum) are refused.
 */
function polish(data: SplineData, s: number, t: number, q: Float64Array): number {
  const { dimension: d, coefficients: c } = data;
  for (let step = 0; step < POLISH_STEPS; step++) {
    let g = 0;
    let dg = 0;
    for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
      const c1 = c[j + 1]!;
      const c2 = c[j + 2]!;
      const c3 = c[j + 3]!;
      const p = c[j]! - q[k]! + t * (c1 + t * (c2 + t * c3));
      const v = c1 + t * (2 * c2 + t * 3 * c3);
      g += p * v;
      dg += v * v + p * (2 * c2 + 6 * c3 * t);
    }
    if (!(dg > 0)) return t;
    const next = t - g / dg;
    if (!(next >= 0 && next <= 1) || next === t) return t;
    t = next;
  }
  return t;
}

/** Validates q into the query scratch. @throws TypeError / RangeError naming `q`. */
function readQuery(q: unknown, d: number): Float64Array {
  const v = arrayLike(q, 'q');
  if (v.length !== d)
    throw new RangeError(`q must have ${d} coordinates, the dimension of the spline, got ${v.length}`);
  if (query.length < d) query = new Float64Array(d);
  for (let k = 0; k < d; k++) query[k] = finiteNumber(v[k], `q[${k}]`);
  return query;
}

/** Runs the branch-and-bound search over one spline; leaves the answer in best*. */
function search(data: SplineData, q: Float64Array): void {
  searchCurves([data], hierarchyOf(data), q);
}

/** Runs the branch-and-bound search over the curves of hierarchy `h`; leaves the answer in best* and bestCurve. */
function searchCurves(curves: readonly SplineData[], h: Hierarchy, q: Float64Array): void {
  const d = curves[0]!.dimension;
  const { pieceBox, pieceCurve, pieceSegment, pieceT0, pieceT1 } = h;
  const { nodeBox, nodeLeft, nodeRight, nodeStart, nodeEnd, depth } = h.tree;
  if (stackNode.length < depth + 2) {
    stackNode = new Int32Array(depth + 2);
    stackBound = new Float64Array(depth + 2);
  }
  bestSq = Number.POSITIVE_INFINITY;
  bestU = Number.POSITIVE_INFINITY;
  bestSegment = 0;
  bestT = 0;
  bestCurve = curves.length;
  let top = 0;
  stackNode[0] = 0;
  stackBound[0] = boxDistanceSq(nodeBox, 0, q, d);
  top = 1;
  while (top > 0) {
    top--;
    // Strictly greater: a box exactly at the best distance may still hold a tie with a smaller u.
    if (stackBound[top]! > bestSq) continue;
    const node = stackNode[top]!;
    const left = nodeLeft[node]!;
    if (left < 0) {
      for (let p = nodeStart[node]!; p < nodeEnd[node]!; p++) {
        if (boxDistanceSq(pieceBox, 2 * d * p, q, d) > bestSq) continue;
        curveIndex = pieceCurve[p]!;
        const data = curves[curveIndex]!;
        solvePiece(data, pieceSegment[p]!, pieceT0[p]!, pieceT1[p]!, q, segmentCountOf(data));
      }
      continue;
    }
    const right = nodeRight[node]!;
    const dl = boxDistanceSq(nodeBox, 2 * d * left, q, d);
    const dr = boxDistanceSq(nodeBox, 2 * d * right, q, d);
    // Push the farther child first, so the nearer one is explored first.
    const nearLeft = dl <= dr;
    const far = nearLeft ? right : left;
    const farBound = nearLeft ? dr : dl;
    if (farBound <= bestSq) {
      stackNode[top] = far;
      stackBound[top++] = farBound;
    }
    const nearBound = nearLeft ? dl : dr;
    if (nearBound <= bestSq) {
      stackNode[top] = nearLeft ? left : right;
      stackBound[top++] = nearBound;
    }
  }
}

function checkOut(out: NearestResult, d: number): Float64Array {
  if (out === null || typeof out !== 'object') throw new TypeError(`out must be an object, got ${describe(out)}`);
  return checkOutVector(out.point, d, 'out.point');
}

/**
 * The point of the spline nearest to q: the minimum of |P(u) − q| over the domain [u_0, u_N] (no extrapolation).
 *
 * Method: on every segment that the hierarchy cannot rule out, all roots t ∈ [0, 1] of the quintic
 * (P(t) − q)·P′(t) (formed from the power coefficients, docs/formulas.md F19) and the ends t = 0, 1 are compared
 * (kurbo `ParamCurveNearest`). Missing a double root of the quintic cannot change the answer: it is a flat spot of
 * D(t) = |P(t) − q|², not a strict minimum, and the ends and the critical points around it are compared too.
 * @see docs/design.md §7.4; kurbo `CubicBez::nearest` (quintic solver).
 *
 * @param q the query, `dimension` finite coordinates.
 * @param out a result to overwrite (its `point` must be a Float64Array of length ≥ dimension); allocated if omitted.
 * @returns `{ u, point, distance, segment, t }`: u ∈ [u_0, u_N], point = P(u), distance = |point − q| (length
 *   units), segment and local t ∈ [0, 1] with u = u_segment + t·h.
 *
 * Degenerate input: zero-length segments, zero tangents (cusps) and coincident points need no care (the quintic
 * vanishes or has a root at the cusp; the ends are always candidates), and nothing returns NaN. At a knot shared by
 * two segments the one that starts there is reported (t = 0), as `point` does; a closed spline's seam is reported as
 * u_0. When several points are exactly equally near, the smallest u wins.
 * Accuracy: exact up to rounding. The parameter of a simple minimum is found to full precision and polished on the
 * factored form, so the distance is within a few ε·S of the true minimum, S = max_k Σ_j |c_jk| the scale of the
 * segment's power coefficients (for q on the curve, measured ≤ 0.8ε·S; tested ≤ 1e-15·S). Tested to 1e-12 against
 * brute force on unit-scale data (including the 999-segment benchmark) and at scales 1e-7 … 1e7; no accuracy knob is
 * needed. Cost: the first call per spline builds the hierarchy, about linear in S segments (≈ 4 ms at 999 scattered
 * segments cut into ≈ 15,000 pieces); each query then costs O(log S) box tests plus a few quintic solves, and
 * allocates nothing when `out` is given.
 * @throws TypeError / RangeError naming `q` (or `q[k]`) for a wrong length or a non-finite coordinate, or `out.point`.
 * @example
 * // The parabola (t, t²): the nearest point to (0, 1) is at t = 1/√2.
 * const data = dataOf(new HermiteSpline({ points: [[0, 0], [1, 1]], tangents: [[1, 0], [1, 2]] }));
 * nearest(data, [0, 1]); // { u: 0.7071…, point: [0.7071…, 0.5], distance: 0.8660…, segment: 0, t: 0.7071… }
 */
export function nearest(data: SplineData, q: ArrayLike<number>, out?: NearestResult): NearestResult {
  const d = data.dimension;
  const point = out === undefined ? new Float64Array(d) : checkOut(out, d);
  search(data, readQuery(q, d));
  const result = out ?? { u: 0, point, distance: 0, segment: 0, t: 0 };
  result.u = bestU;
  result.distance = pointAndDistance(data, point);
  result.segment = bestSegment;
  result.t = bestT;
  return result;
}

/** The nearest point among several curves: {@link NearestResult} and the index of the curve that holds it. */
export interface CompoundNearestResult extends NearestResult {
  /** Index of the curve (the subpath) holding the nearest point, in the list searched. */
  curve: number;
}

/**
 * The point nearest to q over several curves of the same dimension at once (the subpaths of a compound path): the
 * minimum of |P_c(u) − q| over every curve c and u in its domain, with the method, accuracy and conventions of
 * {@link nearest}, but one bounding-box tree over all curves' pieces (`compoundHierarchyOf`, memoized per list), so a
 * query costs O(log pieces) box tests plus a few quintic solves whatever the number of curves. Exact ties go to the
 * smaller curve index, then the smaller u.
 * @param curves a non-empty, frozen (never modified) list of spline data, all of one dimension.
 * @throws RangeError when `curves` is empty; TypeError / RangeError naming `q` as {@link nearest}.
 * @example
 * nearestAmong(path.subpaths, [0.5, 2]); // { curve: 1, u, point, distance, segment, t }
 */
export function nearestAmong(curves: readonly SplineData[], q: ArrayLike<number>): CompoundNearestResult {
  if (curves.length === 0) throw new RangeError('nearest needs at least one subpath, got an empty path');
  const d = curves[0]!.dimension;
  searchCurves(curves, compoundHierarchyOf(curves), readQuery(q, d));
  const point = new Float64Array(d);
  const curve = bestCurve;
  const distance = pointAndDistance(curves[curve]!, point);
  return { curve, u: bestU, point, distance, segment: bestSegment, t: bestT };
}

/** Writes the best point into `point` and returns |point − q| (so `distance` and `nearest` agree to the bit). */
function pointAndDistance(data: SplineData, point: Float64Array): number {
  const d = data.dimension;
  evaluateSegment(data, bestSegment, bestT, 0, point);
  let sum = 0;
  for (let k = 0; k < d; k++) {
    const e = point[k]! - query[k]!;
    sum += e * e;
  }
  return Math.sqrt(sum);
}

/**
 * The index of the segment that holds the point nearest to q (at a shared knot, the segment starting there), as
 * `nearest` finds it, without evaluating the point. Segment i spans [u_i, u_{i+1}].
 * @throws TypeError / RangeError naming `q`, as `nearest`.
 * @example
 * nearestSegment(dataOf(HermiteSpline.interpolate([[0, 0], [1, 0], [2, 0]])), [1.7, 0.3]); // 1
 */
export function nearestSegment(data: SplineData, q: ArrayLike<number>): number {
  search(data, readQuery(q, data.dimension));
  return bestSegment;
}

let pointScratch = new Float64Array(3);

/**
 * The distance from q to the spline, min over u ∈ [u_0, u_N] of |P(u) − q|, in length units; 0 when q lies on the
 * curve (up to rounding, a few ε·scale). Equal to `nearest(data, q).distance`, with the same method, accuracy and
 * errors; allocates nothing.
 * @example
 * distance(dataOf(HermiteSpline.interpolate([[0, 0], [1, 0]])), [0.5, 2]); // 2
 */
export function distance(data: SplineData, q: ArrayLike<number>): number {
  const d = data.dimension;
  search(data, readQuery(q, d));
  if (pointScratch.length < d) pointScratch = new Float64Array(d);
  return pointAndDistance(data, pointScratch);
}
