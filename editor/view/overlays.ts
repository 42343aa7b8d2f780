/**
 * The curve and its overlays, drawn from the library's measurements: the exact curve (`drawTo`), the control
 * polygon (`segmentBezier`), a curvature comb (`sampleAt` and `curvatures`; segment mode's from the segment's `point`,
 * `derivative` and `curvature`), arc-length ticks (`length`, `lengthAt` at the visible segments' knots, then
 * `parametersAtLengths`), and the constant-speed and parametric-speed dots (`pointAtLength` against `point`). A
 * spline's segments outside the view are culled. The curve is a spline or segment mode's `HermiteSegment`, which
 * measures itself with the same methods.
 * @module
 */
import { HermiteSegment, type HermiteSpline } from 'hermite';
import type { Curve } from '../model/build.ts';
import { beziers } from './beziers.ts';
import { splinePath } from './decimate.ts';
import { haloText } from './glyphs.ts';
import type { Palette } from './palette.ts';
import { type Viewport, worldXYToScreen } from './viewport.ts';

/** Strokes the exact curve: its Béziers are built under the world → device transform, then stroked in CSS pixels. */
export function strokeCurve(
  ctx: CanvasRenderingContext2D,
  ratio: number,
  view: Viewport,
  curve: Curve,
  color: string,
  width: number,
  dash: number[] = [],
): void {
  ctx.save();
  ctx.setTransform(ratio * view.scale, 0, 0, ratio * view.scale, ratio * view.originX, ratio * view.originY);
  ctx.beginPath();
  curve.drawTo(ctx);
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  ctx.lineWidth = width;
  ctx.strokeStyle = color;
  ctx.setLineDash(dash);
  ctx.stroke();
  ctx.restore();
}

/** Strokes a spline's visible segments as one decimated path (`./decimate.ts`: within ½ CSS pixel of the curve). */
export function strokeSpline(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  spline: HermiteSpline,
  segments: readonly number[],
  color: string,
  width: number,
): void {
  ctx.beginPath();
  splinePath(ctx, view, spline, segments);
  ctx.lineWidth = width;
  ctx.strokeStyle = color;
  ctx.stroke();
}

/** Segment indexes whose control hull meets the view (with a margin in CSS pixels). */
export function visibleSegments(spline: HermiteSpline, view: Viewport, margin = 40): number[] {
  const out: number[] = [];
  const b = beziers(spline);
  const x0 = (-margin - view.originX) / view.scale;
  const x1 = (view.width + margin - view.originX) / view.scale;
  const y0 = (-margin - view.originY) / view.scale;
  const y1 = (view.height + margin - view.originY) / view.scale;
  for (let i = 0; i < spline.segmentCount; i++) {
    const o = 8 * i;
    const minX = Math.min(b[o]!, b[o + 2]!, b[o + 4]!, b[o + 6]!);
    const maxX = Math.max(b[o]!, b[o + 2]!, b[o + 4]!, b[o + 6]!);
    const minY = Math.min(b[o + 1]!, b[o + 3]!, b[o + 5]!, b[o + 7]!);
    const maxY = Math.max(b[o + 1]!, b[o + 3]!, b[o + 5]!, b[o + 7]!);
    if (maxX >= x0 && minX <= x1 && maxY >= y0 && minY <= y1) out.push(i);
  }
  return out;
}

/** The dashed chords B1–B2 of each segment's control polygon (the handles draw B0–B1 and B2–B3). */
export function drawPolygon(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  spline: HermiteSpline,
  segments: number[],
  pal: Palette,
): void {
  const b = beziers(spline);
  const { originX: x, originY: y, scale: k } = view;
  ctx.beginPath();
  for (const i of segments) {
    ctx.moveTo(x + k * b[8 * i + 2]!, y + k * b[8 * i + 3]!);
    ctx.lineTo(x + k * b[8 * i + 4]!, y + k * b[8 * i + 5]!);
  }
  ctx.setLineDash([3, 5]);
  ctx.lineWidth = 1;
  ctx.strokeStyle = pal.bezier;
  ctx.globalAlpha = 0.55;
  ctx.stroke();
  ctx.globalAlpha = 1;
  ctx.setLineDash([]);
}

