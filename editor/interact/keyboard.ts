/**
 * Keyboard shortcuts. Canvas keys (Tab, arrows, Delete, Enter, Esc, knot modes) work when the canvas (or nothing) has
 * focus; global ones (undo, redo, tools, framing) work anywhere but in a text field. The table is
 * {@link SHORTCUTS}; the help dialog and the README list the same keys.
 * @module
 */

import type { KnotMode } from '../model/types.ts';
import type { Actions } from './actions.ts';
import type { EditorContext } from './context.ts';
import { isEditable } from './focus.ts';

/** The shortcuts, for the help dialog: [keys, what they do]. */
export const SHORTCUTS: readonly (readonly [string, string])[] = [
  ['V / P', 'Select tool / Pen tool'],
  ['N', 'Pencil: draw freehand, fitted within the tolerance of its options'],
  ['Click (pen)', 'Add a knot; drag to pull out its tangents'],
  ['Alt + drag', 'Break a knot’s tangents (G0): move one handle alone'],
  ['Shift + drag', 'Constrain angles to 15° steps'],
  ['Ctrl + drag', 'Snap to the grid'],
  ['Enter / Esc', 'Finish the pen; Esc also clears the selection'],
  ['Backspace', 'Remove the last knot while drawing; otherwise delete the selected knot'],
  ['Delete', 'Delete the selected knot'],
  ['Double-click the curve', 'Insert a knot at the exact nearest point'],
  ['A / B / G / C', 'Selected knot: auto, broken (G0), aligned (G1), mirrored (C1)'],
  ['O', 'Close or open the spline'],
  ['Tab / Shift + Tab', 'Cycle through knots and handles'],
  ['Arrows / Shift + arrows', 'Nudge the selection by 1 / 10 units'],
  ['Ctrl + Z', 'Undo'],
  ['Ctrl + Shift + Z / Ctrl + Y', 'Redo'],
  ['Wheel / + / −', 'Zoom about the pointer / the centre'],
  ['Space + drag, middle drag', 'Pan'],
  ['F / Home', 'Frame everything'],
  ['M', 'Cycle Spline, Segment and Graph mode'],
  ['Click / Shift + click', 'Select a knot of any path / add a knot to the selection'],
  ['Drag on empty canvas', 'Box select (Shift: add to the selection)'],
  ['Ctrl + A / Esc', 'Select every knot / clear the selection'],
  [
    'Drag the frame',
    'Move the selection; its handles scale (Shift: proportional, Alt: about the centre); outside a corner rotates',
  ],
  ['Ctrl + C / X / V / D', 'Copy, cut, paste, duplicate knots and paths (SVG path data)'],
  ['J / K', 'Join two selected end knots / split at the selected knot'],
  ['X', 'Split the selected paths (or the active one) at their intersections'],
  ['R / L', 'Reverse the selected subpaths / make the selected segment straight'],
  ['Shift + click (pen)', 'Start a new subpath in the same path; a selected first knot continues from there'],
  ['Ctrl + O', 'Open a JSON or SVG file'],
  ['Ctrl + V', 'Paste SVG path data as a new path, or open a pasted JSON document or SVG file'],
  ['?', 'Show these shortcuts'],
];

/** The letters that set the selected knot's mode (A, B, G, C). */
const KNOT_MODE_KEYS: ReadonlyMap<string, KnotMode> = new Map([
  ['a', 'auto'],
  ['b', 'G0'],
  ['g', 'G1'],
  ['c', 'C1'],
]);

export interface KeyboardHooks {
  openFile(): void;
  saveNow(): void;
  showHelp(): void;
}

