/**
 * Stroke outlines (docs/approximation.md §5): the closed boundary of the area a pen of width w covers along a planar
 * spline, as SVG strokes it (SVG 2 §13.5 "Stroke shape"), each boundary piece within tolerance of its exact curve.
 * @module
 */
import { describe, finiteNumber, oneOf } from '../base/validate.ts';
import { checkPlanar } from '../core/path-sink.ts';
import type { SplineData } from '../core/spline-data.ts';
import { appendArc } from './arc.ts';
import { CubicList, cubicsToSplineData } from './cubic-list.ts';
import { checkTolerance, coordinateScale, offsetRuns, sameDirection } from './offset.ts';

/** Line joins, as SVG `stroke-linejoin` (miter falls back to bevel past the miter limit, as SVG's `miter`). */
export const STROKE_JOINS = ['miter', 'round', 'bevel'] as const;
/** Line caps, as SVG `stroke-linecap`. */
export const STROKE_CAPS = ['butt', 'round', 'square'] as const;
/** SVG's default `stroke-miterlimit`. */
export const DEFAULT_MITER_LIMIT = 4;

/** Stroke options; `join` defaults to 'miter', `cap` to 'butt', `miterLimit` to 4 (≥ 1), as in SVG. */
export interface StrokeOptions {
  width: number;
  join?: (typeof STROKE_JOINS)[number];
  cap?: (typeof STROKE_CAPS)[number];
  miterLimit?: number;
  tolerance: number;
}

type Vec = [number, number];

interface Style {
  h: number;
  join: (typeof STROKE_JOINS)[number];
  cap: (typeof STROKE_CAPS)[number];
  miterLimit: number;
  tol: number;
}

/** Appends a line unless it has zero length. */
function line(list: CubicList, a: Vec, b: Vec): void {
  if (a[0] !== b[0] || a[1] !== b[1]) list.line(a[0], a[1], b[0], b[1]);
}

/**
 * Joins the boundary from X (travel direction tx) to Y (direction ty) around pivot P, which lies right of travel
 * (both traversals of the outline keep it there). A right turn is the outer side: the join style; a left turn is the
 * inner side: X → P → Y (covered by the stroke under 'nonzero').
 */
function join(list: CubicList, p: Vec, x: Vec, tx: Vec, y: Vec, ty: Vec, st: Style): void {
  const cross = tx[0] * ty[1] - tx[1] * ty[0];
  const dot = tx[0] * ty[0] + tx[1] * ty[1];
  if (cross > 0 && dot > -1 + 1e-12) {
    line(list, x, p);
    line(list, p, y);
    return;
  }
  if (st.join === 'round') {
    const a0 = Math.atan2(x[1] - p[1], x[0] - p[0]);
    let a1 = Math.atan2(y[1] - p[1], y[0] - p[0]);
    while (a1 > a0) a1 -= 2 * Math.PI; // clockwise (a right turn)
    if (a0 - a1 > 1e-15) appendArc(list, p[0], p[1], st.h, a0, a1, st.tol, x, y);
    return;
  }
  if (st.join === 'miter') {
    // SVG: miter length / stroke width = 1/sin(φ/2), φ the angle between the segments (π − the turn).
    const turn = Math.atan2(Math.abs(cross), dot);
    const ratio = 1 / Math.sin((Math.PI - turn) / 2);
    if (ratio <= st.miterLimit) {
      // M = X + a·tx with (M − Y) × ty = 0.
      const a = ((y[0] - x[0]) * ty[1] - (y[1] - x[1]) * ty[0]) / cross;
      const m: Vec = [x[0] + a * tx[0], x[1] + a * tx[1]];
      line(list, x, m);
      line(list, m, y);
      return;
    }
  }
  line(list, x, y);
}

/** The cap at an end E with outward direction u, from X = E + h·J·(−u)… to Y (the other side). */
function cap(list: CubicList, e: Vec, u: Vec, x: Vec, y: Vec, st: Style): void {
  if (st.cap === 'butt') line(list, x, y);
  else if (st.cap === 'square') {
    const xs: Vec = [x[0] + st.h * u[0], x[1] + st.h * u[1]];
    const ys: Vec = [y[0] + st.h * u[0], y[1] + st.h * u[1]];
    line(list, x, xs);
    line(list, xs, ys);
    line(list, ys, y);
  } else {
    const a0 = Math.atan2(x[1] - e[1], x[0] - e[0]);
    appendArc(list, e[0], e[1], st.h, a0, a0 - Math.PI, st.tol, x, y);
  }
}

function startOf(list: CubicList, c: number): Vec {
  return [list.data[c * 8]!, list.data[c * 8 + 1]!];
}
function endOf(list: CubicList, c: number): Vec {
  return [list.data[c * 8 + 2]!, list.data[c * 8 + 3]!];
}
function dirOf(v: Vec): Vec {
  const l = Math.hypot(v[0], v[1]);
  return [v[0] / l, v[1] / l];
}

/** Appends cubics [a, b) of `from` reversed (end to start, tangents negated). */
function appendReversed(out: CubicList, from: CubicList, a: number, b: number): void {
  const d = from.data;
  for (let c = b - 1; c >= a; c--) {
    const o = c * 8;
    out.push([d[o + 2]!, d[o + 3]!, d[o]!, d[o + 1]!, -d[o + 6]!, -d[o + 7]!, -d[o + 4]!, -d[o + 5]!]);
  }
}

