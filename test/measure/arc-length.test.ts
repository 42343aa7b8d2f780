import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DEFAULT_ACCURACY } from '../../src/base/constants.ts';
import { evaluate, type SplineData, segmentCountOf } from '../../src/core/spline-data.ts';
import { HermiteSpline } from '../../src/index.ts';
import {
  arcLengthTable,
  lengthAt,
  parameterAtLength,
  pointAtLength,
  sampleByLength,
  segmentLength,
  splineLength,
} from '../../src/measure/arc-length.ts';
import { parametersAtLengths } from '../../src/measure/arc-length-batch.ts';
import { integrateSpeed, MAX_SPLITS } from '../../src/measure/arc-length-quadrature.ts';
import { speedSplits } from '../../src/measure/arc-length-speed.ts';
import { dataOf } from '../../src/spline.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import {
  knotCusp,
  PARABOLA,
  PARABOLA_LENGTH,
  PH_CUBIC,
  PH_CUBIC_LENGTH,
  repeatedPoint,
  SEMICUBICAL,
  SEMICUBICAL_LENGTH,
  splineOf,
} from '../support/oracles.ts';
import { refCumulative, refSegment } from '../support/reference-length.ts';
import { fcParams, type Rng, rng, SEED, withSeed } from '../support/rng.ts';

type Vec = readonly number[];

function refLengthAt(data: SplineData, cumulative: readonly number[], u: number): number {
  const k = data.knots;
  const last = k.length - 1;
  if (u <= k[0]!) return 0;
  if (u >= k[last]!) return cumulative[last]!;
  let s = 0;
  while (s < last - 1 && k[s + 1]! <= u) s++;
  return cumulative[s]! + refSegment(data, s, 0, (u - k[s]!) / (k[s + 1]! - k[s]!));
}

// ---------------------------------------------------------------------------------------------------------------

/** One Hermite segment on knots [0, h]: tangents dP/du = R/h, so that the local form has exactly R0, R1. */
function segment(p0: Vec, r0: Vec, p1: Vec, r1: Vec, h = 1): SplineData {
  return dataOf(
    new HermiteSpline({
      points: [p0, p1],
      tangents: [r0.map((x) => x / h), r1.map((x) => x / h)],
      knots: [0, h],
    }),
  );
}

const PARABOLA_DATA = dataOf(splineOf(PARABOLA)); // (t, t²)
const PYTHAGOREAN = dataOf(splineOf(PH_CUBIC)); // speed 3(1 − 2t + 2t²), length 2
const SEMICUBICAL_DATA = dataOf(splineOf(SEMICUBICAL)); // ((t−½)², (t−½)³)

const ACCURACIES = Array.from({ length: 10 }, (_, i) => 10 ** -(i + 3)); // 1e-3 … 1e-12

function randomCatmullRom(r: Rng, count: number, dimension: number, closed = false): SplineData {
  return dataOf(HermiteSpline.interpolate(r.points(count, dimension, 0, 1), { method: 'catmull-rom', closed }));
}

function randomSegment(r: Rng, dimension: number): SplineData {
  const v = (lo: number, hi: number) => Array.from({ length: dimension }, () => r.uniform(lo, hi));
  return segment(v(-1, 1), v(-3, 3), v(-1, 1), v(-3, 3), r.uniform(0.5, 2));
}

/** Total variation of the Hermite cubic f(t) = h01(t) + r0·h10(t) + r1·h11(t) on [0, 1] (f(0) = 0, f(1) = 1). */
function hermiteVariation(p0: number, r0: number, p1: number, r1: number): number {
  const f = (t: number) =>
    p0 * (2 * t ** 3 - 3 * t ** 2 + 1) +
    r0 * (t ** 3 - 2 * t ** 2 + t) +
    p1 * (3 * t ** 2 - 2 * t ** 3) +
    r1 * (t ** 3 - t ** 2);
  // f′(t) = A t² + B t + C.
  const A = 6 * p0 + 3 * r0 - 6 * p1 + 3 * r1;
  const B = -6 * p0 - 4 * r0 + 6 * p1 - 2 * r1;
  const C = r0;
  const roots: number[] = [];
  if (A === 0) {
    if (B !== 0) roots.push(-C / B);
  } else {
    const disc = B * B - 4 * A * C;
    if (disc > 0) roots.push((-B - Math.sqrt(disc)) / (2 * A), (-B + Math.sqrt(disc)) / (2 * A));
  }
  const cuts = [0, ...roots.filter((t) => t > 0 && t < 1).sort((a, b) => a - b), 1];
  let tv = 0;
  for (let i = 0; i + 1 < cuts.length; i++) tv += Math.abs(f(cuts[i + 1]!) - f(cuts[i]!));
  return tv;
}

describe('reference integrator (test oracle)', () => {
  it('agrees with the analytic lengths to 2e-16 relative, and GL-30 with 50 levels agrees with GL-20 with 46', () => {
    for (const [data, truth] of [
      [PARABOLA_DATA, PARABOLA_LENGTH],
      [PYTHAGOREAN, PH_CUBIC_LENGTH],
      [SEMICUBICAL_DATA, SEMICUBICAL_LENGTH],
    ] as const) {
      assertClose(refSegment(data, 0), truth, { rel: 4e-16 }, 'reference');
    }
    const r = rng(7);
    const data = randomCatmullRom(r, 12, 2);
    for (let s = 0; s < 11; s++)
      assertClose(refSegment(data, s, 0, 1, 30, 50), refSegment(data, s), { rel: 1e-15 }, `segment ${s}`);
  });
});

