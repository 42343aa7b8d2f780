/**
 * The editor's session as a library document (`createDocument` / `parseDocument` / `documentToJSON`), and back.
 *
 * The document has up to two entries: `spline` (Spline mode: the spline exactly as drawn, with the rule in
 * `interpolation`) and `segment` (Segment mode: P0, P1 and the unweighted R0, R1 as a one-segment spline on knots
 * [0, 1]). Editor state (app version 2) lives in `meta` (flat JSON primitives) and in `extensions` (JSON values):
 * - document `meta`: `app: 'hermite-editor'`, `appVersion`, `title`, `mode`, `selection` (`'knot:3'`, `'out:3'`,
 *   `'p0'`, … or `''`; a key selection is `'keys:progress:0,2'`), `overlays` (comma-separated names), the views
 *   `splineViewX/Y/Scale`, `segmentViewX/Y/Scale`, `graphViewX/Y/Scale` (world centre and CSS pixels per unit),
 *   `soloKnot` (`'x,y'` or `'x,y,z'`, a first knot alone) and `dock3d` (`true` while the 3D dock is open);
 * - document `extensions`: `editor.animation` (Graph mode's channels) and `editor.graphWindow` (its window), see
 *   `animation-meta.ts`; `editor.sweep3d` (the 3D dock's frames and radius, once picked);
 * - `spline` entry `meta`: `role`, `alpha`, `tension` (cardinal), `closed`; its `extensions`: `editor.knots`, the
 *   knot modes, the manual knots' handles, the knot heights and TCB values (see `knot-state.ts`);
 * - `segment` entry `meta`: `role`, `weight`, `handleScale`, `basis`.
 * Documents of app version 1 kept the extensions' state as text in chunked `meta` strings; they open as before
 * (`legacy-meta.ts`).
 * A document without `app` meta (any library document) opens its compound `paths`, every one, when it has them;
 * else its first 2D spline: knots whose
 * tangents are what the rule gives become auto, the others keep their tangents exactly.
 * @module
 */
import {
  createDocument,
  documentToJSON,
  type HermiteDocument,
  type HermiteDocumentEntryInit,
  type HermiteDocumentJSON,
  HermiteSpline,
  type JSONExtensions,
  type JSONMeta,
  type JSONPrimitive,
  parseDocument,
  type SplineInterpolation,
  TANGENT_METHODS,
  type TangentMethod,
} from 'hermite';
import {
  animationToJSON,
  graphWindowToJSON,
  readAnimation,
  readAnimationJSON,
  readGraphWindow,
  readGraphWindowJSON,
} from './animation-meta.ts';
import { built, ruleOptions, spacing } from './build.ts';
import { newKnot } from './commands.ts';
import { KNOTS, knotParts, knotsToJSON, readKnotState } from './knot-state.ts';
import { getLong, type KnotParts, legacyKnotParts } from './legacy-meta.ts';
import { PATHS, pathsToJSON, readPaths } from './path-state.ts';
import { knotAt, newPath, refsFromString, refsToString, selectRefs, singlePathDoc, withPaths } from './paths.ts';
import { keySelection } from './track.ts';
import {
  type Animation,
  CHANNELS,
  type Channel,
  DEFAULT_OVERLAYS,
  type Knot,
  type KnotMode,
  OVERLAY_KEYS,
  type Overlays,
  type SegmentModel,
  type Selection,
  type Session,
  type SplineModel,
  type Sweep3dSettings,
  type Vec,
  type ViewModel,
} from './types.ts';

export const APP = 'hermite-editor';
/** 2: structured state in `extensions`; 1: in chunked `meta` strings (`legacy-meta.ts`). */
export const APP_VERSION = 2;

/** The extensions of the editor's document (module header). */
const ANIMATION = 'editor.animation';
const GRAPH_WINDOW = 'editor.graphWindow';
/** The 3D dock's frames and radius: `{ "frames": "rmf" | "frenet", "radius": number | null }`. */
const SWEEP3D = 'editor.sweep3d';

