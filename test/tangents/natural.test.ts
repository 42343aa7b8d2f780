import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { HermiteSpline, type InterpolateOptions } from '../../src/index.ts';
import { naturalRule, naturalTangents } from '../../src/tangents/natural.ts';
import type { ResolvedEnds, TangentProblem, Tangents } from '../../src/tangents/types.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { fcParams, type Rng, rng, withSeed } from '../support/rng.ts';
import { makeProblem } from '../support/tangent-problem.ts';

function problem(points: number[][], knots: number[], ends: ResolvedEnds = { kind: 'default' }, closed = false) {
  return makeProblem(points, knots, { ends, closed });
}

/** A random problem: n points in [−10, 10]^d, knot spacings in [0.2, 2] from a random origin. */
function randomProblem(
  r: Rng,
  n: number,
  d: number,
  ends: 'default' | 'natural' | 'clamped' | 'not-a-knot',
  closed = false,
): TangentProblem {
  const knots = [r.uniform(-5, 5)];
  for (let i = 0; i < (closed ? n : n - 1); i++) knots.push(knots[i]! + r.uniform(0.2, 2));
  const vec = () => Float64Array.from({ length: d }, () => r.uniform(-3, 3));
  const e: ResolvedEnds = ends === 'clamped' ? { kind: 'clamped', start: vec(), end: vec() } : { kind: ends };
  return problem(r.points(n, d, -10, 10), knots, e, closed);
}

/** x″ at the start (t = 0) and end (t = 1) of segment i, and x‴ on it, for coordinate k (docs/design.md §3: R = h·m). */
function segmentDerivatives(p: TangentProblem, t: Tangents, i: number, k: number) {
  const { dimension: d, count: n, points, knots } = p;
  const j = (i + 1) % n;
  const h = knots[i + 1]! - knots[i]!;
  const p0 = points[i * d + k]!;
  const p1 = points[j * d + k]!;
  const r0 = h * t.outTangents[i * d + k]!;
  const r1 = h * t.inTangents[j * d + k]!;
  return {
    start: (-6 * p0 + 6 * p1 - 4 * r0 - 2 * r1) / (h * h),
    end: (6 * p0 - 6 * p1 + 2 * r0 + 4 * r1) / (h * h),
    third: (12 * p0 - 12 * p1 + 6 * r0 + 6 * r1) / (h * h * h),
  };
}

// Derivative checks: with |x| ≤ 10, h ≥ 0.2 the terms of x″ are ≤ ~1e4 and the tangents carry ~1e-14 relative error,
// so x″ and x‴ are exact to ~1e-11; 1e-9 abs + rel is a wide margin, and a wrong row would be off by O(1).
const DERIV = { abs: 1e-9, rel: 1e-9 };
// Golden SciPy values: SciPy's own error is ≤ ~1e-13 relative (its periodic path, checked against exact rational
// solves), ours ≤ ~1e-14, so 1e-12 abs + rel.
const GOLD = { abs: 1e-12, rel: 1e-12 };
const OPEN_ENDS = ['default', 'natural', 'clamped', 'not-a-knot'] as const;
const arb = (min: number) =>
  fc.record({ n: fc.integer({ min, max: 12 }), d: fc.integer({ min: 1, max: 3 }), seed: fc.nat() });

