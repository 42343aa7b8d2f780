/**
 * Move, scale and rotate a selection of many knots with its frame (Figma and Inkscape conventions): the inside or a
 * selected knot moves (Shift: 15° directions); a corner or edge handle scales about the opposite side (Shift: keeps
 * the proportions, Alt: about the centre); the ring outside a corner rotates about the centre (Shift: 15° steps).
 * Every step maps the knots of the content at the press, so a gesture is one exact affine map and one undo step.
 * @module
 */
import { type Affine, rotateAbout, scaleAbout, transformKnots, translate } from '../../model/path-commands.ts';
import type { Content, KnotRef, Vec } from '../../model/types.ts';
import type { FrameHandle } from '../../view/selection-frame.ts';
import { type EditorContext, gestureKey } from '../context.ts';
import { fmt } from '../describe.ts';
import type { CanvasGesture } from '../gesture.ts';
import { ANGLE_STEP, constrain } from '../snap.ts';

/** The selection's world box, for the handles. */
export interface WorldBox {
  readonly min: readonly [number, number];
  readonly max: readonly [number, number];
}

/** A factor from the pointer's offset to the anchor over the handle's: 1 for a side of no extent. */
function factor(pointer: number, anchor: number, handle: number): number {
  const span = handle - anchor;
  return Math.abs(span) < 1e-12 ? 1 : (pointer - anchor) / span;
}

export function transformSelection(
  ctx: EditorContext,
  handle: FrameHandle | 'move',
  refs: readonly KnotRef[],
  box: WorldBox,
  start: Vec,
): CanvasGesture {
  const base: Content = ctx.store.content;
  const key = gestureKey('transform');
  const n = refs.length;
  const centre: Vec = [(box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2];
  let summary = '';
  const step = (m: Affine, label: string) => ctx.store.apply(transformKnots(base, refs, m, label), key);
  return {
    cursor: handle === 'move' ? 'move' : undefined,
    move(at) {
      if (handle === 'move') {
        const p = constrain(at.world, start, { shift: at.keys.shift, ctrl: false }, ctx.renderer.viewport.scale);
        const dx = p[0] - start[0];
        const dy = p[1] - start[1];
        summary = `Moved ${n} knots by (${fmt(dx)}, ${fmt(dy)})`;
        step(translate(dx, dy), `Moved ${n} knots`);
      } else if (handle.kind === 'rotate') {
        let a =
          Math.atan2(at.world[1] - centre[1], at.world[0] - centre[0]) -
          Math.atan2(start[1] - centre[1], start[0] - centre[0]);
        if (at.keys.shift) a = Math.round(a / ANGLE_STEP) * ANGLE_STEP;
        summary = `Rotated ${n} knots by ${fmt((a * 180) / Math.PI)}°`;
        step(rotateAbout(a, centre), `Rotated ${n} knots`);
      } else {
        const side = (s: -1 | 0 | 1, i: 0 | 1) => (s < 0 ? box.min[i] : s > 0 ? box.max[i] : centre[i]);
        const hx = side(handle.sx, 0);
        const hy = side(handle.sy, 1);
        const anchor: Vec = at.alt
          ? centre
          : [side((-handle.sx || 0) as -1 | 0 | 1, 0), side((-handle.sy || 0) as -1 | 0 | 1, 1)];
        let fx = handle.sx === 0 ? 1 : factor(at.world[0], anchor[0], hx);
        let fy = handle.sy === 0 ? 1 : factor(at.world[1], anchor[1], hy);
        if (at.keys.shift) {
          const f = handle.sx === 0 ? fy : handle.sy === 0 ? fx : Math.abs(fx) > Math.abs(fy) ? fx : fy;
          fx = f;
          fy = f;
        }
        summary = `Scaled ${n} knots by ${fx.toFixed(2)} × ${fy.toFixed(2)}`;
        step(scaleAbout(fx, fy, anchor), `Scaled ${n} knots`);
      }
    },
    end(dragged) {
      if (dragged && summary) ctx.announce(summary);
    },
  };
}
