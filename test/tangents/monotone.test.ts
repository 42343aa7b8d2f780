import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { monotoneRule, monotoneTangents } from '../../src/tangents/monotone.ts';
import type { ResolvedEnds, TangentProblem, Tangents } from '../../src/tangents/types.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { fcParams, rng, withSeed } from '../support/rng.ts';
import { checkEnds, equivarianceProperty, makeProblem, randomKnots } from '../support/tangent-problem.ts';

/** Knot spacings of the random problems: [0.05, 5). */
const KNOT_STEP_MIN = 0.05;
const KNOT_STEP_MAX = 5;

function problem(points: number[][], knots: number[], ends: ResolvedEnds = { kind: 'default' }, closed = false) {
  return makeProblem(points, knots, { ends, closed });
}

/** Coordinate k of segment i at local t (Hermite basis with R = h·m, docs/design.md §3). */
function hermiteAt(p: TangentProblem, tg: Tangents, i: number, k: number, t: number): number {
  const { dimension: d, count: n, points, knots } = p;
  const j = (i + 1) % n;
  const h = knots[i + 1]! - knots[i]!;
  const t2 = t * t;
  const t3 = t2 * t;
  return (
    (2 * t3 - 3 * t2 + 1) * points[i * d + k]! +
    (t3 - 2 * t2 + t) * h * tg.outTangents[i * d + k]! +
    (-2 * t3 + 3 * t2) * points[j * d + k]! +
    (t3 - t2) * h * tg.inTangents[j * d + k]!
  );
}

const SAMPLES = 64;
// Golden values: PCHIP is a handful of flops per tangent, identical in order to SciPy's, so agreement is a few ulps;
// 1e-12 abs + rel.
const GOLD = { abs: 1e-12, rel: 1e-12 };
const arb = fc.record({ n: fc.integer({ min: 2, max: 12 }), d: fc.integer({ min: 1, max: 3 }), seed: fc.nat() });

describe('monotoneTangents: SciPy 1.17.1 PchipInterpolator golden values', () => {
  test.each([
    // PchipInterpolator(x, y)(x, 1) for each (x, y) below
    ['sign changes', [0, 1, 3, 3.5, 6], [0, 2, 1, 4, 0], [2.8333333333333335, 0, 0, 0, -4.800000000000002]],
    [
      'non-uniform, a local extremum',
      [0, 0.5, 2, 2.5, 4, 7],
      [1, 1.2, 3, 2.9, 3, 4],
      [0.1999999999999999, 0.5538461538461537, 0, 0, 0.10344827586206903, 0.5111111111111111],
    ],
    [
      'monotone; the start end slope flips sign and is set to 0',
      [0, 1, 1.5, 4, 5],
      [0, 0.1, 2, 2.2, 5],
      [0, 0.2178343949044586, 0.19912663755458532, 0.179816513761468, 3.5771428571428574],
    ],
    ['the start end slope is limited to 3·δ₀', [0, 1, 2], [0, 1, -5], [3, 0, -9.5]],
    ['flat data stays flat; two points give the chord', [0, 2], [1, 5], [2, 2]],
  ])('%s', (_, x, y, want) => {
    const t = monotoneTangents(
      problem(
        y.map((v) => [v]),
        x,
      ),
    );
    assertVectorClose(t.outTangents, want, GOLD);
  });

  test('each coordinate of a 2-D problem equals SciPy on that column', () => {
    // PchipInterpolator([0, 3, 3.5], np.array([[0, 1, 5], [2, 1, 0]]).T)([0, 3, 3.5], 1).ravel()
    const t = monotoneTangents(
      problem(
        [
          [0, 2],
          [1, 1],
          [5, 0],
        ],
        [0, 3, 3.5],
      ),
    );
    const want = [0, 0, 0.8195121951219512, -0.6885245901639344, 9.095238095238095, -2.2380952380952386];
    assertVectorClose(t.outTangents, want, GOLD);
  });
});

