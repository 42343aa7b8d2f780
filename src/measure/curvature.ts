/**
 * Curvature and inflection points of a spline.
 *
 * Curvature is a property of the path, not of the parametrisation, so it is computed from the t-derivatives of the
 * segment (u = u_s + t·h with h > 0 rescales P′ by h and P″ by h², which cancels in κ):
 * P′ = c1 + 2c2·t + 3c3·t², P″ = 2c2 + 6c3·t, P‴ = 6c3.
 * @module
 */

import { arrayLike, finiteEntries, finiteNumber, outVector } from '../base/validate.ts';
import { type Location, locate, locateNear, type SplineData, segmentCountOf, segmentJet } from '../core/spline-data.ts';
import { solveQuadratic } from '../math/poly-roots.ts';
import { norm } from '../math/vector.ts';

/**
 * Relative threshold below which two vectors count as parallel at a point of zero speed (|a × b| ≤ 8ε·|a||b|, a few
 * roundings of the components): then the curve is locally straight and its curvature is 0, not ∞.
 */
const PARALLEL_TOLERANCE = 8 * Number.EPSILON;

/**
 * Rounding noise of the power coefficients, relative to Σ_j|c_j| of the coordinate: they are computed from the points
 * and tangents by a few additions (c2 = 3(P1 − P0) − 2R0 − R1), each erring by ε times its inputs, so 8ε covers them.
 * `inflections` treats terms of the inflection quadratic below their noise as zero.
 */
const COEFFICIENT_NOISE = 8 * Number.EPSILON;

/** P′, P″, P‴ with respect to t of the segment being evaluated, at 0, d and 2d (`segmentJet`). */
let jet = new Float64Array(9);
const where: Location = { segment: 0, t: 0 };

function ensure(d: number): void {
  if (jet.length < 3 * d) jet = new Float64Array(3 * d);
}

/**
 * The curvature where the speed is zero (a cusp, a pause, or a zero-length segment): the limit along the curve.
 * With P′ = 0, κ ≈ |P″ × P‴| / (2|P″|³·|τ|) as the local parameter offset τ → 0, so the limit is +∞ unless P″ and P‴
 * are parallel (or zero): then the curve is locally a straight line and κ = 0.
 */
function zeroSpeedCurvature(d: number): number {
  const a = norm(jet, d, d);
  const b = norm(jet, 2 * d, d);
  if (a === 0 || b === 0) return 0;
  // |a × b| by the sum of squared 2×2 minors (Lagrange's identity without its cancellation).
  let minors = 0;
  for (let i = 0; i < d; i++) {
    for (let j = i + 1; j < d; j++) {
      const m = (jet[d + i]! / a) * (jet[2 * d + j]! / b) - (jet[d + j]! / a) * (jet[2 * d + i]! / b);
      minors += m * m;
    }
  }
  return Math.sqrt(minors) <= PARALLEL_TOLERANCE ? 0 : Number.POSITIVE_INFINITY;
}

/** κ from P′ and P″ in `jet` (any dimension), as documented on `curvature`. */
function curvatureFromDerivatives(d: number): number {
  const speed = norm(jet, 0, d);
  if (speed === 0) return zeroSpeedCurvature(d);
  if (d === 2) {
    const cross = (jet[0]! / speed) * jet[3]! - (jet[1]! / speed) * jet[2]!;
    return cross / speed / speed;
  }
  // |P′ × P″|/|P′|³ = |P″⊥|/|P′|², with P″⊥ = P″ − (T·P″)T the part of P″ normal to the unit tangent T = P′/|P′|.
  let along = 0;
  for (let k = 0; k < d; k++) along += (jet[k]! / speed) * jet[d + k]!;
  let sum = 0;
  for (let k = 0; k < d; k++) {
    const normal = jet[d + k]! - along * (jet[k]! / speed);
    sum += normal * normal;
  }
  return Math.sqrt(sum) / speed / speed;
}

