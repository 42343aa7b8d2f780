/**
 * Triangulation of a simple polygon by ear clipping, for the end caps of sweeps.
 * @see D. Eberly, "Triangulation by Ear Clipping" (Geometric Tools, 2002); G. H. Meisters, "Polygons have ears",
 *   Amer. Math. Monthly 82(6), 1975.
 * @module
 */

import { nextIndex, previousIndex } from '../base/cyclic.ts';

function cross(xy: ArrayLike<number>, a: number, b: number, c: number): number {
  const ax = xy[2 * a]!;
  const ay = xy[2 * a + 1]!;
  return (xy[2 * b]! - ax) * (xy[2 * c + 1]! - ay) - (xy[2 * b + 1]! - ay) * (xy[2 * c]! - ax);
}

/** Twice the signed area of the polygon (shoelace): positive when counter-clockwise (y up). */
export function polygonArea2(xy: ArrayLike<number>, count: number): number {
  let sum = 0;
  for (let i = 0, j = count - 1; i < count; j = i++) {
    sum += xy[2 * j]! * xy[2 * i + 1]! - xy[2 * i]! * xy[2 * j + 1]!;
  }
  return sum;
}

function samePoint(xy: ArrayLike<number>, a: number, b: number): boolean {
  return xy[2 * a] === xy[2 * b] && xy[2 * a + 1] === xy[2 * b + 1];
}

/**
 * Triangulates the simple counter-clockwise polygon with vertices `xy` (2 per vertex) into count − 2 triangles,
 * counter-clockwise, written as vertex indices (3 per triangle).
 *
 * Method: ear clipping. A vertex is an ear when it is strictly convex and no other remaining vertex lies in or on its
 * triangle; the first ear in order is clipped and its two neighbours are re-examined, O(count²) overall. Degenerate
 * input still gives count − 2 triangles and never loops: when no ear exists (collinear or coincident vertices, a
 * self-touching or clockwise outline) the vertex with the smallest |turn| is clipped instead, which may produce
 * zero-area triangles (a zero-area profile gives only such triangles).
 */
export function triangulatePolygon(xy: ArrayLike<number>, count: number): Uint32Array {
  const out = new Uint32Array(3 * Math.max(0, count - 2));
  if (count < 3) return out;
  const prev = Int32Array.from({ length: count }, (_, i) => previousIndex(i, count));
  const next = Int32Array.from({ length: count }, (_, i) => nextIndex(i, count));
  const ear = new Uint8Array(count);
  let remaining = count;
  const isEar = (i: number): boolean => {
    const a = prev[i]!;
    const c = next[i]!;
    if (!(cross(xy, a, i, c) > 0)) return false;
    for (let j = next[c]!; j !== a; j = next[j]!) {
      if (samePoint(xy, j, a) || samePoint(xy, j, i) || samePoint(xy, j, c)) continue;
      if (cross(xy, a, i, j) >= 0 && cross(xy, i, c, j) >= 0 && cross(xy, c, a, j) >= 0) return false;
    }
    return true;
  };
  for (let i = 0; i < count; i++) ear[i] = isEar(i) ? 1 : 0;
  let o = 0;
  let cursor = 0;
  while (remaining > 3) {
    let chosen = -1;
    let i = cursor;
    for (let k = 0; k < remaining; k++, i = next[i]!) {
      if (ear[i]) {
        chosen = i;
        break;
      }
    }
    if (chosen < 0) {
      // No ear: clip the flattest vertex (smallest |turn|), so that degenerate outlines still finish.
      let best = Number.POSITIVE_INFINITY;
      for (let k = 0, j = cursor; k < remaining; k++, j = next[j]!) {
        const turn = Math.abs(cross(xy, prev[j]!, j, next[j]!));
        if (turn < best) {
          best = turn;
          chosen = j;
        }
      }
    }
    const a = prev[chosen]!;
    const c = next[chosen]!;
    out[o++] = a;
    out[o++] = chosen;
    out[o++] = c;
    next[a] = c;
    prev[c] = a;
    remaining--;
    ear[a] = isEar(a) ? 1 : 0;
    ear[c] = isEar(c) ? 1 : 0;
    cursor = c;
  }
  const a = cursor;
  out[o++] = prev[a]!;
  out[o++] = a;
  out[o++] = next[a]!;
  return out;
}