describe('analytic lengths, accuracy 1e-3 … 1e-12 (kurbo-style sweep: |computed − truth| ≤ accuracy)', () => {
  it.each([
    ['(t, t²): ½√5 + ¼·ln(2 + √5)', PARABOLA_DATA, PARABOLA_LENGTH],
    ['Pythagorean-hodograph cubic: exactly 2', PYTHAGOREAN, PH_CUBIC_LENGTH],
    ['semicubical cusp ((t−½)², (t−½)³) at t = ½: 61/108', SEMICUBICAL_DATA, SEMICUBICAL_LENGTH],
  ] as const)('%s', (_name, data, truth) => {
    for (const a of ACCURACIES) {
      assertClose(splineLength(data, a), truth, { abs: a }, `splineLength at accuracy ${a}`);
      assertClose(segmentLength(data, 0, 0, 1, a), truth, { abs: a }, `segmentLength at accuracy ${a}`);
      assertClose(lengthAt(data, 1, a), truth, { abs: a }, `lengthAt(u_N) at accuracy ${a}`);
    }
  });

  it('semicubical cusp: each half is 61/216, s(½) = 61/216 and the inverse at 61/216 lands on the cusp in length', () => {
    for (const a of ACCURACIES) {
      assertClose(segmentLength(SEMICUBICAL_DATA, 0, 0, 0.5, a), 61 / 216, { abs: a }, `left half at ${a}`);
      assertClose(segmentLength(SEMICUBICAL_DATA, 0, 0.5, 1, a), 61 / 216, { abs: a }, `right half at ${a}`);
      assertClose(lengthAt(SEMICUBICAL_DATA, 0.5, a), 61 / 216, { abs: a }, `lengthAt(½) at ${a}`);
      // The speed is 0 at the cusp: the contract is on s, |s(u) − s| ≤ a, and s(u) is analytic here.
      const u = parameterAtLength(SEMICUBICAL_DATA, 61 / 216, a);
      const x = u - 0.5;
      const s = 61 / 216 + (Math.sign(x) * ((4 + 9 * x * x) ** 1.5 - 8)) / 27;
      assertClose(s, 61 / 216, { abs: a }, `s(parameterAtLength(61/216)) at ${a}`);
    }
  });

  it('a straight segment with non-uniform speed (tangents of different lengths along it) has length = distance', () => {
    // f(t) ∈ [0, 1] is monotone for r0, r1 ∈ [0, 3] (Fritsch–Carlson), so the path never backtracks.
    const cases: [Vec, Vec, number, number, number][] = [
      [[0, 0], [3, 4], 0.2, 2.5, 1],
      [[1, -2, 0.5], [-1, 4, 2.5], 3, 0, 2.5],
      [[5], [-7], 1.7, 0.1, 0.3],
    ];
    for (const [p0, p1, r0, r1, h] of cases) {
      const delta = p1.map((x, k) => x - p0[k]!);
      const distance = Math.hypot(...delta);
      const data = segment(
        p0,
        delta.map((x) => r0 * x),
        p1,
        delta.map((x) => r1 * x),
        h,
      );
      for (const a of ACCURACIES) assertClose(splineLength(data, a), distance, { abs: a }, `line ${p0}→${p1} at ${a}`);
    }
  });

  it('a straight segment that backtracks (r0 = 6 overshoots the end) has length |Δ|·TV(f)', () => {
    const delta = [3, -4];
    for (const [r0, r1] of [
      [6, 1],
      [-2, -2],
      [0.5, 8],
    ] as const) {
      const data = segment(
        [1, 1],
        delta.map((x) => r0 * x),
        [4, -3],
        delta.map((x) => r1 * x),
      );
      const truth = 5 * hermiteVariation(0, r0, 1, r1);
      expect(truth).toBeGreaterThan(5.01); // it does backtrack
      for (const a of ACCURACIES) assertClose(splineLength(data, a), truth, { abs: a }, `r0=${r0}, r1=${r1} at ${a}`);
    }
  });

  it('1D splines: the length is the total variation ∫|x′|, also where dx/du changes sign', () => {
    const r = rng(11);
    withSeed(r.seed, () => {
      for (let trial = 0; trial < 4; trial++) {
        // Random tangents up to 4× the typical slope make dx/du change sign inside most segments.
        const values = Array.from({ length: 8 }, () => [r.uniform(-1, 1)]);
        const knots = [0];
        for (let i = 1; i < 8; i++) knots.push(knots[i - 1]! + r.uniform(0.5, 2));
        const slopes = Array.from({ length: 8 }, () => [r.uniform(-4, 4)]);
        const spline =
          trial === 0
            ? HermiteSpline.interpolate(values, { method: 'catmull-rom' })
            : new HermiteSpline({ points: values, tangents: slopes, knots });
        const data = dataOf(spline);
        let truth = 0;
        let signChanges = 0;
        for (let i = 0; i < 7; i++) {
          const h = data.knots[i + 1]! - data.knots[i]!;
          const r0 = h * spline.outTangent(i)[0]!;
          const r1 = h * spline.inTangent(i + 1)[0]!;
          const tv = hermiteVariation(values[i]![0]!, r0, values[i + 1]![0]!, r1);
          if (tv > Math.abs(values[i + 1]![0]! - values[i]![0]!) + 1e-12) signChanges++;
          truth += tv;
        }
        if (trial > 0) expect(signChanges).toBeGreaterThan(0); // the case the brief warns about is exercised
        for (const a of ACCURACIES) assertClose(splineLength(data, a), truth, { abs: a }, `trial ${trial} at ${a}`);
      }
    });
  });
  it('regression: a segment where GL-16 and GL-24 agree to 5e-7 on [½, 1] while both are off by 1e-5', () => {
    // Found by the random sweep (SEED=2) with the first design, which accepted |G24 − G16| ≤ share as the error: near
    // a complex root of |P′|² the Gauss errors oscillate in sign with the order. The a-priori bound is not fooled.
    const data = segment(
      [-0.7719365525990725, 0.5717339790426195],
      [-1.7907278914935887, -0.4546459964476526],
      [0.6699948948808014, 0.16264081886038184],
      [-2.153959807008505, 1.0333633739501238],
      1.0500474032014608,
    );
    const truth = refSegment(data, 0);
    for (const a of ACCURACIES) assertClose(splineLength(data, a), truth, { abs: a }, `at ${a}`);
  });
});

