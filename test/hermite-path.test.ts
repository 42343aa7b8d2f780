import { describe, expect, test } from 'vitest';
import { HermiteJSONRangeError, HermiteJSONTypeError, HermitePath, HermiteSpline, parseSVG } from '../src/index.ts';
import { expectJSONError } from './support/expect-json-error.ts';
import { bruteForceNearest } from './support/nearest-brute-force.ts';
import { type Rng, rng, SEED, withSeed } from './support/rng.ts';

describe('HermitePath, first checks', () => {
  test('a square with a square hole: winding and both fill rules', () => {
    const ring = HermitePath.fromSVGPath('M0 0H10V10H0Z M3 3V7H7V3Z', { fillRule: 'evenodd' });
    expect(ring.subpaths).toHaveLength(2);
    expect(ring.winding([1, 1])).toBe(1);
    expect(ring.winding([5, 5])).toBe(0); // the hole runs the other way
    expect(ring.contains([1, 1])).toBe(true);
    expect(ring.contains([5, 5])).toBe(false);
    expect(ring.contains([11, 5])).toBe(false);
    const same = HermitePath.fromSVGPath('M0 0H10V10H0Z M3 3H7V7H3Z');
    expect(same.winding([5, 5])).toBe(2);
    expect(same.contains([5, 5])).toBe(true);
    expect(same.withFillRule('evenodd').contains([5, 5])).toBe(false);
  });

  test('bounds, length, nearest over all subpaths, transform, SVG round trip', () => {
    const p = HermitePath.fromSVGPath('M0 0H10V10H0Z M3 3V7H7V3Z');
    expect(Array.from(p.bounds().max)).toEqual([10, 10]);
    expect(p.length()).toBeCloseTo(56, 12);
    const n = p.nearest([5, 5.5]);
    expect(n.subpath).toBe(1);
    expect(n.distance).toBeCloseTo(1.5, 14);
    const moved = p.transform([1, 0, 0, 1, -20, -30]);
    expect(Array.from(moved.bounds().min)).toEqual([-20, -30]);
    const back = HermitePath.fromSVGPath(p.toSVGPath());
    expect(back.toSVGPath()).toBe(p.toSVGPath());
  });

  test('constructor checks its subpaths and fill rule', () => {
    const s3 = HermiteSpline.interpolate([
      [0, 0, 0],
      [1, 1, 1],
    ]);
    expect(() => new HermitePath([s3])).toThrow(/subpaths\[0\] must be a 2-dimensional spline/);
    expect(() => new HermitePath([{} as HermiteSpline])).toThrow(TypeError);
    expect(() => new HermitePath([], { fillRule: 'odd' as 'evenodd' })).toThrow(/fillRule/);
  });

  test('parseSVG: transforms, shapes, viewBox', () => {
    const doc = parseSVG(
      '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24" width="48"><g transform="translate(-20,-30)"><path d="M20 30h10v10h-10z"/></g></svg>',
    );
    expect(doc.viewBox).toEqual([0, 0, 24, 24]);
    expect(doc.width).toBe(48);
    expect(doc.height).toBe(null);
    expect(doc.paths).toHaveLength(1);
    expect(Array.from(doc.paths[0]!.bounds().min)).toEqual([0, 0]);
  });
});

/** A seeded random compound path of 1–4 subpaths, open and closed, with broken tangents. */
function randomPath(r: Rng): HermitePath {
  const subpaths = Array.from({ length: r.int(1, 4) }, () => {
    const n = r.int(2, 6);
    const points = r.points(n, 2, -10, 10);
    const knots = [0];
    const closed = r.next() < 0.5;
    for (let i = 1; i < n + (closed ? 1 : 0); i++) knots.push(knots[i - 1]! + r.uniform(0.2, 2));
    return new HermiteSpline({
      points,
      inTangents: r.points(n, 2, -20, 20),
      outTangents: r.points(n, 2, -20, 20),
      knots,
      closed,
    });
  });
  return new HermitePath(subpaths, { fillRule: r.next() < 0.5 ? 'nonzero' : 'evenodd' });
}

/** Every segment's Bézier controls, per subpath, flat. */
function controls(p: HermitePath): number[][] {
  return p.subpaths.map((s) => Array.from({ length: s.segmentCount }, (_, i) => Array.from(s.segmentBezier(i))).flat());
}

