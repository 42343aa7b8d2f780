import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import type { TangentMode, WrapMode } from '../../src/animation/track-options.ts';
import { catmullRomTangents } from '../../src/tangents/catmull-rom.ts';
import { naturalTangents } from '../../src/tangents/natural.ts';
import { hermiteSecondDerivatives, randomTimes } from '../support/animation.ts';
import { assertClose } from '../support/assert.ts';
import { fcParams, rng, SEED } from '../support/rng.ts';

const WRAPS: WrapMode[] = ['clamp', 'loop', 'ping-pong', 'linear', 'cycle-offset'];

/** Random 1-D keys: n in [2, 12], spacings in [0.05, 3], values in [−10, 10], optionally sorted (monotone data). */
const keysArb = fc.record({
  n: fc.integer({ min: 2, max: 12 }),
  seed: fc.nat(),
  monotone: fc.constantFrom('up', 'down', 'none'),
  before: fc.constantFrom(...WRAPS),
  after: fc.constantFrom(...WRAPS),
});

function keys(k: { n: number; seed: number; monotone: string }) {
  const r = rng(k.seed);
  const times = randomTimes(r, k.n, 0.05, 3);
  const values = Array.from({ length: k.n }, () => (r.next() < 0.15 ? 0 : r.uniform(-10, 10)));
  if (k.monotone === 'up') values.sort((a, b) => a - b);
  if (k.monotone === 'down') values.sort((a, b) => b - a);
  return { times, values };
}

/** The keys of `k` as a track with one tangent mode and k's wraps before and after. */
function wrappedTrack(
  k: { n: number; seed: number; monotone: string; before: WrapMode; after: WrapMode },
  tangentMode: TangentMode,
) {
  const { times, values } = keys(k);
  return {
    times,
    values,
    t: new KeyframeTrack({ times, values, tangentMode, wrap: { before: k.before, after: k.after } }),
  };
}

/** The largest excursion of segment i outside [min, max] of its key values, by dense sampling (400 points). */
function overshoot(t: KeyframeTrack, times: number[], values: number[], i: number): number {
  const lo = Math.min(values[i]!, values[i + 1]!);
  const hi = Math.max(values[i]!, values[i + 1]!);
  let worst = 0;
  for (let j = 0; j <= 400; j++) {
    const v = t.value(times[i]! + ((times[i + 1]! - times[i]!) * j) / 400)[0]!;
    worst = Math.max(worst, lo - v, v - hi);
  }
  return worst;
}

// Cubic evaluation rounds by a few ulps of |x| ≤ 10 (≈ 1e-14); a real overshoot of a box-violating tangent is
// O(|Δx|/10) or more, so 1e-12 separates them by two orders of magnitude.
const OVERSHOOT_TOLERANCE = 1e-12;

describe("tangentMode 'auto-clamped'", () => {
  test('never overshoots: every segment stays between its two key values (random monotone and non-monotone data)', () => {
    fc.assert(
      fc.property(keysArb, (k) => {
        const { times, values, t } = wrappedTrack(k, 'auto-clamped');
        for (let i = 0; i + 1 < k.n; i++)
          expect(overshoot(t, times, values, i)).toBeLessThanOrEqual(OVERSHOOT_TOLERANCE);
      }),
      fcParams(300),
    );
  });

  test("the same property fails for 'auto' (Catmull–Rom overshoots), so the check has teeth", () => {
    let failures = 0;
    fc.assert(
      fc.property(keysArb, (k) => {
        const { times, values } = keys(k);
        const t = new KeyframeTrack({ times, values, tangentMode: 'auto' });
        for (let i = 0; i + 1 < k.n; i++) if (overshoot(t, times, values, i) > OVERSHOOT_TOLERANCE) failures++;
      }),
      fcParams(100),
    );
    expect(failures).toBeGreaterThan(10);
  });

  test('is flat at local extrema and plateaus, and eases at clamped ends (Blender AUTO_CLAMPED)', () => {
    const times = [0, 1, 2, 3, 4, 5];
    const values = [0, 2, 1, 1, 3, 4];
    const t = new KeyframeTrack({ times, values, tangentMode: 'auto-clamped' });
    // keys 1 (max), 2 and 3 (plateau) are flat; key 4 is Catmull–Rom (1.5) clamped to 3·min(2, 1) = 3 → 1.5 stays.
    expect([0, 1, 2, 3, 4, 5].map((i) => t.outTangent(i)[0])).toEqual([0, 0, 0, 0, 1.5, 0]);
    const steep = new KeyframeTrack({
      times: [0, 1, 2],
      values: [0, 0.1, 10],
      tangentMode: 'auto-clamped',
      wrap: 'linear',
    });
    // Catmull–Rom at key 1 is 5.05, limited to 3·0.1 = 0.3.
    expect(steep.outTangent(1)[0]).toBeCloseTo(0.3, 15);
  });
});