describe('naturalTangents: SciPy 1.17.1 CubicSpline golden values', () => {
  // x = [0, 1, 3, 3.5, 6]; y = [0, 2, 1, 4, 0]   (docs/formulas.md F11's non-uniform example)
  const x = [0, 1, 3, 3.5, 6];
  const y = [[0], [2], [1], [4], [0]];
  test("bc_type='natural' (and the default ends)", () => {
    // CubicSpline(x, y, bc_type='natural')(x, 1)
    const want = [3.0354368932038835, -0.07087378640776691, 4.854368932038835, 5.506796116504853, -5.153398058252423];
    assertVectorClose(naturalTangents(problem(y, x, { kind: 'natural' })).outTangents, want, GOLD);
    assertVectorClose(naturalTangents(problem(y, x)).outTangents, want, GOLD);
  });
  test("bc_type='not-a-knot'", () => {
    // CubicSpline(x, y)(x, 1)
    const want = [6.040350877192983, -0.9713450292397668, 4.247368421052634, 7.249415204678357, -23.029824561403483];
    assertVectorClose(naturalTangents(problem(y, x, { kind: 'not-a-knot' })).outTangents, want, GOLD);
  });
  test('bc_type=((1, 1.0), (1, -2.0)) (clamped)', () => {
    // CubicSpline(x, y, bc_type=((1, 1.0), (1, -2.0)))(x, 1)
    const ends = { kind: 'clamped', start: Float64Array.of(1), end: Float64Array.of(-2) } as const;
    const want = [1.0, 0.6000000000000001, 4.8999999999999995, 5.225, -1.999999999999993];
    assertVectorClose(naturalTangents(problem(y, x, ends)).outTangents, want, GOLD);
  });
  test("bc_type='periodic' on the points with point 0 appended at u = 7.5 (closed)", () => {
    // CubicSpline(x + [7.5], y + [0], bc_type='periodic')(x + [7.5], 1)[:5]
    const want = [2.2671528588098013, 0.17304550758459736, 4.927421236872813, 5.2631855309218185, -2.595332555425904];
    assertVectorClose(naturalTangents(problem(y, [...x, 7.5], { kind: 'default' }, true)).outTangents, want, GOLD);
  });
  test('two columns at once equal SciPy on a 2-D y', () => {
    // CubicSpline(x, np.array([y, [1, -1, 0, 2, 5]]).T, bc_type='natural')(x, 1).ravel()
    const want = [
      3.0354368932038835, -2.1914239482200646, -0.07087378640776691, -1.6171521035598704, 4.854368932038835,
      3.585760517799353, 5.506796116504853, 3.814886731391585, -5.153398058252423, -0.10744336569579183,
    ];
    const pts = y.map((p, i) => [p[0]!, [1, -1, 0, 2, 5][i]!]);
    assertVectorClose(naturalTangents(problem(pts, x, { kind: 'natural' })).outTangents, want, GOLD);
  });
  test("SciPy's special cases: n = 3 not-a-knot is the parabola, a closed pair is SciPy's 3-sample periodic", () => {
    // CubicSpline([0, 1, 3], [0, 2, 1])([0, 1, 3], 1)
    const nak3 = naturalTangents(problem([[0], [2], [1]], [0, 1, 3], { kind: 'not-a-knot' })).outTangents;
    assertVectorClose(nak3, [2.8333333333333335, 1.1666666666666665, -2.1666666666666665], GOLD);
    // CubicSpline([0, 1, 3], [0, 2, 0], bc_type='periodic')([0, 1, 3], 1)[:2]
    assertVectorClose(
      naturalTangents(problem([[0], [2]], [0, 1, 3], { kind: 'default' }, true)).outTangents,
      [1, 1],
      GOLD,
    );
  });
});

