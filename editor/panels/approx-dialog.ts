/**
 * The approximation tools' controls: the pencil's button and tolerance (CSS pixels), and the dialog of Simplify,
 * Offset path and Outline stroke (Edit menu) with its amount slider, join and cap, a before/after readout and a
 * preview of the result on the canvas. Applying is one command (model/approx-commands.ts), one undo step.
 * @module
 */
import type { HermiteSpline, StrokeOptions } from 'hermite';
import type { EditorContext } from '../interact/context.ts';
import { PENCIL_TOLERANCE, pencilTolerance, setPencilTolerance } from '../interact/pencil.ts';
import { activeHermitePath, knotCount, offsetActive, outlineActive, simplifyActive } from '../model/approx-commands.ts';
import { built } from '../model/build.ts';
import type { Edit } from '../model/commands.ts';
import type { SplineModel } from '../model/types.ts';
import { $, setText } from './dom.ts';

const splineOfModel = (m: SplineModel): HermiteSpline | null => built(m).spline;

export type ApproxKind = 'simplify' | 'offset' | 'outline';

const TITLES: Readonly<Record<ApproxKind, [string, string]>> = {
  simplify: ['Simplify path', 'Tolerance'],
  offset: ['Offset path', 'Distance'],
  outline: ['Outline stroke', 'Width'],
};

export class ApproxPanel {
  readonly #ctx: EditorContext;
  readonly #el = {
    pencil: $('#tool-pencil', HTMLButtonElement),
    tolerance: $('#pencil-tolerance', HTMLInputElement),
    dialog: $('#approx-dialog', HTMLDialogElement),
    title: $('#approx-title', HTMLElement),
    label: $('#approx-amount-label', HTMLElement),
    range: $('#approx-amount', HTMLInputElement),
    number: $('#approx-amount-number', HTMLInputElement),
    strokeRow: $('#approx-stroke-row', HTMLElement),
    join: $('#approx-join', HTMLSelectElement),
    cap: $('#approx-cap', HTMLSelectElement),
    readout: $('#approx-readout', HTMLOutputElement),
    apply: $('#approx-apply', HTMLButtonElement),
  };
  #kind: ApproxKind = 'simplify';
  #edit: Edit | null = null;

  constructor(ctx: EditorContext) {
    this.#ctx = ctx;
    const el = this.#el;
    el.pencil.addEventListener('click', () => {
      ctx.setTool('pencil');
      ctx.announce('Pencil: drag to draw freehand; the stroke is fitted on release');
    });
    el.tolerance.min = String(PENCIL_TOLERANCE.min);
    el.tolerance.max = String(PENCIL_TOLERANCE.max);
    el.tolerance.value = String(pencilTolerance());
    el.tolerance.addEventListener('change', () => {
      setPencilTolerance(Number(el.tolerance.value));
      el.tolerance.value = String(pencilTolerance());
    });
    for (const kind of ['simplify', 'offset', 'outline'] as const) {
      document
        .querySelector<HTMLButtonElement>(`button[data-edit="${kind}"]`)
        ?.addEventListener('click', () => this.open(kind));
    }
    el.range.addEventListener('input', () => {
      el.number.value = el.range.value;
      this.#preview();
    });
    el.number.addEventListener('input', () => {
      el.range.value = el.number.value;
      this.#preview();
    });
    el.join.addEventListener('change', () => this.#preview());
    el.cap.addEventListener('change', () => this.#preview());
    el.dialog.addEventListener('close', () => {
      if (el.dialog.returnValue === 'apply' && this.#edit && ctx.store.apply(this.#edit))
        ctx.announce(this.#edit.label);
      this.#edit = null;
      ctx.transient.approx = null;
      ctx.renderer.invalidate(false, true);
    });
  }

  /** Mirrors the tool into the pencil's button. */
  update(): void {
    this.#el.pencil.setAttribute('aria-pressed', String(this.#ctx.tool === 'pencil'));
    this.#el.pencil.disabled = this.#ctx.store.mode !== 'spline';
  }

  /** Opens the dialog of `kind` for the active path, its amount scaled to the path's size. */
  open(kind: ApproxKind): void {
    const ctx = this.#ctx;
    const path = activeHermitePath(ctx.store.content);
    if (!path) {
      ctx.announce('No path to work on: draw or select a path first');
      return;
    }
    const el = this.#el;
    this.#kind = kind;
    const b = path.bounds();
    const size = Math.hypot(b.max[0]! - b.min[0]!, b.max[1]! - b.min[1]!) || 1;
    const [title, label] = TITLES[kind];
    setText(el.title, title);
    setText(el.label, label);
    el.strokeRow.hidden = kind !== 'outline';
    const [min, max, value] =
      kind === 'simplify'
        ? [size * 1e-4, size * 0.05, size * 0.005]
        : kind === 'offset'
          ? [-size / 4, size / 4, size * 0.02]
          : [size * 1e-3, size / 4, size * 0.02];
    const step = (max - min) / 1000;
    for (const input of [el.range, el.number]) {
      input.min = String(min);
      input.max = String(max);
      input.step = kind === 'simplify' || input === el.range ? String(step) : 'any';
    }
    el.number.step = 'any';
    el.range.value = el.number.value = String(Number(value.toPrecision(3)));
    el.dialog.returnValue = '';
    el.dialog.showModal();
    this.#preview();
  }

  #preview(): void {
    const ctx = this.#ctx;
    const el = this.#el;
    const c = ctx.store.content;
    const amount = Number(el.number.value);
    // Offset and outline: within a tenth of a CSS pixel at this zoom.
    const tolerance = 0.1 / ctx.renderer.viewport.scale;
    let edit: Edit | null = null;
    let text: string;
    try {
      if (!Number.isFinite(amount)) throw new RangeError('enter a number');
      if (this.#kind === 'simplify') {
        edit = amount > 0 ? simplifyActive(c, amount) : null;
        const before = knotCount(c.doc.paths[c.doc.active.path]);
        const after = edit ? knotCount(edit.content.doc.paths[c.doc.active.path]) : before;
        text = `Knots: ${before} → ${after}`;
      } else {
        edit =
          this.#kind === 'offset'
            ? offsetActive(c, amount, tolerance)
            : outlineActive(c, {
                width: amount,
                join: el.join.value as StrokeOptions['join'],
                cap: el.cap.value as StrokeOptions['cap'],
                tolerance,
              });
        const made = edit?.content.doc.paths.at(-1);
        const n = made?.subpaths.length ?? 0;
        text = made ? `Result: ${n} subpath${n === 1 ? '' : 's'}, ${knotCount(made)} knots` : 'Nothing to make';
      }
    } catch (error) {
      edit = null;
      text = error instanceof Error ? error.message : String(error);
    }
    this.#edit = edit;
    el.apply.disabled = edit === null;
    setText(el.readout, text);
    const shown =
      edit === null
        ? null
        : this.#kind === 'simplify'
          ? edit.content.doc.paths[c.doc.active.path]
          : edit.content.doc.paths.at(-1);
    ctx.transient.approx = shown
      ? {
          splines: shown.subpaths.map(splineOfModel).filter((s): s is HermiteSpline => s !== null),
          fill: this.#kind === 'outline',
        }
      : null;
    ctx.renderer.invalidate(false, true);
  }
}
