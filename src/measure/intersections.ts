/**
 * Every intersection of two splines, or of one spline with itself, in any dimension ≥ 2 (docs/formulas.md F22).
 *
 * Method, in three steps:
 * 1. Pairing: the box trees of `nearest` (nearest-pieces.ts: each segment cut into dyadic pieces, each piece's box the
 *    padded hull of its Bézier control points, a Morton-order hierarchy) are walked against each other, and only
 *    pairs of pieces whose boxes meet are kept. The cost grows with the number of nearby pairs, not with n × m.
 * 2. Per pair, fat-line (Bézier) clipping (intersect-clip.ts; Sederberg–Nishita 1990): every true meeting point
 *    stays inside the clipped ranges (convex hull property, pads covering the rounding), which shrink quadratically
 *    around a transversal crossing; the process stops at pairs of pieces whose boxes are below accuracy/2. This is
 *    the certified step: a point is reported only where two enclosures below accuracy meet, and no true meeting is
 *    dropped by a box or slab test. A pair that does not settle within a budget is tested for an overlap
 *    (intersect-overlap.ts), proven by comparing control points.
 * 3. Results (intersect-results.ts): boxes that chain in both parameters form one cluster, polished by Newton on the
 *    squared distance (kept only inside the cluster) and classified by the side test; results at the same place on
 *    both curves (closer than accuracy in space and in parameter) are one; overlap stretches come back as their two
 *    ends, and point results inside them are dropped.
 * @module
 */

import { nextIndex } from '../base/cyclic.ts';
import { evaluate, type SplineData, segmentCountOf } from '../core/spline-data.ts';
import { type ClipContext, clipPair, pieceBezier, segmentPads } from './intersect-clip.ts';
import { type SegmentOverlap, segmentOverlap } from './intersect-overlap.ts';
import { classify, type Intersection, polishPair, splineParameter } from './intersect-results.ts';
import { hierarchyOf } from './nearest-pieces.ts';

/** Clipping rounds per pair of pieces before the pair is checked for an overlap (a crossing takes well under 50). */
const PAIR_BUDGET = 3000;

/** Rounds per pair after the overlap check failed (near-coincident curves that are not an overlap). */
const LARGE_BUDGET = 2_000_000;

/** Halvings of one piece in the search for a loop inside it (a cubic has at most one). */
const LOOP_DEPTH = 24;

/** The smallest accuracy honoured, relative to the curves' coordinate magnitude M: 2^−44 ≈ 5.7e-14 (≈ 256ε). */
export const ACCURACY_FLOOR = 2 ** -44;

/** The largest Σ_j|c_j| over the segments and coordinates of `data` (the magnitude the rounding scales with). */
export function magnitudeOf(data: SplineData): number {
  const c = data.coefficients;
  let m = 0;
  for (let j = 0; j < c.length; j += 4) {
    m = Math.max(m, Math.abs(c[j]!) + Math.abs(c[j + 1]!) + Math.abs(c[j + 2]!) + Math.abs(c[j + 3]!));
  }
  return m;
}

interface Work {
  readonly ctx: ClipContext;
  readonly self: boolean;
  readonly accuracy: number;
  /** Overlap test results per segment pair (key sa·segmentsB + sb): the overlap, or null. */
  readonly overlaps: Map<number, SegmentOverlap | null>;
  readonly segmentsB: number;
}

const point1 = new Float64Array(16);
const point2 = new Float64Array(16);

/**
 * Drops the solutions from `from` on whose two pieces both lie within 4·accuracy of the shared corner (s, t): the
 * trivial meeting of consecutive pieces (in 3-D and more, where boxes meet within accuracy, it spreads that far).
 */
function dropCorner(work: Work, from: number, s: number, t: number): void {
  const { ctx, accuracy } = work;
  const data = ctx.a;
  const d = data.dimension;
  pieceBezier(data, s, t, t, point1);
  const out = ctx.out;
  let w = from;
  for (let r = from; r < out.length; r += 6) {
    let far = false;
    for (const [seg, lo, hi] of [
      [out[r]!, out[r + 1]!, out[r + 2]!],
      [out[r + 3]!, out[r + 4]!, out[r + 5]!],
    ] as const) {
      pieceBezier(data, seg, 0.5 * (lo + hi), 0.5 * (lo + hi), point2);
      let sum = 0;
      for (let k = 0; k < d; k++) sum += (point2[k]! - point1[k]!) ** 2;
      if (sum > 16 * accuracy * accuracy) far = true;
    }
    if (far) {
      for (let k = 0; k < 6; k++) out[w + k] = out[r + k]!;
      w += 6;
    }
  }
  out.length = w;
}

