/**
 * Pointer input on the canvas (mouse, pen and touch through Pointer Events). A press picks a gesture of `gestures/`
 * (drag a knot, a handle or a segment control, the pen, pan with Space-drag or the middle button; in Spline mode a
 * drag on empty canvas box-selects, Shift-click adds a knot to the selection, and a selection of many knots moves,
 * scales and rotates with its frame) and feeds it the moves past the drag threshold; double-click (or double-tap) inserts a knot on the curve;
 * hovering shows what a press would take; the wheel zooms about the pointer. One drag is one undo step.
 * @module
 */
import { insertKnotAt, setClosed } from '../model/commands.ts';
import { addSubpath } from '../model/path-commands.ts';
import { putSpline, reverseSpline } from '../model/paths.ts';
import type { Content, Vec } from '../model/types.ts';
import { frameCursor, frameHit, selectionFrame } from '../view/selection-frame.ts';
import type { Target } from '../view/targets.ts';
import { pointerToScreen, type ScreenPoint, screenToWorld, zoomAbout } from '../view/viewport.ts';
import type { EditorContext } from './context.ts';
import { fmt } from './describe.ts';
import { announceSelection, type CanvasGesture } from './gesture.ts';
import { boxSelect } from './gestures/box.ts';
import { dragHandle } from './gestures/handle.ts';
import { dragKnot } from './gestures/knot.ts';
import { pan } from './gestures/pan.ts';
import { penKnot, penTarget } from './gestures/pen.ts';
import { dragSegmentControl } from './gestures/segment.ts';
import { transformSelection } from './gestures/transform.ts';
import { COARSE_RADIUS, FINE_RADIUS, hitTest } from './hit.ts';
import { pencilStroke } from './pencil.ts';
import { probeSegment } from './probe.ts';
import { hitKnotRef, isSelected, selectKnots, toggleKnot } from './selection.ts';

/**
 * How a first press of the pen starts: with Shift, a new subpath in the active path; on a selected first knot of an
 * open subpath, that subpath reversed so the pen continues from it; else (null) it continues the active subpath's
 * last knot.
 */
function penStart(c: Content, shift: boolean): ((c: Content) => Content) | null {
  if (shift && c.doc.spline.knots.length > 0) return (x) => addSubpath(x).content;
  const sel = c.selection;
  const model = c.doc.spline;
  if (sel?.kind === 'knot' && sel.index === 0 && !model.closed && model.knots.length >= 2) {
    return (x) => ({ doc: putSpline(x.doc, reverseSpline(x.doc.spline)), selection: x.selection });
  }
  return null;
}

/** A double click or tap: two presses within this time and distance. */
const DOUBLE_MS = 400;
const DOUBLE_PX = 8;
/** A press becomes a drag after this many CSS pixels. */
const DRAG_PX = 3;

interface Active {
  readonly pointerId: number;
  readonly gesture: CanvasGesture;
  readonly down: ScreenPoint;
  moved: boolean;
}

export class PointerController {
  readonly #ctx: EditorContext;
  #active: Active | null = null;
  #lastDown: { time: number; at: ScreenPoint } | null = null;

