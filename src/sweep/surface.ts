/**
 * The tensor-product Hermite surface through a grid of points, with the library's tangent rules in u and in v: a
 * C1 (or, with the natural rule, C2) piecewise bicubic Hermite surface, one Ferguson–Coons patch per grid cell.
 *
 * For a grid P_ij (i along u, j along v) with knots u_i, v_j: the u-tangents are the rule applied to each column
 * (P_0j, P_1j, …), the v-tangents the rule applied to each row, and the twists ∂²S/∂u∂v the u-rule applied to the
 * v-tangents (de Boor's construction). For linear rules (catmull-rom, cardinal, kochanek-bartels, finite-difference,
 * natural) applying the v-rule to the u-tangents gives the same twists, and with `'natural'` the surface is the
 * bicubic spline interpolant of de Boor (C2). Patch (a, b) is the bicubic Hermite patch on [u_a, u_{a+1}] ×
 * [v_b, v_{b+1}] with local parameters s = (u − u_a)/h_u, t = (v − v_b)/h_v and geometry scaled by h_u, h_v and
 * h_u·h_v (TechNote eq. [4] in each direction); the outgoing tangent of a knot starts a patch, the incoming one ends
 * the previous patch.
 * @see C. de Boor, "Bicubic spline interpolation", J. Math. Phys. 41, 1962; Farin, *Curves and Surfaces for CAGD*,
 *   §16.3.
 * @module
 */

import { arrayLike, checkOrder, describe, finiteNumber, knownKeys, outVector } from '../base/validate.ts';
import { locateInKnots } from '../core/spline-data.ts';
import type { TangentMethod } from '../tangents/index.ts';
import { type InterpolateOptions, interpolateData } from '../tangents/interpolate.ts';
import type { Mesh } from './mesh.ts';
import { readWeld } from './mesh.ts';
import { bicubicInto, geometryScale, HermitePatch } from './patch.ts';
import { type SurfaceEvaluator, surfaceNormal, tessellateSurface } from './surface-mesh.ts';
import { DERIVATIVE_NOISE } from './vector.ts';

/** The tangent rule and knots of one parameter direction of a {@link HermiteSurface}. */
export interface SurfaceDirectionOptions {
  /** The tangent rule; default `'catmull-rom'` (or the surface's `method`). */
  readonly method?: TangentMethod;
  /** Strictly increasing knots, one per grid line (one more when closed); default 0, 1, 2, …. */
  readonly knots?: ArrayLike<number>;
  /** Whether the last grid line joins back to the first. */
  readonly closed?: boolean;
  /** Cardinal / Kochanek–Bartels parameters, one number or one per grid line of this direction. */
  readonly tension?: number | ArrayLike<number>;
  /** Kochanek–Bartels continuity. */
  readonly continuity?: number | ArrayLike<number>;
  /** Kochanek–Bartels bias. */
  readonly bias?: number | ArrayLike<number>;
  /** End condition of an open direction: `'natural'` (default) or `'not-a-knot'` (natural method). */
  readonly ends?: 'natural' | 'not-a-knot';
}

/** Options of {@link HermiteSurface.interpolate}. */
export interface HermiteSurfaceOptions {
  /** The tangent rule of both directions unless `u.method` / `v.method` say otherwise; default `'catmull-rom'`. */
  readonly method?: TangentMethod;
  /** Options of the u direction (along the first index of the grid). */
  readonly u?: SurfaceDirectionOptions;
  /** Options of the v direction (along the second index). */
  readonly v?: SurfaceDirectionOptions;
}

/** Options of {@link HermiteSurface.tessellate}. */
export interface SurfaceTessellateOptions {
  /** Share the seam vertices of a closed direction (its uvs then jump back on the last cell row); default false. */
  readonly weld?: boolean;
}

const DIRECTION_OPTIONS = ['method', 'knots', 'closed', 'tension', 'continuity', 'bias', 'ends'];

interface Direction {
  readonly count: number;
  readonly closed: boolean;
  readonly knots: Float64Array;
  readonly options: InterpolateOptions;
}