/** Clips one pair of pieces, with the overlap check when the budget runs out. */
function solvePair(work: Work, sa: number, alo: number, ahi: number, sb: number, blo: number, bhi: number): void {
  const { ctx } = work;
  const key = sa * work.segmentsB + sb;
  const known = work.overlaps.get(key);
  if (known) return;
  const from = ctx.out.length;
  ctx.budget = PAIR_BUDGET;
  if (clipPair(ctx, sa, alo, ahi, sb, blo, bhi)) return;
  ctx.out.length = from;
  let overlap: SegmentOverlap | null | undefined = known;
  if (overlap === undefined) {
    overlap = segmentOverlap(ctx.a, sa, ctx.b, sb, work.accuracy) ?? null;
    work.overlaps.set(key, overlap);
  }
  if (overlap) return;
  ctx.budget = LARGE_BUDGET;
  clipPair(ctx, sa, alo, ahi, sb, blo, bhi);
}

/**
 * A loop inside segment s on [lo, hi]: none if the hodograph's control vectors all lie strictly on one side of some
 * direction (then the piece is monotone along it); else the two halves are clipped against each other (their shared
 * point excluded) and each half is searched in turn.
 */
function solveLoop(work: Work, s: number, lo: number, hi: number, depth: number): void {
  if (depth > LOOP_DEPTH) return;
  const data = work.ctx.a;
  const d = data.dimension;
  pieceBezier(data, s, lo, hi, point1);
  for (let dir = 0; dir < 4; dir++) {
    // Directions tried: the chord B3 − B0, then each control vector B_{i+1} − B_i.
    let ok = true;
    for (let i = 0; i < 3 && ok; i++) {
      let dot = 0;
      for (let k = 0; k < d; k++) {
        const w = dir === 0 ? point1[3 * d + k]! - point1[k]! : point1[dir * d + k]! - point1[(dir - 1) * d + k]!;
        dot += w * (point1[(i + 1) * d + k]! - point1[i * d + k]!);
      }
      ok = dot > 0;
    }
    if (ok) return;
  }
  const m = 0.5 * (lo + hi);
  const from = work.ctx.out.length;
  solvePair(work, s, lo, m, s, m, hi);
  dropCorner(work, from, s, m);
  solveLoop(work, s, lo, m, depth + 1);
  solveLoop(work, s, m, hi, depth + 1);
}

/** Handles one candidate pair of pieces p (of a) and q (of b) from the tree walk. */
function piecePair(work: Work, p: number, q: number): void {
  const { ctx } = work;
  const ha = hierarchyOf(ctx.a);
  const hb = hierarchyOf(ctx.b);
  const sa = ha.pieceSegment[p]!;
  const alo = ha.pieceT0[p]!;
  const ahi = ha.pieceT1[p]!;
  const sb = hb.pieceSegment[q]!;
  const blo = hb.pieceT0[q]!;
  const bhi = hb.pieceT1[q]!;
  if (!work.self) {
    solvePair(work, sa, alo, ahi, sb, blo, bhi);
    return;
  }
  if (p === q) {
    solveLoop(work, sa, alo, ahi, 0);
    return;
  }
  const from = ctx.out.length;
  solvePair(work, sa, alo, ahi, sb, blo, bhi);
  // Consecutive pieces share an end point: that trivial meeting is not a self-intersection.
  const data = ctx.a;
  const segments = segmentCountOf(data);
  const follows = (s1: number, t1: number, s2: number, t0: number): boolean =>
    (s1 === s2 && t1 === t0) ||
    (t1 === 1 && t0 === 0 && (s1 + 1 < segments || data.closed) && s2 === nextIndex(s1, segments));
  if (follows(sa, ahi, sb, blo)) dropCorner(work, from, sb, blo);
  if (follows(sb, bhi, sa, alo)) dropCorner(work, from, sa, alo);
}