/** The saved 3D dock settings, or null when absent or not readable (the dock's defaults then apply). */
function readSweep3d(v: unknown): Sweep3dSettings | null {
  if (typeof v !== 'object' || v === null) return null;
  const { frames, radius } = v as { frames?: unknown; radius?: unknown };
  if (frames !== 'rmf' && frames !== 'frenet') return null;
  const r = typeof radius === 'number' && Number.isFinite(radius) && radius > 0 ? radius : null;
  return { frames, radius: r };
}

export function selectionToString(s: Selection): string {
  if (!s) return '';
  if (s.kind === 'knots') return refsToString(s.items);
  if (s.kind === 'keys') return `keys:${s.channel}:${s.indices.join(',')}`;
  return 'index' in s ? `${s.kind}:${s.index}` : s.kind;
}

function parseSelection(text: JSONPrimitive | undefined, knotCount: number, animation: Animation): Selection {
  if (typeof text !== 'string' || text === '') return null;
  if (['p0', 'p1', 'r0', 'r1', 'b1', 'b2'].includes(text)) return { kind: text as 'p0' };
  const keys = /^keys:(\w+):([\d,]+)$/.exec(text);
  if (keys) {
    const channel = keys[1] as Channel;
    if (!CHANNELS.includes(channel)) return null;
    const indices = keys[2]!.split(',').map(Number);
    const count = animation[channel].length;
    return indices.every((i) => i < count) ? keySelection(channel, indices) : null;
  }
  const m = /^(knot|in|out):(\d+)$/.exec(text);
  if (!m) return null;
  const index = Number(m[2]);
  return index < knotCount ? { kind: m[1] as 'knot', index } : null;
}

function viewMeta(meta: Record<string, JSONPrimitive>, prefix: string, v: ViewModel | null): void {
  if (!v) return;
  meta[`${prefix}ViewX`] = v.cx;
  meta[`${prefix}ViewY`] = v.cy;
  meta[`${prefix}ViewScale`] = v.scale;
}

function readView(meta: JSONMeta, prefix: string): ViewModel | null {
  const cx = meta[`${prefix}ViewX`];
  const cy = meta[`${prefix}ViewY`];
  const scale = meta[`${prefix}ViewScale`];
  if (typeof cx !== 'number' || typeof cy !== 'number' || typeof scale !== 'number' || !(scale > 0)) return null;
  return { cx, cy, scale };
}

function interpolationOf(model: SplineModel, alphaUsed: number): SplineInterpolation {
  const rec: Record<string, unknown> = { method: model.rule, ...ruleOptions(model) };
  if (alphaUsed > 0) rec.alpha = alphaUsed;
  return rec as unknown as SplineInterpolation;
}

/** The entry of a spline model: `spline` for the active subpath, a `subpath` entry for the others (`path-state.ts`). */
export function splineEntry(model: SplineModel, name = 'spline', role = 'spline'): HermiteDocumentEntryInit | null {
  const b = built(model);
  if (!b.spline) return null;
  const meta = { role, alpha: model.alpha, tension: model.tension, closed: model.closed };
  return {
    name,
    spline: b.spline,
    interpolation: interpolationOf(model, b.alpha),
    meta,
    extensions: { [KNOTS]: knotsToJSON(model) },
  };
}

/** The segment as its document stores it: the one-segment spline of P0, P1, R0, R1, with the weight in `meta`. */
function segmentEntry(s: SegmentModel): HermiteDocumentEntryInit {
  const spline = new HermiteSpline({ points: [s.p0, s.p1], tangents: [s.r0, s.r1] });
  return {
    name: 'segment',
    spline,
    meta: { role: 'segment', weight: s.weight, handleScale: s.handleScale, basis: s.basis },
  };
}

