/**
 * Closeness assertions with a mandatory, explicit tolerance. A failure prints expected, actual and the difference.
 * The check passes when |actual − expected| ≤ abs + rel·|expected| for every component.
 */

/** Tolerance: `abs` in the units of the values, `rel` relative to |expected|. At least one must be given. */
export interface Tolerance {
  readonly abs?: number;
  readonly rel?: number;
}

function bound(expected: number, tol: Tolerance): number {
  if (tol.abs === undefined && tol.rel === undefined) throw new Error('assertClose needs an explicit tolerance');
  return (tol.abs ?? 0) + (tol.rel ?? 0) * Math.abs(expected);
}

/** Asserts two numbers are within tolerance. */
export function assertClose(actual: number, expected: number, tol: Tolerance, what = 'value'): void {
  const diff = Math.abs(actual - expected);
  if (!(diff <= bound(expected, tol))) {
    throw new Error(
      `${what}: expected ${expected}, got ${actual}, |diff| = ${diff.toExponential(3)} > ${bound(expected, tol).toExponential(3)} (abs ${tol.abs ?? 0}, rel ${tol.rel ?? 0})`,
    );
  }
}

/** Asserts two vectors have the same length and are componentwise within tolerance. */
export function assertVectorClose(
  actual: ArrayLike<number>,
  expected: ArrayLike<number>,
  tol: Tolerance,
  what = 'vector',
): void {
  if (actual.length !== expected.length) {
    throw new Error(`${what}: expected length ${expected.length}, got ${actual.length}`);
  }
  for (let i = 0; i < expected.length; i++) assertClose(actual[i]!, expected[i]!, tol, `${what}[${i}]`);
}

/** What `f` throws, or undefined when it returns (for checking an error's class, message and fields at once). */
export function thrown(f: () => unknown): unknown {
  try {
    f();
  } catch (error) {
    return error;
  }
  return undefined;
}

/** Largest componentwise |a − b|. */
export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < Math.max(a.length, b.length); i++)
    m = Math.max(m, Math.abs((a[i] ?? Number.NaN) - (b[i] ?? Number.NaN)));
  return m;
}