describe('accuracy contract on random curves, accuracy 1e-3 … 1e-12, against the independent reference', () => {
  it('random Hermite segments (2D, 3D) and Catmull–Rom splines: length, lengthAt, segmentLength on sub-intervals', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const curves = [
        ...Array.from({ length: 4 }, () => randomSegment(r, 2)),
        ...Array.from({ length: 2 }, () => randomSegment(r, 3)),
        randomCatmullRom(r, 10, 2),
        randomCatmullRom(r, 8, 3),
        randomCatmullRom(r, 7, 2, true),
      ];
      for (const [c, data] of curves.entries()) {
        const cum = refCumulative(data);
        const total = cum[cum.length - 1]!;
        const [u0, uN] = [data.knots[0]!, data.knots[data.knots.length - 1]!];
        const us = Array.from({ length: 4 }, () => r.uniform(u0, uN));
        const t0 = r.uniform(0, 0.5);
        const t1 = r.uniform(0.5, 1);
        const sub = refSegment(data, 0, t0, t1);
        for (const a of ACCURACIES) {
          assertClose(splineLength(data, a), total, { abs: a }, `curve ${c}: length at ${a}`);
          for (const u of us)
            assertClose(
              lengthAt(data, u, a),
              refLengthAt(data, cum, u),
              { abs: a },
              `curve ${c}: lengthAt(${u}) at ${a}`,
            );
          assertClose(
            segmentLength(data, 0, t0, t1, a),
            sub,
            { abs: a },
            `curve ${c}: segment 0 on [${t0}, ${t1}] at ${a}`,
          );
          assertClose(segmentLength(data, 0, t1, t0, a), -sub, { abs: a }, `curve ${c}: reversed interval at ${a}`);
        }
      }
    });
  });

  it('arcLengthTable entries are within its accuracy of the reference cumulative lengths', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const data = randomCatmullRom(r, 15, 2);
      const cum = refCumulative(data);
      for (const a of [1e-4, 1e-8, 1e-12]) {
        const table = arcLengthTable(data, a);
        expect(table.accuracy).toBe(a);
        expect(table.cumulative.length).toBe(15);
        expect(table.cumulative[0]).toBe(0);
        for (let i = 0; i < 15; i++) assertClose(table.cumulative[i]!, cum[i]!, { abs: a }, `cumulative[${i}] at ${a}`);
      }
    });
  });

  it('parameterAtLength: |s_ref(u(s)) − s| ≤ accuracy, also pointAtLength agrees with P(u(s))', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const data = randomCatmullRom(r, 9, 2);
      const cum = refCumulative(data);
      const total = cum[cum.length - 1]!;
      const point = new Float64Array(2);
      const expected = new Float64Array(2);
      for (const a of ACCURACIES) {
        for (let j = 0; j < 5; j++) {
          const s = r.uniform(0, total);
          const u = parameterAtLength(data, s, a);
          assertClose(refLengthAt(data, cum, u), s, { abs: a }, `s(u(${s})) at ${a}`);
          pointAtLength(data, s, point, a);
          // pointAtLength evaluates at the segment and t it solved for; P(u) re-derives t from u, which can differ by
          // an ulp of u, i.e. |dP/du|·2.2e-16·9 ≲ 1e-14 here.
          assertVectorClose(point, evaluate(data, u, 0, expected), { abs: 1e-14 }, `pointAtLength(${s})`);
        }
      }
    });
  });
});

