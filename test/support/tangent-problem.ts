/**
 * Helpers for the local tangent-rule tests: hand-built flat {@link TangentProblem}s, per-point reads, the second
 * derivative of an end segment, and fast-check arbitraries for random problems.
 */
import fc from 'fast-check';
import { expect } from 'vitest';
import { cardinalTangents } from '../../src/tangents/cardinal.ts';
import { catmullRomTangents } from '../../src/tangents/catmull-rom.ts';
import { finiteDifferenceTangents } from '../../src/tangents/finite-difference.ts';
import { kochanekBartelsTangents } from '../../src/tangents/kochanek-bartels.ts';
import type { ResolvedEnds, TangentProblem, Tangents } from '../../src/tangents/types.ts';
import { assertClose, assertVectorClose } from './assert.ts';
import { type Rng, rng, withSeed } from './rng.ts';

/** Builds a problem from nested points. Knots default to 0, 1, 2, … (n + 1 of them when closed). */
export function makeProblem(
  points: readonly (readonly number[])[],
  knots?: readonly number[],
  options: { closed?: boolean; ends?: ResolvedEnds } = {},
): TangentProblem {
  const count = points.length;
  const dimension = points[0]!.length;
  const closed = options.closed ?? false;
  const u = knots ?? Array.from({ length: closed ? count + 1 : count }, (_, i) => i);
  return {
    dimension,
    count,
    points: Float64Array.from(points.flat()),
    knots: Float64Array.from(u),
    closed,
    ends: options.ends ?? { kind: 'default' },
  };
}

/** Returns a copy of `problem` with some fields replaced. */
export function withProblem(problem: TangentProblem, change: Partial<TangentProblem>): TangentProblem {
  return { ...problem, ...change };
}

/** The vector of point `i` in a flat array. */
export function at(flat: Float64Array, i: number, d: number): number[] {
  return Array.from(flat.subarray(i * d, (i + 1) * d));
}

/** Cumulative knots from a start value and positive intervals. */
export function knotsFrom(start: number, intervals: readonly number[]): number[] {
  const u = [start];
  for (const h of intervals) u.push(u[u.length - 1]! + h);
  return u;
}

/**
 * d²x/du² of an open spline at its start (u_0, via segment 0) or its finish (u_{n−1}, via segment n−2), computed from
 * the Hermite segment's points and unit-parameter tangents R0 = h·out, R1 = h·in:
 * at t = 0, (−6P0 + 6P1 − 4R0 − 2R1)/h²; at t = 1, (6P0 − 6P1 + 2R0 + 4R1)/h².
 * Also returns `scale`, the sum of the magnitudes of the terms, for a rounding-aware tolerance.
 */
export function endSecondDerivative(
  problem: TangentProblem,
  tangents: Tangents,
  atStart: boolean,
): { value: number[]; scale: number } {
  const { dimension: d, count: n, points, knots } = problem;
  const s = atStart ? 0 : n - 2;
  const h = knots[s + 1]! - knots[s]!;
  const value: number[] = [];
  let scale = 0;
  for (let k = 0; k < d; k++) {
    const p0 = points[s * d + k]!;
    const p1 = points[(s + 1) * d + k]!;
    const r0 = h * tangents.outTangents[s * d + k]!;
    const r1 = h * tangents.inTangents[(s + 1) * d + k]!;
    const terms = atStart ? [-6 * p0, 6 * p1, -4 * r0, -2 * r1] : [6 * p0, -6 * p1, 2 * r0, 4 * r1];
    value.push(terms.reduce((a, b) => a + b, 0) / (h * h));
    scale = Math.max(scale, terms.reduce((a, b) => a + Math.abs(b), 0) / (h * h));
  }
  return { value, scale };
}

/** The largest |x| in a flat array (at least the smallest normal, so it can divide). */
export function maxAbs(flat: ArrayLike<number>): number {
  let m = Number.MIN_VALUE;
  for (let i = 0; i < flat.length; i++) m = Math.max(m, Math.abs(flat[i]!));
  return m;
}

/** A rule under test, with random rule parameters drawn from `params` (one value in [0, 1) per call). */
export interface LocalRule {
  readonly name: string;
  readonly c1: boolean;
  compute(problem: TangentProblem, params: readonly number[]): Tangents;
}

/** Maps a [0, 1) value to [−1, 1]. */
const sym = (x: number) => 2 * x - 1;