/** Teeth per segment of the curvature comb: about one per {@link COMB_PITCH} CSS pixels of the control hull, 1 to 16. */
const COMB_TEETH = 16;
const COMB_PITCH = 5;
/**
 * The most teeth a frame draws (one per 400 px² of a 1280 × 800 view); the comb's translucent
 * envelope through 2·10⁴ tips of a 2,000-knot spline took hundreds of milliseconds to rasterize.
 */
const COMB_MAX_TEETH = 2500;
/** Length of the longest tooth (the 95th percentile, so a cusp does not flatten the rest), CSS pixels. */
const COMB_LENGTH = 56;

/** Scratch buffers reused across frames (a 2,000-knot comb has ~10⁴ teeth), for the most teeth the segments allow. */
let combUs = new Float64Array(0); // the teeth's parameters
let combPoints = new Float64Array(0); // P(u) per tooth, x, y
let combSlopes = new Float64Array(0); // P′(u) per tooth
let combKappa = new Float64Array(0); // κ(u) per tooth, as the library's `curvature` defines it
let combTeeth = new Float64Array(0); // x, y, nx, ny, κ per drawn tooth, world
let combAbs = new Float64Array(0);

/** The value of rank k (0-based) of `a[0..n)` in increasing order, in O(n) (Hoare's selection); reorders `a`. */
function select(a: Float64Array, n: number, k: number): number {
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const pivot = a[(lo + hi) >>> 1]!;
    let i = lo;
    let j = hi;
    while (i <= j) {
      while (a[i]! < pivot) i++;
      while (a[j]! > pivot) j--;
      if (i <= j) {
        const t = a[i]!;
        a[i++] = a[j]!;
        a[j--] = t;
      }
    }
    if (k <= j) hi = j;
    else if (k >= i) lo = i;
    else return a[k]!;
  }
  return a[k]!;
}

/** Grows the comb's scratch buffers to hold `most` teeth. */
function combRoom(most: number): void {
  if (combAbs.length < most) {
    combUs = new Float64Array(most);
    combPoints = new Float64Array(2 * most);
    combSlopes = new Float64Array(2 * most);
    combKappa = new Float64Array(most);
    combTeeth = new Float64Array(5 * most);
    combAbs = new Float64Array(most);
  }
}

/** Teeth of one segment, from the length of its control hull (Bézier controls at `b[o…o+7]`) on screen. */
function teethOf(b: Float64Array, o: number, scale: number, pitch = COMB_PITCH): number {
  const hull =
    Math.hypot(b[o + 2]! - b[o]!, b[o + 3]! - b[o + 1]!) +
    Math.hypot(b[o + 4]! - b[o + 2]!, b[o + 5]! - b[o + 3]!) +
    Math.hypot(b[o + 6]! - b[o + 4]!, b[o + 7]! - b[o + 5]!);
  return Math.max(1, Math.min(COMB_TEETH, Math.round((hull * scale) / pitch)));
}

/**
 * The curvature comb: teeth along the normal, of length proportional to the curvature κ (the library's signed κ,
 * `curvatures`), pointing away from the centre of curvature, joined by their envelope. The teeth's parameters are
 * collected for the visible segments in increasing u, then evaluated in three batch calls (`sampleAt` for the points
 * and first derivatives, `curvatures` for κ); a tooth where the tangent is undefined (zero speed) or κ infinite is
 * left out. One path for the teeth, one for the envelope, no allocation per tooth.
 */