/** The session as a validated library document. */
export function toDocument(session: Session): HermiteDocument {
  const { doc, selection } = session.content;
  const meta: Record<string, JSONPrimitive> = {
    app: APP,
    appVersion: APP_VERSION,
    title: doc.title,
    mode: session.mode,
    selection: selectionToString(selection),
    overlays: OVERLAY_KEYS.filter((k) => session.overlays[k]).join(','),
  };
  viewMeta(meta, 'spline', session.views.spline);
  viewMeta(meta, 'segment', session.views.segment);
  viewMeta(meta, 'graph', session.views.graph ?? null);
  if (session.dock3d) meta.dock3d = true;
  const first = doc.spline.knots[0];
  if (doc.spline.knots.length === 1 && first) {
    meta.soloKnot = first.z === 0 ? `${first.x},${first.y}` : `${first.x},${first.y},${first.z}`;
  }
  const paths = pathsToJSON(doc, splineEntry);
  const extensions: JSONExtensions = {
    [ANIMATION]: animationToJSON(doc.animation),
    ...(session.graph ? { [GRAPH_WINDOW]: graphWindowToJSON(session.graph) } : {}),
    ...(paths ? { [PATHS]: paths.value } : {}),
    ...(session.sweep3d ? { [SWEEP3D]: { frames: session.sweep3d.frames, radius: session.sweep3d.radius } } : {}),
  };
  const entries = [splineEntry(doc.spline), segmentEntry(doc.segment), ...(paths?.entries ?? [])].filter(
    (e) => e !== null,
  );
  return createDocument(entries, { meta, extensions });
}

/** The session as JSON data, ready for `JSON.stringify` (what `window.__hermite.snapshot()` returns). */
export function toJSONDocument(session: Session): HermiteDocumentJSON {
  return documentToJSON(toDocument(session));
}

export function serialize(session: Session): string {
  return JSON.stringify(toJSONDocument(session));
}

// ---- Reading ----------------------------------------------------------------------------------------------------

const sameWithin = (a: ArrayLike<number>, b: ArrayLike<number>, rel: number) => {
  for (let k = 0; k < a.length; k++) {
    const scale = Math.max(Math.abs(a[k]!), Math.abs(b[k]!), 1e-300);
    if (Math.abs(a[k]! - b[k]!) > rel * scale) return false;
  }
  return true;
};

function perPoint(v: number | readonly number[] | undefined, i: number): number {
  return v === undefined ? 0 : typeof v === 'number' ? v : (v[i] ?? 0);
}

/** A spline written by someone else: knots that match the rule are auto, the others keep their exact tangents. */
export function modelFromSpline(spline: HermiteSpline, rec: SplineInterpolation | undefined): SplineModel {
  const n = spline.pointCount;
  const rule: TangentMethod = rec?.method ?? 'catmull-rom';
  const knots: Knot[] = [];
  for (let i = 0; i < n; i++) {
    const p = spline.knotPoint(i);
    const k = newKnot(p[0]!, p[1]!);
    const tcb = rule === 'kochanek-bartels' ? rec : undefined;
    knots.push({
      ...k,
      tension: perPoint(tcb?.tension, i),
      continuity: perPoint(tcb?.continuity, i),
      bias: perPoint(tcb?.bias, i),
    });
  }
  const tension = rule === 'cardinal' && typeof rec?.tension === 'number' ? rec.tension : 0;
  const auto: SplineModel = { knots, closed: spline.closed, rule, alpha: rec?.alpha ?? 0, tension };
  const b = built(auto);
  const fileKnots = spline.knots;
  const sameKnots = b.knots.length === fileKnots.length && sameWithin(b.knots, fileKnots, 1e-12);
  const out = knots.map((k, i): Knot => {
    const tin = spline.inTangent(i);
    const tout = spline.outTangent(i);
    if (
      sameKnots &&
      b.spline &&
      sameWithin(b.spline.inTangent(i), tin, 1e-9) &&
      sameWithin(b.spline.outTangent(i), tout, 1e-9)
    ) {
      return k;
    }
    const [hIn, hOut] = spacing(fileKnots, n, spline.closed, i);
    const hi = hIn ?? hOut!;
    const ho = hOut ?? hIn!;
    const isJoin = spline.closed || (i > 0 && i < n - 1);
    const cls = isJoin ? spline.continuityAt(i) : 'C1';
    const mode: KnotMode = cls === 'G0' ? 'G0' : cls === 'G1' || !sameKnots ? 'G1' : 'C1';
    return { ...k, mode, inR: [hi * tin[0]!, hi * tin[1]!], outR: [ho * tout[0]!, ho * tout[1]!] };
  });
  return { ...auto, knots: out };
}

