/**
 * The bounding box of a selection of many knots and its handles, in screen space (the Figma and Inkscape
 * conventions): eight square handles on the corners and edge midpoints scale about the opposite side, a ring just
 * outside each corner rotates about the centre, and the inside moves.
 * @module
 */
import { knotAt, selectedRefs } from '../model/paths.ts';
import type { KnotRef, Session } from '../model/types.ts';
import { type ScreenPoint, type Viewport, worldXYToScreen } from './viewport.ts';

/** A handle of the frame: a corner or edge (which sides it moves, −1 left/top, 0 none, 1 right/bottom). */
export interface FrameHandle {
  readonly kind: 'scale' | 'rotate';
  readonly sx: -1 | 0 | 1;
  readonly sy: -1 | 0 | 1;
}

/** The selection's frame in world and screen units. */
export interface Frame {
  readonly refs: readonly KnotRef[];
  /** World box. */
  readonly min: readonly [number, number];
  readonly max: readonly [number, number];
  /** Screen box, CSS pixels. */
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
}

/** Half the side of a scale handle, and the reach of the rotate ring beyond a corner, CSS pixels. */
export const HANDLE_HALF = 4.5;
export const ROTATE_REACH = 18;
/** The frame's margin around the knots, CSS pixels: a press on a knot takes the knot, not a handle. */
export const PAD = 10;
/** Frames smaller than this on screen show no edge handles (they would cover the knots). */
const MIN_EDGE = 24;

/** The frame of the selected knots when there are two or more, else null. */
export function selectionFrame(session: Session, view: Viewport): Frame | null {
  const { doc, selection } = session.content;
  if (selection?.kind !== 'knots') return null;
  const refs = selectedRefs(doc, selection);
  if (refs.length < 2) return null;
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = Number.NEGATIVE_INFINITY;
  for (const r of refs) {
    const k = knotAt(doc, r)!;
    x0 = Math.min(x0, k.x);
    y0 = Math.min(y0, k.y);
    x1 = Math.max(x1, k.x);
    y1 = Math.max(y1, k.y);
  }
  const a = worldXYToScreen(view, x0, y0);
  const b = worldXYToScreen(view, x1, y1);
  return { refs, min: [x0, y0], max: [x1, y1], x0: a.x - PAD, y0: a.y - PAD, x1: b.x + PAD, y1: b.y + PAD };
}

/** The handles of a frame and where they are on screen. */
export function frameHandles(f: Frame): { handle: FrameHandle; x: number; y: number }[] {
  const out: { handle: FrameHandle; x: number; y: number }[] = [];
  const wide = f.x1 - f.x0 >= MIN_EDGE;
  const tall = f.y1 - f.y0 >= MIN_EDGE;
  for (const sy of [-1, 0, 1] as const) {
    for (const sx of [-1, 0, 1] as const) {
      if (sx === 0 && sy === 0) continue;
      if ((sx === 0 && !wide) || (sy === 0 && !tall)) continue;
      const x = sx < 0 ? f.x0 : sx > 0 ? f.x1 : (f.x0 + f.x1) / 2;
      const y = sy < 0 ? f.y0 : sy > 0 ? f.y1 : (f.y0 + f.y1) / 2;
      out.push({ handle: { kind: 'scale', sx, sy }, x, y });
    }
  }
  return out;
}

/** What a press at `p` takes of the frame: a handle, the inside (`move`), or nothing. */
export function frameHit(f: Frame, p: ScreenPoint): FrameHandle | 'move' | null {
  for (const h of frameHandles(f)) {
    if (Math.abs(p.x - h.x) <= HANDLE_HALF + 1.5 && Math.abs(p.y - h.y) <= HANDLE_HALF + 1.5) return h.handle;
  }
  const inside = p.x >= f.x0 && p.x <= f.x1 && p.y >= f.y0 && p.y <= f.y1;
  if (inside) return 'move';
  for (const sx of [-1, 1] as const) {
    for (const sy of [-1, 1] as const) {
      const cx = sx < 0 ? f.x0 : f.x1;
      const cy = sy < 0 ? f.y0 : f.y1;
      const dx = (p.x - cx) * sx;
      const dy = (p.y - cy) * sy;
      // Outside the corner, within the reach: the rotate ring.
      if (
        (dx > 0 || dy > 0) &&
        dx > -HANDLE_HALF &&
        dy > -HANDLE_HALF &&
        Math.hypot(Math.max(dx, 0), Math.max(dy, 0)) <= ROTATE_REACH
      )
        return { kind: 'rotate', sx, sy };
    }
  }
  return null;
}

/** The CSS cursor of a frame handle. */
export function frameCursor(h: FrameHandle | 'move'): string {
  if (h === 'move') return 'move';
  if (h.kind === 'rotate') return 'alias';
  if (h.sx === 0) return 'ns-resize';
  if (h.sy === 0) return 'ew-resize';
  return h.sx === h.sy ? 'nwse-resize' : 'nesw-resize';
}
