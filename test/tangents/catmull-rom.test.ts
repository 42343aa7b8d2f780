import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { catmullRomRule, catmullRomTangents } from '../../src/tangents/catmull-rom.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { fcParams, rng, SEED, withSeed } from '../support/rng.ts';
import { at, knotsFrom, makeProblem, termScale } from '../support/tangent-problem.ts';

describe('catmullRomTangents: hand examples', () => {
  it('1D uniform, x = u²: interior (x_{i+1} − x_{i−1})/2, natural ends', () => {
    const t = catmullRomTangents(makeProblem([[0], [1], [4], [9]]));
    // interior: (4 − 0)/2 = 2, (9 − 1)/2 = 4; ends: 3·1/2 − 2/2 = 0.5, 3·5/2 − 4/2 = 5.5
    assertVectorClose(t.outTangents, [0.5, 2, 4, 5.5], { abs: 1e-15 }, 'out');
    expect(t.inTangents).toBe(t.outTangents);
  });

  it('2D uniform: (0,0), (1,1), (2,0)', () => {
    const t = catmullRomTangents(
      makeProblem([
        [0, 0],
        [1, 1],
        [2, 0],
      ]),
    );
    assertVectorClose(at(t.outTangents, 1, 2), [1, 0], { abs: 1e-15 }, 'm1');
    assertVectorClose(at(t.outTangents, 0, 2), [1, 1.5], { abs: 1e-15 }, 'm0');
    assertVectorClose(at(t.outTangents, 2, 2), [1, -1.5], { abs: 1e-15 }, 'm2');
  });

  it('non-uniform: the opposite interval weights each chord velocity', () => {
    // h0 = 1, h1 = 2, v0 = 1, v1 = 2: m1 = (2·1 + 1·2)/3 = 4/3, not the secant 5/3 nor the mean 3/2.
    const t = catmullRomTangents(makeProblem([[0], [1], [5]], [0, 1, 3]));
    assertClose(t.outTangents[1]!, 4 / 3, { rel: 1e-15 }, 'm1');
    // natural ends: 3·1/2 − (4/3)/2 = 5/6; 3·4/(2·2) − (4/3)/2 = 7/3
    assertClose(t.outTangents[0]!, 5 / 6, { rel: 1e-15 }, 'm0');
    assertClose(t.outTangents[2]!, 7 / 3, { rel: 1e-15 }, 'm2');
  });

  it('reproduces the derivative of a 3D quadratic at interior non-uniform knots', () => {
    const knots = [0, 0.5, 2, 2.25, 4, 7];
    const a = [1, -2, 0.5];
    const b = [3, 0.25, -1];
    const c = [-1, 2, 4];
    const f = (u: number) => a.map((ak, k) => ak * u * u + b[k]! * u + c[k]!);
    const df = (u: number) => a.map((ak, k) => 2 * ak * u + b[k]!);
    const t = catmullRomTangents(makeProblem(knots.map(f), knots));
    for (let i = 1; i < knots.length - 1; i++) {
      assertVectorClose(at(t.outTangents, i, 3), df(knots[i]!), { abs: 1e-13, rel: 1e-13 }, `m${i}`);
    }
  });

  it('two points give the straight chord at both ends', () => {
    const t = catmullRomTangents(
      makeProblem(
        [
          [1, 2, 3],
          [3, 6, 3],
        ],
        [1, 3],
      ),
    );
    assertVectorClose(t.outTangents, [1, 2, 0, 1, 2, 0], { abs: 1e-15 }, 'out');
    assertVectorClose(t.inTangents, [1, 2, 0, 1, 2, 0], { abs: 1e-15 }, 'in');
  });

  it('closed square: every knot is interior, neighbours wrap', () => {
    const t = catmullRomTangents(
      makeProblem(
        [
          [1, 0],
          [0, 1],
          [-1, 0],
          [0, -1],
        ],
        undefined,
        { closed: true },
      ),
    );
    assertVectorClose(t.outTangents, [0, 1, -1, 0, 0, -1, 1, 0], { abs: 1e-15 }, 'out');
  });

  it('closed non-uniform: point 0 uses point n−1 across h_{n−1} = u_n − u_{n−1}', () => {
    // points 0, 1, 5 on a loop with knots 0, 1, 3, 6: at point 0, prev = 5 over h = 3, next = 1 over h = 1.
    const t = catmullRomTangents(makeProblem([[0], [1], [5]], [0, 1, 3, 6], { closed: true }));
    const m0 = (1 * ((0 - 5) / 3) + 3 * ((1 - 0) / 1)) / 4; // (h0·v_{−1} + h_{−1}·v0)/(h_{−1} + h0)
    const m2 = (3 * ((5 - 1) / 2) + 2 * ((0 - 5) / 3)) / 5;
    assertVectorClose(t.outTangents, [m0, 4 / 3, m2], { rel: 1e-15, abs: 1e-15 }, 'out');
  });
});

