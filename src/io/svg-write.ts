/**
 * SVG path data output: exact `M x y C x1 y1 x2 y2 x y … Z` for planar splines, and the number formatting it uses.
 * Every segment is written as its exact cubic Bézier (docs/formulas.md F2), so the only loss is decimal rounding; read
 * back, the Hermite form R0 = 3(B1 − B0) moves each control by a few ulps at most (docs/formulas.md F23).
 * @module
 */

import { describe, finiteNumber, knownKeys } from '../base/validate.ts';
import { drawTo, type PathSink } from '../core/path-sink.ts';
import type { SplineData } from '../core/spline-data.ts';

/** The most fractional digits `digits` may ask for (a double has at most 17 significant decimal digits). */
export const MAX_SVG_DIGITS = 20;

/** Options of `HermiteSpline.toSVGPath` and {@link SVGPathBuilder}. */
export interface SVGPathOptions {
  /**
   * Fractional digits per number, an integer in [0, {@link MAX_SVG_DIGITS}]: each number is rounded to it
   * (error ≤ ½·10^−digits) and trailing zeros are dropped. Default: the shortest decimal that reads back as the
   * same double (each number reads back exactly).
   */
  readonly digits?: number;
}

/**
 * Expands a JavaScript number string with an exponent (`"1.5e-7"`, `"2e+21"`) into plain decimal notation
 * (`"0.00000015"`, `"2000000000000000000000"`). Strings without an exponent are returned as they are.
 */
function plainDecimal(s: string): string {
  const e = s.indexOf('e');
  if (e < 0) return s;
  const negative = s[0] === '-';
  const mantissa = s.slice(negative ? 1 : 0, e);
  const exponent = Number(s.slice(e + 1));
  const dot = mantissa.indexOf('.');
  const digits = dot < 0 ? mantissa : mantissa.slice(0, dot) + mantissa.slice(dot + 1);
  const point = (dot < 0 ? mantissa.length : dot) + exponent; // position of the decimal point in `digits`
  let out: string;
  if (point <= 0) out = `0.${'0'.repeat(-point)}${digits}`;
  else if (point >= digits.length) out = digits + '0'.repeat(point - digits.length);
  else out = `${digits.slice(0, point)}.${digits.slice(point)}`;
  return negative ? `-${out}` : out;
}

/**
 * Formats one finite number for SVG path data, never with an exponent and never as `-0`.
 * With `digits`: `x.toFixed(digits)` (correctly rounded from the exact binary value, error ≤ ½·10^−digits) with
 * trailing zeros and a trailing point removed; values ≥ 10²¹, where `toFixed` switches to exponents, are integers
 * and are written in full. Without `digits`: the shortest round-trip representation (`String(x)`, ECMA-262
 * Number::toString) expanded to plain notation, so tiny values become long (5e-324 takes 326 characters) but exact.
 * @example formatSVGNumber(-0.0000001); // "-0.0000001"; formatSVGNumber(1 / 3, 3) === "0.333"
 */
export function formatSVGNumber(x: number, digits?: number): string {
  finiteNumber(x, 'x');
  if (digits !== undefined && !(Number.isInteger(digits) && digits >= 0 && digits <= MAX_SVG_DIGITS)) {
    const kind = typeof digits === 'number' ? RangeError : TypeError;
    throw new kind(`digits must be an integer in [0, ${MAX_SVG_DIGITS}], got ${describe(digits)}`);
  }
  let s: string;
  if (digits === undefined) s = plainDecimal(String(x));
  else {
    s = Math.abs(x) >= 1e21 ? plainDecimal(String(x)) : x.toFixed(digits);
    if (s.includes('.')) {
      let end = s.length;
      while (s.charCodeAt(end - 1) === 48) end--; // '0'
      if (s.charCodeAt(end - 1) === 46) end--; // '.'
      s = s.slice(0, end);
    }
  }
  return s === '-0' ? '0' : s;
}

function readDigits(options: unknown): number | undefined {
  if (options === undefined) return undefined;
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'options', ['digits']);
  const { digits } = options as SVGPathOptions;
  if (digits === undefined) return undefined;
  if (typeof digits !== 'number' || !Number.isInteger(digits) || digits < 0 || digits > MAX_SVG_DIGITS) {
    throw new RangeError(`options.digits must be an integer in [0, ${MAX_SVG_DIGITS}], got ${describe(digits)}`);
  }
  return digits;
}

