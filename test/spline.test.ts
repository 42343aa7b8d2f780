import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { HermiteSpline, TANGENT_METHODS, type TangentMethod } from '../src/index.ts';
import { assertClose, assertVectorClose } from './support/assert.ts';
import { PARABOLA, splineOf } from './support/oracles.ts';
import { fcParams, rng, SEED, withSeed } from './support/rng.ts';

const EPS = Number.EPSILON;

// Random finite point sets for property tests: 2–9 points in 1–4 dimensions, coordinates in [−10, 10].
const pointSet = fc.tuple(fc.integer({ min: 2, max: 9 }), fc.integer({ min: 1, max: 4 })).chain(([n, d]) =>
  fc.array(fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: d, maxLength: d }), {
    minLength: n,
    maxLength: n,
  }),
);
const increasingKnots = (n: number) =>
  fc.array(fc.double({ min: 0.05, max: 5, noNaN: true }), { minLength: n - 1, maxLength: n - 1 }).map((steps) => {
    const k = [0];
    for (const s of steps) k.push(k[k.length - 1]! + s);
    return k;
  });

const magnitude = (points: number[][]) => Math.max(1, ...points.flat().map(Math.abs));

describe('evaluation against analytic curves', () => {
  test('p0=(0,0), m0=(1,0), p1=(1,1), m1=(1,2) is exactly (u, u²)', () => {
    const s = splineOf(PARABOLA);
    for (let j = 0; j <= 16; j++) {
      const u = j / 16;
      // Dyadic u: every operation is exact, so the result is exact.
      expect(Array.from(s.point(u))).toEqual([u, u * u]);
      expect(Array.from(s.derivative(u))).toEqual([1, 2 * u]);
      expect(Array.from(s.derivative(u, 2))).toEqual([0, 2]);
      expect(Array.from(s.derivative(u, 3))).toEqual([0, 0]);
    }
  });

  test('on knots [2, 5] the tangents are per unit of u: x(u) = u³ is reproduced', () => {
    // x = u³ on [2, 5]: x(2) = 8, x(5) = 125, x'(2) = 12, x'(5) = 75.
    const s = new HermiteSpline({ points: [[8], [125]], tangents: [[12], [75]], knots: [2, 5] });
    for (const u of [2, 2.5, 3, 3.7, 4.25, 5]) {
      assertClose(s.point(u)[0]!, u ** 3, { rel: 4 * EPS }, `x(${u})`);
      assertClose(s.derivative(u)[0]!, 3 * u * u, { rel: 16 * EPS }, `x'(${u})`);
      assertClose(s.derivative(u, 2)[0]!, 6 * u, { rel: 64 * EPS }, `x''(${u})`);
      assertClose(s.derivative(u, 3)[0]!, 6, { rel: 256 * EPS }, `x'''(${u})`);
      expect(s.derivative(u, 4)[0]).toBe(0);
    }
  });

  test('natural spline with clamped ends reproduces a cubic polynomial exactly', () => {
    const f = (u: number) => 0.5 * u ** 3 - 2 * u ** 2 + u - 3;
    const df = (u: number) => 1.5 * u ** 2 - 4 * u + 1;
    const knots = [-1, 0, 0.5, 2, 3.25, 4];
    const s = HermiteSpline.interpolate(
      knots.map((u) => [f(u)]),
      { method: 'natural', knots, ends: [[df(-1)], [df(4)]] },
    );
    // Tangents come from a 6×6 tridiagonal solve: a few hundred ulps of the largest value (|f| ≤ 25 on [−1, 4]).
    for (let j = 0; j <= 50; j++) {
      const u = -1 + j / 10;
      assertClose(s.point(u)[0]!, f(u), { abs: 1e-13 }, `x(${u})`);
      assertClose(s.derivative(u)[0]!, df(u), { abs: 1e-12 }, `x'(${u})`);
    }
  });
});

