/**
 * The transport walk behind `rotationMinimizingFrames`: a frame carried along increasing u by double reflection
 * (Wang et al. 2008, Algorithm 1) through an internal grid, with adaptive halving where the tangent turns fast.
 * @module
 */
import { evaluate, type Location, locate, type SplineData } from '../core/spline-data.ts';
import { locateInterval } from '../math/search.ts';
import { dot3, leastAlignedNormal, norm3, normalize3 } from '../math/vector.ts';
import { segmentDirection } from './vector.ts';

/** Internal grid of the transport: every knot interval is crossed in at least this many equal steps of u. */
export const RMF_STEPS_PER_SEGMENT = 16;

/**
 * A transport step whose end tangents differ by more than this angle (radians) is halved: the double reflection
 * method's error is O(Δθ⁵) per step (fourth order overall), so 0.05 rad keeps it far below 10⁻¹⁰ per radian of turning.
 */
export const RMF_MAX_TURN = 0.05;

/** Most halvings of one step (a cusp or a corner turns the tangent abruptly; 2⁻²⁴ of a grid step is enough). */
const RMF_MAX_DEPTH = 24;

/**
 * A chord shorter than this fraction of the coordinates' size has a direction dominated by rounding; the step then
 * uses the mean tangent direction (t_i + t_{i+1}), which equals the chord's to second order.
 */
const CHORD_NOISE = 1e-6;

const COS_MAX_TURN = Math.cos(RMF_MAX_TURN);

/** Writes the unit direction of motion at u (right-hand limit; the left at the end of the domain) to out. */
export function directionAt(data: SplineData, u: number, out: Float64Array, where: Location): boolean {
  locate(data, u, where);
  return segmentDirection(data, where.segment, where.t, where.t >= 1, out) !== 0;
}

/**
 * The direction at u, or else the first defined one of the segments in order (from u's segment on a closed path); the
 * x axis if the path is a single point.
 */
export function firstDirection(data: SplineData, u: number, out: Float64Array): void {
  const where: Location = { segment: 0, t: 0 };
  if (directionAt(data, u, out, where)) return;
  const segments = data.closed ? data.count : data.count - 1;
  for (let i = 0; i < segments; i++) {
    const s = data.closed ? (where.segment + i) % segments : i;
    for (const t of [0.5, 0.25, 0.75]) if (segmentDirection(data, s, t, false, out) !== 0) return;
  }
  out.set([1, 0, 0]);
}

/**
 * One double-reflection step (Wang et al. 2008, Algorithm 1) of the frame (x, t, r) to the point x1 with tangent t1,
 * in place: reflect across the plane bisecting x and x1 (normal v1 = x1 − x), then across the plane normal to
 * v2 = t1 − t_L; then r is re-orthogonalized against t1 (Gram–Schmidt; the reflections preserve orthogonality up to
 * rounding, so this only removes drift). Zero v1 or v2 skip their reflection.
 */
export function reflectStep(x: Float64Array, t: Float64Array, r: Float64Array, x1: Float64Array, t1: Float64Array) {
  const w = reflectScratch;
  for (let k = 0; k < 3; k++) w[k] = x1[k]! - x[k]!;
  const chord = norm3(w);
  if (!(chord > CHORD_NOISE * Math.max(norm3(x), norm3(x1)))) for (let k = 0; k < 3; k++) w[k] = t[k]! + t1[k]!;
  if (normalize3(w) > 0) {
    const a = 2 * dot3(w, 0, r, 0);
    const b = 2 * dot3(w, 0, t, 0);
    for (let k = 0; k < 3; k++) {
      r[k] = r[k]! - a * w[k]!;
      t[k] = t[k]! - b * w[k]!;
    }
  }
  for (let k = 0; k < 3; k++) w[k] = t1[k]! - t[k]!;
  if (normalize3(w) > 0) {
    const a = 2 * dot3(w, 0, r, 0);
    for (let k = 0; k < 3; k++) r[k] = r[k]! - a * w[k]!;
  }
  x.set(x1);
  t.set(t1);
  orthonormalize(r, t);
}

const reflectScratch = new Float64Array(3);

