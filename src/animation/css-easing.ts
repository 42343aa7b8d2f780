/**
 * CSS easing export of a 1-D track read as an easing function on [0, 1]: time x ∈ [0, 1] ↦ value (the track's own
 * wrap modes apply where x lies outside its keys).
 *
 * `linear()` (CSS Easing Functions Level 2 §2.1): a polyline through stops (input %, output). {@link cssLinearStops}
 * places stops on the curve, greedily: from each stop a, the next stop is the farthest b (by bisection, to 2⁻⁴⁰ of the
 * run) whose chord error max_{x∈[a,b]} |f(x) − chord(x)| is at most the tolerance. That error is computed exactly,
 * not sampled: on each smooth piece of f (between the images of key times, `wrap.ts`) the extrema of f − chord are
 * where f′ equals the chord slope, a quadratic in the segment parameter (in t = τ/h for Hermite segments, where the
 * condition is x′(t) = slope·h on the engine's power form, in u for weighted ones, where it is Y′(u) = slope·h·X′(u)), solved in closed form (`math/poly-roots.ts`), plus the piece
 * ends. So the returned `maxError` is a proof (up to rounding of the cubic's evaluation, ~1e-15 relative), and it is
 * re-verified after the stops are rounded to the decimals written. Jumps (step segments, loop seams) become two stops
 * at the same input; exactly at that input CSS takes the later stop, which may differ from the track's value for that
 * one instant (a loop's last key holds the last value), so the bound holds everywhere except at jump inputs. At
 * x = 0 and x = 1 the easing takes the limits from inside [0, 1] (a loop that completes a cycle at 1 ends on its last
 * value). The greedy placement is optimal (fewest stops among polylines with vertices on the curve)
 * wherever a sub-chord is never worse than a chord containing it, e.g. on convex or concave stretches; across
 * inflections it is not guaranteed optimal. Stop count grows like tolerance^(−1/2).
 *
 * `cubic-bezier()` export and import are in `cubic-bezier.ts`.
 * @module
 */

import { describe, finiteNumber, knownKeys } from '../base/validate.ts';
import { solveQuadratic } from '../math/poly-roots.ts';
import { KeyframeTrack, trackData } from './keyframe-track.ts';
import { createCursor, evaluateSegment, locateSegment, type TrackData } from './track-eval.ts';
import { type WrapLocation, wrapTime } from './wrap.ts';

/** The default `linear()` tolerance in output units: 1/1000 of a 0 → 1 easing, under a pixel of a 1000-px move. */
export const DEFAULT_EASING_TOLERANCE = 1e-3;

/** The most smooth pieces (images of key times in [0, 1]) an export considers; more means the track repeats too often. */
export const MAX_EASING_PIECES = 100_000;

/** The most `linear()` stops an export writes; a tolerance that needs more is rejected. */
export const MAX_EASING_STOPS = 10_000;

/** Values that differ by no more than this (relative to 1 + |value|) at a breakpoint are not a jump. */
const JUMP_TOLERANCE = 1e-12;

/** One stop of a `linear()` easing. */
export interface EasingStop {
  /** Input progress in [0, 1] (written as a percentage). */
  readonly input: number;
  /** Output value. */
  readonly output: number;
}

/** The result of {@link cssLinearStops}. */
export interface CSSLinearEasing {
  /** The CSS text, e.g. `linear(0, 0.5 40%, 1)`. */
  readonly css: string;
  /** The stops as written (rounded). */
  readonly stops: readonly EasingStop[];
  /** The exact maximum of |track(x) − polyline(x)| over [0, 1] for the rounded stops, ≤ tolerance. */
  readonly maxError: number;
}

interface Piece {
  x0: number;
  x1: number;
  /** -1: a line a + b·(x − x0); otherwise the segment index. */
  segment: number;
  a: number;
  b: number;
  /** Segment pieces: base time = mid + sigma·(x − xm). */
  xm: number;
  mid: number;
  sigma: number;
  offset: number;
}

const scratch = new Float64Array(1);
const roots = new Float64Array(2);

/** The data of a 1-D vector track. @throws TypeError for a non-track, RangeError for another kind or dimension. */
export function checkEasingTrack(track: unknown): TrackData {
  if (!(track instanceof KeyframeTrack)) throw new TypeError(`track must be a KeyframeTrack, got ${describe(track)}`);
  const data = trackData(track);
  if (data.dimension !== 1 || data.kind !== 'vector') {
    throw new RangeError(`a CSS easing needs a 1-D vector track, got a ${data.dimension}-D ${data.kind} track`);
  }
  return data;
}