describe('parameter location and extrapolation', () => {
  const s = HermiteSpline.interpolate([[0], [1], [4], [9]], { knots: [0, 1, 2, 3] });
  test('an interior knot uses the segment that starts there; u_N the end of the last', () => {
    expect(s.locate(1)).toEqual({ segment: 1, t: 0 });
    expect(s.locate(2)).toEqual({ segment: 2, t: 0 });
    expect(s.locate(3)).toEqual({ segment: 2, t: 1 });
    expect(s.locate(0)).toEqual({ segment: 0, t: 0 });
  });
  test('an open spline extrapolates its end segments', () => {
    expect(s.locate(-0.5)).toEqual({ segment: 0, t: -0.5 });
    expect(s.locate(4)).toEqual({ segment: 2, t: 2 });
  });
  test('a closed spline wraps, with u_N the end of the last segment', () => {
    const c = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 0],
        [1, 1],
        [0, 1],
      ],
      { ends: 'closed' },
    );
    expect(c.domain).toEqual([0, 4]);
    expect(c.locate(4)).toEqual({ segment: 3, t: 1 });
    expect(c.locate(5.25)).toEqual({ segment: 1, t: 0.25 });
    expect(c.locate(-0.75)).toEqual({ segment: 3, t: 0.25 });
    assertVectorClose(c.point(4), c.point(0), { abs: 1e-15 }, 'closure');
    assertVectorClose(c.point(-0.75), c.point(3.25), { abs: 1e-15 }, 'wrap');
  });
});

describe('sampling', () => {
  test('sample(count) equals point(u) at evenly spaced u, both ends included', () => {
    const r = rng(SEED);
    withSeed(r.seed, () => {
      for (const dim of [1, 2, 3, 5]) {
        const points = r.points(r.int(2, 40), dim, -100, 100);
        const s = HermiteSpline.interpolate(points, { alpha: 0.5 });
        const count = r.int(2, 500);
        const flat = s.sample(count);
        expect(flat.length).toBe(count * dim);
        const [u0, uN] = s.domain;
        const step = (uN - u0) / (count - 1);
        for (let j = 0; j < count; j++) {
          const u = j === count - 1 ? uN : u0 + j * step;
          assertVectorClose(flat.subarray(j * dim, (j + 1) * dim), s.point(u), { abs: 0 }, `sample ${j}`);
        }
        assertVectorClose(flat.subarray(0, dim), points[0]!, { abs: 1e-13 }, 'first');
        assertVectorClose(flat.subarray((count - 1) * dim), points[points.length - 1]!, { abs: 1e-13 }, 'last');
      }
    });
  });
  test('sample writes into out and returns it', () => {
    const s = HermiteSpline.interpolate([
      [0, 0],
      [1, 1],
      [2, 0],
    ]);
    const out = new Float64Array(20);
    expect(s.sample(10, out)).toBe(out);
  });
  test('sampleAt gives points or derivatives at arbitrary u', () => {
    const s = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 3],
        [2, 0],
        [5, 5],
      ],
      { alpha: 1 },
    );
    const us = [0.3, 2.9, 0, s.domain[1], 1.7];
    const pts = s.sampleAt(us);
    const d1 = s.sampleAt(us, undefined, 1);
    us.forEach((u, j) => {
      assertVectorClose(pts.subarray(2 * j, 2 * j + 2), s.point(u), { abs: 0 }, `point ${u}`);
      assertVectorClose(d1.subarray(2 * j, 2 * j + 2), s.derivative(u), { abs: 0 }, `derivative ${u}`);
    });
  });
});

describe('properties of every rule', () => {
  const methods = TANGENT_METHODS;
  test.each(methods)(
    '%s interpolates its points at the knots, open and closed, uniform and not',
    (method: TangentMethod) => {
      const cases = pointSet.chain((points) =>
        fc.tuple(fc.constant(points), increasingKnots(points.length + 1), fc.boolean(), fc.boolean()),
      );
      fc.assert(
        fc.property(cases, ([points, randomKnots, closed, uniform]) => {
          if (closed && points.length < 3) return;
          const n = points.length;
          const knots = uniform ? undefined : randomKnots.slice(0, closed ? n + 1 : n);
          const s = HermiteSpline.interpolate(points, { method, knots, ends: closed ? 'closed' : undefined });
          const k = s.knots;
          const tol = { abs: 64 * EPS * magnitude(points) };
          for (const [i, p] of points.entries()) assertVectorClose(s.point(k[i]!), p, tol, `point ${i}`);
          if (closed) assertVectorClose(s.point(k[n]!), points[0]!, tol, 'closing point');
        }),
        fcParams(100),
      );
    },
  );

  test.each(methods)('%s never yields NaN on finite input', (method: TangentMethod) => {
    fc.assert(
      fc.property(pointSet, (points) => {
        const s = HermiteSpline.interpolate(points, { method });
        const flat = s.sample(64);
        expect(flat.every(Number.isFinite)).toBe(true);
        for (let i = 1; i < points.length - 1; i++)
          expect(s.derivative(s.knots[i]!, 2).every(Number.isFinite)).toBe(true);
      }),
      fcParams(100),
    );
  });

  test.each(methods)('%s commutes with rotation, translation and uniform scaling', (method: TangentMethod) => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true })), {
          minLength: 3,
          maxLength: 8,
        }),
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
        fc.double({ min: 0.25, max: 4, noNaN: true }),
        (pts, angle, scale) => {
          // Monotone and Akima work per coordinate, so they are only translation/scale-equivariant, not rotation.
          const perCoordinate = method === 'monotone' || method === 'akima' || method === 'makima';
          const c = perCoordinate ? 1 : Math.cos(angle);
          const sn = perCoordinate ? 0 : Math.sin(angle);
          const map = (p: readonly number[]) => [
            scale * (c * p[0]! - sn * p[1]!) + 3,
            scale * (sn * p[0]! + c * p[1]!) - 7,
          ];
          const points = pts.map((p) => [...p]);
          const a = HermiteSpline.interpolate(points, { method });
          const b = HermiteSpline.interpolate(points.map(map), { method });
          const [u0, uN] = a.domain;
          for (let j = 0; j <= 20; j++) {
            const u = u0 + ((uN - u0) * j) / 20;
            // Rounding in the rule scales with the coordinates (≤ 5·4 + 7): allow 1e-12 absolute.
            assertVectorClose(b.point(u), map(Array.from(a.point(u))), { abs: 1e-12 }, `u=${u}`);
          }
        },
      ),
      fcParams(60),
    );
  });
});

