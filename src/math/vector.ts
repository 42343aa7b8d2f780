/**
 * Small vector helpers over flat `Float64Array`s with offsets: dot and cross products, norms, normalization. Pure
 * arithmetic on numbers, shared by measurements, continuity, flattening, frames and sweeps.
 * @module
 */

/**
 * Dot product of the 3-vectors at a[i] and b[j]: a_x·b_x + a_y·b_y + a_z·b_z, summed in that order.
 * @example
 * ```ts
 * dot3([1, 2, 3], 0, [4, 5, 6], 0); // 32
 * ```
 */
export function dot3(a: ArrayLike<number>, i: number, b: ArrayLike<number>, j: number): number {
  return a[i]! * b[j]! + a[i + 1]! * b[j + 1]! + a[i + 2]! * b[j + 2]!;
}

/**
 * Euclidean norm of the 3-vector at a[i], by `Math.hypot`: it neither overflows nor underflows.
 * @example
 * ```ts
 * norm3([2, 3, 6]); // 7
 * ```
 */
export function norm3(a: ArrayLike<number>, i = 0): number {
  return Math.hypot(a[i]!, a[i + 1]!, a[i + 2]!);
}

/**
 * out[o..o+3) = a[i..] × b[j..] = (a_y·b_z − a_z·b_y, a_z·b_x − a_x·b_z, a_x·b_y − a_y·b_x); `out` may alias an
 * input (the inputs are read first).
 * @example
 * ```ts
 * cross3(new Float64Array(3), 0, [1, 0, 0], 0, [0, 1, 0], 0); // [0, 0, 1]
 * ```
 */
export function cross3(
  out: Float64Array,
  o: number,
  a: ArrayLike<number>,
  i: number,
  b: ArrayLike<number>,
  j: number,
): Float64Array {
  const ax = a[i]!;
  const ay = a[i + 1]!;
  const az = a[i + 2]!;
  const bx = b[j]!;
  const by = b[j + 1]!;
  const bz = b[j + 2]!;
  out[o] = ay * bz - az * by;
  out[o + 1] = az * bx - ax * bz;
  out[o + 2] = ax * by - ay * bx;
  return out;
}

/**
 * Scales the 3-vector at v[i] to unit length in place (each coordinate divided by {@link norm3}) and returns its
 * former norm. A zero or non-finite norm leaves the vector unchanged.
 * @example
 * ```ts
 * const v = Float64Array.of(0, 3, 4);
 * normalize3(v); // 5, and v = [0, 0.6, 0.8]
 * ```
 */
export function normalize3(v: Float64Array, i = 0): number {
  const n = norm3(v, i);
  if (n > 0 && Number.isFinite(n)) {
    v[i] = v[i]! / n;
    v[i + 1] = v[i + 1]! / n;
    v[i + 2] = v[i + 2]! / n;
  }
  return n;
}

/**
 * The unit vector orthogonal to the unit 3-vector `t` (at t[i]) from the coordinate axis least aligned with it
 * (smallest |t_k|, the lowest k on ties), Gram–Schmidt orthogonalized: e_k − (e_k·t)t, normalized. Since |t_k| ≤ 1/√3
 * for that axis, the projection has length ≥ √(2/3): the rule is always well conditioned. Written to out[o..o+3).
 * @example
 * ```ts
 * leastAlignedNormal(new Float64Array(3), 0, [0, 0, 1], 0); // [1, 0, 0]
 * ```
 */
export function leastAlignedNormal(out: Float64Array, o: number, t: ArrayLike<number>, i: number): Float64Array {
  let k = 0;
  if (Math.abs(t[i + 1]!) < Math.abs(t[i + k]!)) k = 1;
  if (Math.abs(t[i + 2]!) < Math.abs(t[i + k]!)) k = 2;
  const along = t[i + k]!;
  for (let c = 0; c < 3; c++) out[o + c] = (c === k ? 1 : 0) - along * t[i + c]!;
  normalize3(out, o);
  return out;
}

/**
 * Euclidean norm of the d-vector at v[offset], without overflow or underflow: with m = max_k |v_k|,
 * |v| = m·√(Σ_k (v_k/m)²) (0 for the zero vector). Any dimension d ≥ 1; accurate to a few ε relative.
 * @example
 * ```ts
 * norm(Float64Array.of(3e200, 4e200), 0, 2); // ≈ 5e200 (the plain sum of squares would overflow)
 * ```
 */
export function norm(v: ArrayLike<number>, offset: number, d: number): number {
  let m = 0;
  for (let k = 0; k < d; k++) m = Math.max(m, Math.abs(v[offset + k]!));
  if (m === 0) return 0;
  let sum = 0;
  for (let k = 0; k < d; k++) {
    const x = v[offset + k]! / m;
    sum += x * x;
  }
  return m * Math.sqrt(sum);
}

/**
 * Euclidean norm of the d-vector at v[offset] by the plain formula √(Σ_k v_k²), summed in order: one rounding per
 * operation, no scaling, so it overflows to ∞ above about 1e154 and underflows below about 1e−154 (use {@link norm}
 * there). For tangents and tolerances of everyday size, where its cost matters more than that range.
 * @example
 * ```ts
 * sumSquaresNorm([0, 3, 4], 1, 2); // 5
 * ```
 */
export function sumSquaresNorm(v: ArrayLike<number>, offset: number, d: number): number {
  let s = 0;
  for (let k = 0; k < d; k++) s += v[offset + k]! ** 2;
  return Math.sqrt(s);
}

/**
 * √(a² + b²): the plain formula, several times faster than `Math.hypot`, with `Math.hypot` as the fallback when the
 * squares overflow or underflow (|a|, |b| beyond about 1e±154), so the result is always right (to 1 ulp of the plain
 * formula, the correctly scaled value outside its range).
 * @example
 * ```ts
 * hypot2(3, 4); // 5
 * hypot2(3e200, 4e200); // ≈ 5e200, by Math.hypot
 * ```
 */
export function hypot2(a: number, b: number): number {
  const r = Math.sqrt(a * a + b * b);
  return r < Number.POSITIVE_INFINITY && (r > 1e-150 || (a === 0 && b === 0)) ? r : Math.hypot(a, b);
}
