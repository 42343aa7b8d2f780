/**
 * The inverse of arc length inside one segment: a cursor that carries s(t) along incrementally, and the safeguarded
 * Newton solve that the walk of every inverse function runs (`arc-length-walk.ts`).
 * @module
 */
import type { SplineData } from '../core/spline-data.ts';
import { integrateSpeed } from './arc-length-quadrature.ts';
import { speedJet, speedSplits } from './arc-length-speed.ts';

const jet = new Float64Array(3);

/** Most steps of the inverse: bisection alone reaches the resolution of t ∈ [0, 1] in 53. */
const MAX_SOLVE_STEPS = 100;

/**
 * A position t inside one segment with s, the arc length from the segment's start to t, moved incrementally:
 * s(t_new) = s(t_old) + ∫_{t_old}^{t_new} |dP/dt| dt, each increment integrated with an error share proportional to
 * its width (`density` per unit t, length units). `spent` adds up the widths; when it would pass 2 the integral
 * restarts from t = 0, so the accumulated error of s stays ≤ 2·density. (kurbo's `inv_arclen` also integrates
 * increments rather than whole prefixes.)
 */
export class Cursor {
  /** The spline. */
  data!: SplineData;
  /** The spline's sharp speed minima. */
  splits!: Float64Array;
  /** Error allowed per unit t of integrated width (length units). */
  density = 0;
  /** The segment the cursor is in. */
  segment = 0;
  /** Local parameter of the cursor. */
  t = 0;
  /** Arc length from the segment's start to t, within 2·density. */
  s = 0;
  /** Sum of the widths integrated since the last restart. */
  spent = 0;

  /** Binds the cursor to a spline and an error density (one cursor is reused, so nothing is allocated per call). */
  bind(data: SplineData, density: number): this {
    this.data = data;
    this.splits = speedSplits(data);
    this.density = density;
    return this;
  }

  /** Drops the references to the spline, so the module-level cursor does not keep it alive. */
  release(): void {
    this.data = undefined as unknown as SplineData;
    this.splits = undefined as unknown as Float64Array;
  }

  /** Moves to the start of `segment` (s = 0). */
  reset(segment: number): void {
    this.segment = segment;
    this.t = 0;
    this.s = 0;
    this.spent = 0;
  }

  /** Moves to local t and returns the arc length from the segment's start. */
  moveTo(t: number): number {
    const width = Math.abs(t - this.t);
    if (this.spent + width > 2) {
      this.s = integrateSpeed(this.data, this.splits, this.segment, 0, t, this.density * t);
      this.spent = t;
    } else {
      this.s += integrateSpeed(this.data, this.splits, this.segment, this.t, t, this.density * width);
      this.spent += width;
    }
    this.t = t;
    return this.s;
  }
}

/**
 * Solves s(t) = target (arc length from the segment's start, length units) from the cursor's position until
 * |s(t) − target| ≤ tolerance, and returns t, leaving the cursor there.
 *
 * Each step solves the cubic Taylor model of s about t, v·δ + ½v′·δ² + ⅙v″·δ³ = Δ = target − s (v = |dP/dt| and its
 * derivatives, exact): the quadratic model's root nearest t, δ = 2Δ/(v + √(v² + 2v′Δ)) (Δ/v when it has no real
 * root), then one Newton step on the cubic, so a warm start from a nearby sample usually lands within the tolerance
 * at once (error O(v‴·δ⁴)). A step that does not
 * land strictly inside the bracket [lo, hi] (s(lo) < target < s(hi)) is replaced by bisection, which covers zero
 * speed at cusps and overshoot. Stops when the bracket is a few ulps wide, or after 100 steps.
 */
export function solveLength(cursor: Cursor, target: number, tolerance: number): number {
  const { data, segment } = cursor;
  let t = cursor.t;
  let f = cursor.s - target;
  if (Math.abs(f) <= tolerance) return t;
  let lo = f < 0 ? t : 0;
  let hi = f < 0 ? 1 : t;
  for (let step = 0; step < MAX_SOLVE_STEPS; step++) {
    speedJet(data, segment, t, jet);
    const v = jet[0]!;
    const dv = jet[1]!;
    const ddv = jet[2]!;
    const need = -f;
    // Quadratic model first (its root nearest t), then one Newton step on the cubic model.
    const disc = v * v + 2 * dv * need;
    let delta = disc >= 0 ? (2 * need) / (v + Math.sqrt(disc)) : need / v;
    const slope = v + delta * (dv + 0.5 * delta * ddv);
    if (slope > 0) delta -= (delta * (v + delta * (0.5 * dv + (delta * ddv) / 6)) - need) / slope;
    let next = t + delta;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    t = next;
    f = cursor.moveTo(t) - target;
    if (Math.abs(f) <= tolerance) return t;
    if (f < 0) lo = t;
    else hi = t;
    if (hi - lo <= 2 * Number.EPSILON) return t;
  }
  return t;
}
