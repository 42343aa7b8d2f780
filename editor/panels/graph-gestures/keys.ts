/**
 * Drag the selected keys (after the pointer has gone a click's distance): Shift locks the axis that moved most, Ctrl
 * snaps the grabbed key's time to frames. Keys stay between their neighbours. A click on one of several selected
 * keys selects it alone. One drag is one undo step.
 * @module
 */
import { moveKeys } from '../../model/track-commands.ts';
import { FPS, type GraphGesture, type GraphHost, keysOf, selectedOf, selectKeys } from '../graph-gesture.ts';

/** Drags the selection, taken at key `grabbed` with the pointer at (x, y). */
export function dragKeys(h: GraphHost, grabbed: number, x: number, y: number): GraphGesture {
  const base = keysOf(h);
  const indices = selectedOf(h);
  const collapse = indices.length > 1;
  return {
    move(at) {
      if (!at.dragged) return;
      const win = h.win();
      const size = h.size();
      const store = h.store;
      let dx = at.x - x;
      let dy = at.y - y;
      if (at.shift) {
        if (Math.abs(dx) >= Math.abs(dy)) dy = 0;
        else dx = 0;
      }
      let dt = (dx / size.w) * (win.t1 - win.t0);
      const dv = (-dy / size.h) * (win.v1 - win.v0);
      if (at.ctrl) {
        const t = base[grabbed]!.t;
        dt = Math.round((t + dt) * FPS) / FPS - t;
      }
      store.apply(moveKeys(store.content, h.channel(), base, indices, dt, dv), 'graph-drag');
    },
    end(dragged) {
      if (!dragged && collapse) selectKeys(h, [grabbed]);
    },
  };
}
