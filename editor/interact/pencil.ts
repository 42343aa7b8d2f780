/**
 * The pencil: a freehand stroke, drawn raw while the pointer is down and fitted on release by the library's
 * `fitPoints` (model/approx-commands.ts) within a tolerance set in screen pixels (the tool's option), converted to
 * world units at the current zoom. The new path is one undo step.
 * @module
 */
import { addFittedStroke } from '../model/approx-commands.ts';
import type { Vec } from '../model/types.ts';
import type { EditorContext } from './context.ts';
import type { CanvasGesture } from './gesture.ts';

/** The pencil's fitting tolerance, CSS pixels: its default and range. */
export const PENCIL_TOLERANCE = { value: 2, min: 0.25, max: 20 } as const;

let tolerancePx: number = PENCIL_TOLERANCE.value;

/** The pencil's tolerance in CSS pixels. */
export const pencilTolerance = (): number => tolerancePx;

/** Sets the pencil's tolerance (CSS pixels, clamped into range; ignored when not a finite number). */
export function setPencilTolerance(px: number): void {
  if (Number.isFinite(px)) tolerancePx = Math.min(PENCIL_TOLERANCE.max, Math.max(PENCIL_TOLERANCE.min, px));
}

/** The gesture of one pencil stroke, started at the world point `start`. */
export function pencilStroke(ctx: EditorContext, start: Vec): CanvasGesture {
  const points: Vec[] = [start];
  const flat: number[] = [start[0], start[1]];
  ctx.transient.approx = { stroke: flat };
  return {
    cursor: 'crosshair',
    move(sample) {
      points.push(sample.world);
      flat.push(sample.world[0], sample.world[1]);
    },
    end() {
      ctx.transient.approx = null;
      const tolerance = tolerancePx / ctx.renderer.viewport.scale;
      const edit = addFittedStroke(ctx.store.content, points, tolerance);
      if (ctx.store.apply(edit)) ctx.announce(edit!.label);
      ctx.renderer.invalidate(false, true);
    },
  };
}
