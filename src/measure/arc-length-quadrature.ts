/**
 * Adaptive Gauss–Legendre quadrature of the speed |dP/dt| over part of one segment, with an a-priori error bound
 * per interval; the engine under `arc-length.ts`.
 *
 * The integrand. On an interval [m − h, m + h] the squared speed is one quartic in y = t − m, for every dimension:
 *   Q(m + y) = Σ_k (a_k + b_k·y + c_k·y²)² = q0 + q1·y + q2·y² + q3·y³ + q4·y⁴,
 *   a = P′(m), b = P″(m), c = P‴/2;  q0 = Σa², q1 = 2Σab, q2 = Σ(b² + 2ac), q3 = 2Σbc, q4 = Σc².
 * Building it costs O(dimension) per interval; each symmetric pair of nodes then costs 5 multiply-adds and 2 square
 * roots (even and odd parts of Q), whatever the dimension. Centring matters: expanded about t = 0 the terms cancel
 * near a speed minimum, leaving rounding noise ε·|P′|²max in a value ≈ |P′|²min; centred, the terms are as small as
 * Q itself on the small intervals near the minimum. Q is clamped at 0 before the square root (never NaN).
 *
 * The error bound. √Q is analytic wherever Q ≠ 0. If Σ_{j≥1} |q_j|·r^j < q0, Q has no zero in the disc |y| ≤ r, so
 * √Q is analytic and |√Q| ≤ M = √(q0 + Σ|q_j| r^j) in the Bernstein ellipse E_ρ of the interval with semi-major axis
 * h(ρ + 1/ρ)/2 = r. Then the n-point Gauss–Legendre rule errs by at most
 *   E_n ≤ h · (64/15) · M · ρ^(2−2n) / (ρ² − 1)
 * (Trefethen, *Approximation Theory and Approximation Practice*, Thm 19.3, whose I_n has n + 1 nodes: its ρ^(−2n) is
 * ρ^(2−2n) for n nodes, exact to degree 2n − 1; before the exact planar ellipse exposed it, this module used ρ^(−2n),
 * a factor ρ² too optimistic, hidden by the pessimistic discs). The quadrature takes the cheapest of
 * GL-4, 8, 16, 24 whose bound is within the interval's share of the accuracy, and halves the interval (and the share)
 * when none is. Unlike comparing two rules (G8 vs G16), the bound cannot be fooled by two rules that happen to agree:
 * near a complex root of Q the Gauss errors oscillate in sign with n, and G16 and G24 can agree to 5·10⁻⁷ while both
 * are off by 10⁻⁵, which such estimates accept.
 *
 * In 2-D the disc is replaced by the exact ellipse (`arc-length-ellipse.ts`): |P′|² = w·w̄ with w = x′ + i·y′, so the
 * zeros of Q are the two roots of w (computed once per segment) and their conjugates, and ρ comes from the nearest of
 * them. The disc (a triangle-inequality test plus Newton steps) certifies only the smaller ellipse of semi-major
 * axis r ≤ |root − m| and forced about twice the work. When that ellipse's bound fails the interval is halved;
 * the disc and cusp bounds remain for other dimensions and for a root on or next to the interval (ρ_root ≤ 1.001).
 *
 * Cusps. Where the speed vanishes, Q has a double root and √Q = |t − t₀|·|β + γ(t − t₀)| has a kink there. The
 * segment is split at its sharp speed minima (`arc-length-speed.ts`), so a cusp sits at an interval end; there the
 * bound is applied to the factored integrand (t − t₀)·|P″(t₀) + (t − t₀)·P‴/2|, which is analytic away from the roots
 * of the quadratic |β + γy|², and the replacement costs at most 2·|P′(t₀)| per unit t (0 at an exact cusp).
 * @module
 */

import type { SplineData } from '../core/spline-data.ts';
import { gaussLegendre } from '../math/gauss-legendre.ts';
import { PLANAR_STATE, planarEllipse, planarSpeedRoots } from './arc-length-ellipse.ts';

/** The rules, as positive halves (Σ w·(f(m + h·x) + f(m − h·x))): orders 4, 8, 16, 24. */
const ORDERS = [4, 8, 16, 24] as const;
const HALF_NODES = ORDERS.map((n) => gaussLegendre(n).nodes.slice(n / 2));
const HALF_WEIGHTS = ORDERS.map((n) => gaussLegendre(n).weights.slice(n / 2));

/**
 * Relative rounding floor: an interval's share is never taken below NOISE_FLOOR times its integral (≈ 2h·√q0).
 * A Gauss sum of 24 terms carries rounding of a few ε of its value, so 64ε ≈ 1.4·10⁻¹⁴ is the most the quadrature can
 * deliver; asking for less (an absolute 10⁻⁹ on a 10⁷-long curve, say) would only subdivide without gain.
 */
