/**
 * The mesh of a profile carried through a sequence of rings (sweeps, extrusions, lathes): vertex (ring q, station k)
 * is O_q + σ_q·(x_k·X_q + y_k·Y_q), with the ring's origin O, axes X (the frame normal) and Y (the binormal), forward
 * direction T = X × Y and scale σ ≥ 0.
 * @module
 */
import { nextIndex } from '../base/cyclic.ts';
import { cross3, norm3, normalize3 } from '../math/vector.ts';
import { type Mesh, MeshBuilder } from './mesh.ts';
import type { ProfileStations } from './profile.ts';
import { triangulatePolygon } from './triangulate.ts';

/** The rings a profile is carried through. */
export interface Rings {
  /** Number of distinct rings (a closed path's seam counted once). */
  readonly count: number;
  /** Whether the last ring joins back to the first. */
  readonly closed: boolean;
  /** Ring origins, 3 per ring. */
  readonly origins: Float64Array;
  /** Unit axis for the profile's x, 3 per ring. */
  readonly xAxes: Float64Array;
  /** Unit axis for the profile's y, 3 per ring (⊥ the x axis). */
  readonly yAxes: Float64Array;
  /** Unit forward direction T = X × Y, 3 per ring. */
  readonly forward: Float64Array;
  /** Scale of the profile on each ring, ≥ 0. */
  readonly scales: Float64Array;
  /** Texture coordinate v of each ring; a closed path has one more (1, its seam). */
  readonly vs: Float64Array;
}

/** Mesh options of a ring sweep. */
export interface RingMeshOptions {
  /** Share seam and corner vertices (one vertex per position) instead of splitting them for uvs and sharp normals. */
  readonly weld: boolean;
  /** End caps (closed profile, open path). */
  readonly caps: boolean;
}

/**
 * A normal whose sine with the profile tangent (|S_v × D|/|D| with |S_v| = 1) is below this comes from a fold or a
 * vanishing ring step; the in-ring normal S_v × T is used instead.
 */
const FOLD_SINE = 1e-9;

/**
 * Builds the mesh. Normals: n = S_v × D, with S_v = t_x·X + t_y·Y the unit profile tangent on the ring and D the
 * difference of the neighbouring rings' positions of the same station (central; one-sided at open ends), i.e. the
 * surface normal S_v × S_u to second order, including the effects of twist, roll and scale; where that vanishes,
 * S_v × T, the profile's own normal turned into the ring. Both point to the right of the profile's direction of
 * travel. Triangles are counter-clockwise about them.
 */
