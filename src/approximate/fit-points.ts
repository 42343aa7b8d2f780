/**
 * Fitting a curve to points: the fewest G1 cubics found whose Hausdorff distance to the polyline through the points
 * is ≤ tolerance, both directions, proven by `certify` (docs/approximation.md §3).
 * @module
 */
import { describe, finiteNumber, readPoints } from '../base/validate.ts';
import type { SplineData } from '../core/spline-data.ts';
import type { Target } from './certify.ts';
import { type ChainTarget, fitChain } from './chain-fit.ts';
import { CubicList, cubicsToSplineData } from './cubic-list.ts';
import { checkTolerance } from './offset.ts';

/** The turn (radians) above which a vertex is a corner when `corners` is `true`: 60°. */
export const DEFAULT_CORNER_ANGLE = Math.PI / 3;

/** The most points `fitPoints` accepts, 10⁶. */
export const MAX_FIT_POINTS = 1_000_000;

/** A polyline as a target: τ ∈ [k, k + 1] is edge k at chord fraction τ − k; straight, so |T″| = 0 on each edge. */
class PolylineTarget implements Target, ChainTarget {
  readonly pieces: number;
  readonly samplesPerPiece = 1;
  constructor(
    readonly xy: Float64Array,
    readonly from: number,
    readonly to: number,
  ) {
    this.pieces = to - from;
  }

  point(tau: number, out: Float64Array): void {
    const k = Math.min(this.pieces - 1, Math.max(0, Math.floor(tau)));
    const f = tau - k;
    const o = 2 * (this.from + k);
    const xy = this.xy;
    out[0] = f === 0 ? xy[o]! : f === 1 ? xy[o + 2]! : xy[o]! + f * (xy[o + 2]! - xy[o]!);
    out[1] = f === 0 ? xy[o + 1]! : f === 1 ? xy[o + 3]! : xy[o + 1]! + f * (xy[o + 3]! - xy[o + 1]!);
  }

  foot(qx: number, qy: number, _guess: number, lo: number, hi: number): number {
    const k = Math.min(this.pieces - 1, Math.max(0, Math.floor(lo)));
    const o = 2 * (this.from + k);
    const xy = this.xy;
    const ex = xy[o + 2]! - xy[o]!;
    const ey = xy[o + 3]! - xy[o + 1]!;
    const l2 = ex * ex + ey * ey;
    const f = l2 > 0 ? ((qx - xy[o]!) * ex + (qy - xy[o + 1]!) * ey) / l2 : 0;
    return Math.min(hi, Math.max(lo, k + f));
  }

  bound2(): number {
    return 0;
  }
}

/** Fit options: `tolerance` > 0 in the points' units; `corners`: false (default), true (60°) or a turn in (0, π]. */
export interface FitPointsOptions {
  tolerance: number;
  corners?: boolean | number;
}

/**
 * The fit as spline data (docs/approximation.md §3): consecutive equal points are merged; with corners on, every
 * vertex where the polyline turns by more than the corner angle is a G0 knot and the pieces between are fitted
 * separately; elsewhere the cubics join G1 at polyline vertices. Every knot is an input point (the ends included).
 * @throws TypeError / RangeError for bad points (naming the index), fewer than 2 distinct points, more than
 *   MAX_FIT_POINTS, a bad tolerance or corner angle.
 */
export function fitPointsData(points: unknown, options: FitPointsOptions): SplineData {
  const flat = readPoints(points, 'points', 2, 'fitPoints', 2);
  if (flat.count > MAX_FIT_POINTS) {
    throw new RangeError(`points must hold at most ${MAX_FIT_POINTS} points (MAX_FIT_POINTS), got ${flat.count}`);
  }
  const opts = (options ?? {}) as FitPointsOptions;
  let scale = 0;
  for (let i = 0; i < flat.data.length; i++) scale = Math.max(scale, Math.abs(flat.data[i]!));
  const tol = checkTolerance(opts.tolerance, scale);
  const corners = opts.corners ?? false;
  let angle = Number.POSITIVE_INFINITY;
  if (corners === true) angle = DEFAULT_CORNER_ANGLE;
  else if (typeof corners === 'number') {
    angle = finiteNumber(corners, 'corners');
    if (!(angle > 0 && angle <= Math.PI)) throw new RangeError(`corners must be in (0, π], got ${describe(angle)}`);
  } else if (corners !== false) throw new TypeError(`corners must be a boolean or an angle, got ${describe(corners)}`);
  // Merge consecutive equal points.
  const xy = new Float64Array(flat.data.length);
  let n = 0;
  for (let i = 0; i < flat.count; i++) {
    const x = flat.data[2 * i]!;
    const y = flat.data[2 * i + 1]!;
    if (n > 0 && x === xy[2 * n - 2] && y === xy[2 * n - 1]) continue;
    xy[2 * n] = x;
    xy[2 * n + 1] = y;
    n++;
  }
  if (n < 2) throw new RangeError(`points must hold at least 2 distinct points for fitPoints, got ${n}`);
  const cuts = [0];
  const cosLimit = Math.cos(angle);
  for (let i = 1; i + 1 < n && angle < Number.POSITIVE_INFINITY; i++) {
    const ax = xy[2 * i]! - xy[2 * i - 2]!;
    const ay = xy[2 * i + 1]! - xy[2 * i - 1]!;
    const bx = xy[2 * i + 2]! - xy[2 * i]!;
    const by = xy[2 * i + 3]! - xy[2 * i + 1]!;
    // Turn > angle ⇔ cos(turn) < cos(angle).
    if (ax * bx + ay * by < cosLimit * Math.hypot(ax, ay) * Math.hypot(bx, by)) cuts.push(i);
  }
  cuts.push(n - 1);
  const list = new CubicList();
  for (let r = 0; r + 1 < cuts.length; r++)
    fitChain(new PolylineTarget(xy, cuts[r]!, cuts[r + 1]!), tol, null, null, list);
  return cubicsToSplineData(list, [[0, list.count]], false);
}
