/**
 * Pan the graph's window with the pointer (the middle button, or Alt-drag on empty graph).
 * @module
 */
import type { GraphGesture, GraphHost } from '../graph-gesture.ts';
import { pan } from '../graph-window.ts';

/** Pans from (x, y). */
export function panGraph(h: GraphHost, x: number, y: number): GraphGesture {
  let last = { x, y };
  return {
    move(at) {
      h.setWindow(pan(h.win(), h.size(), at.x - last.x, at.y - last.y));
      last = { x: at.x, y: at.y };
    },
    end() {},
  };
}