/**
 * The outline of a stroke of `width` along a planar spline, as closed spline data (fill rule 'nonzero'): an open
 * spline gives one closed outline (left side, end cap, right side reversed, start cap), a closed one gives two (the
 * left side and the right side reversed, no caps). Joins are made where the offset's normal jumps (G0 knots, and
 * zeros of p′ that reverse the direction inside a segment). Every boundary piece is within `tolerance` of its exact
 * curve (offsets by `offset`'s certificate, arcs by `appendArc`'s, lines exact).
 * @throws RangeError for width ≤ 0 or not finite, miterLimit < 1, an unknown join or cap, a bad tolerance.
 */
export function strokeOutlineData(data: SplineData, options: StrokeOptions): SplineData[] {
  checkPlanar(data, 'strokeOutline');
  const opts = (options ?? {}) as StrokeOptions;
  const width = finiteNumber(opts.width, 'width');
  if (!(width > 0)) throw new RangeError(`width must be > 0, got ${describe(width)}`);
  const miterLimit = finiteNumber(opts.miterLimit ?? DEFAULT_MITER_LIMIT, 'miterLimit');
  if (!(miterLimit >= 1)) throw new RangeError(`miterLimit must be ≥ 1, got ${describe(miterLimit)}`);
  const st: Style = {
    h: width / 2,
    join: oneOf(opts.join ?? 'miter', 'join', STROKE_JOINS),
    cap: oneOf(opts.cap ?? 'butt', 'cap', STROKE_CAPS),
    miterLimit,
    tol: checkTolerance(opts.tolerance, coordinateScale(data) + width),
  };
  const left = offsetRuns(data, st.h, st.tol);
  const right = offsetRuns(data, -st.h, st.tol);
  if (left.runs.length === 0 || left.runs.length !== right.runs.length) {
    throw new RangeError('strokeOutline: the spline has no direction anywhere (all its segments are points)');
  }
  const { runs, jumps } = left;
  const out = new CubicList();
  const side = (o: typeof left, from: CubicList, reversed: boolean, closed: boolean) => {
    const rs = o.runs;
    const n = rs.length;
    const order = reversed ? rs.map((_, k) => n - 1 - k) : rs.map((_, k) => k);
    for (let idx = 0; idx < n; idx++) {
      const r = order[idx]!;
      if (reversed) appendReversed(out, from, rs[r]![0], rs[r]![1]);
      else for (let c = rs[r]![0]; c < rs[r]![1]; c++) out.push(from.data, c * 8);
      // The join after this run (towards the next one in traversal order).
      const hasNext = idx + 1 < n;
      if (!hasNext && !closed) break;
      const jump = reversed ? (hasNext ? jumps[r - 1] : closure) : hasNext ? jumps[r] : closure;
      if (!jump) continue;
      const nextRun = order[(idx + 1) % n]!;
      const x: Vec = [out.lastX(), out.lastY()];
      const y = reversed ? endOf(from, rs[nextRun]![1] - 1) : startOf(from, rs[nextRun]![0]);
      const tx = reversed ? neg(jump.uOut) : jump.uIn;
      const ty = reversed ? neg(jump.uIn) : jump.uOut;
      join(out, jump.pivot, x, tx, y, ty, st);
    }
  };
  let closure: { pivot: Vec; uIn: Vec; uOut: Vec } | null = null;
  if (data.closed) {
    const f = left.firstDir!;
    const l = left.lastDir!;
    const p0: Vec = [data.points[0]!, data.points[1]!];
    if (!sameDirection(f, l)) closure = { pivot: p0, uIn: l, uOut: f };
    // Smooth closure with several runs: the last run continues into the first (no join between them).
    side(left, left.list, false, true);
    const outer = cubicsToSplineData(out, [[0, out.count]], true);
    out.count = 0;
    side(right, right.list, true, true);
    return [outer, cubicsToSplineData(out, [[0, out.count]], true)];
  }
  side(left, left.list, false, false);
  const last = runs[runs.length - 1]!;
  const e = endOf(left.list, last[1] - 1);
  const rEnd = endOf(right.list, right.runs[right.runs.length - 1]![1] - 1);
  const pe: Vec = [(e[0] + rEnd[0]) / 2, (e[1] + rEnd[1]) / 2];
  // e − rEnd = 2h·J·u, so u = −J·(e − rEnd)/|e − rEnd|.
  const v = dirOf([e[0] - rEnd[0], e[1] - rEnd[1]]);
  cap(out, pe, [v[1], -v[0]], e, rEnd, st);
  side(right, right.list, true, false);
  const s = startOf(right.list, right.runs[0]![0]);
  const ls = startOf(left.list, runs[0]![0]);
  const ps: Vec = [(s[0] + ls[0]) / 2, (s[1] + ls[1]) / 2];
  // ls − s = 2h·J·u (u the start direction), and the cap points along −u = J·(ls − s)/|ls − s|.
  const w = dirOf([ls[0] - s[0], ls[1] - s[1]]);
  cap(out, ps, [-w[1], w[0]], s, ls, st);
  return [cubicsToSplineData(out, [[0, out.count]], true)];
}

function neg(v: Vec): Vec {
  return [-v[0], -v[1]];
}