export const NOISE_FLOOR = 64 * Number.EPSILON;

/**
 * Deepest bisection of a segment: intervals of width 2⁻⁴⁸ ≈ 3.6·10⁻¹⁵ in t, a few ulps of t ∈ [0, 1]. An interval
 * that reaches it returns its GL-24 value; its error is then at most its width times the maximum speed.
 */
export const MAX_DEPTH = 48;

/**
 * Most subdivisions in one integration: a guard that bounds the cost of pathological input (smooth segments need
 * 0–20, a near-cusp about 2 per factor of 2 in its sharpness). When it is used up the remaining intervals return their
 * GL-24 values.
 */
export const MAX_SPLITS = 4096;

/** (64/15)·… of Trefethen's bound. */
const BOUND = 64 / 15;

/** Below 3h the zero-free radius is taken this far inside the Newton estimate, then verified. */
const RADIUS_MARGIN = 0.9;

/**
 * Quick candidate radii of the zero-free disc, in units of the half-width h. 256h gives ρ ≈ 512, where GL-4 errs by
 * ρ^(−6) ≈ 6·10⁻¹⁷ of h·M, below the rounding floor: the cap. Short intervals (the steps of the inverse) stop at the first.
 */
const LADDER = [256, 32, 8, 3] as const;

let splitsLeft = 0;

/**
 * The roots of w = x′ + i·y′ of the last 2-D segment integrated, and the six coefficients they were computed from: a
 * one-entry memo by value (the inverse integrates one segment many times), which keeps no reference to the spline.
 */
const planar = new Float64Array(PLANAR_STATE);
const planarKey = new Float64Array(6).fill(Number.NaN);
/** Whether `planar` holds the roots for `planarKey` (they are computed only when an ellipse is first needed). */
let planarReady = false;
/** Whether `adapt` uses the planar ellipse (2-D only), and its (ρ, M). */
let usePlanar = false;
const ellipse = new Float64Array(2);

/**
 * A radius r (verified) with Σ_{j=1..4} |q_j|·r^j < q0, i.e. a disc about the centre free of zeros of Q, in units of
 * the half-width h: first the quick candidates 256h, 32h, 8h, 3h (each one Horner step; the larger, the cheaper the
 * rule it allows); below 3h the largest such r found by Newton on the convex increasing φ(r) = Σ|q_j|r^j − q0 from
 * an upper bound min(3h, q0/|q1|, √(q0/|q2|), ⁴√(q0/|q4|)) (monotone from above), taken at 0.9 and checked.
 * 0 when q0 ≤ 0.
 */
function rootFreeRadius(q0: number, q1: number, q2: number, q3: number, q4: number, h: number): number {
  if (!(q0 > 0)) return 0;
  const a1 = Math.abs(q1);
  const a2 = Math.abs(q2);
  const a3 = Math.abs(q3);
  const a4 = Math.abs(q4);
  for (let i = 0; i < LADDER.length; i++) {
    const r = LADDER[i]! * h;
    if (r * (a1 + r * (a2 + r * (a3 + r * a4))) < q0) return r;
  }
  // Any single term reaching q0 bounds the root from above (the cubic term is left out: cbrt is slow, and the
  // bound only needs to be above the root).
  let r = 3 * h;
  if (a1 * r > q0) r = q0 / a1;
  if (a2 * r * r > q0) r = Math.sqrt(q0 / a2);
  if (a4 * r * r * r * r > q0) r = Math.sqrt(Math.sqrt(q0 / a4));
  for (let i = 0; i < 4; i++) {
    const f = r * (a1 + r * (a2 + r * (a3 + r * a4))) - q0;
    const df = a1 + r * (2 * a2 + r * (3 * a3 + r * 4 * a4));
    if (!(df > 0)) break;
    r -= f / df;
  }
  r *= RADIUS_MARGIN;
  for (let i = 0; i < 60 && r * (a1 + r * (a2 + r * (a3 + r * a4))) >= q0; i++) r *= 0.5;
  return r;
}

/**
 * The lowest rule level (0–3 for GL-4, 8, 16, 24) whose bound h·(64/15)·M·ρ^(2−2n)/(ρ² − 1) ≤ share, for an integrand
 * analytic and bounded by M in the disc of radius r > h about the centre; −1 if none.
 */
function levelFor(h: number, r: number, M: number, share: number): number {
  if (!(r > h)) return -1;
  return levelForRho(h, (r + Math.sqrt((r - h) * (r + h))) / h, M, share);
}

