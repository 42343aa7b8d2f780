/**
 * The animation of Graph mode in a document, and its window, as JSON values:
 * - the animation (document extension `editor.animation`): `{ "progress": [key…], "rotation": [key…],
 *   "scale": [key…], "align": true, "wrap": {…} }`, each key `[t, v, mode, interp, inS, outS, inW, outW]` (the
 *   numbers round-trip bit for bit through JSON), `wrap` `{ "rotation": ["clamp", "loop"], … }` (before, after) for
 *   the channels that do not clamp on both sides;
 * - the window (document extension `editor.graphWindow`): `{ "channel": "rotation", "t0": 0, "t1": 2, "v0": -10,
 *   "v1": 40 }`.
 * Documents of app version 1 kept them as text in `meta` (see `legacy-meta.ts`): the animation as the same JSON in
 * `anim` (continued in `anim.1`, …), or before the channels the progress keys `[[t, v, mode], …]` in `track`, and
 * the window as `'channel,t0,t1,v0,v1'` in `graphWindow`; the text readers below open them.
 * Errors name where the value is (`extensions["editor.animation"]` or `meta.anim`), the channel and the key index.
 * @module
 */
import { type TrackWrap, WRAP_MODES, type WrapMode } from 'hermite';
import { parseMetaText } from './legacy-meta.ts';
import { CLAMP, DEFAULT_ANIMATION, makeKey } from './track.ts';
import {
  type Animation,
  CHANNELS,
  type Channel,
  type GraphWindow,
  KEY_INTERPS,
  KEY_MODES,
  type KeyInterp,
  type KeyMode,
  type TrackKey,
} from './types.ts';

/** One key as JSON: `[t, v, mode, interp, inS, outS, inW, outW]`. */
type KeyJSON = [number, number, KeyMode, KeyInterp, number, number, number, number];

/** The animation as a JSON value (module header); `wrap` holds (before, after) of the channels that do not clamp. */
export type AnimationJSON = {
  readonly progress: KeyJSON[];
  readonly rotation: KeyJSON[];
  readonly scale: KeyJSON[];
  readonly align: boolean;
  readonly wrap: { readonly [channel: string]: [WrapMode, WrapMode] };
};

/** The window as a JSON value (module header). */
export type GraphWindowJSON = {
  readonly channel: Channel;
  readonly t0: number;
  readonly t1: number;
  readonly v0: number;
  readonly v1: number;
};

/** The animation as the JSON value of the `editor.animation` extension. */
export function animationToJSON(a: Animation): AnimationJSON {
  const keys = (list: readonly TrackKey[]) =>
    list.map((k): KeyJSON => [k.t, k.v, k.mode, k.interp, k.inS, k.outS, k.inW, k.outW]);
  const wrap = Object.fromEntries(
    CHANNELS.filter((c) => a.wrap[c].before !== 'clamp' || a.wrap[c].after !== 'clamp').map((c) => [
      c,
      [a.wrap[c].before, a.wrap[c].after] as [WrapMode, WrapMode],
    ]),
  );
  return { progress: keys(a.progress), rotation: keys(a.rotation), scale: keys(a.scale), align: a.align, wrap };
}

const finite = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);

function readKeys(value: unknown, what: string, legacy: boolean): TrackKey[] {
  if (!Array.isArray(value)) throw new TypeError(`${what} must be an array`);
  let last = Number.NEGATIVE_INFINITY;
  return value.map((item, i): TrackKey => {
    const at = `${what}[${i}]`;
    const width = legacy ? 3 : 8;
    if (!Array.isArray(item) || item.length !== width) {
      throw new TypeError(`${at} must be [t, v, mode${legacy ? '' : ', interp, inS, outS, inW, outW'}]`);
    }
    const [t, v, mode, interp, inS, outS, inW, outW] = item as unknown[];
    if (!finite(t) || !finite(v) || !(t > last)) {
      throw new RangeError(`${at} must have finite t and v, in increasing time (t = ${String(t)})`);
    }
    if (!KEY_MODES.includes(mode as KeyMode)) throw new RangeError(`${at} has an unknown mode ${JSON.stringify(mode)}`);
    last = t;
    if (legacy) return makeKey(t, v, mode as KeyMode);
    if (!KEY_INTERPS.includes(interp as KeyInterp)) {
      throw new RangeError(`${at} has an unknown interpolation ${JSON.stringify(interp)}`);
    }
    if (![inS, outS].every(finite)) throw new RangeError(`${at} must have finite slopes`);
    if (![inW, outW].every((w) => finite(w) && w >= 0 && w <= 1)) {
      throw new RangeError(`${at} must have weights in [0, 1]`);
    }
    return {
      t,
      v,
      mode: mode as KeyMode,
      interp: interp as KeyInterp,
      inS: inS as number,
      outS: outS as number,
      inW: inW as number,
      outW: outW as number,
    };
  });
}