/** r ← unit (r − (r·t)t); the least-aligned-axis rule if r is (nearly) parallel to t. */
function orthonormalize(r: Float64Array, t: Float64Array): void {
  const along = dot3(r, 0, t, 0);
  for (let k = 0; k < 3; k++) r[k] = r[k]! - along * t[k]!;
  if (!(normalize3(r) > 0.5)) leastAlignedNormal(r, 0, t, 0);
}

/** The transport walk: a frame carried along increasing u over the internal grid, with adaptive halving. */
export class Transport {
  readonly x = new Float64Array(3);
  readonly t = new Float64Array(3);
  readonly r = new Float64Array(3);
  u = 0;
  readonly #x1 = new Float64Array(3);
  readonly #t1 = new Float64Array(3);
  readonly #where: Location = { segment: 0, t: 0 };
  readonly #data: SplineData;

  constructor(data: SplineData, u: number, normal: Float64Array | undefined) {
    this.#data = data;
    this.u = u;
    evaluate(data, u, 0, this.x);
    firstDirection(data, u, this.t);
    if (normal === undefined) leastAlignedNormal(this.r, 0, this.t, 0);
    else {
      this.r.set(normal);
      const along = dot3(this.r, 0, this.t, 0);
      for (let k = 0; k < 3; k++) this.r[k] = this.r[k]! - along * this.t[k]!;
      if (!(normalize3(this.r) > 1e-6 * norm3(normal))) {
        throw new RangeError('options.normal must not be parallel to the tangent at us[0]');
      }
    }
  }

  /** Carries the frame to parameter b ≥ u through the grid. */
  goTo(b: number): void {
    for (;;) {
      const g = nextGridPoint(this.#data, this.u);
      if (!(g < b && g > this.u)) break;
      this.#advance(this.u, g, 0);
      this.u = g;
    }
    this.#advance(this.u, b, 0);
    this.u = b;
  }

  #advance(from: number, to: number, depth: number): void {
    const data = this.#data;
    evaluate(data, to, 0, this.#x1);
    if (!directionAt(data, to, this.#t1, this.#where)) this.#t1.set(this.t);
    if (depth < RMF_MAX_DEPTH && dot3(this.t, 0, this.#t1, 0) < COS_MAX_TURN) {
      const mid = 0.5 * (from + to);
      if (mid > from && mid < to) {
        this.#advance(from, mid, depth + 1);
        this.#advance(mid, to, depth + 1);
        return;
      }
    }
    reflectStep(this.x, this.t, this.r, this.#x1, this.#t1);
  }
}

/** The next point of the internal grid (RMF_STEPS_PER_SEGMENT equal steps per knot interval) after u. */
function nextGridPoint(data: SplineData, u: number): number {
  const { knots } = data;
  const last = knots.length - 1;
  const u0 = knots[0]!;
  const uN = knots[last]!;
  let shift = 0;
  let w = u;
  if (data.closed) {
    const period = uN - u0;
    shift = Math.floor((u - u0) / period) * period;
    w = u - shift;
    if (w >= uN) {
      shift += period;
      w -= period;
    }
    if (w < u0) w = u0;
  } else if (u < u0) return u0;
  else if (u >= uN) return Number.POSITIVE_INFINITY;
  let lo = locateInterval(knots, w);
  // The first grid point of this or a later interval that, shifted back by whole periods, lies beyond u (rounding of
  // u − shift can leave w just below a knot that u has already reached).
  let j = Math.floor(((w - knots[lo]!) / (knots[lo + 1]! - knots[lo]!)) * RMF_STEPS_PER_SEGMENT) + 1;
  for (let guard = 0; guard < 2 * last + 2; guard++) {
    const a = knots[lo]!;
    const h = knots[lo + 1]! - a;
    for (j = Math.max(j, 1); j <= RMF_STEPS_PER_SEGMENT; j++) {
      const g = j === RMF_STEPS_PER_SEGMENT ? knots[lo + 1]! : a + (j * h) / RMF_STEPS_PER_SEGMENT;
      if (g + shift > u) return g + shift;
    }
    j = 1;
    lo++;
    if (lo === last) {
      if (!data.closed) return Number.POSITIVE_INFINITY;
      lo = 0;
      shift += uN - u0;
    }
  }
  return Number.POSITIVE_INFINITY;
}
