// src/core/spline-data.ts: locateNear (the hinted search behind the batch measures) against
// locate, and sampleAt against evaluate; segmentJet and segmentBezier against the evaluator and the public conversions.
import { describe, expect, it, test } from 'vitest';
import { drawTo, type PathSink } from '../../src/core/path-sink.ts';
import { hermiteToBezier } from '../../src/core/segment.ts';
import {
  evaluate,
  evaluateSegment,
  type Location,
  locate,
  locateNear,
  sampleAt,
  segmentBezier,
  segmentCountOf,
  segmentJet,
} from '../../src/core/spline-data.ts';
import { dataOf, HermiteSpline } from '../../src/spline.ts';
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

/** A random spline with random (non-uniform) knots and different in/out tangents. */
function randomSpline(seed: number, n: number, d: number, closed: boolean, uniform: boolean): HermiteSpline {
  const r = rng(seed);
  const count = closed ? n + 1 : n;
  const knots = [0];
  for (let i = 1; i < count; i++) knots.push(knots[i - 1]! + (uniform ? 1 : r.uniform(0.1, 3)));
  return new HermiteSpline({
    points: r.points(n, d, -5, 5),
    inTangents: r.points(n, d, -5, 5),
    outTangents: r.points(n, d, -5, 5),
    knots,
    closed,
  });
}

describe('segmentJet', () => {
  test('equals evaluateSegment orders 1, 2, 3 bit for bit where h = 1 (its derivatives are per t)', () => {
    withSeed(SEED, () => {
      for (const [d, closed] of [
        [1, false],
        [2, true],
        [3, false],
        [4, true],
      ] as const) {
        const data = dataOf(randomSpline(SEED + d, 6, d, closed, true));
        const r = rng(SEED + 10 * d);
        const jet = new Float64Array(3 * d + 2);
        const want = new Float64Array(d);
        for (let s = 0; s < segmentCountOf(data); s++) {
          for (const t of [0, 1, 0.5, r.next(), r.uniform(-1, 2)]) {
            segmentJet(data, s, t, jet, 2);
            for (let order = 1; order <= 3; order++) {
              evaluateSegment(data, s, t, order, want);
              expect(Array.from(jet.subarray(2 + (order - 1) * d, 2 + order * d))).toEqual(Array.from(want));
            }
          }
        }
      }
    });
  });
});

describe('segmentBezier', () => {
  test('the documented example', () => {
    const data = dataOf(
      new HermiteSpline({
        points: [
          [0, 0],
          [3, 0],
        ],
        tangents: [
          [3, 3],
          [3, -3],
        ],
      }),
    );
    expect(Array.from(segmentBezier(data, 0, new Float64Array(8)))).toEqual([0, 0, 1, 1, 2, 1, 3, 0]);
  });

  test('equals hermiteToBezier of the segment, drawTo and HermiteSpline.segmentBezier, bit for bit', () => {
    withSeed(SEED, () => {
      for (const closed of [false, true]) {
        const spline = randomSpline(SEED + (closed ? 1 : 0), 7, 2, closed, false);
        const data = dataOf(spline);
        const drawn: number[] = [];
        const sink: PathSink = {
          moveTo: (x, y) => drawn.push(x, y),
          lineTo: () => {},
          quadraticCurveTo: () => {},
          bezierCurveTo: (a, b, c, e, x, y) => drawn.push(a, b, c, e, x, y),
          closePath: () => {},
        };
        drawTo(data, sink);
        const segments = segmentCountOf(data);
        const all = new Float64Array(8 * segments + 3);
        for (let s = 0; s < segments; s++) {
          segmentBezier(data, s, all, 3 + 8 * s);
          const b = Array.from(all.subarray(3 + 8 * s, 11 + 8 * s));
          expect(b).toEqual(Array.from(hermiteToBezier(spline.segment(s).geometry, 2)));
          expect(b).toEqual(Array.from(spline.segmentBezier(s)));
          expect(b.slice(2)).toEqual(drawn.slice(2 + 6 * s, 8 + 6 * s));
        }
        // The closing segment of a closed spline ends at p0 exactly.
        const end = all.subarray(3 + 8 * segments - 2, 3 + 8 * segments);
        expect(Array.from(end)).toEqual(Array.from(closed ? spline.point(0) : spline.point(spline.domain[1])));
      }
    });
  });
});