function readWraps(value: unknown, what: string): Animation['wrap'] {
  if (value === undefined) return DEFAULT_ANIMATION.wrap;
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    throw new TypeError(`${what} must be an object`);
  }
  const obj = value as Record<string, unknown>;
  for (const key of Object.keys(obj)) {
    if (!CHANNELS.includes(key as Channel)) throw new RangeError(`${what} has an unknown channel "${key}"`);
  }
  const one = (c: Channel): TrackWrap => {
    const w = obj[c];
    if (w === undefined) return CLAMP;
    if (!Array.isArray(w) || w.length !== 2 || !w.every((m) => WRAP_MODES.includes(m as WrapMode))) {
      throw new RangeError(`${what}.${c} must be [before, after], each one of ${WRAP_MODES.join(', ')}`);
    }
    return { before: w[0] as WrapMode, after: w[1] as WrapMode };
  };
  return { progress: one('progress'), rotation: one('rotation'), scale: one('scale') };
}

/**
 * The animation from its JSON value (module header); a missing channel or `align` is `fallback`'s.
 * @param what where the value is, for messages: `extensions["editor.animation"]` or `meta.anim`.
 * @throws TypeError or RangeError naming `what`, the channel and the key index.
 */
export function readAnimationJSON(value: unknown, what: string, fallback: Animation = DEFAULT_ANIMATION): Animation {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    throw new TypeError(`${what} must be an object`);
  }
  const obj = value as Record<string, unknown>;
  const channel = (c: Channel) => (obj[c] === undefined ? fallback[c] : readKeys(obj[c], `${what}.${c}`, false));
  if (obj.align !== undefined && typeof obj.align !== 'boolean') throw new TypeError(`${what}.align must be a boolean`);
  return {
    progress: channel('progress'),
    rotation: channel('rotation'),
    scale: channel('scale'),
    align: typeof obj.align === 'boolean' ? obj.align : fallback.align,
    wrap: readWraps(obj.wrap, `${what}.wrap`),
  };
}

/** The window as the JSON value of the `editor.graphWindow` extension. */
export function graphWindowToJSON(w: GraphWindow): GraphWindowJSON {
  return { channel: w.channel, t0: w.t0, t1: w.t1, v0: w.v0, v1: w.v1 };
}

/** The window from its JSON value, or null when absent or unusable (a window is a view: a bad one is not an error). */
export function readGraphWindowJSON(value: unknown): GraphWindow | null {
  if (value === null || typeof value !== 'object') return null;
  const { channel, t0, t1, v0, v1 } = value as Record<string, unknown>;
  if (!CHANNELS.includes(channel as Channel) || ![t0, t1, v0, v1].every(finite)) return null;
  if (!((t1 as number) > (t0 as number)) || !((v1 as number) > (v0 as number))) return null;
  return { channel: channel as Channel, t0: t0 as number, t1: t1 as number, v0: v0 as number, v1: v1 as number };
}

// ---- App version 1: the same values as text in meta ---------------------------------------------------------------

/** The JSON text of the version-1 `anim` meta: the JSON value as text. */
export function animationToText(a: Animation): string {
  return JSON.stringify(animationToJSON(a));
}

/**
 * The animation of a version-1 document: from `anim` (JSON text), else the older `track` (progress keys; the other
 * channels default), else `fallback`.
 * @throws SyntaxError, TypeError or RangeError naming the meta key, channel and key index.
 */
export function readAnimation(
  anim: string | undefined,
  legacyTrack: string | undefined,
  fallback: Animation = DEFAULT_ANIMATION,
): Animation {
  if (anim !== undefined) return readAnimationJSON(parseMetaText(anim, 'meta.anim'), 'meta.anim', fallback);
  if (legacyTrack !== undefined) {
    return { ...DEFAULT_ANIMATION, progress: readKeys(parseMetaText(legacyTrack, 'meta.track'), 'meta.track', true) };
  }
  return fallback;
}

/** The version-1 `graphWindow` meta text: `'channel,t0,t1,v0,v1'`. */
export function graphWindowToText(w: GraphWindow): string {
  return [w.channel, w.t0, w.t1, w.v0, w.v1].join(',');
}

/** The version-1 `graphWindow` meta, or null when absent or unusable. */
export function readGraphWindow(text: unknown): GraphWindow | null {
  if (typeof text !== 'string') return null;
  const [channel, ...rest] = text.split(',');
  if (rest.length !== 4) return null;
  const [t0, t1, v0, v1] = rest.map(Number);
  return readGraphWindowJSON({ channel, t0, t1, v0, v1 });
}