function readDirection(value: unknown, name: string, method: TangentMethod | undefined, count: number): Direction {
  const o = (value ?? {}) as SurfaceDirectionOptions;
  if (typeof o !== 'object' || o === null) throw new TypeError(`${name} must be an object, got ${describe(value)}`);
  knownKeys(o, name, DIRECTION_OPTIONS);
  if (o.ends !== undefined && o.ends !== 'natural' && o.ends !== 'not-a-knot') {
    throw new RangeError(`${name}.ends must be 'natural' or 'not-a-knot', got ${describe(o.ends)}`);
  }
  const options = { ...o, method: o.method ?? method ?? 'catmull-rom' } as InterpolateOptions;
  // Validate once on a dummy line: counts, knots and rule options (the first real line would too), with the
  // messages naming this direction's options.
  let probe: ReturnType<typeof interpolateData>;
  try {
    probe = interpolateData(
      Array.from({ length: count }, () => [0]),
      options,
    );
  } catch (error) {
    if (error instanceof Error)
      error.message = error.message.replace(/\boptions\./g, `${name}.`).replace(/^points\b/, `${name}: grid lines`);
    throw error;
  }
  return { count, closed: probe.closed, knots: probe.knots, options: { ...options, knots: probe.knots } };
}

/**
 * A tensor-product piecewise bicubic Hermite surface S(u, v) through a grid of points (module comment), in any
 * dimension ≥ 1 (normals and meshes need 3). Immutable. At interior knot lines the patch starting there is used;
 * outside the domain an open direction extrapolates its end patches and a closed one wraps.
 * @example
 * ```ts
 * const grid = [0, 1, 2, 3].map((i) => [0, 1, 2].map((j) => [i, j, Math.sin(i) * Math.cos(j)]));
 * const s = HermiteSurface.interpolate(grid, { method: 'natural' });
 * s.point(1, 2); // Float64Array [1, 2, sin 1·cos 2]: the grid point
 * const mesh = s.tessellate(30, 20);
 * ```
 */
export class HermiteSurface {
  readonly #d: number;
  readonly #u: Direction;
  readonly #v: Direction;
  /** Geometry matrices of the patches, 16·d each, patch (a, b) at (a·cellsV + b)·16·d. */
  readonly #patches: Float64Array;
  readonly #noise: Float64Array;

  private constructor(d: number, u: Direction, v: Direction, patches: Float64Array, noise: Float64Array) {
    this.#d = d;
    this.#u = u;
    this.#v = v;
    this.#patches = patches;
    this.#noise = noise;
  }

