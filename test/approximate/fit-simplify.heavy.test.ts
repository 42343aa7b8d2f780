// fitPoints and simplify measured against the polyline / the source by dense sampling (test/support/hausdorff.ts); ~8 s.
import { describe, expect, test } from 'vitest';
import { fitPoints, simplify } from '../../src/approximations.ts';
import { HermitePath } from '../../src/hermite-path.ts';
import { HermiteSpline } from '../../src/spline.ts';
import { hausdorff, sampleSpline } from '../support/hausdorff.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

/** A seeded freehand-like stroke: a random walk of heading with jitter, `n` points about `step` apart. */
function stroke(seed: number, n: number, step = 0.01, scale = 1): number[][] {
  const r = rng(seed);
  const pts: number[][] = [];
  let x = 0;
  let y = 0;
  let heading = 0;
  let turn = 0;
  for (let i = 0; i < n; i++) {
    turn = 0.95 * turn + (r.next() - 0.5) * 0.05;
    heading += turn;
    x += step * Math.cos(heading);
    y += step * Math.sin(heading);
    pts.push([scale * (x + (r.next() - 0.5) * step * 0.1), scale * (y + (r.next() - 0.5) * step * 0.1)]);
  }
  return pts;
}

/** The polyline through the points, densified (50 samples per edge), as one run for the measure. */
function polyline(points: number[][]): Float64Array {
  const out: number[] = [];
  for (let i = 0; i + 1 < points.length; i++) {
    for (let j = 0; j < 50; j++) {
      out.push(points[i]![0]! + ((points[i + 1]![0]! - points[i]![0]!) * j) / 50);
      out.push(points[i]![1]! + ((points[i + 1]![1]! - points[i]![1]!) * j) / 50);
    }
  }
  out.push(...points[points.length - 1]!);
  return Float64Array.from(out);
}

describe('fitPoints', () => {
  test('within tolerance of the polyline (independent measure), fewer segments than points, at 1e-7 … 1e7', () => {
    withSeed(SEED, () => {
      for (const scale of [1e-7, 1, 1e7]) {
        const pts = stroke(SEED, 300, 0.01, scale);
        const tol = 2e-3 * scale;
        const curve = fitPoints(pts, { tolerance: tol });
        // tol·1.01: room for the measure's sampling (see test/support/hausdorff.ts).
        expect(hausdorff([sampleSpline(curve, 400)], [polyline(pts)], 20 * tol)).toBeLessThanOrEqual(tol * 1.01);
        expect(curve.segmentCount).toBeLessThan(30);
        expect(Array.from(curve.knotPoint(0))).toEqual(pts[0]);
        expect(Array.from(curve.knotPoint(curve.pointCount - 1))).toEqual(pts[pts.length - 1]);
        for (let i = 1; i + 1 < curve.pointCount; i++) expect(curve.continuityAt(i, 1e-6)).not.toBe('G0');
      }
    });
  });

  test('corners stay G0 knots when on, and are smoothed within tolerance when off', () => {
    const pts: number[][] = [];
    for (let i = 0; i <= 20; i++) pts.push([i / 20, 0]);
    for (let i = 1; i <= 20; i++) pts.push([1, i / 20]);
    const sharp = fitPoints(pts, { tolerance: 1e-3, corners: true });
    const k = Array.from({ length: sharp.pointCount }, (_, i) => i).find((i) => {
      const p = sharp.knotPoint(i);
      return p[0] === 1 && p[1] === 0;
    });
    expect(k).toBeDefined();
    expect(sharp.continuityAt(k!)).toBe('G0');
    expect(sharp.segmentCount).toBe(2);
    const smooth = fitPoints(pts, { tolerance: 1e-3 });
    expect(hausdorff([sampleSpline(smooth, 400)], [polyline(pts)], 0.02)).toBeLessThanOrEqual(1e-3 * 1.01);
  });

  test('bad input: fewer than 2 (distinct) points, bad tolerance, bad corners', () => {
    expect(() => fitPoints([[0, 0]], { tolerance: 1 })).toThrow(/at least 2 points/);
    expect(() =>
      fitPoints(
        [
          [0, 0],
          [0, 0],
        ],
        { tolerance: 1 },
      ),
    ).toThrow(/2 distinct points/);
    expect(() =>
      fitPoints(
        [
          [0, 0],
          [1, Number.NaN],
        ],
        { tolerance: 1 },
      ),
    ).toThrow(/points\[1\]\[1\]/);
    expect(() =>
      fitPoints(
        [
          [0, 0],
          [1, 1],
        ],
        { tolerance: 0 },
      ),
    ).toThrow(/tolerance must be > 0/);
    expect(() =>
      fitPoints(
        [
          [0, 0],
          [1, 1],
        ],
        { tolerance: Number.NaN },
      ),
    ).toThrow(/tolerance/);
    expect(() =>
      fitPoints(
        [
          [0, 0],
          [1, 1],
        ],
        { tolerance: 1, corners: 4 },
      ),
    ).toThrow(/corners/);
  });
});