describe('continuity', () => {
  test('C1 rules give C1 (or better) at every interior knot; natural gives C2 everywhere', () => {
    fc.assert(
      fc.property(
        pointSet.filter((p) => p.length >= 3),
        (points) => {
          for (const method of [
            'catmull-rom',
            'cardinal',
            'finite-difference',
            'monotone',
            'akima',
            'makima',
          ] as const) {
            const s = HermiteSpline.interpolate(points, { method });
            for (let i = 1; i < points.length - 1; i++) expect(['C1', 'C2']).toContain(s.continuityAt(i));
          }
          const natural = HermiteSpline.interpolate(points, { method: 'natural' });
          for (let i = 1; i < points.length - 1; i++) expect(natural.continuityAt(i, 1e-8)).toBe('C2');
          if (points.length >= 3) {
            const closed = HermiteSpline.interpolate(points, { method: 'natural', ends: 'closed' });
            for (let i = 0; i < points.length; i++) expect(closed.continuityAt(i, 1e-8)).toBe('C2');
          }
        },
      ),
      fcParams(100),
    );
  });

  test('Kochanek–Bartels continuity ≠ 0 breaks C1, leaving G0', () => {
    const s = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 1],
        [2, 0],
        [3, 1],
      ],
      { method: 'kochanek-bartels', continuity: 0.5 },
    );
    expect(s.continuityAt(1)).toBe('G0');
  });

  test('withContinuity raises a G0 join to G1, C1 and C2, and continuityAt reports each', () => {
    const points = [
      [0, 0],
      [1, 2],
      [3, 1],
      [4, 3],
    ];
    const s = new HermiteSpline({
      points,
      inTangents: [
        [1, 0],
        [2, 1],
        [1, 1],
        [1, 0],
      ],
      outTangents: [
        [1, 0],
        [0.5, -1],
        [1, 1],
        [1, 0],
      ],
    });
    expect(s.continuityAt(1)).toBe('G0');
    const g1 = s.withContinuity(1, 'G1');
    expect(g1.continuityAt(1)).toBe('G1');
    // G1 keeps both magnitudes (the TechNote's α = |in|/|out|).
    assertClose(Math.hypot(...g1.inTangent(1)), Math.hypot(2, 1), { rel: 4 * EPS }, '|in|');
    assertVectorClose(g1.outTangent(1), [0.5, -1], { abs: 0 }, 'out kept');
    const c1 = s.withContinuity(1, 'C1');
    expect(c1.continuityAt(1)).toBe('C1');
    const c2 = s.withContinuity(1, 'C2');
    expect(c2.continuityAt(1)).toBe('C2');
    // Second derivatives from each side agree: x″ is linear in u, so 2⁻³⁰ to the left moves it by ~|x‴|·1e-9.
    const left = c2.sampleAt([1 - 2 ** -30], undefined, 2);
    assertVectorClose(left, c2.derivative(1, 2), { abs: 1e-7 }, 'x″ from both sides');
    assertVectorClose(c2.knotPoint(1), points[1]!, { abs: 0 }, 'points kept');
    // The original is unchanged: splines are values.
    expect(s.continuityAt(1)).toBe('G0');
    expect(s.withContinuity(1, 'G0').continuityAt(1)).toBe('G0');
  });

  test('C2 enforcement on a closed spline works at the wrap knot 0', () => {
    const s = HermiteSpline.interpolate(
      [
        [0, 0],
        [2, 0],
        [2, 1],
        [0, 3],
      ],
      { ends: 'closed', alpha: 0.5 },
    );
    expect(s.continuityAt(0)).toBe('C1');
    expect(s.withContinuity(0, 'C2').continuityAt(0)).toBe('C2');
  });
});

