import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cardinalRule, cardinalTangents } from '../../src/tangents/cardinal.ts';
import { catmullRomTangents } from '../../src/tangents/catmull-rom.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { fcParams } from '../support/rng.ts';
import { makeProblem, problemOf, randomCase, termScale } from '../support/tangent-problem.ts';

const fill = (n: number, x: number) => new Float64Array(n).fill(x);

describe('cardinalTangents', () => {
  it('hand example, uniform: (1 − τ)(x_{i+1} − x_{i−1})/2', () => {
    const t = cardinalTangents(makeProblem([[0], [1], [4], [9]]), Float64Array.of(0, 0.5, -1, 0));
    assertClose(t.outTangents[1]!, 0.5 * 2, { rel: 1e-15 }, 'm1');
    assertClose(t.outTangents[2]!, 2 * 4, { rel: 1e-15 }, 'm2');
    // natural ends from the scaled interior tangents
    assertClose(t.outTangents[0]!, 1.5 - 0.5, { rel: 1e-15 }, 'm0');
    assertClose(t.outTangents[3]!, 7.5 - 4, { rel: 1e-15 }, 'm3');
    expect(t.inTangents).toBe(t.outTangents);
  });

  it('hand example, non-uniform 2D: (1 − τ)·F5', () => {
    const t = cardinalTangents(
      makeProblem(
        [
          [0, 0],
          [1, 2],
          [5, 2],
        ],
        [0, 1, 3],
      ),
      Float64Array.of(0, 0.25, 0),
    );
    // v0 = (1, 2), v1 = (2, 0): F5 = (2·v0 + 1·v1)/3 = (4/3, 4/3)
    assertVectorClose(t.outTangents.subarray(2, 4), [1, 1], { rel: 1e-15 }, 'm1');
  });

  it('τ = 0 is Catmull–Rom exactly, open and closed (property)', () => {
    fc.assert(
      fc.property(randomCase, (c) => {
        const p = problemOf(c);
        const t = cardinalTangents(p, fill(p.count, 0));
        const cr = catmullRomTangents(p);
        assertVectorClose(t.outTangents, cr.outTangents, { rel: 1e-15, abs: 0 }, 'out');
      }),
      fcParams(),
    );
  });

  it('τ = 1 gives zero interior tangents; τ scales Catmull–Rom by 1 − τ (property)', () => {
    fc.assert(
      fc.property(randomCase, fc.double({ min: -5, max: 5, noNaN: true }), (c, tau) => {
        const p = problemOf(c);
        const zero = cardinalTangents(p, fill(p.count, 1));
        const scaled = cardinalTangents(p, fill(p.count, tau));
        const cr = catmullRomTangents(p);
        const first = p.closed ? 0 : 1;
        const stop = p.closed ? p.count : p.count - 1;
        const tol = { abs: 64 * Number.EPSILON * Math.max(1, Math.abs(1 - tau)) * termScale(p) };
        for (let j = first * p.dimension; j < stop * p.dimension; j++) {
          expect(Math.abs(zero.outTangents[j]!)).toBe(0);
          assertClose(scaled.outTangents[j]!, (1 - tau) * cr.outTangents[j]!, tol, `m[${j}]`);
        }
      }),
      fcParams(),
    );
  });

  it('τ > 1 reverses the interior tangent', () => {
    const p = makeProblem([[0], [1], [4]]);
    expect(cardinalTangents(p, Float64Array.of(0, 2, 0)).outTangents[1]).toBe(-2);
  });

  it('the end points’ tension does not matter on an open spline', () => {
    const p = makeProblem(
      [
        [0, 1],
        [1, 3],
        [4, 0],
        [2, 2],
      ],
      [0, 0.5, 2, 2.5],
    );
    const a = cardinalTangents(p, Float64Array.of(0, 0.3, -0.2, 0));
    const b = cardinalTangents(p, Float64Array.of(100, 0.3, -0.2, -7));
    expect(b.outTangents).toEqual(a.outTangents);
  });

  it('rejects a tension array of the wrong length or with non-finite values', () => {
    const p = makeProblem([[0], [1], [4]]);
    expect(() => cardinalTangents(p, fill(2, 0))).toThrow(RangeError);
    expect(() => cardinalTangents(p, fill(2, 0))).toThrow(/tension must hold 3 values, one per point, got 2/);
    expect(() => cardinalTangents(p, Float64Array.of(0, Number.NaN, 0))).toThrow(/tension\[1\].*NaN/);
  });
});

describe('cardinalRule', () => {
  const p = makeProblem([[0], [1], [4], [9]]);

  it('describes itself', () => {
    expect(cardinalRule.method).toBe('cardinal');
    expect(cardinalRule.options).toEqual(['tension']);
    expect(cardinalRule.minPoints).toBe(2);
    expect(cardinalRule.minPointsClosed).toBe(3);
    expect(cardinalRule.ends).toEqual(['default', 'natural', 'clamped', 'reflect', 'duplicate']);
  });

  it('reads tension as one number, one per point, or absent (0)', () => {
    expect(cardinalRule.tangents(p, {}).outTangents).toEqual(catmullRomTangents(p).outTangents);
    expect(cardinalRule.tangents(p, { tension: 0.5 }).outTangents[1]).toBe(1);
    expect(cardinalRule.tangents(p, { tension: [9, 0.5, 1, 9] }).outTangents.subarray(1, 3)).toEqual(
      Float64Array.of(1, 0),
    );
    expect(cardinalRule.tangents(p, { tension: 3 }).outTangents[2]).toBe(-8); // any finite value
  });

  it('names the option, the index and the value in errors', () => {
    expect(() => cardinalRule.tangents(p, { tension: 'tight' })).toThrow(TypeError);
    expect(() => cardinalRule.tangents(p, { tension: 'tight' })).toThrow(
      /^tension must be a finite number, got "tight"$/,
    );
    expect(() => cardinalRule.tangents(p, { tension: null })).toThrow(/^tension must be a finite number, got null$/);
    expect(() => cardinalRule.tangents(p, { tension: [0, 0, Infinity, 0] })).toThrow(RangeError);
    expect(() => cardinalRule.tangents(p, { tension: [0, 0, Infinity, 0] })).toThrow(
      /^tension\[2\] must be a finite number, got Infinity$/,
    );
    expect(() => cardinalRule.tangents(p, { tension: [0, 0, '1', 0] })).toThrow(/^tension\[2\] .*got "1"$/);
    expect(() => cardinalRule.tangents(p, { tension: [0, 0] })).toThrow(
      /^tension must be one number or 4 numbers, got 2$/,
    );
  });
});
