/**
 * Flattening: a polyline within a proven Hausdorff distance of a planar spline (docs/design.md §7.5).
 *
 * Two error bounds, both from the Green's function of f″ on [t0, t1]: if f(t0) = f(t1) = 0 then
 * |f(t)| ≤ (t − t0)(t1 − t)/2 · max|f″| ≤ Δt²/8 · max|f″| (vector-valued f too, by the triangle inequality).
 * On a piece [t0, t1] of a segment with chord A = P(t0) → B = P(t1), d = (B − A)/|B − A|:
 *  (i)  parametric: f = P − (linear interpolant of A, B). Every curve point P(t) is within Δt²/8·max|P″| of the
 *       chord point L(t) and vice versa, so that bounds the Hausdorff distance of the piece and its chord.
 *  (ii) normal: f = d × (P − A), the signed distance from the chord's line, with f″ = d × P″. If moreover the curve
 *       moves forward along the chord (d·P′ ≥ 0 on the piece), every curve point projects into the chord and every
 *       chord point is the projection of a curve point, so the Hausdorff distance is ≤ Δt²/8·max|d × P″|.
 * P″ is affine in t, so |P″| and |d × P″| are convex and their maxima over a piece are at its ends: both tests cost a
 * few multiply-adds. (ii) ignores the tangential part of P″ (speed changes), which (i) and the recursive
 * flat-enough tests of paper.js (Willcocks's bound, also parametric) pay for; on a circle of radius r it gives
 * pieces of arc length √(8·r·tolerance), exactly the chord whose sagitta is the tolerance, so it is asymptotically
 * optimal (as Levien's parabola method, raphlinus 2019 "Flattening quadratic Béziers", whose bound is an
 * approximation rather than a proof; this one is proven).
 * @module
 */

import { nextIndex } from '../base/cyclic.ts';
import { describe, finiteNumber } from '../base/validate.ts';
import { checkPlanar, checkSink, type PolylineSink } from '../core/path-sink.ts';
import { type SplineData, segmentCountOf } from '../core/spline-data.ts';
import { hypot2 } from '../math/vector.ts';

/**
 * The most points `HermiteSpline.flatten` will emit, 10⁷. A tolerance whose a-priori count bound Σ⌈√(max|P″|/(8·tolerance))⌉
 * exceeds it throws a RangeError before anything is written to the sink (counts scale as tolerance^(−1/2)).
 */
export const MAX_FLATTEN_POINTS = 10_000_000;

/** Candidate steps tried per piece before falling back to the guaranteed parametric step. */
const MAX_TRIES = 4;

/** Slightly under 1: a retry aims just inside the bound so that it is not missed again by rounding. */
const RETRY_FACTOR = 0.97;

/** A passed candidate is retried with the step its measured bound allows when that is this much longer. */
const GROW_FACTOR = 1.15;

const FLATTEN_METHODS = ['moveTo', 'lineTo', 'closePath'] as const;

/**
 * Writes a polyline whose Hausdorff distance to the planar spline is ≤ `tolerance`: `moveTo(p0)`, `lineTo` for
 * every further vertex, and `closePath()` for a closed spline (whose last vertex, p0, is not repeated). Every vertex
 * is a point of the curve; segment end points are vertices (knots are kept exactly).
 *
 * Each segment is walked greedily in t: from t0, the piece [t0, t1] is accepted when bound (i) or (ii) of the module
 * comment is ≤ tolerance, i.e. Δt²·max(|P″(t0)|, |P″(t1)|) ≤ 8·tolerance, or the curve moves forward along the chord
 * and Δt²·max(|d × P″(t0)|, |d × P″(t1)|) ≤ 8·tolerance (P″ in units of t). The first candidate comes from the normal
 * acceleration at t0, |P′ × P″|/|P′|; a failed candidate is shrunk from the measured bound; after a few tries the
 * step δ = √(8·tolerance/max|P″|) over [t0, t0 + δ], which (i) always accepts, is taken.
 * Consecutive equal vertices (zero-length segments) are emitted once.
 *
 * Accuracy: the bound is proven in exact arithmetic; in floating point it holds up to the rounding of P(t), a few
 * ulps of the coordinates. Point counts scale as tolerance^(−1/2): about ∫√(κ)ds/√(8·tolerance) per curve, with κ
 * the curvature, plus one per segment. Cost O(points), no allocation.
 * @param tolerance max distance between curve and polyline, in the spline's length units, > 0.
 * @returns the number of vertices emitted (the `moveTo` and `lineTo` calls).
 * @throws RangeError if the dimension is not 2, tolerance is not a finite number > 0, or the point count could exceed
 *   {@link MAX_FLATTEN_POINTS}; TypeError if `sink` lacks a method.
 * @example
 * ```ts
 * const xs: number[] = [];
 * const n = flatten(dataOf(spline), 0.01, { moveTo: (x, y) => xs.push(x, y), lineTo: (x, y) => xs.push(x, y), closePath() {} });
 * ```
 */
