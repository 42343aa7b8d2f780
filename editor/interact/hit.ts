/**
 * Hit testing in screen space: handle tips and knots within a radius (the nearest wins, a knot on a tie), then the
 * curve by its exact `nearest` point.
 * @module
 */
import { HermiteSegment, type NearestResult } from 'hermite';
import { built, builtSegment, type Curve } from '../model/build.ts';
import type { Session } from '../model/types.ts';
import { handleTip, isVisible, visibleHandles } from '../view/handles.ts';
import { segmentControls } from '../view/scene-segment.ts';
import type { Target } from '../view/targets.ts';
import { type ScreenPoint, screenToWorld, type Viewport, worldXYToScreen } from '../view/viewport.ts';

/** Pick radius for a mouse, CSS pixels; touch and pen use {@link COARSE_RADIUS}. */
export const FINE_RADIUS = 9;
export const COARSE_RADIUS = 16;
/** How near the curve counts as on it, CSS pixels. */
export const CURVE_RADIUS = 7;

export function hitTest(
  session: Session,
  view: Viewport,
  p: ScreenPoint,
  radius = FINE_RADIUS,
  curveRadius = CURVE_RADIUS,
): Target | null {
  let best: Target | null = null;
  let bestD = radius;
  const consider = (x: number, y: number, target: Target, bias = 0) => {
    const s = worldXYToScreen(view, x, y);
    const d = Math.hypot(s.x - p.x, s.y - p.y) - bias;
    if (d <= bestD) {
      bestD = d;
      best = target;
    }
  };
  if (session.mode === 'segment') {
    const s = session.content.doc.segment;
    const controls = segmentControls(s);
    // On a tie a point wins over an arrow tip, and an arrow tip over a Bézier point.
    const bias: Record<string, number> = { p0: 1, p1: 1, r0: 0.5, r1: 0.5 };
    for (const [kind, at] of Object.entries(controls)) consider(at[0], at[1], { kind } as Target, bias[kind] ?? 0);
    if (best) return best;
    return curveHit(builtSegment(s), view, p, curveRadius);
  }
  const model = session.content.doc.spline;
  const spline = built(model).spline;
  if (spline) {
    const visible = visibleHandles(spline, session.content.selection, session.overlays.polygon);
    for (let i = 0; i < spline.pointCount; i++) {
      for (const side of ['in', 'out'] as const) {
        if (!isVisible(visible, i, side)) continue;
        const tip = handleTip(spline, i, side);
        if (tip) consider(tip[0], tip[1], { kind: side, index: i });
      }
    }
  }
  model.knots.forEach((k, i) => {
    consider(k.x, k.y, { kind: 'knot', index: i }, 1);
  });
  if (best || !spline) return best;
  return curveHit(spline, view, p, curveRadius);
}

/** The curve's exact nearest point to `p` when it is within `radius` CSS pixels: the spline's u, a segment's t. */
function curveHit(curve: Curve, view: Viewport, p: ScreenPoint, radius: number): Target | null {
  const w = screenToWorld(view, p);
  const near = curve.nearest([w.x, w.y]);
  const u = curve instanceof HermiteSegment ? near.t : (near as NearestResult).u;
  return near.distance * view.scale <= radius ? { kind: 'curve', u, x: near.point[0]!, y: near.point[1]! } : null;
}
