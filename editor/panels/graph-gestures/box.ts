/**
 * Box select: the keys inside the dragged rectangle replace the selection, are added to it (Shift) or toggled in it
 * (Ctrl). A box smaller than a click selects nothing (a click on empty graph clears the selection).
 * @module
 */
import { CLICK, type GraphGesture, type GraphHost, keysOf, selectedOf, selectKeys } from '../graph-gesture.ts';
import { toScreen } from '../graph-window.ts';

/** A box from (x, y). */
export function boxSelect(h: GraphHost, x: number, y: number, mode: 'replace' | 'add' | 'toggle'): GraphGesture {
  const box = { x0: x, y0: y, x1: x, y1: y };
  return {
    move(at) {
      box.x1 = at.x;
      box.y1 = at.y;
      h.setBox(box);
    },
    end() {
      h.setBox(null);
      const small = Math.hypot(box.x1 - box.x0, box.y1 - box.y0) < CLICK;
      const win = h.win();
      const size = h.size();
      const [xa, xb] = [Math.min(box.x0, box.x1), Math.max(box.x0, box.x1)];
      const [ya, yb] = [Math.min(box.y0, box.y1), Math.max(box.y0, box.y1)];
      const inside: number[] = [];
      if (!small) {
        keysOf(h).forEach((k, i) => {
          const [kx, ky] = toScreen(win, size, k.t, k.v);
          if (kx >= xa && kx <= xb && ky >= ya && ky <= yb) inside.push(i);
        });
      }
      const sel = selectedOf(h);
      if (mode === 'replace') selectKeys(h, inside);
      else if (mode === 'add') selectKeys(h, [...sel, ...inside]);
      else selectKeys(h, [...sel.filter((i) => !inside.includes(i)), ...inside.filter((i) => !sel.includes(i))]);
      if (!small) h.announce(`${selectedOf(h).length} keys selected`);
    },
  };
}
