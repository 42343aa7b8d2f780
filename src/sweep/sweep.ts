/**
 * `sweep`: a 2-D profile carried along a 3-D path in moving frames, as an indexed triangle mesh.
 * @module
 */

import { nextIndex } from '../base/cyclic.ts';
import { describe, finiteNumber, knownKeys, oneOf } from '../base/validate.ts';
import { evaluate, type SplineData, segmentCountOf } from '../core/spline-data.ts';
import type { SplineHandle } from '../core/spline-handle.ts';
import { lengthAt, sampleByLength, splineLength } from '../measure/arc-length.ts';
import type { TangentMethod } from '../tangents/index.ts';
import { type FrameClosure, type Frames, readFrameOptions, readSpline, rollFrames, transportFrames } from './frames.ts';
import { frenetFramesOf } from './frenet.ts';
import { ringMesh } from './grid-mesh.ts';
import { type Mesh, readCount, readWeld } from './mesh.ts';
import { MAX_SWEEP_SAMPLES, orientProfile, sampleProfile, tolerancePieces } from './profile.ts';
import { type PathTrack, readTrack, readTrackMethod } from './track.ts';

/** Default number of rings per path segment when neither `samples` nor `tolerance` is given. */
export const DEFAULT_RINGS_PER_SEGMENT = 16;

/** Options of {@link sweep}. */
export interface SweepOptions {
  /** Rings along the path, evenly spaced in arc length: ≥ 2 (open; both ends included) or ≥ 3 (closed, distinct). */
  readonly samples?: number;
  /** Instead of counts: the largest distance (length units, > 0) between the mesh and the swept surface, estimated. */
  readonly tolerance?: number;
  /** Stations along the profile (closed: distinct; open: both ends included); every profile knot is one. */
  readonly profileSamples?: number;
  /** Scale of the profile along the path (≥ 0); default 1. */
  readonly scale?: PathTrack;
  /** Tangent rule of a per-knot scale track; default `'catmull-rom'`. */
  readonly scaleMethod?: TangentMethod;
  /** Roll of the frames about the tangent, radians (positive turns N towards B); default 0. */
  readonly roll?: PathTrack;
  /** Tangent rule of a per-knot roll track; default `'catmull-rom'`. */
  readonly rollMethod?: TangentMethod;
  /** End caps: only for a closed profile on an open path; default false. */
  readonly caps?: boolean;
  /** `'rmf'` (rotation-minimizing, default) or `'frenet'`. */
  readonly frames?: 'rmf' | 'frenet';
  /** RMF only: the normal at the start of the path (see `rotationMinimizingFrames`). */
  readonly normal?: ArrayLike<number>;
  /** RMF on a closed path: how the closing twist is spread; default `'length'`. */
  readonly closure?: FrameClosure;
  /** One vertex per position: no duplicated seams (uvs wrap badly on the last strip) and smooth corners. */
  readonly weld?: boolean;
}

/** The option names `sweep` accepts (`extrude` takes these but the frame choice). */
export const SWEEP_OPTIONS: readonly string[] = [
  'samples',
  'tolerance',
  'profileSamples',
  'scale',
  'scaleMethod',
  'roll',
  'rollMethod',
  'caps',
  'frames',
  'normal',
  'closure',
  'weld',
];

function readTolerance(value: unknown, name: string): number {
  const x = finiteNumber(value, name);
  if (!(x > 0)) throw new RangeError(`${name} must be a finite number > 0, got ${describe(x)}`);
  return x;
}

/** Ring parameters evenly spaced in arc length (in u if the path has zero length), and their v coordinates. */
function ringsByCount(data: SplineData, count: number): { us: Float64Array; vs: Float64Array } {
  const samples = data.closed ? count + 1 : count;
  const params = new Float64Array(samples);
  const [u0, uN] = [data.knots[0]!, data.knots[data.knots.length - 1]!];
  const length = splineLength(data);
  if (length > 0) sampleByLength(data, samples, new Float64Array(3 * samples), 1e-10 * length, params);
  else for (let j = 0; j < samples; j++) params[j] = u0 + ((uN - u0) * j) / (samples - 1);
  const vs = Float64Array.from({ length: samples }, (_, j) => j / (samples - 1));
  return { us: params.slice(0, count), vs };
}

