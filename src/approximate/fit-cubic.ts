/**
 * Least-squares fitting of one planar cubic Hermite piece to sample points, with parameter correction (Hoschek,
 * "Intrinsic parametrization for approximation", CAGD 5, 1988; Schneider, Graphics Gems 1990, as in paper.js): the
 * end points are fixed, each end tangent is either a fixed direction with a free length ≥ 0 or a free vector, and the
 * sample parameters are re-projected onto the curve between solves. This only picks a good candidate: the bound
 * comes from `certify` (docs/approximation.md §1).
 * @module
 */
import { type Cubic, cubicPower, footOnPower, powerAt } from './certify.ts';

/** Rounds of solve + re-projection. */
const FIT_ROUNDS = 6;

/** Weight of the tangential residual in rounds 1, 2, … (round 0 is plain least squares). */
const TANGENTIAL_WEIGHTS = [1, 0.3, 0.1, 0.03, 0.01, 0.01];

const row = new Float64Array(4);

const power = new Float64Array(8);
const at = new Float64Array(2);
const normal = new Float64Array(20);
const unknowns = new Float64Array(4);

/** Solves the n×n system in `m` (row-major, n ≤ 4, right-hand side in column n) by elimination; false if singular. */
function solveSmall(m: Float64Array, n: number, x: Float64Array): boolean {
  const w = n + 1;
  let scale = 0;
  for (let i = 0; i < n; i++) scale = Math.max(scale, Math.abs(m[i * w + i]!));
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(m[r * w + col]!) > Math.abs(m[pivot * w + col]!)) pivot = r;
    if (!(Math.abs(m[pivot * w + col]!) > 1e-13 * scale)) return false;
    if (pivot !== col) {
      for (let j = 0; j < w; j++) {
        const tmp = m[col * w + j]!;
        m[col * w + j] = m[pivot * w + j]!;
        m[pivot * w + j] = tmp;
      }
    }
    for (let r = col + 1; r < n; r++) {
      const f = m[r * w + col]! / m[col * w + col]!;
      for (let j = col; j < w; j++) m[r * w + j] = m[r * w + j]! - f * m[col * w + j]!;
    }
  }
  for (let i = n - 1; i >= 0; i--) {
    let v = m[i * w + n]!;
    for (let j = i + 1; j < n; j++) v -= m[i * w + j]! * x[j]!;
    x[i] = v / m[i * w + i]!;
  }
  return true;
}

/**
 * Writes the cubic into `a` given its end points and end tangents: the circular-arc estimate for fixed directions
 * (length 2·chord·tan(θ/4)/sin(θ/2), θ the turn between them, exact for a circular arc; the chord when θ is 0).
 */
export function arcGuess(a: Cubic, d0x: number, d0y: number, d1x: number, d1y: number): void {
  const chord = Math.hypot(a[2]! - a[0]!, a[3]! - a[1]!);
  const theta = Math.abs(Math.atan2(d0x * d1y - d0y * d1x, d0x * d1x + d0y * d1y));
  const half = Math.sin(theta / 2);
  const length = half > 1e-8 ? (2 * chord * Math.tan(Math.min(theta, 3) / 4)) / half : chord;
  a[4] = length * d0x;
  a[5] = length * d0y;
  a[6] = length * d1x;
  a[7] = length * d1y;
}

/**
 * Fits `a` (end points a[0..3] set by the caller) to the samples q (x, y pairs, `count` of them) with parameters
 * `s` (initial guesses in (0, 1), updated in place). `dir0`/`dir1`: a unit direction (x, y) for a fixed tangent
 * direction, or null for a free tangent vector. Returns the largest sample residual |A(s_j) − q_j| after the last
 * re-projection (an estimate, not a bound).
 */
