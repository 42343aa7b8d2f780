/**
 * Simplification: fewer cubics within tolerance of a planar spline, its G0 corners, ends and closure kept, proven by
 * `certify` (docs/approximation.md §4).
 * @module
 */
import { nextIndex } from '../base/cyclic.ts';
import { classifyJoin } from '../core/continuity.ts';
import { checkPlanar } from '../core/path-sink.ts';
import { type SplineData, segmentCountOf } from '../core/spline-data.ts';
import type { Cubic, Target } from './certify.ts';
import { type ChainTarget, fitChain } from './chain-fit.ts';
import { CubicList, cubicsToSplineData } from './cubic-list.ts';
import { checkTolerance, coordinateScale } from './offset.ts';

/** Segments `from` … `from + pieces − 1` (cyclic) of a spline as a target, τ − k the local t of piece k. */
class SplineTarget implements Target, ChainTarget {
  readonly samplesPerPiece = 4;
  constructor(
    readonly data: SplineData,
    readonly from: number,
    readonly pieces: number,
  ) {}

  #segment(k: number): number {
    return (this.from + k) % segmentCountOf(this.data);
  }

  #split(tau: number): [number, number] {
    const k = Math.min(this.pieces - 1, Math.max(0, Math.floor(tau)));
    return [k, tau - k];
  }

  point(tau: number, out: Float64Array): void {
    const [k, t] = this.#split(tau);
    const c = this.data.coefficients;
    const o = this.#segment(k) * 8;
    if (t === 1) {
      const p = this.data.points;
      const next = nextIndex(this.#segment(k), this.data.count);
      out[0] = p[2 * next]!;
      out[1] = p[2 * next + 1]!;
      return;
    }
    out[0] = c[o]! + t * (c[o + 1]! + t * (c[o + 2]! + t * c[o + 3]!));
    out[1] = c[o + 4]! + t * (c[o + 5]! + t * (c[o + 6]! + t * c[o + 7]!));
  }

  foot(qx: number, qy: number, guess: number, lo: number, hi: number): number {
    const k = Math.min(this.pieces - 1, Math.max(0, Math.floor(lo)));
    const c = this.data.coefficients;
    const o = this.#segment(k) * 8;
    let t = Math.min(hi, Math.max(lo, guess)) - k;
    for (let it = 0; it < 6; it++) {
      const x = c[o]! + t * (c[o + 1]! + t * (c[o + 2]! + t * c[o + 3]!)) - qx;
      const y = c[o + 4]! + t * (c[o + 5]! + t * (c[o + 6]! + t * c[o + 7]!)) - qy;
      const dx = c[o + 1]! + t * (2 * c[o + 2]! + 3 * t * c[o + 3]!);
      const dy = c[o + 5]! + t * (2 * c[o + 6]! + 3 * t * c[o + 7]!);
      const ddx = 2 * c[o + 2]! + 6 * t * c[o + 3]!;
      const ddy = 2 * c[o + 6]! + 6 * t * c[o + 7]!;
      const h = dx * dx + dy * dy + x * ddx + y * ddy;
      const step = (x * dx + y * dy) / (h > 0 ? h : dx * dx + dy * dy || 1);
      const next = Math.min(hi - k, Math.max(lo - k, t - step));
      if (!Number.isFinite(next) || Math.abs(next - t) <= 1e-15) break;
      t = next;
    }
    return k + t;
  }

  /** |p″| on [a, b] inside one segment: p″ is affine in t, so its norm is largest at an end. */
  bound2(a: number, b: number): number {
    const k = Math.min(this.pieces - 1, Math.max(0, Math.floor(a)));
    const c = this.data.coefficients;
    const o = this.#segment(k) * 8;
    const at = (t: number) => Math.hypot(2 * c[o + 2]! + 6 * t * c[o + 3]!, 2 * c[o + 6]! + 6 * t * c[o + 7]!);
    return Math.max(at(a - k), at(b - k));
  }

  /** The unit tangent direction at knot k (outgoing; incoming at the last knot), from the Bézier legs when p′ = 0. */
  directionAt(k: number): [number, number] {
    const c = this.data.coefficients;
    const end = k === this.pieces;
    const o = this.#segment(end ? k - 1 : k) * 8;
    const t = end ? 1 : 0;
    for (let order = 1; order <= 3; order++) {
      // p′, then p″·(±1), then p‴: the first non-zero derivative gives the direction of travel.
      const sign = end && order === 2 ? -1 : 1;
      const x =
        order === 1
          ? c[o + 1]! + t * (2 * c[o + 2]! + 3 * t * c[o + 3]!)
          : order === 2
            ? sign * (2 * c[o + 2]! + 6 * t * c[o + 3]!)
            : 6 * c[o + 3]!;
      const y =
        order === 1
          ? c[o + 5]! + t * (2 * c[o + 6]! + 3 * t * c[o + 7]!)
          : order === 2
            ? sign * (2 * c[o + 6]! + 6 * t * c[o + 7]!)
            : 6 * c[o + 7]!;
      const len = Math.hypot(x, y);
      if (len > 0) return [x / len, y / len];
    }
    return [1, 0];
  }

  exactPiece(k: number): Cubic {
    const c = this.data.coefficients;
    const o = this.#segment(k) * 8;
    const a = new Float64Array(8);
    this.point(k, a);
    const end = new Float64Array(2);
    this.point(k + 1, end);
    a[2] = end[0]!;
    a[3] = end[1]!;
    a[4] = c[o + 1]!;
    a[5] = c[o + 5]!;
    a[6] = c[o + 1]! + 2 * c[o + 2]! + 3 * c[o + 3]!;
    a[7] = c[o + 5]! + 2 * c[o + 6]! + 3 * c[o + 7]!;
    return a;
  }
}

/**
 * The simplified spline as data: its knots are a subset of the source's knots (every G0 knot, the ends), each kept
 * knot keeps its tangent direction (so G1 joins stay G1), and each cubic is certified within `tolerance` of the
 * source piece it replaces (Hausdorff, both directions; docs/approximation.md §4). Closed stays closed.
 * @throws RangeError for a non-planar spline or a bad tolerance.
 */
export function simplifyData(data: SplineData, tolerance: number): SplineData {
  checkPlanar(data, 'simplify');
  const tol = checkTolerance(tolerance, coordinateScale(data));
  const segments = segmentCountOf(data);
  const corners: number[] = [];
  for (let i = 0; i < data.count; i++) {
    const interior = data.closed || (i > 0 && i < data.count - 1);
    if (interior && classifyJoin(data, i) === 'G0') corners.push(i);
  }
  const list = new CubicList();
  if (!data.closed) {
    const cuts = [0, ...corners, segments];
    for (let r = 0; r + 1 < cuts.length; r++) {
      fitChain(new SplineTarget(data, cuts[r]!, cuts[r + 1]! - cuts[r]!), tol, null, null, list);
    }
  } else if (corners.length === 0) {
    fitChain(new SplineTarget(data, 0, segments), tol, null, null, list);
  } else {
    for (let r = 0; r < corners.length; r++) {
      const a = corners[r]!;
      const b = r + 1 < corners.length ? corners[r + 1]! : corners[0]! + segments;
      fitChain(new SplineTarget(data, a, b - a), tol, null, null, list);
    }
  }
  return cubicsToSplineData(list, [[0, list.count]], data.closed);
}
