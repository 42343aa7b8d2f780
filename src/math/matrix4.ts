/**
 * Dense 4×4 matrix helpers for basis matrices. Matrices are row-major `Float64Array(16)`: entry (i, j) is `m[4i + j]`.
 * Inputs are `ArrayLike<number>` and are never modified; results go to `out` (allocated when omitted).
 * @module
 */

import { arrayLike, exactOutVector, finiteNumber } from '../base/validate.ts';

/**
 * Relative pivot threshold of {@link solve4}: a pivot with |pivot| ≤ SINGULAR_PIVOT·max|a_ij| means the matrix is
 * singular to working precision. 4·ε (ε = 2⁻⁵²) is the rounding a 4-term elimination step can leave in an exact zero.
 */
export const SINGULAR_PIVOT: number = 4 * Number.EPSILON;

function readMatrix4(m: unknown, name: string): ArrayLike<number> {
  const a = arrayLike(m, name) as ArrayLike<unknown>;
  if (a.length !== 16) throw new RangeError(`${name} must hold 16 entries (a row-major 4×4 matrix), got ${a.length}`);
  for (let i = 0; i < 16; i++) if (!Number.isFinite(a[i])) finiteNumber(a[i], `${name}[${i}]`);
  return a as ArrayLike<number>;
}

/**
 * Matrix product C = A·B, c_ij = Σ_k a_ik·b_kj.
 *
 * Accuracy: each entry is a 4-term dot product, error ≤ 4ε·Σ_k |a_ik||b_kj| (Higham, *Accuracy and Stability*, §3.1).
 * `out` may alias `a` or `b`.
 * @throws TypeError / RangeError naming the argument and index when a matrix does not hold 16 finite numbers.
 * @example
 * multiply4(HERMITE, constraintMatrix('hermite')); // ≈ identity
 */
export function multiply4(a: ArrayLike<number>, b: ArrayLike<number>, out?: Float64Array): Float64Array {
  readMatrix4(a, 'a');
  readMatrix4(b, 'b');
  const c = exactOutVector(out, 16);
  const t = new Float64Array(16);
  for (let i = 0; i < 4; i++) {
    for (let j = 0; j < 4; j++) {
      t[4 * i + j] =
        a[4 * i]! * b[j]! + a[4 * i + 1]! * b[4 + j]! + a[4 * i + 2]! * b[8 + j]! + a[4 * i + 3]! * b[12 + j]!;
    }
  }
  c.set(t);
  return c;
}

/**
 * Solves A·X = B for the 4×4 matrix X by Gauss–Jordan elimination with partial (row) pivoting on the augmented
 * matrix [A | B]. Cheaper and more accurate than forming A⁻¹ and multiplying.
 *
 * Accuracy: backward stable in practice; the forward error is about cond(A)·ε. Exact for the small-integer basis
 * matrices only up to the rounding of non-dyadic entries (1/3, 1/6).
 * Degenerate input: a singular A (a pivot ≤ {@link SINGULAR_PIVOT}·max|a_ij|) throws a RangeError.
 * @see G. H. Golub, C. F. Van Loan, *Matrix Computations*, 4th ed., §3.4 (pivoting).
 * @example
 * solve4(BEZIER, HERMITE); // the Hermite → Bézier conversion matrix
 */
export function solve4(a: ArrayLike<number>, b: ArrayLike<number>, out?: Float64Array): Float64Array {
  readMatrix4(a, 'a');
  readMatrix4(b, 'b');
  const x = exactOutVector(out, 16);
  // Augmented 4×8 working matrix, row-major.
  const w = new Float64Array(32);
  let scale = 0;
  for (let i = 0; i < 4; i++) {
    for (let j = 0; j < 4; j++) {
      w[8 * i + j] = a[4 * i + j]!;
      w[8 * i + 4 + j] = b[4 * i + j]!;
      scale = Math.max(scale, Math.abs(a[4 * i + j]!));
    }
  }
  for (let col = 0; col < 4; col++) {
    let pivotRow = col;
    for (let r = col + 1; r < 4; r++) if (Math.abs(w[8 * r + col]!) > Math.abs(w[8 * pivotRow + col]!)) pivotRow = r;
    const pivot = w[8 * pivotRow + col]!;
    if (!(Math.abs(pivot) > SINGULAR_PIVOT * scale)) {
      throw new RangeError(`a is singular: no pivot in column ${col} (largest |entry| ${Math.abs(pivot)})`);
    }
    if (pivotRow !== col) {
      for (let j = 0; j < 8; j++) {
        const tmp = w[8 * col + j]!;
        w[8 * col + j] = w[8 * pivotRow + j]!;
        w[8 * pivotRow + j] = tmp;
      }
    }
    for (let j = 0; j < 8; j++) w[8 * col + j] = w[8 * col + j]! / pivot;
    for (let r = 0; r < 4; r++) {
      const f = w[8 * r + col]!;
      if (r === col || f === 0) continue;
      for (let j = 0; j < 8; j++) w[8 * r + j] = w[8 * r + j]! - f * w[8 * col + j]!;
    }
  }
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) x[4 * i + j] = w[8 * i + 4 + j]!;
  return x;
}

/** The 4×4 identity, I_ij = [i = j]. A fresh array each call. @example identity4()[5] === 1 */
export function identity4(): Float64Array {
  const m = new Float64Array(16);
  m[0] = m[5] = m[10] = m[15] = 1;
  return m;
}

/**
 * Inverse A⁻¹ by Gauss–Jordan elimination with partial pivoting: {@link solve4}(A, I).
 *
 * Accuracy: about cond(A)·ε relative. Degenerate input: a singular A throws a RangeError.
 * @example
 * invert4(constraintMatrix('hermite')); // equals HERMITE
 */
export function invert4(a: ArrayLike<number>, out?: Float64Array): Float64Array {
  return solve4(a, identity4(), out);
}
