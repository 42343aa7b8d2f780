/**
 * Tangent modes of vector keyframe tracks: from keys (t_i, x_i) and each key's mode to in/out tangents
 * d(value)/d(time). Notation: h_i = t_{i+1} − t_i, chord slope δ_i = (x_{i+1} − x_i)/h_i, per coordinate.
 *
 * - `'auto'`: non-uniform Catmull–Rom, m_i = (h_i·δ_{i−1} + h_{i−1}·δ_i)/(h_{i−1} + h_i) (docs/formulas.md F5), computed by
 *   `catmullRomTangents`.
 * - `'auto-clamped'`: the Catmull–Rom tangent, set to 0 where δ_{i−1}·δ_i ≤ 0 (a local extremum or a plateau) and
 *   otherwise limited to |m_i| ≤ 3·min(|δ_{i−1}|, |δ_i|). Both end tangents of a segment then lie in the box
 *   0 ≤ m/δ ≤ 3, which is inside the Fritsch–Carlson monotonicity region (docs/formulas.md F13), so every cubic segment
 *   between two such keys (or `'flat'`/`'linear'` keys, whose tangents 0 and δ are in the box too) is monotone and
 *   stays between its two key values. This is Blender's AUTO_CLAMPED rule (handles never pass a neighbour's value,
 *   F17; Unity ClampedAuto is the same idea).
 * - `'smooth'`: the C2 spline in time (F11): for every smooth key, x″(t_i⁻) = x″(t_i⁺). When all keys are smooth and
 *   all segments cubic this is `naturalTangents` (SciPy `CubicSpline`). Mixed modes: keys of other modes are pinned
 *   (their tangents are known and move to the right-hand side), and a smooth key whose segment on one side is not a
 *   cubic Hermite (`'linear'`/`'step'` interpolation, or a `'weighted'` neighbour) takes x″ = 0 on its cubic side,
 *   which is C2 across a linear segment. One tridiagonal solve (`math/tridiagonal.ts`) covers the whole track.
 * - `'linear'`: in_i = δ_{i−1}, out_i = δ_i (Blender VECTOR; the end keys use their one chord for both).
 * - `'flat'`: 0. `'free'`, `'broken'`: the given tangents. `'weighted'`: the given tangents, else the `'auto'` ones.
 *
 * End keys follow the wrap mode of their side, so the track is C1 across the boundary where the wrap allows it:
 * | wrap        | auto, weighted | auto-clamped              | smooth (all keys smooth) |
 * | clamp       | natural (F11)  | flat (Blender's ease)     | natural                  |
 * | linear      | natural        | natural, then boxed       | natural                  |
 * | ping-pong   | 0              | 0                         | 0 (clamped)              |
 * | loop, cycle-offset | cyclic  | cyclic, then boxed        | periodic (both sides)    |
 * "Cyclic" treats the keys as one period P = t_{n−1} − t_0 of a track offset by D = x_{n−1} − x_0 per cycle: key 0's
 * previous neighbour is (t_{n−2} − P, x_{n−2} − D) and key n−1's next one is (t_1 + P, x_1 + D). For `'smooth'` this
 * is the periodic spline of x_i − D·(t_i − t_0)/P plus the slope D/P (a linear ramp is reproduced exactly), so
 * cycle-offset tracks are C2 across every cycle and loops are C2 when x_{n−1} = x_0 (C1 in velocity otherwise).
 * Mixed smooth tracks use natural ends on cyclic sides.
 * @module
 */
import { solveTridiagonal } from '../math/tridiagonal.ts';
import { catmullRomTangents } from '../tangents/catmull-rom.ts';
import { naturalTangents } from '../tangents/natural.ts';
import type { TangentProblem } from '../tangents/types.ts';
import { type ParsedTrack, TANGENT_MODES, type WrapMode } from './track-options.ts';

const AUTO = TANGENT_MODES.indexOf('auto');
const CLAMPED = TANGENT_MODES.indexOf('auto-clamped');
const SMOOTH = TANGENT_MODES.indexOf('smooth');
const LINEAR = TANGENT_MODES.indexOf('linear');
const FLAT = TANGENT_MODES.indexOf('flat');
const FREE = TANGENT_MODES.indexOf('free');
const BROKEN = TANGENT_MODES.indexOf('broken');
const WEIGHTED = TANGENT_MODES.indexOf('weighted');

/** Whether a wrap mode repeats the keys (so end tangents see the neighbours of the next or previous cycle). */
export function isCyclic(mode: WrapMode): boolean {
  return mode === 'loop' || mode === 'cycle-offset';
}

/** Resolved tangents of a track: `count·dimension` values each, d(value)/d(time). */
export interface ResolvedTangents {
  readonly inTangents: Float64Array;
  readonly outTangents: Float64Array;
}

/**
 * Catmull–Rom tangents of all keys with wrap-aware ends: cyclic sides get a phantom neighbour from the adjacent
 * cycle; other sides the natural end rule of `catmullRomTangents`.
 */
