/**
 * The intersections overlay: a mark at every intersection and self-intersection of the visible paths
 * (`../model/intersections.ts`), one glyph and colour per kind — a cross for a crossing, a ring for a touch, a
 * triangle pointing into the shared stretch for an overlap's start and a square for its end. Drawn over the scene in
 * every frame of a drag, from results memoized per document, found to a fraction of a CSS pixel.
 * @module
 */
import type { IntersectionKind } from 'hermite';
import { type DocIntersections, documentIntersections } from '../model/intersections.ts';
import type { Doc } from '../model/types.ts';
import { haloText } from './glyphs.ts';
import type { Palette } from './palette.ts';
import { type Viewport, worldXYToScreen } from './viewport.ts';

/** The colour of each kind's mark (the legend in index.html shows the same). */
export const INTERSECTION_COLORS: Readonly<Record<IntersectionKind, string>> = {
  crossing: '#d62839',
  touching: '#0f9d58',
  'overlap-start': '#f29e0c',
  'overlap-end': '#8e44ad',
};

/** The most marks drawn in a frame (the count still covers them all). */
const MAX_MARKS = 4000;
/** Half the size of a mark, CSS pixels. */
const R = 5;

/**
 * The accuracy of the overlay's intersections: ¼ CSS pixel in world units, rounded down to a power of two so that
 * zooming by less than a factor of two keeps the memoized results.
 */
export function intersectionAccuracy(view: Viewport): number {
  return 2 ** Math.floor(Math.log2(0.25 / view.scale));
}

/** The document's intersections at the accuracy of this view (memoized: once per document and accuracy step). */
export function viewIntersections(doc: Doc, view: Viewport): DocIntersections {
  return documentIntersections(doc, intersectionAccuracy(view));
}

function glyph(ctx: CanvasRenderingContext2D, kind: IntersectionKind, x: number, y: number): void {
  if (kind === 'crossing') {
    ctx.moveTo(x - R, y - R);
    ctx.lineTo(x + R, y + R);
    ctx.moveTo(x + R, y - R);
    ctx.lineTo(x - R, y + R);
  } else if (kind === 'touching') {
    ctx.moveTo(x + R, y);
    ctx.arc(x, y, R, 0, 2 * Math.PI);
  } else if (kind === 'overlap-start') {
    ctx.moveTo(x - R, y - R);
    ctx.lineTo(x + R, y);
    ctx.lineTo(x - R, y + R);
    ctx.closePath();
  } else {
    ctx.rect(x - R + 1, y - R + 1, 2 * R - 2, 2 * R - 2);
  }
}

/** Draws the marks of the document's intersections that fall in the view, and a note when the search was capped. */
export function drawIntersections(ctx: CanvasRenderingContext2D, view: Viewport, doc: Doc, pal: Palette): void {
  const found = viewIntersections(doc, view);
  const byKind = new Map<IntersectionKind, [number, number][]>();
  let drawn = 0;
  for (const r of found.items) {
    const s = worldXYToScreen(view, r.x, r.y);
    if (s.x < -R || s.y < -R || s.x > view.width + R || s.y > view.height + R) continue;
    if (drawn++ >= MAX_MARKS) break;
    const list = byKind.get(r.kind) ?? [];
    list.push([s.x, s.y]);
    byKind.set(r.kind, list);
  }
  for (const [kind, points] of byKind) {
    for (const [width, color] of [
      [4.5, pal.background],
      [2, INTERSECTION_COLORS[kind]],
    ] as const) {
      ctx.beginPath();
      for (const [x, y] of points) glyph(ctx, kind, x, y);
      ctx.lineWidth = width;
      ctx.strokeStyle = color;
      ctx.stroke();
    }
  }
  if (found.capped) {
    const note = `Intersections of the first ${found.searched} of ${found.total} segments only`;
    haloText(ctx, note, 12, view.height - 14, INTERSECTION_COLORS.crossing, pal, `600 11px ${pal.font}`, 'left');
  }
}
