/**
 * The one walk over a spline's arc-length table, internal to `arc-length.ts` and `arc-length-batch.ts`: from an arc
 * length s to its segment and local t (for `parameterAtLength`, `pointAtLength`, `sampleByLength` and
 * `parametersAtLengths`), and from a segment and t to s (for `lengthAt`).
 *
 * Knot convention (docs/design.md §4, as `point` takes u): the segment of s is the last one whose table entry (start)
 * is ≤ s, so s equal to the entry s(u_i) of an interior knot gives segment i, the one that starts there, at t = 0:
 * u_i and p_i exactly. s ≤ 0 gives the start of segment 0; s ≥ L the end of the last segment (t = 1). A run of
 * zero-length segments shares one entry; s equal to it gives the last segment of the run that starts there.
 * The error budget (the shares below) is the one `arc-length.ts` describes.
 * @module
 */
import type { SplineData } from '../core/spline-data.ts';
import { locateInterval } from '../math/search.ts';
import { integrateSpeed } from './arc-length-quadrature.ts';
import { Cursor, solveLength } from './arc-length-solve.ts';

/** Fractions of `accuracy` given to the table, to one partial-segment integral and to the inverse's residual. */
export const TABLE_SHARE = 0.5;
/** See {@link TABLE_SHARE}. */
export const PARTIAL_SHARE = 0.25;
/** See {@link TABLE_SHARE}. */
export const SOLVE_SHARE = 0.25;

/**
 * The finest quantum of the inverse relative to the length L: 2⁻⁴⁸ ≈ 3.6·10⁻¹⁵, a quarter of the quadrature's
 * rounding floor (so it costs nothing there). The monotonicity argument of {@link LengthWalk.seek} needs the solve
 * to reach its residual g/8, which holds for accuracy ≥ about 2⁻³⁷·L ≈ 7·10⁻¹²·L (8·8·the floor).
 */
const MIN_QUANTUM = 2 ** -48;

/**
 * A walk over one spline's memoized arc-length table (`cumulative`, within TABLE_SHARE·a of s(u_i)) with one
 * {@link Cursor} inside the current segment. For non-decreasing targets each seek warm-starts Newton from the previous
 * target's t in the same segment (the increments integrated from there), and the segment search steps forward, so a
 * sorted batch costs O(count + segments) with no allocation; a target behind the current segment, or far ahead,
 * is found by binary search. Bind with {@link begin}, {@link release} when done (the walks of a module never nest).
 */
export class LengthWalk {
  /** The segment of the last seek, 0 … segments − 1. */
  segment = 0;
  /** The local parameter of the last seek in its segment, in [0, 1]. */
  t = 0;
  /** The bound spline. */
  data!: SplineData;
  /** Its table for TABLE_SHARE·accuracy: segments + 1 non-decreasing entries, the last the length L. */
  cumulative!: Float64Array;
  /** The inverse's residual bound, SOLVE_SHARE·accuracy (length units). */
  tolerance = 0;
  /** The bound on one partial-segment integral of {@link lengthTo}, PARTIAL_SHARE·accuracy (length units). */
  partialShare = 0;
  /** The grid of targets in arc length within a segment, g (length units); see {@link seek}. */
  quantum = 0;
  readonly #cursor = new Cursor();
  /** The quantized target of the last seek in {@link segment} (NaN: none), so a repeat gives the same t. */
  #last = Number.NaN;

  /**
   * Binds the walk to a spline, its table for TABLE_SHARE·accuracy and `accuracy` (absolute, length units, > 0),
   * and moves it to the start of segment 0.
   */
  begin(data: SplineData, cumulative: Float64Array, accuracy: number): this {
    this.data = data;
    this.cumulative = cumulative;
    this.partialShare = PARTIAL_SHARE * accuracy;
    // Monotone by construction (see seek): quantum g = SOLVE_SHARE·a/2 (at least MIN_QUANTUM·L), residual ≤ g/8 and
    // cursor error ≤ 2·density = g/16, so 2·(g/8 + g/16) < g; in all g + g/8 + g/16 < SOLVE_SHARE·a.
    const g = Math.max(0.5 * SOLVE_SHARE * accuracy, MIN_QUANTUM * cumulative[cumulative.length - 1]!);
    this.quantum = g;
    this.tolerance = g / 8;
    this.#cursor.bind(data, g / 32).reset(0);
    this.segment = 0;
    this.t = 0;
    this.#last = Number.NaN;
    return this;
  }

