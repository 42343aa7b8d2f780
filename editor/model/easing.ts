/**
 * Easings as cubic-bezier.com users know them: the CSS keywords (CSS Easing Functions Level 1 §2.2.1, exact), the
 * common back and elastic easings (easings.net's formulas) as library tracks with their error against the formula
 * computed here, one segment of a channel as an easing on [0, 1] (for `cubic-bezier()`), a channel as an easing
 * function, and the undoable edit that puts a preset on a channel. Pure functions of the model.
 * @module
 */
import { cubicBezierTrack, KeyframeTrack, type TrackWrap, toCSSCubicBezier } from 'hermite';
import type { Edit } from './commands.ts';
import { buildTrack, CLAMP, makeKey, THIRD } from './track.ts';
import type { Channel, Content, TrackKey } from './types.ts';

/** An easing x ∈ [0, 1] ↦ progress. */
export type EasingFn = (x: number) => number;

/** A preset: a library track on [0, 1] (values 0 → 1), and, for the approximations, the formula it stands for. */
export interface EasingPreset {
  readonly id: string;
  readonly label: string;
  readonly track: KeyframeTrack;
  /** The formula a back/elastic preset approximates (null for the CSS keywords, which are exact). */
  readonly exact: EasingFn | null;
  /** max |track − exact| over [0, 1], computed by {@link maxEasingError}; 0 for the CSS keywords. */
  readonly maxError: number;
}

const C1 = 1.70158; // easings.net's overshoot constant (10 % overshoot)
const C2 = C1 * 1.525;
const C3 = C1 + 1;
const C4 = (2 * Math.PI) / 3;
const LN2 = Math.LN2;

const easeOutBack: EasingFn = (x) => 1 + C3 * (x - 1) ** 3 + C1 * (x - 1) ** 2;
const easeInBack: EasingFn = (x) => C3 * x ** 3 - C1 * x ** 2;
const easeInOutBack: EasingFn = (x) =>
  x < 0.5 ? ((2 * x) ** 2 * ((C2 + 1) * 2 * x - C2)) / 2 : ((2 * x - 2) ** 2 * ((C2 + 1) * (x * 2 - 2) + C2) + 2) / 2;
const easeOutElastic: EasingFn = (x) => (x <= 0 ? 0 : x >= 1 ? 1 : 2 ** (-10 * x) * Math.sin((10 * x - 0.75) * C4) + 1);
/** d/dx of easeOutElastic inside (0, 1). */
const easeOutElasticSlope: EasingFn = (x) => {
  const th = (10 * x - 0.75) * C4;
  return 2 ** (-10 * x) * (-10 * LN2 * Math.sin(th) + 10 * C4 * Math.cos(th));
};
const easeInElastic: EasingFn = (x) => 1 - easeOutElastic(1 - x);

/** Slopes of the back formulas: easeOutBack′(0) = easeInBack′(1) = 3·c3 − 2·c1; easeInOutBack′(½) = c2 + 3. */
const BACK_END_SLOPE = 3 * C3 - 2 * C1;

/**
 * A Hermite track through (x, f(x)) with the given slopes dy/dx (one slope per key); at x = 0 and 1 the values are
 * 0 and 1, which the formulas give up to rounding (easeInBack(1) = c3 − c1 rounds to 1 − 2⁻⁵³).
 */
function hermiteThrough(xs: readonly number[], f: EasingFn, slopes: readonly number[]): KeyframeTrack {
  return new KeyframeTrack({
    times: xs,
    values: xs.map((x) => (x === 0 ? 0 : x === 1 ? 1 : f(x))),
    inTangents: slopes,
    outTangents: slopes,
    tangentMode: 'free',
  });
}

/**
 * easeOutElastic as a Hermite track: keys where its sine is at a zero or an extremum and halfway between,
 * x = 0.0375·k (k = 0…26), and x = 1, each with the formula's value and slope (slope 0 at x = 1, where the formula
 * jumps by 2⁻¹¹ to 1).
 */
function elasticOutTrack(): KeyframeTrack {
  const xs = Array.from({ length: 27 }, (_, k) => 0.0375 * k);
  xs.push(1);
  return hermiteThrough(
    xs,
    easeOutElastic,
    xs.map((x) => (x >= 1 ? 0 : easeOutElasticSlope(x))),
  );
}