describe('values, not references', () => {
  test('with… methods return new splines and leave the original alone', () => {
    const s = HermiteSpline.interpolate([
      [0, 0],
      [1, 1],
      [2, 0],
    ]);
    const before = s.sample(32);
    const moved = s.withPoint(1, [1, 5]);
    const turned = s.withTangent(1, 'both', [0, 3]);
    expect(Array.from(moved.knotPoint(1))).toEqual([1, 5]);
    expect(Array.from(turned.inTangent(1))).toEqual([0, 3]);
    expect(Array.from(turned.outTangent(1))).toEqual([0, 3]);
    expect(Array.from(s.sample(32))).toEqual(Array.from(before));
    const k = s.knots;
    k[0] = 99;
    expect(s.knots[0]).toBe(0);
  });
  test('the constructor copies its input', () => {
    const points = [
      [0, 0],
      [1, 1],
    ];
    const s = new HermiteSpline({
      points,
      tangents: [
        [1, 1],
        [1, 1],
      ],
    });
    points[0]![0] = 5;
    expect(s.knotPoint(0)[0]).toBe(0);
  });
});

describe('Bézier form', () => {
  test('segmentBezier evaluated by de Casteljau equals the Hermite segment', () => {
    const r = rng(SEED + 1);
    withSeed(r.seed, () => {
      const points = r.points(12, 3, -10, 10);
      const s = HermiteSpline.interpolate(points, {
        method: 'kochanek-bartels',
        tension: 0.2,
        continuity: -0.3,
        bias: 0.4,
        alpha: 0.5,
      });
      const knots = s.knots;
      for (let i = 0; i < s.segmentCount; i++) {
        const b = s.segmentBezier(i);
        for (const t of [0, 0.1, 0.37, 0.5, 0.81, 1]) {
          const p = new Float64Array(3);
          for (let k = 0; k < 3; k++) {
            const [b0, b1, b2, b3] = [b[k]!, b[3 + k]!, b[6 + k]!, b[9 + k]!];
            const l1 = [b0 + t * (b1 - b0), b1 + t * (b2 - b1), b2 + t * (b3 - b2)];
            const l2 = [l1[0]! + t * (l1[1]! - l1[0]!), l1[1]! + t * (l1[2]! - l1[1]!)];
            p[k] = l2[0]! + t * (l2[1]! - l2[0]!);
          }
          // At t = 1 the spline's own point is the next segment's start, which is the point p_{i+1} itself.
          const hermite = t === 1 ? s.knotPoint(i + 1) : s.point(knots[i]! + t * (knots[i + 1]! - knots[i]!));
          // Both forms round differently: allow 1e-13 at coordinates ≤ 10 (≈ 50 ulps).
          assertVectorClose(p, hermite, { abs: 1e-13 }, `segment ${i} t=${t}`);
        }
      }
    });
  });
});

describe('segments', () => {
  test('segment(i).point(t) equals point(u_i + t·h_i), with R0 = h·out_i and R1 = h·in_{i+1}', () => {
    const r = rng(SEED + 2);
    withSeed(r.seed, () => {
      const s = HermiteSpline.interpolate(r.points(7, 2, -5, 5), {
        method: 'natural',
        knots: [0, 0.5, 2, 2.25, 4, 7, 8],
      });
      const k = s.knots;
      for (let i = 0; i < s.segmentCount; i++) {
        const seg = s.segment(i);
        const h = k[i + 1]! - k[i]!;
        const g = seg.geometry;
        assertVectorClose(
          g.subarray(4, 6),
          Array.from(s.outTangent(i), (x) => h * x),
          { abs: 0 },
          'R0',
        );
        assertVectorClose(
          g.subarray(6, 8),
          Array.from(s.inTangent(i + 1), (x) => h * x),
          { abs: 0 },
          'R1',
        );
        for (const t of [0, 0.25, 0.6, 0.99]) {
          // Different evaluation orders: a few ulps of coordinates ≤ ~20.
          assertVectorClose(seg.point(t), s.point(k[i]! + t * h), { abs: 1e-13 }, `segment ${i} t=${t}`);
        }
      }
    });
  });
});
