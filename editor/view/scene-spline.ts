/**
 * Spline mode's static layer: grid, curve, overlays, handles, knots and their labels. Redrawn when the document, the
 * selection, the view or an overlay changes — not for hover or animation, which live on the top layer.
 * @module
 */
import type { Continuity, HermiteSpline } from 'hermite';
import { built } from '../model/build.ts';
import type { Session } from '../model/types.ts';
import { handle, KNOT_RADIUS, knotPath, pill, TIP_RADIUS } from './glyphs.ts';
import { drawGrid } from './grid.ts';
import { handleTip, isVisible, visibleHandles } from './handles.ts';
import { drawIntersections } from './intersections-overlay.ts';
import { drawComb, drawPolygon, drawTicks, strokeSpline, visibleSegments } from './overlays.ts';
import type { Palette } from './palette.ts';
import type { SceneRange } from './scene-cache.ts';
import { drawOtherPaths, drawSelectionFrame, otherKnotsOnScreen } from './scene-paths.ts';
import { type Viewport, worldXYToScreen } from './viewport.ts';

/** Knot names are drawn for at most this many visible knots; continuity chips for at most {@link MAX_CHIPS}. */
const MAX_NAMES = 60;
const MAX_CHIPS = 400;
/** Above this many visible knots, knots are drawn as small squares and handles without tips. */
const DENSE_KNOTS = 600;
/**
 * Dense knots hide handles shorter than this in x and y, CSS pixels: such a line (1.5 px wide) lies inside its knot's
 * opaque 6.25 px square, drawn over it.
 */
const HIDDEN_HANDLE = 2.3;

export function classColor(c: Continuity, pal: Palette): string {
  return c === 'C2' ? pal.c2 : c === 'C1' ? pal.c1 : c === 'G1' ? pal.g1 : pal.g0;
}

function knotVisible(view: Viewport, x: number, y: number): boolean {
  return x > -30 && y > -30 && x < view.width + 30 && y < view.height + 30;
}

export function drawSplineScene(
  ctx: CanvasRenderingContext2D,
  ratio: number,
  view: Viewport,
  session: Session,
  pal: Palette,
  range: SceneRange = {},
): void {
  const ov = session.overlays;
  // A drag's frame (`range.only`) draws only the dragged run over the cached static layer (`range.skip`, which
  // leaves the run out): the grid and the other paths belong to the static layer, the selection frame to the frame.
  if (ov.grid && !range.only) drawGrid(ctx, ratio, view, pal);
  const others = otherKnotsOnScreen(session, view);
  if (!range.only) drawOtherPaths(ctx, ratio, view, session, pal, others);
  drawActive(ctx, view, session, pal, others, range);
  // The marks depend on every path: drawn whole, on top, in every frame (a drag's too), never in its static layer.
  if (ov.intersections && !range.skip) drawIntersections(ctx, view, session.content.doc, pal);
  if (!range.skip) drawSelectionFrame(ctx, view, session, pal);
}

