import { describe, expect, test } from 'vitest';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import type { Interpolation, TangentMode } from '../../src/animation/track-options.ts';
import { HermiteSpline } from '../../src/spline.ts';
import { randomTimes } from '../support/animation.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

type R = ReturnType<typeof rng>;

/** The track's resolved in- or out-tangents, one array per key. */
const tangents = (t: KeyframeTrack, side: 'in' | 'out') =>
  Array.from({ length: t.keyCount }, (_, i) => Array.from(side === 'in' ? t.inTangent(i) : t.outTangent(i)));

/** The spline on the track's data: knots = times, points = values, in/out tangents = the resolved tangents. */
const splineOf = (t: KeyframeTrack) =>
  new HermiteSpline({
    points: Array.from({ length: t.keyCount }, (_, i) => Array.from(t.keyValue(i))),
    inTangents: tangents(t, 'in'),
    outTangents: tangents(t, 'out'),
    knots: t.times,
  });

/**
 * The rounding bound between the track's τ form and the spline's t form of segment k, coordinate j, derivative
 * `order`: both are Horner evaluations of one cubic with power coefficients c (in t) or c_k/h^k (in τ). Horner is
 * backward stable (|error| ≤ γ₆·Σ|c_k|t^k, Higham, Accuracy and Stability §5.1), the rescaled coefficients carry at
 * most 4 roundings, and t = τ/h one more, which moves the value by at most |t·x′(t)|·2⁻⁵³ ≤ 3·Σ|c_k|·2⁻⁵³. So
 * |τ form − t form| ≤ (6 + 6 + 4 + 3 + 1)·2⁻⁵³·Σ_k k^order·|c_k| / h^order, and 32·2⁻⁵³ leaves room for the
 * derivative factors. A wrong coefficient or a wrong τ would miss by many orders of magnitude more.
 */
function roundingBound(t: KeyframeTrack, k: number, j: number, order: number): number {
  const h = t.times[k + 1]! - t.times[k]!;
  const p0 = t.keyValue(k)[j]!;
  const p1 = t.keyValue(k + 1)[j]!;
  const r0 = h * t.outTangent(k)[j]!;
  const r1 = h * t.inTangent(k + 1)[j]!;
  const c = [p0, r0, 3 * (p1 - p0) - 2 * r0 - r1, 2 * (p0 - p1) + r0 + r1];
  const scale = c.reduce((sum, ck, i) => sum + Math.max(i, 1) ** order * Math.abs(ck), 0);
  return (32 * 2 ** -53 * scale) / h ** order;
}

/** Expects the track's derivative `order` at x to be the spline's within `roundingBound`, coordinate by coordinate. */
function expectWithinRounding(track: KeyframeTrack, x: number, order: number, got: Float64Array, want: Float64Array) {
  const k = track.locate(x);
  for (let j = 0; j < want.length; j++) {
    const bound = roundingBound(track, k, j, order);
    if (!(Math.abs(got[j]! - want[j]!) <= bound)) {
      throw new Error(`order ${order} at time ${x}, coordinate ${j}: ${got[j]} vs ${want[j]}, bound ${bound}`);
    }
  }
}

/** Times inside [t₀, t_{n−1}]: the keys, random times, and the doubles next to each interior key. */
function insideTimes(r: R, times: number[]): number[] {
  const xs = [...times];
  for (let s = 0; s < 200; s++) xs.push(r.uniform(times[0]!, times[times.length - 1]!));
  for (const k of times.slice(1, -1)) xs.push(k * (1 - 2 ** -52), k * (1 + 2 ** -52));
  return xs.filter((x) => x >= times[0]! && x <= times[times.length - 1]!);
}

