/**
 * Arc length of a spline and its inverse, with an error model (docs/design.md §7.3).
 *
 * s(u) = ∫_{u_0}^{u} |dP/du| du. Per segment the integral is adaptive Gauss–Legendre quadrature with an a-priori
 * error bound per interval (`arc-length-quadrature.ts`); across the spline a cumulative table of segment lengths is
 * memoized per spline and accuracy (docs/design.md §7.2). Every function walks that table the same way
 * (`arc-length-walk.ts`: at a knot the segment that starts there, docs/design.md §4); the inverse is safeguarded Newton
 * within the segment's bracket (`arc-length-solve.ts`). Every function works on the flat {@link SplineData} with one
 * code path for any dimension.
 *
 * Error budget, for a requested `accuracy` a (absolute, length units): every table entry is within a/2 of the
 * true cumulative length, a partial segment integral within a/4, and the inverse stops when its residual is within
 * a/4, so `lengthAt` is within ¾a and `parameterAtLength` lands within a, in arc length, of the exact answer. Below
 * the rounding floor (≈ 10⁻¹⁴ of the length, `NOISE_FLOOR` in arc-length-quadrature.ts) a smaller accuracy cannot be
 * delivered and the functions return what rounding allows. `accuracy` is absolute: on geometry of size 10⁻⁷ pass
 * about 10⁻¹⁹ for 12 significant digits; on geometry of size 10⁷ the default 10⁻⁹ is below the floor and costs no
 * more than the floor does. The squared speed |P′|² is formed in doubles, so speeds must stay within about
 * 10⁻¹⁵⁰ … 10¹⁵⁰ (far beyond the 10⁻⁷ … 10⁷ of docs/design.md §5); below that it underflows and lengths come out as 0.
 * @see kurbo `ParamCurveArclen` (`arclen`, `inv_arclen`) and `CubicBez::arclen`; paper.js `Curve.getLength`.
 * @module
 */
import { DEFAULT_ACCURACY } from '../base/constants.ts';
import { checkOutVector, describe, finiteNumber } from '../base/validate.ts';
import { evaluateSegment, locate, type SplineData, segmentCountOf } from '../core/spline-data.ts';
import { integrateSpeed } from './arc-length-quadrature.ts';
import { speedSplits } from './arc-length-speed.ts';
import { LengthWalk, TABLE_SHARE } from './arc-length-walk.ts';

export { PARTIAL_SHARE, SOLVE_SHARE, TABLE_SHARE } from './arc-length-walk.ts';

/** Tables kept per spline; a sweep over many accuracies evicts the oldest. */
const MAX_TABLES_PER_SPLINE = 8;

/**
 * The cumulative arc length at the knots: `cumulative[i]` = s(u_i), i = 0 … segments, `cumulative[0] = 0`, and
 * every entry within `accuracy` of the exact value (length units). Shared by the memo: never modify it.
 */
export interface ArcLengthTable {
  /** The bound on |cumulative[i] − s(u_i)| the table was built for (length units). */
  readonly accuracy: number;
  /** segments + 1 non-decreasing values; the last is the spline's length. */
  readonly cumulative: Float64Array;
}

const tables = new WeakMap<SplineData, Map<number, ArcLengthTable>>();

/** Checks that `accuracy` is a finite number > 0. @throws TypeError / RangeError naming `accuracy` and the value. */
export function checkAccuracy(accuracy: unknown): number {
  const a = finiteNumber(accuracy, 'accuracy');
  if (!(a > 0)) throw new RangeError(`accuracy must be a finite number > 0, got ${describe(a)}`);
  return a;
}

function checkLocal(t: unknown, name: string): void {
  if (!(finiteNumber(t, name) >= 0 && (t as number) <= 1)) {
    throw new RangeError(`${name} must be in [0, 1], got ${describe(t)}`);
  }
}

function buildTable(data: SplineData, accuracy: number): ArcLengthTable {
  const splits = speedSplits(data);
  const segments = segmentCountOf(data);
  const cumulative = new Float64Array(segments + 1);
  const share = accuracy / segments;
  // Neumaier's compensated sum, so that thousands of segments add no visible rounding.
  let sum = 0;
  let compensation = 0;
  for (let s = 0; s < segments; s++) {
    const x = integrateSpeed(data, splits, s, 0, 1, share);
    const t = sum + x;
    compensation += Math.abs(sum) >= Math.abs(x) ? sum - t + x : x - t + sum;
    sum = t;
    cumulative[s + 1] = sum + compensation;
  }
  return { accuracy, cumulative };
}

