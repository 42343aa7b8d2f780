import { describe, expect, test } from 'vitest';
import { flatten } from '../../src/approximate/flatten.ts';
import { HermitePath } from '../../src/hermite-path.ts';
import { HermiteSpline } from '../../src/index.ts';
import { createPathData, type FillRule } from '../../src/path/path-data.ts';
import { containsPoint, windingNumber } from '../../src/path/winding.ts';
import { dataOf } from '../../src/spline.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

/**
 * The independent reference: the winding number of a fine flattening (the library's certified flatten, a different
 * code path: no root finding) by the angle sum Σ atan2(a × b, a · b) / 2π over its edges, each open subpath closed
 * by its chord. Why it equals the curve's winding: each flattened edge is within `tolerance` of its arc piece at the
 * same parameter (flatten's bound), so the straight-line homotopy from curve to polyline stays within `tolerance` of
 * the curve; for q farther than `tolerance` from the curve the homotopy never crosses q, and winding numbers are
 * homotopy invariants. The tests only ask about q at a distance > 4·tolerance (a margin for rounding).
 */
function angleSumWinding(path: HermitePath, q: readonly [number, number], tolerance: number): number {
  let total = 0;
  for (const xs of flattened(path, tolerance)) {
    const n = xs.length / 2;
    let angle = 0;
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n; // closed subpaths close by their last vertex; open ones by the chord back to the start
      const ax = xs[2 * i]! - q[0];
      const ay = xs[2 * i + 1]! - q[1];
      const bx = xs[2 * j]! - q[0];
      const by = xs[2 * j + 1]! - q[1];
      angle += Math.atan2(ax * by - ay * bx, ax * bx + ay * by);
    }
    total += Math.round(angle / (2 * Math.PI));
  }
  return total;
}

const polylines = new WeakMap<HermitePath, number[][]>();

/** The flattened subpaths of `path` (memoized: many queries share them). */
function flattened(path: HermitePath, tolerance: number): number[][] {
  let list = polylines.get(path);
  if (list === undefined) {
    list = path.subpaths.map((s) => {
      const xs: number[] = [];
      flatten(dataOf(s), tolerance, {
        moveTo: (x, y) => xs.push(x, y),
        lineTo: (x, y) => xs.push(x, y),
        closePath: () => {},
      });
      return xs;
    });
    polylines.set(path, list);
  }
  return list;
}

/** A random subpath: 2–7 points in [−1, 1]², tangents in [−4, 4]² (self-intersections, loops, cusps), open or closed. */
function randomSubpath(r: ReturnType<typeof rng>): HermiteSpline {
  const n = r.int(2, 7);
  const closed = r.next() < 0.6;
  const points = r.points(n, 2);
  const inTangents = r.points(n, 2, -4, 4);
  const outTangents = r.next() < 0.5 ? inTangents : r.points(n, 2, -4, 4);
  return new HermiteSpline({ points, inTangents, outTangents, closed });
}