export function editorSpline(
  spline: HermiteSpline,
  rec: SplineInterpolation | undefined,
  meta: JSONMeta,
  parts: KnotParts,
): SplineModel {
  const n = spline.pointCount;
  const { modes, handles, tcb, z } = readKnotState(parts, n);
  const rule = rec?.method ?? 'catmull-rom';
  const alpha = typeof meta.alpha === 'number' && meta.alpha >= 0 && meta.alpha <= 1 ? meta.alpha : (rec?.alpha ?? 0);
  const tension = typeof meta.tension === 'number' ? meta.tension : 0;
  const closed = typeof meta.closed === 'boolean' ? meta.closed : spline.closed;
  const knots: Knot[] = [];
  for (let i = 0; i < n; i++) {
    const p = spline.knotPoint(i);
    const mode = modes[i]!;
    const h = handles.get(i);
    if (mode !== 'auto' && !h) throw new RangeError(`${parts.at.handles} lacks manual knot ${i}`);
    const kb = rule === 'kochanek-bartels';
    const t = tcb.get(i);
    knots.push({
      x: p[0]!,
      y: p[1]!,
      mode,
      inR: h ? [h[0]!, h[1]!] : [0, 0],
      outR: h ? [h[2]!, h[3]!] : [0, 0],
      tension: kb ? perPoint(rec?.tension, i) : (t?.[0] ?? 0),
      continuity: kb ? perPoint(rec?.continuity, i) : (t?.[1] ?? 0),
      bias: kb ? perPoint(rec?.bias, i) : (t?.[2] ?? 0),
      z: z[i] ?? 0,
    });
  }
  return { knots, closed, rule, alpha, tension };
}

function readOverlays(text: JSONPrimitive | undefined): Overlays {
  if (typeof text !== 'string') return DEFAULT_OVERLAYS;
  const on = new Set(text.split(','));
  return Object.fromEntries(OVERLAY_KEYS.map((k) => [k, on.has(k)])) as unknown as Overlays;
}

function readSegment(spline: HermiteSpline, meta: JSONMeta | undefined, fallback: SegmentModel): SegmentModel {
  if (spline.pointCount !== 2 || spline.dimension !== 2) return fallback;
  const v = (a: Float64Array): Vec => [a[0]!, a[1]!];
  const weight = typeof meta?.weight === 'number' ? Math.max(1, Math.min(3, meta.weight)) : 1;
  const handleScale =
    typeof meta?.handleScale === 'number' && meta.handleScale > 0 ? meta.handleScale : fallback.handleScale;
  const basis = meta?.basis === 'bezier' ? 'bezier' : 'hermite';
  const h = spline.knots[1]! - spline.knots[0]!;
  const r0 = spline.outTangent(0);
  const r1 = spline.inTangent(1);
  return {
    p0: v(spline.knotPoint(0)),
    p1: v(spline.knotPoint(1)),
    r0: [h * r0[0]!, h * r0[1]!],
    r1: [h * r1[0]!, h * r1[1]!],
    weight,
    handleScale,
    basis,
  };
}

/**
 * Opens a parsed document over `current`: an editor document restores everything; any other library document
 * replaces the spline with its first 2D spline and keeps the rest.
 * @throws Error with a message for the user when the document has nothing the editor can edit.
 */