  constructor(ctx: EditorContext) {
    this.#ctx = ctx;
    const c = ctx.canvas;
    c.addEventListener('pointerdown', (e) => this.#down(e));
    c.addEventListener('pointermove', (e) => this.#move(e));
    c.addEventListener('pointerup', (e) => this.#up(e));
    c.addEventListener('pointercancel', (e) => this.#up(e));
    c.addEventListener('pointerleave', () => {
      if (this.#active) return;
      ctx.transient.hover = null;
      ctx.transient.pen = null;
      if (ctx.store.mode === 'spline') ctx.transient.probe = null;
      ctx.renderer.invalidate(false, true);
    });
    c.addEventListener('wheel', (e) => this.#wheel(e), { passive: false });
    c.addEventListener('contextmenu', (e) => e.preventDefault());
  }

  get dragging(): boolean {
    return this.#active !== null;
  }

  #world(p: ScreenPoint): Vec {
    const w = screenToWorld(this.#ctx.renderer.viewport, p);
    return [w.x, w.y];
  }

  #radius(e: PointerEvent): number {
    return e.pointerType === 'mouse' ? FINE_RADIUS : COARSE_RADIUS;
  }

  #down(e: PointerEvent): void {
    const ctx = this.#ctx;
    if (this.#active) return; // one pointer edits at a time
    if (e.button !== 0 && e.button !== 1) return;
    ctx.canvas.focus({ preventScroll: true });
    const p = pointerToScreen(ctx.canvas, e);
    const now = performance.now();
    const isDouble =
      this.#lastDown !== null &&
      now - this.#lastDown.time < DOUBLE_MS &&
      Math.hypot(p.x - this.#lastDown.at.x, p.y - this.#lastDown.at.y) < DOUBLE_PX;
    this.#lastDown = isDouble ? null : { time: now, at: p };
    const gesture = e.button === 1 || ctx.spaceHeld ? pan(ctx, p) : isDouble ? this.#double(p, e) : this.#press(p, e);
    if (!gesture) return;
    e.preventDefault();
    try {
      ctx.canvas.setPointerCapture(e.pointerId);
    } catch {
      // Synthetic events have no active pointer to capture; the drag still works while over the canvas.
    }
    this.#active = { pointerId: e.pointerId, gesture, down: p, moved: false };
    this.#cursor(gesture.cursor ?? null);
  }

  /** A plain press: start a drag, add a knot with the pen, or pan on empty canvas. */
  #press(p: ScreenPoint, e: PointerEvent): CanvasGesture | null {
    const ctx = this.#ctx;
    const { store } = ctx;
    const session = store.session;
    const hit = hitTest(session, ctx.renderer.viewport, p, this.#radius(e));
    const w = this.#world(p);
    if (session.mode === 'segment') {
      if (hit && hit.kind !== 'curve' && hit.kind !== 'keys' && hit.kind !== 'knots' && !('index' in hit)) {
        store.select(hit);
        return dragSegmentControl(ctx, hit.kind, w);
      }
      store.select(null);
      return pan(ctx, p);
    }
    const model = session.content.doc.spline;
    if (ctx.tool === 'pencil') return pencilStroke(ctx, w);
    if (ctx.tool === 'pen') {
      if (hit?.kind === 'knot') {
        if (hit.index === 0 && model.knots.length >= 3 && !model.closed) {
          store.apply(setClosed(store.content, true));
          ctx.announce('Closed the spline');
          ctx.setTool('select');
          return null;
        }
        store.select(hit);
        return dragKnot(ctx, hit.index, w);
      }
      const start = ctx.penDrawing ? null : penStart(store.content, e.shiftKey);
      return penKnot(ctx, w, { shift: e.shiftKey && !start, ctrl: e.ctrlKey }, start);
    }
    const view = ctx.renderer.viewport;
    const frame = selectionFrame(session, view);
    const onFrame = frame ? frameHit(frame, p) : null;
    if (frame && onFrame && onFrame !== 'move') return transformSelection(ctx, onFrame, frame.refs, frame, w);
    if (hit?.kind === 'in' || hit?.kind === 'out') {
      store.select(hit);
      return dragHandle(ctx, hit.index, hit.kind, w);
    }
    const ref = hitKnotRef(session, view, p, this.#radius(e));
    if (ref) {
      if (e.shiftKey) {
        toggleKnot(ctx, ref);
        announceSelection(ctx);
        return null;
      }
      if (frame && isSelected(ctx, ref)) return transformSelection(ctx, 'move', frame.refs, frame, w);
      selectKnots(ctx, [ref]);
      return dragKnot(ctx, ref.index, w);
    }
    if (frame && onFrame === 'move') return transformSelection(ctx, 'move', frame.refs, frame, w);
    return boxSelect(ctx, w, e.shiftKey);
  }

  /** The second press of a double click or tap: insert a knot on the curve, or finish the pen on the last knot. */
  #double(p: ScreenPoint, e: PointerEvent): CanvasGesture | null {
    const ctx = this.#ctx;
    const { store } = ctx;
    const session = store.session;
    if (session.mode !== 'spline') return this.#press(p, e);
    const hit = hitTest(session, ctx.renderer.viewport, p, this.#radius(e), this.#radius(e));
    if (ctx.tool === 'pen') {
      if (hit?.kind === 'knot' && hit.index === session.content.doc.spline.knots.length - 1) {
        ctx.setTool('select');
        ctx.announce('Finished the spline');
        return null;
      }
      return this.#press(p, e);
    }
    if (hit?.kind === 'curve') {
      const edit = insertKnotAt(store.content, hit.u);
      if (store.apply(edit)) ctx.announce(`${edit!.label} at (${fmt(hit.x)}, ${fmt(hit.y)})`);
      ctx.transient.probe = null;
      return null;
    }
    return this.#press(p, e);
  }

  #move(e: PointerEvent): void {
    const ctx = this.#ctx;
    const p = pointerToScreen(ctx.canvas, e);
    const a = this.#active;
    if (!a) {
      this.#hover(p, e);
      return;
    }
    if (e.pointerId !== a.pointerId) return;
    if (!a.moved && Math.hypot(p.x - a.down.x, p.y - a.down.y) < DRAG_PX) return;
    a.moved = true;
    const keys = { shift: e.shiftKey, ctrl: e.ctrlKey || e.metaKey };
    a.gesture.move({ screen: p, world: this.#world(p), keys, alt: e.altKey });
    ctx.renderer.invalidate(false, true);
  }

  #up(e: PointerEvent): void {
    const ctx = this.#ctx;
    const a = this.#active;
    if (!a || e.pointerId !== a.pointerId) return;
    this.#active = null;
    try {
      ctx.canvas.releasePointerCapture(e.pointerId);
    } catch {
      // Not captured (a synthetic event).
    }
    ctx.store.seal();
    if (!a.gesture.keepsPull) ctx.transient.pull = null;
    this.#cursor(null);
    a.gesture.end(a.moved);
    this.#hover(pointerToScreen(ctx.canvas, e), e);
  }

  #hover(p: ScreenPoint, e: PointerEvent): void {
    const ctx = this.#ctx;
    const session = ctx.store.session;
    const t = ctx.transient;
    const view = ctx.renderer.viewport;
    if (session.mode === 'segment') {
      t.hover = e.pointerType === 'touch' ? null : hitTest(session, view, p, this.#radius(e));
      if (t.hover?.kind === 'curve') t.hover = null;
      probeSegment(ctx, p);
    } else {
      const hit = e.pointerType === 'touch' ? null : hitTest(session, view, p, this.#radius(e), 12);
      t.hover = hit?.kind === 'curve' ? null : hit;
      t.probe =
        hit?.kind === 'curve' && ctx.tool === 'select'
          ? { x: hit.x, y: hit.y, t: hit.u, caption: `u = ${hit.u.toFixed(3)} · double-click adds a knot` }
          : null;
      if (ctx.tool === 'pen' && !hit) {
        const { at, from } = penTarget(ctx, this.#world(p), { shift: e.shiftKey, ctrl: e.ctrlKey });
        t.pen = { from: from && [from[0], from[1]], to: [at[0], at[1]] };
      } else t.pen = null;
    }
    const frame = session.mode === 'spline' && ctx.tool === 'select' ? selectionFrame(session, view) : null;
    const onFrame = frame ? frameHit(frame, p) : null;
    this.#cursor(onFrame ? frameCursor(onFrame) : null, t.hover, t.probe !== null);
    ctx.renderer.invalidate(false, true);
  }

  #cursor(force: string | null, hover: Target | null = null, onCurve = false): void {
    const ctx = this.#ctx;
    const c =
      force ??
      (ctx.spaceHeld ? 'grab' : hover ? 'move' : ctx.tool !== 'select' ? 'crosshair' : onCurve ? 'copy' : 'default');
    ctx.canvas.style.cursor = c;
  }

  #wheel(e: WheelEvent): void {
    const ctx = this.#ctx;
    e.preventDefault();
    const scale = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
    const factor = Math.exp(-e.deltaY * scale * 0.0015);
    const p = pointerToScreen(ctx.canvas, e);
    ctx.store.setView(zoomAbout(ctx.renderer.view, ctx.renderer.top.width, ctx.renderer.top.height, p, factor));
  }
}