describe('HermitePath: round trips and measures (seeded)', () => {
  test('toSVGPath → fromSVGPath gives the same Bézier controls bit for bit, every subpath and its Z', () => {
    const seed = SEED;
    withSeed(seed, () => {
      const r = rng(seed);
      for (let trial = 0; trial < 100; trial++) {
        const p = randomPath(r);
        const back = HermitePath.fromSVGPath(p.toSVGPath(), { fillRule: p.fillRule });
        expect(back.subpaths.map((s) => s.closed)).toEqual(p.subpaths.map((s) => s.closed));
        // Closed subpaths end on their start exactly, so Z adds nothing: the same segments, the same doubles.
        expect(controls(back), `trial ${trial}`).toEqual(controls(p));
        expect(back.toSVGPath()).toBe(p.toSVGPath());
      }
    });
  });

  test('toJSON → fromJSON is lossless (knots, tangents, closure, fill rule); strict errors name the JSON path', () => {
    const seed = SEED + 1;
    withSeed(seed, () => {
      const r = rng(seed);
      for (let trial = 0; trial < 50; trial++) {
        const p = randomPath(r);
        const back = HermitePath.fromJSON(JSON.stringify(p));
        expect(back.fillRule).toBe(p.fillRule);
        expect(back.toJSON()).toEqual(p.toJSON());
        back.subpaths.forEach((s, i) => {
          expect(Array.from(s.knots)).toEqual(Array.from(p.subpaths[i]!.knots));
        });
      }
    });
    const good = HermitePath.fromSVGPath('M0 0L1 0L0 1Z').toJSON();
    expectJSONError(() => HermitePath.fromJSON({ ...good, version: 2 }), HermiteJSONRangeError, 'version');
    expectJSONError(() => HermitePath.fromJSON({ ...good, fillRule: 'odd' }), HermiteJSONRangeError, 'fillRule');
    expectJSONError(() => HermitePath.fromJSON({ ...good, extra: 1 }), HermiteJSONRangeError, 'extra');
    const bad = JSON.parse(JSON.stringify(good));
    bad.subpaths[0].points[1][0] = 'x';
    expectJSONError(() => HermitePath.fromJSON(bad), HermiteJSONTypeError, 'subpaths[0].points[1][0]');
    const threeD = HermiteSpline.interpolate([
      [0, 0, 0],
      [1, 1, 1],
    ]).toJSON();
    expectJSONError(
      () => HermitePath.fromJSON({ ...good, subpaths: [threeD] }),
      HermiteJSONRangeError,
      'subpaths[0].dimension',
    );
    // Old readers' forms still read: fillRule may be left out (default nonzero).
    const { fillRule: _, ...noRule } = good;
    expect(HermitePath.fromJSON(noRule).fillRule).toBe('nonzero');
  });

  test('nearest over all subpaths equals the best brute-force nearest of any subpath', () => {
    const seed = SEED + 2;
    withSeed(seed, () => {
      const r = rng(seed);
      for (let trial = 0; trial < 40; trial++) {
        const p = randomPath(r);
        for (let k = 0; k < 10; k++) {
          const q = [r.uniform(-15, 15), r.uniform(-15, 15)];
          const got = p.nearest(q);
          const each = p.subpaths.map((s) => bruteForceNearest(s, q).distance);
          const best = Math.min(...each);
          // Both are exact to rounding (≲ 1e-12 at coordinates ≤ 30); the subpath is the one attaining it.
          expect(Math.abs(got.distance - best), `trial ${trial}`).toBeLessThan(1e-9);
          expect(each[got.subpath]! - best).toBeLessThan(1e-9);
          // point(u) recomputes t from u: equal to a few ulps of the coordinates.
          const again = p.subpaths[got.subpath]!.point(got.u);
          expect(Math.hypot(again[0]! - got.point[0]!, again[1]! - got.point[1]!)).toBeLessThan(1e-12);
        }
      }
    });
  });

  test('bounds, length and transform are those of the subpaths; transform is exact pointwise', () => {
    const seed = SEED + 3;
    withSeed(seed, () => {
      const r = rng(seed);
      for (let trial = 0; trial < 30; trial++) {
        const p = randomPath(r);
        const b = p.bounds();
        for (let k = 0; k < 2; k++) {
          expect(b.min[k]).toBe(Math.min(...p.subpaths.map((s) => s.bounds().min[k]!)));
          expect(b.max[k]).toBe(Math.max(...p.subpaths.map((s) => s.bounds().max[k]!)));
        }
        const sum = p.subpaths.reduce((acc, s) => acc + s.length(), 0);
        expect(Math.abs(p.length() - sum)).toBeLessThan(2e-9); // each within its share of DEFAULT_ACCURACY
        const m = [r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-5, 5), 3];
        const t = p.transform(m);
        t.subpaths.forEach((s, i) => {
          const src = p.subpaths[i]!;
          for (const u of [src.domain[0], (src.domain[0] + src.domain[1]) / 3, src.domain[1]]) {
            const [x, y] = src.point(u);
            const [X, Y] = s.point(u);
            // One rounding per product and sum at coordinates ≲ 50: 1e-12 is a bound with margin.
            expect(Math.abs(X! - (m[0]! * x! + m[2]! * y! + m[4]!))).toBeLessThan(1e-12);
            expect(Math.abs(Y! - (m[1]! * x! + m[3]! * y! + m[5]!))).toBeLessThan(1e-12);
          }
        });
      }
    });
  });

  test('bad input: clear errors naming the argument', () => {
    const p = HermitePath.fromSVGPath('M0 0L1 0L0 1Z');
    expect(() => p.transform([1, 0, 0, 1, Number.NaN, 0])).toThrow(/matrix\[4\] must be a finite number, got NaN/);
    expect(() => p.transform([1, 0, 0] as never)).toThrow(/6 numbers/);
    expect(() => p.contains([0, Number.NaN])).toThrow(/q\[1\]/);
    expect(() => p.nearest([0])).toThrow(/q/);
    expect(() => new HermitePath([]).nearest([0, 0])).toThrow(/empty path/);
    expect(() => p.withFillRule('winding' as never)).toThrow(/fillRule must be one of 'nonzero', 'evenodd'/);
    expect(() => HermitePath.fromSVGPath('M0 0', { tol: 1 } as never)).toThrow(/not a known option/);
    expect(() => new HermitePath('M0 0' as never)).toThrow(/subpaths must be an array/);
    expect(() => p.subpath(1)).toThrow(/i must be an integer subpath index in \[0, 0\], got 1/);
    expect(() => p.length(-1)).toThrow(/accuracy/);
    const empty = HermitePath.fromSVGPath('');
    expect(empty.subpaths).toHaveLength(0);
    expect(empty.toSVGPath()).toBe('');
    expect(empty.length()).toBe(0);
    expect(empty.contains([0, 0])).toBe(false);
    expect(empty.bounds().min[0]).toBe(Number.POSITIVE_INFINITY);
  });
});
