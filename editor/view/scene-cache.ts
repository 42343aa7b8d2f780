/**
 * The static layer of a drag: while one knot of a long spline moves, only a few segments change (an auto knot's
 * tangent depends on its neighbours), yet redrawing the whole scene rasterizes every segment, handle and knot each
 * frame. The cache compares each frame's Béziers with the last frame's; when the segments that differ lie in a short
 * run, it draws everything else once into an offscreen canvas (grid, curve, handles, knots outside the run widened by
 * {@link RUN_MARGIN}), and each frame copies that canvas and draws only the run on top. Anything else that changes
 * (view, size, overlays, selection, palette, knot count, any other path or subpath) or a change outside the run redraws
 * in full.
 *
 * Used only where the scene draws no labels (more than the scene's dense-knot threshold of knots in view); such a
 * scene draws the curvature comb and the arc-length ticks, which depend on the whole curve, last and whole in every
 * frame, over the static layer.
 * @module
 */
import type { HermiteSpline } from 'hermite';
import type { Session } from '../model/types.ts';
import { beziers } from './beziers.ts';
import { Layer } from './layer.ts';
import type { Viewport } from './viewport.ts';

/** What part of a spline scene to draw: everything but a run of segments (and their knots), or only that run. */
export interface SceneRange {
  readonly skip?: readonly [number, number];
  readonly only?: readonly [number, number];
}

/** Segments on either side of the changed run that are left out of the static layer too (a drag's run can grow). */
const RUN_MARGIN = 8;
/** The longest changed run (segments) that is drawn over a static layer. */
const MAX_RUN = 24;
/** Visible knots above which the scene draws no labels (the scene's `DENSE_KNOTS`, `MAX_CHIPS` ≤ it). */
const DENSE = 600;

/**
 * The first and last segment whose Bézier control points differ by more than `tol` between `a` and `b` (same
 * segment count), or null when none do. A tolerance, not equality: moving one knot shifts every later knot value
 * `u`, and the segment lengths recomputed from the shifted values differ in their last bits.
 */
export function changedRun(a: HermiteSpline, b: HermiteSpline, tol: number): [number, number] | null {
  const x = beziers(a);
  const y = beziers(b);
  let lo = -1;
  for (let i = 0; i < x.length; i++)
    if (Math.abs(x[i]! - y[i]!) > tol) {
      lo = i;
      break;
    }
  if (lo < 0) return null;
  let hi = x.length - 1;
  while (Math.abs(x[hi]! - y[hi]!) <= tol) hi--;
  return [Math.floor(lo / 8), Math.floor(hi / 8)];
}

/** A number per subpath object (the model is immutable: an edited subpath is a new object). */
const ids = new WeakMap<object, number>();
let nextId = 0;
const idOf = (o: object) => {
  let id = ids.get(o);
  if (id === undefined) {
    id = nextId++;
    ids.set(o, id);
  }
  return id;
};

/** CSS pixels: segments that moved less than this since the static layer was drawn count as unchanged. */
const UNCHANGED = 1e-3;

type Draw = (ctx: CanvasRenderingContext2D, range: SceneRange) => void;

export class SceneCache {
  /** Frames drawn over the static layer (for tests and the benchmark). */
  cachedFrames = 0;
  #layer: Layer | null = null;
  #key = '';
  /** The spline of the last frame drawn, and the spline and skipped run the static layer was drawn with. */
  #last: HermiteSpline | null = null;
  #base: HermiteSpline | null = null;
  #skip: [number, number] | null = null;

  /**
   * Draws the scene of `session` into `layer`: over the static layer when the frame qualifies (module header),
   * in full otherwise. `draw` draws the whole scene, or the part a {@link SceneRange} says.
   */
  draw(
    layer: Layer,
    background: string,
    view: Viewport,
    session: Session,
    spline: HermiteSpline | null,
    draw: Draw,
  ): void {
    const ctx = layer.begin(background);
    const key = this.#keyOf(layer, view, session, background);
    const last = this.#last;
    this.#last = spline;
    if (!spline || key === null || key !== this.#key || !last || last.segmentCount !== spline.segmentCount) {
      this.#key = key ?? '';
      this.#skip = null;
      this.#base = null;
      draw(ctx, {});
      return;
    }
    // Outside the skipped run, the frame must match the static layer's spline within UNCHANGED (so a long drag never
    // drifts from it); a new static layer leaves out what changed since the last frame.
    const tol = UNCHANGED / view.scale;
    const skip = this.#skip;
    const sinceBase = this.#base && skip ? changedRun(this.#base, spline, tol) : null;
    const valid = skip && (!sinceBase || (sinceBase[0] >= skip[0] && sinceBase[1] <= skip[1]));
    const run = valid ? null : changedRun(last, spline, tol);
    if (!valid && run) {
      if (run[1] - run[0] > MAX_RUN) {
        this.#skip = null;
        this.#base = null;
        draw(ctx, {});
        return;
      }
      // A new run: draw the static layer without it (and a margin).
      const s: [number, number] = [
        Math.max(0, run[0] - RUN_MARGIN),
        Math.min(spline.segmentCount - 1, run[1] + RUN_MARGIN),
      ];
      const base = this.#baseLayer(layer);
      draw(base.begin(background), { skip: s });
      this.#skip = s;
      this.#base = spline;
    } else if (!valid) this.#skip = null;
    if (!this.#skip) {
      draw(ctx, {});
      return;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.#layer!.canvas, 0, 0);
    ctx.setTransform(layer.ratio, 0, 0, layer.ratio, 0, 0);
    this.cachedFrames++;
    draw(ctx, { only: this.#skip });
  }

  /** Forgets the static layer (the next frame draws in full). */
  reset(): void {
    this.#key = '';
    this.#last = null;
    this.#base = null;
    this.#skip = null;
  }

  #baseLayer(layer: Layer): Layer {
    const canvas = this.#layer?.canvas ?? document.createElement('canvas');
    this.#layer ??= new Layer(canvas, true);
    const base = this.#layer;
    base.width = layer.width;
    base.height = layer.height;
    base.ratio = layer.ratio;
    if (canvas.width !== layer.canvas.width) canvas.width = layer.canvas.width;
    if (canvas.height !== layer.canvas.height) canvas.height = layer.canvas.height;
    return base;
  }

  /** What must not change for the static layer to stay valid, or null when the scene does not qualify. */
  #keyOf(layer: Layer, view: Viewport, session: Session, background: string): string | null {
    const ov = session.overlays;
    if (session.mode !== 'spline') return null;
    const model = session.content.doc.spline;
    if (model.closed) return null;
    let visible = 0;
    for (const k of model.knots) {
      const x = view.originX + view.scale * k.x;
      const y = view.originY + view.scale * k.y;
      if (x > -30 && y > -30 && x < view.width + 30 && y < view.height + 30) visible++;
    }
    if (visible <= DENSE) return null;
    return JSON.stringify([
      layer.canvas.width,
      layer.canvas.height,
      layer.ratio,
      view.originX,
      view.originY,
      view.scale,
      ov,
      session.content.selection,
      background,
      model.knots.length,
      // The other paths are drawn into the static layer: any edit of them (a group move, a paste) redraws in full.
      session.content.doc.paths.map((p) => [
        p.visible,
        p.fillRule,
        p.subpaths.map((sp) => (sp === model ? -1 : idOf(sp))),
      ]),
    ]);
  }
}
