/**
 * The bicubic Hermite (Ferguson–Coons) patch: a tensor product of cubic Hermite segments, from corner points, corner
 * tangents in u and v, and corner twist vectors.
 *
 * S(u, v) = U·M·G·Mᵀ·Vᵀ, u, v ∈ [0, 1], with U = [u³ u² u 1], V = [v³ v² v 1], the Hermite matrix
 * M = [[2, −2, 1, 1], [−3, 3, −2, −1], [0, 0, 1, 0], [1, 0, 0, 0]] (TechNote eq. [5]) and the geometry matrix
 *   G = [[S00,  S01,  Sv00,  Sv01 ],
 *        [S10,  S11,  Sv10,  Sv11 ],
 *        [Su00, Su01, Suv00, Suv01],
 *        [Su10, Su11, Suv10, Suv11]]
 * (Sij = S(i, j), Su = ∂S/∂u, Sv = ∂S/∂v, Suv = ∂²S/∂u∂v, the twist, at the corner (i, j)). U·M is the row of
 * Hermite blending functions [h00, h01, h10, h11](u), so S = Σ_ij h_i(u)·h_j(v)·G_ij. With zero twists this is
 * Ferguson's patch (1964); with twists, Coons' bicubic patch.
 * @see J. C. Ferguson, "Multivariable curve interpolation", J. ACM 11(2), 1964; S. A. Coons, "Surfaces for
 *   computer-aided design of space forms", MIT MAC-TR-41, 1967; Farin, *Curves and Surfaces for CAGD*, §16.
 * @module
 */
import { arrayLike, checkOrder, describe, finiteNumber, knownKeys, outVector } from '../base/validate.ts';
import type { Mesh } from './mesh.ts';
import { type SurfaceEvaluator, surfaceNormal, tessellateSurface } from './surface-mesh.ts';
import { DERIVATIVE_NOISE } from './vector.ts';

/**
 * Writes [h00, h01, h10, h11] (the order of G's rows and columns: the two points, then the two tangents) or their
 * `order`-th derivative at s into out[o..o+4). Order > 3 gives zeros.
 */
export function hermiteBasis(s: number, order: number, out: Float64Array, o = 0): void {
  const s2 = s * s;
  if (order === 0) {
    out[o] = 2 * s2 * s - 3 * s2 + 1;
    out[o + 1] = -2 * s2 * s + 3 * s2;
    out[o + 2] = s2 * s - 2 * s2 + s;
    out[o + 3] = s2 * s - s2;
  } else if (order === 1) {
    out[o] = 6 * s2 - 6 * s;
    out[o + 1] = -6 * s2 + 6 * s;
    out[o + 2] = 3 * s2 - 4 * s + 1;
    out[o + 3] = 3 * s2 - 2 * s;
  } else if (order === 2) {
    out[o] = 12 * s - 6;
    out[o + 1] = -12 * s + 6;
    out[o + 2] = 6 * s - 4;
    out[o + 3] = 6 * s - 2;
  } else if (order === 3) {
    out.set([12, -12, 6, 6], o);
  } else out.fill(0, o, o + 4);
}

const basisU = new Float64Array(4);
const basisV = new Float64Array(4);

/**
 * Σ_ij h_i^(ds)(s)·h_j^(dt)(t)·G_ij for a flat geometry matrix `g` (16·d numbers, G_ij at (4i + j)·d), into out at o.
 * At s, t ∈ {0, 1} the basis values are exact small integers, so corner values and derivatives are reproduced
 * exactly.
 */
export function bicubicInto(
  g: Float64Array,
  d: number,
  s: number,
  t: number,
  ds: number,
  dt: number,
  out: Float64Array,
  o = 0,
): void {
  hermiteBasis(s, ds, basisU);
  hermiteBasis(t, dt, basisV);
  for (let k = 0; k < d; k++) {
    let sum = 0;
    for (let i = 0; i < 4; i++) {
      let row = 0;
      for (let j = 0; j < 4; j++) row += basisV[j]! * g[(4 * i + j) * d + k]!;
      sum += basisU[i]! * row;
    }
    out[o + k] = sum;
  }
}