/** Every x in [0, 1] where the track may not be smooth: images of the key times under the wrap modes, plus 0 and 1. */
function breakpoints(data: TrackData): number[] {
  const { times, count: n } = data;
  const t0 = times[0]!;
  const t1 = times[n - 1]!;
  const period = t1 - t0;
  const xs = [0, 1];
  const add = (x: number) => {
    if (x > 0 && x < 1) xs.push(x);
    if (xs.length > MAX_EASING_PIECES) {
      throw new RangeError(
        `the track repeats too often on [0, 1]: more than MAX_EASING_PIECES = ${MAX_EASING_PIECES} pieces`,
      );
    }
  };
  for (let i = 0; i < n; i++) add(times[i]!);
  for (const [mode, dir] of [[data.wrap.before, -1] as const, [data.wrap.after, 1] as const]) {
    if (!(period > 0) || mode === 'clamp' || mode === 'linear') continue;
    for (let c = dir; ; c += dir) {
      const lo = t0 + c * period;
      if (lo > 1 || lo + period < 0) break;
      for (let i = 0; i < n; i++) {
        add(mode === 'ping-pong' && c % 2 !== 0 ? lo + (t1 - times[i]!) : times[i]! + c * period);
      }
    }
  }
  xs.sort((a, b) => a - b);
  return xs.filter((x, i) => i === 0 || x > xs[i - 1]!);
}

function buildPieces(data: TrackData): Piece[] {
  const xs = breakpoints(data);
  const loc: WrapLocation = { how: 0, time: 0, sign: 1, cycles: 0, delta: 0 };
  const cursor = createCursor();
  const { times, values, count: n } = data;
  const pieces: Piece[] = [];
  for (let i = 0; i + 1 < xs.length; i++) {
    const x0 = xs[i]!;
    const x1 = xs[i + 1]!;
    const xm = 0.5 * (x0 + x1);
    wrapTime(loc, times[0]!, times[n - 1]!, data.wrap.before, data.wrap.after, xm);
    const piece: Piece = { x0, x1, segment: -1, a: 0, b: 0, xm, mid: loc.time, sigma: loc.sign, offset: 0 };
    const atStart = loc.time === times[0];
    if (loc.how === 1 || n === 1) {
      piece.a = (atStart ? data.startValue : data.endValue)[0]!;
    } else if (loc.how === 2) {
      const v = atStart ? data.startValue : data.endValue;
      const w = atStart ? data.startVelocity : data.endVelocity;
      piece.b = w[0]!;
      piece.a = v[0]! + (x0 - loc.time) * piece.b;
    } else {
      const s = locateSegment(data, cursor, loc.time);
      piece.offset = loc.cycles * data.cycleOffset[0]!;
      if (data.interpolation[s] === 2) piece.a = values[s]! + piece.offset;
      else piece.segment = s;
    }
    pieces.push(piece);
  }
  return pieces;
}

function baseTime(data: TrackData, p: Piece, x: number): number {
  const t = p.mid + p.sigma * (x - p.xm);
  return Math.min(data.times[p.segment + 1]!, Math.max(data.times[p.segment]!, t));
}

function pieceValue(data: TrackData, p: Piece, x: number): number {
  if (p.segment < 0) return p.a + p.b * (x - p.x0);
  evaluateSegment(data, p.segment, baseTime(data, p, x), 0, scratch);
  return scratch[0]! + p.offset;
}

