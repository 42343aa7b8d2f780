import { describe, expect, it } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { SHARP_MINIMUM, speedSplits } from '../../src/measure/arc-length-speed.ts';
import { dataOf } from '../../src/spline.ts';
import { rng, withSeed } from '../support/rng.ts';

/** |dP/dt|² of segment s at t, from the power coefficients. */
function squaredSpeed(c: Float64Array, d: number, s: number, t: number): number {
  let q = 0;
  for (let k = 0, j = 4 * s * d; k < d; k++, j += 4) {
    const v = c[j + 1]! + t * (2 * c[j + 2]! + 3 * t * c[j + 3]!);
    q += v * v;
  }
  return q;
}

describe('speedSplits (sharp speed minima, with the Bernstein test that skips the root search)', () => {
  it('a segment left without a split has no sharp minimum on a dense grid; every split is a sharp minimum', () => {
    const r = rng(19);
    withSeed(r.seed, () => {
      let skipped = 0;
      let split = 0;
      for (let trial = 0; trial < 12; trial++) {
        const d = trial % 3 === 2 ? 3 : 2;
        const scale = 10 ** r.int(-7, 7);
        const spline = HermiteSpline.interpolate(r.points(40, d, 0, scale), {
          method: trial % 2 ? 'catmull-rom' : 'natural',
        });
        const data = dataOf(spline);
        const splits = speedSplits(data);
        const c = data.coefficients;
        for (let s = 0; s < splits.length / 2; s++) {
          // A grid of 2048 steps brackets every interior minimum of the quartic Q to 1/2048 in t.
          const n = 2048;
          let max = 0;
          const q = new Float64Array(n + 1);
          for (let i = 0; i <= n; i++) {
            q[i] = squaredSpeed(c, d, s, i / n);
            max = Math.max(max, q[i]!);
          }
          if (Number.isNaN(splits[2 * s]!)) {
            skipped++;
            // No grid minimum far below the sharp threshold: a missed sharp minimum would sit at least this deep
            // (the grid value next to a minimum exceeds it by O(Q″/2048²), far less than the 0.5 factor of slack).
            for (let i = 1; i < n; i++) {
              if (q[i]! <= q[i - 1]! && q[i]! <= q[i + 1]!) {
                expect(q[i]!, `segment ${s}, t ≈ ${i / n}`).toBeGreaterThan(0.5 * SHARP_MINIMUM * max);
              }
            }
          } else {
            split++;
            const t = splits[2 * s]!;
            expect(squaredSpeed(c, d, s, t)).toBeLessThanOrEqual(SHARP_MINIMUM * max * (1 + 1e-9));
          }
        }
      }
      // Both kinds occur, so neither branch is vacuous.
      expect(skipped).toBeGreaterThan(50);
      expect(split).toBeGreaterThan(10);
    });
  });
});
