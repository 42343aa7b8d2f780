/**
 * Fat-line (Bézier) clipping of one pair of spline pieces, in any dimension (docs/formulas.md F22).
 *
 * A piece is a segment s of spline data restricted to a parameter range [lo, hi] ⊂ [0, 1]. Its cubic Bézier control
 * points come straight from the segment's power coefficients at lo and hi (P(lo), P(lo) + (h/3)P′(lo),
 * P(hi) − (h/3)P′(hi), P(hi), h = hi − lo), never from repeated de Casteljau steps, so rounding does not accumulate with
 * depth. Each round clips the parameter range of one piece to where its convex hull can meet the other's "fat line"
 * (the slab {x : dmin ≤ n·(x − P0) ≤ dmax} holding the other piece's control points), then the other way round; when a
 * round removes less than 20 % of both ranges, the spatially larger piece is halved.
 * @see T. W. Sederberg, T. Nishita, "Curve intersection using Bézier clipping", Computer-Aided Design 22(9), 1990.
 * @module
 */

import type { SplineData } from '../core/spline-data.ts';

/** A round must shrink a range to below this fraction of its width, or the larger piece is halved. */
const MIN_SHRINK = 0.8;

/** Clipped ranges are widened by this fraction of the range, so that the rounding of t never cuts off a root. */
const CLIP_MARGIN = 2 ** -40;

/** Rounds of clipping one pair may take before it gives up at the current boxes (far more than any root needs). */
const MAX_ROUNDS = 200;

/** The context of one pair of spline data: sizes, pads, where solutions go and how much work is left. */
export interface ClipContext {
  readonly a: SplineData;
  readonly b: SplineData;
  /** Each coordinate of every control point computed for segment s errs by at most `padA[s]` (see `segmentPads`). */
  readonly padA: Float64Array;
  readonly padB: Float64Array;
  /** Added to every slab and box test: the accuracy in 3-D and more (there "meet" is "closer than accuracy"), else 0. */
  readonly reach: number;
  /** A piece pair whose two boxes have a diagonal ≤ stop is a solution. */
  readonly stop: number;
  /** Solutions, six numbers each: sa, alo, ahi, sb, blo, bhi. */
  readonly out: number[];
  /** Rounds left before `clipPair` reports that it ran out (an overlap suspect). */
  budget: number;
}

/**
 * Per segment, the rounding bound 32ε·Σ_j|c_j| (largest over the coordinates) of the control points computed from the
 * power coefficients by Horner at dyadic or clipped t: each errs by at most about 13ε·Σ_j|c_j| (Higham §5.1), as in
 * `BOX_PADDING` of nearest-pieces.ts, doubled for the subtraction in the slab distances.
 */
export function segmentPads(data: SplineData, segments: number): Float64Array {
  const d = data.dimension;
  const c = data.coefficients;
  const pads = new Float64Array(segments);
  for (let s = 0; s < segments; s++) {
    let m = 0;
    for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
      m = Math.max(m, Math.abs(c[j]!) + Math.abs(c[j + 1]!) + Math.abs(c[j + 2]!) + Math.abs(c[j + 3]!));
    }
    pads[s] = 32 * Number.EPSILON * m;
  }
  return pads;
}

/**
 * The Bézier control points of segment s on [lo, hi] into out[offset … offset + 4d) (B0, B1, B2, B3, d numbers each).
 * hi < lo gives the reversed piece. Exact up to about 13ε·Σ_j|c_j| per coordinate.
 */
export function pieceBezier(data: SplineData, s: number, lo: number, hi: number, out: Float64Array, offset = 0): void {
  const d = data.dimension;
  const c = data.coefficients;
  const third = (hi - lo) / 3;
  for (let k = 0, j = s * d * 4; k < d; k++, j += 4) {
    const c0 = c[j]!;
    const c1 = c[j + 1]!;
    const c2 = c[j + 2]!;
    const c3 = c[j + 3]!;
    const x0 = c0 + lo * (c1 + lo * (c2 + lo * c3));
    const v0 = c1 + lo * (2 * c2 + lo * 3 * c3);
    const x1 = c0 + hi * (c1 + hi * (c2 + hi * c3));
    const v1 = c1 + hi * (2 * c2 + hi * 3 * c3);
    out[offset + k] = x0;
    out[offset + d + k] = x0 + third * v0;
    out[offset + 2 * d + k] = x1 - third * v1;
    out[offset + 3 * d + k] = x1;
  }
}

// Scratch, grown to the dimension on demand.
let bezA = new Float64Array(12);
let bezB = new Float64Array(12);
let normal = new Float64Array(3);
let chord = new Float64Array(3);
const range = new Float64Array(2);
const hull = new Float64Array(4);
let stack: number[] = [];