export function installKeyboard(ctx: EditorContext, actions: Actions, hooks: KeyboardHooks): void {
  window.addEventListener('keydown', (e) => {
    if (document.querySelector('dialog[open]')) return; // a modal dialog handles its own keys (Esc closes it)
    const active = document.activeElement;
    const onCanvas = active === ctx.canvas || active === document.body || active === null;
    const ctrl = e.ctrlKey || e.metaKey;
    const key = e.key;
    if (isEditable(active)) {
      if (key === 'Escape') (active as HTMLElement).blur();
      return;
    }
    if (ctrl) {
      const lower = key.toLowerCase();
      if (lower === 'z' && !e.shiftKey) actions.undo();
      else if ((lower === 'z' && e.shiftKey) || lower === 'y') actions.redo();
      else if (lower === 'o') hooks.openFile();
      else if (lower === 's') hooks.saveNow();
      else if (lower === 'a' && ctx.store.mode === 'spline' && onCanvas) actions.selectAll();
      else if (lower === 'c' && ctx.store.mode === 'spline' && onCanvas) void actions.copy();
      else if (lower === 'x' && ctx.store.mode === 'spline' && onCanvas) void actions.copy(true);
      else if (lower === 'd' && ctx.store.mode === 'spline' && onCanvas) actions.duplicate();
      else return; // Ctrl+V: the browser's paste event (panels/io.ts)
      e.preventDefault();
      return;
    }
    if (key === ' ' && onCanvas) {
      ctx.spaceHeld = true;
      ctx.canvas.style.cursor = 'grab';
      e.preventDefault();
      return;
    }
    if (!onCanvas && active instanceof HTMLButtonElement && (key === 'Enter' || key === ' ')) return;
    const spline = ctx.store.mode === 'spline';
    // Letters act the same with Shift (and Caps Lock).
    const name = key.length === 1 ? key.toLowerCase() : key;
    const knotMode = KNOT_MODE_KEYS.get(name);
    if (knotMode) {
      if (spline) actions.setKnotMode(knotMode);
      e.preventDefault();
      return;
    }
    switch (name) {
      case 'Tab':
        if (active !== ctx.canvas) return;
        if (!actions.cycle(e.shiftKey)) return; // leave the canvas
        break;
      case 'ArrowLeft':
      case 'ArrowRight':
      case 'ArrowUp':
      case 'ArrowDown': {
        if (!onCanvas) return;
        const step = e.shiftKey ? 10 : 1;
        const dx = key === 'ArrowLeft' ? -step : key === 'ArrowRight' ? step : 0;
        const dy = key === 'ArrowUp' ? -step : key === 'ArrowDown' ? step : 0;
        actions.nudge(dx, dy, e.altKey, e.repeat);
        break;
      }
      case 'Delete':
        if (!onCanvas) return;
        actions.deleteSelection(false);
        break;
      case 'Backspace':
        if (!onCanvas) return;
        actions.deleteSelection(ctx.tool === 'pen');
        break;
      case 'Enter':
        if (!onCanvas) return;
        actions.finishPen();
        break;
      case 'Escape':
        if (ctx.tool === 'pen') actions.finishPen();
        else ctx.store.select(null);
        break;
      case 'Home':
        // A focused slider or control keeps Home (and End) for itself: it moves the slider to its minimum.
        if (!onCanvas) return;
        actions.frameAll();
        break;
      case 'f':
        actions.frameAll();
        break;
      case '+':
      case '=':
        actions.zoomBy(1.25);
        break;
      case '-':
      case '_':
        actions.zoomBy(0.8);
        break;
      case 'v':
        ctx.setTool('select');
        break;
      case 'p':
        if (!spline) actions.setMode('spline');
        ctx.setTool('pen');
        break;
      case 'n':
        if (!spline) actions.setMode('spline');
        ctx.setTool('pencil');
        break;
      case 'm':
        actions.setMode(spline ? 'segment' : ctx.store.mode === 'segment' ? 'graph' : 'spline');
        break;
      case 'o':
        if (spline) actions.toggleClosed();
        break;
      case 'j':
        if (spline) actions.join();
        break;
      case 'k':
        if (spline) actions.split();
        break;
      case 'x':
        if (spline) actions.splitAtIntersections();
        break;
      case 'r':
        if (spline) actions.reverse();
        break;
      case 'l':
        if (spline) actions.straighten();
        break;
      case '?':
        hooks.showHelp();
        break;
      default:
        return;
    }
    e.preventDefault();
  });
  window.addEventListener('keyup', (e) => {
    if (e.key === ' ') {
      ctx.spaceHeld = false;
      ctx.canvas.style.cursor = '';
    }
    if (e.key.startsWith('Arrow')) ctx.store.seal();
  });
  window.addEventListener('blur', () => {
    ctx.spaceHeld = false;
  });
}