  /**
   * The surface through `grid[i][j]` (i along u, j along v; at least 2 × 2, all points of one dimension), with the
   * tangents of each direction from its rule (module comment).
   * @throws TypeError / RangeError naming the grid index or option and the value: ragged grids, non-finite
   *   coordinates, too few lines for a rule, bad knots, unknown options, clamped ends or `alpha` (per-line chord knots
   *   would break the tensor product).
   */
  static interpolate(
    grid: ArrayLike<ArrayLike<ArrayLike<number>>>,
    options: HermiteSurfaceOptions = {},
  ): HermiteSurface {
    if (options === null || typeof options !== 'object') {
      throw new TypeError(`options must be an object, got ${describe(options)}`);
    }
    knownKeys(options, 'options', ['method', 'u', 'v']);
    const rows = arrayLike(grid, 'grid');
    const m = rows.length;
    if (m < 2) throw new RangeError(`grid must hold at least 2 rows (along u), got ${m}`);
    const first = arrayLike(rows[0], 'grid[0]');
    const n = first.length;
    if (n < 2) throw new RangeError(`grid[0] must hold at least 2 points (along v), got ${n}`);
    const d0 = arrayLike(first[0], 'grid[0][0]').length;
    if (d0 < 1) throw new RangeError('grid[0][0] must have at least 1 coordinate, got 0');
    const d = d0;
    const points = new Float64Array(m * n * d);
    for (let i = 0; i < m; i++) {
      const row = arrayLike(rows[i], `grid[${i}]`);
      if (row.length !== n) throw new RangeError(`grid[${i}] has ${row.length} points, expected ${n} like grid[0]`);
      for (let j = 0; j < n; j++) {
        const p = arrayLike(row[j], `grid[${i}][${j}]`);
        if (p.length !== d) throw new RangeError(`grid[${i}][${j}] has ${p.length} coordinates, expected ${d}`);
        for (let k = 0; k < d; k++) points[(i * n + j) * d + k] = finiteNumber(p[k], `grid[${i}][${j}][${k}]`);
      }
    }
    const u = readDirection(options.u, 'options.u', options.method, m);
    const v = readDirection(options.v, 'options.v', options.method, n);
    const at = (i: number, j: number) => (i * n + j) * d;
    const line = (source: Float64Array, fixed: number, alongU: boolean) =>
      Array.from({ length: alongU ? m : n }, (_, k) => {
        const o = alongU ? at(k, fixed) : at(fixed, k);
        return source.subarray(o, o + d);
      });
    // u-tangents per column j, v-tangents per row i (in and out), twists: the u-rule on the v-tangents.
    const uIn = new Float64Array(m * n * d);
    const uOut = new Float64Array(m * n * d);
    const vIn = new Float64Array(m * n * d);
    const vOut = new Float64Array(m * n * d);
    const twist = [0, 1, 2, 3].map(() => new Float64Array(m * n * d)); // [uSide·2 + vSide], side 0 = in, 1 = out
    const scatter = (target: Float64Array, values: Float64Array, fixed: number, alongU: boolean) => {
      const count = alongU ? m : n;
      for (let k = 0; k < count; k++) {
        target.set(values.subarray(k * d, k * d + d), alongU ? at(k, fixed) : at(fixed, k));
      }
    };
    for (let j = 0; j < n; j++) {
      const t = interpolateData(line(points, j, true), u.options).tangents;
      scatter(uIn, t.inTangents, j, true);
      scatter(uOut, t.outTangents, j, true);
    }
    for (let i = 0; i < m; i++) {
      const t = interpolateData(line(points, i, false), v.options).tangents;
      scatter(vIn, t.inTangents, i, false);
      scatter(vOut, t.outTangents, i, false);
    }
    for (const [vSide, source] of [
      [0, vIn],
      [1, vOut],
    ] as const) {
      for (let j = 0; j < n; j++) {
        const t = interpolateData(line(source, j, true), u.options).tangents;
        scatter(twist[vSide]!, t.inTangents, j, true);
        scatter(twist[2 + vSide]!, t.outTangents, j, true);
      }
    }
    const cellsU = u.closed ? m : m - 1;
    const cellsV = v.closed ? n : n - 1;
    const patches = new Float64Array(cellsU * cellsV * 16 * d);
    const noise = new Float64Array(cellsU * cellsV);
    for (let a = 0; a < cellsU; a++) {
      const hu = u.knots[a + 1]! - u.knots[a]!;
      for (let b = 0; b < cellsV; b++) {
        const hv = v.knots[b + 1]! - v.knots[b]!;
        const base = (a * cellsV + b) * 16 * d;
        for (let ci = 0; ci < 2; ci++) {
          const i = (a + ci) % m;
          for (let cj = 0; cj < 2; cj++) {
            const j = (b + cj) % n;
            const uSide = ci === 0 ? uOut : uIn;
            const vSide = cj === 0 ? vOut : vIn;
            const tw = twist[(ci === 0 ? 2 : 0) + (cj === 0 ? 1 : 0)]!;
            for (let k = 0; k < d; k++) {
              const o = at(i, j) + k;
              patches[base + (4 * ci + cj) * d + k] = points[o]!;
              patches[base + (4 * ci + 2 + cj) * d + k] = hv * vSide[o]!;
              patches[base + (4 * (2 + ci) + cj) * d + k] = hu * uSide[o]!;
              patches[base + (4 * (2 + ci) + 2 + cj) * d + k] = hu * hv * tw[o]!;
            }
          }
        }
        noise[a * cellsV + b] = DERIVATIVE_NOISE * geometryScale(patches.subarray(base, base + 16 * d));
      }
    }
    return new HermiteSurface(d, u, v, patches, noise);
  }

  /** Coordinates per point. */
  get dimension(): number {
    return this.#d;
  }

  /** A copy of the knots along u (one per grid row, one more when closed). */
  get uKnots(): Float64Array {
    return this.#u.knots.slice();
  }

  /** A copy of the knots along v. */
  get vKnots(): Float64Array {
    return this.#v.knots.slice();
  }

  /** Whether the u direction is closed (the last grid row joins the first). */
  get closedU(): boolean {
    return this.#u.closed;
  }

  /** Whether the v direction is closed. */
  get closedV(): boolean {
    return this.#v.closed;
  }

  /** The parameter rectangle [u_0, u_N, v_0, v_M]. */
  get domain(): readonly [number, number, number, number] {
    const ku = this.#u.knots;
    const kv = this.#v.knots;
    return [ku[0]!, ku[ku.length - 1]!, kv[0]!, kv[kv.length - 1]!];
  }