describe('windingNumber: analytic cases', () => {
  test('unit square both ways, a point outside, the implicit close of an open subpath', () => {
    const ccw = HermitePath.fromSVGPath('M0 0L1 0L1 1L0 1Z'); // counter-clockwise in a y-up frame
    expect(ccw.winding([0.5, 0.5])).toBe(1);
    expect(ccw.reverse().winding([0.5, 0.5])).toBe(-1);
    expect(ccw.winding([1.5, 0.5])).toBe(0);
    expect(ccw.winding([-0.5, 0.5])).toBe(0);
    // Open: M0 0 L1 0 L1 1 is filled as the triangle closed by the chord back to (0, 0).
    const open = HermitePath.fromSVGPath('M0 0L1 0L1 1');
    expect(open.winding([0.75, 0.25])).toBe(1);
    expect(open.winding([0.25, 0.75])).toBe(0);
  });

  test('rays through vertices, horizontal edges and tangential touches count once', () => {
    // A diamond: the ray from q = (0, 0) towards +x passes exactly through the vertex (1, 0).
    const diamond = HermitePath.fromSVGPath('M1 0L0 1L-1 0L0 -1Z');
    expect(diamond.winding([0, 0])).toBe(1); // counter-clockwise in a y-up frame
    // A square whose top and bottom edges lie on the ray's line for q on y = 0 or y = 1 levels just inside.
    const sq = HermitePath.fromSVGPath('M0 0H2V2H0Z');
    expect(sq.winding([1, 1e-300])).not.toBe(0);
    expect(sq.winding([-1, 0])).toBe(0); // the ray runs along the bottom edge: no crossing counted twice
    expect(sq.winding([-1, 2])).toBe(0);
    // A cubic that touches y = 0.75 at its top (a double root of y(t) − 0.75): no crossing.
    const cap = HermitePath.fromSVGPath('M0 0C0 1 1 1 1 0Z'); // top at y = 0.75
    expect(cap.winding([-1, 0.75])).toBe(0);
    expect(cap.winding([0.5, 0.5])).not.toBe(0);
    expect(cap.winding([0.5, 0.76])).toBe(0);
  });

  test('a circle of arcs: inside and outside near the curve (exact, no sampling)', () => {
    const circle = HermitePath.fromSVGPath('M1 0A1 1 0 0 1 -1 0A1 1 0 0 1 1 0Z', { tolerance: 1e-12 });
    // The cubic approximation deviates from the circle by < 1e-12 (its tolerance), so points 1e-9 inside/outside
    // of the unit circle are decided by geometry, not by rounding (which is ~1e-16 here).
    for (let k = 0; k < 64; k++) {
      const a = (2 * Math.PI * k) / 64 + 0.01;
      expect(circle.contains([(1 - 1e-9) * Math.cos(a), (1 - 1e-9) * Math.sin(a)]), `inside at ${a}`).toBe(true);
      expect(circle.contains([(1 + 1e-9) * Math.cos(a), (1 + 1e-9) * Math.sin(a)]), `outside at ${a}`).toBe(false);
    }
  });

  test('holes: evenodd and nonzero with same and opposite orientation', () => {
    const opposite = 'M0 0H10V10H0Z M3 3V7H7V3Z';
    const same = 'M0 0H10V10H0Z M3 3H7V7H3Z';
    const rules: [string, FillRule, boolean][] = [
      [opposite, 'nonzero', false],
      [opposite, 'evenodd', false],
      [same, 'nonzero', true],
      [same, 'evenodd', false],
    ];
    for (const [d, fillRule, inHole] of rules) {
      const p = HermitePath.fromSVGPath(d, { fillRule });
      expect(p.contains([5, 5]), `${d} ${fillRule}`).toBe(inHole);
      expect(p.contains([1, 1])).toBe(true);
      expect(p.contains([11, 1])).toBe(false);
    }
  });

  test('points on the curve give an integer, never NaN or an error', () => {
    const p = HermitePath.fromSVGPath('M0 0C1 2 2 -1 3 0S5 1 4 3Z');
    for (let u = 0; u <= p.subpaths[0]!.domain[1]; u += 0.125) {
      const q = p.subpaths[0]!.point(u);
      const w = p.winding(q);
      expect(Number.isInteger(w)).toBe(true);
      expect(typeof p.contains(q)).toBe('boolean');
    }
  });
});

describe('windingNumber against an independent angle-sum count (seeded random compound paths)', () => {
  test('random paths with self-intersections, both fill rules, query points off the curve', () => {
    const seed = SEED;
    withSeed(seed, () => {
      const r = rng(seed);
      const tolerance = 1e-4;
      let checked = 0;
      let nonzero = 0;
      for (let trial = 0; trial < 60; trial++) {
        const subpaths = Array.from({ length: r.int(1, 3) }, () => randomSubpath(r));
        const path = new HermitePath(subpaths);
        const data = createPathData(subpaths.map(dataOf), 'evenodd');
        for (let k = 0; k < 40; k++) {
          const q: [number, number] = [r.uniform(-2, 2), r.uniform(-2, 2)];
          // Keep q only when it is clearly off the curve (see angleSumWinding): the reference is then exact.
          if (path.nearest(q).distance <= 4 * tolerance) continue;
          const expected = angleSumWinding(path, q, tolerance);
          const w = path.winding(q);
          expect(w, `trial ${trial}, q = ${q}`).toBe(expected);
          expect(path.contains(q)).toBe(expected !== 0);
          expect(containsPoint(data, q[0], q[1])).toBe(expected % 2 !== 0);
          expect(windingNumber(data, q[0], q[1])).toBe(expected);
          checked++;
          if (expected !== 0) nonzero++;
        }
      }
      // The test is meaningful only if it saw many points and many inside ones.
      expect(checked).toBeGreaterThan(1500);
      expect(nonzero).toBeGreaterThan(200);
    });
  });

  test('q on the x level of knots and extrema (the half-open rule), against the reference', () => {
    const seed = SEED + 1;
    withSeed(seed, () => {
      const r = rng(seed);
      const tolerance = 1e-4;
      for (let trial = 0; trial < 40; trial++) {
        const s = randomSubpath(r);
        const path = new HermitePath([s]);
        // Rays exactly through every knot's y and every y-extremum of the curve.
        const ys: number[] = [];
        for (let i = 0; i < s.pointCount; i++) ys.push(s.knotPoint(i)[1]!);
        const { u, axis } = s.extrema();
        for (let i = 0; i < u.length; i++) if (axis[i] === 1) ys.push(s.point(u[i]!)[1]!);
        for (const y of ys) {
          for (const x of [-3, -1, -0.5, 0, 0.5, 1, 3]) {
            const q: [number, number] = [x, y];
            if (path.nearest(q).distance <= 4 * tolerance) continue;
            expect(path.winding(q), `trial ${trial}, q = ${q}`).toBe(angleSumWinding(path, q, tolerance));
          }
        }
      }
    });
  });
});
