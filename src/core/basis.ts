/**
 * Cubic basis matrices, blending functions and exact conversion between bases.
 *
 * Convention (Jim Armstrong, TechNote "Hermite Curves", eq [5]): a cubic segment is x(t) = [t³ t² t 1]·M·g, t ∈ [0, 1],
 * where M is a 4×4 basis matrix (row-major, row 0 multiplies t³) and g the four control values of the basis.
 * Geometry is flat: control i, coordinate k is `g[i·dimension + k]`. Power coefficients are coordinate-major:
 * `c[4k + j]` is the coefficient of t^(3−j) of coordinate k.
 *
 * The exported matrices are plain `Float64Array`s typed as {@link BasisMatrix}: **do not mutate them** (typed arrays
 * cannot be frozen). Conversions recognise the four standard bases by content, not identity, so a copy works as well.
 * @module
 */

import { arrayLike, describe, exactOutVector, finiteNumber, oneOf } from '../base/validate.ts';
import { SINGULAR_PIVOT, solve4 } from '../math/matrix4.ts';

/** A cubic basis matrix M: 16 numbers, row-major, row 0 multiplies t³. Treat as immutable. */
export type BasisMatrix = Readonly<Float64Array>;

/** The bases with a closed-form constraint matrix, see {@link constraintMatrix}. */
export type BasisName = 'hermite' | 'bezier' | 'catmull-rom' | 'b-spline' | 'cardinal';

const BASIS_NAMES: readonly BasisName[] = ['hermite', 'bezier', 'catmull-rom', 'b-spline', 'cardinal'];

/** M = num/den and M⁻¹ = inv/invDen with small integers, so conversions between them round once per entry. */
interface ExactBasis {
  readonly num: readonly number[];
  readonly den: number;
  readonly inv: readonly number[];
  readonly invDen: number;
}

// Each `inv` is the constraint matrix of constraintMatrix() times invDen; the tests check both against Gauss–Jordan.
const EXACT: readonly ExactBasis[] = [
  {
    num: [2, -2, 1, 1, -3, 3, -2, -1, 0, 0, 1, 0, 1, 0, 0, 0],
    den: 1,
    inv: [0, 0, 0, 1, 1, 1, 1, 1, 0, 0, 1, 0, 3, 2, 1, 0],
    invDen: 1,
  },
  {
    num: [-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0],
    den: 1,
    inv: [0, 0, 0, 3, 0, 0, 1, 3, 0, 1, 2, 3, 3, 3, 3, 3],
    invDen: 3,
  },
  {
    num: [-1, 3, -3, 1, 2, -5, 4, -1, -1, 0, 1, 0, 0, 2, 0, 0],
    den: 2,
    inv: [1, 1, -1, 1, 0, 0, 0, 1, 1, 1, 1, 1, 6, 4, 2, 1],
    invDen: 1,
  },
  {
    num: [-1, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0],
    den: 6,
    inv: [0, 2, -3, 3, 0, -1, 0, 3, 0, 2, 3, 3, 18, 11, 6, 3],
    invDen: 3,
  },
];

const ratio = (e: ExactBasis): Float64Array => Float64Array.from(e.num, (v) => v / e.den);

/**
 * The Hermite basis matrix, g = [P0 P1 R0 R1] (end points, then end derivatives dx/dt):
 * M = [[2,−2,1,1],[−3,3,−2,−1],[0,0,1,0],[1,0,0,0]] = A⁻¹ with A the constraint matrix x(0), x(1), x′(0), x′(1).
 * @see Armstrong, TechNote "Hermite Curves", eq [5]; docs/formulas.md F1. Exact (integer entries). Do not mutate.
 * @example blend(HERMITE, 0.5); // [0.5, 0.5, 0.125, −0.125]
 */
export const HERMITE: BasisMatrix = ratio(EXACT[0]!);

/**
 * The cubic Bézier (Bernstein) basis matrix, g = [B0 B1 B2 B3]:
 * M = [[−1,3,−3,1],[3,−6,3,0],[−3,3,0,0],[1,0,0,0]], so [t³ t² t 1]·M = [(1−t)³, 3t(1−t)², 3t²(1−t), t³].
 * @see docs/formulas.md F2 (the Bernstein form of a cubic). Exact. Do not mutate.
 * @example blend(BEZIER, 0.5); // [0.125, 0.375, 0.375, 0.125]
 */
export const BEZIER: BasisMatrix = ratio(EXACT[1]!);

