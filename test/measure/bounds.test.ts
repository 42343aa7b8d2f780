import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { bounds, extrema, segmentBounds, segmentExtrema } from '../../src/measure/bounds.ts';
import { dataOf } from '../../src/spline.ts';
import { BEZIER_CUSP, PARABOLA, splineOf } from '../support/oracles.ts';
import { type Rng, rng, withSeed } from '../support/rng.ts';

const EPS = Number.EPSILON;

/** Bézier (0,0), (1,1), (0,1), (1,0): y = 3t(1 − t) peaks at 0.75 at the cusp t = ½; x′ = 3(1 − 2t)² ≥ 0. */
const cusp = () => splineOf(BEZIER_CUSP);

function randomSpline(r: Rng, scale = 1): HermiteSpline {
  const d = r.int(1, 4);
  const n = r.int(2, 10);
  const closed = n >= 3 && r.next() < 0.3;
  const points = r.points(n, d).map((p) => p.map((x) => x * scale));
  const knots = [0];
  for (let i = 1; i < n + (closed ? 1 : 0); i++) knots.push(knots[i - 1]! + r.uniform(0.2, 3));
  if (r.next() < 0.5) return HermiteSpline.interpolate(points, { method: 'natural', knots, closed });
  const tangents = r.points(n, d, -4 * scale, 4 * scale);
  return new HermiteSpline({ points, tangents, knots, closed });
}

describe('bounds', () => {
  test('the parabola (t, t²) is bounded by [0, 1]² exactly', () => {
    const b = bounds(dataOf(splineOf(PARABOLA)));
    expect([Array.from(b.min), Array.from(b.max)]).toEqual([
      [0, 0],
      [1, 1],
    ]);
  });

  test('an interior extremum is found exactly: the cusp curve reaches y = 0.75 at t = ½', () => {
    // Every coefficient and t = ½ are dyadic, so the extreme value is computed exactly.
    const b = bounds(dataOf(cusp()));
    expect([Array.from(b.min), Array.from(b.max)]).toEqual([
      [0, 0],
      [1, 0.75],
    ]);
  });

  test('property: bounds contain every dense sample and are touched by the samples to within the sampling error', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const perSegment = 2000;
      for (let i = 0; i < 60; i++) {
        const spline = randomSpline(r);
        const data = dataOf(spline);
        const d = spline.dimension;
        const { min, max } = bounds(data);
        const knots = spline.knots;
        const us: number[] = [];
        for (let s = 0; s < spline.segmentCount; s++) {
          for (let j = 0; j <= perSegment; j++) us.push(knots[s]! + (j / perSegment) * (knots[s + 1]! - knots[s]!));
        }
        const samples = spline.sampleAt(us);
        // Touch tolerance: next to an interior extremum t*, the nearest sample is ≤ Δt/2 = 1/(2·2000) away, and
        // |x(t) − x(t*)| ≤ ½·max|x″|·(Δt/2)² with |x″| ≤ 2|c2| + 6|c3| on [0, 1] (the derivative vanishes at t*).
        // Containment slack: each sample and each bound carry the rounding of one cubic evaluation, ≤ 8ε·Σ|c_j|.
        const touch = new Float64Array(d);
        const slack = new Float64Array(d);
        for (let s = 0; s < spline.segmentCount; s++) {
          for (let k = 0; k < d; k++) {
            const c = data.coefficients.subarray((s * d + k) * 4, (s * d + k) * 4 + 4);
            const curvatureBound = 2 * Math.abs(c[2]!) + 6 * Math.abs(c[3]!);
            touch[k] = Math.max(touch[k]!, 0.5 * curvatureBound * (0.5 / perSegment) ** 2);
            slack[k] = Math.max(slack[k]!, 8 * EPS * c.reduce((a, x) => a + Math.abs(x), 0));
          }
        }
        for (let k = 0; k < d; k++) {
          let lo = Number.POSITIVE_INFINITY;
          let hi = Number.NEGATIVE_INFINITY;
          for (let m = 0; m < us.length; m++) {
            lo = Math.min(lo, samples[m * d + k]!);
            hi = Math.max(hi, samples[m * d + k]!);
          }
          expect(lo, `spline ${i}, min[${k}] contains`).toBeGreaterThanOrEqual(min[k]! - slack[k]!);
          expect(hi, `spline ${i}, max[${k}] contains`).toBeLessThanOrEqual(max[k]! + slack[k]!);
          expect(lo - min[k]!, `spline ${i}, min[${k}] touched`).toBeLessThanOrEqual(touch[k]! + slack[k]!);
          expect(max[k]! - hi, `spline ${i}, max[${k}] touched`).toBeLessThanOrEqual(touch[k]! + slack[k]!);
        }
      }
    });
  });

  test('segmentBounds over a sub-range [t0, t1] matches the samples of that range', () => {
    const data = dataOf(cusp());
    const box = new Float64Array(4);
    segmentBounds(data, 0, 0, 0.25, box);
    // x(¼) = 3·(9/16)·¼ + 1/64 = 28/64, y(¼) = 9/16; both monotone on [0, ¼].
    expect(Array.from(box)).toEqual([0, 0, 28 / 64, 9 / 16]);
    segmentBounds(data, 0, 0.25, 0.75, box, 0);
    expect(Array.from(box)).toEqual([28 / 64, 9 / 16, 36 / 64, 0.75]);
  });

  test('degenerate: a zero-length spline is its point; 1e7 and 1e-7 scales stay finite and scale exactly', () => {
    const dot = bounds(
      dataOf(
        new HermiteSpline({
          points: [
            [2, -3],
            [2, -3],
          ],
          tangents: [
            [0, 0],
            [0, 0],
          ],
        }),
      ),
    );
    expect([Array.from(dot.min), Array.from(dot.max)]).toEqual([
      [2, -3],
      [2, -3],
    ]);
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 20; i++) {
        const seed = r.int(0, 2 ** 31);
        const unit = bounds(dataOf(randomSpline(rng(seed))));
        for (const scale of [1e-7, 1e7]) {
          const scaled = bounds(dataOf(randomSpline(rng(seed), scale)));
          for (let k = 0; k < unit.min.length; k++) {
            // Scaling every input by a power-of-ten scale rounds each coefficient once more: relative 1e-14.
            expect(Math.abs(scaled.min[k]! - unit.min[k]! * scale)).toBeLessThanOrEqual(1e-14 * scale * 10);
            expect(Math.abs(scaled.max[k]! - unit.max[k]! * scale)).toBeLessThanOrEqual(1e-14 * scale * 10);
          }
        }
      }
    });
  });

  test('out is reused', () => {
    const out = { min: new Float64Array(2), max: new Float64Array(2) };
    expect(bounds(dataOf(cusp()), out)).toBe(out);
    expect(Array.from(out.max)).toEqual([1, 0.75]);
  });
});

