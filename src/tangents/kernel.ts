/**
 * The kernel the tangent rules share: the check of a {@link TangentProblem} against the rule's `minPoints`,
 * `minPointsClosed` and `ends`, the chords, the walk over the knots with a chord on both sides (every knot of a
 * closed spline, with the wrap; the interior ones of an open spline), and the open ends. Each rule supplies only its
 * formula at a knot (and, for monotone, its own default ends).
 * @module
 */
import { nextIndex, previousIndex } from '../base/cyclic.ts';
import { describe, oneOf } from '../base/validate.ts';
import { fillLocalEnds } from './ends.ts';
import type { EndCondition, ResolvedEnds, TangentProblem, TangentRule, Tangents } from './types.ts';

/** What the kernel reads of a rule: its name, the fewest points open and closed, and the ends it supports. */
export type RuleShape = Pick<TangentRule, 'method' | 'minPoints' | 'minPointsClosed' | 'ends'>;

/** The ends of every rule but natural: the rule's own default, natural (x″ = 0) and clamped. */
export const LOCAL_ENDS: readonly ResolvedEnds['kind'][] = ['default', 'natural', 'clamped'];

/** The ends of the three-point rules ({@link localTangents}): {@link LOCAL_ENDS} and the phantom-point ends. */
export const THREE_POINT_ENDS: readonly ResolvedEnds['kind'][] = [...LOCAL_ENDS, 'reflect', 'duplicate'];

/**
 * Checks a problem against a rule: dimension an integer ≥ 1, at least `minPoints` points (`minPointsClosed` when
 * closed), `points` and `knots` of the right lengths, finite strictly increasing knots, and on an open spline an
 * `ends` kind in `rule.ends` with clamped tangents of the spline's dimension. Coordinates are assumed finite (the
 * caller validates them). The count message names the shape only when the rule's two minimums differ.
 * @throws RangeError naming the argument, the index and the value, e.g.
 *   `points must hold at least 3 points for method 'cardinal' on a closed spline, got 2` or
 *   `ends for method 'akima' must be one of 'default', 'natural', 'clamped', got "not-a-knot"`.
 * @example
 * checkProblem(problem, catmullRomRule); // throws for a closed pair
 */
export function checkProblem(problem: TangentProblem, rule: RuleShape): void {
  const { dimension: d, count: n, points, knots, closed, ends } = problem;
  const { method } = rule;
  const min = closed ? rule.minPointsClosed : rule.minPoints;
  if (!Number.isInteger(d) || d < 1) throw new RangeError(`dimension must be an integer ≥ 1, got ${describe(d)}`);
  if (!Number.isInteger(n) || n < min) {
    const shape = rule.minPoints === rule.minPointsClosed ? '' : closed ? ' on a closed spline' : ' on an open spline';
    throw new RangeError(`points must hold at least ${min} points for method '${method}'${shape}, got ${n}`);
  }
  if (points.length !== n * d) throw new RangeError(`points must hold ${n * d} coordinates, got ${points.length}`);
  const m = closed ? n + 1 : n;
  if (knots.length !== m) throw new RangeError(`knots must hold ${m} values, got ${knots.length}`);
  for (let i = 0; i < m; i++) {
    if (!Number.isFinite(knots[i]!)) throw new RangeError(`knots[${i}] must be a finite number, got ${knots[i]}`);
    if (i > 0 && !(knots[i]! > knots[i - 1]!)) {
      throw new RangeError(`knots[${i}] = ${knots[i]} must be greater than knots[${i - 1}] = ${knots[i - 1]}`);
    }
  }
  if (closed) return;
  if (ends.kind === 'per-end') {
    checkEndCondition(ends.start, 'start', d, rule);
    checkEndCondition(ends.end, 'end', d, rule);
    return;
  }
  oneOf(ends.kind, `ends for method '${method}'`, rule.ends);
  if (ends.kind === 'clamped') {
    for (const [name, v] of [['start', ends.start] as const, ['end', ends.end] as const]) {
      if (v.length !== d) throw new RangeError(`ends ${name} tangent must have ${d} coordinates, got ${v.length}`);
    }
  }
}

