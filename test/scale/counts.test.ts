/** Issue 15 item 9: every count has a named, documented maximum (a RangeError naming it, before any allocation). */
import { describe, expect, test } from 'vitest';
import { HermiteSpline, KeyframeTrack, MAX_POINTS, MAX_SAMPLES } from '../../src/index.ts';

const s = HermiteSpline.interpolate([
  [0, 0],
  [1, 1],
  [2, 0],
]);

describe('named maximum counts', () => {
  test('the limits', () => {
    expect(MAX_SAMPLES).toBe(10_000_000);
    expect(MAX_POINTS).toBe(10_000_000);
  });

  test.each([1e300, 2 ** 28, 2 ** 40])('sample(%s) and sampleByLength(%s) throw naming MAX_SAMPLES', (count) => {
    expect(() => s.sample(count)).toThrow(/count must be at most MAX_SAMPLES = 10000000, got/);
    expect(() => s.sampleByLength(count)).toThrow(/MAX_SAMPLES/);
  });

  test('interpolate({ length: 2**53 }) throws naming MAX_POINTS, without reading the entries', () => {
    expect(() => HermiteSpline.interpolate({ length: 2 ** 53 } as never)).toThrow(
      /points must hold at most 10000000 points \(MAX_POINTS\), got 9007199254740992/,
    );
  });

  test('KeyframeTrack.sample has the same maximum', () => {
    const t = new KeyframeTrack({ times: [0, 1], values: [0, 1] });
    expect(() => t.sample(0, 1, 2 ** 28)).toThrow(/MAX_SAMPLES/);
    expect(Array.from(t.sample(0, 1, 3))).toEqual([0, 0.5, 1]);
  });
});
