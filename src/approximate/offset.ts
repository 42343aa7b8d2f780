/**
 * Offset curves with a proven bound (docs/approximation.md §2): cubics within `tolerance` of the set
 * {p(t) + d·n(t)}, n the unit normal (the tangent turned +90°, left of travel in a y-up frame).
 * @module
 */
import { describe, finiteNumber } from '../base/validate.ts';
import { checkPlanar } from '../core/path-sink.ts';
import { type SplineData, segmentCountOf } from '../core/spline-data.ts';
import { polynomialRoots } from '../math/poly-roots.ts';
import { type Cubic, certify } from './certify.ts';
import { CubicList, cubicsToSplineData } from './cubic-list.ts';
import { arcGuess, fitCubic } from './fit-cubic.ts';
import { OffsetTarget } from './offset-target.ts';

/** A place where the offset has a cusp (1 − d·κ = 0): a G0 knot of the result. */
export interface OffsetCusp {
  /** Index of the result's subpath. */
  subpath: number;
  /** Knot index in that subpath. */
  knot: number;
  /** Source segment and local parameter t. */
  segment: number;
  t: number;
}

/** The offset as data: subpaths (a new one after every jump of the normal), cusps, and the certified bound. */
export interface OffsetData {
  subpaths: SplineData[];
  cusps: OffsetCusp[];
  /** Where the normal jumps (G0 knots, zeros of p′ that reverse it): the source segment and t; a subpath ends there. */
  jumps: { segment: number; t: number }[];
  /** The largest certified distance bound over all cubics (≤ tolerance). */
  bound: number;
}

/** Samples per fit (interior points of the target piece). */
const FIT_SAMPLES = 10;
/** Grid cells per piece when looking for sign changes of 1 − d·κ. */
const CUSP_GRID = 32;
/** A fit whose sample residual is above this share of the tolerance is split without certifying. */
const CERTIFY_SHARE = 0.9;
/** A zero of p′ is a point where |p′| ≤ this × the segment's derivative scale. */
const ZERO_SPEED = 1e-12;
/** Smallest piece of t that is still split; below it the offset cannot be certified in double precision. */
const MIN_PIECE = 1e-13;

/**
 * Checks a tolerance: a finite number > 0. `scale` (the largest coordinate magnitude involved) sets the floor
 * 1e-12·scale below which double precision cannot certify anything.
 */
export function checkTolerance(tolerance: unknown, scale: number): number {
  const tol = finiteNumber(tolerance, 'tolerance');
  if (!(tol > 0)) throw new RangeError(`tolerance must be > 0, got ${describe(tol)}`);
  if (tol < 1e-12 * scale) {
    throw new RangeError(`tolerance must be ≥ 1e-12 × the coordinate scale (${scale}), got ${describe(tol)}`);
  }
  return tol;
}

/** The largest |coordinate| of the spline's points and Bézier control points. */
export function coordinateScale(data: SplineData): number {
  let m = 0;
  const c = data.coefficients;
  for (let s = 0; s < segmentCountOf(data); s++) {
    for (let k = 0; k < 2; k++) {
      const o = (s * 2 + k) * 4;
      m = Math.max(
        m,
        Math.abs(c[o]!),
        Math.abs(c[o]! + c[o + 1]! / 3),
        Math.abs(c[o]! + c[o + 1]! + c[o + 2]! + c[o + 3]!),
      );
    }
  }
  return m;
}

const roots = new Float64Array(6);
const cubic: Cubic = new Float64Array(8);
const samples = new Float64Array(2 * FIT_SAMPLES);
const params = new Float64Array(FIT_SAMPLES);
const p = new Float64Array(2);
const u0 = new Float64Array(2);
const u1 = new Float64Array(2);

/** Whether two unit directions agree to 1e-9 rad (the offset is continuous across their knot). */
export function sameDirection(a: readonly [number, number], b: readonly [number, number]): boolean {
  return a[0] * b[0] + a[1] * b[1] > 0 && Math.abs(a[0] * b[1] - a[1] * b[0]) <= 1e-9;
}