describe('simplify', () => {
  test('a dense spline: fewer knots, within tolerance, ends kept (seeded)', () => {
    const r = rng(SEED);
    withSeed(r.seed, () => {
      const pts = stroke(r.int(0, 1 << 30), 200, 0.01);
      const dense = HermiteSpline.interpolate(pts);
      const tol = 1e-3;
      const s = simplify(dense, { tolerance: tol });
      expect(s).toBeInstanceOf(HermiteSpline);
      expect(s.pointCount).toBeLessThan(dense.pointCount);
      expect(hausdorff([sampleSpline(s, 400)], [sampleSpline(dense, 100)], 20 * tol)).toBeLessThanOrEqual(tol * 1.01);
      expect(Array.from(s.knotPoint(0))).toEqual(pts[0]);
      expect(Array.from(s.knotPoint(s.pointCount - 1))).toEqual(pts[pts.length - 1]);
    });
  });

  test('closed stays closed, G0 corners kept, a path gives a path', () => {
    const n = 40;
    const pts = Array.from({ length: n }, (_, i) => [Math.cos((2 * Math.PI * i) / n), Math.sin((2 * Math.PI * i) / n)]);
    const ring = HermiteSpline.interpolate(pts, { closed: true });
    const s = simplify(ring, { tolerance: 1e-4 });
    expect(s.closed).toBe(true);
    expect(s.pointCount).toBeLessThan(12);
    expect(hausdorff([sampleSpline(s, 400)], [sampleSpline(ring, 100)], 2e-3)).toBeLessThanOrEqual(1e-4 * 1.01);
    const square = new HermiteSpline({
      points: [
        [0, 0],
        [1, 0],
        [2, 0],
        [2, 2],
        [0, 2],
      ],
      inTangents: [
        [0, -2],
        [1, 0],
        [1, 0],
        [0, 2],
        [-2, 0],
      ],
      outTangents: [
        [1, 0],
        [1, 0],
        [0, 2],
        [-2, 0],
        [0, -2],
      ],
      closed: true,
    });
    const sq = simplify(square, { tolerance: 1e-6 });
    expect(sq.closed).toBe(true);
    expect(sq.pointCount).toBe(4);
    for (let i = 0; i < sq.pointCount; i++) expect(sq.continuityAt(i)).toBe('G0');
    const path = simplify(new HermitePath([ring, square], { fillRule: 'evenodd' }), { tolerance: 1e-4 });
    expect(path).toBeInstanceOf(HermitePath);
    expect(path.fillRule).toBe('evenodd');
    expect(path.subpaths.map((p) => p.pointCount)).toEqual([s.pointCount, 4]);
  });

  test('bad input', () => {
    const line = new HermiteSpline({
      points: [
        [0, 0],
        [1, 0],
      ],
      tangents: [
        [1, 0],
        [1, 0],
      ],
    });
    expect(() => simplify(line, { tolerance: 0 })).toThrow(/tolerance must be > 0/);
    expect(() => simplify(line, { tolerance: Number.NaN })).toThrow(/tolerance/);
    expect(() => simplify({} as HermiteSpline, { tolerance: 1 })).toThrow(TypeError);
  });
});
