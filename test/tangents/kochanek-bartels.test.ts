import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cardinalTangents } from '../../src/tangents/cardinal.ts';
import { catmullRomTangents } from '../../src/tangents/catmull-rom.ts';
import { kochanekBartelsRule, kochanekBartelsTangents } from '../../src/tangents/kochanek-bartels.ts';
import type { TangentProblem } from '../../src/tangents/types.ts';
import { assertClose, assertVectorClose, maxAbsDiff } from '../support/assert.ts';
import { fcParams, rng, SEED, withSeed } from '../support/rng.ts';
import { at, knotsFrom, makeProblem, problemOf, randomCase, termScale } from '../support/tangent-problem.ts';

const fill = (n: number, x: number) => new Float64Array(n).fill(x);
const zeros = (n: number) => new Float64Array(n);
const tcb = fc.double({ min: -1, max: 1, noNaN: true });

describe('kochanekBartelsTangents: hand examples', () => {
  // points 0, 1, 3 on knots 0, 1, 2: x_i − x_{i−1} = 1, x_{i+1} − x_i = 2
  const p = makeProblem([[0], [1], [3]]);
  const one = (T: number, C: number, B: number) =>
    kochanekBartelsTangents(p, Float64Array.of(0, T, 0), Float64Array.of(0, C, 0), Float64Array.of(0, B, 0));

  it('bias 0.5: a = c = 1.5, b = d = 0.5 ⇒ in = out = ½(1.5·1 + 0.5·2) = 1.25', () => {
    const t = one(0, 0, 0.5);
    assertClose(t.outTangents[1]!, 1.25, { rel: 1e-15 }, 'out');
    assertClose(t.inTangents[1]!, 1.25, { rel: 1e-15 }, 'in');
  });

  it('continuity 0.5: out = ½(1.5·1 + 0.5·2) = 1.25, in = ½(0.5·1 + 1.5·2) = 1.75', () => {
    const t = one(0, 0.5, 0);
    assertClose(t.outTangents[1]!, 1.25, { rel: 1e-15 }, 'out');
    assertClose(t.inTangents[1]!, 1.75, { rel: 1e-15 }, 'in');
  });

  it('continuity −1 is a corner: in along the previous chord, out along the next', () => {
    const t = one(0, -1, 0);
    expect([t.inTangents[1], t.outTangents[1]]).toEqual([1, 2]);
    // non-uniform 2D: in = 2h_i·v_{i−1}/(h_{i−1}+h_i), out = 2h_{i−1}·v_i/(h_{i−1}+h_i)
    const q = makeProblem(
      [
        [0, 0],
        [1, 1],
        [3, 0],
      ],
      [0, 1, 4],
    );
    const c = kochanekBartelsTangents(q, zeros(3), Float64Array.of(0, -1, 0), zeros(3));
    // h0 = 1, h1 = 3, v0 = (1, 1), v1 = (2, −1)/3
    assertVectorClose(at(c.inTangents, 1, 2), [(2 * 3) / 4, (2 * 3) / 4], { rel: 1e-15 }, 'in');
    assertVectorClose(at(c.outTangents, 1, 2), [(2 * 2) / 3 / 4, (2 * -1) / 3 / 4], { rel: 1e-15 }, 'out');
  });

  it('tension 1 gives zero tangents; tension −1 doubles Catmull–Rom', () => {
    expect(one(1, 0.3, -0.7).outTangents[1]).toBe(0);
    expect(one(1, 0.3, -0.7).inTangents[1]).toBe(0);
    expect(one(-1, 0, 0).outTangents[1]).toBe(3);
  });

  it('bias ±1 takes the direction of one chord alone', () => {
    expect(one(0, 0, 1).outTangents[1]).toBe(1 * 1); // a = 2: ½·2·1
    expect(one(0, 0, -1).outTangents[1]).toBe(2); // b = 2: ½·2·2
  });
});