/**
 * The uniform Catmull–Rom basis matrix, g = [P−1 P0 P1 P2], the curve runs from P0 to P1 with x′(0) = (P1 − P−1)/2,
 * x′(1) = (P2 − P0)/2: M = ½[[−1,3,−3,1],[2,−5,4,−1],[−1,0,1,0],[0,2,0,0]] = {@link cardinal}(0).
 * @see docs/formulas.md F5 (uniform case). Exact (dyadic entries). Do not mutate.
 * @example blend(CATMULL_ROM, 0); // [0, 1, 0, 0]
 */
export const CATMULL_ROM: BasisMatrix = ratio(EXACT[2]!);

/**
 * The uniform cubic B-spline basis matrix, g = [P−1 P0 P1 P2] (approximating, C2 across segments):
 * M = ⅙[[−1,3,−3,1],[3,−6,3,0],[−3,0,3,0],[1,4,1,0]].
 * @see Foley, van Dam et al., *Computer Graphics*, §11.2.3 (uniform B-splines). Entries k/6 correctly rounded.
 * Do not mutate.
 * @example blend(B_SPLINE, 0); // [1/6, 2/3, 1/6, 0]
 */
export const B_SPLINE: BasisMatrix = ratio(EXACT[3]!);

/**
 * The cardinal basis matrix, g = [P−1 P0 P1 P2], tangents x′(0) = s(P1 − P−1), x′(1) = s(P2 − P0), s = (1 − τ)/2:
 * M = HERMITE·K = [[−s,2−s,s−2,s],[2s,s−3,3−2s,−s],[−s,0,s,0],[0,1,0,0]].
 * τ = 0 is Catmull–Rom (bit-for-bit {@link CATMULL_ROM}), τ = 1 gives zero tangents (M is then singular: no basis can
 * be converted *to* it). Any finite τ is accepted; τ > 1 reverses the tangents.
 * @see docs/formulas.md F8 (the tension convention, as d3-shape and Kochanek–Bartels); docs/design.md §3.
 * @param tension τ, dimensionless.
 * @throws TypeError / RangeError naming `tension` when it is not a finite number.
 * @example cardinal(0.5); // tangents ¼(P1 − P−1)
 */
export function cardinal(tension: number): Float64Array {
  const s = (1 - finiteNumber(tension, 'tension')) / 2;
  return Float64Array.of(-s, 2 - s, s - 2, s, 2 * s, s - 3, 3 - 2 * s, -s, -s, 0, s, 0, 0, 1, 0, 0);
}

const valueRow = (t: number) => [t * t * t, t * t, t, 1];
const derivativeRow = (t: number) => [3 * t * t, 2 * t, 1, 0];
// Polar form (blossom) of the monomials t³, t², t, 1 at (u, v, w).
const blossomRow = (u: number, v: number, w: number) => [u * v * w, (u * v + u * w + v * w) / 3, (u + v + w) / 3, 1];

/**
 * The constraint matrix A of a basis: row i, applied to the power coefficients c = [c3 c2 c1 c0] of a cubic x(t),
 * gives control value g_i, so g = A·c and, since c = M·g, M = A⁻¹.
 * - `hermite`: rows x(0), x(1), x′(0), x′(1) = [0 0 0 1], [1 1 1 1], [0 0 1 0], [3 2 1 0] (TechNote eq [5] derivation).
 * - `bezier`: Bernstein identities t^k = Σ_i C(i,k)/C(3,k)·B_i³(t), i.e. the blossom at (0,0,0), (0,0,1), (0,1,1), (1,1,1).
 * - `b-spline`: the blossom at the uniform knot triples (−2,−1,0), (−1,0,1), (0,1,2), (1,2,3) (de Boor–Ramshaw).
 * - `catmull-rom` / `cardinal`: interpolation x(0) = P0, x(1) = P1 and tangents x′(0) = s(P1 − P−1),
 *   x′(1) = s(P2 − P0) solved for g: P−1 = x(1) − x′(0)/s, P2 = x(0) + x′(1)/s (s = ½ for Catmull–Rom).
 * The blossom of c3t³ + c2t² + c1t + c0 at (u,v,w) is c3·uvw + c2·(uv+uw+vw)/3 + c1·(u+v+w)/3 + c0.
 * @param tension τ for `cardinal` only (s = (1 − τ)/2); τ = 1 throws, since zero tangents do not determine P−1, P2.
 * @see L. Ramshaw, "Blossoms are polar forms", CAGD 6 (1989); Armstrong, TechNote "Hermite Curves", eq [5].
 * Accuracy: entries are exact or a correctly rounded k/3.
 * @example invert4(constraintMatrix('bezier')); // ≈ BEZIER to 1e-15
 */
