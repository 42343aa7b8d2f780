/**
 * UTF-8 (RFC 3629) for the glTF JSON chunk, without `TextEncoder`/`TextDecoder`, which are not in the library's
 * ES2022 type environment. Decoding is strict: overlong forms, surrogates, code points above U+10FFFF and truncated
 * sequences are errors, as with `new TextDecoder('utf-8', { fatal: true })`. A leading byte-order mark is skipped.
 * @module
 */

/**
 * Encodes a string as UTF-8 (lone surrogates become U+FFFD, as `TextEncoder` does).
 * @example
 * encodeUTF8('é'); // Uint8Array [0xc3, 0xa9]
 */
export function encodeUTF8(text: string): Uint8Array {
  const out: number[] = [];
  for (let i = 0; i < text.length; i++) {
    let c = text.charCodeAt(i);
    if (c >= 0xd800 && c <= 0xdbff && i + 1 < text.length) {
      const d = text.charCodeAt(i + 1);
      if (d >= 0xdc00 && d <= 0xdfff) {
        c = 0x10000 + ((c - 0xd800) << 10) + (d - 0xdc00);
        i++;
      }
    }
    if (c >= 0xd800 && c <= 0xdfff) c = 0xfffd;
    if (c < 0x80) out.push(c);
    else if (c < 0x800) out.push(0xc0 | (c >> 6), 0x80 | (c & 63));
    else if (c < 0x10000) out.push(0xe0 | (c >> 12), 0x80 | ((c >> 6) & 63), 0x80 | (c & 63));
    else out.push(0xf0 | (c >> 18), 0x80 | ((c >> 12) & 63), 0x80 | ((c >> 6) & 63), 0x80 | (c & 63));
  }
  return Uint8Array.from(out);
}

/**
 * Decodes UTF-8 strictly.
 * @param name the input's name in error messages.
 * @throws TypeError naming the byte offset of the first invalid sequence.
 * @example
 * decodeUTF8(Uint8Array.of(0x7b, 0x7d)); // "{}"
 */
export function decodeUTF8(bytes: Uint8Array, name = 'UTF-8 text'): string {
  const parts: string[] = [];
  let codes: number[] = [];
  let i = bytes.length >= 3 && bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf ? 3 : 0;
  const bad = (at: number) => new TypeError(`${name} is not valid UTF-8 at byte ${at}`);
  while (i < bytes.length) {
    const b = bytes[i]!;
    let c: number;
    let extra: number;
    let min: number;
    if (b < 0x80) [c, extra, min] = [b, 0, 0];
    else if (b >= 0xc2 && b < 0xe0) [c, extra, min] = [b & 31, 1, 0x80];
    else if (b >= 0xe0 && b < 0xf0) [c, extra, min] = [b & 15, 2, 0x800];
    else if (b >= 0xf0 && b < 0xf5) [c, extra, min] = [b & 7, 3, 0x10000];
    else throw bad(i);
    for (let k = 1; k <= extra; k++) {
      const next = bytes[i + k];
      if (next === undefined || (next & 0xc0) !== 0x80) throw bad(i);
      c = (c << 6) | (next & 63);
    }
    if (c < min || c > 0x10ffff || (c >= 0xd800 && c <= 0xdfff)) throw bad(i);
    if (c >= 0x10000) codes.push(0xd800 + ((c - 0x10000) >> 10), 0xdc00 + ((c - 0x10000) & 1023));
    else codes.push(c);
    if (codes.length >= 8192) {
      parts.push(String.fromCharCode(...codes));
      codes = [];
    }
    i += extra + 1;
  }
  parts.push(String.fromCharCode(...codes));
  return parts.join('');
}
