/**
 * The exact Bernstein ellipse of the planar speed, for the a-priori bound of `arc-length-quadrature.ts`.
 *
 * In the plane the squared speed factors: with w(t) = x′(t) + i·y′(t) = C + B·t + A·t² (complex; A = 3(c3x + i·c3y),
 * B = 2(c2x + i·c2y), C = c1x + i·c1y in the segment's local t), Q = x′² + y′² = w(t)·w*(t) with w*(z) = conj(w(conj z)),
 * also for complex z, because x′ and y′ have real coefficients. So the zeros of Q are the (at most two) roots r_k of w
 * and their conjugates, and √Q is analytic in every Bernstein ellipse of an interval [m − h, m + h] that contains none.
 * The ellipse through a point z has the semi-major axis a(z) = (|z − (m − h)| + |z − (m + h)|)/2 (its foci are the
 * interval's ends), i.e. ρ(z) = |ζ + √(ζ² − 1)| for ζ = (z − m)/h. Inside E_ρ, with a = h(ρ + 1/ρ)/2 and |z − m| ≤ a,
 *   |√Q(z)| = √(|w(z)|·|w*(z)|) ≤ |A|·Π_k (a + |m − r_k|),
 * which replaces the triangle-inequality disc of `rootFreeRadius` (a disc of radius r only certifies the smaller
 * ellipse with semi-major axis r ≤ a(root)). Suggestion 2 of bench/README.md; the bound is Trefethen's, *ATAP*,
 * Thm 19.3, applied as in `arc-length-quadrature.ts`.
 *
 * Rounding. The computed roots are uncertain; each carries a radius δ_k that certifies a true root of w within δ_k
 * (from the residual: min_j |r − ρ_j| ≤ √(|w(r)|/|A|), and ≤ 2|w(r)|/|w′(r)| for a polynomial of degree 2). When two
 * such discs overlap they are merged into one cluster holding both true roots (their sum is −B/A). Since confocal
 * ellipses E_ρ′ ⊂ E_ρ are at least a − a′ apart, an ellipse with semi-major axis a(r_k) − δ_k contains no true root.
 * A root farther than 10⁶ from the segment is left out of the ellipse and folded into the leading factor
 * (|z − r| ≤ |r| + 130 for z in any ellipse used, whose ρ is capped at 512).
 * @module
 */

/** Slots of the per-segment state written by {@link planarSpeedRoots}. */
export const PLANAR_STATE = 8;

/** Roots beyond this distance (in t) are folded into the leading factor; any ellipse used stays within 130 of [0, 1]. */
const FAR = 1e6;

/** Cap of ρ, as the largest rung (256h) of the disc ladder: GL-4 then errs by ρ^(−6) ≈ 6·10⁻¹⁷ of h·M. */
const MAX_RHO = 512;

/**
 * ρ is taken at 1 + 0.95·(ρ_root − 1), strictly inside the certified ellipse. M does not grow near a root (it is a
 * product of distances), so the bound holds up to ρ_root itself; the margin only guards the rounding of ρ_root, which
 * is ≤ 10⁻⁹ relative in ρ_root − 1 once ρ_root > 1.001. (bench/README.md's prototype used 0.85: 8 % more square
 * roots per segment on the W2 geometry.)
 */
const RHO_FRACTION = 0.95;

/**
 * ρ_root ≤ 1.001 (a root on or next to the interval): left to the disc and cusp path. In semi-major axes:
 * a ≤ h·(1.001 + 1/1.001)/2.
 */
const NEAR = (1.001 + 1 / 1.001) / 2;

const EPS = Number.EPSILON;

/**
 * |x + iy| without `Math.hypot` (slow in V8). Within the documented range of speeds (≤ 10¹⁵⁰) the squares neither
 * overflow nor, at the scales of docs/design.md §5 (≥ 10⁻⁷), underflow; {@link planarSpeedRoots} rejects a state where they did.
 */
function mag(x: number, y: number): number {
  return Math.sqrt(x * x + y * y);
}

/**
 * Residual bound at a computed root r = (x, y): |w(x + iy)| plus 8ε·(|C| + |B||r| + |A||r|²) for the rounding of the
 * evaluation and of A = 3·c3 — so that the true residual is below it.
 */
function residual(ar: number, ai: number, br: number, bi: number, cr: number, ci: number, x: number, y: number) {
  // w = C + r(B + rA)
  const ur = br + (x * ar - y * ai);
  const ui = bi + (x * ai + y * ar);
  const vr = cr + (x * ur - y * ui);
  const vi = ci + (x * ui + y * ur);
  const rr = Math.sqrt(x * x + y * y);
  const bound = mag(cr, ci) + rr * (mag(br, bi) + rr * mag(ar, ai));
  return Math.sqrt(vr * vr + vi * vi) + 8 * EPS * bound;
}

