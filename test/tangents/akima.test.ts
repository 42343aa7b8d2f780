import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { akimaRule, akimaTangents, makimaRule } from '../../src/tangents/akima.ts';
import type { ResolvedEnds } from '../../src/tangents/types.ts';
import { assertVectorClose } from '../support/assert.ts';
import { fcParams, rng, withSeed } from '../support/rng.ts';
import { checkEnds, equivarianceProperty, makeProblem, randomKnots } from '../support/tangent-problem.ts';

/** Knot spacings of the random problems: [0.2, 2). */
const KNOT_STEP_MIN = 0.2;
const KNOT_STEP_MAX = 2;

function problem(points: number[][], knots: number[], ends: ResolvedEnds = { kind: 'default' }, closed = false) {
  return makeProblem(points, knots, { ends, closed });
}

const both = [
  ['akima', false],
  ['makima', true],
] as const;
// Golden values: Akima is a few flops per tangent in SciPy's order, so agreement is a few ulps; 1e-12 abs + rel.
const GOLD = { abs: 1e-12, rel: 1e-12 };
const arb = fc.record({ n: fc.integer({ min: 2, max: 12 }), d: fc.integer({ min: 1, max: 3 }), seed: fc.nat() });
const col = (v: number[]) => v.map((x) => [x]);

describe('akimaTangents: SciPy 1.17.1 Akima1DInterpolator golden values', () => {
  // Each: Akima1DInterpolator(x, y, method=…)(x, 1)
  test.each([
    [
      'non-uniform, method="akima"',
      false,
      [0, 1, 3, 3.5, 6],
      [0, 2, 1, 4, 0],
      [3.25, 1.3055555555555556, 1.108910891089109, 2.49645390070922, -5.3999999999999995],
    ],
    [
      'non-uniform, method="makima"',
      true,
      [0, 1, 3, 3.5, 6],
      [0, 2, 1, 4, 0],
      [2.7065217391304346, 1.0416666666666665, 1.1187739463601531, 2.8404494382022474, -4.049999999999999],
    ],
    ['flat runs, akima', false, [0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 1, 1, 1, 0], [0, 0, 0, 0, 0, 0, -1.5]],
    ['flat runs, makima', true, [0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 1, 1, 1, 0], [0, 0, 0, 0, 0, 0, -1.3000000000000003]],
    ['three points, akima', false, [0, 1, 3], [0, 2, 1], [3.25, 0.75, -1.75]],
    ['three points, makima', true, [0, 1, 3], [0, 2, 1], [2.7065217391304346, 0.5625, -1.3125]],
    ['two points: the chord', false, [0, 2], [1, 5], [2, 2]],
    ['two points: the chord (makima)', true, [0, 2], [1, 5], [2, 2]],
  ])('%s', (_, modified, x, y, want) => {
    assertVectorClose(akimaTangents(problem(col(y), x), modified).outTangents, want, GOLD);
  });

  test("the 1e-9·max weight guard and SciPy's fill value (δ_{i−2} + δ_{i+1})/2", () => {
    // e = 2.0**-40; x = np.arange(6.); y = np.array([0, 0, e, 1+e, 2+4*e, 1+4*e])  (slopes 0, e, 1, 1+3e, −1, exact)
    // Akima1DInterpolator(x, y, method=…)(x, 1). At knot 2 the akima weights are 3e and e, below 1e-9·max, so the
    // tangent is the fill value (0 + 1 + 3e)/2 ≈ 0.5, not the weighted (3e·e + e·1)/4e ≈ 0.25.
    const e = 2 ** -40;
    const y = col([0, 0, e, 1 + e, 2 + 4 * e, 1 + 4 * e]);
    const x = [0, 1, 2, 3, 4, 5];
    const akima = [
      -4.547473508864641e-13, 8.271806125530277e-25, 0.5000000000013642, 1.0000000000009095, 1.0, -2.0000000000013642,
    ];
    const makima = [
      -4.547473508864641e-13, 8.271806125525262e-25, 2.273736754423635e-12, 1.0000000000011693, 0.6000000000012006,
      -1.5000000000010232,
    ];
    assertVectorClose(akimaTangents(problem(y, x), false).outTangents, akima, GOLD);
    assertVectorClose(akimaTangents(problem(y, x), true).outTangents, makima, GOLD);
  });

  test('the guard is per coordinate: each coordinate equals a 1-D SciPy call, even at a 1e9 scale ratio', () => {
    // Columns c0 = 1e6·y (y as above) and c1 = 1e-3·[0, 1, 0, 1, 0, 1]; Akima1DInterpolator(x, c1)(x, 1) gives
    // [0.002, 0, 0, 0, 0, 0.002]. SciPy on the 2-D array np.array([c0, c1]).T shares one guard maximum across the
    // columns and returns [0.002, 0.002, 0, 0, 0.002, 0.002] for c1; we follow the 1-D (per-coordinate) semantics.
    const e = 2 ** -40;
    const c0 = [0, 0, e, 1 + e, 2 + 4 * e, 1 + 4 * e].map((v) => 1e6 * v);
    const c1 = [0, 1, 0, 1, 0, 1].map((v) => 1e-3 * v);
    const m = akimaTangents(
      problem(
        c0.map((v, i) => [v, c1[i]!]),
        [0, 1, 2, 3, 4, 5],
      ),
      false,
    ).outTangents;
    const want0 = [
      -4.547473508864641e-7, 8.271806125530277e-19, 500000.0000013643, 1000000.0000009096, 1e6, -2000000.0000013644,
    ];
    assertVectorClose(
      m.filter((_, i) => i % 2 === 0),
      want0,
      GOLD,
      'c0',
    );
    assertVectorClose(
      m.filter((_, i) => i % 2 === 1),
      [0.002, 0, 0, 0, 0, 0.002],
      GOLD,
      'c1',
    );
  });
});

