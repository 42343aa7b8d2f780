/**
 * Intersections of compound paths (and of single splines seen as one-subpath lists): every pair of subpaths whose
 * boxes meet goes through `intersectData` (measure/intersections.ts, docs/formulas.md F22), and the results carry
 * the subpath indices `ia`, `ib`.
 * @module
 */

import type { SplineData } from '../core/spline-data.ts';
import type { Intersection } from '../measure/intersect-results.ts';
import { intersectData } from '../measure/intersections.ts';
import { hierarchyOf } from '../measure/nearest-pieces.ts';

/** Whether the root boxes of the two curves' box trees meet (within `gap`). */
function boxesMeet(a: SplineData, b: SplineData, gap: number): boolean {
  const d = a.dimension;
  const x = hierarchyOf(a).tree.nodeBox;
  const y = hierarchyOf(b).tree.nodeBox;
  for (let k = 0; k < d; k++) if (x[k]! - gap > y[d + k]! || y[k]! - gap > x[d + k]!) return false;
  return true;
}

/**
 * The intersections of the curve lists `as` and `bs` (every pair of subpaths), or the self-intersections of `as`
 * (each subpath with itself, and each pair i < j) when `bs` is undefined. `ia` is set when `aIsPath`, `ib` when
 * `bIsPath` (for self-intersections of a path both). Sorted by ia, then ua (then ib, ub). Cost: one box test per pair
 * of subpaths, then `intersectData` for the pairs that meet.
 */
export function intersectCurveLists(
  as: readonly SplineData[],
  bs: readonly SplineData[] | undefined,
  accuracy: number,
  aIsPath: boolean,
  bIsPath: boolean,
): Intersection[] {
  const out: Intersection[] = [];
  const gap = as[0] && as[0].dimension > 2 ? accuracy : 0;
  const tag = (list: Intersection[], i: number, j: number) => {
    for (const r of list) {
      if (aIsPath) r.ia = i;
      if (bIsPath) r.ib = j;
      out.push(r);
    }
  };
  if (bs === undefined) {
    for (let i = 0; i < as.length; i++) {
      tag(intersectData(as[i]!, undefined, accuracy), i, i);
      for (let j = i + 1; j < as.length; j++) {
        if (boxesMeet(as[i]!, as[j]!, gap)) tag(intersectData(as[i]!, as[j]!, accuracy), i, j);
      }
    }
  } else {
    for (let i = 0; i < as.length; i++) {
      for (let j = 0; j < bs.length; j++) {
        if (boxesMeet(as[i]!, bs[j]!, gap)) tag(intersectData(as[i]!, bs[j]!, accuracy), i, j);
      }
    }
  }
  out.sort((x, y) => (x.ia ?? 0) - (y.ia ?? 0) || x.ua - y.ua || (x.ib ?? 0) - (y.ib ?? 0) || x.ub - y.ub);
  return out;
}
