/**
 * The 3D dock below the canvas: hosts the sweep panel (`./sweep3d/`), which bundles three.js and is therefore loaded
 * the first time the dock opens, never before. While open it sweeps the editor's 2D spline lifted by the knot heights.
 * Test state on `#dock-3d`: `data-open`, `data-loaded`, `data-heights` (the heights last sent, comma-separated).
 * @module
 */
import type { EditorContext } from '../interact/context.ts';
import { built } from '../model/build.ts';
import { $, download } from './dom.ts';
import { slug } from './io.ts';
import type { SweepPanel } from './sweep3d/index.ts';

/** The least time between two rebuilds of the sweep, milliseconds. */
const REBUILD_INTERVAL = 250;

export class SweepDock {
  readonly #ctx: EditorContext;
  readonly #host = $('#dock-3d', HTMLElement);
  #panel: SweepPanel | null = null;
  #loading: Promise<SweepPanel> | null = null;
  #open = false;
  /** The spline model last sent to the panel, when it was sent, and the timer of a deferred update. */
  #sent: unknown = null;
  #last = Number.NEGATIVE_INFINITY;
  #timer = 0;
  /** Called after the dock opens or closes (the canvas changes size). */
  onToggle?: () => void;

  constructor(ctx: EditorContext) {
    this.#ctx = ctx;
  }

  get isOpen(): boolean {
    return this.#open;
  }

  /** Loads the sweep panel once (three.js comes with it). */
  #load(): Promise<SweepPanel> {
    this.#loading ??= import('./sweep3d/index.ts').then(({ createSweepPanel }) => {
      const { store } = this.#ctx;
      const panel = createSweepPanel(this.#host, {
        fileName: () => slug(store.content.doc.title),
        onSettings: (s) => store.setSweep3d(s), // saved in the document's `editor.sweep3d` extension
      });
      if (store.sweep3d) panel.setFrames(store.sweep3d.frames);
      this.#panel = panel;
      this.#host.dataset.loaded = 'true';
      return panel;
    });
    return this.#loading;
  }

  async setOpen(open: boolean): Promise<void> {
    if (open === this.#open) return;
    this.#open = open;
    this.#host.hidden = !open;
    this.#host.dataset.open = String(open);
    this.onToggle?.();
    if (!open) return;
    try {
      await this.#load();
    } catch (e) {
      this.#ctx.announce(`Could not load the 3D view: ${e instanceof Error ? e.message : String(e)}`);
      return;
    }
    if (this.#ctx.store.mode === 'spline') this.#send();
  }

  toggle(): Promise<void> {
    return this.setOpen(!this.#open);
  }

  /**
   * Sends the current spline and knot heights to the panel; nothing while closed or in Segment mode. Rebuilding the
   * sweep of a long spline takes far longer than a frame, so it runs at a bounded rate (at most once per
   * {@link REBUILD_INTERVAL}) and waits for the end of a drag: the 2D canvas stays fluid while the 3D view follows.
   */
  update(): void {
    const { store } = this.#ctx;
    if (!this.#panel || !this.#open || store.mode !== 'spline') return;
    if (this.#sent === store.content.doc.spline) return;
    const wait = this.#last + REBUILD_INTERVAL - performance.now();
    if (this.#ctx.dragging || wait > 0) {
      if (!this.#timer)
        this.#timer = window.setTimeout(
          () => {
            this.#timer = 0;
            this.update();
          },
          Math.max(wait, REBUILD_INTERVAL / 2),
        );
      return;
    }
    this.#send();
  }

  #send(): void {
    const panel = this.#panel;
    const { store } = this.#ctx;
    if (!panel) return;
    const model = store.content.doc.spline;
    this.#sent = model;
    if (this.#timer) clearTimeout(this.#timer);
    this.#timer = 0;
    const spline = built(model).spline;
    if (!spline) return;
    const heights = model.knots.map((k) => k.z);
    const radius = store.sweep3d?.radius;
    panel.update({ path2d: spline, heights, ...(radius ? { radius } : {}) });
    this.#host.dataset.heights = heights.join(',');
    this.#last = performance.now(); // the interval runs from the end of a rebuild
  }

  /** Downloads the swept mesh as OBJ or GLB, opening the dock first if needed. */
  async exportMesh(format: 'obj' | 'glb', title: string): Promise<void> {
    if (!built(this.#ctx.store.content.doc.spline).spline) {
      this.#ctx.announce('Nothing to export: the spline needs two knots');
      return;
    }
    if (this.#ctx.store.mode !== 'spline') {
      this.#ctx.announce('The 3D mesh is of the spline: switch to Spline mode to export it');
      return;
    }
    await this.setOpen(true);
    const panel = this.#panel;
    if (!panel) return;
    if (this.#sent !== this.#ctx.store.content.doc.spline) this.#send(); // a rebuild was still deferred
    try {
      if (format === 'obj') download(`${title}.obj`, new Blob([panel.exportOBJ()], { type: 'model/obj' }));
      else
        download(
          `${title}.glb`,
          new Blob([panel.exportGLB() as Uint8Array<ArrayBuffer>], { type: 'model/gltf-binary' }),
        );
      this.#ctx.announce(`Exported the swept mesh as ${format.toUpperCase()}`);
    } catch (e) {
      this.#ctx.announce(`Could not export the mesh: ${e instanceof Error ? e.message : String(e)}`);
    }
  }
}