describe("tangentMode 'auto' and 'smooth' reuse the tangent rules", () => {
  test("'auto' with clamp ends equals catmullRomTangents (natural ends) on the keys", () => {
    const r = rng(SEED);
    const times = randomTimes(r, 9);
    const values = r.points(9, 2, -3, 3);
    const t = new KeyframeTrack({ times, values, tangentMode: 'auto' });
    const cr = catmullRomTangents({
      dimension: 2,
      count: 9,
      points: Float64Array.from(values.flat()),
      knots: Float64Array.from(times),
      closed: false,
      ends: { kind: 'natural' },
    });
    for (let i = 0; i < 9; i++)
      expect(Array.from(t.outTangent(i))).toEqual(Array.from(cr.outTangents.subarray(2 * i, 2 * i + 2)));
  });

  test("'smooth' (all keys) equals naturalTangents, SciPy's CubicSpline bc_type='natural'", () => {
    const times = [0, 1, 3, 3.5, 6];
    const values = [0, 2, 1, 4, 0];
    const t = new KeyframeTrack({ times, values, tangentMode: 'smooth' });
    const m = naturalTangents({
      dimension: 1,
      count: 5,
      points: Float64Array.from(values),
      knots: Float64Array.from(times),
      closed: false,
      ends: { kind: 'natural' },
    });
    expect(times.map((_, i) => t.outTangent(i)[0])).toEqual(Array.from(m.outTangents));
  });
});

/** Asserts x″(t_i⁻) = x″(t_i⁺) at interior key i from the resolved tangents (independent formula, F1). */
function checkC2(t: KeyframeTrack, times: number[], i: number, what: string) {
  const x = (j: number) => t.keyValue(j)[0]!;
  const left = hermiteSecondDerivatives(
    x(i - 1),
    x(i),
    t.outTangent(i - 1)[0]!,
    t.inTangent(i)[0]!,
    times[i]! - times[i - 1]!,
  );
  const right = hermiteSecondDerivatives(
    x(i),
    x(i + 1),
    t.outTangent(i)[0]!,
    t.inTangent(i + 1)[0]!,
    times[i + 1]! - times[i]!,
  );
  // x″ terms are ≤ ~6·20/h² ≈ 5e4 for h ≥ 0.05; tangents carry ~1e-14 relative error → 1e-9 abs + rel is ample.
  assertClose(left.end, right.start, { abs: 1e-9, rel: 1e-9 }, `${what}: x″ at key ${i}`);
  // The track's own acceleration at the key (the segment that starts there) agrees.
  assertClose(t.acceleration(times[i]!)[0]!, right.start, { abs: 1e-8, rel: 1e-9 }, `${what}: acceleration(t_${i})`);
}