/** Every local rule; point i takes its parameters from r[3i], r[3i + 1], r[3i + 2] (numbers in [0, 1), wrapped). */
export const LOCAL_RULES: readonly LocalRule[] = [
  { name: 'catmull-rom', c1: true, compute: (p) => catmullRomTangents(p) },
  {
    name: 'cardinal',
    c1: true,
    compute: (p, r) =>
      cardinalTangents(
        p,
        Float64Array.from({ length: p.count }, (_, i) => 3 * sym(r[(3 * i) % r.length]!)),
      ),
  },
  {
    name: 'kochanek-bartels',
    c1: false,
    compute: (p, r) => {
      const per = (j: number) => Float64Array.from({ length: p.count }, (_, i) => sym(r[(3 * i + j) % r.length]!));
      return kochanekBartelsTangents(p, per(0), per(1), per(2));
    },
  },
  { name: 'finite-difference', c1: true, compute: (p) => finiteDifferenceTangents(p) },
];

/** A random problem: its points, intervals, start knot, whether closed, and rule parameters in [0, 1). */
export interface RandomCase {
  readonly points: number[][];
  readonly intervals: number[];
  readonly start: number;
  readonly closed: boolean;
  readonly params: number[];
}

/** Coordinates in [−10, 10]; values below 1e-150 in magnitude become 0, keeping every product clear of subnormals. */
const coord = fc.double({ min: -10, max: 10, noNaN: true }).map((x) => (Math.abs(x) < 1e-150 ? 0 : x));

/** Arbitrary problems: 2–9 points (3–9 closed), dimension 1–3, intervals in [0.05, 5]. */
export const randomCase: fc.Arbitrary<RandomCase> = fc
  .record({ n: fc.integer({ min: 2, max: 9 }), d: fc.integer({ min: 1, max: 3 }), closed: fc.boolean() })
  .chain(({ n, d, closed }) => {
    const count = closed ? Math.max(n, 3) : n;
    return fc.record({
      points: fc.array(fc.array(coord, { minLength: d, maxLength: d }), { minLength: count, maxLength: count }),
      intervals: fc.array(fc.double({ min: 0.05, max: 5, noNaN: true }), {
        minLength: closed ? count : count - 1,
        maxLength: closed ? count : count - 1,
      }),
      start: fc.double({ min: -10, max: 10, noNaN: true }),
      closed: fc.constant(closed),
      params: fc.array(fc.double({ min: 0, max: 1, maxExcluded: true, noNaN: true }), { minLength: 27, maxLength: 27 }),
    });
  });

/** Like {@link randomCase}, but with dyadic intervals (k/8, k = 1…32) and an integer start, so knots are exact. */
export const dyadicCase: fc.Arbitrary<RandomCase> = fc
  .tuple(randomCase, fc.array(fc.integer({ min: 1, max: 32 }), { minLength: 10, maxLength: 10 }))
  .map(([c, ks]) => ({ ...c, intervals: c.intervals.map((_, i) => ks[i]! / 8), start: Math.round(c.start) }));

/**
 * A bound on the magnitude of the terms that make up any tangent of a local rule on `problem` (weights ≤ 8, chord
 * velocities ≤ 2·max|x|/h, natural ends adding 3·max|x|/h): rounding errors are a few ulps of this.
 */
export function termScale(problem: TangentProblem): number {
  return (32 * maxAbs(problem.points)) / minInterval(problem.knots);
}

/** The shortest interval between consecutive knots. */
export function minInterval(knots: Float64Array): number {
  let hMin = Infinity;
  for (let i = 1; i < knots.length; i++) hMin = Math.min(hMin, knots[i]! - knots[i - 1]!);
  return hMin;
}

/** The problem of a {@link RandomCase}, with natural ends when open. */
export function problemOf(c: RandomCase, ends: ResolvedEnds = { kind: 'natural' }): TangentProblem {
  return makeProblem(c.points, knotsFrom(c.start, c.intervals), { closed: c.closed, ends });
}

/** `count` knots from a random origin in [−5, 5) with spacings uniform in [lo, hi). */
export function randomKnots(r: Rng, count: number, lo: number, hi: number): number[] {
  const knots = [r.uniform(-5, 5)];
  for (let i = 1; i < count; i++) knots.push(knots[i - 1]! + r.uniform(lo, hi));
  return knots;
}

/**
 * x″ of segment i, coordinate k, at its start (t = 0) or end (t = 1), from points and R = h·m (docs/design.md §3):
 * (−6P0 + 6P1 − 4R0 − 2R1)/h² at t = 0 and (6P0 − 6P1 + 2R0 + 4R1)/h² at t = 1.
 */
export function segmentSecondDerivative(p: TangentProblem, tg: Tangents, i: number, k: number, atEnd: boolean): number {
  const { dimension: d, points, knots } = p;
  const h = knots[i + 1]! - knots[i]!;
  const [p0, p1] = [points[i * d + k]!, points[(i + 1) * d + k]!];
  const [r0, r1] = [h * tg.outTangents[i * d + k]!, h * tg.inTangents[(i + 1) * d + k]!];
  return (atEnd ? 6 * p0 - 6 * p1 + 2 * r0 + 4 * r1 : -6 * p0 + 6 * p1 - 4 * r0 - 2 * r1) / (h * h);
}

