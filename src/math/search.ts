/**
 * The one located search of the library: which interval of a sorted list holds a value. Splines locate u among their
 * knots with it (core/spline-data.ts), arc length locates s among its cumulative table, sweeps step through the knots,
 * and keyframe tracks locate a time among their key times.
 * @module
 */

/**
 * The interval of `x` in the non-decreasing list `sorted` (N + 1 values, N ≥ 1 intervals [sorted_i, sorted_{i+1}]):
 * the last i in 0 … N − 1 with sorted_i ≤ x. So at an interior value it is the interval that starts there; at and
 * above sorted_N it is N − 1, the end of the last interval; at and below sorted_0 (and for NaN) it is 0. A caller
 * that wraps (a closed spline) wraps x into its period before the search; one that extrapolates uses the end
 * interval it gets. With repeated values (zero-length intervals, as in a cumulative length table) it is the last of
 * the equal entries ≤ x, except at sorted_0 itself, which gives 0.
 *
 * `hint`, optional, is a guess such as the previous call's interval (a cursor). When sorted_hint ≤ x, that interval is
 * checked first, then its next neighbour, then steps of 2, 4, 8, … beyond it until one passes x, then binary search
 * inside the last step; when x < sorted_hint, binary search below the hint. The answer does not depend on the hint
 * (the interval is unique), only the cost: O(1) when x lies in the hinted interval or the next, O(log gap) forward
 * from it (so a sorted batch costs O(count + N) in all), O(log N) otherwise or without a hint.
 * @param sorted the interval ends, non-decreasing, at least 2 values (e.g. strictly increasing knots).
 * @param x the value to locate, any number.
 * @param hint a guess, an integer in 0 … N − 1; anything else (the default −1, NaN, a fraction) means none.
 * @returns the interval index in 0 … N − 1.
 * @example
 * ```ts
 * const knots = Float64Array.of(0, 1, 2, 4);
 * locateInterval(knots, 1);      // 1: the interval that starts at the knot
 * locateInterval(knots, 4);      // 2: the end of the last interval
 * locateInterval(knots, -5);     // 0
 * locateInterval(knots, 3.5, 1); // 2, found from the hint's neighbour
 * ```
 */
export function locateInterval(sorted: Float64Array, x: number, hint = -1): number {
  const last = sorted.length - 1;
  if (x >= sorted[last]!) return last - 1;
  if (!(x > sorted[0]!)) return 0;
  // Invariant: sorted[lo] ≤ x < sorted[hi].
  let lo = 0;
  let hi = last;
  if (hint >= 0 && hint < last && (hint | 0) === hint) {
    if (sorted[hint]! <= x) {
      // The hinted interval, then its neighbour, then steps of 2, 4, 8, … until one passes x (galloping).
      lo = hint;
      let step = 1;
      while (lo + step < hi && sorted[lo + step]! <= x) {
        lo += step;
        if (lo > hint + 1) step += step;
      }
      if (lo + step < hi) hi = lo + step;
    } else hi = hint;
  }
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (sorted[mid]! <= x) lo = mid;
    else hi = mid;
  }
  return lo;
}
