import { describe, expect, it } from 'vitest';
import { createSplineData, evaluate, type SplineData } from '../../src/core/spline-data.ts';
import { affineData, svgMatrixData } from '../../src/path/affine.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

function randomData(seed: number, dimension: number, closed: boolean): SplineData {
  const r = rng(seed);
  const count = r.int(2, 7);
  const knots = new Float64Array(closed ? count + 1 : count);
  for (let i = 1; i < knots.length; i++) knots[i] = knots[i - 1]! + r.uniform(0.1, 3);
  const fill = (length: number) => Float64Array.from({ length }, () => r.uniform(-10, 10));
  return createSplineData(
    dimension,
    closed,
    knots,
    fill(count * dimension),
    fill(count * dimension),
    fill(count * dimension),
  );
}

describe('affineData', () => {
  it('maps every point by A·x + b and every derivative by A (seeded, 1-D to 4-D, open and closed)', () => {
    const seed = SEED;
    withSeed(seed, () => {
      const r = rng(seed);
      for (let trial = 0; trial < 200; trial++) {
        const n = r.int(1, 4);
        const data = randomData(seed + trial, n, r.next() < 0.5);
        const A = Float64Array.from({ length: n * n }, () => r.uniform(-2, 2));
        const b = Float64Array.from({ length: n }, () => r.uniform(-5, 5));
        const image = affineData(data, A, b);
        expect(image.knots).toEqual(data.knots);
        const uN = data.knots[data.knots.length - 1]!;
        // Both sides are sums of a few products of numbers ≤ S in magnitude (S bounds |A|·|coefficients| + |b|):
        // each rounds ≲ 16 times at ε·S, so 1e-13·S is a bound with a margin of ~30.
        let S = 0;
        for (const c of data.coefficients) S = Math.max(S, Math.abs(c));
        S = S * n * 2 + 5;
        for (let j = 0; j <= 20; j++) {
          const u = (uN * j) / 20;
          for (let order = 0; order <= 3; order++) {
            const p = evaluate(data, u, order, new Float64Array(n));
            const q = evaluate(image, u, order, new Float64Array(n));
            for (let row = 0; row < n; row++) {
              let expected = order === 0 ? b[row]! : 0;
              for (let c = 0; c < n; c++) expected += A[row * n + c]! * p[c]!;
              expect(Math.abs(q[row]! - expected), `u ${u} order ${order} row ${row}`).toBeLessThanOrEqual(
                1e-13 * S * 10 ** order,
              );
            }
          }
        }
      }
    });
  });

  it('is exact where the arithmetic is: a quarter turn and an integer shift of integer data', () => {
    const data = createSplineData(
      2,
      false,
      Float64Array.of(0, 1, 3),
      Float64Array.of(0, 0, 4, 1, 6, -2),
      Float64Array.of(1, 2, 3, 0, -1, 5),
      Float64Array.of(2, 1, 3, 0, -4, 5),
    );
    const turned = svgMatrixData(data, [0, 1, -1, 0, 7, -3]); // x′ = −y + 7, y′ = x − 3
    expect(Array.from(turned.points)).toEqual([7, -3, 6, 1, 9, 3]);
    expect(Array.from(turned.inTangents)).toEqual([-2, 1, 0, 3, -5, -1]);
    expect(Array.from(turned.outTangents)).toEqual([-1, 2, 0, 3, -5, -4]);
  });

  it('names the argument, the index and the value of bad input', () => {
    const data = randomData(1, 2, false);
    expect(() => affineData(data, [1, 0, 0], [0, 0])).toThrow(/linear must hold 4 numbers/);
    expect(() => affineData(data, [1, 0, Number.NaN, 1], [0, 0])).toThrow(
      /linear\[2\] must be a finite number, got NaN/,
    );
    expect(() => svgMatrixData(randomData(1, 3, false), [1, 0, 0, 1, 0, 0])).toThrow(/2-D splines, got dimension 3/);
    expect(() => svgMatrixData(data, [1e308, 0, 0, 1e308, 0, 0])).toThrow(RangeError);
  });
});