/**
 * The curvature of segment `segment` at local t (t ∈ [0, 1]; outside extrapolates the cubic). Same values and
 * conventions as `curvature`, without the knot search: for sampling curvature along a segment.
 * @example
 * // The parabola (t, t²) at t = ½: κ = 2/2^{3/2} = 1/√2.
 * const data = dataOf(new HermiteSpline({ points: [[0, 0], [1, 1]], tangents: [[1, 0], [1, 2]] }));
 * segmentCurvature(data, 0, 0.5); // 0.7071…
 */
export function segmentCurvature(data: SplineData, segment: number, t: number): number {
  ensure(data.dimension);
  segmentJet(data, segment, t, jet);
  return curvatureFromDerivatives(data.dimension);
}

/**
 * The curvature at spline parameter u, in 1/length units:
 * - in 2D, signed: κ = (x′y″ − y′x″)/(x′² + y′²)^{3/2}, positive where the curve turns counter-clockwise (to the left
 *   of its direction of travel) in a y-up frame, the standard convention (do Carmo, *Differential Geometry of Curves
 *   and Surfaces*, §1-5). In a y-down frame (SVG, canvas) positive κ turns clockwise on screen. Note that kurbo
 *   (docs/formulas.md F19) writes κ = (C″ × C′)/|C′|³, the opposite sign;
 * - in n ≥ 3 dimensions, the magnitude κ = |P′ × P″|/|P′|³ = √(|P′|²|P″|² − (P′·P″)²)/|P′|³ (Lagrange's identity),
 *   computed without cancellation as |P″ − (T·P″)T|/|P′|², T = P′/|P′|; always ≥ 0;
 * - in 1D, 0: a curve confined to a line does not bend. (For the curvature of the graph of a 1-D spline y(u), build the
 *   2-D spline (u, y(u)).)
 *
 * At an interior knot the segment that starts there is used, as `point` does (its curvature may jump at a knot that
 * is not C2). Outside [u_0, u_N] an open spline extrapolates its end segment and a closed one wraps.
 * Degenerate input: never NaN. Where the speed |P′| is exactly 0 (zero tangents, a zero-length segment, a cusp at a
 * knot) the result is the limit along the curve: 0 if the curve is locally straight there (P″ and P‴ parallel or
 * zero, e.g. a zero-length segment), +∞ otherwise (a true cusp; the one-sided limits are ±∞, so no sign is given).
 * Near a cusp where the speed is tiny but not 0, |κ| is correspondingly huge and may overflow to ±∞.
 * Accuracy: a few ε relative to |P″|/|P′|² (scaled norms, so no overflow or underflow at any coordinate scale).
 * @throws TypeError / RangeError naming `u` if it is not a finite number, or so far outside the domain that the
 *   extrapolated cubic overflows (|t|³ beyond the double range, e.g. u = 1e300).
 * @example
 * // The parabola (t, t²): κ(t) = 2/(1 + 4t²)^{3/2}, so κ(0) = 2.
 * curvature(dataOf(new HermiteSpline({ points: [[0, 0], [1, 1]], tangents: [[1, 0], [1, 2]] })), 0); // 2
 */
export function curvature(data: SplineData, u: number): number {
  locate(data, finiteNumber(u, 'u'), where);
  return checkedCurvature(segmentCurvature(data, where.segment, where.t), u, 'u');
}

/** NaN only comes from an overflowing extrapolation (far outside the domain): a RangeError naming the parameter. */
function checkedCurvature(k: number, u: number, name: string): number {
  if (!Number.isNaN(k)) return k;
  throw new RangeError(
    `${name} = ${u} is too far outside the domain: the extrapolated cubic overflows there, so its curvature is not computable`,
  );
}

