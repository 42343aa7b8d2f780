import { describe, expect, test } from 'vitest';
import { decodeBase64, encodeBase64 } from '../../src/io/base64.ts';
import { decodeUTF8, encodeUTF8 } from '../../src/io/utf8.ts';
import { rng, SEED } from '../support/rng.ts';

describe('codecs used by glTF (checked against Node Buffer and TextEncoder/TextDecoder)', () => {
  test('base64 round-trips random bytes and equals Buffer.toString("base64")', () => {
    const r = rng(SEED);
    for (let n = 0; n < 70; n++) {
      const bytes = Uint8Array.from({ length: n * 7 }, () => r.int(0, 255));
      const text = encodeBase64(bytes);
      expect(text).toBe(Buffer.from(bytes).toString('base64'));
      expect(decodeBase64(text)).toEqual(bytes);
      expect(decodeBase64(text.replace(/=+$/, ''))).toEqual(bytes);
    }
    expect(() => decodeBase64('AAAAA')).toThrow(/invalid base64 length 5/);
    expect(() => decodeBase64('AA A')).toThrow(/non-base64 character " " at offset 2/);
  });

  test('UTF-8 equals TextEncoder/TextDecoder on random text, and rejects invalid bytes with the offset', () => {
    const r = rng(SEED + 1);
    const pool = ['a', '{', 'é', 'ß', '€', '中', '😀', '\u0000', '"', '\u{10ffff}'];
    for (let i = 0; i < 200; i++) {
      const text = Array.from({ length: r.int(0, 30) }, () => pool[r.int(0, pool.length - 1)]).join('');
      const bytes = encodeUTF8(text);
      expect(bytes).toEqual(new TextEncoder().encode(text));
      expect(decodeUTF8(bytes)).toBe(text);
    }
    expect(encodeUTF8('\ud800')).toEqual(new TextEncoder().encode('\ud800'));
    for (const bad of [
      [0xc0, 0x80],
      [0xe0, 0x80, 0x80],
      [0xed, 0xa0, 0x80],
      [0xf4, 0x90, 0x80, 0x80],
      [0x41, 0xe2, 0x82],
      [0xff],
    ]) {
      expect(() => decodeUTF8(Uint8Array.from(bad), 'chunk')).toThrow(/chunk is not valid UTF-8 at byte/);
      expect(() => new TextDecoder('utf-8', { fatal: true }).decode(Uint8Array.from(bad))).toThrow();
    }
    expect(decodeUTF8(Uint8Array.of(0xef, 0xbb, 0xbf, 0x7b, 0x7d))).toBe('{}');
  });
});
