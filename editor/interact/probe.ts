/**
 * Segment mode's t cursor: the nearest point of the segment to the pointer, wherever the pointer is.
 * @module
 */
import { builtSegment } from '../model/build.ts';
import { type ScreenPoint, screenToWorld } from '../view/viewport.ts';
import type { EditorContext } from './context.ts';

export function probeSegment(ctx: EditorContext, p: ScreenPoint): void {
  const w = screenToWorld(ctx.renderer.viewport, p);
  const near = builtSegment(ctx.store.content.doc.segment).nearest([w.x, w.y]);
  ctx.transient.probe = { x: near.point[0]!, y: near.point[1]!, t: near.t, caption: `t = ${near.t.toFixed(3)}` };
}
