/**
 * Small drawing primitives shared by the scenes: knot glyphs by continuity mode, arrows, handle tips, label pills.
 * All take screen coordinates (CSS pixels).
 * @module
 */
import type { KnotMode } from '../model/types.ts';
import type { Palette } from './palette.ts';

export const KNOT_RADIUS = 5.5;
export const TIP_RADIUS = 4;

/** Adds a knot glyph to the current path: circle (auto, C1), diamond (G1), square (G0). */
export function knotPath(ctx: CanvasRenderingContext2D, x: number, y: number, mode: KnotMode, r = KNOT_RADIUS): void {
  if (mode === 'G1') {
    const d = r * 1.3;
    ctx.moveTo(x, y - d);
    ctx.lineTo(x + d, y);
    ctx.lineTo(x, y + d);
    ctx.lineTo(x - d, y);
    ctx.closePath();
  } else if (mode === 'G0') {
    const d = r * 0.92;
    ctx.rect(x - d, y - d, 2 * d, 2 * d);
  } else {
    ctx.moveTo(x + r, y);
    ctx.arc(x, y, r, 0, 2 * Math.PI);
  }
}

/** An arrow from (x0, y0) whose head's point is exactly (x1, y1). */
export function arrow(
  ctx: CanvasRenderingContext2D,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  color: string,
  width = 2,
  dashed = false,
): void {
  const dx = x1 - x0;
  const dy = y1 - y0;
  const len = Math.hypot(dx, dy);
  if (len < 1) return;
  const ux = dx / len;
  const uy = dy / len;
  const head = Math.min(11, len * 0.5);
  const bx = x1 - ux * head;
  const by = y1 - uy * head;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(bx, by);
  ctx.lineWidth = width;
  ctx.strokeStyle = color;
  if (dashed) ctx.setLineDash([5, 5]);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(bx - uy * head * 0.45, by + ux * head * 0.45);
  ctx.lineTo(bx + uy * head * 0.45, by - ux * head * 0.45);
  ctx.closePath();
  ctx.fillStyle = color;
  ctx.fill();
}

/** A handle: a line from the knot and a round tip. */
export function handle(
  ctx: CanvasRenderingContext2D,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  color: string,
  selected: boolean,
  pal: Palette,
): void {
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = color;
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(x1, y1, selected ? TIP_RADIUS + 1.5 : TIP_RADIUS, 0, 2 * Math.PI);
  ctx.fillStyle = selected ? color : pal.knotFill;
  ctx.fill();
  ctx.lineWidth = selected ? 2.5 : 1.75;
  ctx.strokeStyle = selected ? pal.selection : color;
  ctx.stroke();
}

/** A text label on a rounded pill, centred at (x, y). Returns its width. */
export function pill(
  ctx: CanvasRenderingContext2D,
  text: string,
  x: number,
  y: number,
  color: string,
  background: string,
  font: string,
): number {
  ctx.font = font;
  const w = ctx.measureText(text).width + 10;
  const h = 17;
  ctx.beginPath();
  ctx.roundRect(x - w / 2, y - h / 2, w, h, 8.5);
  ctx.fillStyle = background;
  ctx.fill();
  ctx.lineWidth = 1;
  ctx.strokeStyle = color;
  ctx.stroke();
  ctx.fillStyle = color;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, x, y + 0.5);
  return w;
}

/**
 * Text with a halo in the background colour (an outline `halo` CSS pixels wide under the fill), so it stays legible
 * over lines: every outlined label of the canvas (segment labels, the probe's caption, the length, the dots).
 */
export function haloText(
  ctx: CanvasRenderingContext2D,
  text: string,
  x: number,
  y: number,
  color: string,
  pal: Palette,
  font: string,
  align: CanvasTextAlign = 'center',
  halo = 4,
): void {
  ctx.font = font;
  ctx.textAlign = align;
  ctx.textBaseline = 'middle';
  ctx.lineWidth = halo;
  ctx.strokeStyle = pal.background;
  ctx.strokeText(text, x, y);
  ctx.fillStyle = color;
  ctx.fillText(text, x, y);
}
