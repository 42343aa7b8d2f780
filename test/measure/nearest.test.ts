import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { distance, nearest, nearestSegment } from '../../src/measure/nearest.ts';
import { dataOf } from '../../src/spline.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { bruteForceNearest } from '../support/nearest-brute-force.ts';
import { BEZIER_CUSP, PARABOLA, splineOf } from '../support/oracles.ts';
import { type Rng, rng, withSeed } from '../support/rng.ts';

const EPS = Number.EPSILON;

/** The parabola (t, t²), exactly (docs/design.md §7.7). */
const parabola = () => splineOf(PARABOLA);

/** Random spline: 2–12 points of dimension 1–4 in [−1, 1], random knots, open or closed, a few tangent rules. */
function randomSpline(r: Rng): HermiteSpline {
  const d = r.int(1, 4);
  const n = r.int(2, 12);
  const closed = n >= 3 && r.next() < 0.3;
  const points = r.points(n, d);
  const knots = [0];
  for (let i = 1; i < n + (closed ? 1 : 0); i++) knots.push(knots[i - 1]! + r.uniform(0.2, 3));
  const kind = r.int(0, 2);
  if (kind === 0) return HermiteSpline.interpolate(points, { method: 'catmull-rom', knots, closed });
  if (kind === 1) return HermiteSpline.interpolate(points, { method: 'natural', knots, closed });
  return new HermiteSpline({ points, tangents: r.points(n, d, -4, 4), knots, closed });
}

function scaleOf(spline: HermiteSpline, q: readonly number[]): number {
  const b = dataOf(spline).points;
  return Math.max(1, ...Array.from(b, Math.abs), ...q.map(Math.abs));
}