describe('monotoneTangents: properties', () => {
  test('monotone data stays monotone, sampled densely (flats included, every coordinate)', () => {
    fc.assert(
      fc.property(arb, ({ n, d, seed }) =>
        withSeed(seed, () => {
          const r = rng(seed);
          const signs = Array.from({ length: d }, () => (r.next() < 0.5 ? -1 : 1));
          const pts: number[][] = [Array.from({ length: d }, () => r.uniform(-10, 10))];
          for (let i = 1; i < n; i++) {
            pts.push(pts[i - 1]!.map((v, k) => v + (r.next() < 0.2 ? 0 : signs[k]! * r.uniform(0, 5))));
          }
          const p = problem(pts, randomKnots(r, n, KNOT_STEP_MIN, KNOT_STEP_MAX));
          const t = monotoneTangents(p);
          for (let k = 0; k < d; k++) {
            let prev = pts[0]![k]!;
            for (let i = 0; i < n - 1; i++) {
              for (let s = 1; s <= SAMPLES; s++) {
                const v = hermiteAt(p, t, i, k, s / SAMPLES);
                // Rounding slack of the Hermite evaluation: a few ulps of the values (|x| ≤ ~70).
                if (!(signs[k]! * (v - prev) > -1e-12)) {
                  throw new Error(`not monotone: segment ${i}, t = ${s}/${SAMPLES}, coordinate ${k}: ${prev} → ${v}`);
                }
                prev = v;
              }
            }
          }
        }),
      ),
      fcParams(),
    );
  });

  test('no overshoot: every segment stays between its two key values, for any data', () => {
    fc.assert(
      fc.property(arb, fc.boolean(), ({ n, d, seed }, integers) =>
        withSeed(seed, () => {
          const r = rng(seed);
          const pts = r.points(n, d, -10, 10).map((q) => (integers ? q.map(Math.round) : q));
          const p = problem(pts, randomKnots(r, n, KNOT_STEP_MIN, KNOT_STEP_MAX));
          const t = monotoneTangents(p);
          for (let i = 0; i < n - 1; i++) {
            for (let k = 0; k < d; k++) {
              const lo = Math.min(pts[i]![k]!, pts[i + 1]![k]!) - 1e-12;
              const hi = Math.max(pts[i]![k]!, pts[i + 1]![k]!) + 1e-12;
              for (let s = 0; s <= SAMPLES; s++) {
                const v = hermiteAt(p, t, i, k, s / SAMPLES);
                if (!(v >= lo && v <= hi))
                  throw new Error(`overshoot: segment ${i}[${k}] at ${s}/${SAMPLES}: ${v} ∉ [${lo}, ${hi}]`);
              }
            }
          }
        }),
      ),
      fcParams(),
    );
  });

  test('local extrema and flat neighbours get a zero tangent (δ_{i−1}·δ_i ≤ 0 ⇒ m_i = 0)', () => {
    fc.assert(
      fc.property(arb, ({ n, d, seed }) =>
        withSeed(seed, () => {
          const r = rng(seed);
          const pts = r.points(n, d, -3, 3).map((q) => q.map(Math.round)); // many ties and sign changes
          const t = monotoneTangents(problem(pts, randomKnots(r, n, KNOT_STEP_MIN, KNOT_STEP_MAX)));
          for (let i = 1; i < n - 1; i++) {
            for (let k = 0; k < d; k++) {
              const a = pts[i]![k]! - pts[i - 1]![k]!;
              const b = pts[i + 1]![k]! - pts[i]![k]!;
              if (a * b <= 0) expect(t.outTangents[i * d + k], `knot ${i}[${k}]`).toBe(0);
              else expect(Math.sign(t.outTangents[i * d + k]!)).toBe(Math.sign(a));
            }
          }
        }),
      ),
      fcParams(),
    );
  });

  test('uniform knots: the interior tangent is the harmonic mean 2/(1/δ_{i−1} + 1/δ_i)', () => {
    const t = monotoneTangents(problem([[0], [1], [4], [5]], [0, 1, 2, 3]));
    assertClose(t.outTangents[1]!, 2 / (1 / 1 + 1 / 3), { rel: 1e-15 });
    assertClose(t.outTangents[2]!, 2 / (1 / 3 + 1 / 1), { rel: 1e-15 });
  });

  test('closed: the interior formula applied cyclically (equals the open interior on wrapped-around data)', () => {
    fc.assert(
      fc.property(arb, ({ n, d, seed }) =>
        withSeed(seed, () => {
          const r = rng(seed);
          const pts = r.points(n, d, -10, 10);
          const knots = randomKnots(r, n + 1, KNOT_STEP_MIN, KNOT_STEP_MAX);
          const closed = monotoneTangents(problem(pts, knots, { kind: 'default' }, true)).outTangents;
          // Open problem P_{n−1}, P_0, …, P_{n−1}, P_0 with the matching spacings: its knots 1 … n are ours 0 … n−1.
          const hLast = knots[n]! - knots[n - 1]!;
          const wrapped = problem([pts[n - 1]!, ...pts, pts[0]!], [knots[0]! - hLast, ...knots]);
          const open = monotoneTangents(wrapped).outTangents;
          assertVectorClose(closed, open.subarray(d, (n + 1) * d), { abs: 1e-12, rel: 1e-12 });
        }),
      ),
      fcParams(),
    );
  });

  test("'natural' ends have x″ = 0 from the neighbour tangent; 'clamped' ends are given; interiors unchanged", () => {
    // |x| ≤ 10 and h ≥ 0.05 keep the terms of x″ below ~1e5, so rounding is ≤ ~1e-10: 1e-8 abs.
    checkEnds(monotoneTangents, [KNOT_STEP_MIN, KNOT_STEP_MAX], 1e-8);
  });

  test('finite at any scale, and equivariant under translation, scaling (either sign) and u → a·u + b', () => {
    fc.assert(
      equivarianceProperty(monotoneTangents, [KNOT_STEP_MIN, KNOT_STEP_MAX], {
        translated: { abs: 1e-9, rel: 1e-9 },
        scaled: { abs: 1e-12, rel: 1e-10 },
        knots: { abs: 1e-12, rel: 1e-10 },
      }),
      fcParams(),
    );
  });
});

