/**
 * The intersections of the document's visible paths, and the command that splits paths at them. Every subpath is a
 * built `HermiteSpline` (`build.ts`); each subpath meets itself through the library's self-intersections, and each
 * pair of subpaths whose exact bounds meet through `intersections(a, b, { accuracy })`, which pairs the two curves'
 * pieces with its box trees (docs/formulas.md F22). The model is immutable, so results are memoized per document,
 * per subpath (self-intersections) and per pair of subpaths: a drag recomputes only the pairs of the subpath it moves.
 * @module
 */
import type { HermiteSpline, Intersection, IntersectionKind } from 'hermite';
import { built, knotR } from './build.ts';
import type { Edit } from './commands.ts';
import { selectedRefs, withPaths } from './paths.ts';
import type { ActiveRef, Content, Doc, Knot, PathModel, SplineModel } from './types.ts';

/** One side of an intersection: which subpath, and where on it (its spline parameter u). */
export interface SubpathPlace {
  readonly path: number;
  readonly sub: number;
  readonly u: number;
}

/** One intersection of the document: the point, its kind, and the two places (the same subpath for a self one). */
export interface DocIntersection {
  readonly x: number;
  readonly y: number;
  readonly kind: IntersectionKind;
  readonly a: SubpathPlace;
  readonly b: SubpathPlace;
}

/** The intersections of a document, and how much of it they cover. */
export interface DocIntersections {
  readonly items: readonly DocIntersection[];
  /** Segments of the visible subpaths searched, of `total`; fewer when the document was above the limit. */
  readonly searched: number;
  readonly total: number;
  /** Whether the limit left subpaths out (the last ones in drawing order). */
  readonly capped: boolean;
}

/**
 * The most segments the overlay searches (subpaths in drawing order, whole, while the sum stays within this). The
 * library's self-intersection search of one smooth 2,000-segment spline takes about 0.1 s in Node on this machine
 * (0.3 s for a zigzag crossing itself 2,700 times), and a drag repeats it every frame for the subpath it moves.
 */
export const MAX_INTERSECTION_SEGMENTS = 4000;

type Box = readonly [number, number, number, number];
interface Cached {
  readonly accuracy: number;
  readonly list: readonly Intersection[];
}

const boxes = new WeakMap<HermiteSpline, Box>();
const selfCache = new WeakMap<SplineModel, Cached>();
const pairCache = new WeakMap<SplineModel, WeakMap<SplineModel, Cached>>();
const docCache = new WeakMap<Doc, { accuracy: number; limit: number; result: DocIntersections }>();

function boxOf(spline: HermiteSpline): Box {
  let b = boxes.get(spline);
  if (!b) {
    const { min, max } = spline.bounds();
    b = [min[0]!, min[1]!, max[0]!, max[1]!];
    boxes.set(spline, b);
  }
  return b;
}

const meet = (a: Box, b: Box) => a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3];

function selfOf(model: SplineModel, spline: HermiteSpline, accuracy: number): readonly Intersection[] {
  const hit = selfCache.get(model);
  if (hit?.accuracy === accuracy) return hit.list;
  const list = spline.intersections(undefined, { accuracy });
  selfCache.set(model, { accuracy, list });
  return list;
}

function pairOf(ma: SplineModel, a: HermiteSpline, mb: SplineModel, b: HermiteSpline, accuracy: number) {
  let inner = pairCache.get(ma);
  if (!inner) {
    inner = new WeakMap();
    pairCache.set(ma, inner);
  }
  const hit = inner.get(mb);
  if (hit?.accuracy === accuracy) return hit.list;
  const list = a.intersections(b, { accuracy });
  inner.set(mb, { accuracy, list });
  return list;
}

interface Entry {
  readonly path: number;
  readonly sub: number;
  readonly model: SplineModel;
  readonly spline: HermiteSpline;
}

/**
 * Every intersection and self-intersection of the visible paths' subpaths (of two knots or more), each once, with
 * its point within `accuracy` (world units) of the true one. Subpaths are taken in drawing order while their
 * segments sum to at most `limit`; the rest are left out and `capped` says so. Memoized per document object.
 */
