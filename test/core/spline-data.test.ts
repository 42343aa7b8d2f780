// The segment search of src/core/spline-data.ts: locateNear (the hinted search behind the batch measures) against
// locate, and sampleAt against evaluate.
import { describe, expect, it } from 'vitest';
import { evaluate, type Location, locate, locateNear, sampleAt } from '../../src/core/spline-data.ts';
import { CURVATURE_SPLINES, degenerateSpline, shuffled, sortedParameters } from '../support/random-splines.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

describe('locateNear', () => {
  // One of the slowest unit tests, 0.8–1.1 s of CPU alone (vite.config.ts sets the unit timeout from them).
  it('gives locate’s segment and t bit for bit, from any hint (valid or not)', () => {
    const r = rng(SEED ^ 0x51ed);
    withSeed(SEED, () => {
      for (let trial = 0; trial < 40; trial++) {
        const data = degenerateSpline(r, 2, trial % 2 === 1, CURVATURE_SPLINES);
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
