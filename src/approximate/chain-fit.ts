/**
 * Greedy fitting of a chain of G1-joined cubics to a target made of pieces τ ∈ [k, k + 1], k = 0 … m − 1 (the edges
 * of a polyline, the segments of a spline), with the knots of the result at piece ends (docs/approximation.md §3).
 * From knot i, the farthest j for which one fitted cubic over [i, j] passes `certify` is found by galloping and
 * bisection; its end direction is the next cubic's start direction, so the chain is G1 at every knot it keeps.
 * @module
 */
import { describe } from '../base/validate.ts';
import { type Cubic, certify, type Target } from './certify.ts';
import type { CubicList } from './cubic-list.ts';
import { fitCubic } from './fit-cubic.ts';

/** A target of unit pieces that can also hand out fitting samples. */
export interface ChainTarget extends Target {
  /** Number of pieces m (τ runs over [0, m]). */
  readonly pieces: number;
  /** Samples per piece for fitting (interior points of a piece, at τ = k + j/(n + 1)). */
  readonly samplesPerPiece: number;
  /** When given, the fixed unit tangent direction at every knot k (the kept knots keep the target's directions). */
  directionAt?(k: number): [number, number];
  /** When given, piece k itself as a cubic (the fallback for a piece no fit passes; distance 0). */
  exactPiece?(k: number): Cubic;
}

/** The most samples one fit uses (longer spans take every r-th). */
const MAX_FIT_SAMPLES = 256;

const at = new Float64Array(2);

interface Trial {
  cubic: Cubic;
  bound: number;
}

function tryFit(
  target: ChainTarget,
  i: number,
  j: number,
  dir0: readonly [number, number] | null,
  dir1: readonly [number, number] | null,
  tol: number,
  breaks: Float64Array,
): Trial | null {
  const a: Cubic = new Float64Array(8);
  target.point(i, at);
  a[0] = at[0]!;
  a[1] = at[1]!;
  target.point(j, at);
  a[2] = at[0]!;
  a[3] = at[1]!;
  // At least 6 samples, so that short spans are not under-determined.
  const per = Math.max(target.samplesPerPiece + 1, Math.ceil(7 / (j - i)));
  const total = (j - i) * per - 1;
  const stride = Math.max(1, Math.ceil(total / MAX_FIT_SAMPLES));
  const n = Math.floor(total / stride);
  const q = new Float64Array(2 * n);
  const s = new Float64Array(n);
  let length = 0;
  let px = a[0]!;
  let py = a[1]!;
  for (let k = 0; k < n; k++) {
    target.point(i + ((k + 1) * stride) / per, at);
    q[2 * k] = at[0]!;
    q[2 * k + 1] = at[1]!;
    length += Math.hypot(at[0]! - px, at[1]! - py);
    s[k] = length;
    px = at[0]!;
    py = at[1]!;
  }
  length += Math.hypot(a[2]! - px, a[3]! - py);
  for (let k = 0; k < n; k++) s[k] = length > 0 ? s[k]! / length : (k + 1) / (n + 1);
  // Start: the chord as tangent (a free end is then refined by the fit).
  const cx = a[2]! - a[0]!;
  const cy = a[3]! - a[1]!;
  const chord = Math.hypot(cx, cy);
  const l0 = dir0 ? chord : 1;
  a[4] = dir0 ? l0 * dir0[0] : cx;
  a[5] = dir0 ? l0 * dir0[1] : cy;
  a[6] = dir1 ? chord * dir1[0] : cx;
  a[7] = dir1 ? chord * dir1[1] : cy;
  const estimate = n > 0 ? fitCubic(a, q, s, n, dir0, dir1) : 0;
  if (!(estimate <= tol)) return null;
  const nb = j - i - 1;
  for (let k = 0; k < nb; k++) breaks[k] = i + 1 + k;
  const bound = certify(a, target, i, j, breaks.subarray(0, nb), tol);
  return bound <= tol ? { cubic: a, bound } : null;
}