/** Σ|G_ij| over the geometry: the scale of the rounding noise of the patch's derivatives. */
export function geometryScale(g: Float64Array): number {
  let sum = 0;
  for (let i = 0; i < g.length; i++) sum += Math.abs(g[i]!);
  return sum;
}

/** The corners of a patch, by (i, j): S(i, j), the tangents, or the twists. */
export type CornerVectors = ArrayLike<ArrayLike<ArrayLike<number>>>;

/** The four corners' data of a {@link HermitePatch}, each indexed `[i][j]` for the corner (u, v) = (i, j). */
export interface HermitePatchInit {
  /** S(i, j): `points[0][0]` = S(0, 0), `points[1][0]` = S(1, 0), `points[0][1]` = S(0, 1), `points[1][1]` = S(1, 1). */
  readonly points: CornerVectors;
  /** ∂S/∂u at each corner. */
  readonly uTangents: CornerVectors;
  /** ∂S/∂v at each corner. */
  readonly vTangents: CornerVectors;
  /** ∂²S/∂u∂v at each corner; default zero (a Ferguson patch). */
  readonly twists?: CornerVectors;
}

function readCorners(value: unknown, name: string, dimension: number | undefined): Float64Array {
  const rows = arrayLike(value, name);
  if (rows.length !== 2)
    throw new RangeError(`${name} must be a 2×2 array of vectors ([i][j]), got ${rows.length} rows`);
  let d = dimension;
  let out = new Float64Array(0);
  for (let i = 0; i < 2; i++) {
    const row = arrayLike(rows[i], `${name}[${i}]`);
    if (row.length !== 2) throw new RangeError(`${name}[${i}] must hold 2 vectors, got ${row.length}`);
    for (let j = 0; j < 2; j++) {
      const p = arrayLike(row[j], `${name}[${i}][${j}]`);
      if (d === undefined) {
        if (p.length < 1) throw new RangeError(`${name}[0][0] must have at least 1 coordinate, got 0`);
        d = p.length;
      }
      if (out.length === 0) out = new Float64Array(4 * d);
      if (p.length !== d) throw new RangeError(`${name}[${i}][${j}] has ${p.length} coordinates, expected ${d}`);
      for (let k = 0; k < d; k++) out[(2 * i + j) * d + k] = finiteNumber(p[k], `${name}[${i}][${j}][${k}]`);
    }
  }
  return out;
}

/**
 * A bicubic Hermite (Ferguson–Coons) patch S(u, v), u, v ∈ [0, 1] (outside, the polynomials extrapolate), in any
 * dimension ≥ 1 (normals and meshes need 3). Immutable.
 *
 * S(u, v) = U·M·G·Mᵀ·Vᵀ = Σ_ij h_i(u)·h_j(v)·G_ij (module comment). It interpolates its corners exactly:
 * S(i, j), ∂S/∂u, ∂S/∂v and ∂²S/∂u∂v at each corner are the given vectors, bit for bit (the basis is 0 or 1 there).
 * Its boundary curves are the cubic Hermite segments of the corner points and edge tangents.
 * @example
 * ```ts
 * const flat = new HermitePatch({
 *   points: [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]],
 *   uTangents: [[[1, 0, 0], [1, 0, 0]], [[1, 0, 0], [1, 0, 0]]],
 *   vTangents: [[[0, 1, 0], [0, 1, 0]], [[0, 1, 0], [0, 1, 0]]],
 * });
 * flat.point(0.25, 0.5); // Float64Array [0.25, 0.5, 0]
 * flat.normal(0.25, 0.5); // Float64Array [0, 0, 1]
 * ```
 */
export class HermitePatch {
  readonly #g: Float64Array;
  readonly #d: number;
  readonly #noise: number;

