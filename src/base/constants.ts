/**
 * The library's named default knobs (docs/design.md §3): `accuracy` bounds the error of a measurement, `tolerance` bounds
 * the distance of an approximation. Both are absolute, in the units of the coordinates ("length units").
 * @module
 */

/**
 * Default `accuracy` of measurements (arc length, inverse arc length): an absolute error bound in length units,
 * 10⁻⁹.
 *
 * Why 10⁻⁹ rather than kurbo's 10⁻⁶: the arc-length integrand |P′(t)| of a cubic is analytic away from cusps, so
 * Gauss–Legendre quadrature converges geometrically and the cost grows only like log(1/accuracy) — in practice it is
 * flat. Measured on a 999-segment Catmull–Rom spline through random points in the unit square (Node 20): the length
 * table costs ≈ 2.0 ms at 10⁻⁶, 2.1 ms at 10⁻⁹ and 2.2 ms at 10⁻¹²; 10⁶ points evenly spaced by length cost
 * ≈ 150 ms at 10⁻⁶ and 10⁻⁹, ≈ 165 ms at 10⁻¹². Subdivision is driven by where |P′|² has complex zeros near the
 * curve (near-cusps), not by the accuracy, which only picks the Gauss order (4, 8, 16 or 24 points). For unit-sized
 * to pixel-sized drawings (coordinates 1 … 10⁴) 10⁻⁹ is far below anything visible and leaves room to compose
 * lengths (sums of thousands of segments, differences of two `lengthAt` values) without the errors showing.
 *
 * What users see: results carry about 9 correct decimals after the point, whatever the size of the drawing. Because
 * the bound is absolute, tiny geometry (coordinates around 10⁻⁷) needs a smaller accuracy to keep relative precision
 * (pass e.g. 10⁻¹⁹ there for 12 significant digits), and huge geometry (10⁷) cannot reach 10⁻⁹: measurements then
 * stop at the rounding floor, about 10⁻¹⁴ relative to the length, and say so in their doc comments.
 *
 * @example
 * ```ts
 * import { DEFAULT_ACCURACY } from './constants.ts';
 * DEFAULT_ACCURACY; // 1e-9
 * ```
 */
export const DEFAULT_ACCURACY: number = 1e-9;

/**
 * Default `tolerance` of approximations (flattening to polylines, arc import, fitting): the maximum distance, in
 * length units, between the exact curve and its approximation, 0.25.
 *
 * 0.25 is a quarter pixel when length units are pixels: kurbo's guidance for antialiased rendering, where an error
 * below a quarter pixel does not change the coverage visibly. Cost: the number of line segments of a flattened curve
 * grows like tolerance^(−1/2) (the deviation of a chord from a curve with curvature κ is κ·ℓ²/8 for chord length ℓ),
 * so halving the tolerance costs about 41 % more segments.
 *
 * @see kurbo `Shape::path_elements(tolerance)` and R. Levien, "Flattening quadratic Béziers" (2019).
 * @example
 * ```ts
 * import { DEFAULT_TOLERANCE } from './constants.ts';
 * DEFAULT_TOLERANCE; // 0.25
 * ```
 */
export const DEFAULT_TOLERANCE: number = 0.25;

/**
 * The largest magnitude of a coordinate, and of every power coefficient of a segment (the points, and the unit-step
 * tangents h·m), that a spline accepts: 10¹⁰⁰. Within it every measurement is computed in plain doubles without
 * overflow or underflow of its intermediate powers (the cube of a speed, |C′|³ ≤ (6·10¹⁰⁰)³ ≈ 2·10³⁰², is the
 * largest), so lengths, nearest points, curvature and frames are right at any accepted scale (docs/design.md §5);
 * beyond it construction throws a RangeError naming this limit, instead of measurements returning NaN, 0 or
 * Infinity (coordinates ≥ about 10¹⁵⁴ square to Infinity).
 * @example
 * ```ts
 * import { MAX_COORDINATE } from './constants.ts';
 * MAX_COORDINATE; // 1e100
 * ```
 */
export const MAX_COORDINATE: number = 1e100;

/**
 * The most points one call samples (`sample`, `sampleByLength`, `KeyframeTrack.sample`): 10⁷, as
 * `MAX_FLATTEN_POINTS`. A larger count throws a RangeError naming this limit before anything is allocated (2²⁸
 * samples of a 3-D curve would be a 6 GB array).
 * @example
 * ```ts
 * import { MAX_SAMPLES } from './constants.ts';
 * MAX_SAMPLES; // 10_000_000
 * ```
 */
export const MAX_SAMPLES: number = 10_000_000;

/**
 * The most points (or tangents) a spline, an interpolation or a point list accepts: 10⁷. A longer list, including an
 * array-like with a huge `length`, throws a RangeError naming this limit before its entries are read.
 * @example
 * ```ts
 * import { MAX_POINTS } from './constants.ts';
 * MAX_POINTS; // 10_000_000
 * ```
 */
export const MAX_POINTS: number = 10_000_000;
