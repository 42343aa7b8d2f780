/**
 * Rotation-minimizing frames along a 3-D spline by the double reflection method, with the closing twist of a closed
 * path spread evenly and an optional roll track.
 *
 * A rotation-minimizing frame (RMF, Bishop's "parallel transport" frame) {T, N, B} has T the unit tangent and a
 * normal N that does not rotate about T: dN/ds = −(T′·N)·T (N changes only along T), i.e. the frame's angular
 * velocity ω satisfies ω·T = 0. The Frenet frame instead turns about T at the torsion τ per unit length and is
 * undefined where the curvature vanishes. Frames here are right-handed: B = T × N.
 * @see W. Wang, B. Jüttler, D. Zheng, Y. Liu, "Computation of rotation minimizing frames", ACM TOG 27(1), 2008,
 *   doi 10.1145/1330511.1330513 (Algorithm 1, double reflection); R. L. Bishop, "There is more than one way to frame
 *   a curve", Amer. Math. Monthly 82(3), 1975.
 * @module
 */

import { arrayLike, describe, finiteNumber, knownKeys, oneOf, readVector } from '../base/validate.ts';
import type { SplineData } from '../core/spline-data.ts';
import { type SplineHandle, splineDataOf } from '../core/spline-handle.ts';
import { cross3, dot3, norm3, normalize3 } from '../math/vector.ts';
import { lengthAt, splineLength } from '../measure/arc-length.ts';
import type { TangentMethod } from '../tangents/index.ts';
import { type PathTrack, readTrack, readTrackMethod } from './track.ts';
import { Transport } from './transport.ts';

/** Frames at a list of path parameters: each array holds 3 coordinates per parameter, flat (x0, y0, z0, x1, …). */
export interface Frames {
  /** Unit tangents T (the direction of motion). */
  readonly tangents: Float64Array;
  /** Unit normals N, orthogonal to T. */
  readonly normals: Float64Array;
  /** Unit binormals B = T × N. */
  readonly binormals: Float64Array;
}

/**
 * How a closed path's closing twist is spread: linearly in arc length (`'length'`, the default: a constant twist
 * rate per unit length), linearly in the parameter u (`'parameter'`), or not at all (`'none'`: the raw transported
 * frame, which in general does not close).
 */
export type FrameClosure = 'length' | 'parameter' | 'none';

/** Options of {@link rotationMinimizingFrames}. */
export interface RotationMinimizingFrameOptions {
  /**
   * The normal at `us[0]`, made orthogonal to the tangent there (Gram–Schmidt). Default: the coordinate axis least
   * aligned with the first tangent, orthogonalized (for a tangent along z that is the x axis).
   */
  readonly normal?: ArrayLike<number>;
  /** Roll about T, radians, added after the twist correction: positive turns N towards B. Default 0. */
  readonly roll?: PathTrack;
  /** Tangent rule of a per-knot roll track; default `'catmull-rom'`. */
  readonly rollMethod?: TangentMethod;
  /** Closed paths: how the closing twist is spread; default `'length'`. Ignored on open paths. */
  readonly closure?: FrameClosure;
}

const OPTIONS = ['normal', 'roll', 'rollMethod', 'closure'];
const CLOSURES: readonly FrameClosure[] = ['length', 'parameter', 'none'];

/** Checks that `value` is a 3-D `HermiteSpline` (or of `dimension`) and returns its data. */
export function readSpline(value: unknown, name: string, dimension: number): SplineData {
  const data = splineDataOf(value);
  if (data === undefined) throw new TypeError(`${name} must be a HermiteSpline, got ${describe(value)}`);
  if (data.dimension !== dimension) {
    throw new RangeError(`${name} must be a ${dimension}-D spline, got dimension ${data.dimension}`);
  }
  return data;
}

/** Reads finite parameters (at least one), non-decreasing when `sorted`. @throws naming `name[j]`. */
export function readParameters(value: unknown, name: string, sorted: boolean): Float64Array {
  const list = arrayLike(value, name);
  if (list.length < 1) throw new RangeError(`${name} must hold at least 1 parameter, got 0`);
  const us = new Float64Array(list.length);
  for (let j = 0; j < list.length; j++) {
    us[j] = finiteNumber(list[j], `${name}[${j}]`);
    if (sorted && j > 0 && us[j]! < us[j - 1]!) {
      throw new RangeError(
        `${name}[${j}] = ${us[j]} is less than ${name}[${j - 1}] = ${us[j - 1]}: us must be non-decreasing`,
      );
    }
  }
  return us;
}

/** Rotates the frame (t, n) about t by `angle` in place: n ← n·cos a + (t × n)·sin a. */
function rotateAbout(t: Float64Array, n: Float64Array, o: number, angle: number): void {
  if (angle === 0) return;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const b = cross3(new Float64Array(3), 0, t, o, n, o);
  for (let k = 0; k < 3; k++) n[o + k] = c * n[o + k]! + s * b[k]!;
  normalize3(n, o);
}