export function constraintMatrix(name: BasisName, tension = 0): Float64Array {
  let rows: number[][];
  switch (oneOf(name, 'name', BASIS_NAMES)) {
    case 'hermite':
      rows = [valueRow(0), valueRow(1), derivativeRow(0), derivativeRow(1)];
      break;
    case 'bezier':
      rows = [blossomRow(0, 0, 0), blossomRow(0, 0, 1), blossomRow(0, 1, 1), blossomRow(1, 1, 1)];
      break;
    case 'b-spline':
      rows = [blossomRow(-2, -1, 0), blossomRow(-1, 0, 1), blossomRow(0, 1, 2), blossomRow(1, 2, 3)];
      break;
    default: {
      const s = name === 'catmull-rom' ? 0.5 : (1 - finiteNumber(tension, 'tension')) / 2;
      if (s === 0) throw new RangeError('tension must not be 1 for a constraint matrix: zero tangents lose P−1 and P2');
      const [x0, x1, d0, d1] = [valueRow(0), valueRow(1), derivativeRow(0), derivativeRow(1)];
      rows = [x1.map((v, j) => v - d0[j]! / s), x0, x1, x0.map((v, j) => v + d1[j]! / s)];
    }
  }
  return Float64Array.from(rows.flat());
}

/** @internal Validates a basis matrix argument: 16 finite numbers. */
export function checkMatrix(m: unknown, name: string): ArrayLike<number> {
  const a = arrayLike(m, name) as ArrayLike<unknown>;
  if (a.length !== 16) throw new RangeError(`${name} must hold 16 entries (a row-major 4×4 matrix), got ${a.length}`);
  for (let i = 0; i < 16; i++) if (!Number.isFinite(a[i])) finiteNumber(a[i], `${name}[${i}]`);
  return a as ArrayLike<number>;
}

/** @internal Validates `dimension`: an integer ≥ 1. */
export function checkDimension(dimension: unknown, name = 'dimension'): number {
  const d = finiteNumber(dimension, name);
  if (!Number.isInteger(d) || d < 1) throw new RangeError(`${name} must be an integer ≥ 1, got ${describe(d)}`);
  return d;
}

/** @internal Validates the derivative order of a cubic: an integer in 0..3 (TypeError for a non-number). */
export function checkCubicOrder(order: unknown, name = 'order'): number {
  const n = finiteNumber(order, name);
  if (!Number.isInteger(n) || n < 0 || n > 3)
    throw new RangeError(`${name} must be an integer in 0..3, got ${describe(n)}`);
  return n;
}

/** @internal Checks that flat geometry holds `count·dimension` finite numbers. */
export function checkFlat(g: unknown, count: number, dimension: number, name = 'g'): ArrayLike<number> {
  const a = arrayLike(g, name) as ArrayLike<unknown>;
  if (a.length !== count * dimension) {
    throw new RangeError(
      `${name} must hold ${count}·dimension = ${count * dimension} numbers for dimension ${dimension}, got ${a.length}`,
    );
  }
  // Number.isFinite is false for non-numbers too; the message is built only on failure.
  for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i])) finiteNumber(a[i], `${name}[${i}]`);
  return a as ArrayLike<number>;
}

/** [t³ t² t 1] differentiated `order` times. */
function monomials(t: number, order: number): [number, number, number, number] {
  if (order === 0) return [t * t * t, t * t, t, 1];
  if (order === 1) return [3 * t * t, 2 * t, 1, 0];
  return order === 2 ? [6 * t, 2, 0, 0] : [6, 0, 0, 0];
}

/**
 * The four blending functions of a basis at t, b_j(t) = Σ_i T_i·M_ij with T = [t³ t² t 1], or their `order`-th
 * derivative d^n b_j/dt^n (T differentiated). For HERMITE these are the TechNote's eq [4] functions
 * b1 = 2t³−3t²+1, b2 = −2t³+3t², b3 = t³−2t²+t, b4 = t³−t².
 * @param t any finite number (extrapolates outside [0, 1]). @param order 0..3.
 * Accuracy: each value is a 4-term dot product, error ≤ 4ε·Σ_i |T_i||M_ij|.
 * @see Armstrong, TechNote "Hermite Curves", eqs [4]–[5].
 * @throws TypeError / RangeError naming `M`, `t`, `order` or `out`.
 * @example blend(HERMITE, 0.5, undefined, 1); // [−1.5, 1.5, −0.25, −0.25]
 */