/** As {@link levelFor}, for an integrand analytic and bounded by M in the Bernstein ellipse E_ρ itself (ρ > 1). */
function levelForRho(h: number, rho: number, M: number, share: number): number {
  const r2 = 1 / (rho * rho);
  // h·(64/15)·M·ρ²/(ρ² − 1), times ρ^(−2n) below.
  const k = (BOUND * h * M) / (1 - r2);
  const r8 = r2 * r2 * r2 * r2;
  if (k * r8 <= share) return 0;
  const r16 = r8 * r8;
  if (k * r16 <= share) return 1;
  const r32 = r16 * r16;
  if (k * r32 <= share) return 2;
  if (k * r32 * r16 <= share) return 3;
  return -1;
}

/** Σ over one half-rule of w·(√Q(y) + √Q(−y)), y = h·x, with Q(y) = q0 + q1·y + … + q4·y⁴ split into even ± odd. */
function rule(level: number, h: number, q0: number, q1: number, q2: number, q3: number, q4: number): number {
  const X = HALF_NODES[level]!;
  const W = HALF_WEIGHTS[level]!;
  let sum = 0;
  for (let i = 0; i < X.length; i++) {
    const y = h * X[i]!;
    const y2 = y * y;
    const even = q0 + y2 * (q2 + y2 * q4);
    const odd = y * (q1 + y2 * q3);
    const fp = even + odd;
    const fm = even - odd;
    // biome-ignore lint/complexity/useMathMinMax: the ternary maps a NaN to 0 where Math.max would propagate it.
    sum += W[i]! * (Math.sqrt(fp > 0 ? fp : 0) + Math.sqrt(fm > 0 ? fm : 0));
  }
  return sum * h;
}

/**
 * The bound for a cusp candidate at the interval end t₀ = m + y₀ (y₀ = ±h): the integrand is replaced by
 * |y − y₀|·|β + γ·(y − y₀)|, β = P″(t₀), γ = P‴/2, which differs from |P′| by at most |P′(t₀)|, so the rule's error
 * grows by at most 2·2h·|P′(t₀)|. Returns the level, or −1 when that or the bound does not fit in the share.
 */
function cuspLevel(c: Float64Array, base: number, d: number, m: number, h: number, y0: number, share: number): number {
  const t0 = m + y0;
  // |P′(t₀)|², and the quadratic R(m + y) = |β + γ(y − y₀)|² = r0 + r1·y + r2·y² about the centre.
  let e = 0;
  let r0 = 0;
  let r1 = 0;
  let r2 = 0;
  for (let k = 0, j = base; k < d; k++, j += 4) {
    const c2 = c[j + 2]!;
    const c3 = c[j + 3]!;
    const v = c[j + 1]! + t0 * (2 * c2 + 3 * t0 * c3);
    const beta = 2 * c2 + 6 * t0 * c3 - 3 * c3 * y0;
    const gamma = 3 * c3;
    e += v * v;
    r0 += beta * beta;
    r1 += 2 * beta * gamma;
    r2 += gamma * gamma;
  }
  const perturbation = 4 * h * Math.sqrt(e);
  if (!(perturbation <= 0.5 * share)) return -1;
  const r = rootFreeRadius(r0, r1, r2, 0, 0, h);
  // On the disc of radius r: |y − y₀| ≤ r + h, |R| ≤ r0 + |r1|r + r2·r².
  const M = (r + h) * Math.sqrt(r0 + Math.abs(r1) * r + r2 * r * r);
  return levelFor(h, r, M, 0.5 * share);
}