export function documentIntersections(
  doc: Doc,
  accuracy: number,
  limit: number = MAX_INTERSECTION_SEGMENTS,
): DocIntersections {
  const hit = docCache.get(doc);
  if (hit && hit.accuracy === accuracy && hit.limit === limit) return hit.result;
  const entries: Entry[] = [];
  let total = 0;
  let searched = 0;
  doc.paths.forEach((p, path) => {
    if (!p.visible) return;
    p.subpaths.forEach((model, sub) => {
      const spline = built(model).spline;
      if (!spline) return;
      total += spline.segmentCount;
      if (searched + spline.segmentCount > limit) return;
      searched += spline.segmentCount;
      entries.push({ path, sub, model, spline });
    });
  });
  const items: DocIntersection[] = [];
  const add = (list: readonly Intersection[], a: Entry, b: Entry) => {
    for (const r of list) {
      const place = (e: Entry, u: number) => ({ path: e.path, sub: e.sub, u });
      items.push({ x: r.point[0]!, y: r.point[1]!, kind: r.kind, a: place(a, r.ua), b: place(b, r.ub) });
    }
  };
  for (let i = 0; i < entries.length; i++) {
    const a = entries[i]!;
    add(selfOf(a.model, a.spline, accuracy), a, a);
    const boxA = boxOf(a.spline);
    for (let j = i + 1; j < entries.length; j++) {
      const b = entries[j]!;
      if (meet(boxA, boxOf(b.spline))) add(pairOf(a.model, a.spline, b.model, b.spline, accuracy), a, b);
    }
  }
  const result: DocIntersections = { items, searched, total, capped: searched < total };
  docCache.set(doc, { accuracy, limit, result });
  return result;
}

/** Cuts closer than this fraction of the domain are one cut (a touch found twice, an overlap of zero length). */
const SAME_CUT = 1e-9;

/**
 * The model's subpath cut at the spline parameters `cuts` into open subpaths that trace the same curve: the cuts
 * become knots (`insertKnot`, exact), every knot keeps its tangents as a manual knot (G1, or G0 at a corner), and
 * the knot list is cut there. A closed subpath is opened at its first cut. Null when no cut falls inside.
 */
export function cutSubpath(model: SplineModel, cuts: readonly number[]): SplineModel[] | null {
  const b = built(model);
  const spline = b.spline;
  if (!spline) return null;
  const [u0, uN] = spline.domain;
  const eps = SAME_CUT * (uN - u0);
  const closed = b.closed;
  const wanted = cuts
    .map((u) => (closed && (u <= u0 + eps || u >= uN - eps) ? u0 : u))
    .filter((u) => (closed ? u >= u0 && u < uN : u > u0 + eps && u < uN - eps))
    .sort((x, y) => x - y)
    .filter((u, i, all) => i === 0 || u > all[i - 1]! + eps);
  if (wanted.length === 0) return null;
  let s2 = spline;
  for (const u of wanted) if (u > u0 && u < uN) s2 = s2.insertKnot(u);
  const k2 = s2.knots;
  const n2 = s2.pointCount;
  const nearest = (u: number) => {
    let best = 0;
    for (let i = 1; i < n2; i++) if (Math.abs(k2[i]! - u) < Math.abs(k2[best]! - u)) best = i;
    return best;
  };
  const at = [...new Set(wanted.map(nearest))].sort((x, y) => x - y);
  const original = new Map<number, number>();
  for (let j = 0; j < model.knots.length; j++) original.set(b.knots[j]!, j);
  const knots: Knot[] = [];
  for (let i = 0; i < n2; i++) {
    const j = original.get(k2[i]!);
    const base = j === undefined ? cutKnot(model, b.knots, spline, k2[i]!) : model.knots[j]!;
    const join = closed || (i > 0 && i < n2 - 1);
    const mode = join && s2.continuityAt(i) === 'G0' ? 'G0' : 'G1';
    const p = s2.knotPoint(i);
    knots.push({ ...base, x: p[0]!, y: p[1]!, mode, ...knotR(s2, k2, n2, closed, i) });
  }
  const piece = (list: Knot[]): SplineModel => ({ ...model, closed: false, knots: list });
  const pieces: SplineModel[] = [];
  if (closed) {
    for (let k = 0; k + 1 < at.length; k++) pieces.push(piece(knots.slice(at[k]!, at[k + 1]! + 1)));
    pieces.push(piece([...knots.slice(at.at(-1)!), ...knots.slice(0, at[0]! + 1)]));
  } else {
    const bounds = [0, ...at.filter((i) => i > 0 && i < n2 - 1), n2 - 1];
    if (bounds.length === 2) return null;
    for (let k = 0; k + 1 < bounds.length; k++) pieces.push(piece(knots.slice(bounds[k]!, bounds[k + 1]! + 1)));
  }
  return pieces;
}