/** A tangent rule under test as a function of the problem alone (its parameters bound). */
export type RuleOf = (problem: TangentProblem) => Tangents;

/**
 * The end conditions of a rule with 'default', 'clamped' and 'natural' ends: on 50 random open planar problems of
 * 3–9 points in [−10, 10]² with knot steps in `steps`, 'clamped' replaces the two end tangents by the given vectors
 * and 'natural' ends have x″ = 0 (within `naturalTolerance`, the rounding of the x″ terms), while both leave every
 * interior tangent of the default ends unchanged, bit for bit.
 */
export function checkEnds(rule: RuleOf, steps: readonly [number, number], naturalTolerance: number): void {
  const r = rng();
  for (let trial = 0; trial < 50; trial++) {
    const n = r.int(3, 9);
    const pts = r.points(n, 2, -10, 10);
    const knots = randomKnots(r, n, steps[0], steps[1]);
    const open = (ends: ResolvedEnds) => makeProblem(pts, knots, { ends, closed: false });
    const base = rule(open({ kind: 'default' })).outTangents;
    const start = Float64Array.of(0.5, -7);
    const end = Float64Array.of(3, 0);
    const tc = rule(open({ kind: 'clamped', start, end })).outTangents;
    assertVectorClose(tc.subarray(2, 2 * n - 2), base.subarray(2, 2 * n - 2), { abs: 0 }, 'interior');
    assertVectorClose([...tc.subarray(0, 2), ...tc.subarray(2 * n - 2)], [...start, ...end], { abs: 0 }, 'clamped');
    const nat = open({ kind: 'natural' });
    const tn = rule(nat);
    assertVectorClose(tn.outTangents.subarray(2, 2 * n - 2), base.subarray(2, 2 * n - 2), { abs: 0 }, 'interior');
    for (let k = 0; k < 2; k++) {
      assertClose(segmentSecondDerivative(nat, tn, 0, k, false), 0, { abs: naturalTolerance }, `x″(u₀)[${k}]`);
      assertClose(segmentSecondDerivative(nat, tn, n - 2, k, true), 0, { abs: naturalTolerance }, `x″(u_n−1)[${k}]`);
    }
  }
}

/** Tolerances of {@link equivarianceProperty}; `abs` is per unit of the problem's scale. */
export interface EquivarianceTolerances {
  readonly translated: { readonly abs: number; readonly rel: number };
  readonly scaled: { readonly abs: number; readonly rel: number };
  readonly knots: { readonly abs: number; readonly rel: number };
}

/**
 * The property that a rule's tangents are finite at any scale (points in ±10^e, e ∈ [−7, 7], 2–12 points, 1–3-D, open
 * or closed, knot steps in `steps`) and equivariant: translating the points leaves them, scaling the points by
 * s ∈ [−5, 5] scales them by s, and knots u → a·u + b (a ∈ [0.1, 10]) divide them by a.
 */
export function equivarianceProperty(rule: RuleOf, steps: readonly [number, number], tol: EquivarianceTolerances) {
  const arb = fc.record({ n: fc.integer({ min: 2, max: 12 }), d: fc.integer({ min: 1, max: 3 }), seed: fc.nat() });
  return fc.property(arb, fc.boolean(), ({ n, d, seed }, closed) =>
    withSeed(seed, () => {
      const r = rng(seed);
      const scale = 10 ** r.uniform(-7, 7);
      const p = makeProblem(r.points(n, d, -scale, scale), randomKnots(r, closed ? n + 1 : n, steps[0], steps[1]), {
        ends: { kind: 'default' },
        closed,
      });
      const m = rule(p).outTangents;
      expect(m.every(Number.isFinite)).toBe(true);
      const shift = r.uniform(-10, 10) * scale;
      const s = r.uniform(-5, 5);
      const a = r.uniform(0.1, 10);
      const b = r.uniform(-50, 50);
      const within = (t: { abs: number; rel: number }) => ({ abs: t.abs * scale, rel: t.rel });
      const moved = rule({ ...p, points: p.points.map((v) => v + shift) }).outTangents;
      assertVectorClose(moved, m, within(tol.translated), 'translated');
      const scaled = rule({ ...p, points: p.points.map((v) => v * s) }).outTangents;
      assertVectorClose(
        scaled,
        m.map((v) => v * s),
        within(tol.scaled),
        'scaled',
      );
      const reknotted = rule({ ...p, knots: p.knots.map((u) => a * u + b) }).outTangents;
      assertVectorClose(
        reknotted,
        m.map((v) => v / a),
        within(tol.knots),
        'knots',
      );
    }),
  );
}