/**
 * A radius about a computed root r of the quadratic w that holds a true root: min(2·res/|w′(r)|, √(res/|A|)) for a
 * residual bound res ≥ |w(r)| (Newton's n·|p/p′| and the product of the distances to the two roots). A NaN quotient
 * (0/0 at an exact double root) falls to the square-root bound.
 */
function certify(res: number, dw: number, absA: number): number {
  const newton = 2 * (res / dw);
  const product = Math.sqrt(res / absA);
  // biome-ignore lint/complexity/useMathMinMax: Math.min would propagate the NaN of 0/0.
  return newton < product ? newton : product;
}

/**
 * The roots of w(t) = x′(t) + i·y′(t) on one 2-D segment, with their uncertainty, written to `out[0 … 7]`:
 * `out[0]` the count n ∈ {0, 1, 2} of roots kept (−1: unusable, take the disc path), `out[1]` the leading factor L
 * with |w(z)| ≤ L·Π_k (|z − r_k| + δ_k) on every ellipse used, then (re, im, δ) of each root.
 *
 * Stable complex quadratic formula: q = −(B + s·√(B² − 4AC))/2 with the sign s that adds, r₁ = q/A, r₂ = C/q;
 * linear w (A = 0): r = −C/B; constant w: no root, L = |C|. Costs about 10 square roots, once per segment.
 * Degenerate input: w ≡ 0 gives n = 0, L = 0; anything non-finite gives n = −1; never NaN in a kept slot.
 * @param c the spline's power coefficients (4 per coordinate, x then y); `base` = 8·segment.
 * @example
 * ```ts
 * const state = new Float64Array(PLANAR_STATE);
 * planarSpeedRoots(data.coefficients, 8 * segment, state); // data.dimension === 2
 * ```
 */
export function planarSpeedRoots(c: Float64Array, base: number, out: Float64Array): void {
  const cr = c[base + 1]!;
  const ci = c[base + 5]!;
  const br = 2 * c[base + 2]!;
  const bi = 2 * c[base + 6]!;
  const ar = 3 * c[base + 3]!;
  const ai = 3 * c[base + 7]!;
  const absA = mag(ar, ai);
  const absB = mag(br, bi);
  let n = 0;
  let lead = 0;
  if (absA > 0) {
    // D = B² − 4AC, √D, and the sign that makes |B + s√D| the larger.
    const dr = br * br - bi * bi - 4 * (ar * cr - ai * ci);
    const di = 2 * br * bi - 4 * (ar * ci + ai * cr);
    const modulus = mag(dr, di);
    let sr = Math.sqrt(0.5 * (modulus + dr));
    let si = Math.sqrt(0.5 * (modulus - dr));
    if (di < 0) si = -si;
    if (br * sr + bi * si < 0) {
      sr = -sr;
      si = -si;
    }
    const qr = -0.5 * (br + sr);
    const qi = -0.5 * (bi + si);
    const q2 = qr * qr + qi * qi;
    let x1 = 0;
    let y1 = 0;
    let x2 = 0;
    let y2 = 0;
    if (q2 > 0) {
      // r₁ = q/A, r₂ = C/q.
      const a2 = absA * absA;
      x1 = (qr * ar + qi * ai) / a2;
      y1 = (qi * ar - qr * ai) / a2;
      x2 = (cr * qr + ci * qi) / q2;
      y2 = (ci * qr - cr * qi) / q2;
    }
    const far1 = !(mag(x1, y1) <= FAR);
    const far2 = !(mag(x2, y2) <= FAR);
    if (far1) {
      // |A(z − r₁)| ≤ |A||z| + |q| ≤ 130|A| + |q|.
      lead = 130 * absA + Math.sqrt(q2);
      if (far2) {
        // |z − r₂| ≤ |r₂| + 130 (so L ≈ |C|: |q|·|r₂| = |C|).
        lead *= mag(x2, y2) + 130;
      } else {
        // The remaining linear factor (z − r₂) with r₂ = C/q: certified like a simple root of A·(z − r₁)(z − r₂).
        const res = residual(ar, ai, br, bi, cr, ci, x2, y2);
        const dw = mag(br + 2 * (x2 * ar - y2 * ai), bi + 2 * (x2 * ai + y2 * ar));
        n = 1;
        out[2] = x2;
        out[3] = y2;
        out[4] = certify(res, dw, absA);
      }
    } else {
      lead = absA;
      const res1 = residual(ar, ai, br, bi, cr, ci, x1, y1);
      const res2 = residual(ar, ai, br, bi, cr, ci, x2, y2);
      const dw1 = mag(br + 2 * (x1 * ar - y1 * ai), bi + 2 * (x1 * ai + y1 * ar));
      const dw2 = mag(br + 2 * (x2 * ar - y2 * ai), bi + 2 * (x2 * ai + y2 * ar));
      const lin1 = certify(res1, dw1, absA);
      const lin2 = certify(res2, dw2, absA);
      const gap = mag(x1 - x2, y1 - y2);
      n = 2;
      if (gap <= lin1 + lin2) {
        // One cluster about the midpoint holds both true roots: one lies within max δ of a computed root, the other
        // is −B/A minus it, and −B/A = r₁ + r₂ up to the rounding measured here.
        const sx = -(br * ar + bi * ai) / (absA * absA);
        const sy = -(bi * ar - br * ai) / (absA * absA);
        const mx = 0.5 * (x1 + x2);
        const my = 0.5 * (y1 + y2);
        const spread = 0.5 * gap + Math.max(lin1, lin2) + mag(sx - x1 - x2, sy - y1 - y2) + 8 * EPS * mag(sx, sy);
        out[2] = mx;
        out[3] = my;
        out[4] = spread;
        out[5] = mx;
        out[6] = my;
        out[7] = spread;
      } else {
        out[2] = x1;
        out[3] = y1;
        out[4] = lin1;
        out[5] = x2;
        out[6] = y2;
        out[7] = lin2;
      }
    }
  } else if (absB > 0) {
    const b2 = absB * absB;
    const x = -(cr * br + ci * bi) / b2;
    const y = -(ci * br - cr * bi) / b2;
    if (mag(x, y) <= FAR) {
      n = 1;
      lead = absB;
      out[2] = x;
      out[3] = y;
      out[4] = 2 * (residual(0, 0, br, bi, cr, ci, x, y) / absB);
    } else lead = mag(cr, ci) + 130 * absB;
  } else lead = mag(cr, ci);
  // A coefficient whose modulus under- or overflowed would drop a term: take the disc path instead.
  let ok =
    Number.isFinite(lead + absA + absB) &&
    (absA > 0 || (ar === 0 && ai === 0)) &&
    (absB > 0 || (br === 0 && bi === 0)) &&
    (mag(cr, ci) > 0 || (cr === 0 && ci === 0));
  for (let k = 0; k < n; k++) ok &&= Number.isFinite(out[2 + 3 * k]! + out[3 + 3 * k]! + out[4 + 3 * k]!);
  out[0] = ok ? n : -1;
  out[1] = lead;
}