/**
 * The cumulative arc-length table of a spline at the knots, memoized per spline and accuracy (the data is
 * immutable; at most 8 accuracies are kept per spline).
 *
 * cumulative[0] = 0, cumulative[i + 1] = cumulative[i] + ∫₀¹ |dP/dt| dt over segment i, each segment integrated by
 * adaptive Gauss–Legendre (GL-4/8/16/24 chosen by an a-priori bound, subdivision, split at sharp speed minima) with
 * an equal share accuracy/segments, summed with Neumaier's compensation.
 * @see kurbo `CubicBez::arclen` (adaptive GL); Trefethen, *ATAP*, Thm 19.3 (the bound); docs/design.md §7.2, §7.3.
 * @param accuracy bound on every entry's error, length units, finite and > 0; entries are as accurate as rounding
 *   allows (≈ 10⁻¹⁴ relative) when it is smaller than that.
 * @returns the shared table; zero-length segments give equal consecutive entries, never NaN.
 * Cost: O(segments) on first use (measured at 1e-12 on a Catmull–Rom spline through random points: about 1.1 µs per
 * segment in 2-D, where the exact ellipse applies, about 2.3 µs in 3-D; less for tamer curves), O(1) after.
 * @throws TypeError / RangeError naming `accuracy` and its value.
 * @example
 * ```ts
 * const { cumulative } = arcLengthTable(dataOf(spline), 1e-9);
 * cumulative[cumulative.length - 1]; // the length
 * ```
 */
export function arcLengthTable(data: SplineData, accuracy: number = DEFAULT_ACCURACY): ArcLengthTable {
  const a = checkAccuracy(accuracy);
  let perSpline = tables.get(data);
  if (perSpline === undefined) {
    perSpline = new Map();
    tables.set(data, perSpline);
  }
  let table = perSpline.get(a);
  if (table === undefined) {
    table = buildTable(data, a);
    if (perSpline.size >= MAX_TABLES_PER_SPLINE) perSpline.delete(perSpline.keys().next().value!);
    perSpline.set(a, table);
  }
  return table;
}

/**
 * The arc length of segment `segment` between local parameters t0 and t1: ∫_{t0}^{t1} |dP/dt| dt (negative when
 * t1 < t0). The same integral in u: ∫ |dP/du| du over [u_i + t0·h_i, u_i + t1·h_i].
 *
 * Adaptive Gauss–Legendre: on each interval the cheapest of GL-4, 8, 16, 24 whose a-priori error bound (Bernstein
 * ellipse: in 2-D the exact one through the nearest root of x′ + i·y′, otherwise from a zero-free disc of |P′|² about
 * the interval's centre) is within the interval's share of the accuracy; otherwise the interval and its share are
 * halved. The segment is first cut at its sharp speed minima, so cusps (zero speed, where |P′| has a kink) sit at
 * interval ends, where the bound is taken for the factored integrand.
 * Depth ≤ 48 and ≤ 4096 subdivisions, so it always finishes.
 * @see kurbo `CubicBez::arclen` (`arclen_rec`); Trefethen, *Approximation Theory and Approximation Practice*,
 *   Thm 19.3; Davis & Rabinowitz, *Methods of Numerical Integration*, §6.
 * @param segment integer in [0, segments − 1].
 * @param t0 local parameter in [0, 1] where the integral starts.
 * @param t1 local parameter in [0, 1] where it ends.
 * @param accuracy absolute error bound, length units (finite, > 0); met down to the rounding floor ≈ 10⁻¹⁴·length.
 * @returns length units; 0 for a zero-length segment (equal points, zero tangents) or t0 = t1, never NaN.
 * @throws RangeError naming the argument and the value.
 * @example
 * ```ts
 * // the Hermite form of (t, t²): length ½√5 + ¼·ln(2 + √5) ≈ 1.4789428575
 * segmentLength(dataOf(parabola), 0, 0, 1, 1e-12);
 * ```
 */
export function segmentLength(
  data: SplineData,
  segment: number,
  t0: number,
  t1: number,
  accuracy: number = DEFAULT_ACCURACY,
): number {
  const segments = segmentCountOf(data);
  if (typeof segment !== 'number' || !Number.isInteger(segment) || segment < 0 || segment >= segments) {
    throw new RangeError(`segment must be an integer in [0, ${segments - 1}], got ${describe(segment)}`);
  }
  checkLocal(t0, 't0');
  checkLocal(t1, 't1');
  return integrateSpeed(data, speedSplits(data), segment, t0, t1, checkAccuracy(accuracy));
}