describe('naturalTangents: properties', () => {
  test('C2 at every interior knot, for every end condition', () => {
    fc.assert(
      fc.property(arb(3), fc.constantFrom(...OPEN_ENDS), ({ n, d, seed }, ends) =>
        withSeed(seed, () => {
          const p = randomProblem(rng(seed), n, d, ends);
          const t = naturalTangents(p);
          expect(t.inTangents).toBe(t.outTangents);
          for (let i = 1; i < n - 1; i++) {
            for (let k = 0; k < d; k++) {
              const left = segmentDerivatives(p, t, i - 1, k).end;
              assertClose(segmentDerivatives(p, t, i, k).start, left, DERIV, `x″ at knot ${i}, coordinate ${k}`);
            }
          }
        }),
      ),
      fcParams(),
    );
  });

  test("'default' and 'natural' ends have x″ = 0; 'clamped' ends are the given vectors", () => {
    fc.assert(
      fc.property(arb(2), fc.constantFrom('default', 'natural', 'clamped' as const), ({ n, d, seed }, ends) =>
        withSeed(seed, () => {
          const p = randomProblem(rng(seed), n, d, ends);
          const t = naturalTangents(p);
          for (let k = 0; k < d; k++) {
            if (p.ends.kind === 'clamped') {
              expect(t.outTangents[k]).toBe(p.ends.start[k]);
              expect(t.outTangents[(n - 1) * d + k]).toBe(p.ends.end[k]);
            } else {
              assertClose(segmentDerivatives(p, t, 0, k).start, 0, DERIV, `x″(u₀)[${k}]`);
              assertClose(segmentDerivatives(p, t, n - 2, k).end, 0, DERIV, `x″(u_n−1)[${k}]`);
            }
          }
        }),
      ),
      fcParams(),
    );
  });

  test("'not-a-knot' has equal x‴ across knots 1 and n−2 (n ≥ 4); n = 3 is one parabola; n = 2 the chord", () => {
    fc.assert(
      fc.property(arb(2), ({ n, d, seed }) =>
        withSeed(seed, () => {
          const p = randomProblem(rng(seed), n, d, 'not-a-knot');
          const t = naturalTangents(p);
          for (let k = 0; k < d; k++) {
            if (n === 2) {
              const chord = (p.points[d + k]! - p.points[k]!) / (p.knots[1]! - p.knots[0]!);
              assertVectorClose([t.outTangents[k]!, t.outTangents[d + k]!], [chord, chord], DERIV, 'chord');
            } else if (n === 3) {
              for (const i of [0, 1]) assertClose(segmentDerivatives(p, t, i, k).third, 0, DERIV, `x‴ on ${i}`);
            } else {
              const third = (i: number) => segmentDerivatives(p, t, i, k).third;
              assertClose(third(1), third(0), DERIV, `x‴ across knot 1[${k}]`);
              assertClose(third(n - 2), third(n - 3), DERIV, `x‴ across knot n−2[${k}]`);
            }
          }
        }),
      ),
      fcParams(),
    );
  });

  test('closed splines are periodic: equal x′ and x″ at every knot, including the wrap u_n ≡ u_0', () => {
    fc.assert(
      fc.property(arb(2), ({ n, d, seed }) =>
        withSeed(seed, () => {
          const p = randomProblem(rng(seed), n, d, 'default', true);
          const t = naturalTangents(p);
          expect(t.outTangents.length).toBe(n * d);
          for (let i = 0; i < n; i++) {
            for (let k = 0; k < d; k++) {
              const left = segmentDerivatives(p, t, (i - 1 + n) % n, k).end;
              assertClose(segmentDerivatives(p, t, i, k).start, left, DERIV, `x″ at knot ${i}[${k}]`);
            }
          }
        }),
      ),
      fcParams(),
    );
  });

  test('reproduces a cubic polynomial exactly with clamped ends from its derivative (and with not-a-knot, n ≥ 4)', () => {
    fc.assert(
      fc.property(arb(2), ({ n, d, seed }) =>
        withSeed(seed, () => {
          const r = rng(seed);
          const base = randomProblem(r, n, d, 'default');
          const c = Array.from({ length: d }, () => [
            r.uniform(-2, 2),
            r.uniform(-2, 2),
            r.uniform(-1, 1),
            r.uniform(-1, 1),
          ]);
          const f = (u: number, k: number) => c[k]![0]! + u * (c[k]![1]! + u * (c[k]![2]! + u * c[k]![3]!));
          const df = (u: number, k: number) => c[k]![1]! + u * (2 * c[k]![2]! + 3 * u * c[k]![3]!);
          const knots = Array.from(base.knots);
          const points = knots.map((u) => Array.from({ length: d }, (_, k) => f(u, k)));
          const slope = (u: number) => Float64Array.from({ length: d }, (_, k) => df(u, k));
          const want = knots.flatMap((u) => Array.from(slope(u)));
          const ends = { kind: 'clamped', start: slope(knots[0]!), end: slope(knots[n - 1]!) } as const;
          assertVectorClose(naturalTangents(problem(points, knots, ends)).outTangents, want, DERIV, 'clamped');
          if (n >= 4) {
            const nak = naturalTangents(problem(points, knots, { kind: 'not-a-knot' })).outTangents;
            assertVectorClose(nak, want, DERIV, 'not-a-knot');
          }
        }),
      ),
      fcParams(100),
    );
  });

  test('finite on random input at any scale (coordinates 1e-7 … 1e7, spacings spanning 1e6)', () => {
    const r = rng();
    for (let trial = 0; trial < 200; trial++) {
      const n = r.int(2, 10);
      const scale = 10 ** r.uniform(-7, 7);
      const knots = [0];
      for (let i = 0; i < n; i++) knots.push(knots[i]! + 10 ** r.uniform(-3, 3));
      const pts = r.points(n, 2, -scale, scale);
      for (const kind of OPEN_ENDS) {
        const ends: ResolvedEnds =
          kind === 'clamped' ? { kind, start: Float64Array.of(1, -1), end: Float64Array.of(0, 2) } : { kind };
        const m = naturalTangents(problem(pts, knots.slice(0, n), ends)).outTangents;
        expect(m.every(Number.isFinite), `${kind} trial ${trial}`).toBe(true);
      }
      expect(naturalTangents(problem(pts, knots, { kind: 'default' }, true)).outTangents.every(Number.isFinite)).toBe(
        true,
      );
    }
  });

  test('equivariant: translating points keeps the tangents, scaling points scales them, u → a·u + b divides by a', () => {
    fc.assert(
      fc.property(arb(2), fc.constantFrom(...OPEN_ENDS, 'closed' as const), ({ n, d, seed }, kind) =>
        withSeed(seed, () => {
          const r = rng(seed);
          const closed = kind === 'closed';
          const p = randomProblem(r, n, d, closed ? 'natural' : kind, closed);
          const m = naturalTangents(p).outTangents;
          const shift = r.points(1, d, -100, 100)[0]!;
          const s = r.uniform(-5, 5);
          const a = r.uniform(0.1, 10);
          const b = r.uniform(-50, 50);
          const ends = p.ends;
          const scaleEnds = (f: number): ResolvedEnds =>
            ends.kind === 'clamped'
              ? { kind: 'clamped', start: ends.start.map((v) => v * f), end: ends.end.map((v) => v * f) }
              : ends;
          const moved = { ...p, points: p.points.map((v, i) => v + shift[i % d]!) };
          assertVectorClose(naturalTangents(moved).outTangents, m, { abs: 1e-10, rel: 1e-10 }, 'translated');
          const scaled = { ...p, points: p.points.map((v) => v * s), ends: scaleEnds(s) };
          assertVectorClose(
            naturalTangents(scaled).outTangents,
            m.map((v) => v * s),
            { abs: 1e-10, rel: 1e-10 },
            'scaled',
          );
          const reknotted = { ...p, knots: p.knots.map((u) => a * u + b), ends: scaleEnds(1 / a) };
          assertVectorClose(
            naturalTangents(reknotted).outTangents,
            m.map((v) => v / a),
            { abs: 1e-10, rel: 1e-10 },
            'knots',
          );
        }),
      ),
      fcParams(),
    );
  });
});

