import { describe, expect, test } from 'vitest';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import { solveWeightedTime } from '../../src/animation/weighted.ts';
import { randomTimes } from '../support/animation.ts';
import { assertClose } from '../support/assert.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

describe("tangentMode 'weighted' (Unity weighted keys, docs/formulas.md F16)", () => {
  test('weights of ⅓ equal the Hermite track: value, velocity and acceleration', () =>
    withSeed(SEED, () => {
      const r = rng(SEED);
      for (let run = 0; run < 40; run++) {
        const n = r.int(2, 8);
        const times = randomTimes(r, n, 0.1, 2);
        const values = r.points(n, 2, -10, 10);
        const inTangents = r.points(n, 2, -20, 20);
        const outTangents = r.points(n, 2, -20, 20);
        const hermite = new KeyframeTrack({ times, values, inTangents, outTangents });
        const weighted = new KeyframeTrack({
          times,
          values,
          inTangents,
          outTangents,
          tangentMode: 'weighted',
          inWeights: 1 / 3,
          outWeights: 1 / 3,
        });
        for (let s = 0; s < 50; s++) {
          const x = r.uniform(times[0]!, times[n - 1]!);
          // ⅓ makes the time cubic X(u) = u exactly (its power coefficients round to 1, 0, 0), so the two paths
          // differ only in how the cubic is evaluated (Bernstein vs power basis): a few ulps of the ~1e3 terms.
          for (const order of [0, 1, 2]) {
            const f = (t: KeyframeTrack) =>
              order === 0 ? t.value(x) : order === 1 ? t.velocity(x) : t.acceleration(x);
            const a = f(weighted);
            const b = f(hermite);
            for (let k = 0; k < 2; k++) assertClose(a[k]!, b[k]!, { abs: 1e-10, rel: 1e-11 }, `order ${order} at ${x}`);
          }
        }
      }
    }));

  test('the time cubic is solved exactly: X(u) = x to a few ulps, for weights anywhere in [0, 1]', () => {
    const r = rng(SEED + 1);
    for (let i = 0; i < 5000; i++) {
      const wo = r.next() < 0.1 ? 0 : r.next() < 0.1 ? 1 : r.next();
      const wi = r.next() < 0.1 ? 0 : r.next() < 0.1 ? 1 : r.next();
      const x = r.next();
      const u = solveWeightedTime(x, wo, wi);
      const X = 3 * (1 - u) * (1 - u) * u * wo + 3 * (1 - u) * u * u * (1 - wi) + u * u * u;
      // Evaluating X in floating point (power form in the solver, Bernstein here) errs by up to 2·3·ε·Σ|c_j| with
      // Σ|c_j| ≤ 3 + 9 + 4 = 16 for weights in [0, 1], i.e. ≤ 2.2e-14; a solver stopping at 1e-10 would miss by 1e-10.
      // Where X′ = 0 (zero weights at u ≈ 0 or 1, both weights 1 at u = ½) u is determined only to √ε, but X(u) is
      // still within that rounding of x.
      assertClose(X, x, { abs: 2.2e-14 }, `X(u) for w = ${wo}, ${wi}`);
    }
    expect(solveWeightedTime(0.3, 1 / 3, 1 / 3)).toBe(0.3);
  });

  test('the track equals the (time, value) Bézier at its own parameter (no root solving in the oracle)', () => {
    const r = rng(SEED + 2);
    for (let run = 0; run < 200; run++) {
      const [t0, h] = [r.uniform(-1, 1), r.uniform(0.2, 3)];
      const [y0, y3, s0, s1] = [r.uniform(-5, 5), r.uniform(-5, 5), r.uniform(-9, 9), r.uniform(-9, 9)];
      const [wo, wi] = [r.uniform(0, 1), r.uniform(0, 1)];
      const t = new KeyframeTrack({
        times: [t0, t0 + h],
        values: [y0, y3],
        inTangents: [s0, s1],
        outTangents: [s0, s1],
        tangentMode: 'weighted',
        outWeights: [wo, 0.5],
        inWeights: [0.5, wi],
      });
      const u = r.next();
      const b = (p0: number, p1: number, p2: number, p3: number) =>
        (1 - u) ** 3 * p0 + 3 * (1 - u) ** 2 * u * p1 + 3 * (1 - u) * u * u * p2 + u ** 3 * p3;
      const X = b(0, wo, 1 - wi, 1);
      const Y = b(y0, y0 + h * s0 * wo, y3 - h * s1 * wi, y3);
      // Solving X back for u amplifies rounding by 1/X′(u), which is large only near zero-speed points: the value
      // error is |Y′/X′|·1e-16, bounded here by 1e-9 except when X′ < 1e-6 (skipped; measure zero).
      const dX = 3 * ((1 - u) ** 2 * wo + 2 * u * (1 - u) * (1 - wi - wo) + u * u * wi);
      if (dX < 1e-6) continue;
      assertClose(t.value(t0 + h * X)[0]!, Y, { abs: 1e-9 }, `u = ${u}`);
    }
  });

  test('zero weights at both ends give the straight line (Unity: weight 0 → linear)', () => {
    const t = new KeyframeTrack({
      times: [1, 3],
      values: [2, 6],
      inTangents: [100, -100],
      outTangents: [100, -100],
      tangentMode: 'weighted',
      inWeights: 0,
      outWeights: 0,
    });
    for (const x of [1, 1.25, 2, 2.9, 3]) {
      assertClose(t.value(x)[0]!, 2 + 2 * (x - 1), { abs: 1e-14 }, `value at ${x}`);
      assertClose(t.velocity(x)[0]!, 2, { abs: 1e-12 }, `velocity at ${x}`);
      assertClose(t.acceleration(x)[0]!, 0, { abs: 1e-9 }, `acceleration at ${x}`);
    }
  });

  test('a zero weight at a key gives the chord slope to the opposite handle there, never NaN', () => {
    // w⁺ = 0 at key 0: the curve leaves along the chord to the handle (1 − w⁻, y3 − s1·h·w⁻), slope (y2 − y0)/((1 − w⁻)h).
    const t = new KeyframeTrack({
      times: [0, 2],
      values: [0, 1],
      inTangents: [5, 3],
      outTangents: [5, 3],
      tangentMode: 'weighted',
      outWeights: [0, 1 / 3],
      inWeights: [1 / 3, 0.25],
    });
    const y2 = 1 - 3 * 2 * 0.25;
    assertClose(t.velocity(0)[0]!, y2 / (0.75 * 2), { abs: 1e-14 }, 'limit velocity');
    // One-sided difference: the curve is y ≈ v·x + c·x^{3/2} near the key, so the quotient errs by ~√e.
    const e = 1e-10;
    assertClose((t.value(e)[0]! - t.value(0)[0]!) / e, t.velocity(0)[0]!, { abs: 1e-4 }, 'finite difference');
    expect(Math.abs(t.acceleration(0)[0]!)).toBe(Number.POSITIVE_INFINITY);
  });

  test('no evaluation returns NaN for extreme weights (0, 1, ⅓, mixed), at keys, between them and outside', () => {
    const r = rng(SEED + 4);
    const pick = () => [0, 1, 1 / 3, r.next()][r.int(0, 3)]!;
    for (let run = 0; run < 200; run++) {
      const n = r.int(2, 5);
      const times = randomTimes(r, n);
      const t = new KeyframeTrack({
        times,
        values: times.map(() => r.uniform(-3, 3)),
        tangentMode: 'weighted',
        inWeights: times.map(pick),
        outWeights: times.map(pick),
        wrap: 'linear',
      });
      const probes = [
        ...times,
        ...times.slice(1).map((x, i) => 0.5 * (x + times[i]!)),
        times[0]! - 1,
        times[n - 1]! + 1,
      ];
      for (const x of probes) {
        expect(Number.isNaN(t.value(x)[0])).toBe(false);
        expect(Number.isNaN(t.velocity(x)[0])).toBe(false);
        expect(Number.isNaN(t.acceleration(x)[0])).toBe(false);
      }
    }
  });
});