/**
 * The Bernstein ellipse of [m − h, m + h] for the planar speed: writes `out[0]` = ρ = min(1 + 0.95·(ρ_root − 1), 512),
 * with ρ_root the largest ellipse parameter certified free of the zeros of Q (the nearest root's, less its δ), and
 * `out[1]` = M ≥ max |√Q| on E_ρ, M = L·Π_k (a + a(r_k) + δ_k) ≥ L·Π_k (a + |m − r_k| + δ_k),
 * a = h(ρ + 1/ρ)/2, a(r_k) the semi-major axis through the computed root (≥ |m − r_k|). Returns false (out untouched)
 * when ρ_root ≤ 1.001, i.e. a root lies on or next to the interval, or the state is unusable (`out[0]` of the state
 * is −1); the caller then uses its disc and cusp bounds. A constant w gives ρ = 512 and M = |C|. Two square roots
 * per root and one more.
 * @param state as written by {@link planarSpeedRoots} for the segment.
 * @example
 * ```ts
 * const e = new Float64Array(2);
 * if (planarEllipse(state, 0.5, 0.5, e)) {
 *   const [rho, M] = e; // GL-n on [0, 1] errs by ≤ 0.5·(64/15)·M·rho^(2 − 2n)/(rho² − 1)
 * }
 * ```
 */
export function planarEllipse(state: Float64Array, m: number, h: number, out: Float64Array): boolean {
  const n = state[0]!;
  if (n < 0) return false;
  const lo = m - h;
  const hi = m + h;
  // a(r_k) of each root, the focal-distance half-sum; the certified axis is a(r_k) − δ_k, and |m − r_k| ≤ a(r_k).
  let a1 = Number.POSITIVE_INFINITY;
  let a2 = Number.POSITIVE_INFINITY;
  let a = Number.POSITIVE_INFINITY;
  if (n > 0) {
    const x = state[2]!;
    const y2 = state[3]! * state[3]!;
    a1 = 0.5 * (Math.sqrt((x - lo) * (x - lo) + y2) + Math.sqrt((x - hi) * (x - hi) + y2));
    a = a1 - state[4]!;
    if (n > 1) {
      const x = state[5]!;
      const y2 = state[6]! * state[6]!;
      a2 = 0.5 * (Math.sqrt((x - lo) * (x - lo) + y2) + Math.sqrt((x - hi) * (x - hi) + y2));
      a = Math.min(a, a2 - state[7]!);
    }
  }
  if (!(a > NEAR * h)) return false;
  const rhoRoot = (a + Math.sqrt((a - h) * (a + h))) / h;
  const rho = Math.min(1 + RHO_FRACTION * (rhoRoot - 1), MAX_RHO);
  const axis = 0.5 * h * (rho + 1 / rho);
  let M = state[1]!;
  if (n > 0) M *= axis + a1 + state[4]!;
  if (n > 1) M *= axis + a2 + state[7]!;
  out[0] = rho;
  out[1] = M;
  return true;
}
