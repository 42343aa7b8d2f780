/**
 * The arc-length accuracy contract under stress: 2,500 random planar segments at scales 1e-7 … 1e7 (a fifth of them
 * with near-parallel end tangents, which puts roots of x′ + i·y′ near the interval), each measured whole and over a
 * random sub-interval at five accuracies from 1e-13 to 1e-3 of its length: 25,000 (segment, accuracy) pairs, none
 * may miss. The reference is independent of the library's quadrature (test/support/reference-length.ts): GL-20 on a
 * geometric grading (50 halvings) towards both ends of every piece, split at the minima of |P′|.
 * Heavy: measured alone (one worker) it takes 4.0–4.6 s of CPU time (15–20 s on the busy 2-core machine of issue 11,
 * 25 s in `npm test` beside two CPU-bound processes), the slowest test of the suite: the heavy project's timeout in
 * vite.config.ts is set from it.
 */
import { expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { segmentLength, splineLength } from '../../src/measure/arc-length.ts';
import { NOISE_FLOOR } from '../../src/measure/arc-length-quadrature.ts';
import { dataOf } from '../../src/spline.ts';
import { refSegment } from '../support/reference-length.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

test(`25,000 random (segment, accuracy) pairs meet the accuracy (seed ${SEED})`, () => {
  withSeed(SEED, () => {
    const r = rng(SEED);
    let pairs = 0;
    let worst = 0;
    for (let i = 0; i < 2500; i++) {
      const v = (lo: number, hi: number) => [r.uniform(lo, hi), r.uniform(lo, hi)];
      const scale = 10 ** r.uniform(-7, 7);
      const [p0, r0, p1, r1] = [v(-1, 1), v(-3, 3), v(-1, 1), v(-3, 3)] as [number[], number[], number[], number[]];
      if (i % 5 === 0) {
        r1[0] = r0[0]! * r.uniform(-2, 2);
        r1[1] = (r0[1]! * r1[0]) / (r0[0] || 1);
      }
      const s = (p: number[]) => p.map((x) => x * scale);
      const data = dataOf(new HermiteSpline({ points: [s(p0), s(p1)], tangents: [s(r0), s(r1)], knots: [0, 1] }));
      const truth = refSegment(data, 0, 0, 1, 20, 50);
      const [t0, t1] = [r.uniform(0, 0.5), r.uniform(0.5, 1)];
      const part = refSegment(data, 0, t0, t1, 20, 50);
      for (let j = 0; j < 5; j++) {
        // The contract: |error| ≤ accuracy + the rounding floor NOISE_FLOOR · length.
        const accuracy = 10 ** r.uniform(-13, -3) * truth;
        const allowed = accuracy + NOISE_FLOOR * truth;
        const whole = Math.abs(splineLength(data, accuracy) - truth);
        const sub = Math.abs(segmentLength(data, 0, t0, t1, accuracy) - part);
        const where = `segment ${i} (scale ${scale}), accuracy ${accuracy / truth} of the length`;
        expect(whole, where).toBeLessThanOrEqual(allowed);
        expect(sub, `${where}, over [${t0}, ${t1}]`).toBeLessThanOrEqual(allowed);
        pairs += 2;
        worst = Math.max(worst, whole / allowed, sub / allowed);
      }
    }
    expect(pairs).toBe(25000);
    // Measured worst ≈ 0.007 of the allowed error: the a-priori bound is pessimistic, as it must be.
    expect(worst).toBeLessThan(1);
  });
});
