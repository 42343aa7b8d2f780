// The culling behind nearest (control-hull piece boxes, Morton-ordered box tree) never changes the answer: seeded
// random splines with many segments, compared with brute force over all segments.
// Heavy: measured alone (one worker, CPU time) the random long splines take 0.7–1.1 s and the 300-query benchmark
// case 1.2–1.3 s (5–11 s on the busy 2-core machine of issue 11); the heavy project's timeout in vite.config.ts is
// set with a margin over the slowest heavy test.
import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { type NearestResult, nearest } from '../../src/measure/nearest.ts';
import { dataOf } from '../../src/spline.ts';
import { assertClose } from '../support/assert.ts';
import { bruteForceNearest } from '../support/nearest-brute-force.ts';
import { type Rng, rng, withSeed } from '../support/rng.ts';

/**
 * A spline of 20–300 points (so segments are split into pieces and the tree is deep), dimension 1–4, scaled by
 * 10^e, e ∈ [−7, 7], and offset; open or closed; scattered or a random walk; some points repeated (zero-length
 * segments) and some tangents zero.
 */
function randomSpline(r: Rng): { spline: HermiteSpline; scale: number } {
  const d = r.int(1, 4);
  const n = r.int(20, 300);
  const scale = 10 ** r.uniform(-7, 7);
  const offset = Array.from({ length: d }, () => r.uniform(-3, 3) * scale);
  const walk = r.next() < 0.5;
  const points: number[][] = [];
  let at = Array.from({ length: d }, () => 0);
  for (let i = 0; i < n; i++) {
    if (i > 0 && r.next() < 0.1) {
      points.push([...points[i - 1]!]);
      continue;
    }
    at = walk ? at.map((x) => x + r.uniform(-0.1, 0.1)) : Array.from({ length: d }, () => r.uniform(-1, 1));
    points.push(at.map((x, k) => x * scale + offset[k]!));
  }
  const closed = r.next() < 0.4;
  const kind = r.int(0, 2);
  if (kind === 0) return { spline: HermiteSpline.interpolate(points, { method: 'catmull-rom', closed }), scale };
  if (kind === 1) return { spline: HermiteSpline.interpolate(points, { method: 'natural', closed }), scale };
  const tangents = points.map(() =>
    r.next() < 0.2 ? Array.from({ length: d }, () => 0) : Array.from({ length: d }, () => r.uniform(-3, 3) * scale),
  );
  return { spline: new HermiteSpline({ points, tangents, closed }), scale };
}

describe('nearest with the piece hierarchy against brute force over all segments', () => {
  test('random long splines, 1-D to 4-D, open and closed, degenerate, scales 1e-7 … 1e7: the same minimum', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 60; i++) {
        const { spline, scale } = randomSpline(r);
        const data = dataOf(spline);
        const d = spline.dimension;
        const offset = Array.from(spline.point(spline.knots[0]!));
        const size = Math.max(scale, ...offset.map(Math.abs));
        for (let j = 0; j < 12; j++) {
          // Queries off the curve, and on it (where a box that is a hair too small would show).
          const u = r.uniform(spline.knots[0]!, spline.knots[spline.knots.length - 1]!);
          const q =
            j % 3 === 0
              ? Array.from(spline.point(u))
              : Array.from({ length: d }, (_, k) => offset[k]! + r.uniform(-2, 2) * scale);
          const found = nearest(data, q).distance;
          const truth = bruteForceNearest(spline, q).distance;
          assertClose(found, truth, { abs: 1e-12 * size }, `spline ${i} (d ${d}, scale ${scale}), q ${q}`);
        }
      }
    });
  });

  test('the benchmark case: 999-segment Catmull–Rom through 1000 random points, 300 queries within 1e-12', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const spline = HermiteSpline.interpolate(r.points(1000, 2, 0, 1), { method: 'catmull-rom' });
      const data = dataOf(spline);
      const out: NearestResult = { u: 0, point: new Float64Array(2), distance: 0, segment: 0, t: 0 };
      for (let i = 0; i < 300; i++) {
        const q = [r.uniform(-0.1, 1.1), r.uniform(-0.1, 1.1)];
        const found = nearest(data, q, out);
        expect(found).toBe(out);
        assertClose(found.distance, bruteForceNearest(spline, q).distance, { abs: 1e-12 }, `q ${q}`);
      }
    });
  });
});