/** The new knot at parameter u: the height z and the TCB values interpolated along its segment by u. */
function cutKnot(model: SplineModel, knots: Float64Array, spline: HermiteSpline, u: number): Knot {
  const n = model.knots.length;
  const seg = spline.locate(u).segment;
  const a = model.knots[seg]!;
  const b = model.knots[(seg + 1) % n]!;
  const f = (u - knots[seg]!) / (knots[seg + 1]! - knots[seg]!);
  const mix = (x: number, y: number) => x + f * (y - x);
  return {
    ...a,
    z: mix(a.z, b.z),
    tension: mix(a.tension, b.tension),
    continuity: mix(a.continuity, b.continuity),
    bias: mix(a.bias, b.bias),
  };
}

/**
 * Splits the subpaths of the selected paths (the paths of the selected knots, or the active path) at their
 * intersections with every visible subpath of the document and with themselves, found to `accuracy` (world units;
 * no segment limit): each such subpath becomes the open pieces between its cuts, in its place, tracing the same
 * curves. One edit, so one undo step; the selection is cleared and the active subpath is the first piece of the one
 * that was active. Null when no selected subpath has an intersection (or its path is hidden).
 */
export function splitAtDocIntersections(c: Content, accuracy: number): Edit | null {
  const doc = c.doc;
  const refs = selectedRefs(doc, c.selection);
  const targets = new Set(refs.length ? refs.map((r) => r.path) : doc.paths.length ? [doc.active.path] : []);
  const found = documentIntersections(doc, accuracy, Number.POSITIVE_INFINITY);
  const cuts = new Map<string, number[]>();
  const cut = (p: SubpathPlace) => {
    if (!targets.has(p.path)) return;
    const key = `${p.path}.${p.sub}`;
    cuts.set(key, [...(cuts.get(key) ?? []), p.u]);
  };
  let used = 0;
  for (const r of found.items) {
    if (!targets.has(r.a.path) && !targets.has(r.b.path)) continue;
    used++;
    cut(r.a);
    cut(r.b);
  }
  let added = 0;
  let changed = false;
  let active: ActiveRef = doc.active;
  const paths: PathModel[] = doc.paths.map((p, path) => {
    if (!targets.has(path)) return p;
    const subpaths: SplineModel[] = [];
    p.subpaths.forEach((model, sub) => {
      const pieces = cuts.has(`${path}.${sub}`) ? cutSubpath(model, cuts.get(`${path}.${sub}`)!) : null;
      if (path === doc.active.path && sub === doc.active.sub) active = { path, sub: subpaths.length };
      if (pieces) {
        added += pieces.length - 1;
        changed = true;
      }
      subpaths.push(...(pieces ?? [model]));
    });
    return { ...p, subpaths };
  });
  if (!changed) return null;
  const more = `${added} more subpath${added === 1 ? '' : 's'}`;
  const label = `Split at ${used} intersection${used === 1 ? '' : 's'}: ${more}`;
  return { content: { doc: withPaths(doc, paths, active), selection: null }, label };
}