/** The frames' binormals B = T × N, from the tangents and normals. */
export function completeFrames(tangents: Float64Array, normals: Float64Array): Frames {
  const binormals = new Float64Array(tangents.length);
  for (let o = 0; o < tangents.length; o += 3) {
    normalize3(normals, o);
    cross3(binormals, o, tangents, o, normals, o);
  }
  return { tangents, normals, binormals };
}

/** Signed angle about the unit axis `t` that turns unit `from` onto unit `to` (both ⊥ t), in (−π, π]. */
export function angleAbout(t: ArrayLike<number>, from: ArrayLike<number>, to: ArrayLike<number>): number {
  const c = cross3(new Float64Array(3), 0, from, 0, to, 0);
  return Math.atan2(dot3(c, 0, t, 0), dot3(from, 0, to, 0));
}

/**
 * RMFs at non-decreasing `us` (validated), before roll: the transport walk plus the closing-twist correction.
 * @internal used by `sweep`.
 */
export function transportFrames(
  data: SplineData,
  us: Float64Array,
  normal: Float64Array | undefined,
  closure: FrameClosure,
): Frames {
  const m = us.length;
  const tangents = new Float64Array(3 * m);
  const normals = new Float64Array(3 * m);
  const walk = new Transport(data, us[0]!, normal);
  const { knots } = data;
  const u0 = knots[0]!;
  const period = knots[knots.length - 1]! - u0;
  const close = data.closed && closure !== 'none';
  const target = us[0]! + period;
  let pending = close;
  let phi = 0;
  const finish = () => {
    // φ: the angle about the start tangent that turns the transported end normal back onto the start normal.
    const t0 = tangents.subarray(0, 3);
    const n0 = normals.subarray(0, 3);
    const end = walk.r.slice();
    const axis = cross3(new Float64Array(3), 0, walk.t, 0, t0, 0);
    const sin = normalize3(axis);
    const cos = dot3(walk.t, 0, t0, 0);
    if (sin > 0 || cos < 0) {
      // The seam is a corner: turn the end frame onto the start tangent first (minimal rotation; about r by π if the
      // tangents are opposite).
      if (!(sin > 0)) axis.set(end);
      const angle = Math.atan2(sin, cos);
      const b = cross3(new Float64Array(3), 0, axis, 0, end, 0);
      const along = dot3(axis, 0, end, 0) * (1 - Math.cos(angle));
      for (let k = 0; k < 3; k++) end[k] = end[k]! * Math.cos(angle) + b[k]! * Math.sin(angle) + axis[k]! * along;
      normalize3(end);
    }
    phi = angleAbout(t0, end, n0);
    pending = false;
  };
  for (let j = 0; j < m; j++) {
    if (pending && j > 0 && target <= us[j]!) {
      walk.goTo(target);
      finish();
    }
    walk.goTo(us[j]!);
    tangents.set(walk.t, 3 * j);
    normals.set(walk.r, 3 * j);
  }
  if (pending) {
    walk.goTo(target);
    finish();
  }
  if (close && phi !== 0) {
    const fraction = twistFraction(data, closure, us[0]!);
    for (let j = 0; j < m; j++) rotateAbout(tangents, normals, 3 * j, phi * fraction(us[j]!));
  }
  return completeFrames(tangents, normals);
}

/** The share of the closing twist at u: (s(u) − s(u_start))/L in arc length (unwrapped over turns), or in u. */
function twistFraction(data: SplineData, closure: FrameClosure, start: number): (u: number) => number {
  const { knots } = data;
  const u0 = knots[0]!;
  const uN = knots[knots.length - 1]!;
  const period = uN - u0;
  const coarse = splineLength(data);
  if (closure === 'parameter' || !(coarse > 0)) return (u) => (u - start) / period;
  // Relative accuracy 10⁻¹²: the fraction then errs by ≤ 10⁻¹², the twist by ≤ 2π·10⁻¹² rad.
  const accuracy = 1e-12 * coarse;
  const total = splineLength(data, accuracy);
  const unwrapped = (u: number) => {
    const turns = Math.floor((u - u0) / period);
    const w = Math.min(uN, Math.max(u0, u - turns * period));
    return turns * total + lengthAt(data, w, accuracy);
  };
  const s0 = unwrapped(start);
  return (u) => (unwrapped(u) - s0) / total;
}

/** Adds `roll(u_j)` radians about T_j to every frame, in place (N ← N cos a + B sin a, then B = T × N). */
export function rollFrames(frames: Frames, us: ArrayLike<number>, roll: (u: number) => number): void {
  const { tangents, normals, binormals } = frames;
  for (let j = 0; j < us.length; j++) {
    const a = roll(us[j]!);
    if (a === 0) continue;
    rotateAbout(tangents, normals, 3 * j, a);
    cross3(binormals, 3 * j, tangents, 3 * j, normals, 3 * j);
  }
}

