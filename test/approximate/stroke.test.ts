import { describe, expect, test } from 'vitest';
import { strokeOutline } from '../../src/approximations.ts';
import type { HermitePath } from '../../src/hermite-path.ts';
import { HermiteSpline } from '../../src/spline.ts';
import { sampleSpline } from '../support/hausdorff.ts';

const straight = new HermiteSpline({
  points: [
    [0, 0],
    [10, 0],
  ],
  tangents: [
    [10, 0],
    [10, 0],
  ],
});
/** Two straight segments meeting at a right angle (a G0 knot at (10, 0)), turning left. */
const corner = new HermiteSpline({
  points: [
    [0, 0],
    [10, 0],
    [10, 10],
  ],
  inTangents: [
    [10, 0],
    [10, 0],
    [0, 10],
  ],
  outTangents: [
    [10, 0],
    [0, 10],
    [0, 10],
  ],
});

function knotsOf(path: HermitePath): number[][] {
  return path.subpaths.flatMap((s) => Array.from({ length: s.pointCount }, (_, i) => Array.from(s.knotPoint(i))));
}

function hasKnot(path: HermitePath, x: number, y: number, eps = 1e-9): boolean {
  return knotsOf(path).some(([px, py]) => Math.abs(px! - x) <= eps && Math.abs(py! - y) <= eps);
}

describe('strokeOutline', () => {
  test('a straight stroke with butt caps is the rectangle, closed, nonzero', () => {
    const out = strokeOutline(straight, { width: 2, tolerance: 1e-6 });
    expect(out.fillRule).toBe('nonzero');
    expect(out.subpaths.length).toBe(1);
    expect(out.subpaths[0]!.closed).toBe(true);
    const b = out.bounds();
    expect([b.min[0], b.min[1], b.max[0], b.max[1]]).toEqual([0, -1, 10, 1].map((v) => expect.closeTo(v, 12)));
    for (const [x, y] of [
      [0, 1],
      [10, 1],
      [10, -1],
      [0, -1],
    ])
      expect(hasKnot(out, x!, y!)).toBe(true);
    expect(out.contains([5, 0.9])).toBe(true);
    expect(out.contains([5, 1.1])).toBe(false);
    expect(out.contains([-0.1, 0])).toBe(false);
  });

  test('square caps extend by half the width; round caps are half circles within tolerance', () => {
    const sq = strokeOutline(straight, { width: 2, cap: 'square', tolerance: 1e-6 }).bounds();
    expect([sq.min[0], sq.max[0]]).toEqual([expect.closeTo(-1, 12), expect.closeTo(11, 12)]);
    const tol = 1e-5;
    const round = strokeOutline(straight, { width: 2, cap: 'round', tolerance: tol });
    const b = round.bounds();
    expect(b.min[0]).toBeCloseTo(-1, 4);
    expect(b.max[0]).toBeCloseTo(11, 4);
    // Every boundary point beyond an end lies on the circle of radius 1 around it, within tol.
    for (const xy of round.subpaths.map((s) => sampleSpline(s, 100))) {
      for (let i = 0; i < xy.length; i += 2) {
        const x = xy[i]!;
        const y = xy[i + 1]!;
        if (x < -1e-12) expect(Math.abs(Math.hypot(x, y) - 1)).toBeLessThanOrEqual(tol);
        if (x > 10 + 1e-12) expect(Math.abs(Math.hypot(x - 10, y) - 1)).toBeLessThanOrEqual(tol);
      }
    }
  });

  test('a miter tip at the expected point; past the miter limit a bevel; round joins on the circle', () => {
    // Turning left at (10, 0): the outer side is the right one (y < 0, x > 10); the tip is (10 + h, −h).
    const miter = strokeOutline(corner, { width: 2, join: 'miter', tolerance: 1e-6 });
    expect(hasKnot(miter, 11, -1)).toBe(true);
    expect(miter.contains([10.9, -0.9])).toBe(true);
    // A right angle needs a limit ≥ √2; with 1.4 it is a bevel: no tip, the corner (11, −1) is outside.
    const bevel = strokeOutline(corner, { width: 2, join: 'miter', miterLimit: 1.4, tolerance: 1e-6 });
    expect(hasKnot(bevel, 11, -1)).toBe(false);
    expect(hasKnot(bevel, 10, -1) && hasKnot(bevel, 11, 0)).toBe(true);
    expect(bevel.contains([10.9, -0.9])).toBe(false);
    const round = strokeOutline(corner, { width: 2, join: 'round', tolerance: 1e-6 });
    expect(round.contains([10.6, -0.6])).toBe(true);
    expect(round.contains([10.8, -0.8])).toBe(false);
  });

  test('a closed subpath gets two outlines and no caps', () => {
    const square = new HermiteSpline({
      points: [
        [0, 0],
        [4, 0],
        [4, 4],
        [0, 4],
      ],
      inTangents: [
        [0, -4],
        [4, 0],
        [0, 4],
        [-4, 0],
      ],
      outTangents: [
        [4, 0],
        [0, 4],
        [-4, 0],
        [0, -4],
      ],
      closed: true,
    });
    const out = strokeOutline(square, { width: 1, join: 'miter', cap: 'square', tolerance: 1e-6 });
    expect(out.subpaths.length).toBe(2);
    expect(out.subpaths.every((s) => s.closed)).toBe(true);
    expect(out.contains([2, 2])).toBe(false); // the hole
    expect(out.contains([2, 0.2])).toBe(true);
    expect(out.contains([-0.45, -0.45])).toBe(true); // the outer miter corner
    const b = out.bounds();
    expect([b.min[0], b.max[0]]).toEqual([expect.closeTo(-0.5, 12), expect.closeTo(4.5, 12)]);
  });

  test('bad input: width ≤ 0 or NaN, miterLimit < 1, unknown join or cap, bad tolerance', () => {
    expect(() => strokeOutline(straight, { width: 0, tolerance: 1 })).toThrow(/width must be > 0, got 0/);
    expect(() => strokeOutline(straight, { width: Number.NaN, tolerance: 1 })).toThrow(/width/);
    expect(() => strokeOutline(straight, { width: 1, miterLimit: 0.5, tolerance: 1 })).toThrow(/miterLimit/);
    expect(() => strokeOutline(straight, { width: 1, join: 'mitre' as never, tolerance: 1 })).toThrow(/join/);
    expect(() => strokeOutline(straight, { width: 1, cap: 'flat' as never, tolerance: 1 })).toThrow(/cap/);
    expect(() => strokeOutline(straight, { width: 1, tolerance: -1 })).toThrow(/tolerance/);
  });
});
