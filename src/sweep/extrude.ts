/**
 * `extrude` (a profile swept along a straight line) and `lathe` (a profile revolved about an axis).
 * @module
 */

import { describe, finiteNumber, knownKeys, readVector } from '../base/validate.ts';
import { createSplineData } from '../core/spline-data.ts';
import type { SplineHandle } from '../core/spline-handle.ts';
import { cross3, leastAlignedNormal, norm3 } from '../math/vector.ts';
import { readSpline } from './frames.ts';
import { ringMesh } from './grid-mesh.ts';
import { type Mesh, readCount, readWeld } from './mesh.ts';
import { orientProfile, sampleProfile } from './profile.ts';
import { SWEEP_OPTIONS, type SweepOptions, sweepData } from './sweep.ts';
import type { PathTrack } from './track.ts';

/** Options of {@link extrude}: those of `sweep` except the frame choice, with `caps` defaulting to closed profiles. */
export type ExtrudeOptions = Omit<SweepOptions, 'frames' | 'normal' | 'closure'>;

const EXTRUDE_OPTIONS = SWEEP_OPTIONS.filter((key) => key !== 'frames' && key !== 'normal' && key !== 'closure');

/** A track of the fraction f ∈ [0, 1] read backwards: f ↦ track(1 − f) (the path runs from z = depth to 0). */
function reversed(track: PathTrack | undefined): PathTrack | undefined {
  if (track === undefined || typeof track === 'number') return track;
  if (typeof track === 'function') return (u: number) => track(1 - u);
  const list = Array.from(track as ArrayLike<number>);
  return list.reverse();
}

/**
 * Extrudes a 2-D profile in the xy plane along z, from z = 0 to z = depth, into an indexed triangle mesh.
 *
 * A sweep along the straight path from (0, 0, 0) to (0, 0, depth) whose frames are T = +z, N = +x, B = +y, so vertex
 * (x, y) of the profile at ring f ∈ [0, 1] is (σ(f)·x, σ(f)·y, f·depth) before roll; `scale` (a taper) and `roll` (a
 * twist, radians) are tracks of f, one number, two values (at f = 0 and 1) or a function of f. For a negative depth
 * the path runs from z = depth up to 0 (so the profile is not mirrored) and the tracks are read backwards, still as
 * functions of the fraction f of the way from z = 0 to z = depth; v then runs from 0 at z = depth to 1 at z = 0.
 * Orientation, seams, uvs and degenerate cases are those of `sweep`; caps face −z and +z.
 * @param profile a 2-D `HermiteSpline`, open or closed.
 * @param depth length units, finite and ≠ 0.
 * @param options `samples` rings (default 2; raise it for a varying scale or roll), `caps` (default: true for a closed
 *   profile), and the profile, track and weld options of `sweep`.
 * @throws TypeError / RangeError as `sweep` does, and naming `depth` if it is 0 or not finite.
 * @example
 * ```ts
 * const square = new HermiteSpline({ points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true,
 *   tangents: [[0, 0], [0, 0], [0, 0], [0, 0]] });
 * const cube = extrude(square, 1); // 8 corners, 6 faces, closed
 * ```
 */
export function extrude(profile: SplineHandle, depth: number, options: ExtrudeOptions = {}): Mesh {
  const profileData = readSpline(profile, 'profile', 2);
  const h = finiteNumber(depth, 'depth');
  if (h === 0) throw new RangeError('depth must be a finite number ≠ 0, got 0');
  if (!Number.isFinite(Math.fround(h))) {
    throw new RangeError(`depth = ${h} is beyond the float32 range (±3.4028235e38) that mesh positions store`);
  }
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'options', EXTRUDE_OPTIONS);
  const z0 = Math.min(0, h);
  const z1 = Math.max(0, h);
  const L = z1 - z0;
  const tangents = Float64Array.of(0, 0, L, 0, 0, L);
  const path = createSplineData(
    3,
    false,
    Float64Array.of(0, 1),
    Float64Array.of(0, 0, z0, 0, 0, z1),
    tangents,
    tangents,
  );
  const sweepOptions: SweepOptions = {
    ...options,
    ...(options.samples === undefined && options.tolerance === undefined ? { samples: 2 } : {}),
    caps: options.caps ?? profileData.closed,
    normal: [1, 0, 0],
    ...(h < 0 ? { scale: reversed(options.scale), roll: reversed(options.roll) } : {}),
  };
  return sweepData(profileData, path, sweepOptions);
}

/** Options of {@link lathe}. */
export interface LatheOptions {
  /** The angle swept, radians, in (0, 2π]; default 2π (a closed revolution). */
  readonly angle?: number;
  /** A point of the axis; default the origin. */
  readonly origin?: ArrayLike<number>;
  /** Stations along the profile (see `sweep`). */
  readonly profileSamples?: number;
  /** Profile sampling by tolerance instead of a count (see `sweep`). */
  readonly tolerance?: number;
  /** End caps of a partial revolution of a closed profile; default false. */
  readonly caps?: boolean;
  /** One vertex per position (see `sweep`). */
  readonly weld?: boolean;
}

