import { describe, expect, test } from 'vitest';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import {
  toWebAnimationKeyframes,
  type WebAnimationKeyframe,
  webAnimationTiming,
} from '../../src/animation/web-animations.ts';
import { cssCubicBezier, randomTimes } from '../support/animation.ts';
import { assertClose } from '../support/assert.ts';
import { rng, SEED } from '../support/rng.ts';

/** Plays keyframes as Web Animations does (§5.3): eased progress between neighbouring keyframes, values lerped. */
function play(frames: WebAnimationKeyframe[], offset: number): number[] {
  let j = 0;
  while (j + 2 < frames.length && frames[j + 1]!.offset <= offset) j++;
  const a = frames[j]!;
  const b = frames[j + 1]!;
  const p = (offset - a.offset) / (b.offset - a.offset);
  let e: number;
  if (a.easing === 'linear') e = p;
  else if (a.easing === 'steps(1, jump-end)') e = p < 1 ? 0 : 1;
  else {
    const [x1, y1, x2, y2] = a.easing.match(/-?[\d.]+(e-?\d+)?/g)!.map(Number) as [number, number, number, number];
    e = cssCubicBezier(x1, y1, x2, y2, p);
  }
  const va = typeof a.value === 'number' ? [a.value] : a.value;
  const vb = typeof b.value === 'number' ? [b.value] : b.value;
  return va.map((x, k) => x + (vb[k]! - x) * e);
}

describe('Web Animations keyframes', () => {
  test('playing the keyframes reproduces a 1-D track of any modes (bumps split at their extremum)', () => {
    const r = rng(SEED);
    for (let run = 0; run < 40; run++) {
      const n = r.int(2, 7);
      const times = randomTimes(r, n, 0.2, 2);
      const values = times.map(() => (r.next() < 0.3 ? 1 : r.uniform(-3, 3)));
      const track = new KeyframeTrack({
        times,
        values,
        tangentMode: (['auto', 'auto-clamped', 'smooth', 'weighted', 'flat'] as const)[run % 5]!,
        interpolation: times.map(() => (['hermite', 'hermite', 'linear', 'step'] as const)[r.int(0, 3)]!),
        inWeights: times.map(() => r.uniform(0.05, 0.95)),
        outWeights: times.map(() => r.uniform(0.05, 0.95)),
      });
      const frames = toWebAnimationKeyframes(track);
      expect(frames[0]!.offset).toBe(0);
      expect(frames.at(-1)!.offset).toBe(1);
      const [t0, t1] = track.domain;
      for (let s = 0; s < 300; s++) {
        const o = r.next();
        if (frames.some((f) => Math.abs(f.offset - o) < 1e-9)) continue; // steps jump at keyframes
        const expected = track.value(t0 + o * (t1 - t0))[0]!;
        // Exact curves, evaluated by two different time solvers (bisection here): 1e-11 for values ≤ ~10.
        assertClose(play(frames, o)[0]!, expected, { abs: 1e-11 }, `run ${run} at offset ${o}`);
      }
    }
  });

  test('a flat bump (equal end values) gets an extra keyframe at its extremum', () => {
    const track = new KeyframeTrack({ times: [0, 1], values: [0, 0], inTangents: [4, -4], outTangents: [4, -4] });
    const frames = toWebAnimationKeyframes(track);
    expect(frames).toHaveLength(3);
    assertClose(frames[1]!.offset, 0.5, { abs: 1e-15 }, 'extremum offset');
    assertClose(frames[1]!.value as number, 1, { abs: 1e-15 }, 'extremum value');
  });

  test('n-D segments share one easing when their coordinates move together, and are rejected otherwise', () => {
    const together = new KeyframeTrack({
      times: [0, 1, 3],
      values: [
        [0, 0],
        [2, 4],
        [3, 6],
      ],
      tangentMode: 'flat',
    });
    const frames = toWebAnimationKeyframes(together);
    expect(frames.map((f) => f.value)).toEqual([
      [0, 0],
      [2, 4],
      [3, 6],
    ]);
    expect(frames[0]!.easing).toMatch(/^cubic-bezier\(0\.3333333333333333, 0, 0\.666666666666666\d, 1\)$/);
    expect(frames.map((f) => f.offset)).toEqual([0, 1 / 3, 1]);
    const apart = new KeyframeTrack({
      times: [0, 1, 3],
      values: [
        [0, 0],
        [2, 1],
        [3, 6],
      ],
      tangentMode: 'auto',
    });
    expect(() => toWebAnimationKeyframes(apart)).toThrow(/segment 0: its coordinates need different easings/);
    const rotation = new KeyframeTrack({
      kind: 'rotation',
      times: [0, 1],
      values: [
        [0, 0, 0, 1],
        [0, 0, 1, 0],
      ],
    });
    expect(() => toWebAnimationKeyframes(rotation)).toThrow(/cannot interpolate quaternions/);
  });

  test('timing follows the wrap mode', () => {
    const t = (wrap: 'loop' | 'ping-pong' | 'clamp') => new KeyframeTrack({ times: [0.5, 2.5], values: [0, 1], wrap });
    expect(webAnimationTiming(t('loop'))).toEqual({
      duration: 2000,
      iterations: Number.POSITIVE_INFINITY,
      direction: 'normal',
      fill: 'both',
    });
    expect(webAnimationTiming(t('ping-pong')).direction).toBe('alternate');
    expect(webAnimationTiming(t('clamp')).iterations).toBe(1);
  });
});
