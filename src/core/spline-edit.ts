/**
 * Exact structural edits of a spline: knot insertion, subsplines, split and reversal. Each returns new
 * {@link SplineData}; the curve is unchanged up to rounding because every piece is the same cubic in u, with tangents
 * dP/du carried over (a segment restricted to a sub-interval of u is still a cubic Hermite segment in u).
 * @module
 */
import { createSplineData, evaluateSegment, locate, type SplineData } from './spline-data.ts';

/** The segment whose closed interval holds u, preferring the one that ends at u (for left-hand limits). */
function segmentEndingAt(data: SplineData, u: number): { segment: number; t: number } {
  const where = locate(data, u);
  if (where.t === 0 && where.segment > 0) return { segment: where.segment - 1, t: 1 };
  return where;
}

/**
 * The open piece of the spline over [a, b] (u_0 ≤ a < b ≤ u_N): knots a, the original knots strictly inside, b;
 * end points and tangents evaluated on the segments that hold them (the right-hand limit at a, the left-hand limit
 * at b); interior knots keep their points and both tangents.
 */
export function extractPiece(data: SplineData, a: number, b: number): SplineData {
  const { dimension: d, knots, points, inTangents, outTangents } = data;
  const first = locate(data, a);
  const last = segmentEndingAt(data, b);
  // Original knots strictly inside (a, b): indices first.segment + 1 … last.segment.
  const inner: number[] = [];
  for (let k = first.segment + 1; k <= last.segment; k++) if (knots[k]! > a && knots[k]! < b) inner.push(k);
  const n = inner.length + 2;
  const newKnots = new Float64Array(n);
  const newPoints = new Float64Array(n * d);
  const newIn = new Float64Array(n * d);
  const newOut = new Float64Array(n * d);
  newKnots[0] = a;
  newKnots[n - 1] = b;
  const scratch = new Float64Array(d);
  evaluateSegment(data, first.segment, first.t, 0, newPoints, 0);
  evaluateSegment(data, first.segment, first.t, 1, scratch);
  newIn.set(scratch, 0);
  newOut.set(scratch, 0);
  inner.forEach((k, j) => {
    const p = k; // k ≤ n − 1, so it names a stored point also on a closed spline
    newKnots[j + 1] = knots[k]!;
    newPoints.set(points.subarray(p * d, p * d + d), (j + 1) * d);
    newIn.set(inTangents.subarray(p * d, p * d + d), (j + 1) * d);
    newOut.set(outTangents.subarray(p * d, p * d + d), (j + 1) * d);
  });
  evaluateSegment(data, last.segment, last.t, 0, newPoints, (n - 1) * d);
  evaluateSegment(data, last.segment, last.t, 1, scratch);
  newIn.set(scratch, (n - 1) * d);
  newOut.set(scratch, (n - 1) * d);
  return createSplineData(d, false, newKnots, newPoints, newIn, newOut);
}

/**
 * Inserts a knot at u (u_0 < u < u_N, not already a knot): the new point is P(u) and both its tangents are
 * P′(u), which is continuous inside a segment, so the new join is C∞ and the shape is exactly the same.
 * This is the Hermite analogue of Böhm's knot insertion. Returns the data unchanged if u is already a knot.
 */
export function insertKnotData(data: SplineData, u: number): SplineData {
  const { dimension: d, knots, points, inTangents, outTangents, closed } = data;
  const where = locate(data, u);
  if (where.t === 0) return data;
  const s = where.segment;
  const p = new Float64Array(d);
  const v = new Float64Array(d);
  evaluateSegment(data, s, where.t, 0, p);
  evaluateSegment(data, s, where.t, 1, v);
  const insert = (source: Float64Array, value: Float64Array, width: number) => {
    const out = new Float64Array(source.length + width);
    out.set(source.subarray(0, (s + 1) * width));
    out.set(value, (s + 1) * width);
    out.set(source.subarray((s + 1) * width), (s + 2) * width);
    return out;
  };
  const newKnots = new Float64Array(knots.length + 1);
  newKnots.set(knots.subarray(0, s + 1));
  newKnots[s + 1] = u;
  newKnots.set(knots.subarray(s + 1), s + 2);
  // On a closed spline, inserting into the last segment appends the new point after point n−1; its end stays point 0.
  return createSplineData(
    d,
    closed,
    newKnots,
    insert(points, p, d),
    insert(inTangents, v, d),
    insert(outTangents, v, d),
  );
}

/**
 * The reversed spline: the same curve traced backwards over the same domain, reverse.point(u_0 + u_N − u) = point(u).
 * Point j is old point n−1−j (open) or (n−j) mod n (closed, so the start stays at point 0); knots are reflected,
 * u′_j = u_0 + u_N − u_{N−j}; tangents swap sides and change sign: in′ = −out, out′ = −in.
 */
export function reverseData(data: SplineData): SplineData {
  const { dimension: d, knots, points, inTangents, outTangents, count, closed } = data;
  const last = knots.length - 1;
  const u0 = knots[0]!;
  const uN = knots[last]!;
  const newKnots = new Float64Array(knots.length);
  for (let j = 0; j <= last; j++) newKnots[j] = j === 0 ? u0 : j === last ? uN : u0 + uN - knots[last - j]!;
  const newPoints = new Float64Array(points.length);
  const newIn = new Float64Array(points.length);
  const newOut = new Float64Array(points.length);
  for (let j = 0; j < count; j++) {
    const old = closed ? (count - j) % count : count - 1 - j;
    for (let k = 0; k < d; k++) {
      newPoints[j * d + k] = points[old * d + k]!;
      newIn[j * d + k] = -outTangents[old * d + k]!;
      newOut[j * d + k] = -inTangents[old * d + k]!;
    }
  }
  return createSplineData(d, closed, newKnots, newPoints, newIn, newOut);
}
