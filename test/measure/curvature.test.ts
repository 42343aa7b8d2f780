import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { curvature, inflections, segmentCurvature } from '../../src/measure/curvature.ts';
import { dataOf } from '../../src/spline.ts';
import { assertClose } from '../support/assert.ts';
import { BEZIER_CUSP, PARABOLA, splineOf } from '../support/oracles.ts';
import { rng, withSeed } from '../support/rng.ts';

const EPS = Number.EPSILON;

const segment = (p0: number[], p1: number[], r0: number[], r1: number[]) =>
  dataOf(new HermiteSpline({ points: [p0, p1], tangents: [r0, r1] }));

describe('curvature', () => {
  test('the parabola (t, t²): κ(t) = 2/(1 + 4t²)^{3/2}, positive (it turns counter-clockwise)', () => {
    const data = dataOf(splineOf(PARABOLA));
    for (let j = 0; j <= 20; j++) {
      const t = j / 20;
      // A handful of roundings in P′, P″, the cross product and the norm: 8ε relative.
      assertClose(curvature(data, t), 2 / (1 + 4 * t * t) ** 1.5, { rel: 8 * EPS }, `κ(${t})`);
    }
  });

  test('the mirrored parabola (t, −t²) has κ = −2/(1 + 4t²)^{3/2} (clockwise)', () => {
    const data = segment([0, 0], [1, -1], [1, 0], [1, -2]);
    for (const t of [0, 0.3, 1]) assertClose(curvature(data, t), -2 / (1 + 4 * t * t) ** 1.5, { rel: 8 * EPS }, 'κ');
  });

  test('the twisted cubic (t, t², t³): κ = 2√(9t⁴ + 9t² + 1)/(1 + 4t² + 9t⁴)^{3/2}', () => {
    // P′ = (1, 2t, 3t²), P″ = (0, 2, 6t), |P′ × P″| = |(6t², −6t, 2)|.
    const data = segment([0, 0, 0], [1, 1, 1], [1, 0, 0], [1, 2, 3]);
    for (let j = 0; j <= 10; j++) {
      const t = j / 10;
      const exact = (2 * Math.sqrt(9 * t ** 4 + 9 * t * t + 1)) / (1 + 4 * t * t + 9 * t ** 4) ** 1.5;
      assertClose(curvature(data, t), exact, { rel: 16 * EPS }, `κ(${t})`);
    }
  });

  test('a rotated parabola in 3-D has the planar magnitude, and curvature is invariant under reparametrisation', () => {
    // Embed (t, t²) in the plane spanned by e = (1, 2, 2)/3 and f = (2, 1, −2)/3 (orthonormal).
    const e = [1 / 3, 2 / 3, 2 / 3];
    const f = [2 / 3, 1 / 3, -2 / 3];
    const map = (x: number, y: number) => e.map((ek, k) => ek * x + f[k]! * y);
    const spatial = segment(map(0, 0), map(1, 1), map(1, 0), map(1, 2));
    // The same parabola on knots [0, 5]: tangents dP/du are 1/5 of dP/dt.
    const slow = dataOf(
      new HermiteSpline({
        points: [
          [0, 0],
          [1, 1],
        ],
        tangents: [
          [0.2, 0],
          [0.2, 0.4],
        ],
        knots: [0, 5],
      }),
    );
    for (const t of [0, 0.25, 0.5, 1]) {
      const exact = 2 / (1 + 4 * t * t) ** 1.5;
      // The embedding rounds each coordinate (1/3 is inexact), so a few more ε: 32ε.
      assertClose(curvature(spatial, t), exact, { rel: 32 * EPS }, `3-D κ(${t})`);
      assertClose(curvature(slow, 5 * t), exact, { rel: 16 * EPS }, `κ on knots [0, 5] at u = ${5 * t}`);
    }
  });

  test('a periodic natural spline through 256 points of a circle of radius r has κ = 1/r to O(h²)', () => {
    // Knots are the angles θ_i = ih, h = 2π/256, so x(θ) = r·cos θ is interpolated by a periodic C2 cubic. The
    // classical bounds (Hall & Meyer 1976) give |s′ − f′| ≤ h³/24·r and |s″ − f″| ≤ 3/8·h²·r; with |P′| = |P″| = r
    // that bounds |κ·r − 1| by about 2·(3/8)h² + O(h³) < h². It is positive: the points go counter-clockwise.
    const n = 256;
    const h = (2 * Math.PI) / n;
    for (const r of [1e-7, 3, 1e7]) {
      const points = Array.from({ length: n }, (_, i) => [r * Math.cos(i * h), r * Math.sin(i * h)]);
      const knots = Array.from({ length: n + 1 }, (_, i) => i * h);
      const data = dataOf(HermiteSpline.interpolate(points, { method: 'natural', knots, closed: true }));
      const random = rng();
      withSeed(random.seed, () => {
        for (let j = 0; j < 200; j++) {
          const u = random.uniform(0, 2 * Math.PI);
          assertClose(curvature(data, u) * r, 1, { abs: h * h }, `κ·r at u = ${u}, r = ${r}`);
        }
      });
    }
  });

  test('1-D splines have curvature 0', () => {
    const data = dataOf(HermiteSpline.interpolate([[0], [3], [1], [2]], { method: 'natural' }));
    for (const u of [0, 0.5, 1.7, 3]) expect(curvature(data, u)).toBe(0);
  });

  test('zero speed: 0 where the curve is locally straight, +∞ at a true cusp, never NaN', () => {
    // Straight with zero end tangents: x = 3t² − 2t³, P′(0) = 0 and P″ ∥ P‴ — locally straight.
    expect(curvature(segment([0, 0], [1, 0], [0, 0], [0, 0]), 0)).toBe(0);
    // A zero-length segment: P′ = P″ = P‴ = 0.
    expect(curvature(segment([2, 2], [2, 2], [0, 0], [0, 0]), 0.3)).toBe(0);
    // Bézier (0,0), (1,1), (0,1), (1,0) has P′(½) = 0 exactly, P″ = (0, −6), P‴ = (24, 0): a cusp.
    const cusp = dataOf(splineOf(BEZIER_CUSP));
    expect(curvature(cusp, 0.5)).toBe(Number.POSITIVE_INFINITY);
    // Beside the cusp |κ| is large and finite.
    const near = curvature(cusp, 0.5 + 1e-9);
    expect(Number.isFinite(near) && Math.abs(near) > 1e6).toBe(true);
  });

  test('degenerate splines sampled densely never give NaN (coincident points, zero tangents, 1e±7 scales)', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 40; i++) {
        const scale = [1e-7, 1, 1e7][i % 3]!;
        const d = r.int(1, 4);
        const n = r.int(2, 6);
        const base = r.points(n, d).map((p) => p.map((x) => x * scale));
        // Repeat some points and zero some tangents.
        const points = base.map((p, j) => (j > 0 && r.next() < 0.4 ? base[j - 1]! : p));
        const tangents = points.map((p) => (r.next() < 0.5 ? p.map(() => 0) : p.map(() => r.uniform(-scale, scale))));
        const data = dataOf(new HermiteSpline({ points, tangents }));
        for (let j = 0; j <= 500; j++) {
          const u = ((n - 1) * j) / 500;
          expect(Number.isNaN(curvature(data, u)), `u = ${u}`).toBe(false);
        }
      }
    });
  });

  test('segmentCurvature agrees with curvature; a bad u is a RangeError naming u', () => {
    const data = dataOf(splineOf(PARABOLA));
    expect(segmentCurvature(data, 0, 0.25)).toBe(curvature(data, 0.25));
    expect(() => curvature(data, Number.NaN)).toThrow(/^u must be a finite number/);
  });
});

