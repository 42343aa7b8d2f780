import { describe, expect, test } from 'vitest';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import type { WrapMode } from '../../src/animation/track-options.ts';
import { randomTimes } from '../support/animation.ts';
import { assertClose } from '../support/assert.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

// Wrapping maps t to t₀ + f·P with f = (t − t₀)/P − ⌊…⌋; that rounds by a few ulps of |t| ≤ 50 (≈ 1e-14 s), which
// moves the value by |velocity|·1e-14 ≤ 1e-11 for the velocities here (|v′| ≤ 1e3). 1e-9 leaves a wide margin while
// a wrong mapping (off by a key or a sign) is off by O(1).
const WRAP_TOL = { abs: 1e-9, rel: 1e-9 };

function track(r: ReturnType<typeof rng>, before: WrapMode, after: WrapMode) {
  const n = r.int(2, 7);
  const times = randomTimes(r, n, 0.2, 2);
  const values = r.points(n, 2, -5, 5);
  return { t: new KeyframeTrack({ times, values, tangentMode: 'auto', wrap: { before, after } }), times, values };
}

const close = (a: Float64Array, b: ArrayLike<number>, what: string) => {
  for (let k = 0; k < a.length; k++) assertClose(a[k]!, b[k]!, WRAP_TOL, `${what}[${k}]`);
};