describe('kochanekBartelsTangents: identities', () => {
  it('(0, 0, 0) is Catmull–Rom, in = out, open and closed (property)', () => {
    fc.assert(
      fc.property(randomCase, (c) => {
        const p = problemOf(c);
        const n = p.count;
        const t = kochanekBartelsTangents(p, zeros(n), zeros(n), zeros(n));
        const cr = catmullRomTangents(p);
        assertVectorClose(t.outTangents, cr.outTangents, { rel: 1e-15, abs: 0 }, 'out');
        assertVectorClose(t.inTangents, cr.inTangents, { rel: 1e-15, abs: 0 }, 'in');
        expect(t.inTangents).not.toBe(t.outTangents);
      }),
      fcParams(),
    );
  });

  it('(T, 0, 0) is cardinal with τ = T (property)', () => {
    fc.assert(
      fc.property(randomCase, tcb, (c, T) => {
        const p = problemOf(c);
        const n = p.count;
        const t = kochanekBartelsTangents(p, fill(n, T), zeros(n), zeros(n));
        const card = cardinalTangents(p, fill(n, T));
        assertVectorClose(t.outTangents, card.outTangents, { rel: 1e-15, abs: 0 }, 'out');
        assertVectorClose(t.inTangents, card.outTangents, { rel: 1e-15, abs: 0 }, 'in');
      }),
      fcParams(),
    );
  });

  it('on unit knots equals KB 1984 eqs. 8–9 (random 3D, per-point TCB)', () => {
    const r = rng(SEED ^ 0x8b);
    withSeed(r.seed, () => {
      for (let trial = 0; trial < 40; trial++) {
        const n = r.int(3, 9);
        const x = r.points(n, 3, -5, 5);
        const [T, C, B] = [0, 1, 2].map(() => Float64Array.from({ length: n }, () => r.uniform(-1, 1)));
        const p = makeProblem(x, knotsFrom(r.int(-5, 5), Array(n - 1).fill(1)));
        const t = kochanekBartelsTangents(p, T!, C!, B!);
        const tol = { abs: 64 * Number.EPSILON * termScale(p) };
        for (let i = 1; i < n - 1; i++) {
          const [ti, ci, bi] = [T![i]!, C![i]!, B![i]!];
          const a = (1 - ti) * (1 + ci) * (1 + bi);
          const b = (1 - ti) * (1 - ci) * (1 - bi);
          const cc = (1 - ti) * (1 - ci) * (1 + bi);
          const d = (1 - ti) * (1 + ci) * (1 - bi);
          const back = x[i]!.map((xi, k) => xi - x[i - 1]![k]!);
          const fwd = x[i + 1]!.map((xn, k) => xn - x[i]![k]!);
          const out = back.map((s, k) => 0.5 * (a * s + b * fwd[k]!));
          const inc = back.map((s, k) => 0.5 * (cc * s + d * fwd[k]!));
          assertVectorClose(at(t.outTangents, i, 3), out, tol, `trial ${trial} out ${i}`);
          assertVectorClose(at(t.inTangents, i, 3), inc, tol, `trial ${trial} in ${i}`);
        }
      }
    });
  });

  it('continuity ≠ 0 breaks C1 at the knot (in ≠ out), continuity = 0 keeps it (property)', () => {
    fc.assert(
      fc.property(
        randomCase,
        tcb.filter((x) => Math.abs(x) > 0.01),
        fc.double({ min: -0.9, max: 0.9, noNaN: true }),
        fc.double({ min: -0.9, max: 0.9, noNaN: true }),
        (c, C, T, B) => {
          const p = problemOf(c);
          const n = p.count;
          if (n < 3) return; // no interior knot
          const broken = kochanekBartelsTangents(p, fill(n, T), fill(n, C), fill(n, B));
          const smooth = kochanekBartelsTangents(p, fill(n, T), zeros(n), fill(n, B));
          const i = p.closed ? 0 : 1;
          // out − in = (1 − T)·2C·[(1 + B)·h_i·v_{i−1} − (1 − B)·h_{i−1}·v_i]/(h_{i−1} + h_i)
          const gap = maxAbsDiff(at(broken.outTangents, i, p.dimension), at(broken.inTangents, i, p.dimension));
          const tol = 128 * Number.EPSILON * termScale(p);
          const want = expectedGap(p, i, T, C, B);
          assertClose(gap, want, { abs: tol }, 'gap');
          if (want > tol) expect(gap).toBeGreaterThan(0);
          expect(smooth.outTangents).toEqual(smooth.inTangents);
        },
      ),
      fcParams(),
    );
  });

  it('the end points’ TCB values are accepted and ignored on an open spline, used on a closed one', () => {
    const pts = [
      [0, 1],
      [1, 3],
      [4, 0],
      [2, 2],
    ];
    const inner = Float64Array.of(0, 0.3, -0.2, 0);
    const ends = Float64Array.of(0.9, 0.3, -0.2, -0.8);
    for (const closed of [false, true]) {
      const p = makeProblem(pts, closed ? [0, 0.5, 2, 2.5, 4] : [0, 0.5, 2, 2.5], { closed });
      const a = kochanekBartelsTangents(p, inner, inner, inner);
      const b = kochanekBartelsTangents(p, ends, ends, ends);
      if (closed) expect(maxAbsDiff(a.outTangents, b.outTangents)).toBeGreaterThan(0.01);
      else {
        expect(b.outTangents).toEqual(a.outTangents);
        expect(b.inTangents).toEqual(a.inTangents);
      }
    }
  });
});