describe.each(both)('%s: properties', (method, modified) => {
  test('reproduces lines exactly (collinear points, non-uniform knots, any dimension)', () => {
    fc.assert(
      fc.property(arb, ({ n, d, seed }) =>
        withSeed(seed, () => {
          const r = rng(seed);
          const knots = randomKnots(r, n, KNOT_STEP_MIN, KNOT_STEP_MAX);
          const a = r.points(1, d, -10, 10)[0]!;
          const b = r.points(1, d, -3, 3)[0]!;
          const pts = knots.map((u) => a.map((ak, k) => ak + b[k]! * u));
          const want = knots.flatMap(() => b);
          // Chord slopes of a line carry ~1e-15 rounding (|x| ≤ ~40, h ≥ 0.2); every tangent is a convex
          // combination or mean of them, so 1e-12 abs + rel.
          assertVectorClose(akimaTangents(problem(pts, knots), modified).outTangents, want, { abs: 1e-12, rel: 1e-12 });
        }),
      ),
      fcParams(),
    );
  });

  test('each coordinate is the 1-D rule on that coordinate (bitwise)', () => {
    fc.assert(
      fc.property(arb, fc.boolean(), ({ n, d, seed }, closed) =>
        withSeed(seed, () => {
          const r = rng(seed);
          const pts = r.points(n, d, -10, 10);
          const knots = randomKnots(r, closed ? n + 1 : n, KNOT_STEP_MIN, KNOT_STEP_MAX);
          const m = akimaTangents(problem(pts, knots, { kind: 'default' }, closed), modified).outTangents;
          for (let k = 0; k < d; k++) {
            const mk = akimaTangents(problem(col(pts.map((q) => q[k]!)), knots, { kind: 'default' }, closed), modified);
            expect(Array.from(m.filter((_, i) => i % d === k))).toEqual(Array.from(mk.outTangents));
          }
        }),
      ),
      fcParams(100),
    );
  });

  test('closed: the slopes wrap cyclically (equals the interior of an open problem on wrapped-around data)', () => {
    fc.assert(
      fc.property(arb, ({ n, d, seed }) =>
        withSeed(seed, () => {
          const r = rng(seed);
          const pts = r.points(n, d, -10, 10);
          const knots = randomKnots(r, n + 1, KNOT_STEP_MIN, KNOT_STEP_MAX);
          const closed = akimaTangents(problem(pts, knots, { kind: 'default' }, true), modified).outTangents;
          // Open data P_{n−2}, P_{n−1}, P_0 … P_{n−1}, P_0, P_1 with the matching spacings: its knots 2 … n+1 see
          // exactly the wrapped slopes δ_{i−2 … i+1}. (For n = 2, P_{n−2} = P_0.)
          const h = (i: number) => knots[(((i % n) + n) % n) + 1]! - knots[((i % n) + n) % n]!;
          const u = [0];
          for (let i = -2; i < n + 1; i++) u.push(u[u.length - 1]! + h(i));
          const wrapped = [pts[(n - 2 + n) % n]!, pts[n - 1]!, ...pts, pts[0]!, pts[1 % n]!];
          const open = akimaTangents(problem(wrapped, u), modified).outTangents;
          // The open problem's guard maximum also sees its padded ends, so compare away from the guard: 1e-12.
          assertVectorClose(closed, open.subarray(2 * d, (n + 2) * d), { abs: 1e-12, rel: 1e-12 });
        }),
      ),
      fcParams(),
    );
  });

  test("'clamped' replaces the end tangents only; 'natural' ends have x″ = 0", () => {
    // |x| ≤ 10, h ≥ 0.2: terms of x″ ≤ ~1e4, rounding ≤ ~1e-11; 1e-9 abs.
    checkEnds((p) => akimaTangents(p, modified), [KNOT_STEP_MIN, KNOT_STEP_MAX], 1e-9);
  });

  test('finite at any scale, and equivariant under translation, scaling (either sign) and u → a·u + b', () => {
    fc.assert(
      equivarianceProperty((p) => akimaTangents(p, modified), [KNOT_STEP_MIN, KNOT_STEP_MAX], {
        // Translation perturbs the chord slopes by rounding of the shifted values (~1e-15·11·scale/h).
        translated: { abs: 1e-12, rel: 1e-9 },
        scaled: { abs: 1e-14, rel: 1e-10 },
        knots: { abs: 1e-12, rel: 1e-9 },
      }),
      fcParams(),
    );
  });

  test(`a closed pair gives the mean of its two chord slopes (${method})`, () => {
    const m = akimaTangents(problem([[0], [3]], [0, 1, 4], { kind: 'default' }, true), modified).outTangents;
    assertVectorClose(m, [(3 - 1) / 2, (3 - 1) / 2], { abs: 1e-15 });
  });
});

describe('akimaTangents: errors and rules', () => {
  test("throws a RangeError for fewer than 2 points or 'not-a-knot' ends", () => {
    expect(() => akimaTangents(problem([[0]], [0]), true)).toThrow(/at least 2 points for method 'makima'/);
    expect(() => akimaTangents(problem(col([0, 1, 0]), [0, 1, 2], { kind: 'not-a-knot' }), false)).toThrow(
      /ends for method 'akima'/,
    );
  });

  test("akimaRule and makimaRule describe methods 'akima' and 'makima' and delegate to akimaTangents", () => {
    const p = problem(col([0, 2, 1, 4, 0]), [0, 1, 3, 3.5, 6]);
    for (const [rule, method, modified] of [
      [akimaRule, 'akima', false],
      [makimaRule, 'makima', true],
    ] as const) {
      expect(rule).toMatchObject({ method, minPoints: 2, minPointsClosed: 2, options: [] });
      expect([...rule.ends].sort()).toEqual(['clamped', 'default', 'natural']);
      expect(rule.tangents(p, {}).outTangents).toEqual(akimaTangents(p, modified).outTangents);
    }
  });
});