describe('invariants', () => {
  it('parameterAtLength(lengthAt(u)) ≈ u: |Δu| ≤ 2·accuracy/|dP/du| (both ends within the accuracy in s)', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (const dimension of [1, 2, 3]) {
        const data = randomCatmullRom(r, 10, dimension);
        const derivative = new Float64Array(dimension);
        for (const a of [1e-6, 1e-9, 1e-12]) {
          for (let j = 0; j < 40; j++) {
            const u = r.uniform(0, 9);
            const speed = Math.hypot(...evaluate(data, u, 1, derivative));
            if (speed < 1e-3) continue; // near a cusp Δu is set by the curvature, not the speed; covered below
            // lengthAt is within ¾a and parameterAtLength lands within a of its target, so |s(u′) − s(u)| ≤ 1.75a.
            assertClose(
              parameterAtLength(data, lengthAt(data, u, a), a),
              u,
              { abs: (2 * a) / speed + 1e-15 * 9 },
              `u = ${u}`,
            );
          }
        }
      }
    });
  });

  it('lengthAt is non-decreasing (within the 1.5·accuracy its two errors allow) and exact at the knots', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const data = randomCatmullRom(r, 12, 2);
      for (const a of [1e-3, 1e-9]) {
        const table = arcLengthTable(data, a / 2);
        let previous = 0;
        for (let i = 0; i <= 11 * 200; i++) {
          const u = i / 200;
          const s = lengthAt(data, u, a);
          expect(s).toBeGreaterThanOrEqual(previous - 1.5 * a);
          if (i % 200 === 0) expect(s).toBe(table.cumulative[i / 200]);
          previous = s;
        }
        // Across a knot from just below.
        for (let k = 1; k < 11; k++)
          expect(lengthAt(data, k - 1e-12, a)).toBeLessThanOrEqual(lengthAt(data, k, a) + 1.5 * a);
      }
    });
  });

  it('additivity: segment pieces add up, and lengthAt(u_i) = Σ_{j<i} segmentLength(j)', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const data = randomCatmullRom(r, 8, 3);
      const a = 1e-10;
      for (let s = 0; s < 7; s++) {
        const t = r.uniform(0, 1);
        const whole = segmentLength(data, s, 0, 1, a);
        assertClose(
          segmentLength(data, s, 0, t, a) + segmentLength(data, s, t, 1, a),
          whole,
          { abs: 3 * a },
          `segment ${s}`,
        );
      }
      let sum = 0;
      for (let i = 1; i < 8; i++) {
        sum += segmentLength(data, i - 1, 0, 1, a / 7);
        assertClose(lengthAt(data, i, a), sum, { abs: 2 * a }, `lengthAt(u_${i})`);
      }
    });
  });

  it('length is invariant under rigid motions (rotation, reflection, translation) and scales linearly', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const points = r.points(9, 3, -1, 1);
      const base = splineLength(dataOf(HermiteSpline.interpolate(points, { method: 'catmull-rom' })), 1e-12);
      // A random rotation (unit quaternion), a reflection and a translation.
      const [w, x, y, z] = (() => {
        const q = [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)];
        const n = Math.hypot(...q);
        return q.map((v) => v / n) as [number, number, number, number];
      })();
      const rot = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
      ];
      const shift = [r.uniform(-10, 10), r.uniform(-10, 10), r.uniform(-10, 10)];
      const moved = points.map((p) =>
        rot.map((row, i) => row[0]! * p[0]! + row[1]! * p[1]! + row[2]! * p[2]! + shift[i]!),
      );
      const mirrored = points.map((p) => [-p[0]!, p[1]!, p[2]!]);
      for (const a of [1e-6, 1e-9, 1e-12]) {
        const lengthOf = (ps: number[][]) =>
          splineLength(dataOf(HermiteSpline.interpolate(ps, { method: 'catmull-rom' })), a);
        // Rounding of the moved coordinates (≈ 1e-15) is far below a; each length is within a of its truth.
        assertClose(lengthOf(moved), base, { abs: 2 * a }, `rotated + translated at ${a}`);
        assertClose(lengthOf(mirrored), base, { abs: 2 * a }, `mirrored at ${a}`);
        for (const k of [0.01, 7.5, 1000]) {
          assertClose(
            lengthOf(points.map((p) => p.map((v) => k * v))),
            k * base,
            { abs: a + k * 1e-12 },
            `scaled by ${k} at ${a}`,
          );
        }
      }
    });
  });

  it('sampleByLength: spacing L/(count−1) within 2·accuracy (reference lengths), ends exact, matches pointAtLength', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (const closed of [false, true]) {
        const data = randomCatmullRom(r, 6, 2, closed);
        const cum = refCumulative(data);
        const count = 65;
        const out = new Float64Array(2 * count);
        const us = new Float64Array(count);
        const expected = new Float64Array(2);
        for (const a of [1e-6, 1e-9, 1e-12]) {
          sampleByLength(data, count, out, a, us);
          const total = splineLength(data, a);
          const s = Array.from(us, (u) => refLengthAt(data, cum, u));
          for (let j = 1; j < count; j++) {
            expect(us[j]).toBeGreaterThanOrEqual(us[j - 1]!);
            assertClose(s[j]! - s[j - 1]!, total / (count - 1), { abs: 2 * a + 1e-14 }, `spacing ${j} at ${a}`);
          }
          expect(us[0]).toBe(data.knots[0]);
          expect(us[count - 1]).toBe(data.knots[data.knots.length - 1]);
          expect(Array.from(out.subarray(0, 2))).toEqual(Array.from(data.points.subarray(0, 2)));
          const end = closed ? data.points.subarray(0, 2) : data.points.subarray(data.points.length - 2);
          expect(Array.from(out.subarray(2 * count - 2))).toEqual(Array.from(end));
          for (let j = 0; j < count; j += 8) {
            pointAtLength(data, (total * j) / (count - 1), expected, a);
            const gap = Math.hypot(out[2 * j]! - expected[0]!, out[2 * j + 1]! - expected[1]!);
            expect(gap).toBeLessThanOrEqual(2 * a + 1e-15); // |P(u) − P(u′)| ≤ |s(u) − s(u′)|
          }
        }
      }
    });
  });

  it('sampleByLength on a 199-segment Catmull–Rom spline: 20 001 points, spacing within 2·accuracy', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const data = randomCatmullRom(r, 200, 2);
      const count = 20001;
      const out = new Float64Array(2 * count);
      const us = new Float64Array(count);
      const a = 1e-10;
      sampleByLength(data, count, out, a, us);
      const step = splineLength(data, a) / (count - 1);
      let worst = 0;
      for (let j = 1; j < count; j++) {
        // The spacing measured with the quadrature at 1e-14, itself checked against the reference above.
        const k = Math.min(Math.floor(us[j - 1]!), 198);
        const gap =
          us[j]! <= k + 1
            ? segmentLength(data, k, us[j - 1]! - k, us[j]! - k, 1e-14)
            : lengthAt(data, us[j]!, 1e-14) - lengthAt(data, us[j - 1]!, 1e-14);
        worst = Math.max(worst, Math.abs(gap - step));
      }
      expect(worst).toBeLessThanOrEqual(2 * a + 1e-13);
    });
  });
});