export function flatten(data: SplineData, tolerance: number, sink: PolylineSink): number {
  checkPlanar(data, 'flatten');
  const tol = finiteNumber(tolerance, 'tolerance');
  if (!(tol > 0)) throw new RangeError(`tolerance must be > 0, got ${describe(tol)}`);
  checkSink(sink, FLATTEN_METHODS);
  const budget = 8 * tol;
  const segments = segmentCountOf(data);
  const { coefficients: c, points: p } = data;

  // A-priori bound: the greedy steps are never shorter than the uniform step √(budget/max|P″|), except the last one.
  let bound = 1;
  for (let s = 0; s < segments; s++) {
    const i = 8 * s;
    const m = Math.max(
      hypot2(2 * c[i + 2]!, 2 * c[i + 6]!),
      hypot2(2 * c[i + 2]! + 6 * c[i + 3]!, 2 * c[i + 6]! + 6 * c[i + 7]!),
    );
    bound += Math.max(1, Math.ceil(Math.sqrt(m / budget)));
  }
  if (!(bound <= MAX_FLATTEN_POINTS)) {
    throw new RangeError(
      `tolerance = ${describe(tol)} could need ${bound} points, more than MAX_FLATTEN_POINTS = ${MAX_FLATTEN_POINTS}`,
    );
  }

  let ax = p[0]!;
  let ay = p[1]!;
  sink.moveTo(ax, ay);
  let emitted = 1;
  for (let s = 0; s < segments; s++) {
    const i = 8 * s;
    const x0 = c[i]!;
    const x1 = c[i + 1]!;
    const x2 = c[i + 2]!;
    const x3 = c[i + 3]!;
    const y0 = c[i + 4]!;
    const y1 = c[i + 5]!;
    const y2 = c[i + 6]!;
    const y3 = c[i + 7]!;
    const next = nextIndex(s, data.count);
    const ex = p[2 * next]!;
    const ey = p[2 * next + 1]!;
    const closing = data.closed && s === segments - 1;

    let a = 0;
    let qax = 2 * x2; // P″(a)
    let qay = 2 * y2;
    while (a < 1) {
      const rem = 1 - a;
      const m0 = hypot2(qax, qay);
      // The guaranteed step of test (i): |P″| is convex, so its max over [a, a + δ] is at an end.
      let safe = m0 > 0 ? Math.min(rem, Math.sqrt(budget / m0)) : rem;
      const m1 = hypot2(2 * x2 + 6 * x3 * (a + safe), 2 * y2 + 6 * y3 * (a + safe));
      if (m1 > m0) safe = Math.min(safe, Math.sqrt(budget / m1));

      // First candidate: from the normal acceleration |P′ × P″|/|P′| at a.
      const vx = x1 + a * (2 * x2 + 3 * a * x3);
      const vy = y1 + a * (2 * y2 + 3 * a * y3);
      const v = hypot2(vx, vy);
      const na = v > 0 ? Math.abs(vx * qay - vy * qax) / v : m0;
      let d = na > 0 ? Math.min(rem, Math.sqrt(budget / na)) : rem;

      // Candidates: shrink after a failure, grow after a success with slack; keep the largest accepted one.
      let b = a;
      let bx = ax;
      let by = ay;
      let best = safe;
      for (let k = 0; k < MAX_TRIES && d > best; k++) {
        const t = d === rem ? 1 : a + d;
        const tx = t === 1 ? ex : x0 + t * (x1 + t * (x2 + t * x3));
        const ty = t === 1 ? ey : y0 + t * (y1 + t * (y2 + t * y3));
        const qbx = 2 * x2 + 6 * x3 * t;
        const qby = 2 * y2 + 6 * y3 * t;
        const dd = d * d;
        let ideal: number; // the step at which the measured bound would equal the budget
        let ok = false;
        const lx = tx - ax;
        const ly = ty - ay;
        const l = hypot2(lx, ly);
        const forward =
          l > 0 && movesForward(lx * x1 + ly * y1, 2 * (lx * x2 + ly * y2), 3 * (lx * x3 + ly * y3), a, t);
        if (forward) {
          // Test (ii): normal bound with forward motion along the chord.
          const g = Math.max(Math.abs(lx * qay - ly * qax), Math.abs(lx * qby - ly * qbx)) / l;
          ok = dd * g <= budget;
          ideal = g > 0 ? RETRY_FACTOR * Math.sqrt(budget / g) : rem;
        } else {
          // Test (i): parametric bound.
          const m = Math.max(m0, hypot2(qbx, qby));
          ok = dd * m <= budget;
          ideal = ok ? d : 0.5 * d;
        }
        if (ok) {
          best = d;
          b = t;
          bx = tx;
          by = ty;
          if (d === rem || ideal < GROW_FACTOR * d) break;
          d = Math.min(rem, ideal);
        } else {
          d = Math.min(RETRY_FACTOR * d, ideal);
        }
      }
      if (b === a) {
        // No candidate passed: take the guaranteed step of test (i).
        // b > a always: the a-priori bound keeps steps ≥ 1/MAX_FLATTEN_POINTS; the guard only ensures termination.
        b = safe === rem || a + safe <= a ? 1 : a + safe;
        bx = b === 1 ? ex : x0 + b * (x1 + b * (x2 + b * x3));
        by = b === 1 ? ey : y0 + b * (y1 + b * (y2 + b * y3));
      }
      if (!(closing && b === 1) && (bx !== ax || by !== ay)) {
        sink.lineTo(bx, by);
        emitted++;
      }
      ax = bx;
      ay = by;
      a = b;
      qax = 2 * x2 + 6 * x3 * b;
      qay = 2 * y2 + 6 * y3 * b;
    }
  }
  if (data.closed) sink.closePath();
  return emitted;
}

/** Whether α + βt + γt² ≥ 0 on [a, b] (the chord-direction speed d·P′ of a piece). */
function movesForward(alpha: number, beta: number, gamma: number, a: number, b: number): boolean {
  if (alpha + a * (beta + a * gamma) < 0 || alpha + b * (beta + b * gamma) < 0) return false;
  if (gamma <= 0) return true; // concave or linear: the minimum is at an end
  const t = -beta / (2 * gamma);
  return !(t > a && t < b) || alpha + t * (beta + t * gamma) >= 0;
}
