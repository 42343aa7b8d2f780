/**
 * Graph mode's pointer input: a press starts one of the gestures of `graph-gestures/` (drag keys, drag a handle of a
 * selected key, box select, pan, scrub the play head in the ruler) or toggles a key in the selection; the wheel zooms
 * about the pointer and a double-click adds a key.
 * @module
 */
import { keyHandles } from '../model/track.ts';
import { addKey } from '../model/track-commands.ts';
import { RULER } from './graph-draw.ts';
import { CLICK, type GraphGesture, type GraphHost, keysOf, selectedOf, selectKeys } from './graph-gesture.ts';
import { boxSelect } from './graph-gestures/box.ts';
import { dragKeyHandle } from './graph-gestures/key-handle.ts';
import { dragKeys } from './graph-gestures/keys.ts';
import { panGraph } from './graph-gestures/pan.ts';
import { scrub } from './graph-gestures/scrub.ts';
import { toScreen, toWorld, zoomAbout } from './graph-window.ts';

/** Pick radius, CSS pixels. */
const HIT = 8;

interface Active {
  readonly gesture: GraphGesture;
  /** Where the press was, CSS pixels. */
  readonly x: number;
  readonly y: number;
  dragged: boolean;
}

export class GraphPointer {
  readonly #h: GraphHost;
  #active: Active | null = null;

  constructor(host: GraphHost) {
    this.#h = host;
    const c = host.canvas;
    c.addEventListener('pointerdown', (e) => this.#down(e));
    c.addEventListener('pointermove', (e) => this.#move(e));
    c.addEventListener('pointerup', (e) => this.#up(e));
    c.addEventListener('pointercancel', (e) => this.#up(e));
    c.addEventListener('wheel', (e) => this.#wheel(e), { passive: false });
    c.addEventListener('dblclick', (e) => {
      const [x, y] = this.#local(e);
      if (this.#hitKey(x, y) >= 0 || y > this.#h.size().h - RULER) return;
      const [t, v] = toWorld(this.#h.win(), this.#h.size(), x, y);
      const store = this.#h.store;
      if (store.apply(addKey(store.content, this.#h.channel(), t, v))) store.seal();
    });
  }

  get dragging(): boolean {
    return this.#active !== null;
  }

  /** CSS pixels from the canvas's content box (the border is not part of it). */
  #local(e: { clientX: number; clientY: number }): [number, number] {
    const c = this.#h.canvas;
    const r = c.getBoundingClientRect();
    return [e.clientX - r.left - c.clientLeft, e.clientY - r.top - c.clientTop];
  }

  #hitKey(x: number, y: number): number {
    const win = this.#h.win();
    const size = this.#h.size();
    let best = -1;
    let bestD = HIT;
    keysOf(this.#h).forEach((k, i) => {
      const [kx, ky] = toScreen(win, size, k.t, k.v);
      const d = Math.hypot(kx - x, ky - y);
      if (d <= bestD) {
        best = i;
        bestD = d;
      }
    });
    return best;
  }

  #hitHandle(x: number, y: number): { index: number; side: 'in' | 'out' } | null {
    const win = this.#h.win();
    const size = this.#h.size();
    const keys = keysOf(this.#h);
    const sel = selectedOf(this.#h);
    if (sel.length > 64) return null;
    let best: { index: number; side: 'in' | 'out' } | null = null;
    let bestD = HIT;
    for (const i of sel) {
      const hs = keyHandles(keys, i, this.#h.store.content.doc.animation.wrap[this.#h.channel()]);
      for (const side of ['in', 'out'] as const) {
        const p = hs[side];
        if (!p) continue;
        const [hx, hy] = toScreen(win, size, p[0], p[1]);
        const d = Math.hypot(hx - x, hy - y);
        if (d <= bestD) {
          best = { index: i, side };
          bestD = d;
        }
      }
    }
    return best;
  }

  #down(e: PointerEvent): void {
    const h = this.#h;
    h.canvas.focus();
    if (e.button !== 0 && e.button !== 1) return;
    const [x, y] = this.#local(e);
    h.store.seal();
    const handle = e.button === 0 ? this.#hitHandle(x, y) : null;
    const key = e.button === 0 && !handle ? this.#hitKey(x, y) : -1;
    let gesture: GraphGesture;
    if (e.button === 1 || (e.altKey && !handle && key < 0)) gesture = panGraph(h, x, y);
    else if (handle) gesture = dragKeyHandle(h, handle.index, handle.side);
    else if (key >= 0) {
      const sel = selectedOf(h);
      if (e.shiftKey || e.ctrlKey || e.metaKey) {
        selectKeys(h, sel.includes(key) ? sel.filter((i) => i !== key) : [...sel, key]);
        return;
      }
      if (!sel.includes(key)) selectKeys(h, [key]);
      gesture = dragKeys(h, key, x, y);
    } else if (y > h.size().h - RULER) gesture = scrub(h, x, y);
    else gesture = boxSelect(h, x, y, e.shiftKey ? 'add' : e.ctrlKey || e.metaKey ? 'toggle' : 'replace');
    this.#active = { gesture, x, y, dragged: false };
    h.canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
  }

  #move(e: PointerEvent): void {
    const a = this.#active;
    if (!a) return;
    const [x, y] = this.#local(e);
    if (!a.dragged && !(Math.hypot(x - a.x, y - a.y) < CLICK)) a.dragged = true;
    const ctrl = e.ctrlKey || e.metaKey;
    a.gesture.move({ x, y, shift: e.shiftKey, ctrl, alt: e.altKey, dragged: a.dragged });
  }

  #up(e: PointerEvent): void {
    const a = this.#active;
    if (!a) return;
    this.#active = null;
    const h = this.#h;
    if (h.canvas.hasPointerCapture(e.pointerId)) h.canvas.releasePointerCapture(e.pointerId);
    a.gesture.end(a.dragged);
    h.store.seal();
  }

  #wheel(e: WheelEvent): void {
    e.preventDefault();
    const [x, y] = this.#local(e);
    const delta = e.deltaY || e.deltaX;
    const f = Math.exp(-delta * (e.deltaMode === 1 ? 0.05 : 0.0015));
    const ft = e.altKey ? 1 : f;
    const fv = e.shiftKey ? 1 : f;
    this.#h.setWindow(zoomAbout(this.#h.win(), this.#h.size(), x, y, ft, fv));
  }
}