/** One end of `'per-end'` ends: a kind the rule supports (see `TangentRule.ends`), a value of the spline's dimension. */
function checkEndCondition(c: EndCondition, name: 'start' | 'end', d: number, rule: RuleShape): void {
  const needs = c.kind === 'derivative' ? (c.order === 1 ? 'clamped' : 'natural') : c.kind;
  if (!rule.ends.includes(needs)) {
    const what = c.kind === 'derivative' ? `{ derivative: ${c.order} }` : `'${c.kind}'`;
    throw new RangeError(`ends ${name} = ${what} is not supported by method '${rule.method}'`);
  }
  if (c.kind === 'derivative' && c.value.length !== d) {
    throw new RangeError(`ends ${name} derivative must have ${d} coordinates, got ${c.value.length}`);
  }
}

/** Knot intervals and chord velocities of a problem, one per segment (n − 1 open, n closed). */
export interface Chords {
  /** h_i = u_{i+1} − u_i. */
  readonly h: Float64Array;
  /** δ_i = (p_{i+1} − p_i)/h_i, flat `segments·dimension` (p_n is p_0 on a closed spline). */
  readonly slope: Float64Array;
}

/**
 * The knot intervals h_i = u_{i+1} − u_i and chord velocities δ_i = (p_{i+1} − p_i)/h_i (docs/formulas.md notation Δ_i
 * and v_i), one per segment, with p_n = p_0 on a closed spline. Each δ_i is one subtraction and one division, so
 * a rule that reads δ_{i−1} and δ_i gets the same doubles as one that forms them at the knot.
 * @example
 * chords(problem).slope; // δ_0, δ_1, … (dimension values each)
 */
export function chords(problem: TangentProblem): Chords {
  const { dimension: d, count: n, points, knots, closed } = problem;
  const segments = closed ? n : n - 1;
  const h = new Float64Array(segments);
  const slope = new Float64Array(segments * d);
  for (let i = 0; i < segments; i++) {
    h[i] = knots[i + 1]! - knots[i]!;
    const next = nextIndex(i, n) * d;
    for (let k = 0; k < d; k++) slope[i * d + k] = (points[next + k]! - points[i * d + k]!) / h[i]!;
  }
  return { h, slope };
}

/**
 * Calls `knot(i, prev)` at every knot with a chord on both sides, in increasing i: chord `prev` ends at knot i and
 * chord i starts there. On a closed spline that is every knot, and knot 0's previous chord is n − 1 (from point
 * n − 1 back to point 0, across h_{n−1} = u_n − u_{n−1}); on an open spline the knots 1 … n − 2, with prev = i − 1.
 * @example
 * eachInteriorKnot(problem, (i, prev) => { m[i] = 0.5 * (slope[prev] + slope[i]); });
 */
export function eachInteriorKnot(problem: TangentProblem, knot: (i: number, prev: number) => void): void {
  const segments = problem.closed ? problem.count : problem.count - 1;
  for (let i = problem.closed ? 0 : 1; i < segments; i++) knot(i, previousIndex(i, segments));
}

/**
 * Runs a local rule: {@link checkProblem} against `rule`, the {@link chords}, then `interior(chords, inTangents,
 * outTangents)` (which writes at least every knot of {@link eachInteriorKnot}), and on an open spline the ends by
 * `ends.ts` `fillLocalEnds`: clamped, the given vectors; two points, the chord; `'natural'`, x″ = 0 from the
 * neighbouring tangent (docs/formulas.md F11); `'default'`, the rule's `defaultEnds` when it has its own, else natural.
 * @param c1 true when in_i = out_i: both results are then the same array.
 * @returns the tangents dP/du, n·dimension values each.
 * @throws RangeError as {@link checkProblem}.
 * @example
 * ruleTangents(problem, monotoneRule, true, (c, _in, m) => { … }, (c, m) => { … });
 */