export function ringMesh(profile: ProfileStations, rings: Rings, options: RingMeshOptions): Mesh {
  const { weld } = options;
  const stations = profile.count;
  const ringCount = rings.count;
  // Columns: one per station, or two (arriving and leaving sides) at corners and, unwelded, at a closed seam.
  const columnTangents: number[] = [];
  const columnStation: number[] = [];
  const columnU: number[] = [];
  const inColumn = new Int32Array(stations);
  const outColumn = new Int32Array(stations);
  const add = (k: number, tx: number, ty: number, u: number) => {
    columnTangents.push(tx, ty);
    columnStation.push(k);
    columnU.push(u);
    return columnStation.length - 1;
  };
  const tin = profile.tangentsIn;
  const tout = profile.tangentsOut;
  for (let k = 0; k < stations; k++) {
    const seam = profile.closed && k === 0;
    if (weld) {
      let tx = tin[2 * k]! + tout[2 * k]!;
      let ty = tin[2 * k + 1]! + tout[2 * k + 1]!;
      const n = Math.hypot(tx, ty);
      if (n > 1e-12) {
        tx /= n;
        ty /= n;
      } else {
        tx = tout[2 * k]!;
        ty = tout[2 * k + 1]!;
      }
      inColumn[k] = outColumn[k] = add(k, tx, ty, profile.lengths[k]!);
    } else if (profile.corners[k] || seam) {
      inColumn[k] = add(k, tin[2 * k]!, tin[2 * k + 1]!, seam ? 1 : profile.lengths[k]!);
      outColumn[k] = add(k, tout[2 * k]!, tout[2 * k + 1]!, profile.lengths[k]!);
    } else {
      inColumn[k] = outColumn[k] = add(k, tout[2 * k]!, tout[2 * k + 1]!, profile.lengths[k]!);
    }
  }
  const columns = columnStation.length;
  // Positions of every (ring, station).
  const pos = new Float64Array(3 * ringCount * stations);
  const { origins, xAxes: X, yAxes: Y, forward: T, scales } = rings;
  for (let q = 0; q < ringCount; q++) {
    const s = scales[q]!;
    for (let k = 0; k < stations; k++) {
      const x = s * profile.points[2 * k]!;
      const y = s * profile.points[2 * k + 1]!;
      for (let c = 0; c < 3; c++) {
        pos[3 * (q * stations + k) + c] = origins[3 * q + c]! + x * X[3 * q + c]! + y * Y[3 * q + c]!;
      }
    }
  }
  const rows = ringCount + (rings.closed && !weld ? 1 : 0);
  const builder = new MeshBuilder(rows * columns + (options.caps ? 2 * stations : 0), 2 * rows * columns);
  const sv = new Float64Array(3);
  const d = new Float64Array(3);
  const n = new Float64Array(3);
  const first = new Int32Array(rows);
  for (let r = 0; r < rows; r++) {
    const q = r % ringCount;
    const before = q > 0 ? q - 1 : rings.closed ? ringCount - 1 : q;
    const after = q < ringCount - 1 ? q + 1 : rings.closed ? 0 : q;
    first[r] = builder.vertexCount;
    for (let c = 0; c < columns; c++) {
      const k = columnStation[c]!;
      for (let i = 0; i < 3; i++) {
        sv[i] = columnTangents[2 * c]! * X[3 * q + i]! + columnTangents[2 * c + 1]! * Y[3 * q + i]!;
        d[i] = pos[3 * (after * stations + k) + i]! - pos[3 * (before * stations + k) + i]!;
      }
      cross3(n, 0, sv, 0, d, 0);
      if (!(norm3(n) > FOLD_SINE * norm3(d))) cross3(n, 0, sv, 0, T, 3 * q);
      normalize3(n);
      builder.vertex(pos, 3 * (q * stations + k), n, 0, columnU[c]!, rings.vs[r]!);
    }
  }
  const strips = profile.closed ? stations : stations - 1;
  const ringSteps = rings.closed ? ringCount : ringCount - 1;
  for (let r = 0; r < ringSteps; r++) {
    const r1 = weld && rings.closed ? nextIndex(r, ringCount) : r + 1;
    for (let k = 0; k < strips; k++) {
      const k1 = nextIndex(k, stations);
      const a = first[r]! + outColumn[k]!;
      const b = first[r]! + inColumn[k1]!;
      const c = first[r1]! + inColumn[k1]!;
      const e = first[r1]! + outColumn[k]!;
      builder.triangle(a, b, c);
      builder.triangle(a, c, e);
    }
  }
  if (options.caps) addCaps(builder, profile, rings, pos, first, inColumn, weld);
  return builder.build();
}

function addCaps(
  builder: MeshBuilder,
  profile: ProfileStations,
  rings: Rings,
  pos: Float64Array,
  first: Int32Array,
  column: Int32Array,
  weld: boolean,
): void {
  const stations = profile.count;
  const triangles = triangulatePolygon(profile.points, stations);
  let minX = Number.POSITIVE_INFINITY;
  let minY = Number.POSITIVE_INFINITY;
  let maxX = Number.NEGATIVE_INFINITY;
  let maxY = Number.NEGATIVE_INFINITY;
  for (let k = 0; k < stations; k++) {
    minX = Math.min(minX, profile.points[2 * k]!);
    maxX = Math.max(maxX, profile.points[2 * k]!);
    minY = Math.min(minY, profile.points[2 * k + 1]!);
    maxY = Math.max(maxY, profile.points[2 * k + 1]!);
  }
  const planar = (value: number, lo: number, hi: number) => (hi > lo ? (value - lo) / (hi - lo) : 0.5);
  const normal = new Float64Array(3);
  for (const end of [0, rings.count - 1]) {
    const sign = end === 0 ? -1 : 1;
    for (let c = 0; c < 3; c++) normal[c] = sign * rings.forward[3 * end + c]!;
    const index = new Int32Array(stations);
    if (weld) {
      const normals = builder.normals;
      for (let k = 0; k < stations; k++) {
        const v = first[end]! + column[k]!;
        index[k] = v;
        for (let c = 0; c < 3; c++) normals[3 * v + c] = normals[3 * v + c]! + normal[c]!;
        if (!(normalize3(normals, 3 * v) > 1e-9)) normals.set(normal, 3 * v);
      }
    } else {
      for (let k = 0; k < stations; k++) {
        const u = planar(profile.points[2 * k]!, minX, maxX);
        const v = planar(profile.points[2 * k + 1]!, minY, maxY);
        index[k] = builder.vertex(pos, 3 * (end * stations + k), normal, 0, u, v);
      }
    }
    for (let t = 0; t < triangles.length; t += 3) {
      const a = index[triangles[t]!]!;
      const b = index[triangles[t + 1]!]!;
      const c = index[triangles[t + 2]!]!;
      if (end === 0) builder.triangle(a, c, b);
      else builder.triangle(a, b, c);
    }
  }
}