export function drawComb(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  spline: HermiteSpline,
  segments: number[],
  pal: Palette,
): void {
  const knots = spline.knots;
  const b = beziers(spline);
  combRoom((COMB_TEETH + 1) * segments.length);
  // Decimation: at most COMB_MAX_TEETH teeth a frame. A long wiggly spline framed whole has far more hull than the
  // view has room for teeth; its pitch then grows by the same factor for every segment.
  let wanted = 0;
  for (const i of segments) wanted += teethOf(b, 8 * i, view.scale);
  const pitch = wanted > COMB_MAX_TEETH ? (COMB_PITCH * wanted) / COMB_MAX_TEETH : COMB_PITCH;
  let m = 0;
  for (let k = 0; k < segments.length; k++) {
    const i = segments[k]!;
    const count = teethOf(b, 8 * i, view.scale, pitch);
    const u0 = knots[i]!;
    const h = knots[i + 1]! - u0;
    for (let j = 0; j < count; j++) combUs[m++] = j === 0 ? u0 : u0 + (j / count) * h;
    // A segment's last tooth is the next one's first: add it here only where no visible segment follows (at the knot,
    // the next segment's start where there is one, as `curvature` takes it).
    if (i + 1 === spline.segmentCount || segments[k + 1] !== i + 1) combUs[m++] = knots[i + 1]!;
  }
  if (m === 0) return;
  const us = combUs.subarray(0, m);
  spline.sampleAt(us, combPoints, 0);
  spline.sampleAt(us, combSlopes, 1);
  spline.curvatures(us, combKappa);
  drawTeeth(ctx, view, m, pal);
}

/**
 * Segment mode's comb: the teeth of {@link drawComb} at t = j/count, j = 0 … count (count from the segment's control
 * hull, as for a spline segment), from the segment's own `point`, `derivative` and `curvature`.
 */
export function drawSegmentComb(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  segment: HermiteSegment,
  pal: Palette,
): void {
  const count = teethOf(segment.toBezier(), 0, view.scale);
  combRoom(count + 1);
  for (let j = 0; j <= count; j++) {
    const t = j / count;
    segment.point(t, combPoints.subarray(2 * j, 2 * j + 2));
    segment.derivative(t, 1, combSlopes.subarray(2 * j, 2 * j + 2));
    combKappa[j] = segment.curvature(t);
  }
  drawTeeth(ctx, view, count + 1, pal);
}

/**
 * Draws the comb's first `m` teeth from the scratch buffers (points, first derivatives and κ per tooth), leaving out
 * those with zero speed or infinite κ, scaled so that the 95th percentile of |κ| is {@link COMB_LENGTH} pixels.
 */
function drawTeeth(ctx: CanvasRenderingContext2D, view: Viewport, m: number, pal: Palette): void {
  let n = 0;
  for (let j = 0; j < m; j++) {
    const dx = combSlopes[2 * j]!;
    const dy = combSlopes[2 * j + 1]!;
    const len = Math.sqrt(dx * dx + dy * dy);
    const kappa = combKappa[j]!;
    if (!(len > 0) || !Number.isFinite(kappa)) continue;
    const o = 5 * n++;
    combTeeth[o] = combPoints[2 * j]!;
    combTeeth[o + 1] = combPoints[2 * j + 1]!;
    combTeeth[o + 2] = -dy / len;
    combTeeth[o + 3] = dx / len;
    combTeeth[o + 4] = kappa;
  }
  if (n === 0) return;
  // The 95th percentile of |κ| (as a sort would give it), by selection; the largest if that is 0.
  let max = 0;
  for (let t = 0; t < n; t++) {
    combAbs[t] = Math.abs(combTeeth[5 * t + 4]!);
    max = Math.max(max, combAbs[t]!);
  }
  const ref = select(combAbs, n, Math.floor(0.95 * (n - 1))) || max;
  if (!(ref > 0)) return;
  const k = COMB_LENGTH / ref; // CSS pixels per unit of curvature
  const { originX, originY, scale } = view;
  const cap = 2.5 * COMB_LENGTH;
  const teeth = combTeeth;
  ctx.beginPath();
  for (let o = 0; o < 5 * n; o += 5) {
    const sx = originX + scale * teeth[o]!;
    const sy = originY + scale * teeth[o + 1]!;
    // In y-down world coordinates the library's κ > 0 turns clockwise on screen, towards −normal; teeth point away.
    const len = Math.max(-cap, Math.min(cap, k * teeth[o + 4]!));
    teeth[o] = sx - teeth[o + 2]! * len; // the tip, for the envelope
    teeth[o + 1] = sy - teeth[o + 3]! * len;
    ctx.moveTo(sx, sy);
    ctx.lineTo(teeth[o]!, teeth[o + 1]!);
  }
  ctx.lineWidth = 1;
  ctx.strokeStyle = pal.comb;
  ctx.stroke();
  ctx.beginPath();
  for (let o = 0; o < 5 * n; o += 5) {
    if (o === 0) ctx.moveTo(teeth[o]!, teeth[o + 1]!);
    else ctx.lineTo(teeth[o]!, teeth[o + 1]!);
  }
  ctx.lineWidth = 1.5;
  ctx.stroke();
}

