/**
 * Drag a handle of a selected key: its direction sets the slope, its time length the weight (weighted keys); Alt
 * breaks the tangents. One drag is one undo step.
 * @module
 */
import { setKeyHandle } from '../../model/track-commands.ts';
import type { GraphGesture, GraphHost } from '../graph-gesture.ts';
import { keysOf } from '../graph-gesture.ts';
import { toWorld } from '../graph-window.ts';

/** Drags the `side` handle of key `index`. */
export function dragKeyHandle(h: GraphHost, index: number, side: 'in' | 'out'): GraphGesture {
  return {
    move(at) {
      const store = h.store;
      const keys = keysOf(h);
      const k = keys[index];
      if (!k) return;
      const [t, v] = toWorld(h.win(), h.size(), at.x, at.y);
      const neighbour = keys[index + (side === 'out' ? 1 : -1)];
      if (!neighbour) return;
      const span = Math.abs(neighbour.t - k.t);
      const along = Math.max(span * 1e-3, side === 'out' ? t - k.t : k.t - t);
      const slope = side === 'out' ? (v - k.v) / along : (k.v - v) / along;
      const edit = setKeyHandle(store.content, h.channel(), index, side, slope, along / span, at.alt);
      store.apply(edit, 'graph-handle');
    },
    end() {},
  };
}
