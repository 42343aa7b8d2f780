/**
 * The editor's actions, shared by the keyboard, the toolbar and the panels: each applies commands through the store
 * and tells the status line what happened.
 * @module
 */

import { fromSVGPath } from 'hermite';
import { built } from '../model/build.ts';
import {
  type Edit,
  moveKnot,
  removeKnot,
  setClosed,
  setHandle,
  setKnotMode,
  setSegmentBezier,
  setSegmentVector,
} from '../model/commands.ts';
import { modelFromSpline } from '../model/document.ts';
import { tangentOfArrowMoved, tangentOfHandle } from '../model/handle-tips.ts';
import { splitAtDocIntersections } from '../model/intersections.ts';
import { subpathData } from '../model/io.ts';
import {
  addPath,
  copiedSubpaths,
  deleteKnots,
  deletePath,
  joinEnds,
  pastePath,
  reverseSubpaths,
  splitAt,
  straightenSegments,
  transformKnots,
  translate,
} from '../model/path-commands.ts';
import { allRefs, selectedRefs } from '../model/paths.ts';
import type { Content, KnotMode, Mode, Selection, SplineModel } from '../model/types.ts';
import { handleTip } from '../view/handles.ts';
import { intersectionAccuracy } from '../view/intersections-overlay.ts';
import { segmentControls } from '../view/scene-segment.ts';
import { screenPoint, zoomAbout } from '../view/viewport.ts';
import { copiedModels, readClipboard, writeClipboard } from './clipboard.ts';
import { type EditorContext, gestureKey } from './context.ts';
import { describeTarget, fmt } from './describe.ts';
import { currentRefs, selectKnots } from './selection.ts';

export class Actions {
  readonly #ctx: EditorContext;

  constructor(ctx: EditorContext) {
    this.#ctx = ctx;
  }

