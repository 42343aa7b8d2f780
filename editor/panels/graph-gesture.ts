/**
 * What Graph mode's gestures share: the host they act on (the graph view), what they know of a pointer event, and
 * the key list and selection of the channel shown. The gestures are the modules of `graph-gestures/`, behind the
 * editor's one gesture interface (`interact/gesture.ts`); `graph-pointer.ts` routes the events to them.
 * @module
 */
import type { Gesture } from '../interact/gesture.ts';
import type { Store } from '../model/store.ts';
import { keySelection, selectedKeys } from '../model/track.ts';
import type { Channel, GraphWindow, TrackKey } from '../model/types.ts';
import type { Size } from './graph-window.ts';

/** Frames per second of Ctrl-drag snapping and of nudging. */
export const FPS = 30;

/** A press that moves less than this is a click, CSS pixels. */
export const CLICK = 3;

export interface GraphHost {
  readonly store: Store;
  readonly canvas: HTMLCanvasElement;
  channel(): Channel;
  win(): GraphWindow;
  size(): Size;
  setWindow(win: GraphWindow): void;
  setTime(t: number): void;
  setBox(box: { x0: number; y0: number; x1: number; y1: number } | null): void;
  announce(msg: string): void;
}

/** A pointer event on the graph: CSS pixels from the canvas's content box, the modifiers, and whether it dragged. */
export interface GraphSample {
  readonly x: number;
  readonly y: number;
  readonly shift: boolean;
  /** Ctrl or ⌘. */
  readonly ctrl: boolean;
  readonly alt: boolean;
  /** The pointer has gone {@link CLICK} pixels from the press (since then, for the rest of the gesture). */
  readonly dragged: boolean;
}

export type GraphGesture = Gesture<GraphSample>;

/** The keys of the channel shown. */
export function keysOf(h: GraphHost): readonly TrackKey[] {
  return h.store.content.doc.animation[h.channel()];
}

/** The selected key indices of the channel shown. */
export function selectedOf(h: GraphHost): readonly number[] {
  return selectedKeys(h.store.content.selection, h.channel());
}

/** Selects keys of the channel shown. */
export function selectKeys(h: GraphHost, indices: Iterable<number>): void {
  h.store.select(keySelection(h.channel(), indices));
}
