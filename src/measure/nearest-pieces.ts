/**
 * The pieces of a spline's segments and the box tree over them that `nearest` culls with (docs/design.md §7.4).
 *
 * Each segment is cut into 2^k equal pieces (`splitDepths`); a piece's box is the padded hull of its Bézier control
 * points, from P and P′ at its ends (no root finding, no square root), and the tree is `buildBoxTree`'s Morton-order
 * hierarchy, built in about linear time. Built once per spline data, on the first query.
 * @module
 */

import { nextIndex } from '../base/cyclic.ts';
import { type SplineData, segmentCountOf } from '../core/spline-data.ts';
import { type BoxTree, buildBoxTree } from '../math/bbox.ts';

/** Pieces per segment are at most 2^MAX_SPLIT_DEPTH = 32: the cap bounds the memory (≈ 1 kB per segment). */
const MAX_SPLIT_DEPTH = 5;

/** Pieces per leaf of the hierarchy; each still has its own box, tested before the piece is solved. */
const LEAF_SIZE = 4;

/**
 * Relative padding of every box. A piece [t0, t1] of a segment lies in the box of its Bézier control points
 * P(t0), P(t0) + (h/3)·P′(t0), P(t1) − (h/3)·P′(t1), P(t1), h = t1 − t0 (the convex-hull property of the Bernstein
 * form). Computed by Horner (t0, t1 and h are dyadic, so exact), each control point errs by at most about
 * 13ε·Σ_j|c_j|, and every value P(t) that `solvePiece` compares errs by 6ε·Σ_j|c_j| (Higham §5.1). Padding each
 * coordinate by 32ε·Σ_j|c_j| therefore keeps every box an enclosure of every computed candidate of its piece, so the
 * pruning never skips the segment that holds the answer. (The end t = 1 is also the stored point, as `offer` has it.)
 */
const BOX_PADDING = 32 * Number.EPSILON;

/** The memoized hierarchy of one spline data, or of several (the subpaths of a compound path) in one tree. */
export interface Hierarchy {
  /** The tree over the pieces' boxes. */
  readonly tree: BoxTree;
  /** Per piece, in tree order: the index of its curve in the list the hierarchy was built over (0 for one spline). */
  readonly pieceCurve: Int32Array;
  /** Per piece, in tree order: its segment and local range [t0, t1]. */
  readonly pieceSegment: Int32Array;
  readonly pieceT0: Float64Array;
  readonly pieceT1: Float64Array;
  /** Per piece, in tree order: padded box, [min_0 … min_{d−1}, max_0 … max_{d−1}] at 2d·piece. */
  readonly pieceBox: Float64Array;
}

const hierarchies = new WeakMap<SplineData, Hierarchy>();
const compoundHierarchies = new WeakMap<readonly SplineData[], Hierarchy>();

/**
 * How many times each segment is halved: into 2^k equal pieces, k the least with L/2^k ≤ target (k ≤ 5), where L is
 * the length of the segment's Bézier control polygon (an upper bound of its arc length, so L/2^k is about the size of
 * a piece) and target = (diagonal of the box of all control points of all curves)/√(all segments). When segments are
 * short compared to their spacing (a smooth curve) nothing is split; when long segments criss-cross (Catmull–Rom
 * through scattered points), they are cut, so that a query point lies inside only a few piece boxes instead of a large
 * fraction of all segment boxes. Only speed depends on this. Returns one array per curve.
 */
function splitDepths(curves: readonly SplineData[]): Uint8Array[] {
  const d = curves[0]!.dimension;
  const lo = new Float64Array(d).fill(Number.POSITIVE_INFINITY);
  const hi = new Float64Array(d).fill(Number.NEGATIVE_INFINITY);
  let total = 0;
  const lengthsOf = curves.map((data) => {
    const c = data.coefficients;
    const segments = segmentCountOf(data);
    total += segments;
    const lengths = new Float64Array(segments);
    for (let s = 0; s < segments; s++) {
      let l0 = 0;
      let l1 = 0;
      let l2 = 0;
      for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
        const c0 = c[j]!;
        const c1 = c[j + 1]!;
        const c2 = c[j + 2]!;
        const c3 = c[j + 3]!;
        // Control points b0 = c0, b1 = b0 + c1/3, b2 = b1 + (c1 + c2)/3, b3 = c0 + c1 + c2 + c3.
        const b1 = c0 + c1 / 3;
        const b2 = b1 + (c1 + c2) / 3;
        const b3 = c0 + c1 + c2 + c3;
        lo[k] = Math.min(lo[k]!, c0, b1, b2, b3);
        hi[k] = Math.max(hi[k]!, c0, b1, b2, b3);
        const e = c1 + 2 * c2 + 3 * c3;
        l0 += c1 * c1;
        l1 += (c1 + c2) * (c1 + c2);
        l2 += e * e;
      }
      lengths[s] = (Math.sqrt(l0) + Math.sqrt(l1) + Math.sqrt(l2)) / 3;
    }
    return lengths;
  });
  let sum = 0;
  for (let k = 0; k < d; k++) sum += (hi[k]! - lo[k]!) * (hi[k]! - lo[k]!);
  const target = Math.sqrt(sum) / Math.sqrt(total);
  return lengthsOf.map((lengths) => {
    const depths = new Uint8Array(lengths.length);
    for (let s = 0; s < lengths.length; s++) {
      let k = 0;
      while (k < MAX_SPLIT_DEPTH && lengths[s]! > target * 2 ** k) k++;
      depths[s] = k;
    }
    return depths;
  });
}

