/**
 * The top bar (mode, tools, undo and redo, the 3D dock, file and export menu, help) and the overlay switches.
 * @module
 */
import type { Actions } from '../interact/actions.ts';
import type { EditorContext } from '../interact/context.ts';
import { SHORTCUTS } from '../interact/keyboard.ts';
import { OVERLAY_KEYS, type Overlays } from '../model/types.ts';
import type { SweepDock } from './dock3d.ts';
import { $, bindMenu } from './dom.ts';
import { GRAPH_SHORTCUTS } from './graph-keys.ts';
import type { ImportExport } from './io.ts';

const OVERLAY_NAMES: Readonly<Record<keyof Overlays, string>> = {
  polygon: 'Control polygon and handles',
  comb: 'Curvature comb',
  ticks: 'Arc-length ticks',
  dots: 'Speed dots',
  continuity: 'Continuity classes',
  grid: 'Grid',
  intersections: 'Intersections',
};

export class Toolbar {
  readonly #ctx: EditorContext;
  readonly #el = {
    modeSpline: $('#mode-spline', HTMLButtonElement),
    modeSegment: $('#mode-segment', HTMLButtonElement),
    modeGraph: $('#mode-graph', HTMLButtonElement),
    select: $('#tool-select', HTMLButtonElement),
    pen: $('#tool-pen', HTMLButtonElement),
    undo: $('#undo', HTMLButtonElement),
    redo: $('#redo', HTMLButtonElement),
    view3d: $('#view-3d', HTMLButtonElement),
    exportButton: $('#export-button', HTMLButtonElement),
    exportMenu: $('#export-menu', HTMLElement),
    help: $('#help-dialog', HTMLDialogElement),
    splinePanel: $('#spline-panel', HTMLElement),
    segmentPanel: $('#segment-panel', HTMLElement),
  };
  readonly #overlays = new Map<keyof Overlays, HTMLInputElement>();
  readonly #dock: SweepDock;

  constructor(ctx: EditorContext, actions: Actions, io: ImportExport, dock: SweepDock) {
    this.#ctx = ctx;
    this.#dock = dock;
    const el = this.#el;
    el.modeSpline.addEventListener('click', () => actions.setMode('spline'));
    el.modeSegment.addEventListener('click', () => actions.setMode('segment'));
    el.modeGraph.addEventListener('click', () => actions.setMode('graph'));
    el.select.addEventListener('click', () => ctx.setTool('select'));
    el.pen.addEventListener('click', () => {
      actions.setMode('spline');
      ctx.setTool('pen');
      ctx.announce('Pen: click to add knots, drag to pull out tangents; Enter or Esc finishes');
    });
    el.undo.addEventListener('click', () => actions.undo());
    el.redo.addEventListener('click', () => actions.redo());
    el.view3d.addEventListener('click', () => {
      void dock.toggle().then(() => this.update());
      this.update();
      ctx.announce(dock.isOpen ? "3D sweep shown: set each knot's height z in the inspector" : '3D sweep hidden');
    });
    $('#new', HTMLButtonElement).addEventListener('click', () => actions.newSpline());
    $('#open', HTMLButtonElement).addEventListener('click', () => io.pickFile());
    const closeMenu = bindMenu(el.exportButton, el.exportMenu);
    const item = (id: string, run: () => void) =>
      $(id, HTMLButtonElement).addEventListener('click', () => {
        closeMenu();
        run();
      });
    item('#export-svg', () => io.exportSVG());
    item('#export-json', () => io.exportJSON());
    item('#export-png', () => io.exportPNG());
    item('#export-obj', () => void dock.exportMesh('obj', io.fileTitle()).then(() => this.update()));
    item('#export-glb', () => void dock.exportMesh('glb', io.fileTitle()).then(() => this.update()));
    item('#copy-ts', () => void io.copySnippet());
    item('#export-track-glb', () => io.exportTrackGLB());
    item('#copy-css', () => void io.copyCSSEasing());
    item('#export-lottie', () => io.exportLottie());
    item('#preview-lottie', () => void io.previewLottie());
    const rows = [...SHORTCUTS, ...GRAPH_SHORTCUTS].map(([keys, what]) => {
      const tr = document.createElement('tr');
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = keys;
      const td = document.createElement('td');
      td.textContent = what;
      tr.append(th, td);
      return tr;
    });
    $('#shortcuts', HTMLTableSectionElement).replaceChildren(...rows);
    $('#help', HTMLButtonElement).addEventListener('click', () => this.showHelp());
    for (const input of document.querySelectorAll<HTMLInputElement>('input[data-overlay]')) {
      const key = input.dataset.overlay as keyof Overlays;
      if (!OVERLAY_KEYS.includes(key)) continue;
      this.#overlays.set(key, input);
      input.addEventListener('change', () => {
        ctx.store.setOverlay(key, input.checked);
        ctx.announce(`${OVERLAY_NAMES[key]} ${input.checked ? 'on' : 'off'}`);
      });
    }
  }

  showHelp(): void {
    if (!this.#el.help.open) this.#el.help.showModal();
  }

  update(): void {
    const { store, tool } = this.#ctx;
    const el = this.#el;
    const spline = store.mode === 'spline';
    el.modeSpline.setAttribute('aria-pressed', String(spline));
    el.modeSegment.setAttribute('aria-pressed', String(store.mode === 'segment'));
    el.modeGraph.setAttribute('aria-pressed', String(store.mode === 'graph'));
    el.select.setAttribute('aria-pressed', String(tool === 'select'));
    el.pen.setAttribute('aria-pressed', String(tool === 'pen'));
    el.pen.disabled = !spline;
    el.view3d.setAttribute('aria-pressed', String(this.#dock.isOpen));
    el.view3d.disabled = !spline;
    const h = store.history;
    el.undo.disabled = !h.canUndo;
    el.redo.disabled = !h.canRedo;
    el.undo.title = h.undoLabel ? `Undo: ${h.undoLabel} (Ctrl+Z)` : 'Undo (Ctrl+Z)';
    el.redo.title = h.redoLabel ? `Redo: ${h.redoLabel} (Ctrl+Shift+Z)` : 'Redo (Ctrl+Shift+Z)';
    el.splinePanel.hidden = !spline;
    el.segmentPanel.hidden = store.mode !== 'segment';
    // The overlays and the legend are about the curve canvas, which Graph mode covers.
    $('#overlays-group', HTMLElement).hidden = store.mode === 'graph';
    $('#legend-group', HTMLElement).hidden = store.mode === 'graph';
    for (const [key, input] of this.#overlays) input.checked = store.overlays[key];
  }
}