/** Walks the two box trees against each other and hands every pair of pieces whose boxes meet to `piecePair`. */
function walk(work: Work): void {
  const { ctx } = work;
  const d = ctx.a.dimension;
  const w = 2 * d;
  const ha = hierarchyOf(ctx.a);
  const hb = hierarchyOf(ctx.b);
  const ta = ha.tree;
  const tb = hb.tree;
  const gap = ctx.reach;
  const meet = (ba: Float64Array, oa: number, bb: Float64Array, ob: number): boolean => {
    for (let k = 0; k < d; k++) {
      if (ba[oa + k]! - gap > bb[ob + d + k]! || bb[ob + k]! - gap > ba[oa + d + k]!) return false;
    }
    return true;
  };
  const stack: number[] = [0, 0];
  while (stack.length) {
    const y = stack.pop()!;
    const x = stack.pop()!;
    if (!meet(ta.nodeBox, w * x, tb.nodeBox, w * y)) continue;
    const same = work.self && x === y;
    const leafA = ta.nodeLeft[x]! < 0;
    const leafB = tb.nodeLeft[y]! < 0;
    if (leafA && leafB) {
      for (let p = ta.nodeStart[x]!; p < ta.nodeEnd[x]!; p++) {
        for (let q = same ? p : tb.nodeStart[y]!; q < tb.nodeEnd[y]!; q++) {
          if (meet(ha.pieceBox, w * p, hb.pieceBox, w * q)) piecePair(work, p, q);
        }
      }
    } else if (same) {
      const l = ta.nodeLeft[x]!;
      const r = ta.nodeRight[x]!;
      stack.push(l, l, l, r, r, r);
    } else if (!leafA && (leafB || ta.nodeEnd[x]! - ta.nodeStart[x]! >= tb.nodeEnd[y]! - tb.nodeStart[y]!)) {
      stack.push(ta.nodeLeft[x]!, y, ta.nodeRight[x]!, y);
    } else {
      stack.push(x, tb.nodeLeft[y]!, x, tb.nodeRight[y]!);
    }
  }
}

/** The clusters of solutions: sorted by their start on a, chained while both parameter ranges touch or overlap. */
function clusters(out: number[]): number[][] {
  const count = out.length / 6;
  const order = Array.from({ length: count }, (_, i) => i);
  order.sort((i, j) => out[6 * i]! - out[6 * j]! || out[6 * i + 1]! - out[6 * j + 1]!);
  const groups: number[][] = [];
  // Union–find over pairs that are neighbours in a: same segment (or knot-adjacent, compared in spline parameter
  // by the caller's merge step) with overlapping or touching ranges on both curves.
  const parent = order.map((_, i) => i);
  const find = (i: number): number => {
    while (parent[i] !== i) i = parent[i] = parent[parent[i]!]!;
    return i;
  };
  for (let x = 0; x < count; x++) {
    const i = order[x]!;
    for (let y = x + 1; y < count; y++) {
      const j = order[y]!;
      if (out[6 * j] !== out[6 * i]) break;
      const wa = out[6 * i + 2]! - out[6 * i + 1]!;
      if (out[6 * j + 1]! > out[6 * i + 2]! + wa + 1e-15) break;
      if (out[6 * j + 3] !== out[6 * i + 3]) continue;
      const wb = Math.max(out[6 * i + 5]! - out[6 * i + 4]!, out[6 * j + 5]! - out[6 * j + 4]!);
      if (out[6 * j + 4]! > out[6 * i + 5]! + wb + 1e-15 || out[6 * i + 4]! > out[6 * j + 5]! + wb + 1e-15) continue;
      parent[find(j)] = find(i);
    }
  }
  const index = new Map<number, number[]>();
  for (let x = 0; x < count; x++) {
    const i = order[x]!;
    const root = find(i);
    let g = index.get(root);
    if (!g) {
      g = [];
      index.set(root, g);
      groups.push(g);
    }
    g.push(i);
  }
  return groups;
}

/** A polished cluster: its parameters, the gap |a(ua) − b(ub)| and the hull of its boxes in spline parameter. */
interface Candidate {
  ua: number;
  ub: number;
  gap: number;
  a0: number;
  a1: number;
  b0: number;
  b1: number;
}

const polished = new Float64Array(2);
let pointA = new Float64Array(3);
let pointB = new Float64Array(3);
let speed = new Float64Array(3);

/** |x(u) − y(v)| for spline data x, y (into the scratch points). */
function distanceAt(x: SplineData, u: number, y: SplineData, v: number): number {
  evaluate(x, u, 0, pointA);
  evaluate(y, v, 0, pointB);
  let sum = 0;
  for (let k = 0; k < x.dimension; k++) sum += (pointA[k]! - pointB[k]!) ** 2;
  return Math.sqrt(sum);
}