/** A nice step (1, 2 or 5 × 10^k) of at least `min`. */
export function niceStep(min: number): number {
  const pow = 10 ** Math.floor(Math.log10(min));
  return [1, 2, 5, 10].map((f) => f * pow).find((s) => s >= min) ?? 10 * pow;
}

/** Arc-length ticks no closer than this, CSS pixels. */
const TICK_SPACING = 36;
const MAX_TICKS = 1500;

/** Accuracy of the arc lengths the ticks and dots use: a fraction of a CSS pixel, in world units. */
export const overlayAccuracy = (view: Viewport) => 0.25 / view.scale;

/** Scratch buffers for the ticks reused across frames: each tick's index j (s_j = j·step) and its arc length. */
let tickIndex = new Int32Array(0);
let tickLengths = new Float64Array(0);
let tickUs = new Float64Array(0);

/**
 * The ticks s_j = j·step (0 ≤ s_j ≤ total) that fall on the `visible` segments of a spline (sorted; all when omitted,
 * and always all of a segment): a tick belongs to the segment whose arc-length span [s(u_i), s(u_{i+1})) holds it (the
 * last segment also holds s = total). Writes their indexes j and lengths s_j, increasing, into the scratch buffers and
 * returns how many.
 */
function visibleTicks(
  curve: Curve,
  step: number,
  total: number,
  accuracy: number,
  visible?: readonly number[],
): number {
  const most = Math.floor(total / step) + 2;
  if (tickIndex.length < most) {
    tickIndex = new Int32Array(most);
    tickLengths = new Float64Array(most);
    tickUs = new Float64Array(most);
  }
  if (visible === undefined || curve instanceof HermiteSegment) {
    let n = 0;
    for (let j = 0; j * step <= total; j++, n++) {
      tickIndex[n] = j;
      tickLengths[n] = j * step;
    }
    return n;
  }
  const knots = curve.knots;
  const last = curve.segmentCount - 1;
  let n = 0;
  let next = 0; // the first tick not yet placed
  let previous = -2; // the previous visible segment, and the arc length at its end
  let previousEnd = 0;
  for (const i of visible) {
    const start = previous === i - 1 ? previousEnd : curve.lengthAt(knots[i]!, accuracy);
    const end = i === last ? Number.POSITIVE_INFINITY : curve.lengthAt(knots[i + 1]!, accuracy);
    previous = i;
    previousEnd = end;
    let j = Math.max(next, Math.floor(start / step));
    while (j * step < start) j++;
    for (; j * step < end && j * step <= total; j++, n++) {
      tickIndex[n] = j;
      tickLengths[n] = j * step;
    }
    next = j;
  }
  return n;
}

/**
 * Ticks every nice step of arc length s, a longer labelled one every fifth, and the total length at the end. Only the
 * ticks on a spline's `visible` segments (all when omitted) are placed; their parameters come from the library's
 * `parametersAtLengths`, in one monotone pass, within `overlayAccuracy` in arc length.
 */