/**
 * A {@link PathSink} that builds SVG path data with absolute commands: `M x y`, `L x y`, `C x1 y1 x2 y2 x y`,
 * `Q x1 y1 x y` and `Z`, separated by single spaces, numbers by {@link formatSVGNumber}. `toString()` returns the
 * path data so far (`""` before any call).
 * @throws RangeError for bad `digits`; a non-finite coordinate throws a RangeError when it is written.
 * @example
 * ```ts
 * const b = new SVGPathBuilder({ digits: 2 });
 * b.moveTo(0, 0); b.lineTo(1 / 3, 1); b.closePath();
 * b.toString(); // "M 0 0 L 0.33 1 Z"
 * ```
 */
export class SVGPathBuilder implements PathSink {
  readonly #digits: number | undefined;
  #d = '';

  /** @param options `digits`: fractional digits per number (default: the shortest decimal that reads back exactly). */
  constructor(options?: SVGPathOptions) {
    this.#digits = readDigits(options);
  }

  /** One coordinate as text. Shortest round trip needs no expansion where `String(x)` has no exponent. */
  #n(v: number): string {
    if (!Number.isFinite(v)) throw new RangeError(`SVG path coordinates must be finite, got ${describe(v)}`);
    if (this.#digits === undefined) {
      const a = Math.abs(v);
      if (a === 0) return '0';
      if (a >= 1e-6 && a < 1e21) return String(v);
    }
    return formatSVGNumber(v, this.#digits);
  }

  #add(text: string): void {
    this.#d = this.#d === '' ? text : `${this.#d} ${text}`;
  }

  /** Writes `M x y`. */
  moveTo(x: number, y: number): void {
    this.#add(`M ${this.#n(x)} ${this.#n(y)}`);
  }
  /** Writes `L x y`. */
  lineTo(x: number, y: number): void {
    this.#add(`L ${this.#n(x)} ${this.#n(y)}`);
  }
  /** Writes `C x1 y1 x2 y2 x y`. */
  bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void {
    this.#add(`C ${this.#n(x1)} ${this.#n(y1)} ${this.#n(x2)} ${this.#n(y2)} ${this.#n(x)} ${this.#n(y)}`);
  }
  /** Writes `Q x1 y1 x y`. */
  quadraticCurveTo(x1: number, y1: number, x: number, y: number): void {
    this.#add(`Q ${this.#n(x1)} ${this.#n(y1)} ${this.#n(x)} ${this.#n(y)}`);
  }
  /** Writes `Z`. */
  closePath(): void {
    this.#add('Z');
  }
  /** The path data written so far. */
  toString(): string {
    return this.#d;
  }
}

/**
 * Exact SVG path data of a planar spline: `M p0`, one absolute `C B1 B2 p_{i+1}` per segment with
 * B1 = p_i + h_i·out_i/3, B2 = p_{i+1} − h_i·in_{i+1}/3 (docs/formulas.md F2), and `Z` after the last segment of a closed
 * spline (which already ends at p0, so the closing line has zero length).
 *
 * Accuracy: with `digits`, every coordinate is within ½·10^−digits of the control point; without, the text reads
 * back to the same doubles. Knot spacing is not representable in SVG: `fromSVGPath` reads the same curve back with
 * knots 0, 1, 2, … (the same points and Bézier controls, tangents scaled by h_i).
 * Units: the spline's coordinates, written as they are (no transform). Output length O(segments).
 * @throws RangeError if the dimension is not 2 or `digits` is not an integer in [0, {@link MAX_SVG_DIGITS}].
 * @example
 * ```ts
 * toSVGPath(dataOf(new HermiteSpline({ points: [[0, 0], [3, 0]], tangents: [[3, 3], [3, -3]] })));
 * // "M 0 0 C 1 1 2 1 3 0"
 * ```
 */
export function toSVGPath(data: SplineData, options?: SVGPathOptions): string {
  const builder = new SVGPathBuilder(options);
  drawTo(data, builder);
  return builder.toString();
}
