import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { HermiteSpline, TANGENT_METHODS } from '../../src/index.ts';
import { assertVectorClose } from '../support/assert.ts';
import { fcParams } from '../support/rng.ts';

// Random splines for the edit properties: 3–8 points in 1–3 dimensions, any rule, open or closed, broken or not.
const splines = fc
  .record({
    n: fc.integer({ min: 3, max: 8 }),
    d: fc.integer({ min: 1, max: 3 }),
    method: fc.constantFrom(...TANGENT_METHODS),
    closed: fc.boolean(),
    alpha: fc.constantFrom(0, 0.5, 1),
    continuity: fc.double({ min: -1, max: 1, noNaN: true }),
  })
  .chain((c) =>
    fc
      .array(fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: c.d, maxLength: c.d }), {
        minLength: c.n,
        maxLength: c.n,
      })
      .map((points) => {
        // α > 0 needs distinct consecutive points (the library rejects coincident ones): keep them 1e-3 apart.
        const apart = points.every(
          (p, i) => Math.hypot(...p.map((x, k) => x - points[(i + 1) % points.length]![k]!)) > 1e-3,
        );
        const alpha = apart ? c.alpha : 0;
        const options = {
          method: c.method,
          alpha,
          ends: c.closed ? ('closed' as const) : undefined,
          ...(c.method === 'kochanek-bartels' ? { continuity: c.continuity } : {}),
        };
        return HermiteSpline.interpolate(points, options);
      }),
  );

const fraction = fc.double({ min: 0.001, max: 0.999, noNaN: true });

/** Rounding bound for comparing two evaluations of the same cubic: 1e-12 at coordinates ≤ 10 with tangents ≤ ~1e3. */
const SAME_CURVE = { abs: 1e-11 };

function grid(a: number, b: number, count = 40): number[] {
  return Array.from({ length: count + 1 }, (_, j) => (j === count ? b : a + ((b - a) * j) / count));
}

describe('insertKnot', () => {
  test('leaves the shape unchanged and adds one C2 knot', () => {
    fc.assert(
      fc.property(splines, fraction, (s, f) => {
        const [u0, uN] = s.domain;
        const u = u0 + f * (uN - u0);
        if (s.knots.includes(u)) return;
        const r = s.insertKnot(u);
        expect(r.pointCount).toBe(s.pointCount + 1);
        expect(r.segmentCount).toBe(s.segmentCount + 1);
        expect(r.closed).toBe(s.closed);
        for (const v of grid(u0, uN)) assertVectorClose(r.point(v), s.point(v), SAME_CURVE, `u=${v}`);
        const i = Array.from(r.knots).indexOf(u);
        expect(i).toBeGreaterThan(0);
        expect(r.continuityAt(i, 1e-8)).toBe('C2');
      }),
      fcParams(150),
    );
  });
  test('at an existing knot it returns an equal spline', () => {
    const s = HermiteSpline.interpolate([[0], [1], [3], [2]]);
    const r = s.insertKnot(2);
    expect(r.pointCount).toBe(4);
    expect(Array.from(r.sample(17))).toEqual(Array.from(s.sample(17)));
  });
  test('rejects u outside the open domain', () => {
    const s = HermiteSpline.interpolate([[0], [1], [3]]);
    expect(() => s.insertKnot(0)).toThrow(/u must lie strictly inside the domain \(0, 2\), got 0/);
    expect(() => s.insertKnot(Number.NaN)).toThrow(RangeError);
  });
});

describe('subspline and split', () => {
  test('a subspline traces the same points over its own parameters', () => {
    fc.assert(
      fc.property(splines, fraction, fraction, (s, f, g) => {
        const [u0, uN] = s.domain;
        const a = u0 + Math.min(f, g) * (uN - u0);
        const b = u0 + Math.max(f, g) * (uN - u0);
        if (!(a < b)) return;
        const piece = s.subspline(a, b);
        expect(piece.closed).toBe(false);
        expect(piece.domain).toEqual([a, b]);
        for (const v of grid(a, b)) assertVectorClose(piece.point(v), s.point(v), SAME_CURVE, `u=${v}`);
      }),
      fcParams(150),
    );
  });
  test('split gives two pieces that meet at u and together trace the curve', () => {
    fc.assert(
      fc.property(splines, fraction, (s, f) => {
        const [u0, uN] = s.domain;
        const u = u0 + f * (uN - u0);
        const [left, right] = s.split(u);
        expect(left.domain).toEqual([u0, u]);
        expect(right.domain).toEqual([u, uN]);
        assertVectorClose(left.point(u), right.point(u), { abs: 0 }, 'the pieces meet exactly');
        for (const v of grid(u0, u)) assertVectorClose(left.point(v), s.point(v), SAME_CURVE, `left u=${v}`);
        for (const v of grid(u, uN)) assertVectorClose(right.point(v), s.point(v), SAME_CURVE, `right u=${v}`);
      }),
      fcParams(150),
    );
  });
  test('a subspline ending on an interior knot takes the left-hand tangent there', () => {
    const s = new HermiteSpline({
      points: [[0], [1], [0]],
      inTangents: [[1], [2], [1]],
      outTangents: [[1], [-3], [1]],
    });
    const piece = s.subspline(0, 1);
    expect(piece.pointCount).toBe(2);
    expect(Array.from(piece.inTangent(1))).toEqual([2]);
  });
  test('bad ranges are rejected', () => {
    const s = HermiteSpline.interpolate([[0], [1], [3]]);
    expect(() => s.subspline(1, 1)).toThrow(/subspline needs 0 ≤ u0 < u1 ≤ 2, got u0 = 1, u1 = 1/);
    expect(() => s.subspline(-1, 1)).toThrow(RangeError);
    expect(() => s.split(2)).toThrow(/strictly inside/);
  });
});

describe('reverse', () => {
  test('traces the curve backwards over the same domain and keeps every continuity class', () => {
    fc.assert(
      fc.property(splines, (s) => {
        const r = s.reverse();
        const [u0, uN] = s.domain;
        expect(r.domain).toEqual([u0, uN]);
        expect(r.closed).toBe(s.closed);
        for (const v of grid(u0, uN)) assertVectorClose(r.point(u0 + uN - v), s.point(v), SAME_CURVE, `u=${v}`);
        const n = s.pointCount;
        const lo = s.closed ? 0 : 1;
        const hi = s.closed ? n - 1 : n - 2;
        for (let i = lo; i <= hi; i++) {
          const mirror = s.closed ? (n - i) % n : n - 1 - i;
          expect(r.continuityAt(mirror, 1e-8)).toBe(s.continuityAt(i, 1e-8));
        }
      }),
      fcParams(150),
    );
  });
  test('a closed spline keeps point 0 as its start', () => {
    const s = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 0],
        [1, 1],
      ],
      { ends: 'closed' },
    );
    const r = s.reverse();
    expect(Array.from(r.knotPoint(0))).toEqual([0, 0]);
    expect(Array.from(r.knotPoint(1))).toEqual([1, 1]);
  });
});