export function blend(M: ArrayLike<number>, t: number, out?: Float64Array, order = 0): Float64Array {
  checkMatrix(M, 'M');
  finiteNumber(t, 't');
  const [a, b, c, d] = monomials(t, checkCubicOrder(order));
  const o = exactOutVector(out, 4);
  for (let j = 0; j < 4; j++) o[j] = a * M[j]! + b * M[4 + j]! + c * M[8 + j]! + d * M[12 + j]!;
  return o;
}

function findExact(m: ArrayLike<number>): ExactBasis | undefined {
  return EXACT.find((e) => e.num.every((v, i) => m[i] === v / e.den));
}

/**
 * The matrix C that converts control values between bases: g_to = C·g_from with C = M_to⁻¹·M_from, because
 * [t³ t² t 1]·M_from·g_from = [t³ t² t 1]·M_to·g_to for all t iff M_to·g_to = M_from·g_from.
 * Between the four standard bases (recognised by content) C is formed from integer matrices and rounded once per
 * entry (exact up to that rounding); with `to` standard, C = A_to·M_from; otherwise C solves M_to·C = M_from by
 * Gauss–Jordan with partial pivoting (error ≈ cond(M_to)·ε).
 * Degenerate input: a singular `to` (e.g. cardinal(1)) throws a RangeError; a singular `from` is fine.
 * @example basisConversionMatrix(HERMITE, BEZIER); // [[1,0,0,0],[1,0,⅓,0],[0,1,0,−⅓],[0,1,0,0]]
 */
export function basisConversionMatrix(
  from: ArrayLike<number>,
  to: ArrayLike<number>,
  out?: Float64Array,
): Float64Array {
  checkMatrix(from, 'from');
  checkMatrix(to, 'to');
  const c = exactOutVector(out, 16);
  const eTo = findExact(to);
  if (!eTo) {
    try {
      return solve4(to, from, c);
    } catch (error) {
      throw new RangeError(`to is singular (pivot ≤ ${SINGULAR_PIVOT}·max|M|): no geometry converts into it`, {
        cause: error,
      });
    }
  }
  const eFrom = findExact(from);
  const num = eFrom ? eFrom.num : from;
  const den = eTo.invDen * (eFrom ? eFrom.den : 1);
  for (let i = 0; i < 4; i++) {
    for (let j = 0; j < 4; j++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += eTo.inv[4 * i + k]! * num[4 * k + j]!;
      c[4 * i + j] = sum / den;
    }
  }
  return c;
}

/**
 * Converts the four control values of a cubic from one basis to another: g_to = M_to⁻¹·M_from·g_from (see
 * {@link basisConversionMatrix}), so the curve [t³ t² t 1]·M·g is unchanged. Examples: Hermite [P0 P1 R0 R1] ⇄ Bézier
 * [P0, P0+R0/3, P1−R1/3, P1]; uniform B-spline [P−1..P2] → Bézier [(P−1+4P0+P1)/6, (2P0+P1)/3, (P0+2P1)/3, (P0+4P1+P2)/6].
 * @param g four points (`ArrayLike<ArrayLike<number>>`) or flat, 4·dimension numbers, control-major.
 * Accuracy: each output coordinate is a 4-term dot product, error ≤ ~6ε·Σ_j |C_ij||g_j|.
 * @throws TypeError / RangeError naming `g[i][k]` / `g[i]`, `dimension` or `out`; RangeError for a singular `to`.
 * @example convertBasis(HERMITE, BEZIER, [[0, 0], [1, 0], [3, 3], [3, -3]], 2); // [0,0, 1,1, 0,1, 1,0]
 */
export function convertBasis(
  from: ArrayLike<number>,
  to: ArrayLike<number>,
  g: ArrayLike<ArrayLike<number>> | ArrayLike<number>,
  dimension: number,
  out?: Float64Array,
): Float64Array {
  const dim = checkDimension(dimension);
  const flat = readControls(g, dim);
  const c = basisConversionMatrix(from, to);
  const o = exactOutVector(out, 4 * dim);
  for (let k = 0; k < dim; k++) {
    const g0 = flat[k]!;
    const g1 = flat[dim + k]!;
    const g2 = flat[2 * dim + k]!;
    const g3 = flat[3 * dim + k]!;
    for (let i = 0; i < 4; i++)
      o[i * dim + k] = c[4 * i]! * g0 + c[4 * i + 1]! * g1 + c[4 * i + 2]! * g2 + c[4 * i + 3]! * g3;
  }
  return o;
}