/**
 * Builds the piece list (in curve order, each piece's box the padded hull of its control points, see `BOX_PADDING`)
 * and the tree over it; all allocation happens here, once per spline data. O(pieces) apart from the tree's sort.
 */
function buildHierarchy(curves: readonly SplineData[]): Hierarchy {
  const d = curves[0]!.dimension;
  const w = 2 * d;
  const depthsOf = splitDepths(curves);
  let pieces = 0;
  for (const depths of depthsOf) for (let s = 0; s < depths.length; s++) pieces += 1 << depths[s]!;
  const curve = new Int32Array(pieces);
  const seg = new Int32Array(pieces);
  const t0s = new Float64Array(pieces);
  const t1s = new Float64Array(pieces);
  const boxes = new Float64Array(pieces * w);
  // P and P′ at the start of the current piece, per coordinate.
  const p0 = new Float64Array(d);
  const v0 = new Float64Array(d);
  let i = 0;
  for (let ci = 0; ci < curves.length; ci++) {
    const data = curves[ci]!;
    const { coefficients: c, points } = data;
    const depths = depthsOf[ci]!;
    const segments = depths.length;
    for (let s = 0; s < segments; s++) {
      const n = 1 << depths[s]!;
      const h = 1 / n;
      const third = h / 3;
      const next = nextIndex(s, data.count);
      for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
        p0[k] = c[j]!;
        v0[k] = c[j + 1]!;
      }
      for (let m = 1; m <= n; m++, i++) {
        const t = m * h;
        curve[i] = ci;
        seg[i] = s;
        t0s[i] = (m - 1) * h;
        t1s[i] = t;
        const o = i * w;
        for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
          const c0 = c[j]!;
          const c1 = c[j + 1]!;
          const c2 = c[j + 2]!;
          const c3 = c[j + 3]!;
          const x = c0 + t * (c1 + t * (c2 + t * c3));
          const v = c1 + t * (2 * c2 + t * 3 * c3);
          const a = p0[k]!;
          const b = a + third * v0[k]!;
          const e = x - third * v;
          let mn = Math.min(a, b, e, x);
          let mx = Math.max(a, b, e, x);
          if (m === n) {
            const end = points[next * d + k]!;
            mn = Math.min(mn, end);
            mx = Math.max(mx, end);
          }
          const pad = BOX_PADDING * (Math.abs(c0) + Math.abs(c1) + Math.abs(c2) + Math.abs(c3));
          boxes[o + k] = mn - pad;
          boxes[o + d + k] = mx + pad;
          p0[k] = x;
          v0[k] = v;
        }
      }
    }
  }

  const tree = buildBoxTree(boxes, pieces, d, LEAF_SIZE);
  const order = tree.order;

  const pieceCurve = new Int32Array(pieces);
  const pieceSegment = new Int32Array(pieces);
  const pieceT0 = new Float64Array(pieces);
  const pieceT1 = new Float64Array(pieces);
  const pieceBox = new Float64Array(w * pieces);
  for (let q = 0; q < pieces; q++) {
    const p = order[q]!;
    pieceCurve[q] = curve[p]!;
    pieceSegment[q] = seg[p]!;
    pieceT0[q] = t0s[p]!;
    pieceT1[q] = t1s[p]!;
    for (let k = 0; k < w; k++) pieceBox[w * q + k] = boxes[w * p + k]!;
  }
  return { tree, pieceCurve, pieceSegment, pieceT0, pieceT1, pieceBox };
}

/**
 * The hierarchy of `data`, built on the first call (`buildHierarchy`, about linear in the number of pieces) and
 * memoized per spline data in a `WeakMap`. Every piece's box encloses every value of the piece that `nearest`
 * computes (see `BOX_PADDING`), so culling with it is exact. Degenerate segments (zero length, zero tangents) make
 * one piece each with a box of their padded point.
 * @example
 * const h = hierarchyOf(dataOf(HermiteSpline.interpolate([[0, 0], [1, 0], [2, 1]])));
 * h.pieceSegment.length; // the number of pieces, ≥ 2 (one per segment at least)
 */
export function hierarchyOf(data: SplineData): Hierarchy {
  let h = hierarchies.get(data);
  if (h === undefined) {
    h = buildHierarchy([data]);
    hierarchies.set(data, h);
  }
  return h;
}

/**
 * One hierarchy over the segments of several curves of the same dimension (the subpaths of a compound path), as
 * {@link hierarchyOf} builds it for one, with each piece's curve in `pieceCurve`; memoized per list (the list must not
 * change afterwards: compound paths hold frozen lists). An empty list has no hierarchy (the caller refuses it).
 * @example
 * const h = compoundHierarchyOf(Object.freeze([dataA, dataB]));
 * h.pieceCurve; // 0 or 1 per piece
 */
export function compoundHierarchyOf(curves: readonly SplineData[]): Hierarchy {
  let h = compoundHierarchies.get(curves);
  if (h === undefined) {
    h = buildHierarchy(curves);
    compoundHierarchies.set(curves, h);
  }
  return h;
}
