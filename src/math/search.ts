/**
 * The one located search of the library: which interval of a sorted list holds a value. Splines locate u among their
 * knots with it (core/spline-data.ts), arc length locates s among its cumulative table, sweeps step through the knots,
 * and keyframe tracks locate a time among their key times.
 * @module
 */

/** Intervals a hinted search steps through one by one, after the hinted one, before it falls back to binary search. */
export const NEAR_STEPS = 4;

/**
 * The interval of `x` in the non-decreasing list `sorted` (N + 1 values, N ≥ 1 intervals [sorted_i, sorted_{i+1}]):
 * the last i in 0 … N − 1 with sorted_i ≤ x. So at an interior value it is the interval that starts there; at and
 * above sorted_N it is N − 1, the end of the last interval; below sorted_0 (and for NaN) it is 0. A caller that
 * wraps (a closed spline) wraps x into its period before the search; one that extrapolates uses the end interval it
 * gets. With repeated values (zero-length intervals, as in a cumulative length table) it is the last of the equal
 * entries ≤ x.
 *
 * `hint`, optional, is a guess such as the previous call's interval (a cursor). When sorted_hint ≤ x, that interval is
 * checked first, then the next ones one by one, up to {@link NEAR_STEPS} of them, then binary search beyond; when
 * x < sorted_hint, binary search over all. The answer does not depend on the hint (the interval is unique),
 * only the cost: O(1) when x lies in the hinted interval or one of the next few (sequential sampling and playback),
 * O(log N) otherwise or without a hint.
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
  let lo = 0;
  if (hint >= 0 && hint < last && sorted[hint]! <= x) {
    // The hinted interval (a fractional hint reads undefined and is not taken), then, as sorted[hint + 1] ≤ x and
    // x < sorted[last], the next ones one by one: the walk ends by the last interval at the latest.
    if (x < sorted[hint + 1]!) return hint;
    if (!(x < sorted[last]!)) return last - 1;
    lo = hint + 1;
    for (let step = 1; step <= NEAR_STEPS; step++) {
      if (x < sorted[lo + 1]!) return lo;
      lo++;
    }
  } else {
    if (!(x >= sorted[0]!) || x < sorted[1]!) return 0;
    if (x >= sorted[last]!) return last - 1;
  }
  // Binary search, keeping sorted[lo] ≤ x < sorted[hi]. (Narrowing it to below a hint that lies past x measured
  // slower: a fixed range keeps the loop's branches predictable.)
  let hi = last;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (sorted[mid]! <= x) lo = mid;
    else hi = mid;
  }
  return lo;
}