/** The same track mirrored: x ↦ 1 − f(1 − x). */
function mirrored(track: KeyframeTrack): KeyframeTrack {
  const n = track.keyCount;
  const idx = Array.from({ length: n }, (_, i) => n - 1 - i);
  return new KeyframeTrack({
    times: idx.map((j) => 1 - track.times[j]!),
    values: idx.map((j) => 1 - track.valueScalar(track.times[j]!)),
    inTangents: idx.map((j) => track.outTangent(j)[0]!),
    outTangents: idx.map((j) => track.inTangent(j)[0]!),
    tangentMode: 'broken',
  });
}

/**
 * max |track(x) − f(x)| over x ∈ [0, 1]: the largest of 4,001 equally spaced samples, refined by a golden-section
 * search on the two intervals beside it (the error is smooth between keys, so this finds the local maximum the
 * grid brackets; a narrower peak between grid points could be missed, hence the dense grid).
 */
export function maxEasingError(track: KeyframeTrack, f: EasingFn): number {
  const e = (x: number) => Math.abs(track.valueScalar(x) - f(x));
  const n = 4000;
  let best = 0;
  let at = 0;
  for (let i = 0; i <= n; i++) {
    const v = e(i / n);
    if (v > best) {
      best = v;
      at = i;
    }
  }
  let a = Math.max(0, (at - 1) / n);
  let b = Math.min(1, (at + 1) / n);
  const g = (Math.sqrt(5) - 1) / 2;
  for (let k = 0; k < 60; k++) {
    const c = b - g * (b - a);
    const d = a + g * (b - a);
    if (e(c) > e(d)) b = d;
    else a = c;
  }
  return Math.max(best, e((a + b) / 2));
}

function preset(id: string, label: string, track: KeyframeTrack, exact: EasingFn | null = null): EasingPreset {
  return { id, label, track, exact, maxError: exact ? maxEasingError(track, exact) : 0 };
}

/**
 * The presets: `linear` and the four CSS keywords with the spec's exact control points; the back easings as
 * easings.net's `cubic-bezier()` approximations and as exact Hermite keys (the formulas are cubics); the elastic ones
 * as 28-key Hermite tracks. Built once, on first use.
 */
export const easingPresets = (() => {
  let list: readonly EasingPreset[] | null = null;
  return (): readonly EasingPreset[] => {
    list ??= [
      preset('linear', 'linear', cubicBezierTrack(0, 0, 1, 1)),
      preset('ease', 'ease', cubicBezierTrack(0.25, 0.1, 0.25, 1)),
      preset('ease-in', 'ease-in', cubicBezierTrack(0.42, 0, 1, 1)),
      preset('ease-out', 'ease-out', cubicBezierTrack(0, 0, 0.58, 1)),
      preset('ease-in-out', 'ease-in-out', cubicBezierTrack(0.42, 0, 0.58, 1)),
      // easings.net's cubic-bezier() approximations of the back formulas, as users know them.
      preset('back-in', 'easeInBack (easings.net)', cubicBezierTrack(0.36, 0, 0.66, -0.56), easeInBack),
      preset('back-out', 'easeOutBack (easings.net)', cubicBezierTrack(0.34, 1.56, 0.64, 1), easeOutBack),
      preset('back-in-out', 'easeInOutBack (easings.net)', cubicBezierTrack(0.68, -0.6, 0.32, 1.6), easeInOutBack),
      // The back formulas are cubics in x (easeInOutBack one per half), so Hermite keys with their slopes are exact.
      preset(
        'back-in-exact',
        'easeInBack (exact)',
        hermiteThrough([0, 1], easeInBack, [0, BACK_END_SLOPE]),
        easeInBack,
      ),
      preset(
        'back-out-exact',
        'easeOutBack (exact)',
        hermiteThrough([0, 1], easeOutBack, [BACK_END_SLOPE, 0]),
        easeOutBack,
      ),
      preset(
        'back-in-out-exact',
        'easeInOutBack (exact)',
        hermiteThrough([0, 0.5, 1], easeInOutBack, [0, C2 + 3, 0]),
        easeInOutBack,
      ),
      preset('elastic-out', 'easeOutElastic', elasticOutTrack(), easeOutElastic),
      preset('elastic-in', 'easeInElastic', mirrored(elasticOutTrack()), easeInElastic),
    ];
    return list;
  };
})();

