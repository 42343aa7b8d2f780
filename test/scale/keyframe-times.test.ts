/** Issue 15 item 7: keyframe times spaced below MIN_KEY_SPACING are a clear RangeError, not NaN. */
import { describe, expect, test } from 'vitest';
import { KeyframeTrack, MIN_KEY_SPACING } from '../../src/index.ts';

describe('keyframe time spacing', () => {
  test('times: [0, 1e-200, 2e-200] is rejected naming the key and MIN_KEY_SPACING', () => {
    expect(MIN_KEY_SPACING).toBe(1e-50);
    expect(() => new KeyframeTrack({ times: [0, 1e-200, 2e-200], values: [0, 1, 0] })).toThrow(
      /times\[1\] − times\[0\] = 1e-200 is below MIN_KEY_SPACING = 1e-50/,
    );
  });

  test('at MIN_KEY_SPACING every mode gives finite values, velocities and accelerations', () => {
    const h = 1e-50;
    for (const tangentMode of ['auto', 'auto-clamped', 'smooth', 'linear', 'flat'] as const) {
      const t = new KeyframeTrack({ times: [0, h, 2 * h], values: [0, 1, 0], tangentMode });
      for (const x of [0, 0.3 * h, h, 1.7 * h, 2 * h, 3 * h]) {
        expect(Number.isFinite(t.value(x)[0]), `${tangentMode} value(${x})`).toBe(true);
        expect(Number.isFinite(t.velocity(x)[0]), `${tangentMode} velocity(${x})`).toBe(true);
        expect(Number.isFinite(t.acceleration(x)[0]), `${tangentMode} acceleration(${x})`).toBe(true);
      }
      expect(t.value(h)[0]).toBe(1);
    }
  });
});
