import { describe, expect, test } from 'vitest';
import { HermiteSpline, intersections } from '../../src/index.ts';
import { oracleIntersections } from '../support/intersection-oracle.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

/** A random Catmull–Rom spline of 4–14 points in [−1, 1]^d (d = 2, or 3 with z = 0 when `flat`). */
function randomSpline(r: Rng, d: number, flat: boolean): HermiteSpline {
  const n = r.int(4, 14);
  const points = r.points(n, 2).map((p) => (d === 3 ? [...p, flat ? 0 : r.uniform(-1, 1)] : p));
  const knots = [0];
  for (let i = 1; i < n; i++) knots.push(knots[i - 1]! + r.uniform(0.3, 2));
  return HermiteSpline.interpolate(points, { method: 'catmull-rom', knots });
}

/** The Béziers of `s` cut into `parts` equal pieces per segment, flat, with their (segment, t0, t1). */
function pieces(s: HermiteSpline, parts: number): { bez: Float64Array; at: [number, number, number][] } {
  const d = s.dimension;
  const at: [number, number, number][] = [];
  const chunks: number[] = [];
  for (let i = 0; i < s.segmentCount; i++) {
    for (let p = 0; p < parts; p++) {
      const u0 = s.knots[i]! + (p / parts) * (s.knots[i + 1]! - s.knots[i]!);
      const u1 = s.knots[i]! + ((p + 1) / parts) * (s.knots[i + 1]! - s.knots[i]!);
      const piece = s.subspline(u0, u1);
      chunks.push(...piece.segmentBezier(0));
      at.push([i, u0, u1]);
    }
  }
  void d;
  return { bez: Float64Array.from(chunks), at };
}

const dist = (p: ArrayLike<number>, q: ArrayLike<number>) =>
  Math.sqrt(Array.from(p).reduce((s, x, k) => s + (x - q[k]!) ** 2, 0));

describe('intersections, many random cases (heavy)', () => {
  test('200 random pairs in 2-D and 50 in the plane z = 0 of 3-D: the oracle, one to one', () => {
    const r = rng(SEED + 10);
    withSeed(SEED + 10, () => {
      for (let trial = 0; trial < 250; trial++) {
        const d = trial < 200 ? 2 : 3;
        const a = randomSpline(r, d, true);
        const b = randomSpline(r, d, true);
        const accuracy = 1e-10;
        const found = intersections(a, b, { accuracy });
        const roots = oracleIntersections(pieces(a, 1).bez, pieces(b, 1).bez, d, 1e-6);
        expect(found.length, `trial ${trial}`).toBe(roots.length);
        for (const root of roots) {
          expect(
            found.some((f) => dist(f.point, root.point) <= accuracy),
            `trial ${trial}: missed`,
          ).toBe(true);
        }
      }
    });
  });

  test('self-intersections of random splines: the oracle on quarter segments (shared corners removed)', () => {
    const r = rng(SEED + 11);
    withSeed(SEED + 11, () => {
      let total = 0;
      for (let trial = 0; trial < 60; trial++) {
        const a = randomSpline(r, 2, true);
        const accuracy = 1e-10;
        const found = intersections(a, undefined, { accuracy });
        const { bez, at } = pieces(a, 4);
        // Every pair of distinct quarters (the oracle on the list against itself, then i < j and no shared corner).
        const roots = oracleIntersections(bez, bez, 2, 1e-6, (i, j) => i >= j).filter((x) => {
          const [, , a1] = at[x.segA]!;
          const [, b0] = at[x.segB]!;
          const consecutive = x.segB === x.segA + 1 && Math.abs(a1 - b0) < 1e-12;
          return !(consecutive && x.tA > 1 - 1e-6 && x.tB < 1e-6);
        });
        total += roots.length;
        expect(found.length, `trial ${trial}`).toBe(roots.length);
        for (const root of roots) {
          expect(
            found.some((f) => dist(f.point, root.point) <= accuracy),
            `trial ${trial}: missed`,
          ).toBe(true);
        }
        for (const f of found) expect(f.ua).toBeLessThan(f.ub);
      }
      expect(total).toBeGreaterThan(20);
    });
  });
});
