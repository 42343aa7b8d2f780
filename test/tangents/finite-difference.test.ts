import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { catmullRomTangents } from '../../src/tangents/catmull-rom.ts';
import { finiteDifferenceRule, finiteDifferenceTangents } from '../../src/tangents/finite-difference.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { fcParams } from '../support/rng.ts';
import { knotsFrom, makeProblem, problemOf, randomCase, termScale } from '../support/tangent-problem.ts';

describe('finiteDifferenceTangents', () => {
  it('hand example, non-uniform: the mean of the chord velocities', () => {
    // v0 = 1, v1 = 2: m1 = 1.5 (Catmull–Rom: 4/3); natural ends 3·1/2 − 0.75 = 0.75 and 3·4/4 − 0.75 = 2.25
    const t = finiteDifferenceTangents(makeProblem([[0], [1], [5]], [0, 1, 3]));
    assertVectorClose(t.outTangents, [0.75, 1.5, 2.25], { rel: 1e-15 }, 'out');
    expect(t.inTangents).toBe(t.outTangents);
  });

  it('hand example, 2D closed triangle on uniform knots', () => {
    const t = finiteDifferenceTangents(
      makeProblem(
        [
          [0, 0],
          [2, 0],
          [0, 2],
        ],
        [0, 2, 4, 6],
        { closed: true },
      ),
    );
    // point 0: v_prev = ((0,0) − (0,2))/2 = (0, −1), v_next = (1, 0) ⇒ (0.5, −0.5)
    assertVectorClose(t.outTangents, [0.5, -0.5, 0, 0.5, -0.5, 0], { abs: 1e-15 }, 'out');
  });

  it('equals Catmull–Rom on uniform knots, bit for bit when the intervals are equal floats (property)', () => {
    fc.assert(
      fc.property(randomCase, fc.integer({ min: -4, max: 4 }), (c, e) => {
        const h = 2 ** e; // exact intervals, so h_{i−1} = h_i as floats
        const u = { ...c, intervals: c.intervals.map(() => h), start: Math.round(c.start) };
        const p = problemOf(u);
        expect(finiteDifferenceTangents(p).outTangents).toEqual(catmullRomTangents(p).outTangents);
      }),
      fcParams(),
    );
  });

  it('on uniform knots with rounding in the intervals, agrees with Catmull–Rom to rounding', () => {
    const pts = [
      [0, 1, 2],
      [0.3, -1, 4],
      [2, 2, 2],
      [-1, 0.5, 3],
      [4, 1, 0],
    ];
    const p = makeProblem(pts, [0, 0.1, 0.2, 0.3, 0.4]);
    const fd = finiteDifferenceTangents(p).outTangents;
    assertVectorClose(fd, catmullRomTangents(p).outTangents, { abs: 64 * Number.EPSILON * termScale(p) }, 'out');
  });

  it('differs from Catmull–Rom on non-uniform knots by (h_{i−1} − h_i)(v_{i−1} − v_i)/(2(h_{i−1} + h_i)) (property)', () => {
    fc.assert(
      fc.property(randomCase, (c) => {
        const p = problemOf(c);
        const fd = finiteDifferenceTangents(p).outTangents;
        const cr = catmullRomTangents(p).outTangents;
        const { dimension: d, count: n, points, knots } = p;
        const tol = 128 * Number.EPSILON * termScale(p);
        for (let i = 1; i < n - 1; i++) {
          const h0 = knots[i]! - knots[i - 1]!;
          const h1 = knots[i + 1]! - knots[i]!;
          for (let k = 0; k < d; k++) {
            const v0 = (points[i * d + k]! - points[(i - 1) * d + k]!) / h0;
            const v1 = (points[(i + 1) * d + k]! - points[i * d + k]!) / h1;
            const want = ((h0 - h1) * (v0 - v1)) / (2 * (h0 + h1));
            assertClose(fd[i * d + k]! - cr[i * d + k]!, want, { abs: tol }, `m${i}[${k}]`);
          }
        }
      }),
      fcParams(),
    );
  });

  it('is not exact for a quadratic on non-uniform knots (Catmull–Rom is)', () => {
    const knots = knotsFrom(0, [1, 3, 0.5]);
    const p = makeProblem(
      knots.map((u) => [u * u]),
      knots,
    );
    assertClose(catmullRomTangents(p).outTangents[1]!, 2, { rel: 1e-15 }, 'catmull-rom');
    assertClose(finiteDifferenceTangents(p).outTangents[1]!, 3, { rel: 1e-15 }, 'finite-difference'); // ½(1 + 5)
  });

  it('rule: method, options, minimum points', () => {
    expect(finiteDifferenceRule.method).toBe('finite-difference');
    expect(finiteDifferenceRule.options).toEqual([]);
    expect(finiteDifferenceRule.minPoints).toBe(2);
    expect(finiteDifferenceRule.minPointsClosed).toBe(3);
    expect(finiteDifferenceRule.ends).toEqual(['default', 'natural', 'clamped', 'reflect', 'duplicate']);
    const p = makeProblem([[0], [1], [5]], [0, 1, 3]);
    expect(finiteDifferenceRule.tangents(p, {}).outTangents).toEqual(finiteDifferenceTangents(p).outTangents);
  });
});
