/**
 * Unit normals and tessellation of parametric surfaces S(u, v) in 3-D, shared by `HermitePatch` and
 * `HermiteSurface`.
 * @module
 */

import { cross3, norm3, normalize3 } from '../math/vector.ts';
import { type Mesh, MeshBuilder, readCount } from './mesh.ts';

/** What the normal and the tessellation need from a surface. */
export interface SurfaceEvaluator {
  /** Writes ∂^{du+dv}S/∂u^du∂v^dv at (u, v) into out[0..3). */
  derivativeInto(u: number, v: number, du: number, dv: number, out: Float64Array): void;
  /**
   * Writes into `out` a parameter step (Δu, Δv) that points into the patch containing (u, v) and spans about one
   * patch: (±h_u, ±h_v), the sign towards the patch's centre. Returns the noise level of first derivatives there.
   */
  inward(u: number, v: number, out: Float64Array): number;
}

/**
 * Below this sine of the angle between S_u and S_v the normal is degenerate (parallel or vanishing tangents):
 * rounding makes a cross product of unit vectors err by a few ε.
 */
export const SURFACE_PARALLEL = 64 * Number.EPSILON;

/** Offset, as a fraction of the patch, of the last-resort normal sample near a degenerate point. */
const NEARBY = 2 ** -10;

const su = new Float64Array(3);
const sv = new Float64Array(3);
const suu = new Float64Array(3);
const suv = new Float64Array(3);
const svv = new Float64Array(3);
const left = new Float64Array(3);
const right = new Float64Array(3);
const step = new Float64Array(2);

function regularNormal(surface: SurfaceEvaluator, u: number, v: number, noise: number, out: Float64Array): boolean {
  surface.derivativeInto(u, v, 1, 0, su);
  surface.derivativeInto(u, v, 0, 1, sv);
  cross3(out, 0, su, 0, sv, 0);
  const a = norm3(su);
  const b = norm3(sv);
  return a > noise && b > noise && norm3(out) > SURFACE_PARALLEL * a * b;
}

/**
 * The unit normal n = (S_u × S_v)/|S_u × S_v| at (u, v), written to `out`.
 *
 * Degenerate points (S_u or S_v below the rounding noise, or parallel: a collapsed edge, a zero corner tangent, a
 * fold) take the limit from inside the patch along the diagonal step d = (Δu, Δv) of `inward`:
 * n₁ = (Δu·S_uu + Δv·S_uv) × S_v + S_u × (Δu·S_uv + Δv·S_vv), the first-order term of S_u × S_v along d; if that
 * vanishes too, the normal at (u, v) + 2⁻¹⁰·d; and if the surface is degenerate there as well (it is a curve or a
 * point), the zero vector. Never NaN.
 */
export function surfaceNormal(surface: SurfaceEvaluator, u: number, v: number, out: Float64Array): Float64Array {
  const noise = surface.inward(u, v, step);
  if (regularNormal(surface, u, v, noise, out)) {
    normalize3(out);
    return out;
  }
  const [du, dv] = step as unknown as [number, number];
  surface.derivativeInto(u, v, 2, 0, suu);
  surface.derivativeInto(u, v, 1, 1, suv);
  surface.derivativeInto(u, v, 0, 2, svv);
  for (let k = 0; k < 3; k++) {
    left[k] = du * suu[k]! + dv * suv[k]!;
    right[k] = du * suv[k]! + dv * svv[k]!;
  }
  cross3(out, 0, left, 0, sv, 0);
  const first = cross3(new Float64Array(3), 0, su, 0, right, 0);
  for (let k = 0; k < 3; k++) out[k] = out[k]! + first[k]!;
  const scale = (norm3(left) + norm3(right)) * (norm3(su) + norm3(sv)) + noise * noise;
  if (norm3(out) > SURFACE_PARALLEL * scale && norm3(out) > 0) {
    normalize3(out);
    return out;
  }
  if (regularNormal(surface, u + NEARBY * du, v + NEARBY * dv, noise, out)) {
    normalize3(out);
    return out;
  }
  out.fill(0);
  return out;
}

/**
 * A grid of (nu + 1)·(nv + 1) vertices at equal steps of u and v over the domain, two counter-clockwise triangles
 * (about S_u × S_v) per cell. uvs are the fractions ((u − u₀)/(u₁ − u₀), (v − v₀)/(v₁ − v₀)). With `weld`, a closed
 * direction's seam is not duplicated (its last cell row joins the first). Triangles with coincident vertices (a
 * collapsed edge) are omitted.
 */
export function tessellateSurface(
  surface: SurfaceEvaluator,
  domain: readonly [number, number, number, number],
  nuValue: unknown,
  nvValue: unknown,
  closed: readonly [boolean, boolean],
  weld: boolean,
): Mesh {
  const nu = readCount(nuValue, 'nu', 1);
  const nv = readCount(nvValue, 'nv', 1);
  const [u0, u1, v0, v1] = domain;
  const wrapU = weld && closed[0];
  const wrapV = weld && closed[1];
  const columns = wrapU ? nu : nu + 1;
  const rows = wrapV ? nv : nv + 1;
  if (columns * rows > 0xffffffff) throw new RangeError(`nu·nv is too large: ${columns * rows} vertices`);
  const builder = new MeshBuilder(columns * rows, 2 * nu * nv);
  const p = new Float64Array(3);
  const n = new Float64Array(3);
  for (let j = 0; j < rows; j++) {
    const v = j === nv ? v1 : v0 + ((v1 - v0) * j) / nv;
    for (let i = 0; i < columns; i++) {
      const u = i === nu ? u1 : u0 + ((u1 - u0) * i) / nu;
      surface.derivativeInto(u, v, 0, 0, p);
      surfaceNormal(surface, u, v, n);
      builder.vertex(p, 0, n, 0, i / nu, j / nv);
    }
  }
  const at = (i: number, j: number) => (j % rows) * columns + (i % columns);
  for (let j = 0; j < nv; j++) {
    for (let i = 0; i < nu; i++) {
      const a = at(i, j);
      const b = at(i + 1, j);
      const c = at(i + 1, j + 1);
      const d = at(i, j + 1);
      builder.triangle(a, b, c);
      builder.triangle(a, c, d);
    }
  }
  return builder.build();
}