/** The spline parameter span that corresponds to `length` at u (length/|x′(u)|, or the whole domain if x′ = 0). */
function parameterSpan(x: SplineData, u: number, length: number): number {
  evaluate(x, u, 1, speed);
  let sum = 0;
  for (let k = 0; k < x.dimension; k++) sum += speed[k]! ** 2;
  const v = Math.sqrt(sum);
  return v > 0 ? length / v : x.knots[x.knots.length - 1]! - x.knots[0]!;
}

/** A closed curve's u_N is the same point as u_0: results there are reported at u_0. */
function wrapEnd(x: SplineData, u: number): number {
  return x.closed && u === x.knots[x.knots.length - 1]! ? x.knots[0]! : u;
}

/** Polishes each cluster into a candidate. */
function candidates(work: Work): Candidate[] {
  const { ctx } = work;
  const { a, b, out } = ctx;
  const list: Candidate[] = [];
  for (const group of clusters(out)) {
    let a0 = Number.POSITIVE_INFINITY;
    let a1 = Number.NEGATIVE_INFINITY;
    let b0 = Number.POSITIVE_INFINITY;
    let b1 = Number.NEGATIVE_INFINITY;
    for (const i of group) {
      a0 = Math.min(a0, out[6 * i + 1]!);
      a1 = Math.max(a1, out[6 * i + 2]!);
      b0 = Math.min(b0, out[6 * i + 4]!);
      b1 = Math.max(b1, out[6 * i + 5]!);
    }
    // The member in the middle of the cluster, by its place on a.
    const m = group[group.length >> 1]!;
    const sa = out[6 * m]!;
    const sb = out[6 * m + 3]!;
    const ta = 0.5 * (out[6 * m + 1]! + out[6 * m + 2]!);
    const tb = 0.5 * (out[6 * m + 4]! + out[6 * m + 5]!);
    polishPair(a, sa, ta, b, sb, tb, [a0, a1, b0, b1], polished);
    const ua = splineParameter(a, sa, polished[0]!);
    const ub = splineParameter(b, sb, polished[1]!);
    list.push({
      ua,
      ub,
      gap: distanceAt(a, ua, b, ub),
      a0: splineParameter(a, sa, a0),
      a1: splineParameter(a, sa, a1),
      b0: splineParameter(b, sb, b0),
      b1: splineParameter(b, sb, b1),
    });
  }
  return list;
}

/** Whether two closed ranges, each widened by its own width plus `slack`, meet. */
function rangesMeet(x0: number, x1: number, y0: number, y1: number, slack: number): boolean {
  const w = Math.max(x1 - x0, y1 - y0) + slack;
  return x0 <= y1 + w && y0 <= x1 + w;
}

/**
 * One result per intersection: candidates sorted by ua are merged with their successor when their boxes chain on both
 * curves (a touch or crossing found from both sides of a knot) or when they are the same place on both curves
 * (closer than accuracy in space, and in parameter by less than accuracy/speed on each curve). The member with the
 * smaller gap stands for the merged one.
 */
function merge(work: Work, list: Candidate[]): Candidate[] {
  const { a, b } = work.ctx;
  const acc = work.accuracy;
  list.sort((x, y) => x.ua - y.ua || x.ub - y.ub);
  const kept: Candidate[] = [];
  for (const c of list) {
    const last = kept[kept.length - 1];
    if (last) {
      const slackA = 4 * Number.EPSILON * Math.max(1, Math.abs(c.ua));
      const slackB = 4 * Number.EPSILON * Math.max(1, Math.abs(c.ub));
      const chained =
        rangesMeet(last.a0, last.a1, c.a0, c.a1, slackA) && rangesMeet(last.b0, last.b1, c.b0, c.b1, slackB);
      const near =
        distanceAt(a, last.ua, a, c.ua) <= acc &&
        Math.abs(last.ua - c.ua) <= 2 * parameterSpan(a, c.ua, acc) &&
        Math.abs(wrapEnd(b, last.ub) - wrapEnd(b, c.ub)) <= 2 * parameterSpan(b, c.ub, acc);
      if (chained || near) {
        const best = c.gap < last.gap ? c : last;
        kept[kept.length - 1] = {
          ...best,
          a0: Math.min(last.a0, c.a0),
          a1: Math.max(last.a1, c.a1),
          b0: Math.min(last.b0, c.b0),
          b1: Math.max(last.b1, c.b1),
        };
        continue;
      }
    }
    kept.push(c);
  }
  return kept;
}

/** An overlap stretch in spline parameters: a's [ua0, ua1] runs along b from ub0 to ub1. */
interface Stretch {
  ua0: number;
  ub0: number;
  ua1: number;
  ub1: number;
}

