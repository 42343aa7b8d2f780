import { describe, expect, test } from 'vitest';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import type { TangentMode, WrapMode } from '../../src/animation/track-options.ts';
import { gltfCubicSpline, gltfSlerp, randomTimes } from '../support/animation.ts';
import { assertClose } from '../support/assert.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

type R = ReturnType<typeof rng>;

function randomQuaternion(r: R): number[] {
  const q = [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)];
  const n = Math.hypot(...q);
  return q.map((x) => x / n);
}

const mul = (a: number[], b: number[]) => [
  a[3]! * b[0]! + a[0]! * b[3]! + a[1]! * b[2]! - a[2]! * b[1]!,
  a[3]! * b[1]! - a[0]! * b[2]! + a[1]! * b[3]! + a[2]! * b[0]!,
  a[3]! * b[2]! + a[0]! * b[1]! - a[1]! * b[0]! + a[2]! * b[3]!,
  a[3]! * b[3]! - a[0]! * b[0]! - a[1]! * b[1]! - a[2]! * b[2]!,
];
const conj = (q: number[]) => [-q[0]!, -q[1]!, -q[2]!, q[3]!];
/** The rotation angle between two unit quaternions (sign-insensitive), radians. */
const angleBetween = (a: ArrayLike<number>, b: ArrayLike<number>) => {
  let d = 0;
  for (let k = 0; k < 4; k++) d += a[k]! * b[k]!;
  return 2 * Math.acos(Math.min(1, Math.abs(d)));
};

// Unit length: normalization divides by |h| computed with Math.hypot (≤ 1 ulp), so |q| = 1 to ~4e-16; 1e-14.
const UNIT = { abs: 1e-14 };