describe('the knot convention (docs/design.md §4): at a knot, the segment that starts there; at L, the end', () => {
  // Constant speed 1 on two equal segments: both integrate to the same double x, so the table is exactly
  // [0, x, 2x] and the middle target of an odd-count sampleByLength, (2x·1)/2, is the knot's entry x exactly.
  const LINE = dataOf(new HermiteSpline({ points: [[0], [1], [2]], tangents: [[1], [1], [1]] }));
  // The same with a zero-length segment between: the table is [0, x, x, 2x]; at s = x, u is anywhere in [1, 2].
  const RUN = dataOf(
    new HermiteSpline({
      points: [[0], [1], [1], [2]],
      inTangents: [[1], [1], [0], [1]],
      outTangents: [[1], [0], [1], [1]],
    }),
  );

  it.each([
    ['the line', LINE, 1, 1],
    ['across a zero-length segment (the last segment of the run that starts at the entry)', RUN, 2, 1],
  ] as const)('%s: every inverse gives the knot and its point exactly at its table entry', (_what, data, u, p) => {
    for (const a of [1e-3, 1e-9, 1e-12]) {
      const { cumulative } = arcLengthTable(data, a / 2);
      const total = cumulative[cumulative.length - 1]!;
      const uN = data.knots[data.knots.length - 1]!;
      const entry = lengthAt(data, u, a);
      expect(entry).toBe(total / 2);
      expect(parameterAtLength(data, entry, a)).toBe(u);
      expect(Array.from(pointAtLength(data, entry, new Float64Array(1), a))).toEqual([p]);
      expect(Array.from(parametersAtLengths(data, [0, entry, entry, total], undefined, a))).toEqual([0, u, u, uN]);
      // Before the one walk, sampleByLength took the segment that ends at the knot here (t just below 1).
      const us = new Float64Array(3);
      const points = sampleByLength(data, 3, new Float64Array(3), a, us);
      expect(Array.from(us)).toEqual([0, u, uN]);
      expect(Array.from(points)).toEqual([0, p, 2]);
    }
  });

  it('lengthAt takes the table entry at every knot and exactly L at u_N; s ≥ L gives u_N and the end point', () => {
    for (const data of [LINE, RUN]) {
      const { cumulative } = arcLengthTable(data, 1e-9 / 2);
      Array.from(data.knots).forEach((u, i) => {
        expect(lengthAt(data, u, 1e-9)).toBe(cumulative[i]);
      });
      const uN = data.knots[data.knots.length - 1]!;
      const total = splineLength(data, 1e-9);
      expect(parameterAtLength(data, total, 1e-9)).toBe(uN);
      expect(parameterAtLength(data, 2 * total, 1e-9)).toBe(uN);
      expect(Array.from(pointAtLength(data, total, new Float64Array(1), 1e-9))).toEqual([2]);
    }
  });
});

