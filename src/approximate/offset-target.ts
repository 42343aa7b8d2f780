/**
 * The offset of one piece of a spline segment as a {@link Target}: T(t) = p(t) + d·n(t), n = J·u the unit tangent u
 * turned +90° (J(x, y) = (−y, x)), and the rigorous bound of |T″| that the certificate needs
 * (docs/approximation.md §2).
 *
 * The direction is u = σ·g/|g|, where g = p′ on an ordinary piece, and g = p′/(t − z) (exact polynomial division, the
 * remainder p′(z) = 0 dropped) next to a zero z of p′ at a piece end; σ = ±1 makes u the direction of travel. Then
 * with ω = (g × g′)/|g|² (the turning rate of u), u′ = ω·J·u, u″ = ω′·J·u − ω²·u, so
 *   T′ = p′ − d·ω·u = (1 − d·κ)·p′   (κ = ω/|p′|, the signed curvature),
 *   |T″| ≤ |p″| + |d|·(|ω′| + ω²) ≤ max|p″| + |d|·(G2/m + 3·G1²/m²),
 * using |ω| ≤ |g′|/|g| and |ω′| ≤ |g″|/|g| + 2|g′|²/|g|², with G1 ≥ max|g′|, G2 ≥ max|g″| and m ≤ min|g| on [a, b].
 * g is a polynomial of degree ≤ 2: g′ is affine (its norm is largest at an end), g″ is constant, and
 * min|g| ≥ |g(mid)| − G1·(b − a)/2. When that lower bound is ≤ 0 the bound is Infinity (the caller subdivides).
 * @module
 */
import type { Target } from './certify.ts';

/** The offset of one piece of one segment (power coefficients `c`: x0…x3, y0…y3 in local t). */
export class OffsetTarget implements Target {
  /** Power coefficients of the segment, [x0, x1, x2, x3, y0, y1, y2, y3]. */
  readonly c: Float64Array;
  /** g as [gx0, gx1, gx2, gy0, gy1, gy2] (ascending powers of t). */
  readonly g = new Float64Array(6);
  sigma = 1;
  readonly d: number;

  constructor(c: Float64Array, d: number) {
    this.c = c;
    this.d = d;
  }

  /** Sets g = p′ divided by (t − z) for each listed zero z (at most two), and σ from the sign of the factors at `mid`. */
  reset(zeros: readonly number[], mid: number): void {
    const c = this.c;
    const g = this.g;
    for (let k = 0; k < 2; k++) {
      let a0 = c[4 * k + 1]!;
      let a1 = 2 * c[4 * k + 2]!;
      let a2 = 3 * c[4 * k + 3]!;
      for (const z of zeros) {
        // (a0 + a1 t + a2 t²) = (t − z)(q0 + q1 t) + r: q1 = a2, q0 = a1 + a2 z (r dropped: p′(z) = 0).
        const q1 = a2;
        const q0 = a1 + a2 * z;
        a0 = q0;
        a1 = q1;
        a2 = 0;
      }
      g[3 * k] = a0;
      g[3 * k + 1] = a1;
      g[3 * k + 2] = a2;
    }
    let sigma = 1;
    for (const z of zeros) if (mid < z) sigma = -sigma;
    this.sigma = sigma;
  }

  /** The unit direction of travel u(t) into out[0], out[1]; returns |g(t)|. */
  direction(t: number, out: Float64Array): number {
    const g = this.g;
    const gx = g[0]! + t * (g[1]! + t * g[2]!);
    const gy = g[3]! + t * (g[4]! + t * g[5]!);
    const len = Math.hypot(gx, gy);
    out[0] = (this.sigma * gx) / len;
    out[1] = (this.sigma * gy) / len;
    return len;
  }

  /** ω(t) = (g × g′)/|g|², the turning rate of u in t. */
  turnRate(t: number): number {
    const g = this.g;
    const gx = g[0]! + t * (g[1]! + t * g[2]!);
    const gy = g[3]! + t * (g[4]! + t * g[5]!);
    const dx = g[1]! + 2 * t * g[2]!;
    const dy = g[4]! + 2 * t * g[5]!;
    return (gx * dy - gy * dx) / (gx * gx + gy * gy);
  }

  /** |p′(t)| − d·ω(t): its sign is the sign of 1 − d·κ (the offset runs forward where it is positive). */
  cuspFunction(t: number): number {
    const c = this.c;
    const vx = c[1]! + t * (2 * c[2]! + 3 * t * c[3]!);
    const vy = c[5]! + t * (2 * c[6]! + 3 * t * c[7]!);
    return Math.hypot(vx, vy) - this.d * this.turnRate(t);
  }

  point(t: number, out: Float64Array): void {
    const c = this.c;
    const g = this.g;
    const gx = g[0]! + t * (g[1]! + t * g[2]!);
    const gy = g[3]! + t * (g[4]! + t * g[5]!);
    const k = (this.d * this.sigma) / Math.hypot(gx, gy);
    out[0] = c[0]! + t * (c[1]! + t * (c[2]! + t * c[3]!)) - k * gy;
    out[1] = c[4]! + t * (c[5]! + t * (c[6]! + t * c[7]!)) + k * gx;
  }

  foot(qx: number, qy: number, guess: number, lo: number, hi: number): number {
    const c = this.c;
    const at = footScratch;
    const dir = footDir;
    let t = guess;
    for (let it = 0; it < 5; it++) {
      this.point(t, at);
      this.direction(t, dir);
      const w = this.turnRate(t);
      const vx = c[1]! + t * (2 * c[2]! + 3 * t * c[3]!);
      const vy = c[5]! + t * (2 * c[6]! + 3 * t * c[7]!);
      // T′ = p′ − d·ω·u.
      const tx = vx - this.d * w * dir[0]!;
      const ty = vy - this.d * w * dir[1]!;
      const t2 = tx * tx + ty * ty;
      if (!(t2 > 0)) break;
      const next = Math.min(hi, Math.max(lo, t + ((qx - at[0]!) * tx + (qy - at[1]!) * ty) / t2));
      if (!Number.isFinite(next)) break;
      const done = Math.abs(next - t) <= 1e-15;
      t = next;
      if (done) break;
    }
    return t;
  }

  bound2(a: number, b: number): number {
    const c = this.c;
    const g = this.g;
    // max|p″| (p″ = 2c2 + 6c3 t, affine).
    const pa = Math.hypot(2 * c[2]! + 6 * c[3]! * a, 2 * c[6]! + 6 * c[7]! * a);
    const pb = Math.hypot(2 * c[2]! + 6 * c[3]! * b, 2 * c[6]! + 6 * c[7]! * b);
    const p2 = Math.max(pa, pb);
    // g′ = g1 + 2 g2 t (affine), g″ = 2 g2.
    const ga = Math.hypot(g[1]! + 2 * g[2]! * a, g[4]! + 2 * g[5]! * a);
    const gb = Math.hypot(g[1]! + 2 * g[2]! * b, g[4]! + 2 * g[5]! * b);
    const g1 = Math.max(ga, gb);
    const g2 = 2 * Math.hypot(g[2]!, g[5]!);
    const m = 0.5 * (a + b);
    const gm = Math.hypot(g[0]! + m * (g[1]! + m * g[2]!), g[3]! + m * (g[4]! + m * g[5]!));
    const low = gm - (g1 * (b - a)) / 2;
    if (!(low > 0)) return Number.POSITIVE_INFINITY;
    const r = g1 / low;
    return p2 + Math.abs(this.d) * (g2 / low + 3 * r * r);
  }
}

const footScratch = new Float64Array(2);
const footDir = new Float64Array(2);