/** Calls `visit(x)` for each x in (lo, hi) where the piece's slope equals `slope` (module header). */
function criticalPoints(data: TrackData, p: Piece, slope: number, lo: number, hi: number, visit: (x: number) => void) {
  if (p.segment < 0) return;
  const s = p.segment;
  const { times, values } = data;
  const ts = times[s]!;
  const h = times[s + 1]! - ts;
  const target = p.sigma * slope;
  const toX = (t: number) => p.xm + p.sigma * (t - p.mid);
  if (data.segmentKind[s] === 1) {
    const wo = data.outWeights[s]!;
    const wi = data.inWeights[s + 1]!;
    const y0 = values[s]!;
    const y3 = values[s + 1]!;
    const y1 = y0 + h * data.outTangents[s]! * wo;
    const y2 = y3 - h * data.inTangents[s + 1]! * wi;
    const cx1 = 3 * wo;
    const cx2 = 3 * (1 - wi) - 6 * wo;
    const cx3 = 3 * wo + 3 * wi - 2;
    const k = target * h;
    const count = solveQuadratic(
      roots,
      3 * (y1 - y0) - k * cx1,
      2 * (3 * (y2 - 2 * y1 + y0)) - 2 * k * cx2,
      3 * (y3 - 3 * y2 + 3 * y1 - y0) - 3 * k * cx3,
    );
    for (let r = 0; r < count; r++) {
      const u = roots[r]!;
      if (!(u > 0 && u < 1)) continue;
      const x = toX(ts + h * (((cx3 * u + cx2) * u + cx1) * u));
      if (x > lo && x < hi) visit(x);
    }
    return;
  }
  if (data.interpolation[s] === 1) {
    // A line, f′ = δ: f − chord has no interior extremum; when δ equals the slope exactly the equation is 0 = 0,
    // whose single root τ = 0 is a piece end.
    const count = solveQuadratic(roots, (values[s + 1]! - values[s]!) / h - target, 0, 0);
    for (let r = 0; r < count; r++) {
      const x = toX(ts + roots[r]!);
      if (x > lo && x < hi) visit(x);
    }
    return;
  }
  // Hermite: the engine's power form in t = τ/h, dx/dt = c1 + 2c2·t + 3c3·t² = slope·h.
  const c = data.spline.coefficients;
  const o = 4 * s;
  const count = solveQuadratic(roots, c[o + 1]! - target * h, 2 * c[o + 2]!, 3 * c[o + 3]!);
  for (let r = 0; r < count; r++) {
    const x = toX(ts + h * roots[r]!);
    if (x > lo && x < hi) visit(x);
  }
}

/** The first piece index whose x1 > x. */
function pieceIndex(pieces: Piece[], x: number): number {
  let lo = 0;
  let hi = pieces.length - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (pieces[mid]!.x1 > x) hi = mid;
    else lo = mid + 1;
  }
  return lo;
}

/** The exact max |f − chord| over [a, b] for the chord (a, ya) → (b, yb). */
function chordError(data: TrackData, pieces: Piece[], a: number, ya: number, b: number, yb: number): number {
  if (!(b > a)) return Math.abs(ya - yb);
  const slope = (yb - ya) / (b - a);
  let worst = 0;
  const check = (p: Piece, x: number) => {
    worst = Math.max(worst, Math.abs(pieceValue(data, p, x) - (ya + slope * (x - a))));
  };
  for (let i = pieceIndex(pieces, a); i < pieces.length && pieces[i]!.x0 < b; i++) {
    const p = pieces[i]!;
    const lo = Math.max(a, p.x0);
    const hi = Math.min(b, p.x1);
    check(p, lo);
    check(p, hi);
    criticalPoints(data, p, slope, lo, hi, (x) => check(p, x));
  }
  return worst;
}

/** `x` with at most `decimals` decimals, trailing zeros removed, never an exponent or `-0`. */
export const formatNumber = (x: number, decimals: number): string => {
  const s = x
    .toFixed(decimals)
    .replace(/(\.\d*?)0+$/, '$1')
    .replace(/\.$/, '');
  return s === '-0' ? '0' : s;
};

/**
 * The `linear()` easing of a 1-D track on [0, 1] within `tolerance` (module header: greedy stops on the curve,
 * exact error, verified after rounding).
 * @param options.tolerance max |track − polyline| in value units, > 0; default {@link DEFAULT_EASING_TOLERANCE}.
 * @throws TypeError for a non-track; RangeError for a track that is not 1-D, a tolerance ≤ 0, more than
 *   {@link MAX_EASING_STOPS} stops or {@link MAX_EASING_PIECES} pieces, or a track too steep to meet the tolerance
 *   with chords 2⁻⁴⁰ wide (a vertical weighted tangent).
 * @example
 * ```ts
 * const ease = new KeyframeTrack({ times: [0, 1], values: [0, 1], tangentMode: 'flat' }); // smoothstep
 * cssLinearStops(ease, { tolerance: 0.01 }).css; // "linear(0, 0.0…, …, 1)"
 * ```
 */