describe('inflections', () => {
  test('the S-curve (0,0) → (1,1) with horizontal tangents inflects exactly at its middle', () => {
    // (P′ × P″)/2 = 9 − 18t (the t² term vanishes), so t = ½.
    expect(Array.from(inflections(segment([0, 0], [1, 1], [3, 0], [3, 0])))).toEqual([0.5]);
  });

  test('convex and straight curves have none, also when straight at 1e7 with inexact coordinates', () => {
    expect(inflections(dataOf(splineOf(PARABOLA))).length).toBe(0);
    expect(inflections(segment([0, 0], [2, 1], [2, 1], [2, 1])).length).toBe(0); // straight
    expect(inflections(segment([3, 3], [3, 3], [0, 0], [0, 0])).length).toBe(0); // a point
    // Collinear points far from the origin: the quadratic is rounding noise, which must not count.
    const far = HermiteSpline.interpolate(
      [0.1, 0.37, 0.52, 0.9].map((s) => [1e7 + 0.3 * s, -1e7 + 0.7 * s]),
      { method: 'catmull-rom' },
    );
    expect(inflections(dataOf(far)).length).toBe(0);
  });

  test('a cusp is not an inflection: the curvature touches zero (double root) without changing sign', () => {
    // Bézier (0,0), (1,1), (0,1), (1,0): (P′ × P″)/2 = 9(2t − 1)².
    expect(inflections(dataOf(splineOf(BEZIER_CUSP))).length).toBe(0);
  });

  test('the S-curve scaled to 1e7 and 1e-7 and translated by 1e7 still inflects at ½', () => {
    for (const [scale, shift] of [
      [1e7, 0],
      [1e-7, 0],
      [1, 1e7],
    ] as const) {
      const p = (x: number, y: number) => [shift + scale * x, shift + scale * y];
      const found = inflections(segment(p(0, 0), p(1, 1), [3 * scale, 0], [3 * scale, 0]));
      expect(found.length).toBe(1);
      // Translation by 1e7 rounds the points by 1e7·ε ≈ 2e-9, which moves the root by about as much.
      assertClose(found[0]!, 0.5, { abs: shift === 0 ? 4 * EPS : 1e-8 }, `scale ${scale}, shift ${shift}`);
    }
  });

  test('property: at each inflection κ ≈ 0 and changes sign; every sign change of dense samples is listed', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 40; i++) {
        const n = r.int(3, 9);
        const spline = HermiteSpline.interpolate(r.points(n, 2), { method: 'natural' });
        const data = dataOf(spline);
        const found = Array.from(inflections(data));
        for (let j = 1; j < found.length; j++) expect(found[j]! > found[j - 1]!).toBe(true);
        // A natural spline is C2, so its curvature is continuous and every sign change is a zero crossing. At its two
        // ends κ = 0 by construction, so the computed sign there is rounding noise: the end samples are left out.
        const samples = 4000;
        const end = n - 1;
        let previous = curvature(data, end / samples);
        for (let j = 2; j < samples; j++) {
          const u = (end * j) / samples;
          const k = curvature(data, u);
          if (previous * k < 0) {
            const lo = (end * (j - 1)) / samples;
            expect(
              found.some((x) => x >= lo - 1e-12 && x <= u + 1e-12),
              `sign change in [${lo}, ${u}]`,
            ).toBe(true);
          }
          previous = k;
        }
        for (const u of found) {
          // κ(u) = 0 up to the root's error δu ≈ ε·… times |dκ/du| — 1e-9 relative to the spline's max |κ| is ample,
          // and the curvature must have opposite signs 1e-6 to either side (unless a neighbour root is closer).
          expect(Math.abs(curvature(data, u))).toBeLessThanOrEqual(1e-9 * maxCurvature(data, end));
          const before = curvature(data, Math.max(0, u - 1e-6));
          const after = curvature(data, Math.min(end, u + 1e-6));
          const crowded = found.some((x) => x !== u && Math.abs(x - u) < 2e-6);
          if (!crowded && u > 1e-6 && u < end - 1e-6) expect(before * after).toBeLessThan(0);
        }
      }
    });
  });

  test('only 2-D splines: a RangeError otherwise', () => {
    expect(() => inflections(segment([0, 0, 0], [1, 1, 1], [1, 0, 0], [1, 2, 3]))).toThrow(
      /inflections needs a 2-dimensional spline, got dimension 3/,
    );
    expect(() => inflections(segment([0], [1], [1], [1]))).toThrow(RangeError);
  });
});

function maxCurvature(data: ReturnType<typeof dataOf>, end: number): number {
  let m = 0;
  for (let j = 0; j <= 1000; j++) m = Math.max(m, Math.abs(curvature(data, (end * j) / 1000)));
  return m;
}
