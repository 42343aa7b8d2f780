/**
 * The kernel every tangent rule runs (src/tangents/kernel.ts): the check reads each rule's `minPoints`,
 * `minPointsClosed` and `ends`; the walk over the knots with two chords wraps on closed splines; the chords are the
 * doubles a rule would form at the knot.
 */
import { describe, expect, it } from 'vitest';
import { TANGENT_RULES } from '../../src/tangents/index.ts';
import { checkProblem, chords, eachInteriorKnot } from '../../src/tangents/kernel.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';
import { makeProblem, withProblem } from '../support/tangent-problem.ts';

const RULES = Object.values(TANGENT_RULES);

describe('checkProblem reads the rule', () => {
  it.each(RULES.map((r) => [r.method, r] as const))(
    '%s: one point fewer than minPoints / minPointsClosed throws, as the rule itself does',
    (_m, rule) => {
      const named = rule.minPoints === rule.minPointsClosed ? ['', ''] : [' on an open spline', ' on a closed spline'];
      for (const [closed, min, shape] of [
        [false, rule.minPoints, named[0]],
        [true, rule.minPointsClosed, named[1]],
      ] as const) {
        const few = makeProblem(
          Array.from({ length: min - 1 }, (_, i) => [i]),
          undefined,
          { closed },
        );
        const message = `points must hold at least ${min} points for method '${rule.method}'${shape}, got ${min - 1}`;
        expect(() => checkProblem(few, rule)).toThrow(new RangeError(message));
        expect(() => rule.tangents(few, {})).toThrow(new RangeError(message));
        const enough = makeProblem(
          Array.from({ length: min }, (_, i) => [i * i]),
          undefined,
          { closed },
        );
        expect(() => checkProblem(enough, rule)).not.toThrow();
        expect(rule.tangents(enough, {}).outTangents.every(Number.isFinite)).toBe(true);
      }
    },
  );

  it.each(RULES.map((r) => [r.method, r] as const))(
    '%s: knots of the wrong length or not increasing, and ends the rule lacks, throw',
    (_m, rule) => {
      const p = makeProblem([[0], [1], [3], [4]]);
      expect(() => rule.tangents(withProblem(p, { knots: Float64Array.of(0, 1, 2) }), {})).toThrow(
        /^knots must hold 4 values, got 3$/,
      );
      expect(() => rule.tangents(withProblem(p, { knots: Float64Array.of(0, 2, 1, 3) }), {})).toThrow(
        /^knots\[2\] = 1 must be greater than knots\[1\] = 2$/,
      );
      for (const kind of ['default', 'natural', 'not-a-knot'] as const) {
        const q = withProblem(p, { ends: { kind } });
        if (rule.ends.includes(kind)) expect(() => rule.tangents(q, {})).not.toThrow();
        else {
          const allowed = rule.ends.map((e) => `'${e}'`).join(', ');
          expect(() => rule.tangents(q, {})).toThrow(
            new RangeError(`ends for method '${rule.method}' must be one of ${allowed}, got "${kind}"`),
          );
        }
      }
    },
  );
});

describe('eachInteriorKnot and chords', () => {
  it('visits knots 1 … n − 2 open and 0 … n − 1 closed, with the previous chord wrapped at knot 0', () => {
    const seen = (closed: boolean) => {
      const out: [number, number][] = [];
      eachInteriorKnot(makeProblem([[0], [1], [2], [3], [4]], undefined, { closed }), (i, prev) => out.push([i, prev]));
      return out;
    };
    expect(seen(false)).toEqual([
      [1, 0],
      [2, 1],
      [3, 2],
    ]);
    expect(seen(true)).toEqual([
      [0, 4],
      [1, 0],
      [2, 1],
      [3, 2],
      [4, 3],
    ]);
    const pair: number[] = [];
    eachInteriorKnot(makeProblem([[0], [1]]), (i) => pair.push(i));
    expect(pair).toEqual([]);
  });

  it(`chords are (p_{i+1} − p_i)/(u_{i+1} − u_i) bit for bit, closing back to p_0 (seed ${SEED})`, () => {
    withSeed(SEED, () => {
      const r = rng(SEED);
      for (const closed of [false, true]) {
        const n = 7;
        const d = 3;
        const u = [0];
        for (let i = 0; i < (closed ? n : n - 1); i++) u.push(u[i]! + r.uniform(0.1, 3));
        const problem = makeProblem(r.points(n, d, -5, 5), u, { closed });
        const { h, slope } = chords(problem);
        const { points, knots } = problem;
        expect(h.length).toBe(closed ? n : n - 1);
        for (let i = 0; i < h.length; i++) {
          const next = (i + 1) % n;
          expect(h[i]).toBe(knots[i + 1]! - knots[i]!);
          for (let k = 0; k < d; k++) {
            expect(slope[i * d + k]).toBe((points[next * d + k]! - points[i * d + k]!) / (knots[i + 1]! - knots[i]!));
          }
        }
      }
    });
  });
});
