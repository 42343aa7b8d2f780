import { describe, expect, it } from 'vitest';
import { evaluate, type Location, locate, locateNear, type SplineData, sampleAt } from '../../src/core/spline-data.ts';
import { HermiteSpline } from '../../src/index.ts';
import { curvature, curvatures } from '../../src/measure/curvature.ts';
import { dataOf } from '../../src/spline.ts';
import { PARABOLA, splineOf } from '../support/oracles.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

/** Random points and tangents, some zero tangents (cusps at knots) and repeated points (zero-length segments). */
function randomSpline(r: Rng, dimension: number, closed: boolean): SplineData {
  const n = r.int(2, 15);
  const points: number[][] = [];
  const tangents: number[][] = [];
  const zero = Array.from({ length: dimension }, () => 0);
  for (let i = 0; i < n; i++) {
    const p = Array.from({ length: dimension }, () => r.uniform(-1, 1));
    points.push(p);
    tangents.push(r.next() < 0.2 ? zero : Array.from({ length: dimension }, () => r.uniform(-3, 3)));
    if (r.next() < 0.15) {
      points.push(p.slice());
      tangents[tangents.length - 1] = zero;
      tangents.push(zero);
    }
  }
  const knots = [0];
  for (let i = 1; i < points.length + (closed ? 1 : 0); i++) knots.push(knots[i - 1]! + r.uniform(0.1, 2));
  return dataOf(new HermiteSpline({ points, tangents, knots, closed }));
}

/** Parameters over and beyond the domain, every knot exactly, and a few repeats; sorted. */
function sortedParameters(r: Rng, data: SplineData): number[] {
  const { knots } = data;
  const u0 = knots[0]!;
  const uN = knots[knots.length - 1]!;
  const us = Array.from(knots);
  for (let j = 0; j < 60; j++) us.push(u0 + r.uniform(-0.3, 1.3) * (uN - u0));
  us.push(u0 - 5 * (uN - u0), uN + 7.5 * (uN - u0), knots[1]!, knots[1]!);
  return us.sort((a, b) => a - b);
}

function shuffled(r: Rng, us: readonly number[]): number[] {
  const a = us.slice();
  for (let i = a.length - 1; i > 0; i--) {
    const j = r.int(0, i);
    [a[i], a[j]] = [a[j]!, a[i]!];
  }
  return a;
}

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

describe('locateNear', () => {
  it('gives locate’s segment and t bit for bit, from any hint (valid or not)', () => {
    const r = rng(SEED ^ 0x51ed);
    withSeed(SEED, () => {
      for (let trial = 0; trial < 40; trial++) {
        const data = randomSpline(r, 2, trial % 2 === 1);
        const last = data.knots.length - 1;
        const us = sortedParameters(r, data);
        const near: Location = { segment: 0, t: 0 };
        for (const u of shuffled(r, us).concat(us)) {
          const want = locate(data, u);
          for (const hint of [near.segment, 0, last - 1, r.int(-2, last + 2), Number.NaN]) {
            const got = locateNear(data, u, hint, { segment: -1, t: Number.NaN });
            expect(got.segment, `u ${u} hint ${hint}`).toBe(want.segment);
            expect(Object.is(got.t, want.t), `t at u ${u} hint ${hint}`).toBe(true);
          }
          locateNear(data, u, near.segment, near);
        }
        // sampleAt, hinted now, still gives evaluate's values exactly.
        for (const order of [0, 1, 2]) {
          const flat = sampleAt(data, us, order, new Float64Array(2 * us.length));
          for (let j = 0; j < us.length; j++) {
            const p = evaluate(data, us[j]!, order, new Float64Array(2));
            expect([flat[2 * j], flat[2 * j + 1]], `sampleAt order ${order} at ${us[j]}`).toEqual([p[0], p[1]]);
          }
        }
      }
    });
  });
});
