/**
 * Commands on the document's paths and on many knots at once: transform, delete, join, split, reverse, straighten,
 * paste and the paths panel's (name, visibility, order, fill rule). Pure functions from a {@link Content} to an
 * {@link Edit} (null when nothing changes), like `commands.ts`.
 * @module
 */
import { currentR } from './build.ts';
import type { Edit } from './commands.ts';
import {
  compareRefs,
  emptySpline,
  freshPathName,
  newPath,
  reverseSpline,
  selectedRefs,
  selectRefs,
  withPaths,
} from './paths.ts';
import type { ActiveRef, Content, Doc, FillRule, Knot, KnotRef, PathModel, SplineModel, Vec } from './types.ts';

/** An affine map [a, b, c, d, e, f]: (x, y) → (a·x + c·y + e, b·x + d·y + f), SVG's `matrix()` order. */
export type Affine = readonly [number, number, number, number, number, number];

export const IDENTITY: Affine = [1, 0, 0, 1, 0, 0];

export const translate = (dx: number, dy: number): Affine => [1, 0, 0, 1, dx, dy];

/** Scale by (sx, sy) about the point o. */
export const scaleAbout = (sx: number, sy: number, o: Vec): Affine => [sx, 0, 0, sy, o[0] * (1 - sx), o[1] * (1 - sy)];

/** Rotate by `angle` radians (clockwise on screen, y down) about the point o. */
export function rotateAbout(angle: number, o: Vec): Affine {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  return [c, s, -s, c, o[0] - c * o[0] + s * o[1], o[1] - s * o[0] - c * o[1]];
}

const apply = (m: Affine, x: number, y: number): Vec => [m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]];
const linear = (m: Affine, v: Vec): Vec => [m[0] * v[0] + m[2] * v[1], m[1] * v[0] + m[3] * v[1]];

/** Replaces subpath (path, sub) of the paths. */
function putSub(paths: readonly PathModel[], path: number, sub: number, model: SplineModel): PathModel[] {
  const out = paths.slice();
  const p = out[path]!;
  const subpaths = p.subpaths.slice();
  subpaths[sub] = model;
  out[path] = { ...p, subpaths };
  return out;
}

/** The refs grouped by subpath: `path.sub` → sorted knot indices. */
function bySubpath(refs: readonly KnotRef[]): Map<string, { path: number; sub: number; indices: number[] }> {
  const groups = new Map<string, { path: number; sub: number; indices: number[] }>();
  for (const r of [...refs].sort(compareRefs)) {
    const key = `${r.path}.${r.sub}`;
    const g = groups.get(key) ?? { path: r.path, sub: r.sub, indices: [] };
    groups.set(key, g);
    g.indices.push(r.index);
  }
  return groups;
}

const count = (n: number, what: string) => `${n} ${what}${n === 1 ? '' : 's'}`;

// ---- Many knots -------------------------------------------------------------------------------------------------

/**
 * The knots `refs` of `base` moved by the affine map `m`: each position is mapped, and each manual knot's tangents
 * by the linear part of `m` (an affine map of a cubic is the cubic of the mapped control points, so a subpath
 * whose knots are all selected is mapped exactly). Auto knots take their tangents from the rule at the new points.
 * The gesture computes every step from the content at its start, so one drag is one exact map.
 */
export function transformKnots(base: Content, refs: readonly KnotRef[], m: Affine, label: string): Edit | null {
  if (refs.length === 0 || m.every((v, i) => v === IDENTITY[i])) return null;
  let paths = base.doc.paths;
  for (const g of bySubpath(refs).values()) {
    const model = paths[g.path]?.subpaths[g.sub];
    if (!model) continue;
    const knots = model.knots.slice();
    for (const i of g.indices) {
      const k = knots[i];
      if (!k) continue;
      const [x, y] = apply(m, k.x, k.y);
      knots[i] = k.mode === 'auto' ? { ...k, x, y } : { ...k, x, y, inR: linear(m, k.inR), outR: linear(m, k.outR) };
    }
    paths = putSub(paths, g.path, g.sub, { ...model, knots });
  }
  return { content: { doc: withPaths(base.doc, paths), selection: base.selection }, label };
}

/** Removes the subpaths of no knots and the paths of no subpaths, keeping the active subpath where it can. */
function prune(doc: Doc, paths: readonly PathModel[], active: ActiveRef = doc.active): Doc {
  let a = active;
  const kept: PathModel[] = [];
  paths.forEach((p, pi) => {
    const subs = p.subpaths.filter((s) => s.knots.length > 0);
    if (pi === a.path) {
      const before = p.subpaths.slice(0, a.sub).filter((s) => s.knots.length > 0).length;
      a = { path: kept.length, sub: Math.min(before, Math.max(0, subs.length - 1)) };
    }
    if (subs.length) kept.push({ ...p, subpaths: subs });
  });
  return withPaths(doc, kept, a);
}

