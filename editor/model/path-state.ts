/**
 * The document's paths in the saved document (app version 2). The active subpath is the `spline` entry, as it always
 * was; every other subpath with two or more knots is an entry of its own, named `path<p>.<s>` with `meta.role`
 * `subpath` and the same `meta` and `editor.knots` extension as the `spline` entry. The document extension
 * `editor.paths` lists the paths in drawing order:
 * `{ "paths": [{ "name": "…", "visible": true, "fillRule": "nonzero" | "evenodd", "subpaths": ["spline", "path0.1"] }] }`
 * — each subpath by its entry's name; the active one is the one named `spline`.
 *
 * A document of one visible nonzero path named `Path 1` with one subpath needs no extension, and is written without
 * one: so documents of the single-spline editor and of this one are the same file. A document without the extension
 * opens as that one path (`singlePathDoc`).
 * @module
 */
import type { HermiteDocumentEntry, HermiteDocumentEntryInit, JSONValue } from 'hermite';
import { withPaths } from './paths.ts';
import type { Doc, FillRule, PathModel, SplineModel } from './types.ts';

/** The extension's name. */
export const PATHS = 'editor.paths';

const ACTIVE = 'spline';
const DEFAULT_NAME = 'Path 1';

function trivial(doc: Doc): boolean {
  const p = doc.paths[0];
  if (doc.paths.length === 0) return true;
  return (
    doc.paths.length === 1 &&
    p!.subpaths.length === 1 &&
    p!.name === DEFAULT_NAME &&
    p!.visible &&
    p!.fillRule === 'nonzero'
  );
}

/** Makes the entry of a subpath (the document writer's), or null for one of fewer than two knots. */
export type EntryOf = (model: SplineModel, name: string, role: string) => HermiteDocumentEntryInit | null;

/** The `editor.paths` value and the entries of the inactive subpaths; null when the document needs none. */
export function pathsToJSON(
  doc: Doc,
  splineEntry: EntryOf,
): { value: JSONValue; entries: HermiteDocumentEntryInit[] } | null {
  if (trivial(doc)) return null;
  const entries: HermiteDocumentEntryInit[] = [];
  const paths = doc.paths.map((p, pi) => {
    const subpaths: string[] = [];
    p.subpaths.forEach((s, si) => {
      if (pi === doc.active.path && si === doc.active.sub) {
        subpaths.push(ACTIVE);
        return;
      }
      const name = `path${pi}.${si}`;
      const entry = splineEntry(s, name, 'subpath');
      if (!entry) return; // a subpath of fewer than two knots is not kept
      entries.push(entry);
      subpaths.push(name);
    });
    return { name: p.name, visible: p.visible, fillRule: p.fillRule, subpaths };
  });
  return { value: { paths }, entries };
}

const where = (rest: string) => `extensions["${PATHS}"]${rest}`;

/**
 * The document's paths from the `editor.paths` value, over `base` (whose `spline` is the `spline` entry's model).
 * `read` turns a subpath entry into a model. @throws TypeError or RangeError naming the part at fault.
 */
export function readPaths(
  value: JSONValue,
  base: Omit<Doc, 'paths' | 'active'>,
  entries: readonly HermiteDocumentEntry[],
  read: (entry: HermiteDocumentEntry) => SplineModel,
): Doc {
  const list = (value as { paths?: unknown } | null)?.paths;
  if (!Array.isArray(list)) throw new TypeError(`${where('.paths')} must be an array`);
  let active = { path: 0, sub: 0 };
  let sawActive = false;
  const paths = list.map((raw: unknown, pi): PathModel => {
    const at = (k: string) => where(`.paths[${pi}]${k}`);
    if (raw === null || typeof raw !== 'object') throw new TypeError(`${at('')} must be an object`);
    const { name, visible, fillRule, subpaths } = raw as Record<string, unknown>;
    if (typeof name !== 'string') throw new TypeError(`${at('.name')} must be a string`);
    if (typeof visible !== 'boolean') throw new TypeError(`${at('.visible')} must be a boolean`);
    if (fillRule !== 'nonzero' && fillRule !== 'evenodd')
      throw new RangeError(`${at('.fillRule')} must be "nonzero" or "evenodd", not ${JSON.stringify(fillRule)}`);
    if (!Array.isArray(subpaths)) throw new TypeError(`${at('.subpaths')} must be an array of entry names`);
    const models = subpaths.map((n: unknown, si) => {
      if (n === ACTIVE) {
        if (sawActive) throw new RangeError(`${at(`.subpaths[${si}]`)}: "${ACTIVE}" is listed twice`);
        sawActive = true;
        active = { path: pi, sub: si };
        return base.spline;
      }
      const entry = typeof n === 'string' ? entries.find((e) => e.name === n) : undefined;
      if (!entry) throw new RangeError(`${at(`.subpaths[${si}]`)} names no entry: ${JSON.stringify(n)}`);
      return read(entry);
    });
    return { name, visible, fillRule: fillRule as FillRule, subpaths: models };
  });
  return withPaths({ ...base, paths, active }, paths, active);
}
