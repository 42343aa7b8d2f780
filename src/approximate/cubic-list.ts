/**
 * A growable list of planar cubics in Hermite form (8 numbers each, as `Cubic` in certify.ts), and its conversion to
 * spline data: knots 0, 1, 2, … (so a tangent per unit of u is the cubic's R), points at the piece ends, in/out
 * tangents from R1/R0, so G0 joins stay G0.
 * @module
 */
import { describe } from '../base/validate.ts';
import { createSplineData, type SplineData } from '../core/spline-data.ts';

/**
 * The most cubics one approximation call may produce, 10⁶ (every function of this folder): beyond it a RangeError
 * names the tolerance, before more memory is taken.
 */
export const MAX_APPROXIMATION_SEGMENTS = 1_000_000;

/** A growable flat list of cubics [P0x, P0y, P1x, P1y, R0x, R0y, R1x, R1y]. */
export class CubicList {
  data = new Float64Array(64);
  count = 0;

  /** Appends one cubic (8 numbers from `a` at `offset`). */
  push(a: ArrayLike<number>, offset = 0): void {
    if (this.count >= MAX_APPROXIMATION_SEGMENTS) {
      throw new RangeError(
        `the result would exceed ${MAX_APPROXIMATION_SEGMENTS} segments (MAX_APPROXIMATION_SEGMENTS); use a larger tolerance`,
      );
    }
    if ((this.count + 1) * 8 > this.data.length) {
      const grown = new Float64Array(this.data.length * 2);
      grown.set(this.data);
      this.data = grown;
    }
    const o = this.count * 8;
    for (let j = 0; j < 8; j++) this.data[o + j] = a[offset + j]!;
    this.count++;
  }

  /** Appends a straight segment from (x0, y0) to (x1, y1) (tangents the chord: the exact line, uniform speed). */
  line(x0: number, y0: number, x1: number, y1: number): void {
    this.push([x0, y0, x1, y1, x1 - x0, y1 - y0, x1 - x0, y1 - y0]);
  }

  /** The end point of the last cubic (x, y). */
  lastX(): number {
    return this.data[(this.count - 1) * 8 + 2]!;
  }
  lastY(): number {
    return this.data[(this.count - 1) * 8 + 3]!;
  }
}

/**
 * Spline data of cubics `from` … `to − 1` of `list` (or of several ranges, in order), joined end to start: the knot
 * between two cubics takes the first one's end point. Closed: the last end point is dropped (it is the first start
 * point up to rounding) and the closing segment runs back to point 0.
 */
export function cubicsToSplineData(
  list: CubicList,
  ranges: readonly (readonly [number, number])[],
  closed: boolean,
): SplineData {
  let total = 0;
  for (const [a, b] of ranges) total += b - a;
  if (total < 1) throw new RangeError(`an approximation produced no segment, got ${describe(total)}`);
  const count = closed ? total : total + 1;
  const points = new Float64Array(count * 2);
  const ins = new Float64Array(count * 2);
  const outs = new Float64Array(count * 2);
  const knots = new Float64Array(closed ? count + 1 : count);
  for (let i = 0; i < knots.length; i++) knots[i] = i;
  const d = list.data;
  let i = 0;
  for (const [a, b] of ranges) {
    for (let c = a; c < b; c++, i++) {
      const o = c * 8;
      if (i === 0) {
        points[0] = d[o]!;
        points[1] = d[o + 1]!;
      }
      outs[2 * i] = d[o + 4]!;
      outs[2 * i + 1] = d[o + 5]!;
      const next = closed && i === total - 1 ? 0 : i + 1;
      if (next !== 0) {
        points[2 * next] = d[o + 2]!;
        points[2 * next + 1] = d[o + 3]!;
      }
      ins[2 * next] = d[o + 6]!;
      ins[2 * next + 1] = d[o + 7]!;
    }
  }
  if (!closed) {
    ins[0] = outs[0]!;
    ins[1] = outs[1]!;
    outs[2 * total] = ins[2 * total]!;
    outs[2 * total + 1] = ins[2 * total + 1]!;
  }
  return createSplineData(2, closed, knots, points, ins, outs);
}
