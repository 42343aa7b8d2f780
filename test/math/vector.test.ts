import { describe, expect, test } from 'vitest';
import {
  cross3,
  dot3,
  hypot2,
  leastAlignedNormal,
  norm,
  norm3,
  normalize3,
  sumSquaresNorm,
} from '../../src/math/vector.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

describe('3-vectors', () => {
  test('dot, cross, norm and normalize at offsets', () => {
    expect(dot3([9, 1, 2, 3], 1, [4, 5, 6], 0)).toBe(32);
    expect(Array.from(cross3(new Float64Array(4), 1, [1, 0, 0], 0, [0, 1, 0], 0))).toEqual([0, 0, 0, 1]);
    expect(norm3([2, 3, 6])).toBe(7);
    expect(norm3([0, 2, 3, 6], 1)).toBe(7);
    const v = Float64Array.of(0, 3, 4);
    expect(normalize3(v)).toBe(5);
    expect(Array.from(v)).toEqual([0, 0.6, 0.8]);
    const zero = new Float64Array(3);
    expect(normalize3(zero)).toBe(0);
    expect(Array.from(zero)).toEqual([0, 0, 0]);
  });

  test('cross3 may write over an input', () => {
    const a = Float64Array.of(1, 2, 3);
    cross3(a, 0, a, 0, [4, 5, 6], 0);
    expect(Array.from(a)).toEqual([2 * 6 - 3 * 5, 3 * 4 - 1 * 6, 1 * 5 - 2 * 4]);
  });

  test('leastAlignedNormal is a unit vector orthogonal to t, from the least aligned axis', () => {
    expect(Array.from(leastAlignedNormal(new Float64Array(3), 0, [0, 0, 1], 0))).toEqual([1, 0, 0]);
    withSeed(SEED, () => {
      const r = rng(SEED);
      const out = new Float64Array(3);
      for (let j = 0; j < 200; j++) {
        const t = Float64Array.of(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
        normalize3(t);
        leastAlignedNormal(out, 0, t, 0);
        // A few roundings of unit-sized numbers.
        expect(Math.abs(dot3(out, 0, t, 0))).toBeLessThan(8 * Number.EPSILON);
        expect(Math.abs(norm3(out) - 1)).toBeLessThan(4 * Number.EPSILON);
      }
    });
  });
});

describe('norms in any dimension', () => {
  test('norm is scaled: no overflow or underflow; sumSquaresNorm is the plain formula', () => {
    // Powers of two keep the inputs and the answer exact.
    expect(norm(Float64Array.of(3 * 2 ** 600, 4 * 2 ** 600), 0, 2)).toBe(5 * 2 ** 600);
    expect(norm(Float64Array.of(9, 3 * 2 ** -600, 4 * 2 ** -600), 1, 2)).toBe(5 * 2 ** -600);
    expect(norm([0, 0, 0], 0, 3)).toBe(0);
    expect(sumSquaresNorm([0, 3, 4], 1, 2)).toBe(5);
    expect(sumSquaresNorm([3e200, 4e200], 0, 2)).toBe(Number.POSITIVE_INFINITY);
  });

  test('norm agrees with Math.hypot to 2 ulps, sumSquaresNorm with the plain sum exactly', () => {
    withSeed(SEED, () => {
      const r = rng(SEED);
      for (let j = 0; j < 500; j++) {
        const d = r.int(1, 6);
        const v = Array.from({ length: d }, () => r.uniform(-1, 1) * 10 ** r.int(-5, 5));
        const h = Math.hypot(...v);
        expect(Math.abs(norm(v, 0, d) - h)).toBeLessThanOrEqual(2 * Number.EPSILON * h);
        let s = 0;
        for (const x of v) s += x * x;
        expect(sumSquaresNorm(v, 0, d)).toBe(Math.sqrt(s));
      }
    });
  });

  test('hypot2: the plain formula in range, Math.hypot outside it', () => {
    expect(hypot2(3, 4)).toBe(5);
    expect(hypot2(0, 0)).toBe(0);
    expect(hypot2(3 * 2 ** 600, 4 * 2 ** 600)).toBe(5 * 2 ** 600);
    expect(hypot2(3 * 2 ** -600, 4 * 2 ** -600)).toBe(5 * 2 ** -600);
    expect(hypot2(-3, 4)).toBe(5);
  });
});
