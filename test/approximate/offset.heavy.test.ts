// The measured cases: each compares with the true offset set by dense sampling (test/support/hausdorff.ts); ~10 s.
import { describe, expect, test } from 'vitest';
import { offset, offsetReport } from '../../src/approximations.ts';
import type { HermitePath } from '../../src/hermite-path.ts';
import { HermiteSpline } from '../../src/spline.ts';
import { hausdorff, sampleOffset, sampleSpline } from '../support/hausdorff.ts';
import { BEZIER_CUSP, splineOf } from '../support/oracles.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

function samplesOf(path: HermitePath, per: number): Float64Array[] {
  return path.subpaths.map((s) => sampleSpline(s, per));
}

/** The measured distance of the offset path to the true offset set (independent dense sampling, test/support). */
function measured(path: HermitePath, source: HermiteSpline, d: number, tol: number): number {
  // 400 samples per result cubic and 2000 per source segment (see test/support/hausdorff.ts for what that measures).
  return hausdorff(samplesOf(path, 400), sampleOffset(source, d, 2000), 20 * tol);
}

describe('offset: within tolerance of the true offset set (independent measure)', () => {
  test('seeded random splines, both signs of d', () => {
    const r = rng(SEED);
    withSeed(r.seed, () => {
      for (let trial = 0; trial < 4; trial++) {
        const spline = HermiteSpline.interpolate(r.points(6, 2, 0, 1));
        for (const d of [0.05, -0.05]) {
          const tol = 1e-3;
          const path = offset(spline, d, { tolerance: tol });
          // tol·1.01: room for the measure's own sampling error (chord sagitta, far below 1 %).
          expect(measured(path, spline, d, tol)).toBeLessThanOrEqual(tol * 1.01);
        }
      }
    });
  });

  test('cusps of the offset are reported where 1 − d·κ = 0, as G0 knots', () => {
    // A tight arc: radius of curvature ≈ 0.2 at the top; d = 0.5 > 0.2 on the concave side gives two cusps.
    const spline = new HermiteSpline({
      points: [
        [0, 0],
        [1, 0],
      ],
      tangents: [
        [2, 3],
        [2, -3],
      ],
    });
    const d = -0.5;
    const tol = 1e-4;
    const rep = offsetReport(spline, d, { tolerance: tol });
    expect(rep.cusps.length).toBe(2);
    for (const c of rep.cusps) {
      const v = spline.derivative(c.t, 1);
      const a = spline.derivative(c.t, 2);
      const kappa = (v[0]! * a[1]! - v[1]! * a[0]!) / Math.hypot(v[0]!, v[1]!) ** 3;
      expect(Math.abs(1 - d * kappa)).toBeLessThan(1e-9);
      expect(rep.path.subpaths[c.subpath]!.continuityAt(c.knot)).toBe('G0');
    }
    expect(measured(rep.path, spline, d, tol)).toBeLessThanOrEqual(tol * 1.01);
  });

  test('a cusp in the source (p′ = 0 inside a segment) and zero-length tangents', () => {
    const tol = 1e-4;
    const cusp = splineOf(BEZIER_CUSP);
    for (const d of [0.1, -0.1]) {
      const rep = offsetReport(cusp, d, { tolerance: tol });
      expect(rep.jumps.length).toBe(1);
      expect(rep.jumps[0]!.t).toBeCloseTo(0.5, 9);
      expect(rep.path.subpaths.length).toBe(2);
      expect(measured(rep.path, cusp, d, tol)).toBeLessThanOrEqual(tol * 1.01);
    }
    const zeroEnds = new HermiteSpline({
      points: [
        [0, 0],
        [1, 0],
        [2, 1],
      ],
      tangents: [
        [0, 0],
        [0, 0],
        [1, 1],
      ],
    });
    for (const d of [0.2, -0.2]) {
      const path = offset(zeroEnds, d, { tolerance: tol });
      expect(measured(path, zeroEnds, d, tol)).toBeLessThanOrEqual(tol * 1.01);
    }
  });

  test('near-straight segments', () => {
    const spline = new HermiteSpline({
      points: [
        [0, 0],
        [1, 1e-9],
        [2, 0],
      ],
      tangents: [
        [1, 0],
        [1, 0],
        [1, 0],
      ],
    });
    const path = offset(spline, 0.3, { tolerance: 1e-6 });
    expect(path.subpaths.length).toBe(1);
    expect(path.subpaths[0]!.segmentCount).toBe(2);
    expect(measured(path, spline, 0.3, 1e-6)).toBeLessThanOrEqual(1e-6 * 1.05);
  });

  test('scales 1e-7 to 1e7: the same result up to scale', () => {
    const r = rng(SEED + 1);
    const base = r.points(5, 2, 0, 1);
    for (const scale of [1e-7, 1, 1e7]) {
      const spline = HermiteSpline.interpolate(base.map(([x, y]) => [x! * scale, y! * scale]));
      const tol = 1e-3 * scale;
      const path = offset(spline, 0.05 * scale, { tolerance: tol });
      expect(measured(path, spline, 0.05 * scale, tol)).toBeLessThanOrEqual(tol * 1.01);
    }
  });
});
