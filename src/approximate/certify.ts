/**
 * The certificate behind every approximation of this folder: a proven upper bound on the Hausdorff distance between
 * one planar cubic A(s), s ∈ [0, 1], and a piece T([τ0, τ1]) of a target curve (docs/approximation.md §1).
 *
 * The proof. Let φ: [0, 1] → [τ0, τ1] be continuous with φ(0) = τ0, φ(1) = τ1. If |A(s) − T(φ(s))| ≤ ε for every s,
 * then every point of A is within ε of T, and (φ is onto by the intermediate value theorem) every point T(τ) is
 * within ε of A(s) for an s with φ(s) = τ: the Hausdorff distance, both directions, is ≤ ε. φ need not be monotone.
 * We take φ piecewise affine on nodes 0 = s_0 < s_1 < … < s_m = 1, with φ(s_j) the foot of A(s_j) on T (found by
 * Newton steps: any value is valid, a good one only makes the bound small). On [s_a, s_b], with
 * e(s) = A(s) − T(φ(s)), e minus its linear interpolant vanishes at both ends, and its second derivative is
 * A″(s) − φ′²·T″(φ(s)); the Green's-function bound |f(s)| ≤ (s_b − s_a)²/8·max|f″| gives
 *
 *     |e(s)| ≤ max(|e(s_a)|, |e(s_b)|) + (s_b − s_a)²/8·max|A″| + (τ_b − τ_a)²/8·max|T″|,
 *
 * with the maxima over [s_a, s_b] and between τ_a and τ_b. A″ is affine, so max|A″| is at an end. The target supplies
 * a rigorous bound of |T″| ({@link Target.bound2}) on any interval inside one of its smooth pieces, and interior
 * break points of T (polyline vertices, knots) are nodes of φ. An interval whose bound exceeds the tolerance is
 * bisected, up to a node budget. The bound is proven in exact arithmetic; in floating point it holds up to the
 * rounding of the evaluations, a few ulps of the coordinates.
 * @module
 */

/** A target curve T(τ), τ real, smooth between its break points (integers for polylines and splines). */
export interface Target {
  /** Writes T(τ) into out[0], out[1]. */
  point(tau: number, out: Float64Array): void;
  /** A τ in [lo, hi] (inside one smooth piece) near the foot of (qx, qy) on T, refined from `guess`. */
  foot(qx: number, qy: number, guess: number, lo: number, hi: number): number;
  /** An upper bound of |T″| on [a, b] (a ≤ b, inside one smooth piece); Infinity when none is known. */
  bound2(a: number, b: number): number;
}

/**
 * One planar cubic in Hermite form on s ∈ [0, 1]: [P0x, P0y, P1x, P1y, R0x, R0y, R1x, R1y] (R = dA/ds at the ends).
 * The power coefficients (`cubicPower`) are c0 = P0, c1 = R0, c2 = 3(P1 − P0) − 2R0 − R1, c3 = 2(P0 − P1) + R0 + R1.
 */
export type Cubic = Float64Array;

/** Power coefficients [x0, x1, x2, x3, y0, y1, y2, y3] of a {@link Cubic}. */
export function cubicPower(a: Cubic, out: Float64Array = new Float64Array(8)): Float64Array {
  for (let k = 0; k < 2; k++) {
    const p0 = a[k]!;
    const p1 = a[2 + k]!;
    const r0 = a[4 + k]!;
    const r1 = a[6 + k]!;
    out[4 * k] = p0;
    out[4 * k + 1] = r0;
    out[4 * k + 2] = 3 * (p1 - p0) - 2 * r0 - r1;
    out[4 * k + 3] = 2 * (p0 - p1) + r0 + r1;
  }
  return out;
}

/** A(s) of power coefficients `c` into out[0], out[1] (the end points exactly at s = 0 and s = 1 are not forced). */
export function powerAt(c: Float64Array, s: number, out: Float64Array): void {
  out[0] = c[0]! + s * (c[1]! + s * (c[2]! + s * c[3]!));
  out[1] = c[4]! + s * (c[5]! + s * (c[6]! + s * c[7]!));
}

/**
 * A parameter s in [lo, hi] near the foot of (qx, qy) on the cubic of power coefficients `c`: Newton steps on
 * (A − q)·A′ = 0 from `guess`, clamped to [lo, hi]. Not rigorous (callers only use it to pick nodes).
 */