  #cells(): number {
    return this.#v.closed ? this.#v.count : this.#v.count - 1;
  }

  /** Writes ∂^{du+dv}S/∂u^du∂v^dv at (u, v) into out: the patch's derivative scaled by h_u^−du·h_v^−dv. */
  #into(u: number, v: number, du: number, dv: number, out: Float64Array): void {
    const a = locateInKnots(this.#u.knots, this.#u.closed, u);
    const b = locateInKnots(this.#v.knots, this.#v.closed, v);
    const d = this.#d;
    const base = (a.segment * this.#cells() + b.segment) * 16 * d;
    bicubicInto(this.#patches.subarray(base, base + 16 * d), d, a.t, b.t, du, dv, out);
    const hu = this.#u.knots[a.segment + 1]! - this.#u.knots[a.segment]!;
    const hv = this.#v.knots[b.segment + 1]! - this.#v.knots[b.segment]!;
    const factor = hu ** -du * hv ** -dv;
    if (factor !== 1) for (let k = 0; k < d; k++) out[k] = out[k]! * factor;
  }

  /** The point S(u, v). Equal to the grid point at every pair of knots (exactly, bit for bit). */
  point(u: number, v: number, out?: Float64Array): Float64Array {
    return this.derivative(u, v, 0, 0, out);
  }

  /**
   * The partial derivative ∂^{du+dv}S/∂u^du∂v^dv at (u, v), with respect to the knot parameters; orders above 3
   * are zero. At a knot line, the patch that starts there.
   * @throws RangeError for non-integer or negative orders, non-finite u or v, or a short `out`.
   */
  derivative(u: number, v: number, du = 1, dv = 0, out?: Float64Array): Float64Array {
    checkOrder(du, 'du');
    checkOrder(dv, 'dv');
    const o = outVector(out, this.#d);
    this.#into(finiteNumber(u, 'u'), finiteNumber(v, 'v'), du, dv, o);
    return o;
  }

  /**
   * The unit normal (S_u × S_v)/|S_u × S_v| at (u, v), 3-D only; degenerate points as `HermitePatch.normal`
   * (the limit from inside the cell, else the zero vector). Never NaN.
   */
  normal(u: number, v: number, out?: Float64Array): Float64Array {
    this.#three('normal');
    const o = out ?? new Float64Array(3);
    return surfaceNormal(this.#evaluator(), finiteNumber(u, 'u'), finiteNumber(v, 'v'), o);
  }

  /** Patch (a, b) of the grid as a {@link HermitePatch} in local (s, t) ∈ [0, 1]²: `patch(a, b).point(s, t)` = S. */
  patch(a: number, b: number): HermitePatch {
    const cellsU = this.#u.closed ? this.#u.count : this.#u.count - 1;
    const cellsV = this.#cells();
    if (!Number.isInteger(a) || a < 0 || a >= cellsU) throw new RangeError(`a must be in [0, ${cellsU - 1}], got ${a}`);
    if (!Number.isInteger(b) || b < 0 || b >= cellsV) throw new RangeError(`b must be in [0, ${cellsV - 1}], got ${b}`);
    const d = this.#d;
    const g = this.#patches.subarray((a * cellsV + b) * 16 * d, (a * cellsV + b + 1) * 16 * d);
    const entry = (row: number, col: number) => Array.from(g.subarray((4 * row + col) * d, (4 * row + col + 1) * d));
    const corners = (r: number, c: number) => [
      [entry(r, c), entry(r, c + 1)],
      [entry(r + 1, c), entry(r + 1, c + 1)],
    ];
    return new HermitePatch({
      points: corners(0, 0),
      vTangents: corners(0, 2),
      uTangents: corners(2, 0),
      twists: corners(2, 2),
    });
  }

  /**
   * A mesh of nu × nv cells at equal steps of u and v over the whole domain, with unit normals and uvs (the
   * fractions of the domain); triangles counter-clockwise about S_u × S_v. A closed direction's seam is duplicated
   * (u or v = 1 on it) unless `weld` is set.
   */
  tessellate(nu: number, nv: number, options: SurfaceTessellateOptions = {}): Mesh {
    this.#three('tessellate');
    knownKeys(options, 'options', ['weld']);
    const weld = readWeld(options.weld, 'options.weld');
    return tessellateSurface(this.#evaluator(), this.domain, nu, nv, [this.#u.closed, this.#v.closed], weld);
  }

  #three(what: string): void {
    if (this.#d !== 3) throw new RangeError(`${what} needs a 3-D surface, got dimension ${this.#d}`);
  }

  #evaluator(): SurfaceEvaluator {
    return {
      derivativeInto: (u, v, du, dv, out) => this.#into(u, v, du, dv, out),
      inward: (u, v, step) => {
        const a = locateInKnots(this.#u.knots, this.#u.closed, u);
        const b = locateInKnots(this.#v.knots, this.#v.closed, v);
        step[0] = (a.t < 0.5 ? 1 : -1) * (this.#u.knots[a.segment + 1]! - this.#u.knots[a.segment]!);
        step[1] = (b.t < 0.5 ? 1 : -1) * (this.#v.knots[b.segment + 1]! - this.#v.knots[b.segment]!);
        return this.#noise[a.segment * this.#cells() + b.segment]! / Math.min(Math.abs(step[0]!), Math.abs(step[1]!));
      },
    };
  }
}
