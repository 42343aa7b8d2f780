/**
 * Drag a knot of the spline (Shift: 15° steps from where it was, Ctrl: the grid); one drag is one undo step.
 * @module
 */
import { moveKnot } from '../../model/commands.ts';
import type { Vec } from '../../model/types.ts';
import type { EditorContext } from '../context.ts';
import { gestureKey } from '../context.ts';
import { fmt } from '../describe.ts';
import { announceSelection, type CanvasGesture, grabOffset, ungrab } from '../gesture.ts';
import { constrain } from '../snap.ts';

/** Drags knot `index`, taken with the pointer at `pointer` (world). */
export function dragKnot(ctx: EditorContext, index: number, pointer: Vec): CanvasGesture {
  const k = ctx.store.content.doc.spline.knots[index]!;
  const origin: Vec = [k.x, k.y];
  const grab = grabOffset(pointer, origin);
  const key = gestureKey('knot');
  return {
    move(at) {
      const { store } = ctx;
      const p = constrain(ungrab(at.world, grab), origin, at.keys, ctx.renderer.viewport.scale);
      store.apply(moveKnot(store.content, index, p), key);
    },
    end(dragged) {
      if (!dragged) return announceSelection(ctx);
      const k = ctx.store.content.doc.spline.knots[index]!;
      ctx.announce(`Moved P${index} to (${fmt(k.x)}, ${fmt(k.y)})`);
    },
  };
}