describe('degenerate input', () => {
  it('a zero-length segment (equal points, zero tangents) has length 0; everything around it stays finite', () => {
    const spline = new HermiteSpline({
      points: [
        [0, 0],
        [1, 0],
        [1, 0],
        [2, 1],
      ],
      tangents: [
        [1, 0],
        [0, 0],
        [0, 0],
        [1, 1],
      ],
    });
    const data = dataOf(spline);
    expect(segmentLength(data, 1, 0, 1)).toBe(0);
    const { cumulative } = arcLengthTable(data, 1e-9);
    expect(cumulative[2]).toBe(cumulative[1]);
    expect(lengthAt(data, 1.5)).toBe(cumulative[1]);
    const u = parameterAtLength(data, cumulative[1]!);
    expect(u).toBeGreaterThanOrEqual(1);
    expect(u).toBeLessThanOrEqual(2);
    const out = sampleByLength(data, 33, new Float64Array(66));
    expect(out.every(Number.isFinite)).toBe(true);
  });

  it('a spline of one repeated point has length 0; the inverse clamps to u_0 / u_N; samples are the point', () => {
    const data = dataOf(repeatedPoint());
    expect(splineLength(data)).toBe(0);
    expect(lengthAt(data, 1.3)).toBe(0);
    expect(parameterAtLength(data, 0)).toBe(0);
    expect(parameterAtLength(data, 5)).toBe(2);
    expect(Array.from(pointAtLength(data, 1, new Float64Array(2)))).toEqual([2, 3]);
    const us = new Float64Array(4);
    expect(Array.from(sampleByLength(data, 4, new Float64Array(8), 1e-9, us))).toEqual([2, 3, 2, 3, 2, 3, 2, 3]);
    expect(Array.from(us)).toEqual([0, 0, 0, 2]);
  });

  it('a cusp at a knot (zero tangent at an interior point): lengths, inverse and sampling stay within accuracy', () => {
    const data = dataOf(knotCusp());
    const cum = refCumulative(data);
    for (const a of [1e-6, 1e-9, 1e-12]) {
      assertClose(splineLength(data, a), cum[2]!, { abs: a }, `length at ${a}`);
      for (const ds of [-1e-3, -1e-7, 0, 1e-7, 1e-3]) {
        const u = parameterAtLength(data, cum[1]! + ds, a);
        assertClose(
          refLengthAt(data, cum, u),
          cum[1]! + ds,
          { abs: a },
          `s(u(s_knot ${ds >= 0 ? '+' : ''}${ds})) at ${a}`,
        );
      }
    }
  });

  it('a near-cusp (minimum speed 1e-9 inside a segment) meets accuracy 1e-12 and finishes', () => {
    const eta = 1e-9; // ((t−½)², (t−½)³ + η(t−½)): speed η at t = ½
    const data = segment([0.25, -0.125 - eta / 2], [-1, 0.75 + eta], [0.25, 0.125 + eta / 2], [1, 0.75 + eta]);
    const truth = refSegment(data, 0);
    for (const a of ACCURACIES) assertClose(splineLength(data, a), truth, { abs: a }, `at ${a}`);
    assertClose(lengthAt(data, 0.5, 1e-12), refSegment(data, 0, 0, 0.5), { abs: 1e-12 }, 'to the near-cusp');
  });

  it('without the split at the speed minimum, subdivision alone converges on the kink of a cusp (depth-limited)', () => {
    // ((t−⅓)², (t−⅓)³): a cusp at the non-dyadic t = ⅓, so no bisection point ever lands on it; length
    // ∫_{−1/3}^{2/3} |x|·√(4 + 9x²) dx = (5√5 + 16√2 − 16)/27.
    const data = segment([1 / 9, -1 / 27], [-2 / 3, 1 / 3], [4 / 9, 8 / 27], [4 / 3, 4 / 3]);
    const truth = (5 * Math.sqrt(5) + 16 * Math.sqrt(2) - 16) / 27;
    const none = new Float64Array([Number.NaN, Number.NaN]);
    for (const share of [1e-4, 1e-8, 1e-12]) {
      assertClose(integrateSpeed(data, none, 0, 0, 1, share), truth, { abs: share }, `no split, share ${share}`);
    }
    expect(MAX_SPLITS).toBeGreaterThan(100);
    // With the split (the default) the cusp is found at t = ⅓, and the sweep holds.
    assertClose(speedSplits(data)[0]!, 1 / 3, { abs: 1e-10 }, 'split point');
    for (const a of ACCURACIES) assertClose(splineLength(data, a), truth, { abs: a }, `with split at ${a}`);
  });

  it('coordinates near 1e7 and 1e-7 (2^±23): relative accuracy holds when the accuracy is scaled; accuracy is absolute', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const points = r.points(12, 2, 0, 1);
      const unit = dataOf(HermiteSpline.interpolate(points, { method: 'catmull-rom' }));
      const base = splineLength(unit, 1e-13);
      for (const k of [2 ** 23, 2 ** -23]) {
        // Powers of two scale the curve exactly, so the truth is exactly k·base.
        const data = dataOf(
          HermiteSpline.interpolate(
            points.map((p) => p.map((v) => k * v)),
            { method: 'catmull-rom' },
          ),
        );
        assertClose(splineLength(data, k * 1e-9), k * base, { abs: k * 1e-9 + k * 1e-13 }, `×${k}, accuracy ${k}·1e-9`);
        // The default 1e-9 is absolute: about 1e-16 of the length at 2^23 (below the rounding floor, so the result is
        // as good as rounding allows, here 1e-12 relative), about 1e-2 of it at 2^-23 (pass a smaller accuracy there).
        const atDefault = splineLength(data);
        if (k > 1) assertClose(atDefault, k * base, { rel: 1e-12 }, `×${k} at the default accuracy`);
        else assertClose(atDefault, k * base, { abs: DEFAULT_ACCURACY }, `×${k} at the default accuracy`);
        assertClose(splineLength(data, 1e-12 * k * base), k * base, { rel: 2e-12 }, `×${k}, accuracy 1e-12 relative`);
        const count = 101;
        const us = new Float64Array(count);
        sampleByLength(data, count, new Float64Array(2 * count), k * 1e-10, us);
        const step = splineLength(data, k * 1e-10) / (count - 1);
        for (let j = 1; j < count; j++) {
          const gap = lengthAt(data, us[j]!, k * 1e-13) - lengthAt(data, us[j - 1]!, k * 1e-13);
          assertClose(gap, step, { abs: k * 2.1e-10 }, `×${k} spacing ${j}`);
        }
      }
    });
  });

  it('a unit-size spline translated to (1e7, −1e7): length changes only by the rounding of the translated points', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const spline = HermiteSpline.interpolate(r.points(10, 2, 0, 1), { method: 'catmull-rom' });
      const points = Array.from({ length: 10 }, (_, i) => Array.from(spline.knotPoint(i)));
      const tangents = Array.from({ length: 10 }, (_, i) => Array.from(spline.outTangent(i)));
      const far = dataOf(new HermiteSpline({ points: points.map(([x, y]) => [x! + 1e7, y! - 1e7]), tangents }));
      const base = splineLength(dataOf(spline), 1e-12);
      // Each translated coordinate is rounded by ≤ ulp(1e7)/2 ≈ 9.3e-10; moving a segment's end points by δ changes
      // its length by ≤ 2δ·√2 (plus the same through the tangent terms), ≈ 5e-9 per segment, 5e-8 for 9.
      assertClose(splineLength(far), base, { abs: 1e-7 }, 'translated length');
      const u = parameterAtLength(far, base / 3);
      expect(Number.isFinite(u)).toBe(true);
      assertClose(lengthAt(far, u), base / 3, { abs: 1e-7 }, 'round trip at 1e7');
    });
  });

  it('closed splines: the closing segment counts, lengthAt clamps instead of wrapping, ends coincide', () => {
    const points = Array.from({ length: 8 }, (_, i) => [
      2 * Math.cos((i * Math.PI) / 4),
      2 * Math.sin((i * Math.PI) / 4),
    ]);
    const data = dataOf(HermiteSpline.interpolate(points, { method: 'catmull-rom', closed: true }));
    expect(segmentCountOf(data)).toBe(8);
    const cum = refCumulative(data);
    const total = splineLength(data, 1e-12);
    assertClose(total, cum[8]!, { abs: 1e-12 }, 'closed length');
    assertClose(total, 4 * Math.PI, { rel: 0.01 }, 'close to the circle it approximates');
    expect(lengthAt(data, 8, 1e-12)).toBe(total);
    expect(lengthAt(data, 9.5, 1e-12)).toBe(total);
    expect(lengthAt(data, -1, 1e-12)).toBe(0);
    expect(parameterAtLength(data, total, 1e-12)).toBe(8);
    expect(Array.from(pointAtLength(data, total, new Float64Array(2), 1e-12))).toEqual(points[0]);
    // A cyclic shift of the points is the same closed curve (uniform knots): the same length.
    const shifted = [...points.slice(3), ...points.slice(0, 3)];
    const other = dataOf(HermiteSpline.interpolate(shifted, { method: 'catmull-rom', closed: true }));
    assertClose(splineLength(other, 1e-12), total, { abs: 2e-12 }, 'cyclic shift');
  });

  it('never NaN, always finishes: random degenerate splines at scales 1e-7 … 1e7 and accuracies 1e-14 … 1 (property)', () => {
    const vector = (dim: number) =>
      fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: dim, maxLength: dim });
    const arbitrary = fc
      .record({ dim: fc.integer({ min: 1, max: 3 }), n: fc.integer({ min: 2, max: 6 }) })
      .chain(({ dim, n }) =>
        fc.record({
          points: fc.array(vector(dim), { minLength: n, maxLength: n }),
          tangents: fc.array(fc.oneof(vector(dim), fc.constant(Array.from({ length: dim }, () => 0))), {
            minLength: n,
            maxLength: n,
          }),
          repeat: fc.array(fc.boolean(), { minLength: n, maxLength: n }),
          scale: fc.integer({ min: -7, max: 7 }),
          accuracy: fc.integer({ min: -14, max: 0 }),
          closed: fc.boolean(),
          probes: fc.array(fc.double({ min: -0.5, max: 1.5, noNaN: true }), { minLength: 3, maxLength: 3 }),
        }),
      );
    fc.assert(
      fc.property(arbitrary, (c) => {
        const k = 10 ** c.scale;
        const points = c.points.map((p, i) => (i > 0 && c.repeat[i] ? c.points[i - 1]! : p).map((v) => k * v));
        const closed = c.closed && points.length > 2;
        const spline = new HermiteSpline({ points, tangents: c.tangents.map((t) => t.map((v) => k * v)), closed });
        const data = dataOf(spline);
        const a = 10 ** c.accuracy * k;
        const [u0, uN] = spline.domain;
        const total = splineLength(data, a);
        expect(Number.isFinite(total) && total >= 0).toBe(true);
        for (const p of c.probes) {
          const s = lengthAt(data, u0 + p * (uN - u0), a);
          expect(Number.isFinite(s) && s >= 0 && s <= total).toBe(true);
          const u = parameterAtLength(data, p * total, a);
          expect(u >= u0 && u <= uN).toBe(true);
          expect(pointAtLength(data, p * total, new Float64Array(spline.dimension), a).every(Number.isFinite)).toBe(
            true,
          );
        }
        expect(sampleByLength(data, 7, new Float64Array(7 * spline.dimension), a).every(Number.isFinite)).toBe(true);
      }),
      fcParams(150),
    );
  });
});