function readControls(g: unknown, dim: number): ArrayLike<number> {
  const list = arrayLike(g, 'g');
  if (list.length !== 4 || typeof list[0] === 'number' || list[0] === undefined) return checkFlat(list, 4, dim);
  const flat = new Float64Array(4 * dim);
  for (let i = 0; i < 4; i++) {
    const p = arrayLike(list[i], `g[${i}]`);
    if (p.length !== dim) throw new RangeError(`g[${i}] has ${p.length} coordinates, expected dimension = ${dim}`);
    for (let k = 0; k < dim; k++) flat[i * dim + k] = finiteNumber(p[k], `g[${i}][${k}]`);
  }
  return flat;
}

/**
 * Power (monomial) coefficients of x(t) = [t³ t² t 1]·M·g: c = M·g per coordinate, laid out coordinate-major,
 * `out[4k + j]` = coefficient of t^(3−j) of coordinate k (4·dimension numbers).
 * Accuracy: 4-term dot products, error ≤ 4ε·Σ_i |M_ji||g_i| per coefficient.
 * @see Armstrong, TechNote "Hermite Curves", eq [5].
 * @example powerCoefficients(HERMITE, [0, 1, 0, 3], 1); // [1, 0, 0, 0], i.e. x(t) = t³
 */
export function powerCoefficients(
  M: ArrayLike<number>,
  g: ArrayLike<number>,
  dimension: number,
  out?: Float64Array,
): Float64Array {
  checkMatrix(M, 'M');
  const dim = checkDimension(dimension);
  checkFlat(g, 4, dim);
  const o = exactOutVector(out, 4 * dim);
  for (let k = 0; k < dim; k++) {
    const g0 = g[k]!;
    const g1 = g[dim + k]!;
    const g2 = g[2 * dim + k]!;
    const g3 = g[3 * dim + k]!;
    for (let j = 0; j < 4; j++)
      o[4 * k + j] = M[4 * j]! * g0 + M[4 * j + 1]! * g1 + M[4 * j + 2]! * g2 + M[4 * j + 3]! * g3;
  }
  return o;
}

/**
 * Evaluates power coefficients (layout of {@link powerCoefficients}) by Horner's rule: x(t) = ((c3·t + c2)·t + c1)·t + c0.
 * Accuracy: |error| ≤ γ₆·Σ_j |c_j||t|^j (γ₆ ≈ 6ε; Higham §5.1). The fast path for repeated evaluation.
 * @throws TypeError / RangeError naming `c`, `dimension`, `t` or `out`.
 * @example powerPoint([1, 0, 0, 0], 1, 0.5); // [0.125]
 */
export function powerPoint(c: ArrayLike<number>, dimension: number, t: number, out?: Float64Array): Float64Array {
  return powerDerivative(c, dimension, t, 0, out);
}

/**
 * The `order`-th derivative (0..3) of a power-form cubic by Horner's rule on the differentiated coefficients:
 * x′ = (3c3·t + 2c2)·t + c1, x″ = 6c3·t + 2c2, x‴ = 6c3.
 * @throws TypeError / RangeError naming `c`, `dimension`, `t`, `order` or `out`.
 * @example powerDerivative([1, 0, 0, 0], 1, 0.5, 2); // [3]
 */
export function powerDerivative(
  c: ArrayLike<number>,
  dimension: number,
  t: number,
  order: number,
  out?: Float64Array,
): Float64Array {
  const dim = checkDimension(dimension);
  // A Float64Array holds numbers only: its non-finite entries are caught on the result, keeping the hot path short.
  const lazy = c instanceof Float64Array;
  if (!lazy) checkFlat(c, 4, dim, 'c');
  else if (c.length !== 4 * dim) throw new RangeError(`c must hold 4·dimension = ${4 * dim} numbers, got ${c.length}`);
  finiteNumber(t, 't');
  const n = checkCubicOrder(order);
  const o = exactOutVector(out, dim);
  for (let k = 0; k < dim; k++) {
    const c3 = c[4 * k]!;
    const c2 = c[4 * k + 1]!;
    const c1 = c[4 * k + 2]!;
    if (n === 0) o[k] = ((c3 * t + c2) * t + c1) * t + c[4 * k + 3]!;
    else if (n === 1) o[k] = (3 * c3 * t + 2 * c2) * t + c1;
    else o[k] = n === 2 ? 6 * c3 * t + 2 * c2 : 6 * c3;
    if (lazy && !Number.isFinite(o[k])) {
      checkFlat(c, 4, dim, 'c');
      throw new RangeError(`powerDerivative is ${o[k]} (overflow): the coefficients are too large`);
    }
  }
  return o;
}