/** Squared diagonal of the box of the control points in `bez`. */
function diagonalSq(bez: Float64Array, d: number): number {
  let sum = 0;
  for (let k = 0; k < d; k++) {
    const a = bez[k]!;
    const b = bez[d + k]!;
    const c = bez[2 * d + k]!;
    const e = bez[3 * d + k]!;
    const w = Math.max(a, b, c, e) - Math.min(a, b, c, e);
    sum += w * w;
  }
  return sum;
}

/** Whether the control boxes of the two pieces, each widened by `gap` per coordinate, are disjoint. */
function boxesApart(d: number, gap: number): boolean {
  for (let k = 0; k < d; k++) {
    const a0 = bezA[k]!;
    const a1 = bezA[d + k]!;
    const a2 = bezA[2 * d + k]!;
    const a3 = bezA[3 * d + k]!;
    const b0 = bezB[k]!;
    const b1 = bezB[d + k]!;
    const b2 = bezB[2 * d + k]!;
    const b3 = bezB[3 * d + k]!;
    if (Math.min(a0, a1, a2, a3) - gap > Math.max(b0, b1, b2, b3)) return true;
    if (Math.min(b0, b1, b2, b3) - gap > Math.max(a0, a1, a2, a3)) return true;
  }
  return false;
}

/**
 * The unit normal of the fat line of `fat` used against `other`: the component of other's chord orthogonal to fat's
 * chord (in 2-D, ± the perpendicular of fat's chord); if the chords are parallel, the component of the vector between
 * their starts; failing that, the coordinate axis least along fat's chord, made orthogonal. Any unit vector gives a
 * valid slab; this choice only makes it thin across the other curve. Returns false when fat's chord is zero.
 */
function fatNormal(fat: Float64Array, other: Float64Array, d: number): boolean {
  let ee = 0;
  let least = 0;
  for (let k = 0; k < d; k++) {
    const e = fat[3 * d + k]! - fat[k]!;
    chord[k] = e;
    ee += e * e;
    if (Math.abs(e) < Math.abs(chord[least]!)) least = k;
  }
  if (!(ee > 0)) return false;
  for (let attempt = 0; attempt < 3; attempt++) {
    // A candidate direction w, made orthogonal to the chord e: w − (w·e/e·e)e.
    let we = 0;
    let ww = 0;
    for (let k = 0; k < d; k++) {
      const w = attempt === 0 ? other[3 * d + k]! - other[k]! : attempt === 1 ? other[k]! - fat[k]! : +(k === least);
      normal[k] = w;
      we += w * chord[k]!;
      ww += w * w;
    }
    const f = we / ee;
    let nn = 0;
    for (let k = 0; k < d; k++) {
      const x = normal[k]! - f * chord[k]!;
      normal[k] = x;
      nn += x * x;
    }
    if (ww > 0 && nn > 1e-24 * ww) {
      const g = 1 / Math.sqrt(nn);
      for (let k = 0; k < d; k++) normal[k] = normal[k]! * g;
      return true;
    }
  }
  return false;
}

/**
 * Clips `other` against the fat line of `fat`: writes into `range` the sub-range [t0, t1] ⊂ [0, 1] of other's
 * parameter where the convex hull of the points (i/3, n·(Q_i − P0)) meets the band [dmin − pad, dmax + pad], and
 * returns false when it misses. Every true meeting point lies in that range (convex hull property, the pad covering
 * the rounding); the leftmost and rightmost points of hull ∩ band are control points inside the band or crossings of
 * a segment between two control points with a band edge, so all six segments are tried.
 */
function clip(fat: Float64Array, other: Float64Array, d: number, pad: number): boolean {
  if (!fatNormal(fat, other, d)) {
    range[0] = 0;
    range[1] = 1;
    return true;
  }
  let dmin = 0;
  let dmax = 0;
  for (let i = 1; i < 4; i++) {
    let x = 0;
    for (let k = 0; k < d; k++) x += normal[k]! * (fat[i * d + k]! - fat[k]!);
    if (x < dmin) dmin = x;
    if (x > dmax) dmax = x;
  }
  dmin -= pad;
  dmax += pad;
  let q0 = 0;
  let q1 = 0;
  let q2 = 0;
  let q3 = 0;
  for (let k = 0; k < d; k++) {
    const n = normal[k]!;
    const p = fat[k]!;
    q0 += n * (other[k]! - p);
    q1 += n * (other[d + k]! - p);
    q2 += n * (other[2 * d + k]! - p);
    q3 += n * (other[3 * d + k]! - p);
  }
  hull[0] = q0;
  hull[1] = q1;
  hull[2] = q2;
  hull[3] = q3;
  let t0 = Number.POSITIVE_INFINITY;
  let t1 = Number.NEGATIVE_INFINITY;
  for (let i = 0; i < 4; i++) {
    const x = hull[i]!;
    if (x >= dmin && x <= dmax) {
      const t = i / 3;
      if (t < t0) t0 = t;
      if (t > t1) t1 = t;
    }
    for (let j = i + 1; j < 4; j++) {
      const y = hull[j]!;
      for (let e = 0; e < 2; e++) {
        const edge = e === 0 ? dmin : dmax;
        if ((x - edge) * (y - edge) < 0) {
          const t = (i + ((j - i) * (edge - x)) / (y - x)) / 3;
          if (t < t0) t0 = t;
          if (t > t1) t1 = t;
        }
      }
    }
  }
  if (!(t0 <= t1)) return false;
  range[0] = Math.max(0, t0 - CLIP_MARGIN - 4 * Number.EPSILON);
  range[1] = Math.min(1, t1 + CLIP_MARGIN + 4 * Number.EPSILON);
  return true;
}