/**
 * The length of the whole spline, s(u_N) = Σ segment lengths (the closing segment included when closed).
 * @param accuracy absolute error bound, length units (finite, > 0), down to the rounding floor ≈ 10⁻¹⁴·length.
 * @returns length units ≥ 0, never NaN; the last entry of the memoized table for `accuracy`, so it equals
 *   `lengthAt(data, u_N, accuracy)` and is the `L` that `parameterAtLength` and `sampleByLength` clamp to.
 * Cost: the first call per accuracy builds the table, O(segments); later calls are O(1).
 * @throws TypeError / RangeError naming `accuracy`.
 * @example
 * ```ts
 * splineLength(dataOf(new HermiteSpline({ points: [[0, 0], [3, 4]], tangents: [[3, 4], [3, 4]] }))); // 5
 * ```
 */
export function splineLength(data: SplineData, accuracy: number = DEFAULT_ACCURACY): number {
  const { cumulative } = arcLengthTable(data, TABLE_SHARE * checkAccuracy(accuracy));
  return cumulative[cumulative.length - 1]!;
}

/**
 * The arc length from u_0 to u: s(u) = ∫_{u_0}^{u} |dP/du| du, the table entry of u's segment plus one adaptive
 * partial-segment integral.
 *
 * u is clamped to the domain [u_0, u_N], for open and closed splines alike (a closed spline does not wrap here:
 * lengthAt(u_N) is the full length, not 0). Non-decreasing in u up to the accuracy, never above the table entry of
 * the segment's end, and exactly 0 at u_0, exactly `splineLength` at u_N and the table entry at every knot.
 * @param u spline parameter, any finite number.
 * @param accuracy absolute error bound, length units (finite, > 0); the result is within ¾·accuracy (table ½, partial
 *   integral ¼), down to the rounding floor ≈ 10⁻¹⁴·length.
 * @returns length units in [0, L]; never NaN.
 * @throws TypeError / RangeError naming `u` or `accuracy`.
 * @example
 * ```ts
 * lengthAt(dataOf(spline), spline.domain[1] / 2);
 * ```
 */
export function lengthAt(data: SplineData, u: number, accuracy: number = DEFAULT_ACCURACY): number {
  finiteNumber(u, 'u');
  const walk = beginLengthWalk(data, checkAccuracy(accuracy));
  const { knots } = data;
  let s: number;
  if (u <= knots[0]!) s = 0;
  else if (u >= knots[knots.length - 1]!) s = walk.total;
  else {
    const where = locate(data, u, scratch);
    s = walk.lengthTo(where.segment, where.t);
  }
  walk.release();
  return s;
}

const scratch = { segment: 0, t: 0 };

/** The one walk of the arc-length functions (they never nest). */
const walk = new LengthWalk();

/**
 * The module's {@link LengthWalk}, bound to `data`'s memoized table for `accuracy` (checked, > 0) and at the start;
 * `release()` it when done. The walk behind every arc-length function, here and in `arc-length-batch.ts`.
 */
export function beginLengthWalk(data: SplineData, accuracy: number): LengthWalk {
  return walk.begin(data, arcLengthTable(data, TABLE_SHARE * accuracy).cumulative, accuracy);
}

/**
 * The spline parameter u at arc length s from u_0: the inverse of {@link lengthAt}, s(u) = s.
 *
 * The segment comes from the memoized table by binary search (at a knot's table entry, the segment that starts
 * there, so the knot's u exactly); inside it, Newton's method on s(t) − s with the exact
 * derivative |dP/dt| (each step solves the cubic Taylor model of s, using d|P′|/dt and d²|P′|/dt²), safeguarded by
 * bisection whenever a step leaves the bracket or the speed vanishes (cusps), with the arc-length increments
 * integrated adaptively. Cost: O(log segments) plus 2–4 short integrals.
 * @see kurbo `ParamCurveArclen::inv_arclen` (ITP there; safeguarded Newton here), docs/design.md §7.3.
 * @param s arc length, length units, any finite number; clamped to [0, L] (u_0 below, u_N above).
 * @param accuracy absolute bound in arc length: |s(result) − s| ≤ accuracy (for clamped s), down to the rounding
 *   floor ≈ 10⁻¹⁴·L. In u the error is about accuracy/|dP/du|.
 * @returns u in [u_0, u_N]; on a zero-length stretch, some u in it. Never NaN. Non-decreasing in s by construction
 *   (the target is rounded down to a grid of accuracy/8 in its segment and solved to a residual an eighth of that,
 *   `LengthWalk.seek` in arc-length-walk.ts) for accuracy ≥ about 7·10⁻¹²·L; below that, up to the rounding floor.
 * @throws TypeError / RangeError naming `s` or `accuracy`.
 * @example
 * ```ts
 * const data = dataOf(spline);
 * parameterAtLength(data, 0.5 * splineLength(data)); // the u of the arc-length midpoint
 * ```
 */
