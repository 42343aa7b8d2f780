/**
 * Circular arcs as certified cubics (round joins and caps; docs/approximation.md §5): the arc is split into n equal
 * parts, each the standard Hermite arc (end tangents h·4·tan(Δ/4) along the circle, Δ the part's angle), and each
 * part is certified against the circle T(τ) = C + h·(cos τ, sin τ), whose |T″| = h; n doubles until all pass.
 * @module
 */
import { describe } from '../base/validate.ts';
import { type Cubic, certify, type Target } from './certify.ts';
import type { CubicList } from './cubic-list.ts';

class CircleTarget implements Target {
  constructor(
    readonly cx: number,
    readonly cy: number,
    readonly r: number,
  ) {}
  point(tau: number, out: Float64Array): void {
    out[0] = this.cx + this.r * Math.cos(tau);
    out[1] = this.cy + this.r * Math.sin(tau);
  }
  foot(qx: number, qy: number, guess: number, lo: number, hi: number): number {
    const angle = Math.atan2(qy - this.cy, qx - this.cx);
    let delta = angle - guess;
    delta -= 2 * Math.PI * Math.round(delta / (2 * Math.PI));
    return Math.min(hi, Math.max(lo, guess + delta));
  }
  bound2(): number {
    return this.r;
  }
}

/**
 * Appends the arc of radius r around (cx, cy) from angle a0 to a1 (either order: a1 < a0 runs clockwise), exactly
 * from the point `start` to `end` at its ends (the caller's offset end points, on the circle up to rounding).
 * @returns the largest certified bound.
 */
export function appendArc(
  list: CubicList,
  cx: number,
  cy: number,
  r: number,
  a0: number,
  a1: number,
  tol: number,
  start: readonly [number, number],
  end: readonly [number, number],
): number {
  const target = new CircleTarget(cx, cy, r);
  const sweep = a1 - a0;
  for (let n = Math.max(1, Math.ceil(Math.abs(sweep) / (Math.PI / 2))); n <= 1 << 20; n *= 2) {
    const pieces: Cubic[] = [];
    let worst = 0;
    for (let k = 0; k < n && worst <= tol; k++) {
      const t0 = a0 + (sweep * k) / n;
      const t1 = a0 + (sweep * (k + 1)) / n;
      const len = 4 * r * Math.tan((t1 - t0) / 4);
      const a: Cubic = new Float64Array(8);
      if (k === 0) {
        a[0] = start[0];
        a[1] = start[1];
      } else target.point(t0, a);
      const e = new Float64Array(2);
      if (k === n - 1) {
        e[0] = end[0];
        e[1] = end[1];
      } else target.point(t1, e);
      a[2] = e[0]!;
      a[3] = e[1]!;
      a[4] = -len * Math.sin(t0);
      a[5] = len * Math.cos(t0);
      a[6] = -len * Math.sin(t1);
      a[7] = len * Math.cos(t1);
      const b = certify(a, target, t0, t1, [], tol);
      worst = Math.max(worst, b);
      pieces.push(a);
    }
    if (worst <= tol) {
      for (const a of pieces) list.push(a);
      return worst;
    }
  }
  throw new RangeError(`cannot certify an arc of radius ${describe(r)} to tolerance ${describe(tol)}`);
}
