/**
 * The data side of `splitAtIntersections`: the pieces of spline data between given cut parameters, the first step of
 * boolean operations (docs/formulas.md F22). The facade (spline.ts) wraps the pieces.
 * @module
 */

import { createSplineData, type SplineData } from '../core/spline-data.ts';
import { extractPiece } from '../core/spline-edit.ts';
import type { Intersection } from './intersect-results.ts';
import { intersectData } from './intersections.ts';
import { intersectionAccuracy, intersectionArgument } from './spline-intersections.ts';

/** The result of `splitAtIntersections` (T the spline type: `HermiteSpline` for the public function). */
export interface SplitPieces<T> {
  /** The pieces of a, in order along a (open splines on a's own parameters; see `splitAtIntersections`). */
  a: T[];
  /** The pieces of b, in order along b (empty when b was omitted). */
  b: T[];
  /** The intersections that the cuts were made at, as `intersections(a, b, options)` returns them. */
  intersections: Intersection[];
}

/** Joins two open pieces end to start (the end of `first` is the start of `second`, shifted by `shift` in u). */
function join(first: SplineData, second: SplineData, shift: number): SplineData {
  const d = first.dimension;
  const n1 = first.count;
  const n2 = second.count;
  const n = n1 + n2 - 1;
  const knots = new Float64Array(n);
  const points = new Float64Array(n * d);
  const inT = new Float64Array(n * d);
  const outT = new Float64Array(n * d);
  knots.set(first.knots, 0);
  points.set(first.points, 0);
  inT.set(first.inTangents, 0);
  outT.set(first.outTangents, 0);
  for (let i = 1; i < n2; i++) knots[n1 - 1 + i] = second.knots[i]! + shift;
  points.set(second.points.subarray(d), n1 * d);
  inT.set(second.inTangents.subarray(d), n1 * d);
  outT.set(second.outTangents, (n1 - 1) * d);
  return createSplineData(d, false, knots, points, inT, outT);
}

/** The pieces of spline data cut at the parameters `cuts` (any order, repeats allowed); `data` itself if none. */
export function cutData(data: SplineData, cuts: readonly number[]): SplineData[] {
  const u0 = data.knots[0]!;
  const uN = data.knots[data.knots.length - 1]!;
  const inner = [...new Set(cuts.filter((u) => u > u0 && u < uN))].sort((x, y) => x - y);
  if (data.closed && cuts.some((u) => u === u0 || u === uN)) inner.unshift(u0);
  const bounds = data.closed ? inner : [u0, ...inner, uN];
  if (bounds.length < 2 && !(data.closed && bounds.length === 1)) return [data];
  const pieces: SplineData[] = [];
  for (let i = 0; i + 1 < bounds.length; i++) pieces.push(extractPiece(data, bounds[i]!, bounds[i + 1]!));
  if (data.closed) {
    // The piece across the seam: from the last cut to u_N, then from u_0 to the first cut.
    const last = bounds[bounds.length - 1]!;
    const first = bounds[0]!;
    if (first === u0) pieces.push(extractPiece(data, last, uN));
    else pieces.push(join(extractPiece(data, last, uN), extractPiece(data, u0, first), uN - u0));
  }
  return pieces;
}

/**
 * The data of `splitAtIntersections` (spline.ts): a and b (HermiteSplines, checked as by `intersections`) cut at
 * every intersection of the two, overlap ends included; with b undefined, a cut at both parameters of each
 * self-intersection.
 *
 * What boolean operations still need after this: the classification of each piece as inside or outside the other
 * shape (a winding number at its midpoint, `HermitePath.contains`), the rule per operation (union keeps pieces
 * outside the other, intersection those inside, difference mixes), the handling of overlap pieces (keep one copy when
 * the orientations agree, both or none when they oppose), and the linking of kept pieces end to start into closed
 * contours (a graph walk over the cut points), with the fill rule of the result.
 * @throws as `intersections`.
 */
export function splitAtIntersectionsData(a: unknown, b: unknown, options: unknown): SplitPieces<SplineData> {
  const da = intersectionArgument(a, 'a');
  const db = b === undefined ? undefined : intersectionArgument(b, 'b');
  if (db && db.dimension !== da.dimension) {
    throw new RangeError(`b must have the dimension of a (${da.dimension}), got dimension ${db.dimension}`);
  }
  const found = intersectData(da, db, intersectionAccuracy(options, db ? [da, db] : [da]));
  if (db === undefined)
    return {
      a: cutData(
        da,
        found.flatMap((r) => [r.ua, r.ub]),
      ),
      b: [],
      intersections: found,
    };
  return {
    a: cutData(
      da,
      found.map((r) => r.ua),
    ),
    b: cutData(
      db,
      found.map((r) => r.ub),
    ),
    intersections: found,
  };
}