/** Ring parameters for a tolerance: per segment, equal t-pieces with Δt²/8·max|P″| ≤ tolerance. */
function ringsByTolerance(data: SplineData, tolerance: number): Float64Array {
  const segments = segmentCountOf(data);
  const us: number[] = [];
  for (let s = 0; s < segments; s++) {
    const a = data.knots[s]!;
    const h = data.knots[s + 1]! - a;
    const pieces = tolerancePieces(data, s, tolerance);
    if (us.length + pieces > MAX_SWEEP_SAMPLES) {
      throw new RangeError(`tolerance ${tolerance} needs more than ${MAX_SWEEP_SAMPLES} rings`);
    }
    for (let k = 0; k < pieces; k++) us.push(a + (k * h) / pieces);
  }
  if (!data.closed) us.push(data.knots[segments]!);
  return Float64Array.from(us);
}

/** Splits every ring interval whose frame turns by more than `maxTurn` into equal pieces of u. */
function refineByTurn(data: SplineData, us: Float64Array, frames: Frames, maxTurn: number): Float64Array | undefined {
  const { tangents: T, normals: N, binormals: B } = frames;
  const m = us.length;
  const out: number[] = [];
  let refined = false;
  const period = data.knots[data.knots.length - 1]! - data.knots[0]!;
  const intervals = data.closed ? m : m - 1;
  for (let j = 0; j < intervals; j++) {
    const i = 3 * j;
    const k = 3 * nextIndex(j, m);
    let trace = 0;
    for (let c = 0; c < 3; c++) trace += T[i + c]! * T[k + c]! + N[i + c]! * N[k + c]! + B[i + c]! * B[k + c]!;
    const angle = Math.acos(Math.min(1, Math.max(-1, (trace - 1) / 2)));
    const pieces = Math.min(MAX_SWEEP_SAMPLES, Math.ceil(angle / maxTurn));
    const a = us[j]!;
    const b = j + 1 < m ? us[j + 1]! : us[0]! + period;
    out.push(a);
    for (let p = 1; p < pieces; p++) out.push(a + ((b - a) * p) / pieces);
    if (pieces > 1) refined = true;
    if (out.length > MAX_SWEEP_SAMPLES)
      throw new RangeError(`the tolerance needs more than ${MAX_SWEEP_SAMPLES} rings`);
  }
  if (!data.closed) out.push(us[m - 1]!);
  return refined ? Float64Array.from(out) : undefined;
}

