/**
 * Seeded random splines with the degeneracies the batch measures and the segment search must survive (zero tangents
 * at knots, repeated points), and random parameter lists over and beyond their domains.
 */
import type { SplineData } from '../../src/core/spline-data.ts';
import { HermiteSpline } from '../../src/index.ts';
import { dataOf } from '../../src/spline.ts';
import type { Rng } from './rng.ts';

/** How {@link degenerateSpline} draws: its point count, degeneracies and knot spacings. */
export interface DegenerateSplineOptions {
  /** The number of drawn points, uniform in [lo, hi] (repeats come on top). */
  readonly count: readonly [number, number];
  /** The chance of a zero tangent at a point: a cusp (or a pause) at its knot. 0 draws nothing. */
  readonly zeroTangent: number;
  /** The chance that a point comes again with zero tangents on both: a zero-length segment. 0 draws nothing. */
  readonly repeat: number;
  /** Knot spacings, uniform in [lo, hi). */
  readonly spacing: readonly [number, number];
}

/**
 * A random spline of the given dimension: points in [−1, 1]ᵈ, tangents in [−3, 3]ᵈ, some of them zero and some points
 * repeated (per `options`), on random increasing knots from 0, open or closed.
 */
export function degenerateSpline(
  r: Rng,
  dimension: number,
  closed: boolean,
  options: DegenerateSplineOptions,
): SplineData {
  const n = r.int(options.count[0], options.count[1]);
  const points: number[][] = [];
  const tangents: number[][] = [];
  const zero = Array.from({ length: dimension }, () => 0);
  for (let i = 0; i < n; i++) {
    const p = Array.from({ length: dimension }, () => r.uniform(-1, 1));
    const cusp = options.zeroTangent > 0 && r.next() < options.zeroTangent;
    points.push(p);
    tangents.push(cusp ? zero : Array.from({ length: dimension }, () => r.uniform(-3, 3)));
    if (options.repeat > 0 && r.next() < options.repeat) {
      points.push(p.slice());
      tangents[tangents.length - 1] = zero;
      tangents.push(zero);
    }
  }
  const [lo, hi] = options.spacing;
  const knots = [0];
  for (let i = 1; i < points.length + (closed ? 1 : 0); i++) knots.push(knots[i - 1]! + r.uniform(lo, hi));
  return dataOf(new HermiteSpline({ points, tangents, knots, closed }));
}

/** The splines of the curvature and segment-search tests: 2–15 points, a fifth of the tangents zero, some repeats. */
export const CURVATURE_SPLINES: DegenerateSplineOptions = {
  count: [2, 15],
  zeroTangent: 0.2,
  repeat: 0.15,
  spacing: [0.1, 2],
};

/** Parameters over and beyond the domain, every knot exactly, and a few repeats; sorted. */
export function sortedParameters(r: Rng, data: SplineData): number[] {
  const { knots } = data;
  const u0 = knots[0]!;
  const uN = knots[knots.length - 1]!;
  const us = Array.from(knots);
  for (let j = 0; j < 60; j++) us.push(u0 + r.uniform(-0.3, 1.3) * (uN - u0));
  us.push(u0 - 5 * (uN - u0), uN + 7.5 * (uN - u0), knots[1]!, knots[1]!);
  return us.sort((a, b) => a - b);
}

/** A Fisher–Yates shuffled copy. */
export function shuffled(r: Rng, us: readonly number[]): number[] {
  const a = us.slice();
  for (let i = a.length - 1; i > 0; i--) {
    const j = r.int(0, i);
    [a[i], a[j]] = [a[j]!, a[i]!];
  }
  return a;
}
