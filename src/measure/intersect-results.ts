/**
 * From clipping solutions to intersection results (docs/formulas.md F22): clusters of solution boxes become one
 * intersection each, polished by Newton's method on the squared distance and classified as a crossing or a touch.
 * @module
 */

import { evaluate, type SplineData } from '../core/spline-data.ts';

/** What kind of meeting an intersection is. */
export type IntersectionKind = 'crossing' | 'touching' | 'overlap-start' | 'overlap-end';

/** One intersection of two curves (or of a curve with itself). */
export interface Intersection {
  /** Spline parameter on the first curve. */
  ua: number;
  /** Spline parameter on the second curve (on the same curve, for a self-intersection: then ua ≤ ub). */
  ub: number;
  /** The meeting point, a(ua) (`dimension` coordinates). */
  point: Float64Array;
  /** `'crossing'`, `'touching'`, or one end of an overlapping stretch. */
  kind: IntersectionKind;
  /** Subpath index on the first path (for `HermitePath` arguments only). */
  ia?: number;
  /** Subpath index on the second path (for `HermitePath` arguments only). */
  ib?: number;
}

/**
 * Newton steps of the polish at most: a crossing converges quadratically from inside a box below accuracy (a few
 * steps reach the floor and stop); at a touch the squared distance is quartic along the tangent, so Newton converges
 * linearly there (by 2/3 a step), and these steps move the point ~1e-7 of the way closer.
 */
const POLISH_STEPS = 40;

/** Spline parameter of local t on segment s. t = 1 is the next knot exactly. */
export function splineParameter(data: SplineData, s: number, t: number): number {
  const k = data.knots;
  if (t === 1) return k[s + 1]!;
  return k[s]! + t * (k[s + 1]! - k[s]!);
}

/** P, dP/dt and d²P/dt² of segment s at local t into jet[0 … 3d). */
function jetAt(data: SplineData, s: number, t: number, jet: Float64Array, o: number): void {
  const d = data.dimension;
  const c = data.coefficients;
  for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
    const c0 = c[j]!;
    const c1 = c[j + 1]!;
    const c2 = c[j + 2]!;
    const c3 = c[j + 3]!;
    jet[o + k] = c0 + t * (c1 + t * (c2 + t * c3));
    jet[o + d + k] = c1 + t * (2 * c2 + t * 3 * c3);
    jet[o + 2 * d + k] = 2 * c2 + 6 * c3 * t;
  }
}

let ja = new Float64Array(9);
let jb = new Float64Array(9);

/** |a(s, ta) − b(sb, tb)|². */
function gapSq(a: SplineData, sa: number, ta: number, b: SplineData, sb: number, tb: number): number {
  const d = a.dimension;
  jetAt(a, sa, ta, ja, 0);
  jetAt(b, sb, tb, jb, 0);
  let sum = 0;
  for (let k = 0; k < d; k++) sum += (ja[k]! - jb[k]!) ** 2;
  return sum;
}

/**
 * Newton's method on f(ta, tb) = |a(ta) − b(tb)|²/2 within the segments sa, sb (t clamped to [0, 1]), from the
 * solution box's centre: gradient (F·a′, −F·b′), Hessian [[a′·a′ + F·a″, −a′·b′], [−a′·b′, b′·b′ − F·b″]], F = a − b.
 * At a crossing F = 0 and this is Newton on a(ta) = b(tb) (Gauss–Newton in 3-D and more); at a touch the F·a″ terms
 * keep the Hessian regular (the relative curvature), where a(ta) = b(tb) alone is singular. The result is kept only
 * if it lies within the cluster's parameter boxes (widened by their width) and does not increase the gap.
 * Writes [ta, tb] to `out`.
 */
export function polishPair(
  a: SplineData,
  sa: number,
  ta: number,
  b: SplineData,
  sb: number,
  tb: number,
  box: ArrayLike<number>,
  out: Float64Array,
): void {
  const d = a.dimension;
  if (ja.length < 3 * d) {
    ja = new Float64Array(3 * d);
    jb = new Float64Array(3 * d);
  }
  const start = gapSq(a, sa, ta, b, sb, tb);
  const [alo, ahi, blo, bhi] = [box[0]!, box[1]!, box[2]!, box[3]!];
  let x = ta;
  let y = tb;
  for (let step = 0; step < POLISH_STEPS; step++) {
    jetAt(a, sa, x, ja, 0);
    jetAt(b, sb, y, jb, 0);
    let ga = 0;
    let gb = 0;
    let haa = 0;
    let hab = 0;
    let hbb = 0;
    for (let k = 0; k < d; k++) {
      const f = ja[k]! - jb[k]!;
      const da = ja[d + k]!;
      const db = jb[d + k]!;
      ga += f * da;
      gb -= f * db;
      haa += da * da + f * ja[2 * d + k]!;
      hab -= da * db;
      hbb += db * db - f * jb[2 * d + k]!;
    }
    const det = haa * hbb - hab * hab;
    if (!(det > 0) || !(haa > 0)) break;
    const dx = (hbb * ga - hab * gb) / det;
    const dy = (haa * gb - hab * ga) / det;
    const nx = Math.min(1, Math.max(0, x - dx));
    const ny = Math.min(1, Math.max(0, y - dy));
    const done = Math.abs(nx - x) <= Number.EPSILON && Math.abs(ny - y) <= Number.EPSILON;
    x = nx;
    y = ny;
    if (done) break;
  }
  // Prefer an end of a segment inside the cluster's box where it is as close: shared end points come out exact.
  let best = gapSq(a, sa, x, b, sb, y);
  for (const ex of alo === 0 ? [x, 0] : ahi === 1 ? [x, 1] : [x]) {
    for (const ey of blo === 0 ? [y, 0] : bhi === 1 ? [y, 1] : [y]) {
      const g = gapSq(a, sa, ex, b, sb, ey);
      if (g <= best && (ex !== x || ey !== y)) {
        best = g;
        x = ex;
        y = ey;
      }
    }
  }
  const wa = ahi - alo;
  const wb = bhi - blo;
  const inside = x >= alo - wa && x <= ahi + wa && y >= blo - wb && y <= bhi + wb;
  if (inside && gapSq(a, sa, x, b, sb, y) <= start) {
    out[0] = x;
    out[1] = y;
  } else {
    out[0] = ta;
    out[1] = tb;
  }
}