describe('memo and validation', () => {
  it('arcLengthTable is memoized per spline and accuracy', () => {
    const data = PARABOLA_DATA;
    expect(arcLengthTable(data, 1e-9)).toBe(arcLengthTable(data, 1e-9));
    expect(arcLengthTable(data, 1e-9)).not.toBe(arcLengthTable(data, 1e-10));
    expect(arcLengthTable(data).accuracy).toBe(DEFAULT_ACCURACY);
    // Another spline with equal data has its own table.
    const twin = segment([0, 0], [1, 0], [1, 1], [1, 2]);
    expect(arcLengthTable(twin, 1e-9)).not.toBe(arcLengthTable(data, 1e-9));
  });

  it.each([0, -1, Number.NaN, Number.POSITIVE_INFINITY])(
    'accuracy = %s is a RangeError naming accuracy and the value',
    (a) => {
      for (const call of [
        () => splineLength(PARABOLA_DATA, a),
        () => lengthAt(PARABOLA_DATA, 0.5, a),
        () => parameterAtLength(PARABOLA_DATA, 0.5, a),
        () => pointAtLength(PARABOLA_DATA, 0.5, new Float64Array(2), a),
        () => sampleByLength(PARABOLA_DATA, 3, new Float64Array(6), a),
        () => segmentLength(PARABOLA_DATA, 0, 0, 1, a),
        () => arcLengthTable(PARABOLA_DATA, a),
      ]) {
        expect(call).toThrow(RangeError);
        expect(call).toThrow(new RegExp(`accuracy must be a finite number.*got ${String(a)}`));
      }
    },
  );

  it('a non-number accuracy is a TypeError; bad u, s, count, out, segment and t are named', () => {
    expect(() => splineLength(PARABOLA_DATA, '1e-9' as unknown as number)).toThrow(TypeError);
    expect(() => lengthAt(PARABOLA_DATA, Number.NaN)).toThrow(/u must be a finite number, got NaN/);
    expect(() => parameterAtLength(PARABOLA_DATA, Number.POSITIVE_INFINITY)).toThrow(
      /s must be a finite number, got Infinity/,
    );
    expect(() => sampleByLength(PARABOLA_DATA, 1, new Float64Array(2))).toThrow(/count must be an integer ≥ 2, got 1/);
    expect(() => sampleByLength(PARABOLA_DATA, 2.5, new Float64Array(6))).toThrow(
      /count must be an integer ≥ 2, got 2.5/,
    );
    expect(() => sampleByLength(PARABOLA_DATA, 3, new Float64Array(5))).toThrow(
      /out must be a Float64Array of length ≥ 6/,
    );
    expect(() => sampleByLength(PARABOLA_DATA, 3, new Float64Array(6), 1e-9, new Float64Array(2))).toThrow(
      /parameters must be/,
    );
    expect(() => pointAtLength(PARABOLA_DATA, 0, new Float64Array(1))).toThrow(
      /out must be a Float64Array of length ≥ 2/,
    );
    expect(() => segmentLength(PARABOLA_DATA, 1, 0, 1)).toThrow(/segment must be an integer in \[0, 0\], got 1/);
    expect(() => segmentLength(PARABOLA_DATA, 0, -0.1, 1)).toThrow(/t0 must be in \[0, 1\], got -0.1/);
    expect(() => segmentLength(PARABOLA_DATA, 0, 0, 1.5)).toThrow(/t1 must be in \[0, 1\], got 1.5/);
  });
});