/**
 * Sweeps a 2-D profile along a 3-D path into an indexed triangle mesh.
 *
 * Vertex (ring j, profile station k) is P(u_j) + σ(u_j)·(x_k·N_j + y_k·B_j): the profile's x axis goes along the
 * frame normal N and its y axis along the binormal B = T × N, in rotation-minimizing frames (default; the closing
 * twist of a closed path spread evenly) or Frenet frames, each turned by the roll track.
 * - Rings: `samples` rings evenly spaced in arc length (default 16 per path segment); or, with `tolerance`, pieces of
 *   each segment with Δt²/8·max|P″| ≤ tolerance/2 (the centre line's chords, a proven bound), each split further
 *   until the frame turns by at most θ with R·(1 − cos(θ/2)) ≤ tolerance/2, R the profile's radius times the largest
 *   scale (the sagitta of the outermost profile point). Together an estimate of the distance to the swept surface; a
 *   varying scale is not included in it.
 * - Profile: every knot is a station; between knots `profileSamples` (default 16 per segment) are shared by arc
 *   length, or, with `tolerance` (and no `profileSamples`, which wins), pieces of t with Δt²/8·max|P″| ≤ tolerance.
 *   A closed clockwise profile is reversed first (exact signed area), so that closed sweeps face outwards.
 * - Orientation: normals point to the right of the profile's direction of travel, (y′, −x′) in the profile plane:
 *   outwards for a closed profile. Triangles are counter-clockwise about them. Normals are S_v × S_u to second order
 *   (the profile tangent crossed with the difference of the neighbouring rings), so twists, roll and scale
 *   tilt them correctly.
 * - Caps (closed profile, open path): the profile polygon by ear clipping, facing −T at the start and +T at the end.
 * - Seams and uvs: u is the profile's arc-length fraction, v the path's. Unwelded (default), a closed profile's seam,
 *   a closed path's seam ring and profile corners (tangent directions differing by more than `CORNER_SINE`) are
 *   duplicated vertices (same position; u = 1 at the seam, v = 1 on the last ring; one normal per side at a corner),
 *   and caps have their own vertices (normals ±T, planar uvs of the profile's bounding box). With `weld: true` every
 *   position is one vertex: the mesh is closed as an index graph, normals are averaged across corners and cap rims,
 *   and uvs jump back on the last strip of a closed seam.
 * Degenerate input: never NaN. A triangle two of whose vertices coincide (a ring of scale 0, a zero-length path) is
 * omitted. A zero-area profile (collinear, or a loop folded onto itself) gives a flat, doubly covered ribbon: its unit
 * normals are exactly orthogonal to the ribbon's profile direction and ≈ ±B (the finite difference along the path
 * tilts them towards T by O(Δs·κ)); its caps are zero-area triangles with normals ±T. A cusp in the path or profile
 * uses the tangent rules of `rotationMinimizingFrames` (the next non-zero derivative). Where the profile reaches
 * beyond the path's radius of curvature the surface folds through itself; normals there follow the mesh and face
 * the other way on the folded part (no self-intersection handling).
 * Cost: O(rings·stations + profile²) (the caps' ear clipping).
 * @param profile a 2-D `HermiteSpline`, open or closed.
 * @param path a 3-D `HermiteSpline`, open or closed.
 * @returns `{ positions, normals, uvs, indices }` with `Float32Array`s and a `Uint32Array`.
 * @throws TypeError / RangeError naming the option and the value: wrong dimensions, both `samples` and `tolerance`,
 *   counts too small or above `MAX_SWEEP_SAMPLES`, a negative scale, caps on an open profile or a closed path,
 *   `normal`/`closure` with Frenet frames, an unknown option.
 * @example
 * ```ts
 * const circle = HermiteSpline.interpolate([[1, 0], [0, 1], [-1, 0], [0, -1]], { method: 'natural', closed: true });
 * const path = HermiteSpline.interpolate([[0, 0, 0], [0, 0, 2], [1, 1, 4]]);
 * const tube = sweep(circle, path, { samples: 32, profileSamples: 24, caps: true });
 * tube.indices.length / 3; // triangles
 * ```
 */
export function sweep(profile: SplineHandle, path: SplineHandle, options: SweepOptions = {}): Mesh {
  return sweepData(readSpline(profile, 'profile', 2), readSpline(path, 'path', 3), options);
}

