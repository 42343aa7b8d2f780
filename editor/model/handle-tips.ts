/**
 * Tangent R ⇄ the on-screen tip of its handle, world coordinates, for both modes.
 * - The Bézier handle (Spline mode's knot handles, Segment mode's B1 and B2): the out handle of P with the
 *   segment-local tangent R is B1 = P + w·R/3, the in handle B2 = P − w·R/3 (TechNote eq. [6] with the tangent
 *   weight w, `docs/formulas.md F2`). The forward direction is the library's (`hermiteToBezier`, `segmentBezier`,
 *   `toBezier`); {@link tangentOfHandle} is its inverse. Spline mode has w = 1, so a handle does not depend on the
 *   knot spacing.
 * - Segment mode's arrows: R drawn from P to P + s·R, s the display scale `SegmentModel.handleScale` (⅓ makes the
 *   arrow tips the Bézier points at w = 1).
 * @module
 */
import type { Vec } from './types.ts';

/** Which handle of a knot: `in` lies back along the incoming segment, `out` forward along the outgoing one. */
export type Side = 'in' | 'out';

/**
 * The tangent R whose Bézier handle on `side` of P has its tip at `tip`: R = (3/w)·(tip − P) for `out`,
 * (3/w)·(P − tip) for `in` (the inverse of B1 = P + w·R/3, B2 = P − w·R/3). `weight` w > 0, 1 in Spline mode.
 * Exact for w = 1 but for the two roundings of a difference and a product.
 * @example tangentOfHandle([0, 0], [1, 2], 'out'); // [3, 6]
 */
export function tangentOfHandle(p: Vec, tip: Vec, side: Side, weight = 1): Vec {
  const k = 3 / weight;
  return side === 'out' ? [k * (tip[0] - p[0]), k * (tip[1] - p[1])] : [k * (p[0] - tip[0]), k * (p[1] - tip[1])];
}

/**
 * Segment mode's arrow of the tangent `r` at `p`: its tip P + s·R, `scale` s > 0 the display scale.
 * @example arrowTip([1, 1], [3, 0], 1 / 3); // [2, 1]
 */
export function arrowTip(p: Vec, r: Vec, scale: number): Vec {
  return [p[0] + scale * r[0], p[1] + scale * r[1]];
}

/**
 * The tangent whose arrow from `p` ends at `tip`: R = (tip − P)/s, the inverse of {@link arrowTip}.
 * @example tangentOfArrow([1, 1], [2, 1], 0.5); // [2, 0]
 */
export function tangentOfArrow(p: Vec, tip: Vec, scale: number): Vec {
  return [(tip[0] - p[0]) / scale, (tip[1] - p[1]) / scale];
}

/**
 * The tangent after its arrow tip moved by `d` (world units): R + d/s. A nudge moves R by exactly d/s, however far
 * the tip is from the origin.
 * @example tangentOfArrowMoved([3, 0], [1, 0], 0.5); // [5, 0]
 */
export function tangentOfArrowMoved(r: Vec, d: Vec, scale: number): Vec {
  return [r[0] + d[0] / scale, r[1] + d[1] / scale];
}
