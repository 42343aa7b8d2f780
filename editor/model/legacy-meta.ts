/**
 * Documents saved by the editor before document extensions (app version 1, or no `appVersion`): the editor's
 * structured state was text in the flat `meta` strings, each continued in keys `name.1`, `name.2`, … when longer
 * than `JSON_LIMITS.maxMetaStringLength`:
 * - document `meta`: `anim` (the animation's JSON value as text; older documents: `track`, the progress keys) and
 *   `graphWindow` (`'channel,t0,t1,v0,v1'`), read by `animation-meta.ts`;
 * - `spline` entry `meta`: `knotModes` (one character per knot), `handles` and `tcb` (JSON text
 *   `{ "i": [...] }`) and `knotZ` (JSON text `[z0, z1, …]`).
 * This module joins the chunks and parses the text into the JSON values that version 2 keeps in extensions, so one
 * reader serves both versions. Nothing writes this form any more.
 * @module
 */
import type { JSONMeta } from 'hermite';

/** The text of meta key `key`, joined from `key`, `key.1`, `key.2`, …; undefined when absent. */
export function getLong(meta: JSONMeta, key: string): string | undefined {
  const first = meta[key];
  if (first === undefined) return undefined;
  if (typeof first !== 'string') throw new TypeError(`meta.${key} must be a string`);
  let text = first;
  for (let i = 1; ; i++) {
    const more = meta[`${key}.${i}`];
    if (typeof more !== 'string') return text;
    text += more;
  }
}

/** JSON text from a meta string. @throws SyntaxError naming `what`. */
export function parseMetaText(text: string, what: string): unknown {
  try {
    return JSON.parse(text);
  } catch {
    throw new SyntaxError(`${what} is not valid JSON text`);
  }
}

/** The knot state of the `spline` entry as JSON values (undefined when absent), and where each is, for messages. */
export interface KnotParts {
  /** One of `a01c` per knot (auto, G0, G1, C1). */
  readonly modes: unknown;
  /** `{ "i": [inRx, inRy, outRx, outRy] }` for the manual knots. */
  readonly handles: unknown;
  /** `{ "i": [tension, continuity, bias] }`, when the rule is not Kochanek–Bartels. */
  readonly tcb: unknown;
  /** `[z0, z1, …]`, the knot heights of the 3D sweep. */
  readonly z: unknown;
  /** The path of each part in messages. */
  readonly at: Readonly<Record<'modes' | 'handles' | 'tcb' | 'z', string>>;
}

/** The knot state of a version-1 `spline` entry, from its meta (module header). */
export function legacyKnotParts(meta: JSONMeta): KnotParts {
  const at = {
    modes: 'splines[spline].meta.knotModes',
    handles: 'splines[spline].meta.handles',
    tcb: 'splines[spline].meta.tcb',
    z: 'splines[spline].meta.knotZ',
  };
  const json = (key: string, what: string) => {
    const text = getLong(meta, key);
    return text === undefined ? undefined : parseMetaText(text, what);
  };
  return {
    modes: getLong(meta, 'knotModes'),
    handles: json('handles', at.handles),
    tcb: json('tcb', at.tcb),
    z: json('knotZ', at.z),
    at,
  };
}
