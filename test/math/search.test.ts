import { describe, expect, test } from 'vitest';
import { locateInterval } from '../../src/math/search.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

/** The oracle, by linear scan: the last i in 0 … N − 1 with sorted[i] ≤ x; 0 when there is none (or x is NaN). */
function scan(sorted: Float64Array, x: number): number {
  let found = 0;
  for (let i = 0; i < sorted.length - 1; i++) if (sorted[i]! <= x) found = i;
  return found;
}

/** n + 1 sorted values; with `repeats`, about a quarter of them equal to their predecessor (zero-length intervals). */
function sortedList(r: Rng, n: number, repeats: boolean): Float64Array {
  const a = new Float64Array(n + 1);
  a[0] = r.uniform(-10, 10);
  for (let i = 1; i <= n; i++) a[i] = a[i - 1]! + (repeats && r.next() < 0.25 ? 0 : r.uniform(1e-3, 2));
  return a;
}

/** Values to locate: every entry exactly, its neighbours in ulps, interior points, and far outside. */
function probes(r: Rng, a: Float64Array): number[] {
  const xs: number[] = [Number.NEGATIVE_INFINITY, Number.POSITIVE_INFINITY, a[0]! - 5, a[a.length - 1]! + 5];
  for (const v of a) xs.push(v, v - Math.abs(v) * Number.EPSILON - 1e-300, v + Math.abs(v) * Number.EPSILON);
  for (let j = 0; j < 3 * a.length; j++) xs.push(r.uniform(a[0]! - 1, a[a.length - 1]! + 1));
  return xs;
}

describe('locateInterval', () => {
  test('the documented convention on a small list', () => {
    const knots = Float64Array.of(0, 1, 2, 4);
    expect(locateInterval(knots, 0)).toBe(0);
    expect(locateInterval(knots, 0.5)).toBe(0);
    expect(locateInterval(knots, 1)).toBe(1); // an interior knot: the interval that starts there
    expect(locateInterval(knots, 3.999)).toBe(2);
    expect(locateInterval(knots, 4)).toBe(2); // the last knot: the end of the last interval
    expect(locateInterval(knots, 9)).toBe(2);
    expect(locateInterval(knots, -9)).toBe(0);
    expect(locateInterval(knots, Number.NaN)).toBe(0);
    expect(locateInterval(knots, 3.5, 1)).toBe(2);
    expect(locateInterval(knots, 0.5, 2)).toBe(0);
    expect(locateInterval(Float64Array.of(3, 5), 4, 0)).toBe(0);
  });

  test('equals a linear scan for every hint, on strictly increasing and on repeated values', () => {
    withSeed(SEED, () => {
      const r = rng(SEED);
      for (let trial = 0; trial < 60; trial++) {
        const n = trial < 10 ? trial + 1 : r.int(1, 200);
        const a = sortedList(r, n, trial % 2 === 1);
        const hints = [-1, 0, n - 1, n, n + 3, 0.5, Number.NaN, r.int(0, n - 1), r.int(0, n - 1)];
        const mismatches: unknown[] = [];
        for (const x of probes(r, a)) {
          const want = scan(a, x);
          // Odd hints, and every interval as the cursor of a walk.
          for (const hint of [...hints, ...Array.from({ length: n }, (_, i) => i)]) {
            const got = locateInterval(a, x, hint);
            if (got !== want && mismatches.length < 5) mismatches.push({ n, x, hint, got, want });
          }
        }
        expect(mismatches).toEqual([]);
      }
    });
  });
});
