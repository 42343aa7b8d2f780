/**
 * Scrub the play head in the ruler: the time follows the pointer from the press on.
 * @module
 */
import type { GraphGesture, GraphHost } from '../graph-gesture.ts';
import { toWorld } from '../graph-window.ts';

/** Scrubs from (x, y): the play head goes there at once. */
export function scrub(h: GraphHost, x: number, y: number): GraphGesture {
  h.setTime(toWorld(h.win(), h.size(), x, y)[0]);
  return {
    move(at) {
      h.setTime(toWorld(h.win(), h.size(), at.x, at.y)[0]);
    },
    end() {},
  };
}