/** A cubic over one piece that always certifies: the chord with tangents of length ≤ 27·tol/16 in the given directions. */
function safeCubic(
  target: ChainTarget,
  i: number,
  dir0: readonly [number, number] | null,
  dir1: readonly [number, number] | null,
  tol: number,
): Trial | null {
  if (target.exactPiece) return { cubic: target.exactPiece(i), bound: 0 };
  const a: Cubic = new Float64Array(8);
  target.point(i, at);
  a[0] = at[0]!;
  a[1] = at[1]!;
  target.point(i + 1, at);
  a[2] = at[0]!;
  a[3] = at[1]!;
  const cx = a[2]! - a[0]!;
  const cy = a[3]! - a[1]!;
  const chord = Math.hypot(cx, cy);
  // |H10|, |H11| ≤ 4/27: tangents of length L move the curve off the chord by ≤ 8L/27 ≤ tol/2.
  const len = Math.min(chord, (27 * tol) / 16);
  const d0 = dir0 ?? (chord > 0 ? [cx / chord, cy / chord] : [1, 0]);
  a[4] = len * d0[0];
  a[5] = len * d0[1];
  const d1 = dir1 ?? (chord > 0 ? [cx / chord, cy / chord] : [1, 0]);
  a[6] = len * d1[0];
  a[7] = len * d1[1];
  const bound = certify(a, target, i, i + 1, [], tol);
  return bound <= tol ? { cubic: a, bound } : null;
}

/** The unit direction of the end tangent of `a` (its chord when the tangent vanishes). */
function endDirection(a: Cubic): [number, number] {
  let x = a[6]!;
  let y = a[7]!;
  let len = Math.hypot(x, y);
  if (!(len > 0)) {
    x = a[2]! - a[0]!;
    y = a[3]! - a[1]!;
    len = Math.hypot(x, y) || 1;
  }
  return [x / len, y / len];
}

/**
 * Fits the whole target [0, m] by a chain of certified cubics appended to `list`. `startDir`/`endDir`: fixed unit
 * directions at τ = 0 and τ = m, or null for free ones. Returns the largest certified bound.
 * @throws RangeError when even a single piece cannot be certified (rounding limit).
 */
export function fitChain(
  target: ChainTarget,
  tol: number,
  startDir: readonly [number, number] | null,
  endDir: readonly [number, number] | null,
  list: CubicList,
): number {
  const m = target.pieces;
  const breaks = new Float64Array(m);
  let worst = 0;
  let i = 0;
  let dir = startDir;
  while (i < m) {
    const fixed = target.directionAt ? (k: number) => target.directionAt!(k) : null;
    const start = fixed ? fixed(i) : dir;
    const last = (j: number) => (fixed ? fixed(j) : j === m ? endDir : null);
    const good0 =
      tryFit(target, i, i + 1, start, last(i + 1), tol, breaks) ?? safeCubic(target, i, start, last(i + 1), tol);
    if (!good0) throw new RangeError(`cannot certify the tolerance ${describe(tol)} at piece ${i} (rounding limit)`);
    let good = good0;
    let goodJ = i + 1;
    let badJ = m + 1;
    let step = 1;
    while (goodJ < m) {
      const j = Math.min(m, goodJ + step);
      const trial = tryFit(target, i, j, start, last(j), tol, breaks);
      if (!trial) {
        badJ = j;
        break;
      }
      good = trial;
      goodJ = j;
      step *= 2;
    }
    while (badJ - goodJ > 1) {
      const j = (goodJ + badJ) >> 1;
      const trial = tryFit(target, i, j, start, last(j), tol, breaks);
      if (trial) {
        good = trial;
        goodJ = j;
      } else badJ = j;
    }
    list.push(good.cubic);
    worst = Math.max(worst, good.bound);
    dir = endDirection(good.cubic);
    i = goodJ;
  }
  return worst;
}