/** Reads the `normal`, `roll`, `rollMethod` and `closure` options shared by frames and sweeps. */
export function readFrameOptions(options: RotationMinimizingFrameOptions, data: SplineData, prefix = 'options') {
  const normal = options.normal === undefined ? undefined : readVector(options.normal, `${prefix}.normal`, 3);
  if (normal !== undefined && !(norm3(normal) > 0)) throw new RangeError(`${prefix}.normal must not be zero`);
  const method = readTrackMethod(options.rollMethod, `${prefix}.rollMethod`);
  const roll =
    options.roll === undefined
      ? undefined
      : readTrack(options.roll, data, { name: `${prefix}.roll`, winding: true, min: -Infinity }, method);
  const closure = options.closure === undefined ? 'length' : oneOf(options.closure, `${prefix}.closure`, CLOSURES);
  return { normal, roll, closure };
}

/**
 * Rotation-minimizing frames {T, N, B} of a 3-D path at the parameters `us`, by double reflection.
 *
 * Method (Wang et al. 2008, Algorithm 1): from frame (x_i, t_i, r_i) to the next sample x_{i+1}, t_{i+1}:
 * v1 = x_{i+1} − x_i, r_L = r_i − 2(v1·r_i)/(v1·v1)·v1, t_L likewise; v2 = t_{i+1} − t_L,
 * r_{i+1} = r_L − 2(v2·r_L)/(v2·v2)·v2. The frame is carried along increasing u through `us` and an internal grid of
 * `RMF_STEPS_PER_SEGMENT` (16) steps per knot interval, halving any step whose tangent turns more than
 * `RMF_MAX_TURN` (0.05) rad, so the frames do not depend on how sparse `us` is.
 * - Initial normal: `options.normal` orthogonalized against T(us[0]), or the coordinate axis least aligned with
 *   T(us[0]), orthogonalized.
 * - Closed path: the frame is also carried once around, to us[0] + period; the angle φ about T that turns that end
 *   frame back onto the start frame (the RMF's holonomy) is spread linearly in arc length (default; `closure:
 *   'parameter'` spreads it in u, `'none'` leaves it), so the frame at us[0] + period equals the frame at us[0].
 *   A seam that is a corner (T differs) is first bridged by the minimal rotation between the two tangents.
 * - `roll` (radians) is added last: N ← N·cos a + B·sin a.
 * - Tangent: P′/|P′|, at an interior knot from the segment starting there, at u_N from the last one. Where the speed
 *   is zero (a cusp, a zero tangent at a knot) the direction of the first non-zero derivative P″ or P‴, with the sign
 *   of the one-sided limit of the motion. Across a cusp or a corner (a tangent that jumps) the frame turns by the
 *   minimal rotation from the arriving to the leaving tangent, as around a vanishingly small fillet (the chord of the
 *   step lies in their plane); where the path turns exactly back on itself that rotation is not unique and N is kept
 *   (B reverses). On a constant (zero-length) segment the previous tangent is carried; a path that is a single point uses the x axis.
 * Accuracy: |T|, |N|, |B| = 1 and T·N = 0 to a few ε; the rotation about T (ω·T) vanishes to the method's fourth-order
 * error, measured ≤ 10⁻¹⁰ rad per radian of turning on smooth paths. Cost: O(us.length + 16·segments) per turn.
 * @param path a 3-D `HermiteSpline`, open or closed.
 * @param us non-decreasing finite parameters (at least one); open paths extrapolate outside the domain and closed
 *   paths wrap (their frames continue consistently from turn to turn).
 * @returns flat `Float64Array`s of 3·us.length numbers. Never NaN.
 * @throws TypeError / RangeError for a path that is not a 3-D spline, bad `us`, a zero normal or one parallel to the
 *   first tangent, an unknown option or a bad roll track.
 * @example
 * ```ts
 * const path = HermiteSpline.interpolate([[0, 0, 0], [1, 0, 1], [2, 1, 1], [3, 1, 0]]);
 * const { tangents, normals, binormals } = rotationMinimizingFrames(path, [0, 0.5, 1, 2, 3]);
 * ```
 */
export function rotationMinimizingFrames(
  path: SplineHandle,
  us: ArrayLike<number>,
  options: RotationMinimizingFrameOptions = {},
): Frames {
  const data = readSpline(path, 'path', 3);
  const list = readParameters(us, 'us', true);
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'options', OPTIONS);
  const { normal, roll, closure } = readFrameOptions(options, data);
  const frames = transportFrames(data, list, normal, closure);
  if (roll !== undefined) rollFrames(frames, list, roll);
  return frames;
}