export function sessionFromDocument(doc: HermiteDocument, current: Session): Session {
  const meta = doc.meta ?? {};
  const isEditor = meta.app === APP;
  const entries = doc.splines;
  if (!isEditor && doc.paths?.length) {
    // A library document of compound paths: every path, every subpath.
    const paths = doc.paths.map((e) => ({
      ...newPath(
        e.name,
        e.path.subpaths.map((s) => modelFromSpline(s, undefined)),
      ),
      fillRule: e.path.fillRule,
    }));
    const title = typeof meta.title === 'string' ? meta.title : (doc.paths[0]?.name ?? current.content.doc.title);
    return {
      ...current,
      content: { doc: withPaths({ ...current.content.doc, title }, paths, { path: 0, sub: 0 }), selection: null },
      mode: 'spline',
      views: { ...current.views, spline: null },
    };
  }
  if (!isEditor) {
    const entry = entries.find((e) => e.spline.dimension === 2);
    if (!entry) {
      const dims = entries.map((e) => e.spline.dimension).join(', ') || 'none';
      throw new RangeError(`The document has no 2D spline to edit (spline dimensions: ${dims}).`);
    }
    const spline = modelFromSpline(entry.spline, entry.interpolation);
    const title = typeof meta.title === 'string' ? meta.title : entry.name;
    const paths = [newPath(entry.name, [spline])];
    return {
      ...current,
      content: { doc: withPaths({ ...current.content.doc, title }, paths, { path: 0, sub: 0 }), selection: null },
      mode: 'spline',
      views: { ...current.views, spline: null },
    };
  }
  const legacy = !(typeof meta.appVersion === 'number' && meta.appVersion >= 2);
  const splineEntryFound = entries.find((e) => e.meta?.role === 'spline' || e.name === 'spline');
  const segEntry = entries.find((e) => e.meta?.role === 'segment' || e.name === 'segment');
  let spline: SplineModel;
  if (splineEntryFound) {
    if (splineEntryFound.spline.dimension !== 2) throw new RangeError('The spline entry must be 2D.');
    const { spline: s, interpolation, meta: entryMeta = {} } = splineEntryFound;
    const parts = legacy ? legacyKnotParts(entryMeta) : knotParts(splineEntryFound);
    spline = editorSpline(s, interpolation, entryMeta, parts);
  } else {
    const solo = typeof meta.soloKnot === 'string' ? meta.soloKnot.split(',').map(Number) : [];
    const ok = (solo.length === 2 || solo.length === 3) && solo.every(Number.isFinite);
    const knots = ok ? [newKnot(solo[0]!, solo[1]!, solo[2] ?? 0)] : [];
    spline = { ...current.content.doc.spline, knots, closed: false };
  }
  const segment = segEntry
    ? readSegment(segEntry.spline, segEntry.meta, current.content.doc.segment)
    : current.content.doc.segment;
  const mode = meta.mode === 'segment' ? 'segment' : meta.mode === 'graph' ? 'graph' : 'spline';
  const graphView = readView(meta, 'graph');
  const title = typeof meta.title === 'string' ? meta.title : current.content.doc.title;
  const fallback = current.content.doc.animation;
  const stored = doc.extensions?.[ANIMATION];
  const graphWindow = legacy ? readGraphWindow(meta.graphWindow) : readGraphWindowJSON(doc.extensions?.[GRAPH_WINDOW]);
  const animation = legacy
    ? readAnimation(getLong(meta, 'anim'), getLong(meta, 'track'), fallback)
    : stored === undefined
      ? fallback
      : readAnimationJSON(stored, `extensions["${ANIMATION}"]`, fallback);
  const base = { title, spline, segment, animation };
  const stored2 = doc.extensions?.[PATHS];
  const read = (e: (typeof entries)[number]) => {
    if (e.spline.dimension !== 2) throw new RangeError(`The subpath entry ${e.name} must be 2D.`);
    return editorSpline(e.spline, e.interpolation, e.meta ?? {}, knotParts(e));
  };
  const content = stored2 === undefined ? singlePathDoc(base) : readPaths(stored2, base, entries, read);
  const selText = meta.selection;
  const refs = typeof selText === 'string' ? refsFromString(selText) : null;
  return {
    content: {
      doc: content,
      selection: refs
        ? selectRefs(
            content,
            refs.filter((r) => knotAt(content, r)),
          ).selection
        : parseSelection(selText, content.spline.knots.length, animation),
    },
    mode,
    views: graphView
      ? { spline: readView(meta, 'spline'), segment: readView(meta, 'segment'), graph: graphView }
      : { spline: readView(meta, 'spline'), segment: readView(meta, 'segment') },
    overlays: readOverlays(meta.overlays),
    ...(graphWindow ? { graph: graphWindow } : {}),
    ...(meta.dock3d === true ? { dock3d: true } : {}),
    ...(readSweep3d(doc.extensions?.[SWEEP3D]) ? { sweep3d: readSweep3d(doc.extensions?.[SWEEP3D]) } : {}),
  };
}

/** Parses JSON text (or data) with the library and opens it; errors are the library's (or the editor's) own. */
export function sessionFromJSON(input: unknown, current: Session): Session {
  return sessionFromDocument(parseDocument(input), current);
}

export const RULES: readonly TangentMethod[] = TANGENT_METHODS;