describe('rotation tracks (unit quaternions x, y, z, w)', () => {
  test('stay unit for every mode, interpolation and wrap, between and outside the keys', () =>
    withSeed(SEED, () => {
      const r = rng(SEED);
      const modes: TangentMode[] = ['auto', 'linear', 'flat'];
      const wraps: WrapMode[] = ['clamp', 'loop', 'ping-pong', 'linear', 'cycle-offset'];
      for (let run = 0; run < 60; run++) {
        const n = r.int(1, 7);
        const times = randomTimes(r, n, 0.1, 2);
        const t = new KeyframeTrack({
          kind: 'rotation',
          times,
          values: times.map(() => randomQuaternion(r)),
          tangentMode: modes[run % 3]!,
          interpolation: (['hermite', 'linear', 'step'] as const)[r.int(0, 2)],
          wrap: { before: wraps[r.int(0, 4)]!, after: wraps[r.int(0, 4)]! },
        });
        const [t0, t1] = t.domain;
        for (let s = 0; s <= 200; s++) {
          const q = t.value(t0 - 3 + ((t1 - t0 + 6) * s) / 200);
          assertClose(Math.hypot(...q), 1, UNIT, `|q| run ${run}`);
          // The velocity of a unit curve is tangent to the sphere: q·q̇ = 0.
          const v = t.velocity(t0 - 3 + ((t1 - t0 + 6) * s) / 200);
          const dot = q[0]! * v[0]! + q[1]! * v[1]! + q[2]! * v[2]! + q[3]! * v[3]!;
          assertClose(dot, 0, { abs: 1e-12 * (1 + Math.hypot(...v)) }, 'q·q̇');
        }
      }
    }));

  test("'linear' rotation segments are glTF's slerp; 'hermite' ones glTF's CUBICSPLINE, normalized", () =>
    withSeed(SEED + 1, () => {
      const r = rng(SEED + 1);
      for (let run = 0; run < 30; run++) {
        const n = r.int(2, 6);
        const times = randomTimes(r, n, 0.2, 2);
        const values = [randomQuaternion(r)];
        // Consecutive keys in one hemisphere, so that the spec's slerp (sign s = d/|d|) and the test's agree verbatim.
        for (let i = 1; i < n; i++) {
          const q = randomQuaternion(r);
          const d = q.reduce((a, x, k) => a + x * values[i - 1]![k]!, 0);
          values.push(d < 0 ? q.map((x) => -x) : q);
        }
        const a = values.map(() => [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)]);
        const b = values.map(() => [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)]);
        const slerp = new KeyframeTrack({ kind: 'rotation', times, values, interpolation: 'linear' });
        const cubic = new KeyframeTrack({ kind: 'rotation', times, values, inTangents: a, outTangents: b });
        for (let s = 0; s < 40; s++) {
          const x = r.uniform(times[0]!, times[n - 1]!);
          let k = 0;
          while (times[k + 1]! <= x) k++;
          const expected = gltfSlerp(values[k]!, values[k + 1]!, (x - times[k]!) / (times[k + 1]! - times[k]!));
          const got = slerp.value(x);
          // Both are sin-weighted sums; the library's angle formula (2·atan2) is the accurate one, acos loses ~1e-8
          // only within 1e-8 of the identity; 1e-12 here.
          for (let j = 0; j < 4; j++) assertClose(got[j]!, expected[j]!, { abs: 1e-12 }, `slerp[${j}]`);
          const h = gltfCubicSpline(x, times, values, a, b);
          const norm = Math.hypot(...h);
          const c = cubic.value(x);
          for (let j = 0; j < 4; j++) assertClose(c[j]!, h[j]! / norm, { abs: 1e-12 }, `cubic[${j}]`);
        }
      }
    }));

  test("'auto' (quaternion Catmull–Rom, F20) is C1 and exact for a constant-speed rotation about one axis", () => {
    const r = rng(SEED + 2);
    const times = randomTimes(r, 7, 0.1, 0.5, 0);
    const axis = [1, 2, 2].map((x) => x / 3);
    const w = 1.3; // rad/s
    const at = (t: number) => [...axis.map((x) => x * Math.sin((w * t) / 2)), Math.cos((w * t) / 2)];
    const track = new KeyframeTrack({ kind: 'rotation', times, values: times.map(at) });
    times.forEach((t, i) => {
      // dq/dt = (ω/2·axis, 0)·q: the key tangent is the exact velocity of the rotation, at every key (ends included).
      const exact = mul([...axis.map((x) => (x * w) / 2), 0], at(t));
      for (let j = 0; j < 4; j++) {
        assertClose(track.inTangent(i)[j]!, exact[j]!, { abs: 1e-14 }, `in ${i}`);
        assertClose(track.outTangent(i)[j]!, exact[j]!, { abs: 1e-14 }, `out ${i}`);
      }
    });
    // Between keys the normalized Hermite deviates from the true rotation by O((ω·h)⁴) ≈ 1e-5 rad at h = 0.5.
    let worst = 0;
    for (let s = 0; s <= 500; s++) {
      const t = (times[6]! * s) / 500;
      worst = Math.max(worst, angleBetween(track.value(t), at(t)));
    }
    expect(worst).toBeLessThan(2e-5);
  });

  test("keys are stored as given (no hemisphere flip); 'linear' (slerp) still takes the short way", () => {
    const q0 = [0, 0, 0, 1];
    const q1 = [0, 0, -Math.sin(0.2), -Math.cos(0.2)]; // = −(rotation by 0.4 rad about z)
    const t = new KeyframeTrack({ kind: 'rotation', times: [0, 1], values: [q0, q1], interpolation: 'linear' });
    expect(Array.from(t.keyValue(1))).toEqual(q1);
    assertClose(angleBetween(t.value(0.5), [0, 0, Math.sin(0.1), Math.cos(0.1)]), 0, { abs: 1e-7 }, 'half way');
    // The end key reads back as stored (not as −q1; one normalization: 1 ulp), and its velocity is that of the same
    // short-way motion there.
    for (let j = 0; j < 4; j++) assertClose(t.value(1)[j]!, q1[j]!, { abs: 1e-15 }, `value(1)[${j}]`);
    const v = t.velocity(1);
    const omega = mul(Array.from(v), conj(q1)); // ω = q̇·q⁻¹ = half the angular velocity: +0.2 rad/s about z
    assertClose(omega[2]!, 0.2, { abs: 1e-12 }, 'ω_z at the end');
    // Random keys in random hemispheres: the spec's slerp (with s = d/|d|) inside the segments.
    withSeed(SEED + 8, () => {
      const g = rng(SEED + 8);
      for (let run = 0; run < 20; run++) {
        const times = randomTimes(g, 4, 0.2, 2);
        const values = times.map(() => randomQuaternion(g));
        const slerp = new KeyframeTrack({ kind: 'rotation', times, values, interpolation: 'linear' });
        for (let s = 0; s < 20; s++) {
          const x = g.uniform(times[0]!, times[3]!);
          let k = 0;
          while (times[k + 1]! <= x) k++;
          const expected = gltfSlerp(values[k]!, values[k + 1]!, (x - times[k]!) / (times[k + 1]! - times[k]!));
          // As in the slerp test above: 1e-12.
          for (let j = 0; j < 4; j++) assertClose(slerp.value(x)[j]!, expected[j]!, { abs: 1e-12 }, `run ${run}`);
        }
      }
    });
  });

  test('CUBICSPLINE rotations are the spec cubic on the stored triplets, then normalized (issue 15 item 1)', () => {
    // The repro: keys in opposite hemispheres, zero tangents. glTF: normalize(½v0 + ½v1) at t = ½.
    const h = Math.SQRT1_2;
    const zero = [0, 0, 0, 0];
    const t = new KeyframeTrack({
      kind: 'rotation',
      times: [0, 1],
      values: [
        [0, 0, 0, 1],
        [0, 0, -h, -h],
      ],
      inTangents: [zero, zero],
      outTangents: [zero, zero],
      tangentMode: 'broken',
    });
    const mid = [0, 0, -h / 2, 1 / 2 - h / 2];
    const r = Math.hypot(...mid);
    const got = t.value(0.5);
    // One normalization of exactly representable halves: a few ulps; 1e-15.
    for (let j = 0; j < 4; j++) assertClose(got[j]!, mid[j]! / r, { abs: 1e-15 }, `value(0.5)[${j}]`);
    expect(Array.from(t.keyValue(1))).toEqual([0, 0, -h, -h]);
    // Random keys in random hemispheres with random tangents: the normalized spec formula, componentwise.
    withSeed(SEED + 7, () => {
      const g = rng(SEED + 7);
      for (let run = 0; run < 20; run++) {
        const n = g.int(2, 6);
        const times = randomTimes(g, n, 0.2, 2);
        const values = times.map(() => randomQuaternion(g));
        const a = values.map(() => [0, 1, 2, 3].map(() => g.uniform(-1, 1)));
        const b = values.map(() => [0, 1, 2, 3].map(() => g.uniform(-1, 1)));
        const cubic = new KeyframeTrack({ kind: 'rotation', times, values, inTangents: a, outTangents: b });
        for (let s = 0; s < 30; s++) {
          const x = g.uniform(times[0]!, times[n - 1]!);
          const spec = gltfCubicSpline(x, times, values, a, b);
          const norm = Math.hypot(...spec);
          if (norm < 1e-3) continue; // near the origin of R⁴ the direction is ill-conditioned
          const c = cubic.value(x);
          // Both normalize the same cubic; rounding ≤ 1e-15·|terms|/|h| with |h| ≥ 1e-3: 1e-11.
          for (let j = 0; j < 4; j++) assertClose(c[j]!, spec[j]! / norm, { abs: 1e-11 }, `cubic[${j}] run ${run}`);
        }
      }
    });
  });

  test("'cycle-offset' composes the cycle rotation, 'linear' continues with the end angular velocity", () => {
    const r = rng(SEED + 3);
    const times = [0, 0.5, 1.2];
    const values = times.map(() => randomQuaternion(r));
    const t = new KeyframeTrack({ kind: 'rotation', times, values, wrap: { before: 'linear', after: 'cycle-offset' } });
    const k0 = Array.from(t.keyValue(0));
    const k2 = Array.from(t.keyValue(2));
    const cycle = mul(k2, conj(k0));
    for (const x of [0.1, 0.7, 1.1]) {
      const expected = mul(cycle, Array.from(t.value(x)));
      assertClose(angleBetween(t.value(x + 1.2), expected), 0, { abs: 1e-7 }, `cycle at ${x}`);
      const twice = mul(cycle, expected);
      assertClose(angleBetween(t.value(x + 2.4), twice), 0, { abs: 1e-7 }, `two cycles at ${x}`);
    }
    // Continuity at the seam and of the linear extrapolation.
    assertClose(angleBetween(t.value(1.2 + 1e-9), t.value(1.2)), 0, { abs: 1e-6 }, 'seam');
    assertClose(angleBetween(t.value(-1e-9), t.value(0)), 0, { abs: 1e-6 }, 'start');
    // Linear extrapolation is a constant angular velocity: equal angles in equal times.
    const a1 = angleBetween(t.value(-1), t.value(0));
    const a2 = angleBetween(t.value(-2), t.value(-1));
    assertClose(a1, a2, { abs: 1e-9 }, 'constant angular speed');
  });
});