  /** Drops the references to the spline and its table, so a module-level walk does not keep them alive. */
  release(): void {
    this.#cursor.release();
    this.data = undefined as unknown as SplineData;
    this.cumulative = undefined as unknown as Float64Array;
  }

  /** The spline's length L, the table's last entry. */
  get total(): number {
    return this.cumulative[this.cumulative.length - 1]!;
  }

  /**
   * Moves to arc length s from u_0 (clamped to [0, L]): sets {@link segment} and {@link t} by the knot convention
   * above. Inside the segment the target x = s − c[segment] is first rounded down to the grid of {@link quantum} g,
   * x_q = ⌊x/g⌋·g (each step monotone in s), then safeguarded Newton (`solveLength`) finds t with
   * |F(t) − x_q| ≤ g/8, where the cursor's F is within g/16 of the true length S. So two targets on different grid
   * points (x_q′ ≥ x_q + g) give S(t) ≤ x_q + 3g/16 < x_q′ − 3g/16 ≤ S(t′), hence t < t′, and targets on the same
   * grid point give the same t (remembered, or the same cold start). The result is therefore non-decreasing in s by
   * construction, within a segment and (t ∈ [0, 1]) across segments, while the solve converges, that is for accuracy
   * above about 7·10⁻¹²·L (below it, non-decreasing up to the rounding floor). Error in s: the table's, plus < g + 3g/16 ≤ SOLVE_SHARE·accuracy.
   */
  seek(s: number): this {
    const c = this.cumulative;
    const segments = c.length - 1;
    if (!(s > 0)) {
      this.segment = 0;
      this.t = 0;
      this.#last = Number.NaN;
      return this;
    }
    if (s >= c[segments]!) return this.seekEnd();
    // The last segment whose start is ≤ s (0 < s < L, so at most segments − 1; the last of a run of equal entries),
    // found from the current segment forward when s lies at or after its start.
    const cursor = this.#cursor;
    const lo = locateInterval(c, s, cursor.segment);
    const g = this.quantum;
    const target = Math.floor((s - c[lo]!) / g) * g;
    if (lo !== cursor.segment) {
      cursor.reset(lo);
      this.#last = Number.NaN;
    } else if (lo === this.segment && target === this.#last) return this;
    this.segment = lo;
    this.#last = target;
    this.t = solveLength(cursor, target, this.tolerance);
    return this;
  }

  /** Moves to u_N: the end of the last segment (t = 1), whatever the length. */
  seekEnd(): this {
    this.segment = this.cumulative.length - 2;
    this.t = 1;
    this.#last = Number.NaN;
    return this;
  }

  /** The spline parameter of the current position: u_i + t·h_i, exactly u_i at t = 0 and u_{i+1} at t = 1. */
  parameter(): number {
    const { knots } = this.data;
    const i = this.segment;
    const t = this.t;
    if (t >= 1) return knots[i + 1]!;
    if (t <= 0) return knots[i]!;
    // Never past u_{i+1} (when h = u_{i+1} − u_i rounds up), so u stays monotone across the knot.
    return Math.min(knots[i]! + t * (knots[i + 1]! - knots[i]!), knots[i + 1]!);
  }

  /**
   * The arc length from u_0 to local t of `segment` (t in [0, 1]): the table entry plus one adaptive partial integral
   * within {@link partialShare}, never past the next entry (which keeps s within [0, L] and consistent across the
   * knot: the clamp moves the value towards the exact one, which the entry is within the accuracy of). Exactly the
   * entry at t ≤ 0. Does not move the walk.
   */
  lengthTo(segment: number, t: number): number {
    const c = this.cumulative;
    const base = c[segment]!;
    if (t <= 0) return base;
    const partial = integrateSpeed(this.data, this.#cursor.splits, segment, 0, t, this.partialShare);
    return Math.min(base + partial, c[segment + 1]!);
  }
}
