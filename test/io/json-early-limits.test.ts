/** Issue 15 item 12: over-limit JSON structures are rejected before they are built (a linear pre-scan of the text). */
import { describe, expect, test } from 'vitest';
import { JSON_LIMITS, parseDocument } from '../../src/index.ts';

describe('early rejection of over-limit JSON objects', () => {
  test('a document whose meta has 8·10⁵ keys (13 MB, under maxLength) is rejected by the pre-scan, naming the offset and the limit', () => {
    expect(JSON_LIMITS.maxObjectKeys).toBe(100_000);
    const keys = Array.from({ length: 8e5 }, (_, i) => `"k${i}":${i}`).join(',');
    const text = `{"format":"hermite","version":1,"splines":[],"meta":{${keys}}}`;
    // The message comes from the pre-scan (before JSON.parse builds the object), not from readMeta.
    const at = text.indexOf('"meta":{') + 7;
    expect(() => parseDocument(text)).toThrow(
      new RegExp(`document: the object at offset ${at} has more than JSON_LIMITS\\.maxObjectKeys = 100000 keys`),
    );
  });

  test('strings with braces, colons and escapes do not count as members', () => {
    const text = '{"format":"hermite","version":1,"splines":[],"meta":{"a":"x:{\\":y","b":"}"}}';
    expect(parseDocument(text).meta).toEqual({ a: 'x:{":y', b: '}' });
  });
});