/**
 * Finds every meeting of segment sa of `ctx.a` on [alo, ahi] with segment sb of `ctx.b` on [blo, bhi]: pushes to
 * `ctx.out` each pair of sub-ranges whose control boxes both have a diagonal ≤ `ctx.stop` and still meet (within the
 * rounding pads, plus `ctx.reach`). Every true meeting point lies in one of them. Returns false if `ctx.budget`
 * rounds ran out first (what was found so far is kept): curves that coincide over a stretch do that.
 */
export function clipPair(
  ctx: ClipContext,
  sa: number,
  alo: number,
  ahi: number,
  sb: number,
  blo: number,
  bhi: number,
): boolean {
  const { a, b } = ctx;
  const d = a.dimension;
  if (bezA.length < 4 * d) {
    bezA = new Float64Array(4 * d);
    bezB = new Float64Array(4 * d);
    normal = new Float64Array(d);
    chord = new Float64Array(d);
  }
  const pad = ctx.padA[sa]! + ctx.padB[sb]!;
  const slabPad = Math.sqrt(d) * pad + ctx.reach;
  const boxPad = pad + ctx.reach;
  const stopSq = ctx.stop * ctx.stop;
  const base = stack.length;
  stack.push(alo, ahi, blo, bhi);
  while (stack.length > base) {
    let b1 = stack.pop()!;
    let b0 = stack.pop()!;
    let a1 = stack.pop()!;
    let a0 = stack.pop()!;
    for (let round = 0; ; round++) {
      if (--ctx.budget < 0) {
        stack.length = base;
        return false;
      }
      pieceBezier(a, sa, a0, a1, bezA);
      pieceBezier(b, sb, b0, b1, bezB);
      if (boxesApart(d, boxPad)) break;
      const da = diagonalSq(bezA, d);
      const db = diagonalSq(bezB, d);
      if ((da <= stopSq && db <= stopSq) || round >= MAX_ROUNDS) {
        ctx.out.push(sa, a0, a1, sb, b0, b1);
        break;
      }
      const wa = a1 - a0;
      const wb = b1 - b0;
      // Clip B by A's fat line, then A by B's (with B's new control points).
      if (!clip(bezA, bezB, d, slabPad)) break;
      const nb0 = b0 + range[0]! * wb;
      const nb1 = range[1]! === 1 ? b1 : b0 + range[1]! * wb;
      b0 = nb0;
      b1 = nb1;
      pieceBezier(b, sb, b0, b1, bezB);
      if (!clip(bezB, bezA, d, slabPad)) break;
      const na0 = a0 + range[0]! * wa;
      const na1 = range[1]! === 1 ? a1 : a0 + range[1]! * wa;
      a0 = na0;
      a1 = na1;
      const fixedA = a1 - a0 <= 4 * Number.EPSILON;
      const fixedB = b1 - b0 <= 4 * Number.EPSILON;
      if (fixedA && fixedB) {
        ctx.out.push(sa, a0, a1, sb, b0, b1);
        break;
      }
      if (a1 - a0 > MIN_SHRINK * wa && b1 - b0 > MIN_SHRINK * wb) {
        // Little progress: halve the larger piece (in space) and go on with both halves.
        pieceBezier(a, sa, a0, a1, bezA);
        pieceBezier(b, sb, b0, b1, bezB);
        if ((diagonalSq(bezA, d) >= diagonalSq(bezB, d) && !fixedA) || fixedB) {
          const m = 0.5 * (a0 + a1);
          stack.push(m, a1, b0, b1);
          a1 = m;
        } else {
          const m = 0.5 * (b0 + b1);
          stack.push(a0, a1, m, b1);
          b1 = m;
        }
      }
    }
  }
  return true;
}

/** Frees the scratch stack after an error (kept small between calls). */
export function resetClipScratch(): void {
  stack = [];
}
