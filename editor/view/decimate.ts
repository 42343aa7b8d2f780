/**
 * Drawing dense geometry at the cost of what is visible: a spline's visible segments as one path in CSS pixels, in
 * which a segment whose Bézier control points lie within {@link FLAT} of its chord becomes a line, and a vertex
 * within {@link FLAT} of the last one drawn is dropped. A 2,000-knot spline framed whole has segments of about a
 * pixel; Skia then strokes a few hundred lines instead of thousands of cubics (the stroke dominated the frame).
 *
 * Accuracy: a cubic Bézier lies in the convex hull of its control points, so a segment drawn as its chord is within
 * `FLAT` of the exact curve; a dropped vertex is within `FLAT` of the drawn vertex it merges into, and each merged
 * piece is within `FLAT` of its own chord, so the drawn path stays within 2·`FLAT` = 0.5 CSS pixel of the curve.
 * @module
 */
import type { HermiteSpline } from 'hermite';
import { beziers } from './beziers.ts';
import type { Viewport } from './viewport.ts';

/** CSS pixels: how far a control point may be from its chord, and a vertex from the last one drawn. */
export const FLAT = 0.25;

/** The squared distance from (px, py) to the segment (ax, ay)–(bx, by). */
function dist2(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const l = dx * dx + dy * dy;
  const t = l > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l)) : 0;
  const ex = ax + t * dx - px;
  const ey = ay + t * dy - py;
  return ex * ex + ey * ey;
}

/** Appends the visible `segments` (increasing) of `spline` to the current path of `ctx`, in CSS pixels (module header). */
export function splinePath(
  ctx: CanvasRenderingContext2D | Path2D,
  view: Viewport,
  spline: HermiteSpline,
  segments: readonly number[],
): void {
  const b = beziers(spline);
  const { originX: ox, originY: oy, scale: k } = view;
  const f2 = FLAT * FLAT;
  let prev = -2;
  let lx = 0;
  let ly = 0;
  for (const i of segments) {
    const o = 8 * i;
    const x0 = ox + k * b[o]!;
    const y0 = oy + k * b[o + 1]!;
    const x1 = ox + k * b[o + 2]!;
    const y1 = oy + k * b[o + 3]!;
    const x2 = ox + k * b[o + 4]!;
    const y2 = oy + k * b[o + 5]!;
    const x3 = ox + k * b[o + 6]!;
    const y3 = oy + k * b[o + 7]!;
    if (i !== prev + 1) {
      ctx.moveTo(x0, y0);
      lx = x0;
      ly = y0;
    }
    prev = i;
    if (dist2(x1, y1, x0, y0, x3, y3) > f2 || dist2(x2, y2, x0, y0, x3, y3) > f2) {
      ctx.bezierCurveTo(x1, y1, x2, y2, x3, y3);
      lx = x3;
      ly = y3;
    } else if ((x3 - lx) ** 2 + (y3 - ly) ** 2 > f2 || i === segments.at(-1)) {
      ctx.lineTo(x3, y3);
      lx = x3;
      ly = y3;
    }
  }
}