/** {@link sweep} on validated data: a 2-D profile and a 3-D path. */
export function sweepData(profileData: SplineData, data: SplineData, options: SweepOptions): Mesh {
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'options', SWEEP_OPTIONS);
  const tolerance = options.tolerance === undefined ? undefined : readTolerance(options.tolerance, 'options.tolerance');
  if (tolerance !== undefined && options.samples !== undefined) {
    throw new RangeError('give options.samples or options.tolerance, not both');
  }
  const frameKind = options.frames === undefined ? 'rmf' : oneOf(options.frames, 'options.frames', ['rmf', 'frenet']);
  if (frameKind === 'frenet') {
    for (const key of ['normal', 'closure'] as const) {
      if (options[key] !== undefined) throw new RangeError(`options.${key} applies to frames: 'rmf' only`);
    }
  }
  const caps = options.caps === undefined ? false : options.caps;
  if (typeof caps !== 'boolean') throw new TypeError(`options.caps must be a boolean, got ${describe(caps)}`);
  if (caps && !profileData.closed) throw new RangeError('options.caps needs a closed profile');
  if (caps && data.closed) throw new RangeError('options.caps: a closed path has no ends to cap');
  const weld = readWeld(options.weld, 'options.weld');
  const { normal, roll, closure } = readFrameOptions(options, data);
  const scaleMethod = readTrackMethod(options.scaleMethod, 'options.scaleMethod');
  const scale =
    options.scale === undefined
      ? () => 1
      : readTrack(options.scale, data, { name: 'options.scale', winding: false, min: 0 }, scaleMethod);
  const profileCount =
    options.profileSamples === undefined
      ? undefined
      : readCount(options.profileSamples, 'options.profileSamples', profileData.closed ? 3 : 2);
  const stations = sampleProfile(orientProfile(profileData), {
    ...(profileCount !== undefined ? { count: profileCount } : tolerance !== undefined ? { tolerance } : {}),
  });

  const framesAt = (us: Float64Array): Frames => {
    const frames = frameKind === 'rmf' ? transportFrames(data, us, normal, closure) : frenetFramesOf(data, us);
    if (roll !== undefined) rollFrames(frames, us, roll);
    return frames;
  };
  let us: Float64Array;
  let vs: Float64Array;
  let frames: Frames;
  if (tolerance === undefined) {
    const least = data.closed ? 3 : 2;
    const segments = segmentCountOf(data);
    const count =
      options.samples === undefined
        ? DEFAULT_RINGS_PER_SEGMENT * segments + (data.closed ? 0 : 1)
        : readCount(options.samples, 'options.samples', least);
    if (count > MAX_SWEEP_SAMPLES) throw new RangeError(`options.samples must be ≤ ${MAX_SWEEP_SAMPLES}, got ${count}`);
    ({ us, vs } = ringsByCount(data, count));
    frames = framesAt(us);
  } else {
    us = ringsByTolerance(data, tolerance / 2);
    frames = framesAt(us);
    let radius = 0;
    for (const u of us) radius = Math.max(radius, stations.radius * scale(u));
    const x = 1 - tolerance / (2 * radius);
    const maxTurn = radius > 0 && x > -1 ? 2 * Math.acos(x) : Math.PI;
    const refined = refineByTurn(data, us, frames, maxTurn);
    if (refined !== undefined) {
      us = refined;
      frames = framesAt(us);
    }
    const total = splineLength(data);
    const accuracy = total > 0 ? 1e-10 * total : 1;
    vs = new Float64Array(us.length + (data.closed ? 1 : 0));
    for (let j = 0; j < us.length; j++) vs[j] = total > 0 ? lengthAt(data, us[j]!, accuracy) / total : j / us.length;
    if (data.closed) vs[us.length] = 1;
  }
  const count = us.length;
  const origins = new Float64Array(3 * count);
  const scales = new Float64Array(count);
  const point = new Float64Array(3);
  for (let j = 0; j < count; j++) {
    origins.set(evaluate(data, us[j]!, 0, point), 3 * j);
    scales[j] = scale(us[j]!);
  }
  const mesh = ringMesh(
    stations,
    {
      count,
      closed: data.closed,
      origins,
      xAxes: frames.normals,
      yAxes: frames.binormals,
      forward: frames.tangents,
      scales,
      vs,
    },
    { weld, caps },
  );
  // Finite input can still leave float32 (the mesh's storage): a clear error instead of Infinity or NaN vertices.
  for (const list of [mesh.positions, mesh.normals]) {
    for (let j = 0; j < list.length; j++) {
      if (!Number.isFinite(list[j]!)) {
        throw new RangeError(
          `sweep: vertex ${Math.floor(j / 3)} is ${list[j]}: the path, the profile and options.scale give coordinates beyond the float32 range (±3.4028235e38) that meshes store`,
        );
      }
    }
  }
  return mesh;
}