/**
 * The curvature at each parameter of `us`, written to `out[j]`: for every j exactly `curvature(data, us[j])`, bit for
 * bit (the same segment and local t, then the same evaluation), with all its conventions: signed
 * κ = (x′y″ − y′x″)/(x′² + y′²)^{3/2} in 2D, the magnitude |P″⊥|/|P′|² in n ≥ 3 dimensions, 0 in 1D; at an interior
 * knot the segment that starts there; outside [u_0, u_N] an open spline extrapolates and a closed one wraps; at zero
 * speed 0 (locally straight) or +∞ (a cusp), never NaN. Units: 1/length.
 *
 * One pass: each search starts from the previous parameter's segment and steps forward ({@link locateNear}), so for
 * non-decreasing `us` the cost is O(count + segments) with no binary search per point; a parameter that goes back
 * falls back to binary search (O(log segments)). Nothing is allocated per point.
 * Accuracy: as `curvature`, a few ε relative to |P″|/|P′|².
 * @param us spline parameters, finite numbers, any order (sorted is fastest).
 * @param out Float64Array of length ≥ us.length; a new one when omitted.
 * @returns `out`.
 * @throws TypeError naming `us` (not an array) or `out` (not a Float64Array long enough); TypeError / RangeError
 *   naming `us[j]` and its value if it is not a finite number (checked before anything is written).
 * @example
 * // The parabola (t, t²): κ(t) = 2/(1 + 4t²)^{3/2}.
 * const data = dataOf(new HermiteSpline({ points: [[0, 0], [1, 1]], tangents: [[1, 0], [1, 2]] }));
 * curvatures(data, [0, 0.5, 1]); // Float64Array [2, 0.7071…, 0.1788…]
 */
export function curvatures(data: SplineData, us: ArrayLike<number>, out?: Float64Array): Float64Array {
  const list = arrayLike(us, 'us') as ArrayLike<number>;
  const n = list.length;
  finiteEntries(list, 'us');
  out = outVector(out, n);
  const d = data.dimension;
  ensure(d);
  const at: Location = { segment: 0, t: 0 };
  if (d === 2) planarCurvatures(data, list, out, at);
  else {
    for (let j = 0; j < n; j++) {
      locateNear(data, list[j]!, at.segment, at);
      segmentJet(data, at.segment, at.t, jet);
      out[j] = curvatureFromDerivatives(d);
    }
  }
  for (let j = 0; j < n; j++) if (Number.isNaN(out[j])) checkedCurvature(out[j]!, list[j]!, `us[${j}]`);
  return out;
}

/**
 * `curvatures` in 2D: `segmentJet` and `curvatureFromDerivatives` inlined, the same operations in the same order
 * (so the same doubles) without the scratch arrays; zero speed goes to the general path.
 */
function planarCurvatures(data: SplineData, us: ArrayLike<number>, out: Float64Array, at: Location): Float64Array {
  const c = data.coefficients;
  for (let j = 0; j < us.length; j++) {
    locateNear(data, us[j]!, at.segment, at);
    const t = at.t;
    const x = at.segment * 8;
    const y = x + 4;
    const x2 = c[x + 2]!;
    const x3 = c[x + 3]!;
    const y2 = c[y + 2]!;
    const y3 = c[y + 3]!;
    const fx = c[x + 1]! + t * (2 * x2 + t * 3 * x3);
    const fy = c[y + 1]! + t * (2 * y2 + t * 3 * y3);
    // norm(P′): scaled by the largest component.
    const m = Math.max(Math.max(0, Math.abs(fx)), Math.abs(fy));
    if (m === 0) {
      out[j] = segmentCurvature(data, at.segment, t);
      continue;
    }
    const a = fx / m;
    const b = fy / m;
    let sum = 0;
    sum += a * a;
    sum += b * b;
    const speed = m * Math.sqrt(sum);
    const sx = 2 * x2 + 6 * x3 * t;
    const sy = 2 * y2 + 6 * y3 * t;
    out[j] = ((fx / speed) * sy - (fy / speed) * sx) / speed / speed;
  }
  return out;
}

const quadraticRoots = new Float64Array(2);