const LATHE_OPTIONS = ['angle', 'origin', 'profileSamples', 'tolerance', 'caps', 'weld'];

/**
 * Revolves a 2-D profile about an axis into an indexed triangle mesh (a surface of revolution), exactly: each ring is
 * the profile turned by an angle, not a sweep along an approximate circle.
 *
 * The profile's x is the distance from the axis and its y the position along it: with a the unit axis, e1 the
 * coordinate axis least aligned with a made orthogonal to it and e2 = a × e1, station (x, y) on ring j is
 * origin + x·X_j + y·a, X_j = cos θ_j·e1 − sin θ_j·e2, θ_j = j·angle/segments. The rings turn clockwise seen from the
 * tip of a, so that (direction of travel, X, a) is right-handed like a sweep's frame (T, N, B): normals then point to
 * the right of the profile's travel, away from the axis for a profile drawn with increasing y at x > 0 (and outwards
 * for a closed profile, which is made counter-clockwise first). u is the profile's arc-length fraction and v = θ/angle.
 * A full revolution joins its last ring to the first (unwelded: a duplicated seam ring with v = 1).
 * Degenerate input: stations on the axis (x = 0) collapse to one point per ring; their triangles with coincident
 * vertices are omitted and their normals fall back to the profile's normal turned into the ring (±a at a pole).
 * @param profile a 2-D `HermiteSpline`, open or closed.
 * @param axis the axis direction, 3 finite numbers, not zero.
 * @param segments angular steps: an integer ≥ 3 for a full revolution, ≥ 1 for a partial one.
 * @throws TypeError / RangeError naming the argument or option and the value.
 * @example
 * ```ts
 * const arc = HermiteSpline.interpolate([[0, -1], [1, 0], [0, 1]], { method: 'natural' });
 * const ball = lathe(arc, [0, 1, 0], 32); // ≈ a unit sphere about the y axis
 * ```
 */
export function lathe(
  profile: SplineHandle,
  axis: ArrayLike<number>,
  segments: number,
  options: LatheOptions = {},
): Mesh {
  const data = readSpline(profile, 'profile', 2);
  const a = readVector(axis, 'axis', 3);
  const length = norm3(a);
  if (!(length > 0)) throw new RangeError('axis must not be the zero vector');
  for (let k = 0; k < 3; k++) a[k] = a[k]! / length;
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'options', LATHE_OPTIONS);
  const angle = options.angle === undefined ? 2 * Math.PI : finiteNumber(options.angle, 'options.angle');
  if (!(angle > 0 && angle <= 2 * Math.PI)) throw new RangeError(`options.angle must be in (0, 2π], got ${angle}`);
  const full = angle === 2 * Math.PI;
  const steps = readCount(segments, 'segments', full ? 3 : 1);
  const origin = options.origin === undefined ? new Float64Array(3) : readVector(options.origin, 'options.origin', 3);
  const caps = options.caps ?? false;
  if (typeof caps !== 'boolean') throw new TypeError(`options.caps must be a boolean, got ${describe(caps)}`);
  if (caps && (!data.closed || full)) {
    throw new RangeError('options.caps needs a closed profile and a partial revolution (angle < 2π)');
  }
  const weld = readWeld(options.weld, 'options.weld');
  const tolerance = options.tolerance === undefined ? undefined : finiteNumber(options.tolerance, 'options.tolerance');
  if (tolerance !== undefined && !(tolerance > 0))
    throw new RangeError(`options.tolerance must be > 0, got ${tolerance}`);
  if (tolerance !== undefined && options.profileSamples !== undefined) {
    throw new RangeError('give options.profileSamples or options.tolerance, not both');
  }
  const count =
    options.profileSamples === undefined
      ? undefined
      : readCount(options.profileSamples, 'options.profileSamples', data.closed ? 3 : 2);
  const stations = sampleProfile(orientProfile(data), {
    ...(count !== undefined ? { count } : tolerance !== undefined ? { tolerance } : {}),
  });
  const e1 = leastAlignedNormal(new Float64Array(3), 0, a, 0);
  const e2 = cross3(new Float64Array(3), 0, a, 0, e1, 0);
  const rings = full ? steps : steps + 1;
  const origins = new Float64Array(3 * rings);
  const xAxes = new Float64Array(3 * rings);
  const yAxes = new Float64Array(3 * rings);
  const forward = new Float64Array(3 * rings);
  for (let j = 0; j < rings; j++) {
    const theta = (angle * j) / steps;
    const c = Math.cos(theta);
    const s = Math.sin(theta);
    for (let k = 0; k < 3; k++) {
      origins[3 * j + k] = origin[k]!;
      xAxes[3 * j + k] = c * e1[k]! - s * e2[k]!;
      yAxes[3 * j + k] = a[k]!;
    }
    cross3(forward, 3 * j, xAxes, 3 * j, yAxes, 3 * j);
  }
  const vs = Float64Array.from({ length: steps + 1 }, (_, j) => j / steps);
  return ringMesh(
    stations,
    { count: rings, closed: full, origins, xAxes, yAxes, forward, scales: new Float64Array(rings).fill(1), vs },
    { weld, caps },
  );
}
