/**
 * Pan: the view follows the pointer from where the press was (Space-drag, the middle button, a drag on empty canvas).
 * @module
 */
import { panBy, type ScreenPoint } from '../../view/viewport.ts';
import type { EditorContext } from '../context.ts';
import type { CanvasGesture } from '../gesture.ts';

export function pan(ctx: EditorContext, from: ScreenPoint): CanvasGesture {
  const view = ctx.renderer.view;
  return {
    cursor: 'grabbing',
    move(at) {
      ctx.store.setView(panBy(view, at.screen.x - from.x, at.screen.y - from.y));
    },
    end() {},
  };
}