/** Deletes the knots `refs`; subpaths and paths left without knots go too. */
export function deleteKnots(c: Content, refs: readonly KnotRef[]): Edit | null {
  if (refs.length === 0) return null;
  let paths = c.doc.paths;
  for (const g of bySubpath(refs).values()) {
    const model = paths[g.path]?.subpaths[g.sub];
    if (!model) continue;
    const drop = new Set(g.indices);
    paths = putSub(paths, g.path, g.sub, { ...model, knots: model.knots.filter((_, i) => !drop.has(i)) });
  }
  return { content: { doc: prune(c.doc, paths), selection: null }, label: `Deleted ${count(refs.length, 'knot')}` };
}

// ---- Join, split, reverse, straighten ---------------------------------------------------------------------------

const isEnd = (model: SplineModel, i: number) => !model.closed && (i === 0 || i === model.knots.length - 1);

/** A manual knot with the tangents it has now (so a change of its neighbours keeps its shape). */
function frozen(model: SplineModel, i: number): Knot {
  const k = model.knots[i]!;
  return k.mode === 'auto' ? { ...k, mode: 'G0', ...currentR(model, i) } : k;
}

/**
 * Joins two end knots of open subpaths: of one subpath, it closes it; of two, the second is appended to the first
 * (each reversed as needed so the chosen ends meet) by a new segment between them, or by merging the two knots into
 * one when they coincide. The joined subpath keeps the first's rule; the second's knots keep their tangents.
 */
export function joinEnds(c: Content): Edit | null {
  const refs = selectedRefs(c.doc, c.selection);
  if (refs.length !== 2) return null;
  const [r1, r2] = refs as [KnotRef, KnotRef];
  const a0 = c.doc.paths[r1.path]!.subpaths[r1.sub]!;
  const b0 = c.doc.paths[r2.path]!.subpaths[r2.sub]!;
  if (!isEnd(a0, r1.index) || !isEnd(b0, r2.index)) return null;
  if (r1.path === r2.path && r1.sub === r2.sub) {
    if (a0.knots.length < 3 || r1.index === r2.index) return null;
    const paths = putSub(c.doc.paths, r1.path, r1.sub, { ...a0, closed: true });
    return {
      content: { doc: withPaths(c.doc, paths, { path: r1.path, sub: r1.sub }), selection: null },
      label: 'Joined the ends: closed the subpath',
    };
  }
  // Freeze both subpaths' knots: the join changes the neighbours the rule sees.
  const freeze = (m: SplineModel): SplineModel => ({ ...m, knots: m.knots.map((_, i) => frozen(m, i)) });
  let a = freeze(a0);
  let b = freeze(b0);
  if (r1.index === 0 && a.knots.length > 1) a = reverseSpline(a); // a ends at the chosen knot
  if (r2.index !== 0) b = reverseSpline(b); // b starts at the chosen knot
  const end = a.knots.at(-1)!;
  const start = b.knots[0]!;
  const scale = Math.max(1, Math.abs(end.x), Math.abs(end.y));
  const coincide = Math.hypot(end.x - start.x, end.y - start.y) <= 1e-9 * scale;
  const knots = coincide
    ? [...a.knots.slice(0, -1), { ...end, mode: 'G0' as const, outR: start.outR }, ...b.knots.slice(1)]
    : [...a.knots, ...b.knots];
  let paths = putSub(c.doc.paths, r1.path, r1.sub, { ...a, knots });
  paths = putSub(paths, r2.path, r2.sub, { ...b, knots: [] });
  const doc = prune(c.doc, paths, { path: r1.path, sub: r1.sub });
  const at = a.knots.length - 1;
  return { content: { doc, selection: { kind: 'knot', index: at } }, label: 'Joined two ends' };
}

/**
 * Splits the subpath at its selected knot: an open one into two open subpaths that share the knot (both in the same
 * path), a closed one is opened there. The knots keep their tangents, so the curve does not change.
 */
