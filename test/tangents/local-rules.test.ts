/** Properties shared by the four local rules: ends, closed wrapping, equivariance, finiteness, problem checks. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { catmullRomTangents } from '../../src/tangents/catmull-rom.ts';
import { kochanekBartelsTangents } from '../../src/tangents/kochanek-bartels.ts';
import type { TangentProblem } from '../../src/tangents/types.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { fcParams } from '../support/rng.ts';
import {
  at,
  dyadicCase,
  endSecondDerivative,
  knotsFrom,
  LOCAL_RULES,
  makeProblem,
  maxAbs,
  minInterval,
  problemOf,
  randomCase,
  termScale,
  withProblem,
} from '../support/tangent-problem.ts';

const openCase = randomCase.map((c) => (c.closed ? { ...c, closed: false, intervals: c.intervals.slice(1) } : c));

describe.each(LOCAL_RULES)('$name', (rule) => {
  it('natural and default ends give a zero second derivative at both ends (property)', () => {
    fc.assert(
      fc.property(openCase, (c) => {
        for (const kind of ['natural', 'default'] as const) {
          const p = problemOf(c, { kind });
          const t = rule.compute(p, c.params);
          for (const atStart of [true, false]) {
            const { value, scale } = endSecondDerivative(p, t, atStart);
            assertVectorClose(value, Array(p.dimension).fill(0), { abs: 1e-14 * scale }, `${kind} ${atStart}`);
          }
        }
      }),
      fcParams(),
    );
  });

  it('per-end conditions (issue 15 item 4): a given x″, a tangent or x″ = 0 at each end, two points included', () => {
    fc.assert(
      fc.property(openCase, (c) => {
        const d = c.points[0]!.length;
        const s2 = Float64Array.from({ length: d }, (_, k) => 1.5 - k);
        const tan = Float64Array.from({ length: d }, (_, k) => 0.5 + k);
        const forms = [
          { kind: 'derivative', order: 2, value: s2 },
          { kind: 'derivative', order: 1, value: tan },
          { kind: 'natural' },
        ] as const;
        for (const start of forms) {
          for (const end of forms) {
            const p = problemOf(c, { kind: 'per-end', start, end });
            const t = rule.compute(p, c.params);
            for (const [atStart, cond] of [
              [true, start],
              [false, end],
            ] as const) {
              const i = atStart ? 0 : (p.count - 1) * d;
              if (cond.kind === 'derivative' && cond.order === 1) {
                expect(Array.from(t.outTangents.subarray(i, i + d))).toEqual(Array.from(tan));
                expect(Array.from(t.inTangents.subarray(i, i + d))).toEqual(Array.from(tan));
                continue;
              }
              const { value, scale } = endSecondDerivative(p, t, atStart);
              const want = cond.kind === 'natural' ? Array(d).fill(0) : Array.from(s2);
              // As the natural-ends property above, plus the given x″ (≤ 2.5) in the scale: 1e-14·scale.
              assertVectorClose(value, want, { abs: 1e-14 * (scale + 3) }, `${cond.kind} ${atStart}`);
            }
          }
        }
      }),
      fcParams(),
    );
  });

  it('natural ends on a hand example: the start uses the in-tangent of knot 1, the finish the out-tangent of n−2', () => {
    const p = makeProblem(
      [
        [0, 0],
        [1, 2],
        [3, 3],
        [4, 1],
      ],
      [0, 1, 2.5, 3],
    );
    const t = rule.compute(p, [0.2, 0.7, 0.4, 0.9, 0.1, 0.6]);
    const h0 = 1;
    const h2 = 0.5;
    for (let k = 0; k < 2; k++) {
      const start = (3 * (p.points[2 + k]! - p.points[k]!)) / (2 * h0) - t.inTangents[2 + k]! / 2;
      const end = (3 * (p.points[6 + k]! - p.points[4 + k]!)) / (2 * h2) - t.outTangents[4 + k]! / 2;
      assertClose(t.outTangents[k]!, start, { abs: 1e-15, rel: 1e-15 }, `start[${k}]`);
      assertClose(t.inTangents[6 + k]!, end, { abs: 1e-15, rel: 1e-15 }, `end[${k}]`);
      expect(t.inTangents[k]).toBe(t.outTangents[k]);
      expect(t.outTangents[6 + k]).toBe(t.inTangents[6 + k]);
    }
  });

  it('clamped ends are honoured exactly, in and out, and leave the interior alone (property)', () => {
    fc.assert(
      fc.property(
        openCase,
        fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 6, maxLength: 6 }),
        (c, v) => {
          const d = c.points[0]!.length;
          const start = Float64Array.from(v.slice(0, d));
          const end = Float64Array.from(v.slice(3, 3 + d));
          const p = problemOf(c, { kind: 'clamped', start, end });
          const t = rule.compute(p, c.params);
          const natural = rule.compute(problemOf(c), c.params);
          const last = p.count - 1;
          for (const arr of [t.inTangents, t.outTangents]) {
            expect(at(arr, 0, d)).toEqual(Array.from(start));
            expect(at(arr, last, d)).toEqual(Array.from(end));
          }
          expect(t.outTangents.subarray(d, last * d)).toEqual(natural.outTangents.subarray(d, last * d));
          expect(t.inTangents.subarray(d, last * d)).toEqual(natural.inTangents.subarray(d, last * d));
        },
      ),
      fcParams(),
    );
  });

  it('two points give the straight chord with natural ends', () => {
    const t = rule.compute(
      makeProblem(
        [
          [1, -1],
          [2, 3],
        ],
        [0.5, 2.5],
      ),
      [0.3, 0.3, 0.3],
    );
    for (const arr of [t.inTangents, t.outTangents]) assertVectorClose(arr, [0.5, 2, 0.5, 2], { abs: 1e-15 }, 'chord');
  });

  it('closed: rotating the points (with their intervals and parameters) rotates the tangents exactly (property)', () => {
    fc.assert(
      fc.property(
        dyadicCase.filter((c) => c.closed),
        fc.nat(),
        (c, shift) => {
          const n = c.points.length;
          const s = shift % n;
          const rot = <T>(a: readonly T[], by: number) => [...a.slice(by), ...a.slice(0, by)];
          const params = Array.from({ length: 3 * n }, (_, j) => c.params[j % c.params.length]!);
          const a = rule.compute(problemOf(c), params);
          const b = rule.compute(
            problemOf({ ...c, points: rot(c.points, s), intervals: rot(c.intervals, s) }),
            rot(params, 3 * s),
          );
          const d = c.points[0]!.length;
          // Same neighbours, same intervals, same parameters at every knot: the same arithmetic, bit for bit.
          expect(b.outTangents).toEqual(Float64Array.from(rot(Array.from(a.outTangents), s * d)));
          expect(b.inTangents).toEqual(Float64Array.from(rot(Array.from(a.inTangents), s * d)));
        },
      ),
      fcParams(),
    );
  });

  it('closed: the tangent at point 0 depends on point n−1 and on the closing interval u_n − u_{n−1}', () => {
    const p = makeProblem(
      [
        [0, 0],
        [2, 0],
        [2, 2],
        [0, 2],
      ],
      [0, 1, 2, 3, 4],
      { closed: true },
    );
    const base = rule.compute(p, [0.3]);
    const movedLast = rule.compute(withProblem(p, { points: Float64Array.of(0, 0, 2, 0, 2, 2, 0.5, 2) }), [0.3]);
    const longerClose = rule.compute(withProblem(p, { knots: Float64Array.of(0, 1, 2, 3, 6) }), [0.3]);
    expect(at(movedLast.outTangents, 0, 2)).not.toEqual(at(base.outTangents, 0, 2));
    expect(at(longerClose.outTangents, 0, 2)).not.toEqual(at(base.outTangents, 0, 2));
    expect(at(longerClose.outTangents, 1, 2)).toEqual(at(base.outTangents, 1, 2)); // knot 1 does not see h_3
  });

  it('is equivariant under translation, rotation and scaling of the points (property)', () => {
    fc.assert(
      fc.property(
        randomCase,
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        (c, angle, scale) => {
          const d = c.points[0]!.length;
          const [cs, sn] = [Math.cos(angle), Math.sin(angle)];
          // rotation in the (0, d−1) plane (identity in 1D), scaling, then translation by (−3, −2.5, −2)
          const map = (x: readonly number[], translate: boolean) => {
            const y = [...x];
            if (d > 1) [y[0], y[d - 1]] = [cs * x[0]! - sn * x[d - 1]!, sn * x[0]! + cs * x[d - 1]!];
            return y.map((v, k) => scale * v + (translate ? 0.5 * k - 3 : 0));
          };
          const p = problemOf(c);
          const base = rule.compute(p, c.params);
          const moved = rule.compute(problemOf({ ...c, points: c.points.map((x) => map(x, true)) }), c.params);
          // rounding: the moved coordinates carry errors of a few ulps of scale·max|x| + 3, divided by intervals
          const tol = { abs: 64 * Number.EPSILON * (scale * termScale(p) + (32 * 3) / minInterval(p.knots)) };
          for (let i = 0; i < p.count; i++) {
            for (const key of ['outTangents', 'inTangents'] as const) {
              assertVectorClose(at(moved[key], i, d), map(at(base[key], i, d), false), tol, `${key} ${i}`);
            }
          }
        },
      ),
      fcParams(),
    );
  });

  it('maps of the knots u ↦ 2^j·u + s scale the tangents by 2^−j exactly (property)', () => {
    fc.assert(
      fc.property(dyadicCase, fc.integer({ min: -6, max: 6 }), fc.integer({ min: -100, max: 100 }), (c, j, s) => {
        const k = 2 ** j;
        const base = rule.compute(problemOf(c), c.params);
        const r = rule.compute(
          problemOf({ ...c, start: k * c.start + s, intervals: c.intervals.map((h) => k * h) }),
          c.params,
        );
        expect(r.outTangents).toEqual(base.outTangents.map((v) => v / k));
        expect(r.inTangents).toEqual(base.inTangents.map((v) => v / k));
      }),
      fcParams(),
    );
  });

  it('maps of the knots u ↦ a·u + s scale the tangents by 1/a (property)', () => {
    fc.assert(
      fc.property(
        randomCase,
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        fc.double({ min: -50, max: 50, noNaN: true }),
        (c, a, s) => {
          const p = problemOf(c);
          const base = rule.compute(p, c.params);
          const q = problemOf({ ...c, start: a * c.start + s, intervals: c.intervals.map((h) => a * h) });
          const r = rule.compute(q, c.params);
          // rounding: each knot is off by a few ulps of max|u|, a relative error of max|u|/h in the intervals
          const cond = (u: Float64Array) => maxAbs(u) / minInterval(u);
          const tol = { abs: 64 * Number.EPSILON * termScale(q) * (cond(p.knots) + cond(q.knots) + 1) };
          assertVectorClose(
            r.outTangents,
            Array.from(base.outTangents, (v) => v / a),
            tol,
            'out',
          );
          assertVectorClose(
            r.inTangents,
            Array.from(base.inTangents, (v) => v / a),
            tol,
            'in',
          );
        },
      ),
      fcParams(),
    );
  });

  it('stays finite at any scale, with repeated points (property)', () => {
    fc.assert(
      fc.property(randomCase, fc.integer({ min: -7, max: 7 }), fc.integer({ min: -7, max: 7 }), (c, e, f) => {
        const points = c.points.map((x, i) => (i % 3 === 1 ? c.points[i - 1]! : x).map((v) => v * 10 ** e));
        const p = problemOf({ ...c, points, intervals: c.intervals.map((h) => h * 10 ** f), start: c.start * 10 ** f });
        const t = rule.compute(p, c.params);
        for (const v of [...t.inTangents, ...t.outTangents]) expect(Number.isFinite(v)).toBe(true);
      }),
      fcParams(),
    );
  });

  it('C1 rules return one array for in and out; the others two', () => {
    const t = rule.compute(makeProblem([[0], [1], [3]]), [0.5]);
    expect(t.inTangents === t.outTangents).toBe(rule.c1);
    expect(t.outTangents).toBeInstanceOf(Float64Array);
    expect(t.outTangents.length).toBe(3);
  });

  it.each<[string, (p: TangentProblem) => TangentProblem, RegExp]>([
    [
      'one open point',
      (p) => withProblem(p, { count: 1, points: p.points.subarray(0, 1), knots: p.knots.subarray(0, 1) }),
      /^points must hold at least 2 points for method '[a-z-]+' on an open spline, got 1$/,
    ],
    [
      'two closed points',
      (p) => withProblem(p, { count: 2, points: p.points.subarray(0, 2), knots: p.knots.subarray(0, 3), closed: true }),
      /^points must hold at least 3 points for method '[a-z-]+' on a closed spline, got 2$/,
    ],
    [
      'too few coordinates',
      (p) => withProblem(p, { points: p.points.subarray(0, 3) }),
      /^points must hold 4 coordinates, got 3$/,
    ],
    [
      'one knot too many',
      (p) => withProblem(p, { knots: Float64Array.of(0, 1, 2, 3, 4) }),
      /^knots must hold 4 values, got 5$/,
    ],
    ['n knots when closed', (p) => withProblem(p, { closed: true }), /^knots must hold 5 values, got 4$/],
    [
      'a repeated knot',
      (p) => withProblem(p, { knots: Float64Array.of(0, 1, 1, 2) }),
      /^knots\[2\] = 1 must be greater than knots\[1\] = 1$/,
    ],
    [
      'a NaN knot',
      (p) => withProblem(p, { knots: Float64Array.of(0, Number.NaN, 1, 2) }),
      /^knots\[1\] must be a finite number, got NaN$/,
    ],
    [
      'not-a-knot ends',
      (p) => withProblem(p, { ends: { kind: 'not-a-knot' } }),
      /^ends for method '[a-z-]+' must be one of 'default', 'natural', 'clamped', 'reflect', 'duplicate', got "not-a-knot"$/,
    ],
    [
      'a clamped tangent of the wrong dimension',
      (p) => withProblem(p, { ends: { kind: 'clamped', start: Float64Array.of(1), end: Float64Array.of(2, 3) } }),
      /^ends end tangent must have 1 coordinates, got 2$/,
    ],
  ])('rejects %s with a RangeError', (_what, change, message) => {
    const p = change(makeProblem([[0], [1], [3], [4]]));
    const params = Array(12).fill(0.5);
    expect(() => rule.compute(p, params)).toThrow(RangeError);
    expect(() => rule.compute(p, params)).toThrow(message);
  });

  it('ignores ends on a closed spline', () => {
    const p = makeProblem([[0], [1], [3]], [0, 1, 2, 3], { closed: true });
    const q = withProblem(p, { ends: { kind: 'not-a-knot' } });
    expect(rule.compute(q, [0.2]).outTangents).toEqual(rule.compute(p, [0.2]).outTangents);
  });
});

describe('local rules agree with each other where they should', () => {
  it('Catmull–Rom is KB (0, 0, 0) on a closed non-uniform 3D loop, bit for bit', () => {
    const knots = knotsFrom(0.25, [1, 0.3, 2, 0.7, 1.1]);
    const pts = [
      [0, 0, 0],
      [1, 0, 2],
      [1, 1, -1],
      [0, 2, 0.5],
      [-1, 1, 0],
    ];
    const p = makeProblem(pts, knots, { closed: true });
    const z = new Float64Array(5);
    const kb = kochanekBartelsTangents(p, z, z, z);
    const cr = catmullRomTangents(p);
    expect(kb.outTangents).toEqual(cr.outTangents);
    expect(kb.inTangents).toEqual(cr.inTangents);
  });
});
