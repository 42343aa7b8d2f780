/**
 * Where the tangent handles of the spline are, in world coordinates: the out handle of knot i is the Bézier control
 * point B1 of segment i (P_i + h_i·out_i/3), the in handle is B2 of segment i − 1 (P_i − h_{i−1}·in_i/3), read from
 * the library's conversion (`beziers.ts`); `model/handle-tips.ts` turns a dragged tip back into a tangent. Which
 * handles are shown: all with the control-polygon overlay, otherwise those of the selected knot and the facing
 * handles of its neighbours.
 * @module
 */
import type { HermiteSpline } from 'hermite';
import type { Side } from '../model/handle-tips.ts';
import type { Selection } from '../model/types.ts';
import { beziers } from './beziers.ts';

/** A handle tip, world coordinates, or null where the knot has no such handle (the ends of an open spline). */
export function handleTip(spline: HermiteSpline, i: number, side: Side): [number, number] | null {
  const n = spline.pointCount;
  const b = beziers(spline);
  if (side === 'out') {
    if (i >= spline.segmentCount) return null;
    return [b[8 * i + 2]!, b[8 * i + 3]!];
  }
  const seg = i === 0 ? (spline.closed ? n - 1 : -1) : i - 1;
  if (seg < 0) return null;
  return [b[8 * seg + 4]!, b[8 * seg + 5]!];
}

/** The knots whose handles are visible: 'all', or a set of [knot, side] keys like `3:out`. */
export function visibleHandles(spline: HermiteSpline | null, selection: Selection, all: boolean): 'all' | Set<string> {
  if (all) return 'all';
  const set = new Set<string>();
  if (!spline || !selection || !('index' in selection)) return set;
  const n = spline.pointCount;
  const i = selection.index;
  if (i >= n) return set;
  set.add(`${i}:in`);
  set.add(`${i}:out`);
  const prev = i > 0 ? i - 1 : spline.closed ? n - 1 : -1;
  const next = i < n - 1 ? i + 1 : spline.closed ? 0 : -1;
  if (prev >= 0) set.add(`${prev}:out`);
  if (next >= 0) set.add(`${next}:in`);
  return set;
}

export function isVisible(visible: 'all' | Set<string>, i: number, side: Side): boolean {
  return visible === 'all' || visible.has(`${i}:${side}`);
}
