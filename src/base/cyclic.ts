/**
 * Index arithmetic on a cycle of n items: the neighbours of point or segment i on a closed spline, where the last
 * wraps to the first.
 * @module
 */

/**
 * The index after i on a cycle of n: i + 1, or 0 after the last (i = n − 1). Segment i of a spline ends at point
 * `nextIndex(i, count)`: i + 1, and 0 for the closing segment of a closed spline.
 * @param i an integer in 0 … n − 1. @param n the cycle length, ≥ 1.
 * @example
 * ```ts
 * nextIndex(2, 5); // 3
 * nextIndex(4, 5); // 0
 * ```
 */
export function nextIndex(i: number, n: number): number {
  return i + 1 === n ? 0 : i + 1;
}

/**
 * The index before i on a cycle of n: i − 1, or n − 1 before the first (i = 0). On a closed spline the segment that
 * ends at knot i is `previousIndex(i, count)`.
 * @param i an integer in 0 … n − 1. @param n the cycle length, ≥ 1.
 * @example
 * ```ts
 * previousIndex(2, 5); // 1
 * previousIndex(0, 5); // 4
 * ```
 */
export function previousIndex(i: number, n: number): number {
  return i === 0 ? n - 1 : i - 1;
}