/** max_k |out − in| at knot i from F9 directly: (a − c)·h_i·v_{i−1} + (b − d)·h_{i−1}·v_i over (h_{i−1} + h_i). */
function expectedGap(p: TangentProblem, i: number, T: number, C: number, B: number): number {
  const { dimension: d, count: n, points, knots } = p;
  const prev = i === 0 ? n - 1 : i - 1;
  const next = (i + 1) % n;
  const hPrev = i === 0 ? knots[n]! - knots[n - 1]! : knots[i]! - knots[i - 1]!;
  const hNext = knots[i + 1]! - knots[i]!;
  let gap = 0;
  for (let k = 0; k < d; k++) {
    const vPrev = (points[i * d + k]! - points[prev * d + k]!) / hPrev;
    const vNext = (points[next * d + k]! - points[i * d + k]!) / hNext;
    const aMinusC = (1 - T) * 2 * C * (1 + B);
    const bMinusD = -(1 - T) * 2 * C * (1 - B);
    gap = Math.max(gap, Math.abs((aMinusC * hNext * vPrev + bMinusD * hPrev * vNext) / (hPrev + hNext)));
  }
  return gap;
}

describe('kochanekBartelsRule', () => {
  const p = makeProblem([[0], [1], [3], [4]]);

  it('describes itself', () => {
    expect(kochanekBartelsRule.method).toBe('kochanek-bartels');
    expect(kochanekBartelsRule.options).toEqual(['tension', 'continuity', 'bias']);
    expect(kochanekBartelsRule.minPoints).toBe(2);
    expect(kochanekBartelsRule.minPointsClosed).toBe(3);
    expect(kochanekBartelsRule.ends).toEqual(['default', 'natural', 'clamped', 'reflect', 'duplicate']);
  });

  it('reads each option as one number, one per point, or absent (0)', () => {
    const none = kochanekBartelsRule.tangents(p, {});
    expect(none.outTangents).toEqual(catmullRomTangents(p).outTangents);
    const some = kochanekBartelsRule.tangents(p, { continuity: [0, -1, 0.5, 0], bias: 0.25, tension: -0.5 });
    const direct = kochanekBartelsTangents(p, fill(4, -0.5), Float64Array.of(0, -1, 0.5, 0), fill(4, 0.25));
    expect(some.outTangents).toEqual(direct.outTangents);
    expect(some.inTangents).toEqual(direct.inTangents);
  });

  it.each([
    [{ tension: [0, 0, 0, 2] }, RangeError, /^tension\[3\] must be in \[-1, 1\], got 2$/],
    [{ tension: 1.5 }, RangeError, /^tension must be in \[-1, 1\], got 1.5$/],
    [{ continuity: [0, -1.01, 0, 0] }, RangeError, /^continuity\[1\] must be in \[-1, 1\], got -1.01$/],
    [{ bias: [0, 0, Number.NaN, 0] }, RangeError, /^bias\[2\] must be a finite number, got NaN$/],
    [{ bias: 'left' }, TypeError, /^bias must be a finite number, got "left"$/],
    [{ continuity: [0, null, 0, 0] }, TypeError, /^continuity\[1\] must be a finite number, got null$/],
    [{ tension: [0, 0, 0] }, RangeError, /^tension must be one number or 4 numbers, got 3$/],
    [{ bias: [0, 0, 0, 0, 0] }, RangeError, /^bias must be one number or 4 numbers, got 5$/],
  ])('rejects %o', (options, type, message) => {
    expect(() => kochanekBartelsRule.tangents(p, options)).toThrow(type);
    expect(() => kochanekBartelsRule.tangents(p, options)).toThrow(message);
  });

  it('range-checks the end points’ values too, and the arrays of the pure function', () => {
    expect(() => kochanekBartelsRule.tangents(p, { tension: [5, 0, 0, 0] })).toThrow(/^tension\[0\] must be in/);
    expect(() => kochanekBartelsTangents(p, zeros(4), Float64Array.of(0, 0, 0, -2), zeros(4))).toThrow(
      /^continuity\[3\] must be in \[-1, 1\], got -2$/,
    );
    expect(() => kochanekBartelsTangents(p, zeros(4), zeros(4), zeros(3))).toThrow(/^bias must hold 4 values/);
  });
});