describe('keyframe tracks evaluate through the spline engine of HermiteSpline', () => {
  // The track's Hermite segments are the spline's segments: the same knot search and the same power coefficients
  // (core/spline-data.ts), evaluated in τ = time − t_k with c_k/h^k (no division per call) instead of in t. So the
  // results agree within the rounding bound of the two Horner forms, and key times give the keys exactly.
  test('a Hermite vector track equals the HermiteSpline on its keys and tangents, within rounding', () =>
    withSeed(SEED, () => {
      const r = rng(SEED);
      const modes: TangentMode[] = ['auto', 'auto-clamped', 'smooth', 'linear', 'flat', 'free', 'broken'];
      for (let run = 0; run < 70; run++) {
        const n = r.int(2, 8);
        const d = r.int(1, 3);
        const times = randomTimes(r, n, 0.01, 3);
        const mode = modes[run % modes.length]!;
        const given = r.points(n, d, -3, 3);
        const track = new KeyframeTrack({
          times,
          values: r.points(n, d, -5, 5),
          tangentMode: mode,
          ...(mode === 'free' ? { inTangents: given, outTangents: given } : {}),
          ...(mode === 'broken' ? { inTangents: given, outTangents: r.points(n, d, -3, 3) } : {}),
        });
        const spline = splineOf(track);
        const out = new Float64Array(d);
        for (const x of insideTimes(r, times)) {
          const k = times.indexOf(x);
          if (k >= 0) expect(Array.from(track.value(x))).toEqual(Array.from(track.keyValue(k)));
          expectWithinRounding(track, x, 0, track.value(x), spline.point(x, out));
          expectWithinRounding(track, x, 2, track.acceleration(x), spline.derivative(x, 2, out));
          // At the last key the track's velocity is the in-tangent exactly (its left derivative).
          if (x === times[n - 1]) {
            expect(Array.from(track.velocity(x))).toEqual(Array.from(track.inTangent(n - 1)));
            continue;
          }
          expectWithinRounding(track, x, 1, track.velocity(x), spline.derivative(x, 1, out));
        }
        if (d === 1) {
          // The 1-D playback path (cache, valueScalar) gives the general path's doubles exactly.
          const one = new Float64Array(1);
          for (const x of insideTimes(r, times)) {
            const p = track.value(x)[0]!;
            expect(track.value(x, one)[0]).toBe(p);
            expect(track.valueScalar(x)).toBe(p);
            expect(track.velocity(x, one)[0]).toBe(track.velocity(x)[0]);
          }
        }
      }
    }));

  test('the Hermite segments of a mixed track are the spline’s (within rounding); linear and step segments keep x_k + τ·δ and x_k', () =>
    withSeed(SEED + 1, () => {
      const r = rng(SEED + 1);
      const kinds: Interpolation[] = ['hermite', 'linear', 'step'];
      for (let run = 0; run < 40; run++) {
        const n = r.int(3, 9);
        const times = randomTimes(r, n, 0.05, 2);
        const values = Array.from({ length: n }, () => r.uniform(-5, 5));
        const interpolation = Array.from({ length: n }, () => kinds[r.int(0, 2)]!);
        const track = new KeyframeTrack({ times, values, interpolation, tangentMode: 'auto' });
        const spline = splineOf(track);
        const one = new Float64Array(1);
        for (let s = 0; s < 300; s++) {
          const x = r.uniform(times[0]!, times[n - 1]!);
          const k = track.locate(x);
          const tau = x - times[k]!;
          if (interpolation[k] === 'hermite') expectWithinRounding(track, x, 0, track.value(x), spline.point(x));
          const expected =
            interpolation[k] === 'hermite'
              ? track.value(x)[0]!
              : interpolation[k] === 'linear'
                ? values[k]! + tau * ((values[k + 1]! - values[k]!) / (times[k + 1]! - times[k]!))
                : values[k]!;
          expect(track.value(x)[0]).toBe(expected);
          expect(track.value(x, one)[0]).toBe(expected);
          expect(track.valueScalar(x)).toBe(expected);
        }
      }
    }));

  test('a Hermite rotation track is the normalized spline through its quaternions, bit for bit', () =>
    withSeed(SEED + 2, () => {
      const r = rng(SEED + 2);
      for (let run = 0; run < 30; run++) {
        const n = r.int(2, 6);
        const times = randomTimes(r, n, 0.1, 2);
        const values = r.points(n, 4).map((q) => q.map((c) => c / Math.hypot(...q)));
        const track = new KeyframeTrack({ kind: 'rotation', times, values, tangentMode: 'auto' });
        const spline = splineOf(track);
        for (const x of insideTimes(r, times)) {
          const p = spline.point(x);
          const norm = Math.hypot(p[0]!, p[1]!, p[2]!, p[3]!);
          expect(Array.from(track.value(x))).toEqual(Array.from(p, (c) => c / norm));
        }
      }
    }));

  test('just below a key, where t = (time − t₀)/h rounds to 1, the τ form stays inside the segment', () =>
    withSeed(SEED + 3, () => {
      // With h = t₁ − t₀ inexact, (time − t₀)/h can round to 1 for the double just below t₁ (where the t form returns
      // the end point itself). The τ form has no such rounding: the 1-D cache, valueScalar and the 2-D general path
      // give the same doubles there, within rounding of the end point. Key pairs found by search: for each,
      // (t₁⁻ − t₀)/h === 1 with t₁⁻ the largest double below t₁.
      const pairs = [
        [-0.006283094894703585, 0.057579833552841374, 0.05757983355284137],
        [-17.645125652160843, 22.302527467537956, 22.302527467537953],
        [-0.11759458940756624, -0.012692975259571568, -0.01269297525957157],
      ] as const;
      const r = rng(SEED + 3);
      for (const [t0, t1, below] of pairs) {
        expect((below - t0) / (t1 - t0)).toBe(1);
        // No double lies between `below` and t₁: their midpoint rounds to one of them.
        expect([below, t1]).toContain((below + t1) / 2);
        for (let run = 0; run < 20; run++) {
          const times = [t0, t1, t1 + 1];
          const values = [r.uniform(-5, 5), r.uniform(-5, 5), r.uniform(-5, 5)];
          const slopes = [r.uniform(-50, 50), r.uniform(-50, 50), r.uniform(-50, 50)];
          const one = new KeyframeTrack({ times, values, inTangents: slopes, outTangents: slopes });
          const two = new KeyframeTrack({
            times,
            values: values.map((v) => [v, v]),
            inTangents: slopes.map((m) => [m, m]),
            outTangents: slopes.map((m) => [m, m]),
          });
          const out = new Float64Array(1);
          one.value(t0 + (below - t0) / 2, out); // fill the cache with segment 0
          const expected = two.value(below)[0]!;
          expect(one.value(below, out)[0]).toBe(expected);
          expect(one.valueScalar(below)).toBe(expected);
          expect(one.velocity(below, out)[0]).toBe(two.velocity(below)[0]);
          // One ulp of time below t₁ the value is the end point's within rounding (|x′|·ulp(t₁) ≤ 50·2⁻⁴⁸ here).
          expect(Math.abs(expected - values[1]!)).toBeLessThanOrEqual(roundingBound(one, 0, 0, 0) + 50 * 2 ** -48);
        }
      }
    }));
});
