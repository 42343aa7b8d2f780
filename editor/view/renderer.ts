/**
 * Two stacked HiDPI layers: the scene (curve, overlays, knots — redrawn when the document, selection, view or
 * overlays change) and the top layer (hover, probe, pen preview and the animated dots — cheap, redrawn freely).
 * Frames are coalesced with requestAnimationFrame; the time spent drawing each scene is recorded for the benchmark.
 * @module
 */
import { built, builtSegment, type Curve } from '../model/build.ts';
import { newKnot } from '../model/commands.ts';
import type { Store } from '../model/store.ts';
import type { ViewModel } from '../model/types.ts';
import { drawApproxPreview } from './approx-preview.ts';
import { beziers } from './beziers.ts';
import { haloText, handle, KNOT_RADIUS, TIP_RADIUS } from './glyphs.ts';
import { handleTip } from './handles.ts';
import { Layer, observeSize } from './layer.ts';
import { drawDots } from './overlays.ts';
import { type Palette, readPalette } from './palette.ts';
import { SceneCache } from './scene-cache.ts';
import { drawBox } from './scene-paths.ts';
import { drawSegmentScene, segmentControls } from './scene-segment.ts';
import { drawSplineScene } from './scene-spline.ts';
import type { Transient } from './targets.ts';
import {
  emptyBounds,
  fitView,
  includePoint,
  type Viewport,
  viewportOf,
  type WorldBounds,
  worldXYToScreen,
} from './viewport.ts';

/** CSS pixels kept free around the content when framing it. */
export const FIT_MARGIN = 64;
/** The pen previews the real next segments up to this many knots (each move re-interpolates the spline). */
const PREVIEW_KNOTS = 400;
/** Scene draw times kept for {@link Renderer.stats}. */
const STATS_SIZE = 600;

export class Renderer {
  readonly scene: Layer;
  readonly top: Layer;
  readonly #store: Store;
  readonly #transient: () => Transient;
  #palette: Palette;
  #sceneDirty = true;
  #topDirty = true;
  #frame = 0;
  readonly #cache = new SceneCache();
  /** The fitted view of each mode while none is stored (reset on resize and load). */
  #fallback: { mode: string; view: ViewModel } | null = null;
  /** Milliseconds spent drawing each scene (most recent last). */
  readonly sceneTimes: number[] = [];
  /** Called after each drawn frame (the panels mirror state then). */
  onFrame: (() => void) | null = null;

