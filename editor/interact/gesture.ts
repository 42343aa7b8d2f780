/**
 * What a pointer gesture is: made by the press that starts it, fed the pointer's moves, told of the release. Each
 * gesture of the canvas is a module of `gestures/` (pan, drag a knot, drag a handle, drag a segment control, the
 * pen); Graph mode's are in `panels/graph-gestures.ts`. The controllers (`pointer.ts`, `panels/graph-pointer.ts`)
 * route the events, capture the pointer and decide which gesture a press starts.
 * @module
 */
import type { Vec } from '../model/types.ts';
import type { ScreenPoint } from '../view/viewport.ts';
import type { EditorContext } from './context.ts';
import { describeTarget } from './describe.ts';

/** One gesture from press to release; `Sample` is what its controller knows of a pointer event. */
export interface Gesture<Sample> {
  /** The canvas cursor while the gesture runs; absent: the cursor the hover gives. */
  readonly cursor?: string;
  /** The pointer moved while pressed. */
  move(at: Sample): void;
  /** The release. `dragged`: the pointer went far enough from the press to count as a drag, not a click. */
  end(dragged: boolean): void;
}

/** A pointer event on the curve canvas: where (CSS pixels and world units) and which modifiers are held. */
export interface CanvasSample {
  readonly screen: ScreenPoint;
  readonly world: Vec;
  /** Shift constrains directions to 15°; Ctrl (or ⌘) snaps to the grid. */
  readonly keys: { readonly shift: boolean; readonly ctrl: boolean };
  /** Alt breaks a knot's tangents. */
  readonly alt: boolean;
}

/** A gesture of the curve canvas. */
export interface CanvasGesture extends Gesture<CanvasSample> {
  /** Whether the pen's pulled-out handle stays drawn after the release (every other gesture's release hides it). */
  readonly keepsPull?: boolean;
}

/** The offset from a grabbed point to the pointer, so a drag keeps it where it was taken. */
export function grabOffset(pointer: Vec, at: Vec): Vec {
  return [pointer[0] - at[0], pointer[1] - at[1]];
}

/** Where the grabbed point goes for the pointer at `pointer`. */
export function ungrab(pointer: Vec, grab: Vec): Vec {
  return [pointer[0] - grab[0], pointer[1] - grab[1]];
}

/** Tells the status line what is selected (a press that did not drag). */
export function announceSelection(ctx: EditorContext): void {
  const sel = ctx.store.content.selection;
  if (sel) ctx.announce(`Selected ${describeTarget(sel)}`);
}