describe('nearest on analytic curves', () => {
  test('a straight segment: the foot of the perpendicular, and the end point beyond the end', () => {
    const line = new HermiteSpline({
      points: [
        [0, 0],
        [2, 0],
      ],
      tangents: [
        [2, 0],
        [2, 0],
      ],
    });
    const data = dataOf(line);
    const foot = nearest(data, [0.5, 1]);
    // x(t) = 2t exactly (c2 = c3 = 0), so the root t = 0.25 of the linear (P − q)·P′ is exact.
    expect(foot.t).toBe(0.25);
    expect(foot.u).toBe(0.25);
    expect(Array.from(foot.point)).toEqual([0.5, 0]);
    expect(foot.distance).toBe(1);
    const end = nearest(data, [3, 1]);
    expect([end.segment, end.t, end.u]).toEqual([0, 1, 1]);
    expect(end.distance).toBe(Math.SQRT2);
  });

  test('the parabola (t, t²) from (0, 1): t = 1/√2, distance √3/2', () => {
    // (P − q)·P′ = t + 2t(t² − 1) = 2t³ − t: roots 0 and 1/√2; D(0) = 1 > D(1/√2) = ½ + ¼.
    const r = nearest(dataOf(parabola()), [0, 1]);
    assertClose(r.t, Math.SQRT1_2, { abs: 2 * EPS }, 't');
    assertClose(r.distance, Math.sqrt(3) / 2, { rel: 4 * EPS }, 'distance');
    assertVectorClose(r.point, [Math.SQRT1_2, 0.5], { abs: 2 * EPS }, 'point');
  });

  test('points on the outer normal of the parabola have their foot as the nearest point', () => {
    // The epigraph y ≥ x² is convex, so a point outside it has a unique nearest boundary point: the foot of its normal.
    // Outer unit normal at t: (2t, −1)/√(1 + 4t²). The foot is a simple minimum of D, so t is found to a few ulps
    // (the quintic's root); its condition here is ≤ 10 (D″/2 ≥ |P′|² = 1 + 4t²), hence 32ε.
    const data = dataOf(parabola());
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 200; i++) {
        const t = r.uniform(0.05, 0.95);
        const lambda = r.uniform(1e-3, 3);
        const norm = Math.hypot(2 * t, 1);
        const q = [t + (lambda * 2 * t) / norm, t * t - lambda / norm];
        const found = nearest(data, q);
        assertClose(found.t, t, { abs: 32 * EPS }, `t for t=${t}, λ=${lambda}`);
        assertClose(found.distance, lambda, { abs: 16 * EPS }, `distance for t=${t}, λ=${lambda}`);
      }
    });
  });

  test('a query exactly on the curve has distance 0 within 1e-15·scale, at scales 1e-7, 1 and 1e7', () => {
    // Regression: before the factored-form Newton polish, a query at a slow point (|P′| ≪ scale) was off by up to
    // 90ε·scale, from the rounding of the expanded quintic's coefficients.
    const r = rng();
    withSeed(r.seed, () => {
      for (const scale of [1e-7, 1, 1e7]) {
        const points = r.points(8, 2).map((p) => p.map((x) => x * scale));
        const spline = HermiteSpline.interpolate(points, { method: 'catmull-rom' });
        const data = dataOf(spline);
        for (let i = 0; i < 50; i++) {
          const u = r.uniform(0, 7);
          const q = Array.from(spline.point(u));
          const found = nearest(data, q);
          // The scale of the segment is S = max_k Σ_j |c_jk| (its power coefficients): q and the returned point are
          // each one Horner evaluation of the cubic, rounded by about ε·S, so 1e-15·S ≈ 4.5ε·S is the floor.
          const { segment } = spline.locate(u);
          let S = 0;
          for (let k = 0; k < 2; k++) {
            let sum = 0;
            for (let j = 0; j < 4; j++) sum += Math.abs(data.coefficients[(segment * 2 + k) * 4 + j]!);
            S = Math.max(S, sum);
          }
          expect(found.distance, `u=${u}, scale ${scale}`).toBeLessThanOrEqual(1e-15 * S);
        }
      }
    });
  });

  test('regression: a query on the curve at a slow point, next to a cusp, still has distance ≤ 1e-15·scale', () => {
    // Bézier (0,0), (1,1), (0,1), (1,0) has a cusp at t = ½: P′(½ + τ) = (12τ², −6τ), so at τ = 2.5e-4 … 1e-2 the
    // speed is 1.5e-3 … 6e-2, against a scale of 16. There the expanded quintic alone was off by 6.6e-13 (40·S·ε);
    // the factored-form Newton polish brings it to the rounding floor.
    const cusp = splineOf(BEZIER_CUSP);
    const data = dataOf(cusp);
    // S = max_k Σ_j |c_jk| = 16 for x (0, 3, −6, 4) and 12 for y: the scale of one evaluation's rounding.
    for (let j = 1; j <= 40; j++) {
      const t = 0.5 + (j % 2 ? 1 : -1) * j * 2.5e-4;
      const q = Array.from(cusp.point(t));
      expect(nearest(data, q).distance, `t = ${t}`).toBeLessThanOrEqual(1e-15 * 16);
    }
  });

  test('a far-away query (1e6 away) is solved as accurately as a near one', () => {
    // The quintic's constant terms grow like |q|, but its roots stay well conditioned: compare with brute force and
    // with the stationarity condition (P − q)·P′ = 0 at the answer, relative to |P − q|·|P′|.
    const spline = parabola();
    const q = [1e6, -1e6];
    const found = nearest(dataOf(spline), q);
    const truth = bruteForceNearest(spline, q);
    assertClose(found.distance, truth.distance, { rel: 4 * EPS }, 'distance');
    assertClose(found.t, truth.u, { abs: 1e-12 }, 't');
    const t = found.t;
    const residual = (t - q[0]!) * 1 + (t * t - q[1]!) * 2 * t;
    expect(Math.abs(residual)).toBeLessThanOrEqual(16 * EPS * found.distance * Math.hypot(1, 2 * t));
  });

  test('a cusp: the nearest point to (0.5, 0.9) of Bézier (0,0), (1,1), (0,1), (1,0) is its cusp (0.5, 0.75)', () => {
    // y(t) = 3t(1 − t) ≤ 0.75 with equality only at the cusp t = ½ (where P′ = 0), so the distance is exactly 0.15
    // up to rounding. Near a cusp D(t) is flat to second order, so t itself is only good to about √ε.
    const found = nearest(dataOf(splineOf(BEZIER_CUSP)), [0.5, 0.9]);
    assertClose(found.distance, 0.15, { abs: 4 * EPS }, 'distance');
    assertClose(found.t, 0.5, { abs: 1e-7 }, 't');
  });
});