  constructor(scene: HTMLCanvasElement, top: HTMLCanvasElement, store: Store, transient: () => Transient) {
    this.scene = new Layer(scene, true);
    this.top = new Layer(top, false);
    this.#store = store;
    this.#transient = transient;
    this.#palette = readPalette(scene);
    observeSize(top, (w, h, device) => {
      this.scene.resize(w, h, device);
      this.top.resize(w, h, device);
      this.#fallback = null;
      this.#sceneDirty = this.#topDirty = true;
      this.#draw(); // synchronously: resizing cleared the backing stores
    });
    matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => {
      this.#palette = readPalette(scene);
      this.#cache.reset();
      this.invalidate();
    });
  }

  get palette(): Palette {
    return this.#palette;
  }

  /** The current world → screen map (the stored view, or a fit of the content when none is stored yet). */
  get viewport(): Viewport {
    const w = this.top.width;
    const h = this.top.height;
    return viewportOf(this.view, w, h);
  }

  /** The view model in use (stored or fitted). */
  get view(): ViewModel {
    const stored = this.#store.view;
    if (stored) return stored;
    const mode = this.#store.mode;
    if (this.#fallback?.mode !== mode) this.#fallback = { mode, view: this.fit() };
    return this.#fallback.view;
  }

  /** Frames drawn over the static layer of a drag (`./scene-cache.ts`). */
  get cachedFrames(): number {
    return this.#cache.cachedFrames;
  }

  /** Forgets the fitted fallback (after a load). */
  refit(): void {
    this.#fallback = null;
  }

  /** The view that frames everything of the current mode. */
  fit(): ViewModel {
    return fitView(this.contentBounds(), this.top.width || 800, this.top.height || 600, FIT_MARGIN);
  }

  contentBounds(): WorldBounds {
    const session = this.#store.session;
    const b = emptyBounds();
    if (session.mode === 'segment') {
      const s = session.content.doc.segment;
      includeCurve(b, builtSegment(s));
      for (const p of Object.values(segmentControls(s, true))) includePoint(b, p[0], p[1]);
      return b;
    }
    for (const p of session.content.doc.paths) {
      if (!p.visible) continue;
      for (const model of p.subpaths) {
        for (const k of model.knots) includePoint(b, k.x, k.y);
        const spline = built(model).spline;
        if (spline) includeCurve(b, spline);
      }
    }
    const model = session.content.doc.spline;
    for (const k of model.knots) includePoint(b, k.x, k.y);
    const spline = built(model).spline;
    if (spline) includeCurve(b, spline);
    return b;
  }

  /** Marks layers for redrawing on the next frame. */
  invalidate(scene = true, top = true): void {
    if (scene) this.#sceneDirty = true;
    if (top) this.#topDirty = true;
    if (this.#frame === 0) this.#frame = requestAnimationFrame(() => this.#draw());
  }

  /** Draws pending layers now (tests and exports call this to be sure the canvas is current). */
  flush(): void {
    this.#draw();
  }

  #draw(): void {
    if (this.#frame !== 0) cancelAnimationFrame(this.#frame);
    this.#frame = 0;
    if (this.top.width <= 0 || this.top.height <= 0) return;
    if (this.#sceneDirty) {
      const t0 = performance.now();
      this.#drawLiveScene();
      this.sceneTimes.push(performance.now() - t0);
      if (this.sceneTimes.length > STATS_SIZE) this.sceneTimes.shift();
      this.#sceneDirty = false;
    }
    if (this.#topDirty || this.#store.overlays.dots) {
      this.#drawTop();
      this.#topDirty = false;
    }
    if (this.#store.overlays.dots) this.invalidate(false, true);
    this.onFrame?.();
  }

  #drawScene(layer: Layer, view: Viewport): void {
    const ctx = layer.begin(this.#palette.background);
    const session = this.#store.session;
    if (session.mode === 'segment') drawSegmentScene(ctx, layer.ratio, view, session, this.#palette);
    else drawSplineScene(ctx, layer.ratio, view, session, this.#palette);
  }

  /** The on-screen scene: a spline scene goes through the static-layer cache (`./scene-cache.ts`). */
  #drawLiveScene(): void {
    const session = this.#store.session;
    if (session.mode === 'segment') {
      this.#drawScene(this.scene, this.viewport);
      return;
    }
    const view = this.viewport;
    const pal = this.#palette;
    const ratio = this.scene.ratio;
    this.#cache.draw(
      this.scene,
      pal.background,
      view,
      session,
      built(session.content.doc.spline).spline,
      (ctx, range) => drawSplineScene(ctx, ratio, view, session, pal, range),
    );
  }

  /** Draws the scene into another canvas (PNG export), without hover or selection. */
  drawInto(canvas: HTMLCanvasElement, ratio: number): void {
    const layer = new Layer(canvas, true);
    layer.resize(this.top.width, this.top.height);
    layer.ratio = ratio;
    canvas.width = Math.round(this.top.width * ratio);
    canvas.height = Math.round(this.top.height * ratio);
    this.#drawScene(layer, this.viewport);
  }

  #drawTop(): void {
    const ctx = this.top.begin();
    const pal = this.#palette;
    const view = this.viewport;
    const session = this.#store.session;
    const t = this.#transient();
    const curve =
      session.mode === 'segment' ? builtSegment(session.content.doc.segment) : built(session.content.doc.spline).spline;
    if (t.approx) drawApproxPreview(ctx, view, t.approx, pal);
    if (t.pen) {
      const to = worldXYToScreen(view, t.pen.to[0], t.pen.to[1]);
      if (t.pen.from) this.#penPreview(ctx, view, t.pen.from, t.pen.to);
      ctx.beginPath();
      ctx.arc(to.x, to.y, KNOT_RADIUS, 0, 2 * Math.PI);
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = pal.selection;
      ctx.stroke();
    }
    if (t.pull) {
      const a = worldXYToScreen(view, t.pull.at[0], t.pull.at[1]);
      const b = worldXYToScreen(view, t.pull.tip[0], t.pull.tip[1]);
      handle(ctx, a.x, a.y, b.x, b.y, pal.outHandle, true, pal);
    }
    if (t.hover && t.hover.kind !== 'curve') {
      const at = this.#targetPoint(t.hover);
      if (at) {
        const s = worldXYToScreen(view, at[0], at[1]);
        ctx.beginPath();
        ctx.arc(
          s.x,
          s.y,
          t.hover.kind === 'knot' || t.hover.kind.startsWith('p') ? KNOT_RADIUS + 5 : TIP_RADIUS + 5,
          0,
          2 * Math.PI,
        );
        ctx.lineWidth = 3;
        ctx.strokeStyle = pal.hover;
        ctx.stroke();
      }
    }
    if (t.box) drawBox(ctx, view, t.box, pal);
    if (t.probe) {
      const s = worldXYToScreen(view, t.probe.x, t.probe.y);
      ctx.beginPath();
      ctx.arc(s.x, s.y, 6, 0, 2 * Math.PI);
      ctx.lineWidth = 2.5;
      ctx.strokeStyle = pal.selection;
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(s.x, s.y, 2, 0, 2 * Math.PI);
      ctx.fillStyle = pal.selection;
      ctx.fill();
      haloText(ctx, t.probe.caption, s.x + 12, s.y - 14, pal.selection, pal, `600 11px ${pal.font}`, 'left');
    }
    if (session.overlays.dots && curve) drawDots(ctx, view, curve, performance.now(), pal);
  }

  /**
   * The pen's preview: the spline as it would be with a knot at the pointer, its last two segments dashed (the last
   * knot's auto tangent changes too). Long splines, where that costs a re-interpolation per move, get a straight line.
   */
  #penPreview(ctx: CanvasRenderingContext2D, view: Viewport, from: [number, number], to: [number, number]): void {
    const pal = this.#palette;
    const model = this.#store.content.doc.spline;
    ctx.beginPath();
    const b =
      model.knots.length <= PREVIEW_KNOTS ? built({ ...model, knots: [...model.knots, newKnot(to[0], to[1])] }) : null;
    const spline = b?.spline;
    if (spline && !b.closed) {
      const bz = beziers(spline);
      for (let i = Math.max(0, spline.segmentCount - 2); i < spline.segmentCount; i++) {
        const p = [0, 1, 2, 3].map((j) => worldXYToScreen(view, bz[8 * i + 2 * j]!, bz[8 * i + 2 * j + 1]!));
        ctx.moveTo(p[0]!.x, p[0]!.y);
        ctx.bezierCurveTo(p[1]!.x, p[1]!.y, p[2]!.x, p[2]!.y, p[3]!.x, p[3]!.y);
      }
    } else {
      const a = worldXYToScreen(view, from[0], from[1]);
      const z = worldXYToScreen(view, to[0], to[1]);
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(z.x, z.y);
    }
    ctx.setLineDash([5, 5]);
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = pal.selection;
    ctx.stroke();
    ctx.setLineDash([]);
  }

  /** The world position of a target (for hover rings). */
  #targetPoint(target: NonNullable<Transient['hover']>): [number, number] | null {
    const session = this.#store.session;
    if (target.kind === 'curve') return [target.x, target.y];
    if ('index' in target) {
      const model = session.content.doc.spline;
      const k = model.knots[target.index];
      if (!k) return null;
      if (target.kind === 'knot') return [k.x, k.y];
      const spline = built(model).spline;
      return spline ? handleTip(spline, target.index, target.kind) : null;
    }
    if (target.kind === 'keys' || target.kind === 'knots') return null;
    return segmentControls(session.content.doc.segment)[target.kind] ?? null;
  }
}

/** Grows `b` by the curve's exact bounding box. */
function includeCurve(b: WorldBounds, curve: Curve): void {
  const { min, max } = curve.bounds();
  includePoint(b, min[0]!, min[1]!);
  includePoint(b, max[0]!, max[1]!);
}