function catmullRomInTime(p: ParsedTrack): Float64Array {
  const { count: n, dimension: d, times, values, wrap } = p;
  const padStart = isCyclic(wrap.before) ? 1 : 0;
  const padEnd = isCyclic(wrap.after) ? 1 : 0;
  const m = n + padStart + padEnd;
  const points = new Float64Array(m * d);
  const knots = new Float64Array(m);
  const period = times[n - 1]! - times[0]!;
  points.set(values, padStart * d);
  knots.set(times, padStart);
  if (padStart) knots[0] = times[n - 2]! - period;
  if (padEnd) knots[m - 1] = times[1]! + period;
  for (let k = 0; k < d; k++) {
    const offset = values[(n - 1) * d + k]! - values[k]!;
    if (padStart) points[k] = values[(n - 2) * d + k]! - offset;
    if (padEnd) points[(m - 1) * d + k] = values[d + k]! + offset;
  }
  const problem: TangentProblem = { dimension: d, count: m, points, knots, closed: false, ends: { kind: 'natural' } };
  return catmullRomTangents(problem).outTangents.slice(padStart * d, (padStart + n) * d);
}

/** Limits `m` to the no-overshoot box of its chords: 0 if they change sign, else |m| ≤ 3·min(|δ₀|, |δ₁|). */
function boxed(m: number, before: number, after: number): number {
  if (!(before * after > 0)) return 0;
  const limit = 3 * Math.min(Math.abs(before), Math.abs(after));
  if (after > 0) return m < 0 ? 0 : Math.min(m, limit);
  return m > 0 ? 0 : Math.max(m, -limit);
}

/** The auto-clamped tangent of key i, coordinate k, from its Catmull–Rom tangent `cr`. */
function autoClamped(p: ParsedTrack, i: number, k: number, cr: number): number {
  const { count: n, dimension: d, times, values, wrap } = p;
  const slope = (a: number) => (values[(a + 1) * d + k]! - values[a * d + k]!) / (times[a + 1]! - times[a]!);
  if (i > 0 && i < n - 1) return boxed(cr, slope(i - 1), slope(i));
  const side = i === 0 ? wrap.before : wrap.after;
  if (side === 'clamp' || side === 'ping-pong') return 0;
  const inner = i === 0 ? slope(0) : slope(n - 2);
  // Cyclic: the chord across the seam is the other end's chord (the keys repeat, offset by D, which cancels).
  const outer = side === 'linear' ? inner : i === 0 ? slope(n - 2) : slope(0);
  return boxed(cr, outer, inner);
}

/**
 * Resolves every key's tangents from its mode (module header). Vector tracks only; rotations use
 * `quaternion.ts`.
 * @returns new arrays of `count·dimension` tangents in value units per second.
 */
export function resolveVectorTangents(p: ParsedTrack): ResolvedTangents {
  const { count: n, dimension: d, times, values, modes, givenIn, givenOut, wrap } = p;
  const inT = new Float64Array(n * d);
  const outT = new Float64Array(n * d);
  const needsAuto = n > 1 && modes.some((m) => m !== LINEAR && m !== FLAT && m !== FREE && m !== BROKEN);
  const cr = needsAuto ? catmullRomInTime(p) : new Float64Array(n * d);
  for (let i = 0; i < n; i++) {
    const mode = modes[i]!;
    const endSide = i === 0 ? wrap.before : i === n - 1 ? wrap.after : null;
    for (let k = 0; k < d; k++) {
      const j = i * d + k;
      let a = 0;
      let b = 0;
      if (mode === AUTO || (mode === WEIGHTED && !givenIn && !givenOut)) {
        a = b = endSide === 'ping-pong' ? 0 : cr[j]!;
      } else if (mode === CLAMPED) {
        a = b = n > 1 ? autoClamped(p, i, k, cr[j]!) : 0;
      } else if (mode === LINEAR && n > 1) {
        const before = i > 0 ? i - 1 : 0;
        const after = i < n - 1 ? i : n - 2;
        a = (values[(before + 1) * d + k]! - values[before * d + k]!) / (times[before + 1]! - times[before]!);
        b = (values[(after + 1) * d + k]! - values[after * d + k]!) / (times[after + 1]! - times[after]!);
      } else if (mode === FREE || mode === BROKEN || mode === WEIGHTED) {
        a = (givenIn ?? givenOut)![j]!;
        b = (givenOut ?? givenIn)![j]!;
      }
      inT[j] = a;
      outT[j] = b;
    }
  }
  if (modes.includes(SMOOTH)) solveSmooth(p, inT, outT, cr);
  return { inTangents: inT, outTangents: outT };
}

/** Whether segment s is a plain cubic Hermite (hermite interpolation, neither end weighted). */
function isCubic(p: ParsedTrack, s: number): boolean {
  return p.interpolation[s] === 0 && p.modes[s] !== WEIGHTED && p.modes[s + 1] !== WEIGHTED;
}