describe('nearest against brute force and dense sampling', () => {
  test('agrees with brute force over all segments (no hierarchy) to 1e-12 on random splines and queries', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 150; i++) {
        const spline = randomSpline(r);
        const data = dataOf(spline);
        for (let j = 0; j < 10; j++) {
          const q = Array.from({ length: spline.dimension }, () => r.uniform(-2, 2));
          const found = nearest(data, q);
          const truth = bruteForceNearest(spline, q);
          assertClose(found.distance, truth.distance, { abs: 1e-12 }, `spline ${i}, q ${q}`);
          expect(Number.isFinite(found.u) && Number.isFinite(found.t)).toBe(true);
          expect(found.t >= 0 && found.t <= 1).toBe(true);
          // The reported parts are consistent with each other.
          const u0 = spline.knots[found.segment]!;
          const u1 = spline.knots[found.segment + 1]!;
          assertClose(found.u, u0 + found.t * (u1 - u0), { abs: 4 * EPS * Math.abs(u1) }, 'u from segment and t');
          // point(u) re-derives t from u, which rounds t by ≈ ε·|u|/h and moves the point by that times |dP/du|·h.
          const speed = Math.hypot(...spline.derivative(found.u));
          const tol = 8 * EPS * (scaleOf(spline, q) + Math.abs(found.u) * speed);
          assertVectorClose(found.point, spline.point(found.u), { abs: tol }, 'point');
          expect(distance(data, q)).toBe(found.distance);
          expect(nearestSegment(data, q)).toBe(found.segment);
        }
      }
    });
  });

  test('no densely sampled point (2,000 per segment) is nearer than nearest, minus a rounding slack', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 40; i++) {
        const spline = randomSpline(r);
        const data = dataOf(spline);
        const knots = spline.knots;
        const us: number[] = [];
        for (let s = 0; s < spline.segmentCount; s++) {
          for (let j = 0; j <= 2000; j++) us.push(knots[s]! + (j / 2000) * (knots[s + 1]! - knots[s]!));
        }
        const samples = spline.sampleAt(us);
        const d = spline.dimension;
        for (let j = 0; j < 5; j++) {
          const q = Array.from({ length: d }, () => r.uniform(-2, 2));
          const found = nearest(data, q).distance;
          // Each sample and the answer carry a rounding of a few ε·scale; 1e-14 (≈ 50ε at scale ≤ 2) covers it.
          let sampled = Number.POSITIVE_INFINITY;
          for (let m = 0; m < us.length; m++) {
            let sum = 0;
            for (let k = 0; k < d; k++) sum += (samples[m * d + k]! - q[k]!) ** 2;
            sampled = Math.min(sampled, Math.sqrt(sum));
          }
          expect(found, `spline ${i}, q ${q}`).toBeLessThanOrEqual(sampled + 1e-14);
        }
      }
    });
  });

  test('1e7-sized and 1e-7-sized copies of a spline give the scaled answer (relative 1e-12)', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 20; i++) {
        const points = r.points(6, 2);
        const q = [r.uniform(-2, 2), r.uniform(-2, 2)];
        const unit = distance(dataOf(HermiteSpline.interpolate(points, { method: 'natural' })), q);
        for (const scale of [1e-7, 1e7]) {
          const scaled = HermiteSpline.interpolate(
            points.map((p) => p.map((x) => x * scale)),
            { method: 'natural' },
          );
          const found = distance(
            dataOf(scaled),
            q.map((x) => x * scale),
          );
          assertClose(found, unit * scale, { rel: 1e-12, abs: 1e-14 * scale }, `scale ${scale}`);
        }
        // Translated by 1e7: the coordinates lose 1e7·ε ≈ 2e-9 absolute, and so may the distance.
        const shifted = HermiteSpline.interpolate(
          points.map((p) => p.map((x) => x + 1e7)),
          { method: 'natural' },
        );
        const far = distance(
          dataOf(shifted),
          q.map((x) => x + 1e7),
        );
        assertClose(far, unit, { abs: 1e-8 }, 'translated by 1e7');
      }
    });
  });
});