/** The zeros of p′ on [0, 1] of segment coefficients c: ends and interior minima of |p′|² with |p′| ≈ 0. */
function speedZeros(c: Float64Array): number[] {
  const scale = Math.max(Math.hypot(c[1]!, c[5]!), Math.hypot(2 * c[2]!, 2 * c[6]!), Math.hypot(3 * c[3]!, 3 * c[7]!));
  const speed = (t: number) =>
    Math.hypot(c[1]! + t * (2 * c[2]! + 3 * t * c[3]!), c[5]! + t * (2 * c[6]! + 3 * t * c[7]!));
  const zeros: number[] = [];
  if (speed(0) <= ZERO_SPEED * scale) zeros.push(0);
  // (p′·p″) = Σ_k (a0 + a1 t + a2 t²)(a1 + 2 a2 t), a cubic in t.
  let q0 = 0;
  let q1 = 0;
  let q2 = 0;
  let q3 = 0;
  for (let k = 0; k < 2; k++) {
    const a0 = c[4 * k + 1]!;
    const a1 = 2 * c[4 * k + 2]!;
    const a2 = 3 * c[4 * k + 3]!;
    q0 += a0 * a1;
    q1 += a1 * a1 + 2 * a0 * a2;
    q2 += 3 * a1 * a2;
    q3 += 2 * a2 * a2;
  }
  const q = [q0, q1, q2, q3];
  const n = polynomialRoots(roots, q, 0, 1);
  for (let i = 0; i < n; i++) {
    const t = roots[i]!;
    if (t > 1e-9 && t < 1 - 1e-9 && speed(t) <= ZERO_SPEED * scale) zeros.push(t);
  }
  if (speed(1) <= ZERO_SPEED * scale) zeros.push(1);
  return zeros;
}

/** The sign changes of the target's cusp function on (a, b), refined by bisection. */
function cuspsIn(target: OffsetTarget, a: number, b: number): number[] {
  const found: number[] = [];
  const f = (t: number) => target.cuspFunction(t);
  let ta = a;
  let fa = f(a);
  for (let j = 1; j <= CUSP_GRID; j++) {
    const tb = j === CUSP_GRID ? b : a + ((b - a) * j) / CUSP_GRID;
    const fb = f(tb);
    if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
      let lo = ta;
      let hi = tb;
      let flo = fa;
      for (let it = 0; it < 60 && hi - lo > 1e-16; it++) {
        const mid = 0.5 * (lo + hi);
        const fm = f(mid);
        if (fm < 0 === flo < 0) {
          lo = mid;
          flo = fm;
        } else hi = mid;
      }
      const root = 0.5 * (lo + hi);
      if (root > a && root < b) found.push(root);
    }
    ta = tb;
    fa = fb;
  }
  return found;
}

/**
 * Approximates the offset of target piece [a, b] (no cusp inside; `sign` = sign of 1 − d·κ there) by certified
 * cubics appended to `list`; returns the largest certified bound.
 */