describe("tangentMode 'smooth' is C2", () => {
  test('one-sided second derivatives agree at every interior key, for every wrap', () => {
    fc.assert(
      fc.property(keysArb, (k) => {
        const { times, t } = wrappedTrack(k, 'smooth');
        for (let i = 1; i + 1 < k.n; i++) checkC2(t, times, i, 'smooth');
      }),
      fcParams(200),
    );
  });

  test('mixed modes: smooth keys are C2 next to pinned keys; next to a linear segment x″ = 0 on the cubic side', () => {
    const modes: TangentMode[] = ['smooth', 'auto', 'broken', 'flat', 'linear', 'free'];
    fc.assert(
      fc.property(keysArb, fc.array(fc.integer({ min: 0, max: 5 }), { minLength: 12, maxLength: 12 }), (k, pick) => {
        const { times, values } = keys(k);
        const r = rng(k.seed + 1);
        const tangentMode = times.map((_, i) => (pick[i]! < 2 ? 'smooth' : modes[pick[i]!]!));
        const interpolation = times.map(
          (_, i) => (pick[(i + 5) % 12]! === 0 ? 'linear' : 'hermite') as 'linear' | 'hermite',
        );
        const inTangents = values.map(() => r.uniform(-5, 5));
        const outTangents = tangentMode.map((m, i) => (m === 'broken' ? r.uniform(-5, 5) : inTangents[i]!));
        const t = new KeyframeTrack({ times, values, tangentMode, interpolation, inTangents, outTangents });
        for (let i = 0; i < k.n; i++) {
          if (tangentMode[i] !== 'smooth') {
            if (tangentMode[i] === 'broken') expect(t.outTangent(i)[0]).toBe(outTangents[i]);
            continue;
          }
          const left = i > 0 && interpolation[i - 1] === 'hermite';
          const right = i < k.n - 1 && interpolation[i] === 'hermite';
          if (left && right) checkC2(t, times, i, 'mixed');
          else if (right) assertClose(t.acceleration(times[i]!)[0]!, 0, { abs: 1e-8 }, `x″(t_${i}⁺)`);
        }
      }),
      fcParams(200),
    );
  });

  test('cycle-offset and loop on both sides give the periodic spline: C2 across the seam', () => {
    const r = rng(SEED + 3);
    for (const wrap of ['cycle-offset', 'loop'] as const) {
      for (const n of [2, 3, 4, 9]) {
        const times = randomTimes(r, n, 0.3, 2);
        const values = r.points(n, 2, -5, 5);
        if (wrap === 'loop') values[n - 1] = values[0]!.slice();
        const t = new KeyframeTrack({ times, values, tangentMode: 'smooth', wrap });
        const [t0, t1] = t.domain;
        for (const order of [0, 1, 2] as const) {
          const f = (x: number) => (order === 0 ? t.value(x) : order === 1 ? t.velocity(x) : t.acceleration(x));
          // At t₁ the last segment ends; just after t₁ the next cycle starts with segment 0 at t₀.
          const end = f(t1);
          const next = f(t1 + 1e-300 + (t1 - t0) * 1e-13);
          for (let j = 0; j < 2; j++)
            assertClose(next[j]!, end[j]!, { abs: 1e-9, rel: 1e-9 }, `${wrap} n=${n} order ${order}`);
        }
      }
    }
  });
});

describe('the other modes', () => {
  test("'linear' keys make straight segments, 'flat' keys zero tangents, 'free'/'broken' the given ones", () => {
    const t = new KeyframeTrack({
      times: [0, 1, 3, 4],
      values: [0, 2, 6, 0],
      tangentMode: ['linear', 'linear', 'broken', 'flat'],
      inTangents: [9, 9, 1, 9],
      outTangents: [9, 9, -2, 9],
    });
    assertClose(t.value(0.5)[0]!, 1, { abs: 1e-15 }, 'linear segment midpoint');
    expect([t.inTangent(1)[0], t.outTangent(1)[0]]).toEqual([2, 2]);
    expect([t.inTangent(2)[0], t.outTangent(2)[0]]).toEqual([1, -2]);
    expect([t.inTangent(3)[0], t.outTangent(3)[0]]).toEqual([0, 0]);
  });

  test('ping-pong ends are flat for auto and smooth (C1 across the reflection)', () => {
    for (const tangentMode of ['auto', 'smooth', 'auto-clamped'] as const) {
      const t = new KeyframeTrack({ times: [0, 1, 2], values: [0, 1, 3], tangentMode, wrap: 'ping-pong' });
      expect([t.outTangent(0)[0], t.inTangent(2)[0]]).toEqual([0, 0]);
      assertClose(t.velocity(2 - 1e-9)[0]!, 0, { abs: 1e-7 }, `${tangentMode} velocity before the reflection`);
    }
  });
});
