/**
 * Every segment's exact Bézier control points, computed once per (immutable) spline with the library's
 * `segmentBezier` (`hermiteToBezier` per segment, `docs/formulas.md F2`) and shared by culling, the control polygon,
 * the comb, the handles, hit testing and the pen's preview: 8 numbers per segment, [B0, B1, B2, B3]. The editor's
 * only Hermite → Bézier loop: the library has the conversion per segment, not for a whole spline at once.
 * @module
 */
import type { HermiteSpline } from 'hermite';

const cache = new WeakMap<HermiteSpline, Float64Array>();

export function beziers(spline: HermiteSpline): Float64Array {
  let b = cache.get(spline);
  if (!b) {
    const m = spline.segmentCount;
    b = new Float64Array(8 * m);
    for (let i = 0; i < m; i++) spline.segmentBezier(i, b.subarray(8 * i, 8 * i + 8));
    cache.set(spline, b);
  }
  return b;
}