/** One adaptive step on [a, b]: the cheapest rule whose bound fits the share, else the two halves. */
function adapt(c: Float64Array, base: number, d: number, a: number, b: number, share: number, depth: number): number {
  const m = 0.5 * (a + b);
  const h = 0.5 * (b - a);
  let q0 = 0;
  let q1 = 0;
  let q2 = 0;
  let q3 = 0;
  let q4 = 0;
  for (let k = 0, j = base; k < d; k++, j += 4) {
    const c2 = c[j + 2]!;
    const c3 = c[j + 3]!;
    const pa = c[j + 1]! + m * (2 * c2 + 3 * m * c3);
    const pb = 2 * c2 + 6 * m * c3;
    const pc = 3 * c3;
    q0 += pa * pa;
    q1 += pa * pb;
    q2 += pb * pb + 2 * pa * pc;
    q3 += pb * pc;
    q4 += pc * pc;
  }
  q1 *= 2;
  q3 *= 2;
  if (q0 === 0 && q1 === 0 && q2 === 0 && q3 === 0 && q4 === 0) return 0;
  // s = max(share, NOISE_FLOOR·2h·√q0), the square root only when the floor wins.
  const f = NOISE_FLOOR * 2 * h;
  const s = share * share >= f * f * q0 ? share : f * Math.sqrt(q0);
  let level = -1;
  let r = 0;
  let disc = true;
  if (usePlanar) {
    // The cheapest certificate first: a disc of radius 256h (one Horner step; the inverse's short steps stop here).
    r = 256 * h;
    const a1 = Math.abs(q1);
    const a2 = Math.abs(q2);
    const a3 = Math.abs(q3);
    const a4 = Math.abs(q4);
    const phi = r * (a1 + r * (a2 + r * (a3 + r * a4)));
    if (phi < q0) level = levelFor(h, r, Math.sqrt(q0 + phi), s);
    else {
      // Then discs of radius 4h and 2h (ρ ≈ 7.9, 3.7): they certify a rule for loose accuracies (the editor's
      // fractions of a pixel) on longer intervals without solving for the roots the exact ellipse needs.
      for (let rq = 4 * h; rq > 1.5 * h && level < 0; rq *= 0.5) {
        const phiq = rq * (a1 + rq * (a2 + rq * (a3 + rq * a4)));
        if (phiq < q0) level = levelFor(h, rq, Math.sqrt(q0 + phiq), s);
      }
    }
    if (level < 0 && !planarReady) {
      planarSpeedRoots(c, base, planar);
      planarReady = true;
    }
    if (level < 0 && planarEllipse(planar, m, h, ellipse)) {
      // No root on or next to the interval: the exact ellipse decides, and a failure bisects.
      disc = false;
      level = levelForRho(h, ellipse[0]!, ellipse[1]!, s);
    }
  }
  if (disc && level < 0) {
    r = rootFreeRadius(q0, q1, q2, q3, q4, h);
    level = levelFor(
      h,
      r,
      Math.sqrt(q0 + r * (Math.abs(q1) + r * (Math.abs(q2) + r * (Math.abs(q3) + r * Math.abs(q4))))),
      s,
    );
  }
  if (disc && level < 0 && r <= h) {
    // A cusp at an end can only help if 4h·|P′(t₀)| ≤ share/2, i.e. Q(t₀) ≤ (share/8h)²; test that on the quartic
    // first (with 4× slack for its rounding) before building the factored bound.
    const even = q0 + h * h * (q2 + h * h * q4);
    const odd = h * (q1 + h * h * q3);
    const limit = 4 * (s / (8 * h)) ** 2;
    if (even - odd <= limit) level = cuspLevel(c, base, d, m, h, -h, s);
    if (level < 0 && even + odd <= limit) level = cuspLevel(c, base, d, m, h, h, s);
  }
  if (level >= 0) return rule(level, h, q0, q1, q2, q3, q4);
  if (depth >= MAX_DEPTH || splitsLeft <= 0) return rule(3, h, q0, q1, q2, q3, q4);
  splitsLeft--;
  return adapt(c, base, d, a, m, 0.5 * share, depth + 1) + adapt(c, base, d, m, b, 0.5 * share, depth + 1);
}

/**
 * ∫_a^b |dP/dt| dt on one segment (negative when b < a), with error ≤ `share` (absolute, length units) or the rounding
 * floor {@link NOISE_FLOOR} relative to the value if that is larger.
 *
 * The interval is first cut at the segment's sharp speed minima inside it (`splits`); each piece gets a share
 * proportional to its width and is integrated adaptively: per interval the cheapest of GL-4/8/16/24 whose a-priori
 * bound meets the share, else bisection with the share halved, to depth {@link MAX_DEPTH} and at most
 * {@link MAX_SPLITS} subdivisions. Cost: 4–24 square roots per interval plus O(dimension).
 * @param splits the spline's sharp speed minima, two per segment, NaN where absent (see `speedSplits`).
 */
export function integrateSpeed(
  data: SplineData,
  splits: Float64Array,
  segment: number,
  a: number,
  b: number,
  share: number,
): number {
  if (a === b) return 0;
  const c = data.coefficients;
  const d = data.dimension;
  const base = 4 * segment * d;
  splitsLeft = MAX_SPLITS;
  usePlanar = d === 2;
  if (usePlanar) {
    let same = true;
    for (let k = 0; k < 6; k++) {
      const v = c[base + 1 + k + (k >= 3 ? 1 : 0)]!;
      if (v !== planarKey[k]) {
        same = false;
        planarKey[k] = v;
      }
    }
    if (!same) planarReady = false;
  }
  const lo = Math.min(a, b);
  const hi = Math.max(a, b);
  const density = share / (hi - lo);
  let sum = 0;
  let from = lo;
  for (let i = 0; i < 2; i++) {
    const cut = splits[2 * segment + i]!;
    if (cut > from && cut < hi) {
      sum += adapt(c, base, d, from, cut, density * (cut - from), 0);
      from = cut;
    }
  }
  sum += adapt(c, base, d, from, hi, density * (hi - from), 0);
  return a < b ? sum : -sum;
}