export function cssLinearStops(track: KeyframeTrack, options: { readonly tolerance?: number } = {}): CSSLinearEasing {
  const data = checkEasingTrack(track);
  knownKeys(options, 'options', ['tolerance']);
  const tolerance =
    options.tolerance === undefined ? DEFAULT_EASING_TOLERANCE : finiteNumber(options.tolerance, 'options.tolerance');
  if (!(tolerance > 0)) throw new RangeError(`options.tolerance must be > 0, got ${describe(tolerance)}`);
  const pieces = buildPieces(data);
  const goal = tolerance * (1 - 1 / 64);
  const raw: EasingStop[] = [];
  let start = 0;
  const leftValue = (i: number) => pieceValue(data, pieces[i]!, pieces[i]!.x1);
  for (let i = 0; i < pieces.length; i++) {
    const last = i === pieces.length - 1;
    const jump =
      !last &&
      Math.abs(leftValue(i) - pieceValue(data, pieces[i + 1]!, pieces[i]!.x1)) >
        JUMP_TOLERANCE * (1 + Math.abs(leftValue(i)));
    if (!last && !jump) continue;
    greedyRun(data, pieces, start, i, goal, raw);
    start = i + 1;
  }
  for (let decimals = Math.max(4, Math.ceil(-Math.log10(tolerance)) + 2); ; decimals += 2) {
    const stops = raw.map((s) => ({
      input: Number(formatNumber(s.input * 100, decimals)) / 100,
      output: Number(formatNumber(s.output, decimals)),
    }));
    let maxError = 0;
    for (let j = 0; j + 1 < stops.length; j++) {
      const p = stops[j]!;
      const q = stops[j + 1]!;
      if (q.input > p.input)
        maxError = Math.max(maxError, chordError(data, pieces, p.input, p.output, q.input, q.output));
    }
    if (!(maxError <= tolerance) && decimals >= 16) {
      throw new RangeError(`linear() stops rounded to 16 decimals miss the tolerance ${tolerance} (error ${maxError})`);
    }
    if (maxError <= tolerance) {
      const text = stops.map((s, j) => {
        const out = formatNumber(s.output, decimals);
        const implied = (j === 0 && s.input === 0) || (j === stops.length - 1 && s.input === 1);
        return implied ? out : `${out} ${formatNumber(s.input * 100, decimals)}%`;
      });
      return { css: `linear(${text.join(', ')})`, stops, maxError };
    }
  }
}

/**
 * The CSS `linear()` text of a 1-D track on [0, 1] within `tolerance`: `cssLinearStops(track, options).css`.
 * @example
 * ```ts
 * element.style.transitionTimingFunction = toCSSLinear(bounceTrack, { tolerance: 0.002 });
 * ```
 */
export function toCSSLinear(track: KeyframeTrack, options: { readonly tolerance?: number } = {}): string {
  return cssLinearStops(track, options).css;
}

/** Greedy stops on the continuous run of pieces first … last, appended to `out`. */
function greedyRun(data: TrackData, pieces: Piece[], first: number, last: number, goal: number, out: EasingStop[]) {
  const r0 = pieces[first]!.x0;
  const r1 = pieces[last]!.x1;
  const valueAt = (x: number) =>
    x >= r1 ? pieceValue(data, pieces[last]!, r1) : pieceValue(data, pieces[pieceIndex(pieces, x)]!, x);
  let a = r0;
  let ya = pieceValue(data, pieces[first]!, r0);
  out.push({ input: a, output: ya });
  const resolution = (r1 - r0) * 2 ** -40;
  while (a < r1) {
    let b = r1;
    if (chordError(data, pieces, a, ya, r1, valueAt(r1)) > goal) {
      let lo = a;
      let hi = r1;
      while (hi - lo > resolution) {
        const mid = 0.5 * (lo + hi);
        if (chordError(data, pieces, a, ya, mid, valueAt(mid)) <= goal) lo = mid;
        else hi = mid;
      }
      if (!(lo > a)) {
        throw new RangeError(
          `linear() cannot meet the tolerance near input ${a}: the track is too steep there (e.g. a vertical weighted tangent)`,
        );
      }
      b = lo;
    }
    const yb = valueAt(b);
    out.push({ input: b, output: yb });
    if (out.length > MAX_EASING_STOPS) {
      throw new RangeError(`the tolerance needs more than MAX_EASING_STOPS = ${MAX_EASING_STOPS} linear() stops`);
    }
    a = b;
    ya = yb;
  }
}
