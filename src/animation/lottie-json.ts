/**
 * The JSON-reading steps shared by the Lottie reader's parts (`lottie-read.ts`, `lottie-shapes.ts`): the size
 * limits, the read state, numbers, easing handles and keyframes (old `e` and new formats).
 * @module
 */
import { indexPath, type JSONObject, type JSONReader, keyPath } from '../io/json-read.ts';

/** Size limits of the Lottie reader (`readLottie`). */
export const LOTTIE_LIMITS = Object.freeze({
  /** Characters of a Lottie JSON text: 64 MiB. */
  maxLength: 64 * 1024 * 1024,
  /** Layers: 10,000. */
  maxLayers: 10_000,
  /** Keyframes of one property: 100,000. */
  maxKeys: 100_000,
  /** Keyframes of the whole file: 1,000,000. */
  maxTotalKeys: 1_000_000,
  /** Vertices of one shape: 100,000. */
  maxVertices: 100_000,
  /** Nesting of shape groups: 32. */
  maxGroupDepth: 32,
});

/** One thing that was not read, and why. */
export interface LottieSkipped {
  /** JSON path. */
  readonly path: string;
  /** What it is (`'expression'`, `'masks'`, `'precomp layer'`, …). */
  readonly what: string;
  /** Why it was not read, or what was read instead. */
  readonly reason: string;
}

/** State of one read: the reader, the running key count, the skipped list. */
export interface LottieContext {
  readonly reader: JSONReader;
  readonly frameRate: number;
  readonly tolerance: number;
  readonly skipped: LottieSkipped[];
  keys: number;
}

/** Reads a number or an array of numbers as an array. */
export function numbers(c: LottieContext, value: unknown, path: string): number[] {
  if (typeof value === 'number') return [c.reader.number(value, path)];
  const list = c.reader.array(value, path, 4096, 'numbers', '4096');
  return list.map((v, i) => c.reader.number(v, indexPath(path, i)));
}

function handle(c: LottieContext, value: unknown, path: string) {
  const o = c.reader.object(value, path);
  const x = numbers(c, c.reader.required(o, path, 'x', 'time handles'), keyPath(path, 'x'));
  const y = numbers(c, c.reader.required(o, path, 'y', 'value handles'), keyPath(path, 'y'));
  x.forEach((v, i) => {
    if (!(v >= -1e-6 && v <= 1 + 1e-6)) {
      throw c.reader.rangeError(indexPath(keyPath(path, 'x'), i), `must be a time fraction in [0, 1], got ${v}`);
    }
  });
  return { x: x.map((v) => Math.min(Math.max(v, 0), 1)), y };
}

/** Reads the keyframes of an animated property (`k` an array of key objects), old (`e`) and new formats. */
export function readKeys<V>(
  c: LottieContext,
  list: unknown,
  path: string,
  readValue: (value: unknown, path: string) => V,
): {
  keys: { t: number; s: V; hold: boolean; o?: ReturnType<typeof handle>; i?: ReturnType<typeof handle> }[];
  raw: JSONObject[];
} {
  const items = c.reader.array(list, path, LOTTIE_LIMITS.maxKeys, 'keyframes', 'LOTTIE_LIMITS.maxKeys');
  c.keys += items.length;
  if (c.keys > LOTTIE_LIMITS.maxTotalKeys) {
    throw c.reader.rangeError(path, `brings the file to ${c.keys} keyframes, more than LOTTIE_LIMITS.maxTotalKeys`);
  }
  if (items.length === 0) throw c.reader.rangeError(path, 'has no keyframes');
  const raw = items.map((item, k) => c.reader.object(item, indexPath(path, k)));
  const keys = raw.map((o, k) => {
    const p = indexPath(path, k);
    const t = c.reader.number(c.reader.required(o, p, 't', 'the key frame'), keyPath(p, 't'));
    if (k > 0 && !(t > c.reader.number(raw[k - 1]!.t, keyPath(indexPath(path, k - 1), 't')))) {
      throw c.reader.rangeError(keyPath(p, 't'), `must be after the previous key's frame, got ${t}`);
    }
    let s = c.reader.get(o, 's');
    if (s === undefined && k > 0) s = c.reader.get(raw[k - 1]!, 'e');
    if (s === undefined) throw c.reader.typeError(keyPath(p, 's'), 'the key value', s);
    const last = k === raw.length - 1;
    const hold = c.reader.get(o, 'h') === 1;
    const key: ReturnType<typeof readKeys<V>>['keys'][number] = { t, s: readValue(s, keyPath(p, 's')), hold };
    if (!last && !hold) {
      key.o = handle(c, c.reader.required(o, p, 'o', 'the out easing'), keyPath(p, 'o'));
      key.i = handle(c, c.reader.required(o, p, 'i', 'the in easing'), keyPath(p, 'i'));
    }
    return key;
  });
  return { keys, raw };
}

/** Whether an animated property `{ a, k }` has keyframes (`a: 1`, or `k` an array of key objects). */
export function isAnimated(c: LottieContext, prop: JSONObject): boolean {
  const k = c.reader.get(prop, 'k');
  return c.reader.get(prop, 'a') === 1 || (Array.isArray(k) && typeof k[0] === 'object' && k[0] !== null);
}
