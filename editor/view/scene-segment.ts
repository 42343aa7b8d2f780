/**
 * Segment mode's static layer, the TechNote demo: the weighted curve, P0 and P1, the tangents R0 and R1 as arrows at
 * their display scale (ghost arrows for w·R when the weight is not 1), and the equivalent Bézier control polygon.
 * @module
 */
import { builtSegment } from '../model/build.ts';
import { arrowTip } from '../model/handle-tips.ts';
import type { SegmentModel, Session } from '../model/types.ts';
import { arrow, haloText, KNOT_RADIUS, knotPath } from './glyphs.ts';
import { drawGrid } from './grid.ts';
import { drawSegmentComb, drawTicks, strokeCurve } from './overlays.ts';
import type { Palette } from './palette.ts';
import { type Viewport, worldXYToScreen } from './viewport.ts';

export type SegmentControl = 'p0' | 'p1' | 'r0' | 'r1' | 'b1' | 'b2';

/** World positions of the draggable controls; B1 and B2 only when the Bézier points are shown (or `all`). */
export function segmentControls(s: SegmentModel, all = false): Partial<Record<SegmentControl, [number, number]>> {
  const out: Partial<Record<SegmentControl, [number, number]>> = {
    p0: [s.p0[0], s.p0[1]],
    p1: [s.p1[0], s.p1[1]],
    r0: [...arrowTip(s.p0, s.r0, s.handleScale)],
    r1: [...arrowTip(s.p1, s.r1, s.handleScale)],
  };
  if (s.basis === 'bezier' || all) {
    const b = builtSegment(s).toBezier();
    out.b1 = [b[2]!, b[3]!];
    out.b2 = [b[4]!, b[5]!];
  }
  return out;
}

export function drawSegmentScene(
  ctx: CanvasRenderingContext2D,
  ratio: number,
  view: Viewport,
  session: Session,
  pal: Palette,
): void {
  const s = session.content.doc.segment;
  const { selection } = session.content;
  const ov = session.overlays;
  const segment = builtSegment(s);
  if (ov.grid) drawGrid(ctx, ratio, view, pal);
  const sc = (x: number, y: number) => worldXYToScreen(view, x, y);
  const showBezier = s.basis === 'bezier';
  const b = segment.toBezier();
  const B = [0, 1, 2, 3].map((j) => sc(b[2 * j]!, b[2 * j + 1]!));
  if (showBezier || ov.polygon) {
    ctx.beginPath();
    ctx.moveTo(B[0]!.x, B[0]!.y);
    for (let j = 1; j < 4; j++) ctx.lineTo(B[j]!.x, B[j]!.y);
    ctx.setLineDash([4, 5]);
    ctx.lineWidth = 1.25;
    ctx.strokeStyle = pal.bezier;
    ctx.stroke();
    ctx.setLineDash([]);
  }
  strokeCurve(ctx, ratio, view, segment, pal.curve, 3);
  if (ov.comb) drawSegmentComb(ctx, view, segment, pal);
  if (ov.ticks) drawTicks(ctx, view, segment, pal);

  const w = s.weight;
  const p0 = sc(s.p0[0], s.p0[1]);
  const p1 = sc(s.p1[0], s.p1[1]);
  const r0 = sc(...arrowTip(s.p0, s.r0, s.handleScale));
  const r1 = sc(...arrowTip(s.p1, s.r1, s.handleScale));
  if (w !== 1) {
    arrow(ctx, p0.x, p0.y, p0.x + w * (r0.x - p0.x), p0.y + w * (r0.y - p0.y), pal.curveGhost, 1.5, true);
    arrow(ctx, p1.x, p1.y, p1.x + w * (r1.x - p1.x), p1.y + w * (r1.y - p1.y), pal.curveGhost, 1.5, true);
  }
  const isSel = (kind: string) => selection !== null && selection.kind === kind;
  arrow(ctx, p0.x, p0.y, r0.x, r0.y, pal.outHandle, isSel('r0') ? 3.5 : 2.25);
  arrow(ctx, p1.x, p1.y, r1.x, r1.y, pal.inHandle, isSel('r1') ? 3.5 : 2.25);
  for (const [tip, sel] of [
    [r0, isSel('r0')],
    [r1, isSel('r1')],
  ] as const) {
    if (!sel) continue;
    ctx.beginPath();
    ctx.arc(tip.x, tip.y, 9, 0, 2 * Math.PI);
    ctx.lineWidth = 2;
    ctx.strokeStyle = pal.selection;
    ctx.stroke();
  }
  const m = segment.point(0.5);
  const mid = sc(m[0]!, m[1]!);
  if (showBezier) {
    for (const [j, key] of [
      [1, 'b1'],
      [2, 'b2'],
    ] as const) {
      const p = B[j]!;
      ctx.beginPath();
      ctx.rect(p.x - 4.5, p.y - 4.5, 9, 9);
      ctx.fillStyle = isSel(key) ? pal.bezier : pal.knotFill;
      ctx.fill();
      ctx.lineWidth = isSel(key) ? 2.5 : 1.75;
      ctx.strokeStyle = isSel(key) ? pal.selection : pal.bezier;
      ctx.stroke();
      // Beside the point, across its handle line, on the side away from the middle of the curve.
      const q = j === 1 ? B[0]! : B[3]!;
      const len = Math.hypot(p.x - q.x, p.y - q.y) || 1;
      const px = -(p.y - q.y) / len;
      const py = (p.x - q.x) / len;
      const side = (px * (p.x - mid.x) + py * (p.y - mid.y) >= 0 ? 1 : -1) * 18;
      haloText(ctx, `B${j}`, p.x + px * side, p.y + py * side, pal.bezier, pal, `600 12px ${pal.font}`);
    }
  }
  for (const [p, name] of [
    [p0, 'p0'],
    [p1, 'p1'],
  ] as const) {
    ctx.beginPath();
    knotPath(ctx, p.x, p.y, 'auto', KNOT_RADIUS + 1);
    ctx.fillStyle = isSel(name) ? pal.selection : pal.knotFill;
    ctx.fill();
    ctx.lineWidth = 2.25;
    ctx.strokeStyle = isSel(name) ? pal.selection : pal.knotStroke;
    ctx.stroke();
  }
  const font = `600 13px ${pal.font}`;
  const label = (p: { x: number; y: number }, q: { x: number; y: number }, text: string, color: string) => {
    // Beyond the point, away from q.
    const dx = p.x - q.x;
    const dy = p.y - q.y;
    const len = Math.hypot(dx, dy) || 1;
    haloText(ctx, text, p.x + (dx / len) * 20, p.y + (dy / len) * 20, color, pal, font);
  };
  label(p0, r0, 'P0', pal.label);
  label(p1, r1, 'P1', pal.label);
  label(r0, p0, 'R0', pal.outHandle);
  label(r1, p1, 'R1', pal.inHandle);
}