describe('wrap modes at and around the boundaries', () => {
  test("'clamp' holds the end values with zero velocity on both sides (the default, as glTF)", () => {
    const r = rng(SEED);
    const { t, values } = track(r, 'clamp', 'clamp');
    const [t0, t1] = t.domain;
    for (const dt of [1e-12, 1e-3, 0.5, 100]) {
      expect(Array.from(t.value(t0 - dt))).toEqual(values[0]);
      expect(Array.from(t.value(t1 + dt))).toEqual(values[values.length - 1]);
      expect(Array.from(t.velocity(t1 + dt))).toEqual([0, 0]);
      expect(Array.from(t.acceleration(t0 - dt))).toEqual([0, 0]);
    }
    expect(Array.from(t.value(t0))).toEqual(values[0]);
    expect(Array.from(t.value(t1))).toEqual(values[values.length - 1]);
    expect(new KeyframeTrack({ times: [0, 1], values: [0, 1] }).wrap).toEqual({ before: 'clamp', after: 'clamp' });
  });

  test("'linear' continues along the end velocity, continuously", () =>
    withSeed(SEED + 1, () => {
      const r = rng(SEED + 1);
      for (let run = 0; run < 20; run++) {
        const { t } = track(r, 'linear', 'linear');
        const [t0, t1] = t.domain;
        const v1 = t.velocity(t1);
        const v0 = t.velocity(t0);
        for (const dt of [0, 1e-9, 0.3, 7]) {
          const end = t.value(t1);
          close(t.value(t1 + dt), [end[0]! + dt * v1[0]!, end[1]! + dt * v1[1]!], `after +${dt}`);
          const start = t.value(t0);
          close(t.value(t0 - dt), [start[0]! - dt * v0[0]!, start[1]! - dt * v0[1]!], `before −${dt}`);
          if (dt > 0) expect(Array.from(t.velocity(t1 + dt))).toEqual(Array.from(v1));
          if (dt > 0) expect(Array.from(t.acceleration(t0 - dt))).toEqual([0, 0]);
        }
        // The end velocity is the in-tangent of the last key (the left derivative).
        expect(Array.from(v1)).toEqual(Array.from(t.inTangent(t.keyCount - 1)));
      }
    }));

  test("'loop' repeats with period P; at t₀ + k·P it restarts at the first key", () =>
    withSeed(SEED + 2, () => {
      const r = rng(SEED + 2);
      for (let run = 0; run < 20; run++) {
        const { t, values } = track(r, 'loop', 'loop');
        const [t0, t1] = t.domain;
        const p = t1 - t0;
        for (let s = 0; s < 20; s++) {
          const x = r.uniform(t0, t1);
          const k = r.int(-3, 3);
          close(t.value(x + k * p), t.value(x), `value(x + ${k}P)`);
          close(t.velocity(x + k * p), t.velocity(x), `velocity(x + ${k}P)`);
        }
        close(t.value(t1 + p), values[0]!, 'restart');
        close(t.value(t1 + 1e-9 * p), t.value(t0 + 1e-9 * p), 'just after the end');
        close(t.value(t0 - 1e-9 * p), t.value(t1 - 1e-9 * p), 'just before the start');
      }
    }));

  test("'ping-pong' mirrors at each end: value(t₁ + τ) = value(t₁ − τ), velocity flips, period 2P", () =>
    withSeed(SEED + 3, () => {
      const r = rng(SEED + 3);
      for (let run = 0; run < 20; run++) {
        const { t } = track(r, 'ping-pong', 'ping-pong');
        const [t0, t1] = t.domain;
        const p = t1 - t0;
        for (let s = 0; s < 20; s++) {
          const tau = r.uniform(0, p);
          close(t.value(t1 + tau), t.value(t1 - tau), 'mirror at the end');
          close(t.value(t0 - tau), t.value(t0 + tau), 'mirror at the start');
          const v = t.velocity(t1 - tau);
          close(t.velocity(t1 + tau), [-v[0]!, -v[1]!], 'velocity flips');
          close(t.acceleration(t1 + tau), t.acceleration(t1 - tau), 'acceleration mirrors');
          const x = r.uniform(t0, t1);
          close(t.value(x + 2 * p), t.value(x), 'period 2P');
          close(t.value(x - 4 * p), t.value(x), 'period 2P backwards');
        }
        close(t.value(t1 + p), t.value(t0), 'one reflection later');
      }
    }));

  test("'cycle-offset' shifts each cycle by the last − first value: value(t + P) = value(t) + D, continuous", () =>
    withSeed(SEED + 4, () => {
      const r = rng(SEED + 4);
      for (let run = 0; run < 20; run++) {
        const { t, values } = track(r, 'cycle-offset', 'cycle-offset');
        const [t0, t1] = t.domain;
        const p = t1 - t0;
        const n = values.length;
        const offset = [values[n - 1]![0]! - values[0]![0]!, values[n - 1]![1]! - values[0]![1]!];
        for (let s = 0; s < 20; s++) {
          const x = r.uniform(t0, t1);
          const k = r.int(-3, 3);
          const v = t.value(x);
          close(t.value(x + k * p), [v[0]! + k * offset[0]!, v[1]! + k * offset[1]!], `cycle ${k}`);
        }
        // Continuity of value at the seam; the cyclic auto tangents also make the velocity continuous.
        const e = 1e-7 * p;
        const vAfter = t.velocity(t1 + e);
        close(
          t.value(t1 + e),
          t.value(t1 - e).map((x, k) => x + 2 * e * vAfter[k]!),
          'value across the seam',
        );
        // The velocity at the end of a cycle (the last key's in-tangent) equals that at the start of the next (key 0's
        // out-tangent): both are Catmull–Rom over the same two chords, computed from offset copies (rounding 1e-15).
        const v0 = t.velocity(t0);
        const v1 = t.velocity(t1);
        for (let k = 0; k < 2; k++) assertClose(v1[k]!, v0[k]!, { abs: 1e-12, rel: 1e-12 }, 'velocity across the seam');
        close(
          t.value(t0 - e),
          t.value(t1 - e).map((x, k) => x - offset[k]!),
          'before the first cycle',
        );
      }
    }));

  test('before and after are independent', () => {
    const t = new KeyframeTrack({
      times: [0, 1],
      values: [0, 1],
      interpolation: 'linear',
      wrap: { before: 'linear', after: 'ping-pong' },
    });
    assertClose(t.value(-2)[0]!, -2, { abs: 1e-15 }, 'linear before');
    assertClose(t.value(1.25)[0]!, 0.75, { abs: 1e-15 }, 'ping-pong after');
    assertClose(t.value(2.25)[0]!, 0.25, { abs: 1e-15 }, 'ping-pong after, second cycle');
  });
});