describe('naturalTangents: degenerate input and errors', () => {
  test('two points give the straight chord for every open end but clamped', () => {
    for (const kind of ['default', 'natural', 'not-a-knot'] as const) {
      const m = naturalTangents(
        problem(
          [
            [1, 2],
            [4, -2],
          ],
          [1, 3],
          { kind },
        ),
      ).outTangents;
      assertVectorClose(m, [1.5, -2, 1.5, -2], { abs: 1e-15 }, kind);
    }
  });

  test('a closed pair gives m = (h₀δ₁ + h₁δ₀)/(h₀ + h₁) at both knots', () => {
    const m = naturalTangents(problem([[0], [3]], [0, 1, 4], { kind: 'default' }, true)).outTangents;
    const want = (1 * (-3 / 3) + 3 * 3) / 4;
    assertVectorClose(m, [want, want], { abs: 1e-15 });
  });

  test('throws a RangeError for fewer than 2 points or an unknown end kind', () => {
    expect(() => naturalTangents(problem([[0]], [0]))).toThrow(/at least 2 points.*got 1/);
    const bad = { kind: 'periodic' } as unknown as ResolvedEnds;
    expect(() => naturalTangents(problem([[0], [1]], [0, 1], bad))).toThrow(RangeError);
    expect(() => naturalTangents(problem([[0], [1]], [0, 1], bad))).toThrow(
      /ends for method 'natural' must be one of .*got "periodic"/,
    );
  });

  test("naturalRule describes method 'natural' and delegates to naturalTangents", () => {
    expect(naturalRule).toMatchObject({ method: 'natural', minPoints: 2, minPointsClosed: 2, options: [] });
    expect([...naturalRule.ends].sort()).toEqual(['clamped', 'default', 'natural', 'not-a-knot']);
    const p = problem([[0], [2], [1], [4]], [0, 1, 3, 3.5]);
    expect(naturalRule.tangents(p, {}).outTangents).toEqual(naturalTangents(p).outTangents);
  });
});