function approximatePiece(
  list: CubicList,
  target: OffsetTarget,
  a: number,
  b: number,
  sign: number,
  tol: number,
  cuspA: boolean,
  cuspB: boolean,
): number {
  let worst = 0;
  const work: number[] = [b, a];
  while (work.length > 0) {
    const t0 = work.pop()!;
    const t1 = work.pop()!;
    target.point(t0, p);
    cubic[0] = p[0]!;
    cubic[1] = p[1]!;
    target.point(t1, p);
    cubic[2] = p[0]!;
    cubic[3] = p[1]!;
    target.direction(t0, u0);
    target.direction(t1, u1);
    const d0: [number, number] = [sign * u0[0]!, sign * u0[1]!];
    const d1: [number, number] = [sign * u1[0]!, sign * u1[1]!];
    arcGuess(cubic, d0[0], d0[1], d1[0], d1[1]);
    let chord = 0;
    let px = cubic[0]!;
    let py = cubic[1]!;
    for (let j = 0; j < FIT_SAMPLES; j++) {
      target.point(t0 + ((t1 - t0) * (j + 1)) / (FIT_SAMPLES + 1), p);
      samples[2 * j] = p[0]!;
      samples[2 * j + 1] = p[1]!;
      chord += Math.hypot(p[0]! - px, p[1]! - py);
      params[j] = chord;
      px = p[0]!;
      py = p[1]!;
    }
    chord += Math.hypot(cubic[2]! - px, cubic[3]! - py);
    // The target's own parameter is the exact answer when d = 0 and a good start otherwise.
    for (let j = 0; j < FIT_SAMPLES; j++) params[j] = (j + 1) / (FIT_SAMPLES + 1);
    // At a cusp of the offset the tangent direction is left free: the offset there is y ∝ x^(3/2), which a cubic
    // matches with a free (short) end tangent, not with the exact direction (the knot is G0 anyway).
    const estimate = fitCubic(
      cubic,
      samples,
      params,
      FIT_SAMPLES,
      cuspA && t0 === a ? null : d0,
      cuspB && t1 === b ? null : d1,
    );
    let parts = 2;
    if (estimate <= CERTIFY_SHARE * tol) {
      const bound = certify(cubic, target, t0, t1, [], tol);
      if (bound <= tol) {
        list.push(cubic);
        if (bound > worst) worst = bound;
        continue;
      }
    } else {
      // Geometric Hermite fits converge like h⁶ (h⁵ assumed, to be safe): the parts that should pass.
      parts = Math.min(16, Math.max(2, Math.ceil((estimate / (0.5 * tol)) ** 0.2)));
    }
    if (!(t1 - t0 > MIN_PIECE)) {
      throw new RangeError(`offset: cannot certify the tolerance ${describe(tol)} near t = ${t0} (rounding limit)`);
    }
    for (let j = parts; j >= 1; j--) work.push(t0 + ((t1 - t0) * j) / parts, t0 + ((t1 - t0) * (j - 1)) / parts);
  }
  return worst;
}

/** A jump of the normal between two runs of the offset: at source point `pivot`, direction `uIn` → `uOut`. */
export interface OffsetJump {
  segment: number;
  t: number;
  pivot: [number, number];
  uIn: [number, number];
  uOut: [number, number];
}

/** The offset in raw order: cubics in `list`, runs [start, end) between jumps (jump k starts run k + 1). */
export interface OffsetRuns {
  list: CubicList;
  runs: [number, number][];
  jumps: OffsetJump[];
  cusps: OffsetCusp[];
  bound: number;
  /** For a closed spline: the directions at the start and the end (the closing knot), if any piece was made. */
  firstDir: [number, number] | null;
  lastDir: [number, number] | null;
}

/** The offset's cubics by runs (see {@link offsetData}); `tol` already checked. */
export function offsetRuns(data: SplineData, d: number, tol: number): OffsetRuns {
  const list = new CubicList();
  const runs: [number, number][] = [];
  const cusps: OffsetCusp[] = [];
  const jumps: OffsetJump[] = [];
  const segments = segmentCountOf(data);
  let runStart = 0;
  let bound = 0;
  let lastDir: [number, number] | null = null;
  let firstDir: [number, number] | null = null;
  const c = new Float64Array(8);
  const g = (target: OffsetTarget, k: number, m: number) =>
    target.g[3 * k]! + m * (target.g[3 * k + 1]! + m * target.g[3 * k + 2]!);
  for (let s = 0; s < segments; s++) {
    const base = s * 8;
    for (let j = 0; j < 8; j++) c[j] = data.coefficients[base + j]!;
    const zeros = speedZeros(c);
    const ends = [0, ...zeros.filter((z) => z > 0 && z < 1), 1];
    const target = new OffsetTarget(c, d);
    for (let e = 0; e + 1 < ends.length; e++) {
      const a = ends[e]!;
      const b = ends[e + 1]!;
      const m = 0.5 * (a + b);
      target.reset(
        zeros.filter((z) => z === a || z === b),
        m,
      );
      if (!(Math.hypot(g(target, 0, m), g(target, 1, m)) > 0)) continue; // A point segment: no direction, no offset.
      target.direction(a, u0);
      const here: [number, number] = [u0[0]!, u0[1]!];
      if (!firstDir) firstDir = here;
      if (lastDir && !sameDirection(here, lastDir)) {
        if (list.count > runStart) runs.push([runStart, list.count]);
        runStart = list.count;
        const px = c[0]! + a * (c[1]! + a * (c[2]! + a * c[3]!));
        const py = c[4]! + a * (c[5]! + a * (c[6]! + a * c[7]!));
        jumps.push({ segment: s, t: a, pivot: [px, py], uIn: lastDir, uOut: here });
      }
      const inner = cuspsIn(target, a, b);
      const cuts = [a, ...inner, b];
      for (let k = 0; k + 1 < cuts.length; k++) {
        if (k > 0) cusps.push({ subpath: runs.length, knot: list.count - runStart, segment: s, t: cuts[k]! });
        const sign = target.cuspFunction(0.5 * (cuts[k]! + cuts[k + 1]!)) >= 0 ? 1 : -1;
        const piece = approximatePiece(list, target, cuts[k]!, cuts[k + 1]!, sign, tol, k > 0, k + 2 < cuts.length);
        bound = Math.max(bound, piece);
      }
      target.direction(b, u1);
      lastDir = [u1[0]!, u1[1]!];
    }
  }
  if (list.count > runStart) runs.push([runStart, list.count]);
  return { list, runs, jumps, cusps, bound, firstDir, lastDir };
}