/** The overlaps found, in spline parameters, chained across knots (where one ends at the next one's start). */
function stretches(work: Work): Stretch[] {
  const { a, b } = work.ctx;
  const list: Stretch[] = [];
  for (const [key, o] of work.overlaps) {
    if (!o) continue;
    const sa = Math.floor(key / work.segmentsB);
    const sb = key - sa * work.segmentsB;
    list.push({
      ua0: splineParameter(a, sa, o.ta0),
      ub0: splineParameter(b, sb, o.tb0),
      ua1: splineParameter(a, sa, o.ta1),
      ub1: splineParameter(b, sb, o.tb1),
    });
  }
  list.sort((x, y) => x.ua0 - y.ua0);
  const chained: Stretch[] = [];
  for (const s of list) {
    const last = chained[chained.length - 1];
    if (
      last &&
      distanceAt(a, last.ua1, a, s.ua0) <= work.accuracy &&
      distanceAt(b, last.ub1, b, s.ub0) <= work.accuracy &&
      s.ua0 - last.ua1 <= 2 * parameterSpan(a, s.ua0, work.accuracy)
    ) {
      last.ua1 = s.ua1;
      last.ub1 = s.ub1;
    } else chained.push({ ...s });
  }
  return chained;
}

/** Whether a point result at (ua, ub) lies on an overlap stretch (within accuracy of it, in parameter terms). */
function onStretch(work: Work, s: Stretch, ua: number, ub: number): boolean {
  const { a, b } = work.ctx;
  const da = parameterSpan(a, ua, 2 * work.accuracy);
  const db = parameterSpan(b, ub, 2 * work.accuracy);
  return ua >= s.ua0 - da && ua <= s.ua1 + da && ub >= Math.min(s.ub0, s.ub1) - db && ub <= Math.max(s.ub0, s.ub1) + db;
}

/**
 * The intersections of spline data `a` and `b` (or of `a` with itself when `b` is undefined), to the absolute
 * `accuracy` (raised to the floor `ACCURACY_FLOOR`·M, M the coordinates' magnitude, below which doubles cannot
 * resolve the curves). Pure: reads the data, returns new results, sorted by ua. See the module comment for the method
 * and `intersections` for the contract.
 */
export function intersectData(a: SplineData, b: SplineData | undefined, accuracy: number): Intersection[] {
  const self = b === undefined;
  const other = b ?? a;
  const d = a.dimension;
  const acc = Math.max(accuracy, ACCURACY_FLOOR * Math.max(magnitudeOf(a), magnitudeOf(other)));
  const padA = segmentPads(a, segmentCountOf(a));
  const ctx: ClipContext = {
    a,
    b: other,
    padA,
    padB: self ? padA : segmentPads(other, segmentCountOf(other)),
    reach: d > 2 ? acc : 0,
    stop: 0.5 * acc,
    out: [],
    budget: 0,
  };
  const work: Work = { ctx, self, accuracy: acc, overlaps: new Map(), segmentsB: segmentCountOf(other) };
  if (pointA.length < d) {
    pointA = new Float64Array(d);
    pointB = new Float64Array(d);
    speed = new Float64Array(d);
  }
  walk(work);
  const overlaps = stretches(work);
  const results: Intersection[] = [];
  for (const c of merge(work, candidates(work))) {
    let { ua, ub } = c;
    if (self && ub < ua) [ua, ub] = [ub, ua];
    if (overlaps.some((s) => onStretch(work, s, c.ua, c.ub))) continue;
    const reachA = Math.max(2 * (c.a1 - c.a0), parameterSpan(a, c.ua, 4 * acc));
    const reachB = Math.max(2 * (c.b1 - c.b0), parameterSpan(other, c.ub, 4 * acc));
    const kind = classify(a, c.ua, other, c.ub, reachA, reachB);
    ua = wrapEnd(a, ua);
    ub = wrapEnd(other, ub);
    results.push({ ua, ub, point: evaluate(a, ua, 0, new Float64Array(d)), kind });
  }
  for (const s of overlaps) {
    results.push({ ua: s.ua0, ub: s.ub0, point: evaluate(a, s.ua0, 0, new Float64Array(d)), kind: 'overlap-start' });
    results.push({ ua: s.ua1, ub: s.ub1, point: evaluate(a, s.ua1, 0, new Float64Array(d)), kind: 'overlap-end' });
  }
  results.sort((x, y) => x.ua - y.ua || x.ub - y.ub);
  return results;
}