/**
 * The inflection points of a 2-D spline: the parameters u where the signed curvature crosses zero, i.e. the sign
 * changes of x′y″ − y′x″ inside each segment, ascending.
 *
 * On a segment, (P′ × P″)/2 = (c1×c2) + 3(c1×c3)·t + 3(c2×c3)·t², a quadratic in t; in Bézier form
 * (a×b) + (a×c)t + (b×c)t² with a = B1 − B0, b = B2 − 2B1 + B0, c = B3 − 3B2 + 3B1 − B0 (docs/formulas.md F19, kurbo
 * `CubicBez::inflections`). Its simple roots in t ∈ [0, 1) are reported as u = u_s + t·h_s, a root at a shared
 * knot once (as t = 0 of the segment that starts there). The two ends u_0 and u_N of an open spline are never
 * reported: no sign change can be seen there (a natural spline has κ = 0 at both ends by construction).
 *
 * Excluded, by design: straight and zero-length segments (the quadratic is identically zero, up to its rounding
 * noise: a term below 8ε·Σ|c_j|·… of its coefficients counts as zero, so collinear points at 1e7 stay straight); a
 * double root (the curvature touches zero without changing sign, e.g. at a cusp); and sign changes that happen by a
 * jump at a knot that is not C2 (no zero is crossed there).
 * Accuracy: each root to a few ulps of t when well conditioned (citardauq quadratic). Cost O(segments).
 * @throws RangeError if the spline is not 2-dimensional.
 * @example
 * // An S-curve: from (0,0) heading right, to (1,1) heading right; it inflects at its middle.
 * inflections(dataOf(new HermiteSpline({ points: [[0, 0], [1, 1]], tangents: [[3, 0], [3, 0]] }))); // [0.5]
 */
export function inflections(data: SplineData): Float64Array {
  if (data.dimension !== 2) {
    throw new RangeError(`inflections needs a 2-dimensional spline, got dimension ${data.dimension}`);
  }
  const { coefficients: c, knots } = data;
  const segments = segmentCountOf(data);
  const found: number[] = [];
  for (let s = 0; s < segments; s++) {
    const x = s * 8;
    const y = x + 4;
    const x1 = c[x + 1]!;
    const x2 = c[x + 2]!;
    const x3 = c[x + 3]!;
    const y1 = c[y + 1]!;
    const y2 = c[y + 2]!;
    const y3 = c[y + 3]!;
    const dx = COEFFICIENT_NOISE * (Math.abs(c[x]!) + Math.abs(x1) + Math.abs(x2) + Math.abs(x3));
    const dy = COEFFICIENT_NOISE * (Math.abs(c[y]!) + Math.abs(y1) + Math.abs(y2) + Math.abs(y3));
    const q0 = cleanCross(x1, y1, x2, y2, dx, dy);
    const q1 = 3 * cleanCross(x1, y1, x3, y3, dx, dy);
    const q2 = 3 * cleanCross(x2, y2, x3, y3, dx, dy);
    if (q0 === 0 && q1 === 0 && q2 === 0) continue;
    let count: number;
    if (q2 === 0) {
      if (q1 === 0) continue;
      quadraticRoots[0] = -q0 / q1;
      count = 1;
    } else {
      count = solveQuadratic(quadraticRoots, q0, q1, q2);
      // One root of a genuine quadratic is a double root (no sign change): not an inflection.
      if (count === 1 && Number.isFinite(q1 / q2) && Number.isFinite(q0 / q2)) continue;
    }
    // t = 0 is the knot shared with the previous segment, except at the start of an open spline.
    const startsAtJoin = s > 0 || data.closed;
    const u0 = knots[s]!;
    const h = knots[s + 1]! - u0;
    for (let i = 0; i < count; i++) {
      const t = quadraticRoots[i]!;
      if (!((t > 0 || (t === 0 && startsAtJoin)) && t < 1)) continue;
      const u = u0 + t * h;
      if (found.length === 0 || u > found[found.length - 1]!) found.push(u);
    }
  }
  return Float64Array.from(found);
}

/**
 * a × b = a_x·b_y − a_y·b_x, or 0 when it is within its rounding noise: the products' rounding (2ε·(|a_x b_y| +
 * |a_y b_x|)) plus the coefficient noise d_x, d_y propagated through both factors.
 */
function cleanCross(ax: number, ay: number, bx: number, by: number, dx: number, dy: number): number {
  const value = ax * by - ay * bx;
  const noise =
    2 * Number.EPSILON * (Math.abs(ax * by) + Math.abs(ay * bx)) +
    (Math.abs(ax) + Math.abs(bx)) * dy +
    (Math.abs(ay) + Math.abs(by)) * dx;
  return Math.abs(value) <= noise ? 0 : value;
}
