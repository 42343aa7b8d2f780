/**
 * The document's other paths on Spline mode's scene: under the active subpath (which `scene-spline.ts` draws with
 * its handles, labels and overlays), each visible path's closed subpaths filled together by its fill rule, every
 * other subpath stroked, and their knots as small rings; then the selection of many knots with its frame.
 * Everything is batched into a few paths: thousands of knots cost one fill and one stroke.
 * @module
 */
import { built } from '../model/build.ts';
import { knotAt, selectedRefs } from '../model/paths.ts';
import type { Session, SplineModel } from '../model/types.ts';
import type { Palette } from './palette.ts';
import { frameHandles, HANDLE_HALF, selectionFrame } from './selection-frame.ts';
import { type Viewport, worldXYToScreen } from './viewport.ts';

/** The ring radius of a knot of an inactive subpath, CSS pixels. */
export const OTHER_KNOT_RADIUS = 3.5;
/** Above this many knots of inactive subpaths on screen, they are drawn as small squares. */
const DENSE_OTHER_KNOTS = 300;

/** Each subpath's outline in world units, made once per (immutable) model: a drag rebuilds only its own. */
const outlines = new WeakMap<SplineModel, Path2D | null>();

function outline(model: SplineModel): Path2D | null {
  let p = outlines.get(model);
  if (p === undefined) {
    const spline = built(model).spline;
    p = spline ? new Path2D() : null;
    if (spline && p) spline.drawTo(p);
    outlines.set(model, p);
  }
  return p;
}

const onScreen = (view: Viewport, x: number, y: number) =>
  x > -20 && y > -20 && x < view.width + 20 && y < view.height + 20;

/** Screen boxes of the knots of the inactive subpaths of visible paths (the labels keep clear of them). */
export function otherKnotsOnScreen(session: Session, view: Viewport): [number, number][] {
  const { doc } = session.content;
  const out: [number, number][] = [];
  doc.paths.forEach((p, pi) => {
    if (!p.visible) return;
    p.subpaths.forEach((s, si) => {
      if (pi === doc.active.path && si === doc.active.sub) return;
      for (const k of s.knots) {
        const q = worldXYToScreen(view, k.x, k.y);
        if (onScreen(view, q.x, q.y)) out.push([q.x, q.y]);
      }
    });
  });
  return out;
}

/** Fills and strokes of every visible path but the active subpath's stroke, and the other subpaths' knots. */
export function drawOtherPaths(
  ctx: CanvasRenderingContext2D,
  ratio: number,
  view: Viewport,
  session: Session,
  pal: Palette,
  knots: readonly [number, number][],
): void {
  const { doc } = session.content;
  ctx.save();
  ctx.setTransform(ratio * view.scale, 0, 0, ratio * view.scale, ratio * view.originX, ratio * view.originY);
  const strokes = new Path2D();
  doc.paths.forEach((p, pi) => {
    if (!p.visible) return;
    const fill = new Path2D();
    let filled = false;
    p.subpaths.forEach((s, si) => {
      const o = outline(s);
      if (!o) return;
      if (built(s).closed) {
        fill.addPath(o);
        filled = true;
      }
      if (pi !== doc.active.path || si !== doc.active.sub) strokes.addPath(o);
    });
    if (filled) {
      ctx.fillStyle = pal.curveGhost;
      ctx.globalAlpha = 0.35;
      ctx.fill(fill, p.fillRule);
      ctx.globalAlpha = 1;
    }
  });
  // A Path2D is stroked under the transform of the moment: the world's, with the width in world units.
  ctx.lineWidth = 2 / view.scale;
  ctx.strokeStyle = pal.curve;
  ctx.stroke(strokes);
  ctx.restore();
  if (knots.length === 0) return;
  // Many knots are small squares: thousands of arcs cost milliseconds a frame, rects almost nothing.
  const rings = new Path2D();
  const dense = knots.length > DENSE_OTHER_KNOTS;
  for (const [x, y] of knots) {
    if (dense) rings.rect(x - 2, y - 2, 4, 4);
    else {
      rings.moveTo(x + OTHER_KNOT_RADIUS, y);
      rings.arc(x, y, OTHER_KNOT_RADIUS, 0, 2 * Math.PI);
    }
  }
  ctx.fillStyle = pal.knotFill;
  ctx.fill(rings);
  ctx.lineWidth = 1.25;
  ctx.strokeStyle = pal.curveGhost;
  ctx.stroke(rings);
}

/** The knots of a selection of many, filled, and its frame with the scale handles. */
export function drawSelectionFrame(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  session: Session,
  pal: Palette,
): void {
  const f = selectionFrame(session, view);
  if (!f) return;
  const { doc, selection } = session.content;
  const dots = new Path2D();
  for (const r of selectedRefs(doc, selection)) {
    const k = knotAt(doc, r)!;
    const q = worldXYToScreen(view, k.x, k.y);
    dots.moveTo(q.x + 4.5, q.y);
    dots.arc(q.x, q.y, 4.5, 0, 2 * Math.PI);
  }
  ctx.fillStyle = pal.selection;
  ctx.fill(dots);
  ctx.save();
  ctx.lineWidth = 1;
  ctx.strokeStyle = pal.selection;
  ctx.setLineDash([4, 3]);
  ctx.strokeRect(f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
  ctx.setLineDash([]);
  const hs = new Path2D();
  for (const h of frameHandles(f)) hs.rect(h.x - HANDLE_HALF, h.y - HANDLE_HALF, 2 * HANDLE_HALF, 2 * HANDLE_HALF);
  ctx.fillStyle = pal.knotFill;
  ctx.fill(hs);
  ctx.lineWidth = 1.5;
  ctx.stroke(hs);
  ctx.restore();
}

/** The rubber band of a box selection (world corners), on the top layer. */
export function drawBox(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  box: { a: [number, number]; b: [number, number] },
  pal: Palette,
): void {
  const a = worldXYToScreen(view, box.a[0], box.a[1]);
  const b = worldXYToScreen(view, box.b[0], box.b[1]);
  ctx.save();
  ctx.fillStyle = pal.hover;
  ctx.globalAlpha = 0.25;
  ctx.fillRect(Math.min(a.x, b.x), Math.min(a.y, b.y), Math.abs(b.x - a.x), Math.abs(b.y - a.y));
  ctx.globalAlpha = 1;
  ctx.lineWidth = 1;
  ctx.strokeStyle = pal.selection;
  ctx.strokeRect(Math.min(a.x, b.x) + 0.5, Math.min(a.y, b.y) + 0.5, Math.abs(b.x - a.x), Math.abs(b.y - a.y));
  ctx.restore();
}
