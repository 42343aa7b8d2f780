/**
 * The document's paths and its active subpath kept in step: `doc.spline` is always
 * `doc.paths[doc.active.path].subpaths[doc.active.sub]` (the same object), or an empty spline when there is no path.
 * Every edit of the paths goes through {@link withPaths} or {@link putSpline}; the spline commands of `commands.ts`
 * edit the active subpath through {@link putSpline}. Also: knot references, selections of many knots, and the
 * reversal of a subpath.
 * @module
 */
import type { ActiveRef, Doc, Knot, KnotRef, PathModel, Selection, SplineModel, Vec } from './types.ts';

/** A spline without knots, with the editor's default rule. */
export function emptySpline(like?: SplineModel): SplineModel {
  return {
    knots: [],
    closed: false,
    rule: like?.rule ?? 'catmull-rom',
    alpha: like?.alpha ?? 0.5,
    tension: like?.tension ?? 0,
  };
}

/** A visible nonzero path of these subpaths. */
export function newPath(name: string, subpaths: readonly SplineModel[]): PathModel {
  return { name, visible: true, fillRule: 'nonzero', subpaths };
}

/** A name `Path n` not yet taken by a path of `paths`. */
export function freshPathName(paths: readonly PathModel[], base = 'Path'): string {
  const taken = new Set(paths.map((p) => p.name));
  for (let n = paths.length + 1; ; n++) if (!taken.has(`${base} ${n}`)) return `${base} ${n}`;
}

function clampActive(paths: readonly PathModel[], active: ActiveRef): ActiveRef {
  if (paths.length === 0) return { path: 0, sub: 0 };
  const path = Math.max(0, Math.min(paths.length - 1, active.path));
  const sub = Math.max(0, Math.min(paths[path]!.subpaths.length - 1, active.sub));
  return { path, sub };
}

/** The subpath at `active` of `paths`, or an empty spline when there is none. */
function activeOf(paths: readonly PathModel[], active: ActiveRef, like: SplineModel): SplineModel {
  return paths[active.path]?.subpaths[active.sub] ?? emptySpline(like);
}

/** The document with these paths and this active subpath (clamped into range), `spline` in step. */
export function withPaths(doc: Doc, paths: readonly PathModel[], active: ActiveRef = doc.active): Doc {
  const a = clampActive(paths, active);
  return { ...doc, paths, active: a, spline: activeOf(paths, a, doc.spline) };
}

/**
 * The document whose active subpath is now `spline`. Without a path (an empty document the pen starts drawing in),
 * a first path is made for it; a path whose active subpath was removed gains it back.
 */
export function putSpline(doc: Doc, spline: SplineModel): Doc {
  const { path, sub } = doc.active;
  const p = doc.paths[path];
  if (!p) {
    const paths = [...doc.paths, newPath(freshPathName(doc.paths), [spline])];
    return { ...doc, paths, active: { path: paths.length - 1, sub: 0 }, spline };
  }
  const subpaths = p.subpaths.slice();
  subpaths[Math.min(sub, subpaths.length)] = spline;
  const paths = doc.paths.slice();
  paths[path] = { ...p, subpaths };
  return { ...doc, paths, active: { path, sub: Math.min(sub, subpaths.length - 1) }, spline };
}

/** A document of one path holding `spline` (a document of app version ≤ 2 without paths, and the example). */
export function singlePathDoc(doc: Omit<Doc, 'paths' | 'active'>, name = 'Path 1'): Doc {
  const paths = doc.spline.knots.length ? [newPath(name, [doc.spline])] : [];
  return { ...doc, paths, active: { path: 0, sub: 0 } };
}

// ---- Knot references --------------------------------------------------------------------------------------------

export const sameRef = (a: KnotRef, b: KnotRef) => a.path === b.path && a.sub === b.sub && a.index === b.index;

/** Document order: path, then subpath, then knot. */
export const compareRefs = (a: KnotRef, b: KnotRef) => a.path - b.path || a.sub - b.sub || a.index - b.index;

export function knotAt(doc: Doc, r: KnotRef): Knot | undefined {
  return doc.paths[r.path]?.subpaths[r.sub]?.knots[r.index];
}

/** Every knot of the visible paths, in document order. */
export function allRefs(doc: Doc): KnotRef[] {
  const out: KnotRef[] = [];
  doc.paths.forEach((p, path) => {
    if (!p.visible) return;
    p.subpaths.forEach((s, sub) => {
      for (let index = 0; index < s.knots.length; index++) out.push({ path, sub, index });
    });
  });
  return out;
}

/** The knots a selection stands for: one knot of the active subpath, or the listed knots. Handles count as none. */
export function selectedRefs(doc: Doc, selection: Selection): KnotRef[] {
  if (!selection) return [];
  if (selection.kind === 'knots') return selection.items.filter((r) => knotAt(doc, r) !== undefined);
  if (selection.kind === 'knot' && doc.spline.knots[selection.index]) {
    return [{ path: doc.active.path, sub: doc.active.sub, index: selection.index }];
  }
  return [];
}

/**
 * The selection of these knots, and the document with its active subpath moved to them where it helps: one knot is
 * selected as a knot of its (now active) subpath, several as a `knots` selection (sorted, without repeats).
 */
export function selectRefs(doc: Doc, refs: readonly KnotRef[]): { doc: Doc; selection: Selection } {
  const sorted = [...refs].sort(compareRefs).filter((r, i, a) => i === 0 || !sameRef(r, a[i - 1]!));
  const first = sorted[0];
  if (!first) return { doc, selection: null };
  const active = first.path !== doc.active.path || first.sub !== doc.active.sub;
  const next = active ? withPaths(doc, doc.paths, { path: first.path, sub: first.sub }) : doc;
  if (sorted.length === 1) return { doc: next, selection: { kind: 'knot', index: first.index } };
  return { doc: next, selection: { kind: 'knots', items: sorted } };
}

/** `knots:p.s.i,p.s.i,…` (the selection's meta form). */
export function refsToString(refs: readonly KnotRef[]): string {
  return `knots:${refs.map((r) => `${r.path}.${r.sub}.${r.index}`).join(',')}`;
}

/** The refs of `knots:p.s.i,…`, or null when malformed. */
export function refsFromString(text: string): KnotRef[] | null {
  const m = /^knots:((?:\d+\.\d+\.\d+,)*\d+\.\d+\.\d+)$/.exec(text);
  if (!m) return null;
  return m[1]!.split(',').map((t) => {
    const [path, sub, index] = t.split('.').map(Number) as [number, number, number];
    return { path, sub, index };
  });
}

// ---- Geometry of subpaths ---------------------------------------------------------------------------------------

const neg = (v: Vec): Vec => [-v[0], -v[1]];

/**
 * The subpath run backwards, the same curve: knots in reverse order, and each manual knot's segment-local tangents
 * swapped and negated (the incoming R1 of the reversed curve is the negated outgoing R0, see `Knot`). Auto knots stay
 * auto: every rule the editor offers is symmetric under reversal.
 */
export function reverseSpline(model: SplineModel): SplineModel {
  const knots = model.knots
    .slice()
    .reverse()
    .map((k): Knot => (k.mode === 'auto' ? k : { ...k, inR: neg(k.outR), outR: neg(k.inR) }));
  if (!model.closed || knots.length < 2) return { ...model, knots };
  // Closed: keep the first knot first, so the seam stays where it was.
  return { ...model, knots: [knots.at(-1)!, ...knots.slice(0, -1)] };
}