  /**
   * Builds the patch from its corners (each argument a 2×2 array `[i][j]` of vectors of one dimension).
   * @throws TypeError / RangeError naming the argument, the corner, the coordinate and the value.
   */
  constructor(init: HermitePatchInit) {
    if (init === null || typeof init !== 'object') throw new TypeError(`init must be an object, got ${describe(init)}`);
    knownKeys(init, 'init', ['points', 'uTangents', 'vTangents', 'twists']);
    const p = readCorners(init.points, 'points', undefined);
    const d = p.length / 4;
    const su = readCorners(init.uTangents, 'uTangents', d);
    const sv = readCorners(init.vTangents, 'vTangents', d);
    const tw = init.twists === undefined ? new Float64Array(4 * d) : readCorners(init.twists, 'twists', d);
    const g = new Float64Array(16 * d);
    const put = (row: number, col: number, source: Float64Array, corner: number) =>
      g.set(source.subarray(corner * d, corner * d + d), (4 * row + col) * d);
    for (let i = 0; i < 2; i++) {
      for (let j = 0; j < 2; j++) {
        const corner = 2 * i + j;
        put(i, j, p, corner);
        put(i, 2 + j, sv, corner);
        put(2 + i, j, su, corner);
        put(2 + i, 2 + j, tw, corner);
      }
    }
    this.#g = g;
    this.#d = d;
    this.#noise = DERIVATIVE_NOISE * geometryScale(g);
  }

  /** Coordinates per point. */
  get dimension(): number {
    return this.#d;
  }

  /** A copy of the geometry matrix G, flat: entry (row i, column j) at (4i + j)·dimension (see the module comment). */
  geometry(): Float64Array {
    return this.#g.slice();
  }

  /** The point S(u, v) = Σ_ij h_i(u)·h_j(v)·G_ij. Exact at the corners; a few ulps elsewhere. */
  point(u: number, v: number, out?: Float64Array): Float64Array {
    return this.derivative(u, v, 0, 0, out);
  }

  /**
   * The partial derivative ∂^{du+dv}S/∂u^du∂v^dv at (u, v) = Σ_ij h_i^(du)(u)·h_j^(dv)(v)·G_ij; orders above 3 are
   * zero. `derivative(u, v, 1, 0)` is S_u and `derivative(u, v, 1, 1)` the twist.
   * @throws RangeError for non-integer or negative orders, non-finite u or v.
   */
  derivative(u: number, v: number, du = 1, dv = 0, out?: Float64Array): Float64Array {
    const o = outVector(out, this.#d);
    bicubicInto(
      this.#g,
      this.#d,
      finiteNumber(u, 'u'),
      finiteNumber(v, 'v'),
      checkOrder(du, 'du'),
      checkOrder(dv, 'dv'),
      o,
    );
    return o;
  }

  /**
   * The unit normal (S_u × S_v)/|S_u × S_v| at (u, v), 3-D only. At a degenerate point (a collapsed edge, a zero or
   * parallel corner tangent) the limit from inside the patch towards its centre (see `surfaceNormal`); a patch that
   * is a curve or a point there gives the zero vector. Never NaN.
   * @throws RangeError if the dimension is not 3.
   */
  normal(u: number, v: number, out?: Float64Array): Float64Array {
    this.#three('normal');
    return surfaceNormal(this.#evaluator(), finiteNumber(u, 'u'), finiteNumber(v, 'v'), outVector(out, 3));
  }

  /**
   * A mesh of nu × nv cells at equal steps of u and v over [0, 1]², (nu + 1)(nv + 1) vertices with positions,
   * unit normals (as {@link normal}) and uvs (u, v); triangles counter-clockwise about S_u × S_v.
   * @throws RangeError if the dimension is not 3 or nu, nv are not integers ≥ 1.
   */
  tessellate(nu: number, nv: number): Mesh {
    this.#three('tessellate');
    return tessellateSurface(this.#evaluator(), [0, 1, 0, 1], nu, nv, [false, false], false);
  }

  #three(what: string): void {
    if (this.#d !== 3) throw new RangeError(`${what} needs a 3-D patch, got dimension ${this.#d}`);
  }

  #evaluator(): SurfaceEvaluator {
    const g = this.#g;
    const noise = this.#noise;
    return {
      derivativeInto: (u, v, du, dv, out) => bicubicInto(g, 3, u, v, du, dv, out),
      inward: (u, v, step) => {
        step[0] = u < 0.5 ? 1 : -1;
        step[1] = v < 0.5 ? 1 : -1;
        return noise;
      },
    };
  }
}
