import { describe, expect, it } from 'vitest';
import type { SplineData } from '../../src/core/spline-data.ts';
import { HermiteSpline } from '../../src/index.ts';
import { curvature, curvatures } from '../../src/measure/curvature.ts';
import { dataOf } from '../../src/spline.ts';
import { PARABOLA, splineOf } from '../support/oracles.ts';
import { CURVATURE_SPLINES, degenerateSpline, shuffled, sortedParameters } from '../support/random-splines.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

/** Random points and tangents, some zero tangents (cusps at knots) and repeated points (zero-length segments). */
const randomSpline = (r: Rng, dimension: number, closed: boolean): SplineData =>
  degenerateSpline(r, dimension, closed, CURVATURE_SPLINES);

function expectBitIdentical(data: SplineData, us: readonly number[], what: string): void {
  const batch = curvatures(data, us);
  for (let j = 0; j < us.length; j++) {
    const single = curvature(data, us[j]!);
    expect(Object.is(batch[j], single), `${what}: κ(${us[j]}) = ${batch[j]} vs ${single}`).toBe(true);
    expect(Number.isNaN(batch[j]), `${what}: never NaN`).toBe(false);
  }
}

describe('curvatures', () => {
  it('equals curvature(u) bit for bit: random splines 1-D … 4-D, open and closed, sorted and unsorted', () => {
    const r = rng(SEED);
    withSeed(SEED, () => {
      for (let trial = 0; trial < 80; trial++) {
        const dimension = 1 + (trial % 4);
        const closed = trial % 2 === 1;
        const data = randomSpline(r, dimension, closed);
        const us = sortedParameters(r, data);
        const what = `trial ${trial} (${dimension}-D, ${closed ? 'closed' : 'open'})`;
        expectBitIdentical(data, us, `${what}, sorted`);
        expectBitIdentical(data, us.slice().reverse(), `${what}, descending`);
        expectBitIdentical(data, shuffled(r, us), `${what}, shuffled`);
      }
    });
  });

  it('zero speed: 0 where the curve is locally straight, +∞ at a cusp, as curvature gives them', () => {
    const data = dataOf(
      new HermiteSpline({
        points: [
          [0, 0],
          [1, 1],
          [1, 1],
          [2, 0],
        ],
        tangents: [
          [1, 2],
          [0, 0],
          [0, 0],
          [1, -2],
        ],
      }),
    );
    const us = [0, 0.5, 1, 1.5, 2, 2.5, 3];
    const k = curvatures(data, us);
    expect(k[2]).toBe(0); // the zero-length segment starts at u = 1
    expect(k[4]).toBe(Number.POSITIVE_INFINITY); // a cusp at u = 2
    expectBitIdentical(data, us, 'zero speed');
  });

  it('the parabola (t, t²): 2/(1 + 4t²)^{3/2}; the facade agrees and writes into `out`', () => {
    const spline = splineOf(PARABOLA);
    const out = new Float64Array(4).fill(-1);
    expect(spline.curvatures([0, 0.5, 1], out)).toBe(out);
    expect(out[0]).toBe(2);
    expect(out[1]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(out[2]).toBeCloseTo(2 / 5 ** 1.5, 15);
    expect(out[3]).toBe(-1);
    expect(Array.from(spline.curvatures([0.5, 0]))).toEqual([spline.curvature(0.5), spline.curvature(0)]);
    expect(spline.curvatures([]).length).toBe(0);
  });

  it('rejects bad input naming the argument, the index and the value, before writing anything', () => {
    const spline = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 2],
        [3, 1],
      ],
      { method: 'catmull-rom' },
    );
    const out = new Float64Array(3).fill(9);
    expect(() => spline.curvatures([0, Number.NaN, 1], out)).toThrow(/us\[1\].*NaN/);
    expect(() => spline.curvatures([0, Number.NEGATIVE_INFINITY], out)).toThrow(RangeError);
    expect(() => spline.curvatures([0, '1' as unknown as number], out)).toThrow(TypeError);
    expect(() => spline.curvatures(3 as unknown as number[])).toThrow(/us/);
    expect(() => spline.curvatures([0, 1], new Float64Array(1))).toThrow(/out/);
    expect(Array.from(out)).toEqual([9, 9, 9]);
  });
});
