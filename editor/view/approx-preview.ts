/**
 * The approximation tools' preview on the top layer: the pencil's raw stroke as it is drawn, and the splines a
 * pending simplify, offset or outline would make (dashed, and filled nonzero for an outline).
 * @module
 */
import type { HermiteSpline } from 'hermite';
import type { Palette } from './palette.ts';
import { type Viewport, worldXYToScreen } from './viewport.ts';

export interface ApproxPreview {
  /** The pencil's raw stroke: x0, y0, x1, y1, … world coordinates. */
  readonly stroke?: readonly number[];
  /** The splines of the pending result. */
  readonly splines?: readonly HermiteSpline[];
  /** Fill the splines (nonzero), as an outline is. */
  readonly fill?: boolean;
}

export function drawApproxPreview(ctx: CanvasRenderingContext2D, view: Viewport, p: ApproxPreview, pal: Palette): void {
  ctx.save();
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = pal.selection;
  const s = p.stroke;
  if (s && s.length >= 4) {
    ctx.beginPath();
    for (let i = 0; i < s.length; i += 2) {
      const q = worldXYToScreen(view, s[i]!, s[i + 1]!);
      if (i === 0) ctx.moveTo(q.x, q.y);
      else ctx.lineTo(q.x, q.y);
    }
    ctx.stroke();
  }
  if (p.splines?.length) {
    ctx.beginPath();
    for (const spline of p.splines) {
      for (let i = 0; i < spline.segmentCount; i++) {
        const b = spline.segmentBezier(i);
        const a = worldXYToScreen(view, b[0]!, b[1]!);
        const c1 = worldXYToScreen(view, b[2]!, b[3]!);
        const c2 = worldXYToScreen(view, b[4]!, b[5]!);
        const e = worldXYToScreen(view, b[6]!, b[7]!);
        if (i === 0) ctx.moveTo(a.x, a.y);
        ctx.bezierCurveTo(c1.x, c1.y, c2.x, c2.y, e.x, e.y);
      }
      if (spline.closed) ctx.closePath();
    }
    if (p.fill) {
      ctx.globalAlpha = 0.25;
      ctx.fillStyle = pal.selection;
      ctx.fill('nonzero');
      ctx.globalAlpha = 1;
    }
    ctx.setLineDash([6, 4]);
    ctx.stroke();
  }
  ctx.restore();
}