describe('catmullRomTangents: uniform form', () => {
  it('equals (x_{i+1} − x_{i−1})/(2h) on knots with spacing h (random 2D)', () => {
    const r = rng(SEED);
    withSeed(r.seed, () => {
      for (let trial = 0; trial < 50; trial++) {
        const n = r.int(3, 10);
        const h = r.uniform(0.1, 10);
        const pts = r.points(n, 2, -5, 5);
        const p = makeProblem(pts, knotsFrom(r.uniform(-3, 3), Array(n - 1).fill(h)));
        const t = catmullRomTangents(p);
        const tol = { abs: 64 * Number.EPSILON * termScale(p) };
        for (let i = 1; i < n - 1; i++) {
          const want = [0, 1].map((k) => (pts[i + 1]![k]! - pts[i - 1]![k]!) / (2 * h));
          assertVectorClose(at(t.outTangents, i, 2), want, tol, `trial ${trial} m${i}`);
        }
      }
    });
  });

  it('is exact for any quadratic on random knots (property)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 0.05, max: 4, noNaN: true }), { minLength: 2, maxLength: 8 }),
        fc.tuple(
          fc.double({ min: -5, max: 5, noNaN: true }),
          fc.double({ min: -5, max: 5, noNaN: true }),
          fc.double({ min: -5, max: 5, noNaN: true }),
        ),
        (intervals, [a, b, c]) => {
          const knots = knotsFrom(0, intervals);
          const t = catmullRomTangents(
            makeProblem(
              knots.map((u) => [a * u * u + b * u + c]),
              knots,
            ),
          );
          // Rounding: the values (up to F) are differenced and divided by intervals ≥ hMin.
          const F = Math.max(...knots.map((u) => Math.abs(a) * u * u + Math.abs(b) * u + Math.abs(c)));
          const tol = (64 * Number.EPSILON * F) / Math.min(...intervals) + 1e-300; // + underflow
          for (let i = 1; i < knots.length - 1; i++) {
            assertClose(t.outTangents[i]!, 2 * a * knots[i]! + b, { abs: tol }, `m${i}`);
          }
        },
      ),
      fcParams(),
    );
  });
});

describe('catmullRomRule', () => {
  it('describes itself and ignores options', () => {
    expect(catmullRomRule.method).toBe('catmull-rom');
    expect(catmullRomRule.minPoints).toBe(2);
    expect(catmullRomRule.minPointsClosed).toBe(3);
    expect(catmullRomRule.options).toEqual([]);
    expect(catmullRomRule.ends).toEqual(['default', 'natural', 'clamped', 'reflect', 'duplicate']);
    const p = makeProblem([[0], [1], [5]], [0, 1, 3]);
    expect(catmullRomRule.tangents(p, {}).outTangents).toEqual(catmullRomTangents(p).outTangents);
  });
});