export function footOnPower(
  c: Float64Array,
  qx: number,
  qy: number,
  guess: number,
  lo: number,
  hi: number,
  steps = 6,
): number {
  let s = guess;
  for (let it = 0; it < steps; it++) {
    const x = c[0]! + s * (c[1]! + s * (c[2]! + s * c[3]!)) - qx;
    const y = c[4]! + s * (c[5]! + s * (c[6]! + s * c[7]!)) - qy;
    const dx = c[1]! + s * (2 * c[2]! + 3 * s * c[3]!);
    const dy = c[5]! + s * (2 * c[6]! + 3 * s * c[7]!);
    const ddx = 2 * c[2]! + 6 * s * c[3]!;
    const ddy = 2 * c[6]! + 6 * s * c[7]!;
    const g = x * dx + y * dy;
    const h = dx * dx + dy * dy + x * ddx + y * ddy;
    const step = h > 0 ? g / h : g / (dx * dx + dy * dy || 1);
    const next = Math.min(hi, Math.max(lo, s - step));
    if (!Number.isFinite(next)) break;
    if (Math.abs(next - s) <= 1e-15) {
      s = next;
      break;
    }
    s = next;
  }
  return s;
}

/** The node budget of one certificate: more nodes than this and the certificate gives up (the caller splits). */
export const MAX_CERTIFY_NODES = 4096;

const pa = new Float64Array(2);
const pb = new Float64Array(2);
const powerScratch = new Float64Array(8);
const stack: number[] = [];

function accel(c: Float64Array, s: number): number {
  return Math.hypot(2 * c[2]! + 6 * s * c[3]!, 2 * c[6]! + 6 * s * c[7]!);
}

/**
 * A proven upper bound ≤ `tolerance` of the Hausdorff distance between cubic `a` and T([τ0, τ1]) (module comment),
 * or Infinity when none was found within {@link MAX_CERTIFY_NODES} nodes. `breaks` are T's break points strictly
 * between τ0 and τ1, ascending; each becomes a node of φ at the foot of T(break) on A (those feet must increase).
 */
export function certify(
  a: Cubic,
  target: Target,
  tau0: number,
  tau1: number,
  breaks: ArrayLike<number>,
  tolerance: number,
): number {
  const c = cubicPower(a, powerScratch);
  // Nodes: (s, τ, error) triples on the stack, processed interval by interval from the left.
  let worst = 0;
  let budget = MAX_CERTIFY_NODES;
  let sPrev = 0;
  let tPrev = tau0;
  target.point(tau0, pa);
  let ePrev = Math.hypot(a[0]! - pa[0]!, a[1]! - pa[1]!);
  const count = breaks.length;
  for (let k = 0; k <= count; k++) {
    let sNext: number;
    let tNext: number;
    let eNext: number;
    if (k < count) {
      tNext = breaks[k]!;
      target.point(tNext, pb);
      const guess = sPrev + ((1 - sPrev) * (tNext - tPrev)) / (tau1 - tPrev);
      sNext = footOnPower(c, pb[0]!, pb[1]!, guess, sPrev, 1);
      if (!(sNext > sPrev && sNext < 1)) return Number.POSITIVE_INFINITY;
      powerAt(c, sNext, pa);
      eNext = Math.hypot(pa[0]! - pb[0]!, pa[1]! - pb[1]!);
    } else {
      sNext = 1;
      tNext = tau1;
      target.point(tau1, pb);
      eNext = Math.hypot(a[2]! - pb[0]!, a[3]! - pb[1]!);
    }
    const lo = Math.min(tPrev, tNext);
    const hi = Math.max(tPrev, tNext);
    // Depth-first over [sPrev, sNext], left half first, so that the nodes stay in order.
    stack.length = 0;
    stack.push(sPrev, tPrev, ePrev, sNext, tNext, eNext);
    while (stack.length > 0) {
      const eb = stack.pop()!;
      const tb = stack.pop()!;
      const sb = stack.pop()!;
      const ea = stack.pop()!;
      const ta = stack.pop()!;
      const sa = stack.pop()!;
      const e = Math.max(ea, eb);
      if (!(e <= tolerance)) return Number.POSITIVE_INFINITY;
      const ds = sb - sa;
      const dt = tb - ta;
      const bound =
        e +
        (ds * ds * Math.max(accel(c, sa), accel(c, sb))) / 8 +
        (dt * dt * target.bound2(Math.min(ta, tb), Math.max(ta, tb))) / 8;
      if (bound <= tolerance) {
        if (bound > worst) worst = bound;
        continue;
      }
      if (--budget < 0 || !(ds > 1e-12)) return Number.POSITIVE_INFINITY;
      const sm = 0.5 * (sa + sb);
      powerAt(c, sm, pa);
      const tm = target.foot(pa[0]!, pa[1]!, 0.5 * (ta + tb), lo, hi);
      target.point(tm, pb);
      const em = Math.hypot(pa[0]! - pb[0]!, pa[1]! - pb[1]!);
      stack.push(sm, tm, em, sb, tb, eb, sa, ta, ea, sm, tm, em);
    }
    sPrev = sNext;
    tPrev = tNext;
    ePrev = eNext;
  }
  return worst;
}
