/**
 * Overlap detection for one pair of segments: where two cubic segments run along each other within `accuracy`
 * (docs/formulas.md F22). Called only for the pairs that fat-line clipping could not settle within its budget.
 * @module
 */

import type { SplineData } from '../core/spline-data.ts';
import { polynomialRoots } from '../math/poly-roots.ts';
import { pieceBezier } from './intersect-clip.ts';
import { projectionQuintic } from './nearest.ts';

/** An overlap of segment sa of a with segment sb of b: a's [ta0, ta1] (ta0 < ta1) runs along b's tb0 → tb1. */
export interface SegmentOverlap {
  ta0: number;
  tb0: number;
  ta1: number;
  tb1: number;
}

const quintic = new Float64Array(6);
const roots = new Float64Array(6);
let q = new Float64Array(3);
let bez1 = new Float64Array(12);
let bez2 = new Float64Array(12);

/** Squared distance from q to segment s of data at t. */
function distanceSq(data: SplineData, s: number, t: number): number {
  const d = data.dimension;
  const c = data.coefficients;
  let sum = 0;
  for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
    const e = c[j]! - q[k]! + t * (c[j + 1]! + t * (c[j + 2]! + t * c[j + 3]!));
    sum += e * e;
  }
  return sum;
}

/**
 * The parameter t ∈ [0, 1] of the point of segment s nearest to `q` (the scratch point): the ends or a root of the
 * quintic (P − q)·P′ (as `nearest` solves it, docs/formulas.md F19); returns it and leaves its squared distance in
 * `lastSq`.
 */
let lastSq = 0;
function project(data: SplineData, s: number): number {
  projectionQuintic(data, s, q, quintic);
  let best = 0;
  let bestSq = distanceSq(data, s, 0);
  const end = distanceSq(data, s, 1);
  if (end < bestSq) {
    best = 1;
    bestSq = end;
  }
  const n = polynomialRoots(roots, quintic, 0, 1);
  for (let i = 0; i < n; i++) {
    const e = distanceSq(data, s, roots[i]!);
    if (e < bestSq) {
      best = roots[i]!;
      bestSq = e;
    }
  }
  lastSq = bestSq;
  return best;
}

/** Writes the point of segment s at t into the scratch point q. */
function pointInto(data: SplineData, s: number, t: number): void {
  const d = data.dimension;
  const c = data.coefficients;
  for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
    q[k] = c[j]! + t * (c[j + 1]! + t * (c[j + 2]! + t * c[j + 3]!));
  }
}

/** Whether all four control points of `bez` lie within `tol` of the line through its first and last. */
function straight(bez: Float64Array, d: number, tol: number): boolean {
  let ee = 0;
  for (let k = 0; k < d; k++) ee += (bez[3 * d + k]! - bez[k]!) ** 2;
  if (!(ee > 0)) return false;
  for (let i = 1; i < 3; i++) {
    let we = 0;
    let ww = 0;
    for (let k = 0; k < d; k++) {
      const w = bez[i * d + k]! - bez[k]!;
      we += w * (bez[3 * d + k]! - bez[k]!);
      ww += w * w;
    }
    if (ww - (we * we) / ee > tol * tol) return false;
  }
  return true;
}

/**
 * The overlap of segment sa of `a` with segment sb of `b`, or undefined. Candidates for its two ends are the ends of
 * either segment that lie within `accuracy` of the other (found by exact projection); the two farthest apart along a
 * are taken, and the overlap is confirmed when the Bézier control points of a on [ta0, ta1] and of b on [tb0, tb1]
 * are pairwise within accuracy: then |a(ta0 + σ(ta1 − ta0)) − b(tb0 + σ(tb1 − tb0))| ≤ accuracy for every σ ∈ [0, 1]
 * (the difference is a Bézier curve with those control differences, inside their convex hull), a proof, not a
 * sample. Two straight pieces (control points within accuracy of their chords) also overlap, whatever their speed.
 */
export function segmentOverlap(
  a: SplineData,
  sa: number,
  b: SplineData,
  sb: number,
  accuracy: number,
): SegmentOverlap | undefined {
  const d = a.dimension;
  if (q.length < d) q = new Float64Array(d);
  if (bez1.length < 4 * d) {
    bez1 = new Float64Array(4 * d);
    bez2 = new Float64Array(4 * d);
  }
  const accSq = accuracy * accuracy;
  const ends: number[] = [];
  for (const t of [0, 1]) {
    pointInto(a, sa, t);
    const tb = project(b, sb);
    if (lastSq <= accSq) ends.push(t, tb);
    pointInto(b, sb, t);
    const ta = project(a, sa);
    if (lastSq <= accSq) ends.push(ta, t);
  }
  if (ends.length < 4) return undefined;
  let lo = 0;
  let hi = 0;
  for (let i = 2; i < ends.length; i += 2) {
    if (ends[i]! < ends[lo]!) lo = i;
    if (ends[i]! > ends[hi]!) hi = i;
  }
  const ta0 = ends[lo]!;
  const tb0 = ends[lo + 1]!;
  const ta1 = ends[hi]!;
  const tb1 = ends[hi + 1]!;
  if (!(ta1 > ta0) || tb1 === tb0) return undefined;
  pieceBezier(a, sa, ta0, ta1, bez1);
  pieceBezier(b, sb, tb0, tb1, bez2);
  let same = true;
  for (let i = 0; i < 4 && same; i++) {
    let sum = 0;
    for (let k = 0; k < d; k++) sum += (bez1[i * d + k]! - bez2[i * d + k]!) ** 2;
    same = sum <= accSq;
  }
  if (!same && !(straight(bez1, d, accuracy) && straight(bez2, d, accuracy))) return undefined;
  // The overlap must be longer than accuracy, or it is a point contact (reported as such by the clipping).
  let len = 0;
  for (let k = 0; k < d; k++) len += (bez1[3 * d + k]! - bez1[k]!) ** 2;
  if (len <= accSq) return undefined;
  return { ta0, tb0, ta1, tb1 };
}