describe('extrema', () => {
  test('the cusp curve: x is stationary (a double root, no turn) and y peaks, both at u = ½', () => {
    const e = extrema(dataOf(cusp()));
    expect(Array.from(e.u)).toEqual([0.5, 0.5]);
    expect(Array.from(e.axis)).toEqual([0, 1]);
  });

  test('the parabola (t, t²) has no interior stationary point (y′ = 0 only at the knot t = 0)', () => {
    const e = extrema(dataOf(splineOf(PARABOLA)));
    expect(e.u.length).toBe(0);
    expect(e.axis.length).toBe(0);
  });

  test('property: sorted; the derivative vanishes there; every sign change of a derivative brackets an entry', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 60; i++) {
        const spline = randomSpline(r);
        const data = dataOf(spline);
        const d = spline.dimension;
        const { u, axis } = extrema(data);
        for (let j = 1; j < u.length; j++) expect(u[j]! >= u[j - 1]!).toBe(true);
        for (let j = 0; j < u.length; j++) {
          const { segment, t } = spline.locate(u[j]!);
          const c = data.coefficients.subarray((segment * d + axis[j]!) * 4);
          // x′(t) = c1 + 2c2·t + 3c3·t² at a root: zero up to its rounding and the root's own error (≈ ε·Σ|c|/…);
          // 1e-12·Σ|c_j| is a generous, scale-aware bound that a wrong root (off by > 1e-12) would exceed.
          const deriv = c[1]! + 2 * c[2]! * t + 3 * c[3]! * t * t;
          const size = Math.abs(c[1]!) + 2 * Math.abs(c[2]!) + 3 * Math.abs(c[3]!);
          expect(Math.abs(deriv)).toBeLessThanOrEqual(1e-12 * size);
        }
        // Dense derivative samples: a strict sign change between two samples of one segment needs an entry between.
        const knots = spline.knots;
        for (let s = 0; s < spline.segmentCount; s++) {
          for (let k = 0; k < d; k++) {
            const c = data.coefficients.subarray((s * d + k) * 4);
            const x1 = (t: number) => c[1]! + 2 * c[2]! * t + 3 * c[3]! * t * t;
            for (let j = 0; j < 200; j++) {
              const ta = j / 200;
              const tb = (j + 1) / 200;
              if (x1(ta) * x1(tb) >= 0) continue;
              const ua = knots[s]! + ta * (knots[s + 1]! - knots[s]!);
              const ub = knots[s]! + tb * (knots[s + 1]! - knots[s]!);
              const hit = Array.from(u).some((x, m) => axis[m] === k && x >= ua - 1e-12 && x <= ub + 1e-12);
              expect(hit, `segment ${s}, axis ${k}, t ∈ [${ta}, ${tb}]`).toBe(true);
            }
          }
        }
      }
    });
  });

  test('segmentExtrema: at most two, inside (t0, t1), none for a constant coordinate', () => {
    const data = dataOf(cusp());
    const out = new Float64Array(2);
    expect(segmentExtrema(data, 0, 1, out)).toBe(1);
    expect(out[0]).toBe(0.5);
    expect(segmentExtrema(data, 0, 1, out, 0.6, 1)).toBe(0);
    const flat = dataOf(
      new HermiteSpline({
        points: [
          [0, 5],
          [1, 5],
        ],
        tangents: [
          [1, 0],
          [1, 0],
        ],
      }),
    );
    expect(segmentExtrema(flat, 0, 1, out)).toBe(0);
  });
});