export function parameterAtLength(data: SplineData, s: number, accuracy: number = DEFAULT_ACCURACY): number {
  finiteNumber(s, 's');
  const u = beginLengthWalk(data, checkAccuracy(accuracy)).seek(s).parameter();
  walk.release();
  return u;
}

/**
 * The point at arc length s from the start: P(u(s)) with u(s) from {@link parameterAtLength}, written to `out`.
 * @param s arc length, length units, clamped to [0, L].
 * @param out `dimension` coordinates are written at offset 0; returned.
 * @param accuracy absolute bound in arc length as for `parameterAtLength`; the point is then within accuracy of the
 *   exact point at s (|P(u′) − P(u)| ≤ |s(u′) − s(u)|).
 * @returns `out`. At s ≥ L the end point exactly (the first point of a closed spline); at s ≤ 0 the first point; at
 *   a knot's table entry that knot's point exactly.
 * @throws TypeError / RangeError naming `s`, `out` or `accuracy`.
 * @example
 * ```ts
 * pointAtLength(dataOf(spline), 1.5, new Float64Array(2));
 * ```
 */
export function pointAtLength(
  data: SplineData,
  s: number,
  out: Float64Array,
  accuracy: number = DEFAULT_ACCURACY,
): Float64Array {
  checkOutVector(out, data.dimension);
  finiteNumber(s, 's');
  beginLengthWalk(data, checkAccuracy(accuracy)).seek(s);
  evaluateSegment(data, walk.segment, walk.t, 0, out);
  walk.release();
  return out;
}

/**
 * `count` points evenly spaced in arc length, both ends included: point j is at s_j = j·L/(count − 1), written flat
 * into `out` (`count·dimension`: x0, y0, …, x1, y1, …), and its parameter u_j into `parameters` when given.
 *
 * Walks the segments in order with the memoized table, warm-starting each Newton solve from the previous sample
 * (bracket [t_prev, 1], increments integrated from t_prev, so the error does not accumulate beyond the segment's
 * share), so the cost is O(count + segments) with no allocation per point: typically one GL-4 rule per point
 * (measured: 4–7 million points per second on a 999-segment Catmull–Rom spline at the default accuracy). The
 * segment of s_j is chosen as `parameterAtLength` chooses it: an s_j equal to a knot's table entry gives that knot
 * (its u and point exactly).
 * @param count integer ≥ 2.
 * @param out Float64Array of length ≥ count·dimension.
 * @param accuracy absolute bound in arc length per point: |s(u_j) − s_j| ≤ accuracy, so every spacing is within
 *   2·accuracy of L/(count − 1) (down to the rounding floor ≈ 10⁻¹⁴·L).
 * @param parameters optional Float64Array of length ≥ count for the u_j (u_0 and u_N exactly at the ends).
 * @returns `out`. The first and last points are exactly P(u_0) and P(u_N). A zero-length spline gives count copies
 *   of its only point (u_j = u_0 except u_N last).
 * @throws TypeError / RangeError naming `count`, `out`, `parameters` or `accuracy`.
 * @example
 * ```ts
 * const out = sampleByLength(dataOf(spline), 101, new Float64Array(101 * 2)); // 100 equal arcs
 * ```
 */
export function sampleByLength(
  data: SplineData,
  count: number,
  out: Float64Array,
  accuracy: number = DEFAULT_ACCURACY,
  parameters?: Float64Array,
): Float64Array {
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 2) {
    throw new RangeError(`count must be an integer ≥ 2, got ${describe(count)}`);
  }
  const d = data.dimension;
  checkOutVector(out, count * d);
  if (parameters !== undefined) checkOutVector(parameters, count, 'parameters');
  beginLengthWalk(data, checkAccuracy(accuracy));
  const total = walk.total;
  for (let j = 0; j < count; j++) {
    if (j === count - 1) walk.seekEnd();
    else walk.seek((total * j) / (count - 1));
    evaluateSegment(data, walk.segment, walk.t, 0, out, j * d);
    if (parameters !== undefined) parameters[j] = walk.parameter();
  }
  walk.release();
  return out;
}
