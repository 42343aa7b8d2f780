/**
 * Drag a tangent handle of a knot: the tip follows the pointer (Shift: 15° steps about the knot, Ctrl: the grid) and
 * sets the tangent it stands for (`model/handle-tips.ts`); Alt breaks the knot (G0). One drag is one undo step.
 * @module
 */
import { built } from '../../model/build.ts';
import { setHandle } from '../../model/commands.ts';
import { type Side, tangentOfHandle } from '../../model/handle-tips.ts';
import type { Vec } from '../../model/types.ts';
import { handleTip } from '../../view/handles.ts';
import type { EditorContext } from '../context.ts';
import { gestureKey } from '../context.ts';
import { announceSelection, type CanvasGesture, grabOffset, ungrab } from '../gesture.ts';
import { constrain } from '../snap.ts';

/** Drags the `side` handle of knot `index`, taken with the pointer at `pointer` (world). */
export function dragHandle(ctx: EditorContext, index: number, side: Side, pointer: Vec): CanvasGesture {
  const spline = built(ctx.store.content.doc.spline).spline!;
  const grab = grabOffset(pointer, handleTip(spline, index, side)!);
  const key = gestureKey('handle');
  return {
    move(at) {
      const { store } = ctx;
      const k = store.content.doc.spline.knots[index]!;
      const p: Vec = [k.x, k.y];
      const tip = constrain(ungrab(at.world, grab), p, at.keys, ctx.renderer.viewport.scale);
      store.apply(setHandle(store.content, index, side, tangentOfHandle(p, tip, side), at.alt), key);
    },
    end(dragged) {
      if (!dragged) return announceSelection(ctx);
      const k = ctx.store.content.doc.spline.knots[index]!;
      ctx.announce(`Moved the ${side} handle of P${index} (${k.mode})`);
    },
  };
}