export function splitAt(c: Content): Edit | null {
  const refs = selectedRefs(c.doc, c.selection);
  if (refs.length !== 1) return null;
  const r = refs[0]!;
  const model = c.doc.paths[r.path]!.subpaths[r.sub]!;
  const n = model.knots.length;
  const knots = model.knots.map((_, i) => frozen(model, i));
  const i = r.index;
  if (model.closed) {
    if (n < 3) return null;
    const opened = { ...model, closed: false, knots: [...knots.slice(i), ...knots.slice(0, i), knots[i]!] };
    const paths = putSub(c.doc.paths, r.path, r.sub, opened);
    const doc = withPaths(c.doc, paths, { path: r.path, sub: r.sub });
    return { content: { doc, selection: { kind: 'knot', index: 0 } }, label: `Opened the subpath at P${i}` };
  }
  if (i === 0 || i === n - 1) return null;
  const first = { ...model, knots: knots.slice(0, i + 1) };
  const second = { ...model, knots: knots.slice(i) };
  const p = c.doc.paths[r.path]!;
  const subpaths = [...p.subpaths.slice(0, r.sub), first, second, ...p.subpaths.slice(r.sub + 1)];
  const paths = c.doc.paths.slice();
  paths[r.path] = { ...p, subpaths };
  const doc = withPaths(c.doc, paths, { path: r.path, sub: r.sub + 1 });
  return { content: { doc, selection: { kind: 'knot', index: 0 } }, label: `Split the subpath at P${i}` };
}

/** The subpaths the selection touches, or the active one. */
function touched(c: Content): { path: number; sub: number }[] {
  const refs = selectedRefs(c.doc, c.selection);
  if (refs.length === 0) return c.doc.paths.length ? [{ ...c.doc.active }] : [];
  return [...bySubpath(refs).values()];
}

/** Reverses the direction of every subpath the selection touches (or the active one); the curves stay the same. */
export function reverseSubpaths(c: Content): Edit | null {
  const subs = touched(c);
  if (subs.length === 0) return null;
  let paths = c.doc.paths;
  const refs: KnotRef[] = [];
  const old = selectedRefs(c.doc, c.selection);
  for (const { path, sub } of subs) {
    const model = paths[path]?.subpaths[sub];
    if (!model || model.knots.length < 2) continue;
    paths = putSub(paths, path, sub, reverseSpline(model));
    const n = model.knots.length;
    for (const r of old) {
      if (r.path !== path || r.sub !== sub) continue;
      const index = model.closed ? (n - r.index) % n : n - 1 - r.index;
      refs.push({ path, sub, index });
    }
  }
  const doc = withPaths(c.doc, paths);
  const sel = refs.length ? selectRefs(doc, refs) : { doc, selection: null };
  return { content: sel, label: `Reversed ${count(subs.length, 'subpath')}` };
}

/**
 * Makes straight the segments between selected neighbours (or the one that leaves a lone selected knot): both ends'
 * tangents along the chord, R0 = R1 = P1 − P0, which is the line at constant speed. The ends become broken (G0)
 * knots whose other side keeps its tangent.
 */
export function straightenSegments(c: Content): Edit | null {
  const refs = selectedRefs(c.doc, c.selection);
  let paths = c.doc.paths;
  let made = 0;
  for (const g of bySubpath(refs).values()) {
    const model = paths[g.path]!.subpaths[g.sub]!;
    const n = model.knots.length;
    const segs = n < 2 ? 0 : model.closed && n >= 3 ? n : n - 1;
    const chosen = new Set(g.indices);
    const starts =
      g.indices.length === 1
        ? g.indices.filter((i) => i < segs)
        : g.indices.filter((i) => i < segs && chosen.has((i + 1) % n));
    if (starts.length === 0) continue;
    const knots = model.knots.map((_, i) => frozen(model, i));
    for (const i of starts) {
      const j = (i + 1) % n;
      const chord: Vec = [knots[j]!.x - knots[i]!.x, knots[j]!.y - knots[i]!.y];
      knots[i] = { ...knots[i]!, mode: 'G0', outR: chord };
      knots[j] = { ...knots[j]!, mode: 'G0', inR: chord };
      made++;
    }
    paths = putSub(paths, g.path, g.sub, { ...model, knots });
  }
  if (made === 0) return null;
  return {
    content: { doc: withPaths(c.doc, paths), selection: c.selection },
    label: `Made ${count(made, 'segment')} straight`,
  };
}

// ---- Copy and paste ---------------------------------------------------------------------------------------------

/**
 * The subpaths a copy of the selection holds: each subpath whose knots are all selected, whole; of the others, each
 * run of two or more consecutive selected knots as an open subpath of the same shape (its knots keep the tangents
 * they have now). Lone knots are not copied.
 */
export function copiedSubpaths(doc: Doc, refs: readonly KnotRef[]): SplineModel[] {
  const out: SplineModel[] = [];
  for (const g of bySubpath(refs).values()) {
    const model = doc.paths[g.path]?.subpaths[g.sub];
    if (!model) continue;
    if (g.indices.length === model.knots.length) {
      out.push(model);
      continue;
    }
    let run: Knot[] = [];
    const flush = () => {
      if (run.length >= 2) out.push({ ...model, closed: false, knots: run });
      run = [];
    };
    g.indices.forEach((i, k) => {
      if (k > 0 && i !== g.indices[k - 1]! + 1) flush();
      run.push(frozen(model, i));
    });
    flush();
  }
  return out;
}

