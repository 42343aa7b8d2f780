/**
 * Structural edits that change a spline's topology: splitting at a knot, joining two splines end to start (or one
 * spline's end to its own start, closing it), and making a segment straight. Each returns new {@link SplineData};
 * the untouched segments keep their exact cubics (points, tangents dP/du and knot spacing are copied, knots only
 * shifted, which does not change a segment: it depends on u only through t = (u − u_i)/h_i).
 * @module
 */
import { describe, oneOf } from '../base/validate.ts';
import { CONTINUITIES, type Continuity, enforceJoin } from './continuity.ts';
import { createSplineData, type SplineData, segmentCountOf } from './spline-data.ts';
import { extractPiece, insertKnotData } from './spline-edit.ts';

/** How {@link joinData} bridges an end point and a start point that differ. */
export type JoinConnection = 'line' | 'merge';

/** The connections of {@link joinData}. */
export const JOIN_CONNECTIONS: readonly JoinConnection[] = ['line', 'merge'];

/** Options of {@link joinData}. */
export interface JoinOptions {
  /**
   * The continuity the join knot(s) are raised to, as `enforceJoin` (`HermiteSpline.withContinuity`) does it:
   * `'G0'` (default: tangents kept, a corner stays a corner), `'G1'`, `'C1'` or `'C2'`.
   */
  readonly continuity?: Continuity;
  /**
   * When the end and the start differ: `'line'` (default) adds a straight segment between them (tangents along the
   * chord); `'merge'` moves both onto their midpoint and makes them one knot. Equal points are always merged.
   */
  readonly connection?: JoinConnection;
}

function checkKnotIndex(data: SplineData, i: unknown, name: string): number {
  const n = data.count;
  if (typeof i !== 'number' || !Number.isInteger(i) || i < 0 || i >= n) {
    throw new RangeError(`${name} must be an integer point index in [0, ${n - 1}], got ${describe(i)}`);
  }
  return i;
}

/**
 * Splits at knot i, exactly (the pieces are copies of the original segments): an open spline at an interior knot
 * (0 < i < n − 1) gives the two open pieces [u_0, u_i] and [u_i, u_N]; a closed spline gives one open spline that
 * starts and ends at point i and runs once around (its knots u_i … u_N, then u_N + (u_j − u_0) for the segments after
 * the seam, so every segment keeps its spacing).
 * @throws RangeError naming `i` when it is not a point index, or an end knot of an open spline (nothing to split).
 * @example
 * ```ts
 * splitAtKnotData(openData, 2); // [left, right]
 * ```
 */
export function splitAtKnotData(data: SplineData, i: number): SplineData[] {
  const index = checkKnotIndex(data, i, 'i');
  const { knots } = data;
  if (!data.closed) {
    if (index === 0 || index === data.count - 1) {
      throw new RangeError(
        `i must be an interior knot in [1, ${data.count - 2}] to split an open spline, got ${index} (an end)`,
      );
    }
    return [extractPiece(data, knots[0]!, knots[index]!), extractPiece(data, knots[index]!, knots[knots.length - 1]!)];
  }
  const { dimension: d, count: n, points, inTangents, outTangents } = data;
  const period = knots[n]! - knots[0]!;
  const m = n + 1;
  const newKnots = new Float64Array(m);
  const newPoints = new Float64Array(m * d);
  const newIn = new Float64Array(m * d);
  const newOut = new Float64Array(m * d);
  for (let j = 0; j < m; j++) {
    const k = (index + j) % n;
    newKnots[j] = index + j <= n ? knots[index + j]! : knots[index + j - n]! + period;
    newPoints.set(points.subarray(k * d, k * d + d), j * d);
    newIn.set(inTangents.subarray(k * d, k * d + d), j * d);
    newOut.set(outTangents.subarray(k * d, k * d + d), j * d);
  }
  return [createSplineData(d, false, newKnots, newPoints, newIn, newOut)];
}

/**
 * Segment `segment` made straight: R0 = R1 = P1 − P0 in its local form (tangents dP/du = (P1 − P0)/h_i at both
 * ends), the Hermite form of the line from P0 to P1 at uniform speed; its end points stay, so the neighbouring
 * segments are unchanged, and the joins at its ends usually become corners (G0).
 * @throws RangeError naming `segment` when it is not a segment index.
 * @example
 * ```ts
 * toLineData(data, 0); // segment 0 is now the chord from p_0 to p_1
 * ```
 */
export function toLineData(data: SplineData, segment: number): SplineData {
  const segments = segmentCountOf(data);
  if (typeof segment !== 'number' || !Number.isInteger(segment) || segment < 0 || segment >= segments) {
    throw new RangeError(`segment must be an integer segment index in [0, ${segments - 1}], got ${describe(segment)}`);
  }
  const { dimension: d, knots, points, count } = data;
  const next = segment + 1 < count ? segment + 1 : 0;
  const h = knots[segment + 1]! - knots[segment]!;
  const inTangents = data.inTangents.slice();
  const outTangents = data.outTangents.slice();
  for (let k = 0; k < d; k++) {
    const v = (points[next * d + k]! - points[segment * d + k]!) / h;
    outTangents[segment * d + k] = v;
    inTangents[next * d + k] = v;
  }
  return createSplineData(d, data.closed, knots, points, inTangents, outTangents);
}

