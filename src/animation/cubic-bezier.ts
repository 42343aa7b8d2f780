/**
 * CSS `cubic-bezier(x1, y1, x2, y2)` (CSS Easing Functions Level 1 §2.2) and keyframe tracks, both ways: a cubic-bezier
 * easing is a Bézier in (progress, output) from (0, 0) to (1, 1), which is exactly a two-key weighted track
 * (docs/formulas.md F16) — or a Hermite one when the time handles are at ⅓ and ⅔ (F2).
 * @module
 */
import { finiteNumber, numberInRange } from '../base/validate.ts';
import { checkEasingTrack, formatNumber } from './css-easing.ts';
import { KeyframeTrack } from './keyframe-track.ts';

/** Shortest exact decimal of a double for CSS (no exponent). */
function cssNumber(x: number): string {
  if (Object.is(x, -0) || x === 0) return '0';
  const s = String(x);
  return s.includes('e') ? formatNumber(x, 20) : s;
}

/**
 * The `cubic-bezier(x1, y1, x2, y2)` of a track when it is exactly one such curve: a 1-D vector track with two keys
 * (0, 0) and (1, 1), whose one segment is Hermite (x1 = ⅓, y1 = m⁺₀/3, x2 = ⅔, y2 = 1 − m⁻₁/3; F2) or weighted
 * (x1 = w⁺₀, y1 = m⁺₀·w⁺₀, x2 = 1 − w⁻₁, y2 = 1 − m⁻₁·w⁻₁; F16) or linear (`cubic-bezier(0, 0, 1, 1)`). The
 * numbers are the shortest decimals of the doubles, so the curve is reproduced exactly. Otherwise (more keys, other
 * end values, step) null: use `cssLinearStops`.
 * @example
 * ```ts
 * toCSSCubicBezier(new KeyframeTrack({ times: [0, 1], values: [0, 1], tangentMode: 'flat' }));
 * // "cubic-bezier(0.3333333333333333, 0, 0.6666666666666666, 1)"
 * ```
 */
export function toCSSCubicBezier(track: KeyframeTrack): string | null {
  const data = checkEasingTrack(track);
  const { times, values, count, interpolation } = data;
  if (count !== 2 || times[0] !== 0 || times[1] !== 1 || values[0] !== 0 || values[1] !== 1) return null;
  let p: number[];
  if (interpolation[0] === 1) p = [0, 0, 1, 1];
  else if (interpolation[0] === 2) return null;
  else if (data.segmentKind[0] === 1) {
    const wo = data.outWeights[0]!;
    const wi = data.inWeights[1]!;
    p = [wo, data.outTangents[0]! * wo, 1 - wi, 1 - data.inTangents[1]! * wi];
  } else p = [1 / 3, data.outTangents[0]! / 3, 2 / 3, 1 - data.inTangents[1]! / 3];
  return `cubic-bezier(${p.map(cssNumber).join(', ')})`;
}

/**
 * A weighted track (keys (0, 0) and (1, 1)) equal to CSS `cubic-bezier(x1, y1, x2, y2)`: out-weight x1 and slope
 * y1/x1 at key 0, in-weight 1 − x2 and slope (1 − y2)/(1 − x2) at key 1 (F16). x1 = 0 needs y1 = 0 and x2 = 1 needs
 * y2 = 1 (a zero weight has no slope; CSS's vertical-tangent curves such as `cubic-bezier(0, 1, …)` are not functions
 * with finite slopes and are rejected).
 * @throws RangeError for x1 or x2 outside [0, 1] or the vertical cases above.
 * @example
 * ```ts
 * const ease = cubicBezierTrack(0.25, 0.1, 0.25, 1); // CSS 'ease'
 * ease.value(0.5); // ≈ 0.8024033876 (CSS ease at 50 %)
 * ```
 */
export function cubicBezierTrack(x1: number, y1: number, x2: number, y2: number): KeyframeTrack {
  numberInRange(x1, 'x1', 0, 1);
  numberInRange(x2, 'x2', 0, 1);
  finiteNumber(y1, 'y1');
  finiteNumber(y2, 'y2');
  if (x1 === 0 && y1 !== 0)
    throw new RangeError(`cubic-bezier with x1 = 0 needs y1 = 0 (a vertical start), got y1 = ${y1}`);
  if (x2 === 1 && y2 !== 1)
    throw new RangeError(`cubic-bezier with x2 = 1 needs y2 = 1 (a vertical end), got y2 = ${y2}`);
  const s0 = x1 === 0 ? 0 : y1 / x1;
  const s1 = x2 === 1 ? 0 : (1 - y2) / (1 - x2);
  return new KeyframeTrack({
    times: [0, 1],
    values: [0, 1],
    inTangents: [s0, s1],
    outTangents: [s0, s1],
    tangentMode: 'weighted',
    outWeights: [x1, 1 / 3],
    inWeights: [1 / 3, 1 - x2],
  });
}