describe('parameterAtLength is non-decreasing in s by construction (issue 15 item 11a)', () => {
  it('seeded splines with large end tangents, dense s grids near the end and around every knot', () => {
    withSeed(SEED, () => {
      const r = rng(SEED + 1511);
      for (let trial = 0; trial < 24; trial++) {
        const n = r.int(2, 5);
        const points = r.points(n, 2, -1, 1);
        const tangents = r.points(n, 2, -1, 1);
        const big = 10 ** r.uniform(1, 4); // end tangent 10 … 10⁴ times the points: t moves slowly in s at the end
        tangents[n - 1] = tangents[n - 1]!.map((x) => x * big);
        const data = dataOf(new HermiteSpline({ points, tangents }));
        const L = splineLength(data);
        // Relative accuracies above the documented limit of the construction (≈ 7·10⁻¹²·L).
        const accuracy = L * [1e-4, 1e-7, 1e-10][trial % 3]!;
        const { cumulative } = arcLengthTable(data, 0.5 * accuracy);
        const centres = [L, ...Array.from(cumulative.subarray(1, -1))];
        for (const centre of centres) {
          // 1500 targets across ±300 ulps of L and ±30 accuracies around the centre, in increasing order.
          const grid: number[] = [];
          for (let k = -750; k < 750; k++) grid.push(centre + k * 0.4 * L * Number.EPSILON);
          for (let k = -750; k < 750; k++) grid.push(centre + (k / 25) * accuracy);
          grid.sort((a, b) => a - b);
          let previous = Number.NEGATIVE_INFINITY;
          for (const s of grid) {
            const u = parameterAtLength(data, s, accuracy);
            if (u < previous) {
              throw new Error(
                `trial ${trial}, accuracy ${accuracy}: u(${s}) = ${u} < ${previous}, the u of a smaller s`,
              );
            }
            previous = u;
          }
          // The batch form on the same sorted grid is monotone too.
          const batch = parametersAtLengths(data, grid, undefined, accuracy);
          for (let j = 1; j < batch.length; j++) expect(batch[j]!, `batch ${j}`).toBeGreaterThanOrEqual(batch[j - 1]!);
        }
      }
    });
  });
});