function readJoinOptions(options: unknown): { continuity: Continuity; connection: JoinConnection } {
  if (options === undefined) return { continuity: 'G0', connection: 'line' };
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  for (const key of Object.keys(options)) {
    if (key !== 'continuity' && key !== 'connection') {
      throw new RangeError(`options.${key} is not a known option; expected one of continuity, connection`);
    }
  }
  const o = options as JoinOptions;
  return {
    continuity: o.continuity === undefined ? 'G0' : oneOf(o.continuity, 'options.continuity', CONTINUITIES),
    connection: o.connection === undefined ? 'line' : oneOf(o.connection, 'options.connection', JOIN_CONNECTIONS),
  };
}

/** The mean knot spacing of a spline: the spacing given to a connecting line. */
function meanSpacing(data: SplineData): number {
  const k = data.knots;
  return (k[k.length - 1]! - k[0]!) / (k.length - 1);
}

/**
 * Joins the end of open spline `a` to the start of open spline `b` into one open spline; with `b === a`, joins a's
 * end to its own start, closing it. Same dimension required.
 * - Knots: a's as they are, then b's shifted to continue after a's last (the spacing of every segment kept, so every
 *   copied segment is the same cubic).
 * - Equal end and start points are merged into one knot with a's in-tangent and b's out-tangent. Different ones are
 *   bridged by a straight segment (`connection: 'line'`, tangents along the chord, knot spacing the mean of a's) or
 *   moved onto their midpoint and merged (`'merge'`: the two segments at the join change, each by the move of that
 *   one end point).
 * - Then the join knot(s) are raised to `continuity` (default `'G0'`, tangents as they are) by `enforceJoin`.
 * @throws RangeError when a or b is closed, the dimensions differ, or an option is unknown (naming it).
 * @example
 * ```ts
 * joinData(left, right); // one spline: left, then right
 * joinData(open, open, { continuity: 'G1' }); // closed, smooth at the seam
 * ```
 */
export function joinData(a: SplineData, b: SplineData, options?: JoinOptions): SplineData {
  const { continuity, connection } = readJoinOptions(options);
  if (a.closed) throw new RangeError('join needs open splines: a is closed');
  if (b.closed) throw new RangeError('join needs open splines: b is closed');
  if (a.dimension !== b.dimension) {
    throw new RangeError(`join needs splines of one dimension, got ${a.dimension} and ${b.dimension}`);
  }
  const self = a === b;
  const d = a.dimension;
  let same = true;
  for (let k = 0; k < d; k++) if (a.points[(a.count - 1) * d + k] !== b.points[k]) same = false;
  const bridge = !same && connection === 'line';
  if (self && !bridge && a.count === 2) {
    // One segment, closed onto itself by merging its ends: a closed spline needs two points, so the segment gets a
    // knot at its middle first (exact: `insertKnotData`).
    const m = insertKnotData(a, (a.knots[0]! + a.knots[1]!) / 2);
    return joinData(m, m, options);
  }
  const na = a.count;
  const aEnd = a.knots[na - 1]!;
  const gap = bridge ? meanSpacing(a) : 0;
  const points: number[] = [];
  const tin: number[] = [];
  const tout: number[] = [];
  const knots: number[] = [];
  const push = (src: SplineData, j: number, u: number) => {
    for (let k = 0; k < d; k++) {
      points.push(src.points[j * d + k]!);
      tin.push(src.inTangents[j * d + k]!);
      tout.push(src.outTangents[j * d + k]!);
    }
    knots.push(u);
  };
  // All of a (without its end when it is merged into b's start, or into its own start).
  const keepEnd = bridge || !self;
  for (let j = 0; j < (keepEnd ? na : na - 1); j++) push(a, j, a.knots[j]!);
  let merged = -1; // the knot that receives a's end and b's start when they are merged
  const joins: number[] = [];
  if (self) {
    if (bridge) joins.push(na - 1, 0);
    else merged = 0;
    knots.push(aEnd + gap); // a closed spline has one knot more than points
  } else {
    const shift = aEnd + gap - b.knots[0]!;
    for (let j = bridge ? 0 : 1; j < b.count; j++) push(b, j, b.knots[j]! + shift);
    if (bridge) joins.push(na - 1, na);
    else merged = na - 1;
  }
  const P = Float64Array.from(points);
  const IN = Float64Array.from(tin);
  const OUT = Float64Array.from(tout);
  if (merged >= 0) {
    joins.push(merged);
    const endA = (na - 1) * d;
    for (let k = 0; k < d; k++) {
      IN[merged * d + k] = a.inTangents[endA + k]!;
      OUT[merged * d + k] = b.outTangents[k]!;
      P[merged * d + k] = same ? b.points[k]! : (a.points[endA + k]! + b.points[k]!) / 2;
    }
  }
  let data = createSplineData(d, self, Float64Array.from(knots), P, IN, OUT);
  // The bridge is segment na − 1 in both cases: the chord, at uniform speed.
  if (bridge) data = toLineData(data, na - 1);
  for (const j of continuity === 'G0' ? [] : joins) {
    const t = enforceJoin(data, j, continuity);
    data = createSplineData(d, self, data.knots, data.points, t.inTangents, t.outTangents);
  }
  return data;
}