export function ruleTangents(
  problem: TangentProblem,
  rule: RuleShape,
  c1: boolean,
  interior: (c: Chords, inTangents: Float64Array, outTangents: Float64Array) => void,
  defaultEnds?: (c: Chords, inTangents: Float64Array, outTangents: Float64Array) => void,
): Tangents {
  checkProblem(problem, rule);
  const size = problem.count * problem.dimension;
  const outTangents = new Float64Array(size);
  const inTangents = c1 ? outTangents : new Float64Array(size);
  const c = chords(problem);
  interior(c, inTangents, outTangents);
  if (!problem.closed) {
    fillLocalEnds(problem, inTangents, outTangents, defaultEnds && (() => defaultEnds(c, inTangents, outTangents)));
  }
  return { inTangents, outTangents };
}

/**
 * The weights of one knot of a three-point rule, written into `w`: `out_i = w[0]·v_{i−1} + w[1]·v_i` and
 * `in_i = w[2]·v_{i−1} + w[3]·v_i`. `hPrev` = h_{i−1} and `hNext` = h_i are the intervals before and after knot `i`
 * (wrapped on closed splines).
 */
export type KnotWeights = (i: number, hPrev: number, hNext: number, w: Float64Array) => void;

/**
 * The kernel of the three-point rules (catmull-rom, cardinal, kochanek-bartels, finite-difference): at every knot of
 * {@link eachInteriorKnot}, `out_i` and `in_i` from the two chord velocities around it with the rule's
 * {@link KnotWeights}; the open ends natural or clamped ({@link ruleTangents}), or with `'reflect'`/`'duplicate'` the
 * same weights at the end knots with a phantom chord beyond them (`types.ts` `PhantomEnds`; the end knot's
 * outgoing weights at the start, its incoming ones at the finish, and in = out there).
 * @param c1 true when `in_i = out_i` (only `w[0]`, `w[1]` are read, and both results are the same array).
 * @example
 * localTangents(problem, finiteDifferenceRule, (_i, _hp, _hn, w) => { w[0] = w[1] = 0.5; }, true);
 */
export function localTangents(problem: TangentProblem, rule: RuleShape, weights: KnotWeights, c1: boolean): Tangents {
  return ruleTangents(problem, rule, c1, ({ h, slope }, inTangents, outTangents) => {
    const d = problem.dimension;
    const w = new Float64Array(4);
    eachInteriorKnot(problem, (i, prev) => {
      weights(i, h[prev]!, h[i]!, w);
      for (let k = 0; k < d; k++) {
        const vPrev = slope[prev * d + k]!;
        const vNext = slope[i * d + k]!;
        outTangents[i * d + k] = w[0]! * vPrev + w[1]! * vNext;
        if (!c1) inTangents[i * d + k] = w[2]! * vPrev + w[3]! * vNext;
      }
    });
    const ends = problem.ends;
    if (problem.closed || (ends.kind !== 'reflect' && ends.kind !== 'duplicate')) return;
    // Phantom ends (types.ts PhantomEnds): the rule's formula at knots 0 and n − 1 with a phantom chord beyond.
    const n = problem.count;
    const reflect = ends.kind === 'reflect';
    const first = h[0]!;
    const last = h[n - 2]!;
    const hPhantom = (hEnd: number) => (reflect || ends.alpha === 0 ? hEnd : 0);
    weights(0, hPhantom(first), first, w);
    for (let k = 0; k < d; k++) {
      const v = slope[k]!;
      outTangents[k] = inTangents[k] = w[0]! * (reflect ? v : 0) + w[1]! * v;
    }
    weights(n - 1, last, hPhantom(last), w);
    const e = (n - 1) * d;
    for (let k = 0; k < d; k++) {
      const v = slope[(n - 2) * d + k]!;
      inTangents[e + k] = outTangents[e + k] = (c1 ? w[0]! : w[2]!) * v + (c1 ? w[1]! : w[3]!) * (reflect ? v : 0);
    }
  });
}
