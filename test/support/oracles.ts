/**
 * Analytic curves for the tests: cubics whose points, lengths, curvatures, extrema or cusps are known in closed form,
 * and the circles, squares and helices the approximation and sweep tests build on. One definition each, so that every
 * test of the same curve tests the same numbers.
 */
import { HermiteSpline } from '../../src/index.ts';

/** One cubic Hermite segment on knots [0, 1]: end points P0, P1 and tangents R0, R1 (dP/du = dP/dt there). */
export interface SegmentCurve {
  readonly p0: readonly number[];
  readonly p1: readonly number[];
  readonly r0: readonly number[];
  readonly r1: readonly number[];
}

/** The spline of one {@link SegmentCurve}, on the default knots [0, 1]. */
export function splineOf(c: SegmentCurve): HermiteSpline {
  return new HermiteSpline({ points: [c.p0, c.p1], tangents: [c.r0, c.r1] });
}

/** The flat segment geometry [P0, P1, R0, R1] of src/core/segment.ts. */
export function geometryOf(c: SegmentCurve): number[] {
  return [...c.p0, ...c.p1, ...c.r0, ...c.r1];
}

/**
 * The parabola (t, t²): P0 = (0, 0), R0 = (1, 0), P1 = (1, 1), R1 = (1, 2), traced exactly (the cubic terms vanish).
 * Length {@link PARABOLA_LENGTH}, curvature 2/(1 + 4t²)^{3/2}, bounds [0, 1]², no interior extremum.
 */
export const PARABOLA: SegmentCurve = { p0: [0, 0], p1: [1, 1], r0: [1, 0], r1: [1, 2] };

/** ∫₀¹ √(1 + 4t²) dt = ½√5 + ¼·ln(2 + √5). */
export const PARABOLA_LENGTH = 0.5 * Math.sqrt(5) + 0.25 * Math.log(2 + Math.sqrt(5));

/**
 * A Pythagorean-hodograph cubic: P0 = (0, 0), R0 = (0, 3), P1 = (1, 0), R1 = (0, −3). Its speed is the polynomial
 * 3(1 − 2t + 2t²), so its length is exactly {@link PH_CUBIC_LENGTH}, half of it at t = ½ by symmetry.
 */
export const PH_CUBIC: SegmentCurve = { p0: [0, 0], p1: [1, 0], r0: [0, 3], r1: [0, -3] };

/** ∫₀¹ 3(1 − 2t + 2t²) dt = 2. */
export const PH_CUBIC_LENGTH = 2;

/**
 * The Bézier cubic (0, 0), (1, 1), (0, 1), (1, 0) (Hermite R0 = (3, 3), R1 = (3, −3)): a cusp at t = ½, where
 * P′(½ + τ) = (12τ², −6τ) vanishes exactly; y = 3t(1 − t) peaks at 0.75 there and x′ = 3(1 − 2t)² ≥ 0.
 */
export const BEZIER_CUSP: SegmentCurve = { p0: [0, 0], p1: [1, 0], r0: [3, 3], r1: [3, -3] };

/** The straight segment (0, 0, 0) → (1, 1, 1) at uniform speed: the simplest 3-D curve (for dimension checks). */
export const STRAIGHT_3D: SegmentCurve = { p0: [0, 0, 0], p1: [1, 1, 1], r0: [1, 1, 1], r1: [1, 1, 1] };

/** The semicubical parabola ((t − ½)², (t − ½)³) on [0, 1]: zero speed (a cusp) at t = ½, length {@link SEMICUBICAL_LENGTH}. */
export const SEMICUBICAL: SegmentCurve = { p0: [0.25, -0.125], p1: [0.25, 0.125], r0: [-1, 0.75], r1: [1, 0.75] };

/** 2·∫₀^½ x·√(4 + 9x²) dx = 2·((25/4)^{3/2} − 8)/27 = 61/108; each half is 61/216. */
export const SEMICUBICAL_LENGTH = 61 / 108;

/** Two segments through (0, 0), (1, 1), (2, 0) with a zero tangent at the middle knot: a cusp at a knot, u = 1. */
export function knotCusp(): HermiteSpline {
  return new HermiteSpline({
    points: [
      [0, 0],
      [1, 1],
      [2, 0],
    ],
    tangents: [
      [1, 2],
      [0, 0],
      [1, -2],
    ],
  });
}

/** Three copies of the point (2, 3) with zero tangents on knots 0, 1, 2: a spline of length 0 everywhere. */
export function repeatedPoint(): HermiteSpline {
  return new HermiteSpline({
    points: [
      [2, 3],
      [2, 3],
      [2, 3],
    ],
    tangents: [
      [0, 0],
      [0, 0],
      [0, 0],
    ],
  });
}

/** The Bézier handle of a quarter circle of radius 1: 4/3·tan(π/8) = 0.5522847… (its error is ≈ 2.7e-4·r). */
export const QUARTER_ARC_HANDLE = (4 / 3) * Math.tan(Math.PI / 8);

/** A circle of radius r about the origin from four Bézier quarter arcs (R = 3·handle·r), closed, counter-clockwise. */
export function bezierCircle(r: number): HermiteSpline {
  const k = QUARTER_ARC_HANDLE * 3 * r; // R = 3·(B1 − B0)
  return new HermiteSpline({
    points: [
      [r, 0],
      [0, r],
      [-r, 0],
      [0, -r],
    ],
    tangents: [
      [0, k],
      [-k, 0],
      [0, -k],
      [k, 0],
    ],
    closed: true,
  });
}

/** A near-circle of radius r: the closed natural spline through (r, 0), (0, r), (−r, 0), (0, −r), counter-clockwise. */
export function naturalCircle(r: number): HermiteSpline {
  return HermiteSpline.interpolate(
    [
      [r, 0],
      [0, r],
      [-r, 0],
      [0, -r],
    ],
    { method: 'natural', closed: true },
  );
}

/** The closed unit square (0, 0), (1, 0), (1, 1), (0, 1) with zero tangents: four straight sides meeting at corners. */
export function cornerSquare(): HermiteSpline {
  return new HermiteSpline({
    points: [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ],
    tangents: [
      [0, 0],
      [0, 0],
      [0, 0],
      [0, 0],
    ],
    closed: true,
  });
}

/**
 * The helix H(t) = (a cos t, a sin t, b t), t ∈ [0, 2π·turns], as a clamped cubic Hermite spline through `perTurn`
 * samples per turn with the exact tangents H′(t) and knots t (so the spline parameter is the helix parameter).
 * Cubic Hermite interpolation errs by ≤ h⁴/384·max|H⁗| in position and ≤ h²/12·max|H⁗| in P″ (h = 2π/perTurn,
 * |H⁗| = a), the bounds the tests' tolerances are derived from.
 */
export function helix(perTurn: number, turns: number, a = 1, b = 0.5): HermiteSpline {
  const n = perTurn * turns;
  const points: number[][] = [];
  const tangents: number[][] = [];
  const knots: number[] = [];
  for (let i = 0; i <= n; i++) {
    const t = (2 * Math.PI * i) / perTurn;
    points.push([a * Math.cos(t), a * Math.sin(t), b * t]);
    tangents.push([-a * Math.sin(t), a * Math.cos(t), b]);
    knots.push(t);
  }
  return new HermiteSpline({ points, tangents, knots });
}