/** A preset by id, or undefined. */
export function easingPreset(id: string): EasingPreset | undefined {
  return easingPresets().find((p) => p.id === id);
}

/**
 * The segment of a channel that starts at key i as an easing on [0, 1]: time and value scaled to 0…1 (slopes
 * scaled by Δt/Δv, weights kept), and its `cubic-bezier()` (null for a step segment). Null when there is no such
 * segment or its values do not change (a flat segment has no easing).
 */
export function segmentEasing(
  keys: readonly TrackKey[],
  i: number,
  wrap: TrackWrap = CLAMP,
): { track: KeyframeTrack; css: string | null } | null {
  const track = buildTrack(keys, wrap);
  const a = keys[i];
  const b = keys[i + 1];
  if (!track || !a || !b || a.v === b.v) return null;
  const dt = b.t - a.t;
  const dv = b.v - a.v;
  const s0 = (track.outTangent(i)[0]! * dt) / dv;
  const s1 = (track.inTangent(i + 1)[0]! * dt) / dv;
  const seg = new KeyframeTrack({
    times: [0, 1],
    values: [0, 1],
    inTangents: [s0, s1],
    outTangents: [s0, s1],
    outWeights: [track.weights(i)[1], THIRD],
    inWeights: [THIRD, track.weights(i + 1)[0]],
    tangentMode: 'weighted',
    interpolation: [a.interp, 'hermite'],
  });
  return { track: seg, css: toCSSCubicBezier(seg) };
}

/** A channel as an easing: x ∈ [0, 1] over its keys' span, the value scaled so the first key is 0 and the last 1. */
export function channelEasing(keys: readonly TrackKey[], wrap: TrackWrap = CLAMP): EasingFn | null {
  const track = buildTrack(keys, wrap);
  if (!track) return null;
  const t0 = keys[0]!.t;
  const span = keys.at(-1)!.t - t0;
  const v0 = keys[0]!.v;
  const dv = keys.at(-1)!.v - v0 || 1;
  return (x) => (track.valueScalar(t0 + x * span) - v0) / dv;
}

/**
 * The keys of a preset on a channel: its keys mapped onto [t0, t1] × [v0, v1] (slopes scaled by Δv/Δt), each
 * `weighted` when the preset's weights are not ⅓, else `free` (one slope) or `broken` (two).
 */
export function presetKeys(p: EasingPreset, t0: number, t1: number, v0: number, v1: number): TrackKey[] {
  const tr = p.track;
  const scale = (v1 - v0) / (t1 - t0);
  return Array.from({ length: tr.keyCount }, (_, i): TrackKey => {
    const [inW, outW] = tr.weights(i);
    const inS = tr.inTangent(i)[0]! * scale;
    const outS = tr.outTangent(i)[0]! * scale;
    const base = makeKey(t0 + tr.times[i]! * (t1 - t0), v0 + tr.valueScalar(tr.times[i]!) * (v1 - v0));
    const mode = inW !== THIRD || outW !== THIRD ? 'weighted' : inS === outS ? 'free' : 'broken';
    return { ...base, mode, inS, outS, inW, outW };
  });
}

/**
 * The edit that replaces a channel's keys by a preset over the same span: from its first key to its last (time and
 * value; 0 → 1 over 0…2 s with fewer than two keys, and 0 → 1 when the ends have one value).
 */
export function applyPreset(c: Content, channel: Channel, p: EasingPreset): Edit {
  const keys = c.doc.animation[channel];
  const two = keys.length >= 2;
  const t0 = two ? keys[0]!.t : 0;
  const t1 = two ? keys.at(-1)!.t : 2;
  const v0 = two ? keys[0]!.v : 0;
  let v1 = two ? keys.at(-1)!.v : 1;
  if (v0 === v1) v1 = v0 + 1;
  const animation = { ...c.doc.animation, [channel]: presetKeys(p, t0, t1, v0, v1) };
  return { content: { doc: { ...c.doc, animation }, selection: null }, label: `${channel}: easing ${p.label}` };
}