/** The active subpath, with its handles, overlays and labels (nothing when its path is hidden). */
function drawActive(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  session: Session,
  pal: Palette,
  others: readonly [number, number][],
  range: SceneRange,
): void {
  const { doc, selection } = session.content;
  if (doc.paths[doc.active.path]?.visible === false) return;
  const model = doc.spline;
  const b = built(model);
  const spline = b.spline;
  const ov = session.overlays;
  // A static layer leaves out a run of segments and their knots; the frame draws only that run over it.
  const run = range.only ?? range.skip;
  const inRun = (i: number, last: number) => !!run && i >= run[0] && i <= run[1] + last;
  const keep = (i: number, last: number) => (range.only ? inRun(i, last) : !inRun(i, last));
  const segments = spline ? visibleSegments(spline, view).filter((i) => keep(i, 0)) : [];
  const late = model.knots.length > DENSE_KNOTS;
  if (spline) {
    if (ov.polygon) drawPolygon(ctx, view, spline, segments, pal);
    strokeSpline(ctx, view, spline, segments, pal.curve, 2.5);
    if (!late && ov.comb) drawComb(ctx, view, spline, segments, pal);
    if (!late && ov.ticks) drawTicks(ctx, view, spline, pal, segments);
    drawHandles(ctx, view, spline, session, pal, model.knots.length > DENSE_KNOTS, (i) => keep(i, 1));
  }
  // Knots, batched by glyph.
  const sel = selection && 'index' in selection ? selection : null;
  const n = model.knots.length;
  const screen: [number, number][] = [];
  let visibleCount = 0;
  for (let i = 0; i < n; i++) {
    const k = model.knots[i]!;
    const s = worldXYToScreen(view, k.x, k.y);
    screen.push([s.x, s.y]);
    if (knotVisible(view, s.x, s.y)) visibleCount++;
  }
  // Dense knots are small squares: thousands of arcs cost milliseconds a frame, rects almost nothing.
  const dense = visibleCount > DENSE_KNOTS;
  const r = dense ? 3 : KNOT_RADIUS;
  if (dense) drawDenseKnots(ctx, view, screen, pal, (i) => keep(i, 1));
  else {
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      const [x, y] = screen[i]!;
      if (knotVisible(view, x, y)) knotPath(ctx, x, y, model.knots[i]!.mode, r);
    }
    ctx.fillStyle = pal.knotFill;
    ctx.fill();
    ctx.lineWidth = 2;
    ctx.strokeStyle = pal.knotStroke;
    ctx.stroke();
  }
  // C1 knots are filled.
  if (!dense) {
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      const [x, y] = screen[i]!;
      if (model.knots[i]!.mode === 'C1' && knotVisible(view, x, y)) knotPath(ctx, x, y, 'C1', r - 2);
    }
    ctx.fillStyle = pal.knotStroke;
    ctx.fill();
  }
  if (sel && sel.index < n && keep(sel.index, 1)) {
    const [x, y] = screen[sel.index]!;
    ctx.beginPath();
    knotPath(ctx, x, y, model.knots[sel.index]!.mode, KNOT_RADIUS + 1);
    ctx.fillStyle = sel.kind === 'knot' ? pal.selection : pal.knotFill;
    ctx.fill();
    ctx.lineWidth = 2.5;
    ctx.strokeStyle = pal.selection;
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(x, y, KNOT_RADIUS + 6, 0, 2 * Math.PI);
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = pal.hover;
    ctx.stroke();
  }
  if (spline && !run)
    drawLabels(ctx, view, spline, session, [...screen, ...near(screen, others)], visibleCount, pal, n);
  // Long splines draw the comb and ticks last, over the knots: they depend on the whole curve, so a frame over the
  // static layer of a drag (`./scene-cache.ts`) draws them whole, on top, as a full frame does.
  if (spline && late && !range.skip) {
    const all = visibleSegments(spline, view);
    if (ov.comb) drawComb(ctx, view, spline, all, pal);
    if (ov.ticks) drawTicks(ctx, view, spline, pal, all);
  } else if (n === 1) {
    const [x, y] = screen[0]!;
    pill(ctx, 'P0', x, y - 20, pal.labelMuted, pal.labelBackground, `600 11px ${pal.font}`);
  }
}

/** The points of `others` that a label of a knot at `screen` could reach (within 80 CSS pixels of their box). */
function near(screen: readonly [number, number][], others: readonly [number, number][]): [number, number][] {
  if (others.length === 0 || screen.length === 0) return [];
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = Number.NEGATIVE_INFINITY;
  for (const [x, y] of screen) {
    x0 = Math.min(x0, x);
    y0 = Math.min(y0, y);
    x1 = Math.max(x1, x);
    y1 = Math.max(y1, y);
  }
  const m = 80;
  return others.filter(([x, y]) => x > x0 - m && x < x1 + m && y > y0 - m && y < y1 + m);
}

/**
 * Dense knots: squares outlined by a second fill (one fill of rects each, far cheaper for Skia than stroking
 * thousands of rects), at most one per device-pixel cell (a knot on a cell already drawn would cover the same pixels).
 */
function drawDenseKnots(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  screen: [number, number][],
  pal: Palette,
  keep: (i: number) => boolean,
): void {
  const seen = new Set<number>();
  const outer = new Path2D();
  const inner = new Path2D();
  for (let i = 0; i < screen.length; i++) {
    const [x, y] = screen[i]!;
    if (!knotVisible(view, x, y) || !keep(i)) continue;
    const cell = Math.round(x) * 8192 + Math.round(y);
    if (seen.has(cell)) continue;
    seen.add(cell);
    outer.rect(x - 3.125, y - 3.125, 6.25, 6.25);
    inner.rect(x - 1.875, y - 1.875, 3.75, 3.75);
  }
  ctx.fillStyle = pal.knotStroke;
  ctx.fill(outer);
  ctx.fillStyle = pal.knotFill;
  ctx.fill(inner);
}