/** Adds `subpaths` as a new path (moved by `offset`) on top, makes it active and selects all its knots. */
export function pastePath(c: Content, subpaths: readonly SplineModel[], offset: Vec, label: string): Edit | null {
  const subs = subpaths.filter((s) => s.knots.length > 0);
  if (subs.length === 0) return null;
  const moved = subs.map((s) => ({
    ...s,
    knots: s.knots.map((k) => ({ ...k, x: k.x + offset[0], y: k.y + offset[1] })),
  }));
  const paths = [...c.doc.paths, newPath(freshPathName(c.doc.paths), moved)];
  const path = paths.length - 1;
  const doc = withPaths(c.doc, paths, { path, sub: 0 });
  const refs = moved.flatMap((s, sub) => s.knots.map((_, index) => ({ path, sub, index })));
  const sel = selectRefs(doc, refs);
  return { content: sel, label: `${label}: ${count(moved.length, 'subpath')}, ${count(refs.length, 'knot')}` };
}

// ---- The paths panel --------------------------------------------------------------------------------------------

function editPath(c: Content, i: number, next: Partial<PathModel>, label: string): Edit | null {
  const p = c.doc.paths[i];
  if (!p || (Object.keys(next) as (keyof PathModel)[]).every((k) => p[k] === next[k])) return null;
  const paths = c.doc.paths.slice();
  paths[i] = { ...p, ...next };
  return { content: { ...c, doc: withPaths(c.doc, paths) }, label };
}

export const renamePath = (c: Content, i: number, name: string) =>
  name.trim() ? editPath(c, i, { name: name.trim() }, `Renamed the path to ${name.trim()}`) : null;

export const setPathVisible = (c: Content, i: number, visible: boolean) =>
  editPath(c, i, { visible }, `${visible ? 'Showed' : 'Hid'} ${c.doc.paths[i]?.name ?? 'the path'}`);

export const setFillRule = (c: Content, i: number, fillRule: FillRule) =>
  editPath(c, i, { fillRule }, `${c.doc.paths[i]?.name ?? 'The path'} fills by ${fillRule}`);

/** Moves path `from` to position `to` of the drawing order; the selection goes (it names paths by index). */
export function movePath(c: Content, from: number, to: number): Edit | null {
  const n = c.doc.paths.length;
  if (from === to || from < 0 || to < 0 || from >= n || to >= n) return null;
  const paths = c.doc.paths.slice();
  const [p] = paths.splice(from, 1);
  paths.splice(to, 0, p!);
  const a = c.doc.active.path;
  const path = a === from ? to : a > from && a <= to ? a - 1 : a < from && a >= to ? a + 1 : a;
  const doc = withPaths(c.doc, paths, { path, sub: c.doc.active.sub });
  return { content: { doc, selection: null }, label: `Moved ${p!.name} ${to > from ? 'up' : 'down'}` };
}

export function deletePath(c: Content, i: number): Edit | null {
  const p = c.doc.paths[i];
  if (!p) return null;
  const paths = c.doc.paths.filter((_, j) => j !== i);
  const a = c.doc.active.path;
  const active = { path: a > i ? a - 1 : a === i ? Math.max(0, i - 1) : a, sub: a === i ? 0 : c.doc.active.sub };
  return { content: { doc: withPaths(c.doc, paths, active), selection: null }, label: `Deleted ${p.name}` };
}

/** A new empty path on top, active: the pen draws into it. */
export function addPath(c: Content): Edit {
  const paths = [...c.doc.paths, newPath(freshPathName(c.doc.paths), [emptySpline(c.doc.spline)])];
  return {
    content: { doc: withPaths(c.doc, paths, { path: paths.length - 1, sub: 0 }), selection: null },
    label: `Added ${paths.at(-1)!.name}`,
  };
}

/** A new empty subpath in the active path (the pen's Shift), active. */
export function addSubpath(c: Content): Edit {
  const p = c.doc.paths[c.doc.active.path];
  if (!p) return addPath(c);
  const paths = c.doc.paths.slice();
  paths[c.doc.active.path] = { ...p, subpaths: [...p.subpaths, emptySpline(c.doc.spline)] };
  const doc = withPaths(c.doc, paths, { path: c.doc.active.path, sub: p.subpaths.length });
  return { content: { doc, selection: null }, label: `New subpath in ${p.name}` };
}

export function setTitle(c: Content, title: string): Edit | null {
  const t = title.trim();
  if (!t || t === c.doc.title) return null;
  return { content: { ...c, doc: { ...c.doc, title: t } }, label: `Renamed the document to ${t}` };
}
