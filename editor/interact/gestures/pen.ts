/**
 * The pen: a press adds a knot at the pointer (Shift: 15° steps from the last knot, Ctrl: the grid); dragging pulls
 * out its out handle (Shift: 15° steps, Alt: a broken knot). The pulled handle stays drawn after the release, where
 * the next segment leaves. Adding and pulling are one undo step.
 * @module
 */
import { addKnot, setHandle } from '../../model/commands.ts';
import { tangentOfHandle } from '../../model/handle-tips.ts';
import type { Content, Vec } from '../../model/types.ts';
import type { EditorContext } from '../context.ts';
import { gestureKey } from '../context.ts';
import { fmt } from '../describe.ts';
import type { CanvasGesture } from '../gesture.ts';
import { constrain } from '../snap.ts';

/** Where a press of the pen adds the next knot, and the last knot it continues from (null for the first knot). */
export function penTarget(
  ctx: EditorContext,
  pointer: Vec,
  keys: { shift: boolean; ctrl: boolean },
): { at: Vec; from: Vec | null } {
  const last = ctx.store.content.doc.spline.knots.at(-1);
  const from: Vec | null = last ? [last.x, last.y] : null;
  return { at: constrain(pointer, from, keys, ctx.renderer.viewport.scale), from };
}

/**
 * Adds a knot for the pointer at `pointer` (world) with `keys` held, and returns the gesture that pulls it. `start`
 * first changes the content in the same undo step (a new subpath, or the subpath reversed to continue its first
 * knot).
 */
export function penKnot(
  ctx: EditorContext,
  pointer: Vec,
  keys: { shift: boolean; ctrl: boolean },
  start: ((c: Content) => Content) | null = null,
): CanvasGesture {
  const { store } = ctx;
  const key = gestureKey('pen');
  const first = start ? start(store.content) : store.content;
  const model = first.doc.spline;
  const last = model.knots.at(-1);
  const at = constrain(pointer, last ? [last.x, last.y] : null, keys, ctx.renderer.viewport.scale);
  store.apply(addKnot(first, at), key);
  ctx.penDrawing = true;
  ctx.transient.pen = null;
  ctx.transient.pull = null;
  const index = model.knots.length;
  let pulled = false;
  return {
    get keepsPull() {
      return pulled;
    },
    move(sample) {
      const k = store.content.doc.spline.knots[index];
      if (!k) return;
      const p: Vec = [k.x, k.y];
      const tip = constrain(sample.world, p, { shift: sample.keys.shift, ctrl: false }, ctx.renderer.viewport.scale);
      pulled = true;
      store.apply(setHandle(store.content, index, 'out', tangentOfHandle(p, tip, 'out'), sample.alt), key);
      ctx.transient.pull = { at: [k.x, k.y], tip: [tip[0], tip[1]] };
    },
    end() {
      const k = store.content.doc.spline.knots[index];
      if (k)
        ctx.announce(
          `Added P${index} at (${fmt(k.x)}, ${fmt(k.y)})${pulled ? ` (${k.mode})` : ''}. Enter or Esc finishes.`,
        );
    },
  };
}