let pa = new Float64Array(3);
let va = new Float64Array(3);
let aa = new Float64Array(3);
let pb = new Float64Array(3);
let vb = new Float64Array(3);
let n = new Float64Array(3);

/** The domain end of data as a spline parameter range. */
function domain(data: SplineData): [number, number] {
  return [data.knots[0]!, data.knots[data.knots.length - 1]!];
}

/**
 * The signed offset of b(u) from curve a along the unit vector n (in the scratch), measured from the foot point of
 * b(u) on a near ua (three Newton steps of the projection, clamped to a's domain); NaN when u leaves b's open domain
 * or the foot reaches an end of an open a (there the side is undefined).
 */
function side(a: SplineData, ua: number, b: SplineData, u: number): number {
  const d = a.dimension;
  const [b0, b1] = domain(b);
  if (!b.closed && (u < b0 || u > b1)) return Number.NaN;
  evaluate(b, u, 0, pb);
  const [a0, a1] = domain(a);
  let x = ua;
  for (let step = 0; step < 3; step++) {
    evaluate(a, x, 0, pa);
    evaluate(a, x, 1, va);
    evaluate(a, x, 2, aa);
    let g = 0;
    let h = 0;
    for (let k = 0; k < d; k++) {
      const f = pa[k]! - pb[k]!;
      g += f * va[k]!;
      h += va[k]! * va[k]! + f * aa[k]!;
    }
    if (!(h > 0)) break;
    x -= g / h;
    if (!a.closed) x = Math.min(a1, Math.max(a0, x));
  }
  if (!a.closed && (x <= a0 || x >= a1)) return Number.NaN;
  evaluate(a, x, 0, pa);
  let sum = 0;
  for (let k = 0; k < d; k++) sum += n[k]! * (pb[k]! - pa[k]!);
  return sum;
}

/**
 * Crossing or touch at (ua, ub): b crosses a when b(ub − δ) and b(ub + δ) lie on opposite sides of a, measured along
 * the unit n = the component of b′(ub) orthogonal to a′(ua) (in 2-D ± a's normal), δ = `reach` (beyond the cluster, so
 * that both points have left the stretch where the curves are within the pads of each other); the same sign is a touch.
 * Where a side is undefined (an end of an open curve: shared end points, an end on the other curve) it is a touch, and
 * in 3-D and more also where the tangents are parallel.
 */
export function classify(
  a: SplineData,
  ua: number,
  b: SplineData,
  ub: number,
  reachA: number,
  reachB: number,
): 'crossing' | 'touching' {
  const d = a.dimension;
  if (pa.length < d) {
    pa = new Float64Array(d);
    va = new Float64Array(d);
    aa = new Float64Array(d);
    pb = new Float64Array(d);
    vb = new Float64Array(d);
    n = new Float64Array(d);
  }
  evaluate(a, ua, 1, va);
  evaluate(b, ub, 1, vb);
  let aa2 = 0;
  let ab = 0;
  let bb = 0;
  for (let k = 0; k < d; k++) {
    aa2 += va[k]! * va[k]!;
    ab += va[k]! * vb[k]!;
    bb += vb[k]! * vb[k]!;
  }
  if (!(aa2 > 0) || !(bb > 0)) return 'touching';
  let nn = 0;
  for (let k = 0; k < d; k++) {
    const x = vb[k]! - (ab / aa2) * va[k]!;
    n[k] = x;
    nn += x * x;
  }
  if (!(nn > 1e-28 * bb)) {
    if (d !== 2) return 'touching';
    n[0] = -va[1]!;
    n[1] = va[0]!;
    nn = aa2;
  }
  const f = 1 / Math.sqrt(nn);
  for (let k = 0; k < d; k++) n[k] = n[k]! * f;
  const before = side(a, ua, b, ub - reachB);
  const after = side(a, ua, b, ub + reachB);
  // Also a must pass from one side of b to the other (not just b across a's end).
  if (!(before * after < 0)) return 'touching';
  const [a0, a1] = domain(a);
  if (!a.closed && (ua - reachA < a0 || ua + reachA > a1)) return 'touching';
  return 'crossing';
}