/** Writes the C2 tangents of the `'smooth'` keys (module header), keeping the others. */
function solveSmooth(p: ParsedTrack, inT: Float64Array, outT: Float64Array, cr: Float64Array): void {
  const { count: n, dimension: d, times, values, modes, wrap } = p;
  if (n < 2) return;
  let allSmooth = true;
  for (let i = 0; i < n; i++) if (modes[i] !== SMOOTH || (i < n - 1 && !isCubic(p, i))) allSmooth = false;
  if (allSmooth && isCyclic(wrap.before) && isCyclic(wrap.after)) {
    periodicSmooth(p, inT, outT);
    return;
  }
  const pingStart = wrap.before === 'ping-pong';
  const pingEnd = wrap.after === 'ping-pong';
  if (allSmooth && pingStart === pingEnd) {
    const ends = pingStart
      ? { kind: 'clamped' as const, start: new Float64Array(d), end: new Float64Array(d) }
      : { kind: 'natural' as const };
    const m = naturalTangents({ dimension: d, count: n, points: values, knots: times, closed: false, ends });
    inT.set(m.inTangents);
    outT.set(m.outTangents);
    return;
  }
  const lower = new Float64Array(n);
  const diag = new Float64Array(n).fill(1);
  const upper = new Float64Array(n);
  const rhs = new Float64Array(n * d);
  for (let i = 0; i < n; i++) {
    if (modes[i] !== SMOOTH) continue;
    const left = i > 0 && isCubic(p, i - 1);
    const right = i < n - 1 && isCubic(p, i);
    const pinned = (i === 0 && pingStart) || (i === n - 1 && pingEnd);
    if (pinned || (!left && !right)) {
      // Zero for a ping-pong end; a key with no cubic neighbour segment keeps the Catmull–Rom tangent.
      for (let k = 0; k < d; k++) rhs[i * d + k] = pinned ? 0 : cr[i * d + k]!;
      continue;
    }
    const hp = left ? times[i]! - times[i - 1]! : 0;
    const hn = right ? times[i + 1]! - times[i]! : 0;
    // x″(t_i⁻)·h_{i−1}h_i/2 = x″(t_i⁺)·h_{i−1}h_i/2, or one side alone set to zero (divided by its h).
    lower[i] = left ? (right ? hn : 1) : 0;
    diag[i] = left && right ? 2 * (hp + hn) : 2;
    upper[i] = right ? (left ? hp : 1) : 0;
    for (let k = 0; k < d; k++) {
      const dp = left ? (values[i * d + k]! - values[(i - 1) * d + k]!) / hp : 0;
      const dn = right ? (values[(i + 1) * d + k]! - values[i * d + k]!) / hn : 0;
      let r = left && right ? 3 * (hn * dp + hp * dn) : 3 * (left ? dp : dn);
      if (left && modes[i - 1] !== SMOOTH) r -= lower[i]! * outT[(i - 1) * d + k]!;
      if (right && modes[i + 1] !== SMOOTH) r -= upper[i]! * inT[(i + 1) * d + k]!;
      rhs[i * d + k] = r;
    }
    if (left && modes[i - 1] !== SMOOTH) lower[i] = 0;
    if (right && modes[i + 1] !== SMOOTH) upper[i] = 0;
  }
  const m = solveTridiagonal(new Float64Array(n * d), lower, diag, upper, rhs, d);
  for (let i = 0; i < n; i++) {
    if (modes[i] !== SMOOTH) continue;
    for (let k = 0; k < d; k++) inT[i * d + k] = outT[i * d + k] = m[i * d + k]!;
  }
}

/** The periodic C2 tangents of an all-smooth cyclic track: the periodic spline of the de-ramped keys, plus D/P. */
function periodicSmooth(p: ParsedTrack, inT: Float64Array, outT: Float64Array): void {
  const { count: n, dimension: d, times, values } = p;
  const period = times[n - 1]! - times[0]!;
  const ramp = new Float64Array(d);
  for (let k = 0; k < d; k++) ramp[k] = (values[(n - 1) * d + k]! - values[k]!) / period;
  let m: Float64Array;
  if (n === 2) {
    m = new Float64Array(2 * d);
  } else {
    const points = new Float64Array((n - 1) * d);
    for (let i = 0; i < n - 1; i++) {
      for (let k = 0; k < d; k++) points[i * d + k] = values[i * d + k]! - ramp[k]! * (times[i]! - times[0]!);
    }
    const problem: TangentProblem = {
      dimension: d,
      count: n - 1,
      points,
      knots: times,
      closed: true,
      ends: { kind: 'default' },
    };
    m = naturalTangents(problem).outTangents;
  }
  for (let i = 0; i < n; i++) {
    const src = i === n - 1 ? 0 : i;
    for (let k = 0; k < d; k++) inT[i * d + k] = outT[i * d + k] = m[src * d + k]! + ramp[k]!;
  }
}