describe("ends: [start, end] per end (SciPy's bc_type per end; issue 15 item 4)", () => {
  const pts = [[0], [2], [1], [4], [0]];
  test('a second-derivative end gives that x″ exactly up to rounding, with not-a-knot at the other end', () => {
    const s = HermiteSpline.interpolate(pts, {
      method: 'natural',
      knots: [0, 1, 3, 3.5, 6],
      ends: ['not-a-knot', { derivative: 2, value: [0.75] }],
    });
    // x″ at u = 6 from the segment's cubic: a few ulps of the data scale (≤ 10 after the h⁻² factors); 1e-12.
    assertClose(s.derivative(6, 2)[0]!, 0.75, { abs: 1e-12 }, "x''(6)");
    // not-a-knot: x‴ equal on the first two segments.
    assertClose(s.derivative(0.5, 3)[0]!, s.derivative(2, 3)[0]!, { abs: 1e-12 }, "x'''");
  });

  test.each([
    [
      ['not-a-knot', [1]],
      'catmull-rom',
      /^options\.ends\[0\] = "not-a-knot" is not supported by method 'catmull-rom'$/,
    ],
    [[{ derivative: 3, value: [1] }, 'natural'], 'natural', /^options\.ends\[0\]\.derivative must be 1 or 2, got 3$/],
    [['natural', { derivative: 2, value: [1, 2] }], 'natural', /^options\.ends\[1\]\.value must have 1 coordinates/],
    [['natural', { derivative: 2, value: [1], extra: 0 }], 'natural', /options\.ends\[1\].*extra/],
    [['clamped', 'natural'], 'natural', /^options\.ends\[0\] must be a tangent vector, 'natural', 'not-a-knot'/],
    [[[Number.NaN], 'natural'], 'natural', /options\.ends\[0\]\[0\]/],
  ] as const)('rejects %j for %s', (ends, method, message) => {
    expect(() =>
      HermiteSpline.interpolate(pts, { method, ends: ends as unknown as InterpolateOptions['ends'] }),
    ).toThrow(message);
  });
});