export function fitCubic(
  a: Cubic,
  q: ArrayLike<number>,
  s: Float64Array,
  count: number,
  dir0: readonly [number, number] | null,
  dir1: readonly [number, number] | null,
): number {
  const p0x = a[0]!;
  const p0y = a[1]!;
  const p1x = a[2]!;
  const p1y = a[3]!;
  const n0 = dir0 ? 1 : 2;
  const n = n0 + (dir1 ? 1 : 2);
  const w = n + 1;
  const chord = Math.hypot(p1x - p0x, p1y - p0y);
  for (let round = 0; round < FIT_ROUNDS && count > 0; round++) {
    normal.fill(0, 0, n * w);
    // Squared-distance minimization (Wang, Pottmann, Liu, "Fitting B-spline curves to point clouds by
    // curvature-based squared distance minimization", ACM TOG 25, 2006): the residual's component along the
    // curve's normal at the foot counts fully, the tangential one (a parameter error, not a distance) only with a
    // weight that shrinks each round. Plain point distance (weight 1) converges slowly.
    const tangential = round === 0 ? 1 : TANGENTIAL_WEIGHTS[Math.min(round, TANGENTIAL_WEIGHTS.length - 1)]!;
    if (round > 0) cubicPower(a, power);
    for (let j = 0; j < count; j++) {
      const t = s[j]!;
      const t2 = t * t;
      const t3 = t2 * t;
      const h00 = 2 * t3 - 3 * t2 + 1;
      const h01 = -2 * t3 + 3 * t2;
      const h10 = t3 - 2 * t2 + t;
      const h11 = t3 - t2;
      // The frame at the foot: unit tangent (tx, ty) and normal (−ty, tx); for the first round the x/y axes.
      let tx = 1;
      let ty = 0;
      if (round > 0) {
        const dx = power[1]! + t * (2 * power[2]! + 3 * t * power[3]!);
        const dy = power[5]! + t * (2 * power[6]! + 3 * t * power[7]!);
        const len = Math.hypot(dx, dy);
        if (len > 0) {
          tx = dx / len;
          ty = dy / len;
        }
      }
      const bx = q[2 * j]! - h00 * p0x - h01 * p1x;
      const by = q[2 * j + 1]! - h00 * p0y - h01 * p1y;
      for (let k = 0; k < 2; k++) {
        // Row k = 0: along the normal (−ty, tx); k = 1: along the tangent, weighted.
        const ex = k === 0 ? -ty : tangential * tx;
        const ey = k === 0 ? tx : tangential * ty;
        row.fill(0);
        if (dir0) row[0] = h10 * (dir0[0] * ex + dir0[1] * ey);
        else {
          row[0] = h10 * ex;
          row[1] = h10 * ey;
        }
        if (dir1) row[n0] = h11 * (dir1[0] * ex + dir1[1] * ey);
        else {
          row[n0] = h11 * ex;
          row[n0 + 1] = h11 * ey;
        }
        const rhs = bx * ex + by * ey;
        for (let r = 0; r < n; r++) {
          const v = row[r]!;
          if (v === 0) continue;
          for (let col = 0; col < n; col++) normal[r * w + col] = normal[r * w + col]! + v * row[col]!;
          normal[r * w + n] = normal[r * w + n]! + v * rhs;
        }
      }
    }
    if (!solveSmall(normal, n, unknowns)) break;
    // A fixed direction must not be reversed (that would turn a G1 join into a cusp).
    const floor = 1e-3 * chord;
    if (dir0) {
      const alpha = Math.max(unknowns[0]!, floor);
      a[4] = alpha * dir0[0]!;
      a[5] = alpha * dir0[1]!;
    } else {
      a[4] = unknowns[0]!;
      a[5] = unknowns[1]!;
    }
    if (dir1) {
      const beta = Math.max(unknowns[n0]!, floor);
      a[6] = beta * dir1[0]!;
      a[7] = beta * dir1[1]!;
    } else {
      a[6] = unknowns[n0]!;
      a[7] = unknowns[n0 + 1]!;
    }
    cubicPower(a, power);
    for (let j = 0; j < count; j++) s[j] = footOnPower(power, q[2 * j]!, q[2 * j + 1]!, s[j]!, 0, 1, 3);
  }
  cubicPower(a, power);
  let worst = 0;
  for (let j = 0; j < count; j++) {
    powerAt(power, s[j]!, at);
    const e = Math.hypot(at[0]! - q[2 * j]!, at[1]! - q[2 * j + 1]!);
    if (e > worst) worst = e;
  }
  return worst;
}
