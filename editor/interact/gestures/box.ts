/**
 * Box selection: a drag on empty canvas selects the knots of every visible subpath inside the box (with Shift, adds
 * them to the selection); a click on empty canvas clears the selection.
 * @module
 */
import type { KnotRef, Vec } from '../../model/types.ts';
import type { EditorContext } from '../context.ts';
import type { CanvasGesture } from '../gesture.ts';
import { currentRefs, refsInBox, selectKnots } from '../selection.ts';

export function boxSelect(ctx: EditorContext, from: Vec, add: boolean): CanvasGesture {
  const before: KnotRef[] = add ? currentRefs(ctx) : [];
  const a: [number, number] = [from[0], from[1]];
  return {
    cursor: 'crosshair',
    move(at) {
      ctx.transient.box = { a, b: [at.world[0], at.world[1]] };
    },
    end(dragged) {
      const box = ctx.transient.box;
      ctx.transient.box = null;
      if (!dragged || !box) {
        if (!add && ctx.store.content.selection) {
          ctx.store.select(null);
          ctx.announce('Nothing selected'); // replaces a stale "Selected knot P3" in the status line
        }
        ctx.renderer.invalidate(false, true);
        return;
      }
      const inside = refsInBox(ctx.store.session, box.a, box.b);
      selectKnots(ctx, [...before, ...inside]);
      const n = currentRefs(ctx).length;
      ctx.announce(n ? `Selected ${n} knot${n === 1 ? '' : 's'}` : 'No knots in the box');
      ctx.renderer.invalidate(false, true);
    },
  };
}
