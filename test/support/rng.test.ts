// The test suite's own seeded generator (test/support/rng.ts): how SEED is read, and that the stream is reproducible.
import { describe, expect, test } from 'vitest';
import { DEFAULT_SEED, parseSeed, rng, SEED } from './rng.ts';

describe('SEED', () => {
  test('unset or empty gives the default seed; the suite uses parseSeed(process.env.SEED)', () => {
    expect(parseSeed(undefined)).toBe(DEFAULT_SEED);
    expect(parseSeed('')).toBe(DEFAULT_SEED);
    expect(SEED).toBe(parseSeed(process.env.SEED));
  });

  test('an integer is read as an unsigned 32-bit seed: decimal, hex, and the signed seeds fast-check prints', () => {
    expect(parseSeed('0')).toBe(0);
    expect(parseSeed('1234')).toBe(1234);
    expect(parseSeed(' 42 ')).toBe(42);
    expect(parseSeed('0x5eed1234')).toBe(0x5eed1234);
    expect(parseSeed('4294967295')).toBe(4294967295);
    expect(parseSeed('-1')).toBe(4294967295);
    expect(parseSeed('-2147483648')).toBe(2147483648);
    // A printed seed replays: parseSeed(String(seed)) is the seed itself.
    expect(parseSeed(String(DEFAULT_SEED))).toBe(DEFAULT_SEED);
  });

  test.each([
    ['abc'],
    ['1.5'],
    ['12abc'],
    ['NaN'],
    ['Infinity'],
    ['1e3'],
    [' '],
    ['0x'],
    ['-0x10'],
    ['4294967296'],
    ['-2147483649'],
  ])('SEED=%s is a RangeError naming SEED and the value, not a silent 0', (text) => {
    expect(() => parseSeed(text)).toThrow(RangeError);
    expect(() => parseSeed(text)).toThrow(
      `SEED must be an integer in [-2147483648, 4294967295] (decimal or 0x hex), got "${text}"`,
    );
  });
});

describe('rng', () => {
  test('the same seed gives the same stream; uniform, int and points stay in their ranges', () => {
    const a = rng(7);
    const b = rng(7);
    const xs = Array.from({ length: 1000 }, () => a.next());
    expect(Array.from({ length: 1000 }, () => b.next())).toEqual(xs);
    expect(xs.every((x) => x >= 0 && x < 1)).toBe(true);
    expect(new Set(xs).size).toBe(1000);
    const r = rng(8);
    for (let i = 0; i < 1000; i++) {
      const u = r.uniform(-3, 5);
      expect(u >= -3 && u < 5).toBe(true);
      const k = r.int(-2, 2);
      expect(Number.isInteger(k) && k >= -2 && k <= 2).toBe(true);
    }
    const p = r.points(4, 3, 10, 11);
    expect(p.length).toBe(4);
    expect(p.every((q) => q.length === 3 && q.every((x) => x >= 10 && x < 11))).toBe(true);
  });
});