function drawHandles(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  spline: HermiteSpline,
  session: Session,
  pal: Palette,
  dense: boolean,
  keep: (i: number) => boolean = () => true,
): void {
  const { selection } = session.content;
  const visible = visibleHandles(spline, selection, session.overlays.polygon);
  const n = spline.pointCount;
  const p = new Float64Array(2);
  // Batched: one path of lines and one of tips per side; the selected handle is drawn on top.
  const lines = { in: new Path2D(), out: new Path2D() };
  const tips = { in: new Path2D(), out: new Path2D() };
  let selected: [number, number, number, number, 'in' | 'out'] | null = null;
  for (let i = 0; i < n; i++) {
    spline.knotPoint(i, p);
    const at = worldXYToScreen(view, p[0]!, p[1]!);
    for (const side of ['in', 'out'] as const) {
      if (!isVisible(visible, i, side) || !keep(i)) continue;
      const tip = handleTip(spline, i, side);
      if (!tip) continue;
      const t = worldXYToScreen(view, tip[0], tip[1]);
      if (!knotVisible(view, t.x, t.y) && !knotVisible(view, at.x, at.y)) continue;
      if (dense && Math.abs(t.x - at.x) < HIDDEN_HANDLE && Math.abs(t.y - at.y) < HIDDEN_HANDLE) continue;
      if (selection !== null && 'index' in selection && selection.index === i && selection.kind === side) {
        selected = [at.x, at.y, t.x, t.y, side];
        continue;
      }
      lines[side].moveTo(at.x, at.y);
      lines[side].lineTo(t.x, t.y);
      if (dense) continue;
      tips[side].moveTo(t.x + TIP_RADIUS, t.y);
      tips[side].arc(t.x, t.y, TIP_RADIUS, 0, 2 * Math.PI);
    }
  }
  for (const side of ['in', 'out'] as const) {
    const color = side === 'in' ? pal.inHandle : pal.outHandle;
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = color;
    ctx.stroke(lines[side]);
    ctx.fillStyle = pal.knotFill;
    ctx.fill(tips[side]);
    ctx.lineWidth = 1.75;
    ctx.stroke(tips[side]);
  }
  if (selected) {
    const [x0, y0, x1, y1, side] = selected;
    handle(ctx, x0, y0, x1, y1, side === 'in' ? pal.inHandle : pal.outHandle, true, pal);
  }
}

/** Knot names ("P3") and, with the continuity overlay, the class the library computes at each join. */
function drawLabels(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  spline: HermiteSpline,
  session: Session,
  screen: [number, number][],
  visibleCount: number,
  pal: Palette,
  n: number,
): void {
  const names = visibleCount <= MAX_NAMES;
  const chips = session.overlays.continuity && visibleCount <= MAX_CHIPS;
  if (!names && !chips) return;
  const knots = spline.knots;
  const d1 = new Float64Array(2);
  const d2 = new Float64Array(2);
  const font = `600 11px ${pal.font}`;
  ctx.font = font;
  // Boxes already taken: the knots, then each label placed; a label tries the outer normal, then other sides.
  const taken: [number, number, number, number][] = [];
  for (const [x, y] of screen) if (knotVisible(view, x, y)) taken.push([x - 8, y - 8, x + 8, y + 8]);
  const free = (b: [number, number, number, number]) =>
    !taken.some((t) => b[0] < t[2] && b[2] > t[0] && b[1] < t[3] && b[3] > t[1]);
  for (let i = 0; i < n; i++) {
    const [x, y] = screen[i]!;
    if (!knotVisible(view, x, y)) continue;
    // Place the label on the outer side of the bend, along the normal.
    const u = knots[i]!;
    spline.derivative(u, 1, d1);
    spline.derivative(u, 2, d2);
    const len = Math.hypot(d1[0]!, d1[1]!);
    let nx = 0;
    let ny = -1;
    if (len > 0) {
      nx = -d1[1]! / len;
      ny = d1[0]! / len;
      if (nx * d2[0]! + ny * d2[1]! > 0) {
        nx = -nx;
        ny = -ny;
      }
    }
    const isJoin = spline.closed || (i > 0 && i < n - 1);
    const cls = chips && isJoin ? spline.continuityAt(i) : null;
    const text = names ? (cls ? `P${i} · ${cls}` : `P${i}`) : (cls ?? '');
    if (!text) continue;
    const w = ctx.measureText(text).width + 10;
    const color = cls ? classColor(cls, pal) : pal.labelMuted;
    const dirs: [number, number][] = [
      [nx, ny],
      [-nx, -ny],
      [0, -1],
      [0, 1],
      [1, 0],
      [-1, 0],
      [ny, -nx],
      [-ny, nx],
    ];
    let placed: [number, number, number, number] | null = null;
    for (const [dx, dy] of dirs) {
      for (const extra of [0, 14]) {
        const reach = 16 + extra + Math.abs(dx) * (w / 2 - 4) + Math.abs(dy) * 4;
        const cx = x + dx * reach;
        const cy = y + dy * reach;
        const box: [number, number, number, number] = [cx - w / 2, cy - 9, cx + w / 2, cy + 9];
        if (free(box)) {
          placed = box;
          break;
        }
      }
      if (placed) break;
    }
    if (!placed) continue;
    taken.push(placed);
    pill(ctx, text, (placed[0] + placed[2]) / 2, (placed[1] + placed[3]) / 2, color, pal.labelBackground, font);
  }
}
