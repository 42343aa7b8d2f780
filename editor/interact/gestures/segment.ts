/**
 * Drag a control of Segment mode: P0 or P1, the tip of the R0 or R1 arrow (R = (tip − P)/scale), or a Bézier point
 * B1 or B2 (R = 3·(B − P)/w); Shift turns the direction from the point (or from where P was) to 15° steps, Ctrl
 * snaps to the grid. The t cursor follows. One drag is one undo step.
 * @module
 */
import { setSegmentBezier, setSegmentVector } from '../../model/commands.ts';
import { tangentOfArrow } from '../../model/handle-tips.ts';
import type { Vec } from '../../model/types.ts';
import { type SegmentControl, segmentControls } from '../../view/scene-segment.ts';
import type { EditorContext } from '../context.ts';
import { gestureKey } from '../context.ts';
import { fmt } from '../describe.ts';
import { announceSelection, type CanvasGesture, grabOffset, ungrab } from '../gesture.ts';
import { probeSegment } from '../probe.ts';
import { constrain } from '../snap.ts';

/** Drags `control`, taken with the pointer at `pointer` (world). */
export function dragSegmentControl(ctx: EditorContext, control: SegmentControl, pointer: Vec): CanvasGesture {
  const start = segmentControls(ctx.store.content.doc.segment)[control]!;
  const grab = grabOffset(pointer, start);
  const key = gestureKey('segment');
  return {
    move(at) {
      const { store } = ctx;
      const s = store.content.doc.segment;
      const origin: Vec =
        control === 'p0' || control === 'p1' ? start : control === 'r0' || control === 'b1' ? s.p0 : s.p1;
      const p = constrain(ungrab(at.world, grab), origin, at.keys, ctx.renderer.viewport.scale);
      if (control === 'p0' || control === 'p1') store.apply(setSegmentVector(store.content, control, p), key);
      else if (control === 'b1' || control === 'b2') store.apply(setSegmentBezier(store.content, control, p), key);
      else store.apply(setSegmentVector(store.content, control, tangentOfArrow(origin, p, s.handleScale)), key);
      probeSegment(ctx, at.screen);
    },
    end(dragged) {
      if (!dragged) return announceSelection(ctx);
      const v = ctx.store.content.doc.segment[control === 'b1' ? 'r0' : control === 'b2' ? 'r1' : control];
      ctx.announce(`${control.toUpperCase()} = (${fmt(v[0])}, ${fmt(v[1])})`);
    },
  };
}
