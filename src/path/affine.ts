/**
 * Affine maps of spline data, exact: the first resident of `path/`, where compound paths and their SVG transforms
 * are built.
 *
 * An affine map x ↦ A·x + b sends a cubic Hermite segment to a cubic Hermite segment of the same parameter: with
 * P(u) = Σ b_i(t)·G_i for the Hermite blending functions b_i and geometry G = (P0, P1, R0, R1) (TechNote eq. [2]),
 * A·P(u) + b = Σ b_i(t)·G′_i with P′_j = A·P_j + b and R′_j = A·R_j, because the blending functions of the two
 * points sum to 1 and the map is linear in the tangents. So the points move by the whole map and the tangents dP/du
 * by its linear part only; knots and closure are kept. No sampling, no refit: the image is the same curve.
 * @module
 */
import { describe } from '../base/validate.ts';
import { createSplineData, type SplineData } from '../core/spline-data.ts';
import { checkFinite } from '../core/spline-options.ts';

/**
 * The image of `data` under x ↦ A·x + b, in any dimension n: `linear` is A, n×n row-major (n² numbers), and
 * `translation` is b (n numbers). Exact up to one rounding per coordinate of each product (the sums are evaluated
 * in index order). A singular A is allowed: the image may then be degenerate (points on a line), which the spline
 * data represents as it is.
 * @throws RangeError when `linear` does not hold n² numbers or `translation` n, or an entry is not finite (the
 *   message names the argument, the index and the value), or when the image overflows (a non-finite coefficient).
 * @example
 * ```ts
 * // A quarter turn about the origin, then a shift by (1, 0):
 * const turned = affineData(data, Float64Array.of(0, -1, 1, 0), Float64Array.of(1, 0));
 * ```
 */
export function affineData(data: SplineData, linear: ArrayLike<number>, translation: ArrayLike<number>): SplineData {
  const n = data.dimension;
  checkEntries(linear, 'linear', n * n);
  checkEntries(translation, 'translation', n);
  const map = (source: Float64Array, shift: boolean): Float64Array => {
    const out = new Float64Array(source.length);
    for (let o = 0; o < source.length; o += n) {
      for (let r = 0; r < n; r++) {
        let sum = shift ? translation[r]! : 0;
        for (let c = 0; c < n; c++) sum += linear[r * n + c]! * source[o + c]!;
        out[o + r] = sum;
      }
    }
    return out;
  };
  const inTangents = map(data.inTangents, false);
  const outTangents = data.outTangents === data.inTangents ? inTangents : map(data.outTangents, false);
  return checkFinite(
    createSplineData(n, data.closed, data.knots.slice(), map(data.points, true), inTangents, outTangents),
  );
}

/**
 * The image of 2-D `data` under an SVG transform matrix `[a, b, c, d, e, f]` (the order of SVG's `matrix(…)`):
 * x′ = a·x + c·y + e, y′ = b·x + d·y + f. Exact, as {@link affineData}.
 * @throws RangeError for data that is not 2-D, or a matrix that is not 6 finite numbers.
 * @example
 * ```ts
 * svgMatrixData(data, [1, 0, 0, 1, -20, -30]); // translate(-20, -30)
 * ```
 */
export function svgMatrixData(data: SplineData, matrix: ArrayLike<number>): SplineData {
  if (data.dimension !== 2) throw new RangeError(`an SVG matrix maps 2-D splines, got dimension ${data.dimension}`);
  checkEntries(matrix, 'matrix', 6);
  const [a, b, c, d, e, f] = Array.from(matrix) as [number, number, number, number, number, number];
  return affineData(data, [a, c, b, d], [e, f]);
}

function checkEntries(values: ArrayLike<number>, name: string, length: number): void {
  if (values === null || typeof values !== 'object' || values.length !== length) {
    throw new RangeError(`${name} must hold ${length} numbers, got ${describe(values)}`);
  }
  for (let i = 0; i < length; i++) {
    const v = values[i];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new RangeError(`${name}[${i}] must be a finite number, got ${describe(v)}`);
    }
  }
}