describe('nearest on degenerate input', () => {
  test('a zero-length segment (equal points, zero tangents): the point itself, never NaN', () => {
    const dot = new HermiteSpline({
      points: [
        [1, 1],
        [1, 1],
      ],
      tangents: [
        [0, 0],
        [0, 0],
      ],
    });
    const found = nearest(dataOf(dot), [4, 5]);
    expect(found.distance).toBe(5);
    expect(Array.from(found.point)).toEqual([1, 1]);
    expect(found.u).toBe(0);
  });

  test('zero tangents, coincident points and a zero-length middle segment: finite and equal to brute force', () => {
    const splines = [
      new HermiteSpline({
        points: [
          [0, 0],
          [1, 0],
        ],
        tangents: [
          [0, 0],
          [0, 0],
        ],
      }),
      HermiteSpline.interpolate(
        [
          [0, 0],
          [1, 0],
          [1, 0],
          [2, 1],
        ],
        { method: 'catmull-rom' },
      ),
      HermiteSpline.interpolate(
        [
          [3, 3],
          [3, 3],
          [3, 3],
        ],
        { method: 'natural' },
      ),
    ];
    const r = rng();
    withSeed(r.seed, () => {
      for (const spline of splines) {
        for (let i = 0; i < 50; i++) {
          const q = [r.uniform(-1, 4), r.uniform(-1, 4)];
          const found = nearest(dataOf(spline), q);
          for (const v of [found.u, found.t, found.distance, ...found.point]) expect(Number.isFinite(v)).toBe(true);
          assertClose(found.distance, bruteForceNearest(spline, q).distance, { abs: 1e-12 }, `q ${q}`);
        }
      }
    });
  });

  test('a 1-D spline: the distance along the line', () => {
    const data = dataOf(HermiteSpline.interpolate([[0], [1], [3]], { method: 'natural' }));
    expect(distance(data, [2])).toBeLessThanOrEqual(4 * EPS);
    const end = nearest(data, [5]);
    expect([end.distance, end.u, end.segment, end.t]).toEqual([2, 2, 1, 1]);
  });

  test('at a shared knot the segment that starts there is reported (t = 0), and a closed seam is u_0', () => {
    // An L: straight (0,0)→(1,0), then straight (1,0)→(1,1), a corner at knot 1. (2, −1) is nearest to the corner.
    const corner = new HermiteSpline({
      points: [
        [0, 0],
        [1, 0],
        [1, 1],
      ],
      inTangents: [
        [1, 0],
        [1, 0],
        [0, 1],
      ],
      outTangents: [
        [1, 0],
        [0, 1],
        [0, 1],
      ],
    });
    const atKnot = nearest(dataOf(corner), [2, -1]);
    expect([atKnot.segment, atKnot.t, atKnot.u, atKnot.distance]).toEqual([1, 0, 1, Math.SQRT2]);
    expect(nearestSegment(dataOf(corner), [2, -1])).toBe(1);
    // A closed unit square with straight sides; (−1, −1) is nearest to the corner (0, 0), the seam.
    const square = [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ];
    const side = (i: number) => square[(i + 1) % 4]!.map((x, k) => x - square[i]![k]!);
    const closed = new HermiteSpline({
      points: square,
      inTangents: square.map((_, i) => side((i + 3) % 4)),
      outTangents: square.map((_, i) => side(i)),
      closed: true,
    });
    const seam = nearest(dataOf(closed), [-1, -1]);
    expect([seam.segment, seam.t, seam.u, seam.distance]).toEqual([0, 0, 0, Math.SQRT2]);
  });

  test('repeated and interleaved queries on two splines give identical answers (memoized hierarchy)', () => {
    const a = dataOf(parabola());
    const b = dataOf(HermiteSpline.interpolate(rng().points(50, 3), { method: 'catmull-rom' }));
    const first = [nearest(a, [0, 1]).u, nearest(b, [0.1, 0.2, 0.3]).u];
    const again = [nearest(a, [0, 1]).u, nearest(b, [0.1, 0.2, 0.3]).u];
    expect(again).toEqual(first);
  });
});

describe('nearest input validation', () => {
  const data = dataOf(parabola());
  test('q of the wrong length, a non-finite or non-numeric coordinate: errors naming q', () => {
    expect(() => nearest(data, [1, 2, 3])).toThrow(RangeError);
    expect(() => nearest(data, [1, 2, 3])).toThrow(/^q must have 2 coordinates/);
    expect(() => nearest(data, [1, Number.NaN])).toThrow(/q\[1\] must be a finite number, got NaN/);
    expect(() => distance(data, [Number.POSITIVE_INFINITY, 0])).toThrow(RangeError);
    expect(() => nearestSegment(data, ['1', 0] as unknown as number[])).toThrow(TypeError);
    expect(() => nearest(data, 5 as unknown as number[])).toThrow(/^q must be an array/);
  });

  test('an out whose point is not a long enough Float64Array is a TypeError naming out.point', () => {
    const bad = { u: 0, point: new Float64Array(1), distance: 0, segment: 0, t: 0 };
    expect(() => nearest(data, [0, 0], bad)).toThrow(/out\.point must be a Float64Array/);
  });
});