  #apply(edit: Edit | null, mergeKey: string | null = null): boolean {
    const ok = this.#ctx.store.apply(edit, mergeKey);
    if (ok && !mergeKey) this.#ctx.announce(edit!.label);
    return ok;
  }

  undo(): void {
    const label = this.#ctx.store.undo();
    this.#ctx.announce(label === null ? 'Nothing to undo' : `Undid: ${label}`);
  }

  redo(): void {
    const label = this.#ctx.store.redo();
    this.#ctx.announce(label === null ? 'Nothing to redo' : `Redid: ${label}`);
  }

  frameAll(): void {
    const r = this.#ctx.renderer;
    this.#ctx.store.setView(r.fit());
    this.#ctx.announce('Framed everything');
  }

  zoomBy(factor: number): void {
    const r = this.#ctx.renderer;
    const w = r.top.width;
    const h = r.top.height;
    this.#ctx.store.setView(zoomAbout(r.view, w, h, screenPoint(w / 2, h / 2), factor));
    this.#ctx.announce(`Zoom ${Math.round(this.#ctx.renderer.view.scale * 100)}%`);
  }

  setMode(mode: Mode): void {
    const ctx = this.#ctx;
    if (ctx.store.mode === mode) return;
    if (mode !== 'spline') ctx.setTool('select');
    ctx.transient.probe = null;
    ctx.transient.hover = null;
    ctx.store.setMode(mode);
    ctx.announce(
      mode === 'segment'
        ? 'Segment mode: drag P0, P1, R0 and R1'
        : mode === 'graph'
          ? 'Graph mode: drag keys, double-click to add one'
          : 'Spline mode',
    );
  }

  toggleClosed(): void {
    const { store } = this.#ctx;
    this.#apply(setClosed(store.content, !store.content.doc.spline.closed));
  }

  newSpline(): void {
    const ctx = this.#ctx;
    this.setMode('spline');
    // A new empty path on top (the others stay); an empty active subpath is drawn into as it is.
    if (ctx.store.content.doc.spline.knots.length > 0) this.#apply(addPath(ctx.store.content));
    ctx.setTool('pen');
    ctx.announce('New path: click to add knots, drag to pull out tangents; Enter or Esc finishes');
  }

  setKnotMode(mode: KnotMode): void {
    const { store } = this.#ctx;
    const sel = store.content.selection;
    if (!sel || !('index' in sel)) {
      this.#ctx.announce('Select a knot first');
      return;
    }
    this.#apply(setKnotMode(store.content, sel.index, mode));
  }

  /** Delete: the selected knots; while the pen draws, Backspace removes the last knot. */
  deleteSelection(lastWhileDrawing: boolean): void {
    const ctx = this.#ctx;
    const { store } = ctx;
    if (store.mode !== 'spline') return;
    const n = store.content.doc.spline.knots.length;
    if (lastWhileDrawing && ctx.tool === 'pen' && n > 0) {
      this.#apply(removeKnot(store.content, n - 1));
      return;
    }
    const sel = store.content.selection;
    if (sel?.kind === 'knots') this.#apply(deleteKnots(store.content, currentRefs(ctx)));
    else if (sel && 'index' in sel) this.#apply(removeKnot(store.content, sel.index));
    else ctx.announce('Select a knot to delete');
  }

  // ---- Many knots and paths (Spline mode) ----------------------------------------------------------------------

  /** Selects every knot of every visible path. */
  selectAll(): void {
    const ctx = this.#ctx;
    if (ctx.store.mode !== 'spline') return;
    const refs = allRefs(ctx.store.content.doc);
    selectKnots(ctx, refs);
    ctx.announce(refs.length ? `Selected all ${refs.length} knots` : 'Nothing to select');
  }

  /** What a copy takes: the selected knots' subpaths or runs, or the whole active path when nothing is selected. */
  #copied(): SplineModel[] {
    const { doc, selection } = this.#ctx.store.content;
    const refs = selectedRefs(doc, selection);
    if (refs.length) return copiedSubpaths(doc, refs);
    return (doc.paths[doc.active.path]?.subpaths ?? []).filter((s) => s.knots.length >= 2);
  }

  /** Copies the selection (or the active path) as SVG path data. Returns whether there was something to copy. */
  async copy(cut = false): Promise<boolean> {
    const ctx = this.#ctx;
    if (ctx.store.mode !== 'spline') return false;
    const subs = this.#copied();
    const d = subpathData(subs);
    if (!d) {
      ctx.announce('Select knots or a path to copy (two neighbouring knots at least)');
      return false;
    }
    const where = await writeClipboard(d, subs);
    const what = `${subs.length} subpath${subs.length === 1 ? '' : 's'}`;
    const note = where === 'memory' ? ' (kept here: the system clipboard is not available)' : ' as SVG path data';
    if (cut) {
      const refs = currentRefs(ctx);
      const c = ctx.store.content;
      const edit = refs.length ? deleteKnots(c, refs) : deletePath(c, c.doc.active.path);
      if (edit) ctx.store.apply({ ...edit, label: `Cut ${what}` });
    }
    ctx.announce(`${cut ? 'Cut' : 'Copied'} ${what}${note}`);
    return true;
  }

  /** Pastes SVG path data (the editor's own copy exactly) as a new path; bad data changes nothing. */
  pasteText(text: string): boolean {
    const ctx = this.#ctx;
    const { store } = ctx;
    if (store.mode !== 'spline') this.setMode('spline');
    const own = copiedModels(text);
    let subs: readonly SplineModel[];
    try {
      subs = own ?? fromSVGPath(text).map((s) => modelFromSpline(s, undefined));
    } catch (e) {
      ctx.announce(`Could not paste: ${e instanceof Error ? e.message : String(e)}`);
      throw e;
    }
    const same = text.trim() === this.#lastPasted;
    this.#pastes = same ? this.#pastes + 1 : own ? 1 : 0;
    this.#lastPasted = text.trim();
    const off = PASTE_OFFSET * this.#pastes;
    return this.#apply(pastePath(store.content, subs, [off, off], 'Pasted'));
  }

  #lastPasted = '';
  #pastes = 0;

  async paste(): Promise<void> {
    const text = await readClipboard();
    if (!text.trim()) {
      this.#ctx.announce('The clipboard is empty');
      return;
    }
    try {
      this.pasteText(text);
    } catch {
      // Announced.
    }
  }

  /** Duplicates the selection (or the active path) as a new path, offset a little. */
  duplicate(): void {
    const subs = this.#copied();
    if (!subs.length) {
      this.#ctx.announce('Select knots or a path to duplicate');
      return;
    }
    this.#apply(pastePath(this.#ctx.store.content, subs, [PASTE_OFFSET, PASTE_OFFSET], 'Duplicated'));
  }

  #pathEdit(edit: Edit | null, why: string): void {
    if (this.#ctx.store.mode !== 'spline') return;
    if (!this.#apply(edit)) this.#ctx.announce(why);
  }

  join(): void {
    this.#pathEdit(joinEnds(this.#ctx.store.content), 'Select two end knots of open subpaths to join them');
  }

  split(): void {
    this.#pathEdit(
      splitAt(this.#ctx.store.content),
      'Select one inner knot (or any knot of a closed subpath) to split',
    );
  }

  /** Splits the selected paths (or the active one) at their intersections, found as the overlay finds them. */
  splitAtIntersections(): void {
    const accuracy = intersectionAccuracy(this.#ctx.renderer.viewport);
    this.#pathEdit(
      splitAtDocIntersections(this.#ctx.store.content, accuracy),
      'No intersections on the selected paths to split at',
    );
  }

  reverse(): void {
    this.#pathEdit(reverseSubpaths(this.#ctx.store.content), 'Nothing to reverse');
  }

  straighten(): void {
    this.#pathEdit(
      straightenSegments(this.#ctx.store.content),
      'Select two neighbouring knots, or the first knot of a segment',
    );
  }

  finishPen(): void {
    const ctx = this.#ctx;
    if (ctx.tool !== 'pen') return;
    ctx.setTool('select');
    ctx.transient.pen = null;
    ctx.announce(`Finished: ${ctx.store.content.doc.spline.knots.length} knots`);
  }

  /** The items Tab cycles through, in order. */
  tabOrder(): NonNullable<Selection>[] {
    const session = this.#ctx.store.session;
    if (session.mode === 'segment') {
      const controls = segmentControls(session.content.doc.segment);
      return (['p0', 'r0', 'b1', 'b2', 'p1', 'r1'] as const).filter((k) => controls[k]).map((kind) => ({ kind }));
    }
    const spline = built(session.content.doc.spline).spline;
    const out: NonNullable<Selection>[] = [];
    const n = session.content.doc.spline.knots.length;
    for (let i = 0; i < n; i++) {
      out.push({ kind: 'knot', index: i });
      if (spline && handleTip(spline, i, 'in')) out.push({ kind: 'in', index: i });
      if (spline && handleTip(spline, i, 'out')) out.push({ kind: 'out', index: i });
    }
    return out;
  }

  /** Selects the next (or previous) item; returns false at the end, so Tab can leave the canvas. */
  cycle(backwards: boolean): boolean {
    const { store } = this.#ctx;
    const order = this.tabOrder();
    const sel = store.content.selection;
    const key = JSON.stringify(sel);
    const at = order.findIndex((t) => JSON.stringify(t) === key);
    const next = at < 0 ? (backwards ? order.length - 1 : 0) : at + (backwards ? -1 : 1);
    const target = order[next];
    if (!target) return false;
    store.select(target);
    this.#ctx.announce(`Selected ${describeTarget(target)}${this.#position(target)}`);
    return true;
  }

  #position(t: NonNullable<Selection>): string {
    const { store } = this.#ctx;
    if ('index' in t) {
      const k = store.content.doc.spline.knots[t.index];
      return k ? ` at (${fmt(k.x)}, ${fmt(k.y)}), ${k.mode}` : '';
    }
    const s = store.content.doc.segment;
    if (t.kind === 'b1' || t.kind === 'b2' || t.kind === 'keys' || t.kind === 'knots') return '';
    const v = s[t.kind];
    return ` = (${fmt(v[0])}, ${fmt(v[1])})`;
  }

  /** Moves the selected item by (dx, dy) world units; key repeats merge into one undo step. */
  nudge(dx: number, dy: number, breaks: boolean, repeat: boolean): void {
    const ctx = this.#ctx;
    const { store } = ctx;
    const sel = store.content.selection;
    if (!sel) {
      ctx.announce('Select something first (Tab cycles through knots and handles)');
      return;
    }
    if (!repeat) {
      store.seal();
      this.nudgeKey = gestureKey('nudge');
      this.#nudgeBase = store.content;
      this.#nudged = [0, 0];
    }
    const key = this.nudgeKey;
    const c = store.content;
    let edit: Edit | null = null;
    if (sel.kind === 'knots') {
      // One exact translation from the content before the first press of the repeat.
      this.#nudged = [this.#nudged[0] + dx, this.#nudged[1] + dy];
      const base = this.#nudgeBase ?? c;
      const n = sel.items.length;
      edit = transformKnots(
        base,
        selectedRefs(base.doc, base.selection),
        translate(...this.#nudged),
        `Moved ${n} knots`,
      );
    } else if ('index' in sel) {
      const k = c.doc.spline.knots[sel.index];
      if (!k) return;
      if (sel.kind === 'knot') edit = moveKnot(c, sel.index, [k.x + dx, k.y + dy]);
      else {
        const spline = built(c.doc.spline).spline;
        const tip = spline && handleTip(spline, sel.index, sel.kind);
        if (!tip) return;
        const r = tangentOfHandle([k.x, k.y], [tip[0] + dx, tip[1] + dy], sel.kind);
        edit = setHandle(c, sel.index, sel.kind, r, breaks);
      }
    } else if (sel.kind !== 'keys') {
      const s = c.doc.segment;
      if (sel.kind === 'p0' || sel.kind === 'p1')
        edit = setSegmentVector(c, sel.kind, [s[sel.kind][0] + dx, s[sel.kind][1] + dy]);
      else if (sel.kind === 'r0' || sel.kind === 'r1')
        edit = setSegmentVector(c, sel.kind, tangentOfArrowMoved(s[sel.kind], [dx, dy], s.handleScale));
      else {
        const b = segmentControls(s, true)[sel.kind]!;
        edit = setSegmentBezier(c, sel.kind, [b[0] + dx, b[1] + dy]);
      }
    }
    if (store.apply(edit, key)) ctx.announce(`${edit!.label}${this.#position(sel)}`);
  }

  nudgeKey = '';
  #nudgeBase: Content | null = null;
  #nudged: [number, number] = [0, 0];
}

/** A paste of the editor's own copy lands this far (world units) from the last one, down and right. */
const PASTE_OFFSET = 10;
