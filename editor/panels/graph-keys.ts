/**
 * Graph mode's keyboard: tangent modes 1–8, interpolation I, delete, select all, nudge, frame, zoom, play.
 * Keys are taken (before the editor's global shortcuts) only in Graph mode, when the graph, the body or the curve
 * canvas has focus; the others (undo, redo, open, save, M, ?) fall through to the global handler.
 * @module
 */

import { isEditable } from '../interact/focus.ts';
import { KEY_INTERPS, KEY_MODES } from '../model/types.ts';

/** Graph mode's shortcuts, for the help dialog and the README: [keys, what they do]. */
export const GRAPH_SHORTCUTS: readonly (readonly [string, string])[] = [
  ['Click / Shift + click', 'Graph: select a key / add or remove it from the selection'],
  ['Drag on empty graph', 'Graph: box select (Shift adds, Ctrl toggles)'],
  [
    'Drag keys / handles',
    'Graph: move keys (Shift locks an axis, Ctrl snaps to 1/30 s frames); turn tangents (Alt breaks them)',
  ],
  ['Double-click the graph', 'Graph: add a key'],
  [`1 … ${KEY_MODES.length}`, `Graph: tangent mode ${KEY_MODES.join(', ')}`],
  ['I', `Graph: next interpolation (${KEY_INTERPS.join(' → ')})`],
  ['Ctrl + A / Esc', 'Graph: select all keys / none'],
  ['Arrows (Shift ×10)', 'Graph: nudge keys by a frame (1/30 s) or 1 % of the view'],
  ['Space / 0', 'Graph: play or pause / back to the start'],
  ['Wheel (Shift: time, Alt: value)', 'Graph: zoom about the pointer; middle or Alt + drag pans'],
];

export interface GraphKeyActions {
  setMode(index: number): void;
  cycleInterp(): void;
  deleteKeys(): void;
  selectAll(): void;
  selectNone(): void;
  nudge(frames: number, steps: number, repeat: boolean): void;
  frameAll(): void;
  zoom(factor: number): void;
  togglePlay(): void;
  rewind(): void;
  cycle(back: boolean): boolean;
}

export function installGraphKeys(
  active: () => boolean,
  graph: HTMLCanvasElement,
  curve: HTMLCanvasElement,
  a: GraphKeyActions,
): void {
  window.addEventListener(
    'keydown',
    (e) => {
      if (!active() || document.querySelector('dialog[open]')) return;
      const focus = document.activeElement;
      if (isEditable(focus)) return;
      if (!(focus === graph || focus === curve || focus === document.body || focus === null)) return;
      const ctrl = e.ctrlKey || e.metaKey;
      const key = e.key;
      const digit = /^[1-9]$/.test(key) ? Number(key) : 0;
      if (ctrl) {
        if (key.toLowerCase() !== 'a') return;
        a.selectAll();
      } else if (digit >= 1 && digit <= KEY_MODES.length) a.setMode(digit - 1);
      else if (key === 'i' || key === 'I') a.cycleInterp();
      else if (key === 'Delete' || key === 'Backspace') a.deleteKeys();
      else if (key === 'Escape') a.selectNone();
      else if (key.startsWith('Arrow')) {
        const k = e.shiftKey ? 10 : 1;
        const frames = key === 'ArrowLeft' ? -k : key === 'ArrowRight' ? k : 0;
        const steps = key === 'ArrowDown' ? -k : key === 'ArrowUp' ? k : 0;
        a.nudge(frames, steps, e.repeat);
      } else if (key === 'f' || key === 'F' || key === 'Home') a.frameAll();
      else if (key === '+' || key === '=') a.zoom(1.25);
      else if (key === '-' || key === '_') a.zoom(0.8);
      else if (key === ' ') {
        if (!e.repeat) a.togglePlay();
      } else if (key === '0') a.rewind();
      else if (key === 'Tab' && focus === graph) {
        if (!a.cycle(e.shiftKey)) return;
      } else return;
      e.preventDefault();
      e.stopImmediatePropagation();
    },
    true,
  );
}