export function drawTicks(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  curve: Curve,
  pal: Palette,
  visible?: readonly number[],
): void {
  const accuracy = overlayAccuracy(view);
  const total = curve.length(accuracy);
  if (!(total > 0)) return;
  let step = niceStep(TICK_SPACING / view.scale);
  while (total / step > MAX_TICKS) step *= 2;
  const n = visibleTicks(curve, step, total, accuracy, visible);
  const us = curve.parametersAtLengths(tickLengths.subarray(0, n), tickUs, accuracy);
  const p = new Float64Array(2);
  const d = new Float64Array(2);
  const labels: [number, number, string][] = [];
  ctx.beginPath();
  for (let m = 0; m < n; m++) {
    const u = us[m]!;
    const j = tickIndex[m]!;
    curve.point(u, p);
    curve.derivative(u, 1, d);
    const len = Math.hypot(d[0]!, d[1]!) || 1;
    const nx = -d[1]! / len;
    const ny = d[0]! / len;
    const at = worldXYToScreen(view, p[0]!, p[1]!);
    if (at.x < -20 || at.y < -20 || at.x > view.width + 20 || at.y > view.height + 20) continue;
    const major = j % 5 === 0;
    const r = major ? 7 : 4;
    ctx.moveTo(at.x - nx * r, at.y - ny * r);
    ctx.lineTo(at.x + nx * r, at.y + ny * r);
    if (major && j > 0) labels.push([at.x + nx * 16, at.y + ny * 16, formatLength(j * step)]);
  }
  ctx.lineWidth = 1.25;
  ctx.strokeStyle = pal.ticks;
  ctx.stroke();
  ctx.font = `11px ${pal.font}`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillStyle = pal.ticks;
  // Decluttered: a label whose box would overlap one already drawn is left out (cells of TICK_CELL px).
  const taken = new Set<number>();
  for (const [x, y, text] of labels) {
    const half = (6.5 * text.length) / 2 + 2;
    const cx0 = Math.floor((x - half) / TICK_CELL);
    const cx1 = Math.floor((x + half) / TICK_CELL);
    const cy0 = Math.floor((y - 7) / TICK_CELL);
    const cy1 = Math.floor((y + 7) / TICK_CELL);
    let free = true;
    for (let cx = cx0; cx <= cx1 && free; cx++)
      for (let cy = cy0; cy <= cy1; cy++) if (taken.has(cx * 65536 + cy)) free = false;
    if (!free) continue;
    for (let cx = cx0; cx <= cx1; cx++) for (let cy = cy0; cy <= cy1; cy++) taken.add(cx * 65536 + cy);
    ctx.fillText(text, x, y);
  }
  const end = curve.pointAtLength(total, p, accuracy); // the end point, exactly (the memoized table's accuracy)
  const e = worldXYToScreen(view, end[0]!, end[1]!);
  haloText(ctx, `s = ${formatLength(total)}`, e.x + 10, e.y - 12, pal.ticks, pal, `600 11px ${pal.font}`, 'left');
}

export function formatLength(s: number): string {
  const a = Math.abs(s);
  return a >= 100 ? s.toFixed(0) : a >= 10 ? s.toFixed(1) : s.toPrecision(3);
}

/** The grid, CSS pixels, on which tick labels are kept apart. */
const TICK_CELL = 8;

/** One lap of the dots, milliseconds. */
export const DOT_PERIOD = 6000;

/**
 * The two dots at `time`: one at arc length s = f·L (`pointAtLength`, constant speed), one at u = u0 + f·(uN − u0)
 * (`point`, parametric speed), f the fraction of the lap; a segment's u is its t ∈ [0, 1]. Where they part shows how
 * uneven the parameter's speed is.
 */
export function drawDots(
  ctx: CanvasRenderingContext2D,
  view: Viewport,
  curve: Curve,
  time: number,
  pal: Palette,
): void {
  const f = (time % DOT_PERIOD) / DOT_PERIOD;
  const accuracy = overlayAccuracy(view);
  const total = curve.length(accuracy);
  const [u0, uN] = curve instanceof HermiteSegment ? [0, 1] : curve.domain;
  const a = curve.pointAtLength(f * total, undefined, accuracy);
  const b = curve.point(u0 + f * (uN - u0));
  const dot = (x: number, y: number, color: string, label: string, dy: number) => {
    const s = worldXYToScreen(view, x, y);
    ctx.beginPath();
    ctx.arc(s.x, s.y, 7, 0, 2 * Math.PI);
    ctx.fillStyle = color;
    ctx.fill();
    ctx.lineWidth = 2;
    ctx.strokeStyle = pal.background;
    ctx.stroke();
    haloText(ctx, label, s.x, s.y + dy, color, pal, `600 11px ${pal.font}`, 'center', 3.5);
  };
  dot(b[0]!, b[1]!, pal.dotParametric, 'u', 16);
  dot(a[0]!, a[1]!, pal.dotConstant, 's', -16);
}