/**
 * The offset of a planar spline by signed `distance` d, within `tolerance` (Hausdorff, both directions, proven by
 * `certify`, docs/approximation.md §1–2) of the target set {p(t) + d·n(t)} over every segment. The result's knots are
 * the source's knots, the offset's cusps (1 − d·κ = 0, κ the library's signed curvature; reported in `cusps`) and
 * the splits the certificate needed. The normal jumps at G0 knots and where p′ = 0 reverses the direction; there the
 * current subpath ends and a new one starts (`jumps`); a closed spline without jumps gives a closed subpath, and loops
 * of the offset are kept, not trimmed. Zero-length tangents at segment ends use the limit direction (p′ divided by
 * (t − z)); point segments (no direction at all) are skipped.
 * @throws RangeError for a non-planar spline, a non-finite distance, a tolerance not > 0, below 1e-12 × the
 *   coordinate scale, or one that would give more than MAX_APPROXIMATION_SEGMENTS cubics.
 */
export function offsetData(data: SplineData, distance: number, tolerance: number): OffsetData {
  checkPlanar(data, 'offset');
  const d = finiteNumber(distance, 'distance');
  const tol = checkTolerance(tolerance, coordinateScale(data) + Math.abs(d));
  const { list, runs, jumps: raw, cusps, bound, firstDir, lastDir } = offsetRuns(data, d, tol);
  const jumps = raw.map(({ segment, t }) => ({ segment, t }));
  const subpaths: SplineData[] = [];
  if (data.closed && runs.length > 0 && firstDir && lastDir) {
    const closes = sameDirection(firstDir, lastDir);
    if (!closes) jumps.push({ segment: 0, t: 0 });
    if (closes && jumps.length === 0) {
      subpaths.push(cubicsToSplineData(list, [runs[0]!], true));
      return { subpaths, cusps, jumps, bound };
    }
    if (closes && runs.length > 1) {
      // The last run continues into the first: one open subpath across the closing knot.
      const last = runs.pop()!;
      const shift = last[1] - last[0];
      for (const cusp of cusps) {
        if (cusp.subpath === 0) cusp.knot += shift;
        else if (cusp.subpath === runs.length) cusp.subpath = 0;
      }
      subpaths.push(cubicsToSplineData(list, [last, runs[0]!], false));
      for (let r = 1; r < runs.length; r++) subpaths.push(cubicsToSplineData(list, [runs[r]!], false));
      return { subpaths, cusps, jumps, bound };
    }
  }
  for (const run of runs) subpaths.push(cubicsToSplineData(list, [run], false));
  return { subpaths, cusps, jumps, bound };
}
