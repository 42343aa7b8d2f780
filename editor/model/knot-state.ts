/**
 * The knot state of the `spline` entry that the spline's own JSON form does not hold, in the entry's `editor.knots`
 * extension: `{ "modes": "a01c…", "handles": { "i": [inRx, inRy, outRx, outRy] }, "z": [z0, …], "tcb": { "i": [t, c,
 * b] } }` — one mode character per knot (`a` auto, `0` G0, `1` G1, `c` C1), the segment-local handles of the manual
 * knots (so their tangents round-trip bit for bit), the knot heights of the 3D sweep (only when one is not 0) and the
 * TCB values (only when the rule is not Kochanek–Bartels, whose TCB values are in `interpolation`). Version-1
 * documents kept the same values as text in meta strings (`legacy-meta.ts`); one reader serves both.
 * @module
 */
import type { HermiteDocumentEntry, JSONValue } from 'hermite';
import type { KnotParts } from './legacy-meta.ts';
import type { KnotMode, SplineModel } from './types.ts';

/** The extension's name. */
export const KNOTS = 'editor.knots';

const MODE_CHARS: Readonly<Record<KnotMode, string>> = { auto: 'a', G0: '0', G1: '1', C1: 'c' };
const CHAR_MODES: Readonly<Record<string, KnotMode>> = { a: 'auto', '0': 'G0', '1': 'G1', c: 'C1' };

/** The `editor.knots` value of a spline model (module header). */
export function knotsToJSON(model: SplineModel): JSONValue {
  const handles: Record<string, number[]> = {};
  const tcb: Record<string, number[]> = {};
  model.knots.forEach((k, i) => {
    if (k.mode !== 'auto') handles[i] = [k.inR[0], k.inR[1], k.outR[0], k.outR[1]];
    if (k.tension !== 0 || k.continuity !== 0 || k.bias !== 0) tcb[i] = [k.tension, k.continuity, k.bias];
  });
  const knots: Record<string, JSONValue> = { modes: model.knots.map((k) => MODE_CHARS[k.mode]).join(''), handles };
  if (model.knots.some((k) => k.z !== 0)) knots.z = model.knots.map((k) => k.z);
  if (model.rule !== 'kochanek-bartels' && Object.keys(tcb).length) knots.tcb = tcb;
  return knots;
}

/** The knot state of a version-2 `spline` entry, from its `editor.knots` extension. */
export function knotParts(entry: HermiteDocumentEntry): KnotParts {
  const where = `splines[spline].extensions["${KNOTS}"]`;
  const value = entry.extensions?.[KNOTS] ?? {};
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    throw new TypeError(`${where} must be an object`);
  }
  const o = value as Readonly<Record<string, JSONValue>>;
  const at = { modes: `${where}.modes`, handles: `${where}.handles`, tcb: `${where}.tcb`, z: `${where}.z` };
  return { modes: o.modes, handles: o.handles, tcb: o.tcb, z: o.z, at };
}

function numbers(value: unknown, count: number, what: string): number[] {
  if (
    !Array.isArray(value) ||
    value.length !== count ||
    !value.every((x) => typeof x === 'number' && Number.isFinite(x))
  ) {
    throw new RangeError(`${what} must be ${count} finite numbers`);
  }
  return value as number[];
}

/** `{ "i": [width numbers] }` for knots i of `count` (absent: none). */
function sparse(obj: unknown, what: string, width: number, count: number): Map<number, number[]> {
  const out = new Map<number, number[]>();
  if (obj === undefined) return out;
  if (obj === null || typeof obj !== 'object' || Array.isArray(obj)) throw new TypeError(`${what} must be an object`);
  for (const [key, value] of Object.entries(obj)) {
    const i = Number(key);
    if (!Number.isInteger(i) || i < 0 || i >= count) {
      throw new RangeError(`${what} names knot ${key}, not in the spline`);
    }
    out.set(i, numbers(value, width, `${what}["${key}"]`));
  }
  return out;
}

/** The validated knot state of `count` knots (absent handles, TCB values or heights: none, none, all 0). */
export function readKnotState(
  parts: KnotParts,
  count: number,
): {
  readonly modes: readonly KnotMode[];
  readonly handles: ReadonlyMap<number, number[]>;
  readonly tcb: ReadonlyMap<number, number[]>;
  readonly z: readonly number[];
} {
  const modes = parts.modes ?? '';
  if (typeof modes !== 'string' || modes.length !== count || [...modes].some((c) => !(c in CHAR_MODES))) {
    throw new RangeError(`${parts.at.modes} must have one of "a01c" per knot (${count} knots)`);
  }
  return {
    modes: [...modes].map((c) => CHAR_MODES[c]!),
    handles: sparse(parts.handles, parts.at.handles, 4, count),
    tcb: sparse(parts.tcb, parts.at.tcb, 3, count),
    z: parts.z === undefined ? [] : numbers(parts.z, count, parts.at.z),
  };
}