describe('monotoneTangents: degenerate input and errors', () => {
  test('two points give the chord for default and natural ends; clamped gives the vectors', () => {
    const pts = [
      [1, 2],
      [4, -2],
    ];
    for (const kind of ['default', 'natural'] as const) {
      assertVectorClose(monotoneTangents(problem(pts, [1, 3], { kind })).outTangents, [1.5, -2, 1.5, -2], {
        abs: 1e-15,
      });
    }
    const ends = { kind: 'clamped', start: Float64Array.of(9, 8), end: Float64Array.of(7, 6) } as const;
    expect(Array.from(monotoneTangents(problem(pts, [1, 3], ends)).outTangents)).toEqual([9, 8, 7, 6]);
  });

  test('a closed pair gives zero tangents (its two chords always have opposite signs)', () => {
    expect(
      Array.from(
        monotoneTangents(
          problem(
            [
              [0, 1],
              [3, 1],
            ],
            [0, 1, 4],
            { kind: 'default' },
            true,
          ),
        ).outTangents,
      ),
    ).toEqual([0, 0, 0, 0]);
  });

  test("throws a RangeError for fewer than 2 points or 'not-a-knot' ends", () => {
    expect(() => monotoneTangents(problem([[0]], [0]))).toThrow(/at least 2 points for method 'monotone'/);
    expect(() => monotoneTangents(problem([[0], [1], [0]], [0, 1, 2], { kind: 'not-a-knot' }))).toThrow(RangeError);
  });

  test("monotoneRule describes method 'monotone' and delegates to monotoneTangents", () => {
    expect(monotoneRule).toMatchObject({ method: 'monotone', minPoints: 2, minPointsClosed: 2, options: [] });
    expect([...monotoneRule.ends].sort()).toEqual(['clamped', 'default', 'natural']);
    const p = problem([[0], [2], [1], [4]], [0, 1, 3, 3.5]);
    expect(monotoneRule.tangents(p, {}).outTangents).toEqual(monotoneTangents(p).outTangents);
  });
});
