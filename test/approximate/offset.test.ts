import { describe, expect, test } from 'vitest';
import { offset, offsetReport } from '../../src/approximations.ts';
import type { HermitePath } from '../../src/hermite-path.ts';
import { HermiteSpline } from '../../src/spline.ts';
import { sampleSpline } from '../support/hausdorff.ts';

/**
 * A circle of radius r as n Hermite arcs (tangents of length 4r·tan(Δ/4) per unit u, Δ = 2π/n): its radial error
 * is below 1e-12·r for n = 64.
 */
function circle(r: number, n = 64, cx = 0, cy = 0): HermiteSpline {
  const pts: number[][] = [];
  const tan: number[][] = [];
  const step = (2 * Math.PI) / n;
  const len = 4 * r * Math.tan(step / 4);
  for (let i = 0; i < n; i++) {
    const a = i * step;
    pts.push([cx + r * Math.cos(a), cy + r * Math.sin(a)]);
    tan.push([-len * Math.sin(a), len * Math.cos(a)]);
  }
  return new HermiteSpline({ points: pts, tangents: tan, closed: true });
}

function samplesOf(path: HermitePath, per: number): Float64Array[] {
  return path.subpaths.map((s) => sampleSpline(s, per));
}

describe('offset: analytic cases', () => {
  test('the offset of a counter-clockwise circle is a circle of radius r − d (the left normal points inwards)', () => {
    const r = 2;
    for (const d of [0.5, -0.5, -1.9]) {
      const tol = 1e-5;
      const { path, cusps, jumps, bound } = offsetReport(circle(r), d, { tolerance: tol });
      expect(path.subpaths.length).toBe(1);
      expect(path.subpaths[0]!.closed).toBe(true);
      expect(cusps.length).toBe(0);
      expect(jumps.length).toBe(0);
      expect(bound).toBeLessThanOrEqual(tol);
      // Every sampled point lies at radius r + d within tol (+1e-12 for the source circle's own error at n = 64).
      let worst = 0;
      for (const xy of samplesOf(path, 200)) {
        for (let i = 0; i < xy.length; i += 2)
          worst = Math.max(worst, Math.abs(Math.hypot(xy[i]!, xy[i + 1]!) - (r - d)));
      }
      expect(worst).toBeLessThanOrEqual(tol + 1e-12);
    }
  });

  test('the offset of a line is the parallel line at distance |d| on the left for d > 0', () => {
    const line = new HermiteSpline({
      points: [
        [0, 0],
        [3, 4],
      ],
      tangents: [
        [3, 4],
        [3, 4],
      ],
    });
    const path = offset(line, 1, { tolerance: 1e-9 });
    expect(path.subpaths.length).toBe(1);
    const s = path.subpaths[0]!;
    expect(s.segmentCount).toBe(1);
    // n = (−4, 3)/5: the ends are p + n exactly up to rounding.
    expect(s.point(s.knots[0]!)[0]).toBeCloseTo(-0.8, 14);
    expect(s.point(s.knots[0]!)[1]).toBeCloseTo(0.6, 14);
    for (const xy of samplesOf(path, 100)) {
      for (let i = 0; i < xy.length; i += 2)
        expect(Math.abs((4 * xy[i]! - 3 * xy[i + 1]!) / 5 + 1)).toBeLessThan(1e-12);
    }
  });
});

describe('offset: bad input', () => {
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
  test('tolerance ≤ 0, NaN, below the rounding floor; distance not finite; not a spline', () => {
    expect(() => offset(line, 1, { tolerance: 0 })).toThrow(/tolerance must be > 0, got 0/);
    expect(() => offset(line, 1, { tolerance: -1 })).toThrow(RangeError);
    expect(() => offset(line, 1, { tolerance: Number.NaN })).toThrow(/tolerance must be a finite number, got NaN/);
    expect(() => offset(line, 1, { tolerance: 1e-20 })).toThrow(/1e-12/);
    expect(() => offset(line, Number.NaN, { tolerance: 1 })).toThrow(/distance/);
    expect(() => offset({} as HermiteSpline, 1)).toThrow(TypeError);
    expect(() => offset(line, 1, { tolerence: 1 } as never)).toThrow(/tolerence/);
  });
});
