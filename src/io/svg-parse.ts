/**
 * SVG path data input: `parseSVGPathData(d)` turns the `d` attribute's string into the data of one spline per
 * subpath (`fromSVGPath` wraps each as a `HermiteSpline`).
 *
 * Grammar: SVG 1.1 §8.3.9 / SVG 2 §9.3.9 path data, all of M m L l H h V v C c S s Q q T t A a Z z, absolute and
 * relative, with implicit repetition (extra pairs after M/m are L/l), compact numbers (`1.5.5` is 1.5, .5; `-1-2`;
 * `1e-3`), arc flags without separators (`a1 1 0 00 1 1`), whitespace = space, tab, CR, LF, FF, and one optional
 * comma between arguments. Pure string scanning in one left-to-right pass (O(length), no regular expressions, no
 * markup or DOM: the input is only ever treated as path data).
 *
 * Unlike a browser, which renders up to the first error, a malformed string throws (a library should not silently
 * drop geometry).
 * @module
 */

import { DEFAULT_TOLERANCE, MAX_COORDINATE } from '../base/constants.ts';
import { describe, finiteNumber, knownKeys } from '../base/validate.ts';
import { createSplineData, type SplineData } from '../core/spline-data.ts';
import { checkFinite } from '../core/spline-options.ts';
import { arcPieceCount, centerArcToCubics, endpointToCenter } from './svg-arc.ts';

/**
 * The longest `d` accepted, in UTF-16 code units: 10⁶ (at most 250 000 segments from lines, more from arcs). Longer
 * input throws a RangeError naming its length, before any parsing.
 */
export const MAX_SVG_PATH_LENGTH = 1_000_000;

/**
 * The most Hermite segments one `fromSVGPath` call builds, 10⁶: arcs need several per command, (radius/tolerance)^(1/6)
 * of them, so a tiny tolerance could otherwise allocate without bound. Exceeding it throws a RangeError.
 */
export const MAX_SVG_SEGMENTS = 1_000_000;

/**
 * The largest |coordinate| accepted after relative coordinates are resolved: `MAX_COORDINATE` = 10¹⁰⁰, the range in
 * which every measurement of the resulting splines is right (docs/design.md §5). Beyond it, a RangeError with the
 * offset. (A segment whose power coefficients, e.g. the tangent 3(B1 − B0), exceed the limit is rejected too.)
 */
export const MAX_SVG_COORDINATE = MAX_COORDINATE;

/** Options of {@link fromSVGPath}. */
export interface SVGParseOptions {
  /**
   * Max distance between an elliptical arc and its cubic approximation, length units, > 0. Default
   * `DEFAULT_TOLERANCE` (0.25). Every other command is converted exactly.
   */
  readonly tolerance?: number;
}

const COMMANDS = 'MmZzLlHhVvCcSsQqTtAa';

/**
 * How near the start, relative to the subpath's largest coordinate, the current point must be for `Z` to add no
 * closing segment: 1e-12, about 4500 ulps, far above the rounding of a few hundred relative commands and far below
 * any visible line.
 */
const CLOSE_SLACK = 1e-12;

/** Argument count per command letter (upper case; Z has none). */
const ARITY: Record<string, number> = { M: 2, L: 2, H: 1, V: 1, C: 6, S: 4, Q: 4, T: 2, A: 7 };

function isWsp(c: number): boolean {
  return c === 32 || c === 9 || c === 10 || c === 13 || c === 12;
}

function isDigit(c: number): boolean {
  return c >= 48 && c <= 57;
}

function found(s: string, i: number): string {
  return i >= s.length ? 'end of input' : JSON.stringify(s[i]);
}

function syntax(s: string, i: number, expected: string): SyntaxError {
  return new SyntaxError(`fromSVGPath: expected ${expected} at offset ${i}, found ${found(s, i)}`);
}

/** The first capacity of a {@link Subpath}, in points. */
const FIRST_CAPACITY = 16;

/**
 * One subpath under construction: points with their in/out tangents (knots 0, 1, 2, …), written into growable
 * Float64Arrays (capacity doubled when full, so appending is amortized O(1) with no per-number boxing): 48 bytes per
 * point, at most twice that while a buffer is not yet full, then one exact-size copy per array in {@link build}.
 */
class Subpath {
  xy = new Float64Array(2 * FIRST_CAPACITY);
  tin = new Float64Array(2 * FIRST_CAPACITY);
  tout = new Float64Array(2 * FIRST_CAPACITY);
  /** Points written so far. */
  count = 0;

  get segments(): number {
    return this.count - 1;
  }

  /** The largest |coordinate| of the points so far. */
  scale(): number {
    const { xy } = this;
    let m = 0;
    for (let j = 0; j < 2 * this.count; j++) m = Math.max(m, Math.abs(xy[j]!));
    return m;
  }

  /** Moves the last point exactly onto the first (their difference is rounding only). */
  snapEnd(): void {
    const j = 2 * this.count - 2;
    this.xy[j] = this.xy[0]!;
    this.xy[j + 1] = this.xy[1]!;
  }

  /** Appends a point with its in and out tangents, growing the buffers when full. */
  #push(x: number, y: number, inx: number, iny: number, outx: number, outy: number): void {
    const j = 2 * this.count;
    if (j === this.xy.length) {
      const grow = (a: Float64Array<ArrayBuffer>): Float64Array<ArrayBuffer> => {
        const b = new Float64Array(2 * a.length);
        b.set(a);
        return b;
      };
      this.xy = grow(this.xy);
      this.tin = grow(this.tin);
      this.tout = grow(this.tout);
    }
    this.xy[j] = x;
    this.xy[j + 1] = y;
    this.tin[j] = inx;
    this.tin[j + 1] = iny;
    this.tout[j] = outx;
    this.tout[j + 1] = outy;
    this.count++;
  }

  /** Adds the segment from the current end (or from (x0, y0) when empty) with tangents R0, R1 to (x, y). */
  add(x0: number, y0: number, r0x: number, r0y: number, r1x: number, r1y: number, x: number, y: number): void {
    if (this.count === 0) {
      // The first in tangent is unused for an open spline (a closed one replaces it); set equal to the out tangent.
      this.#push(x0, y0, r0x, r0y, r0x, r0y);
    } else {
      const j = 2 * this.count - 2;
      this.tout[j] = r0x;
      this.tout[j + 1] = r0y;
    }
    this.#push(x, y, r1x, r1y, r1x, r1y); // the out tangent is replaced by the next segment; unused at an open end
  }

  /** The finished spline (open), or a closed one whose last point is dropped because it equals the first. */
  build(closed: boolean): SplineData {
    const { xy, tin, tout } = this;
    let n = 2 * this.count;
    let points: Float64Array;
    let ins: Float64Array;
    let outs: Float64Array;
    if (closed && n === 4) {
      // One segment that returns to its start: a closed spline needs two points, so the segment is split at its
      // middle, exactly (the Hermite form at t = ½: P(½) = (P0 + P1)/2 + (R0 − R1)/8, P′(½) = 3(P1 − P0)/2 −
      // (R0 + R1)/4), into two segments of unit knot spacing (tangents dP/du = half the dP/dt of the whole).
      const x0 = xy[0]!;
      const y0 = xy[1]!;
      const x1 = xy[2]!;
      const y1 = xy[3]!;
      const r0x = tout[0]!;
      const r0y = tout[1]!;
      const r1x = tin[2]!;
      const r1y = tin[3]!;
      const mx = (x0 + x1) / 2 + (r0x - r1x) / 8;
      const my = (y0 + y1) / 2 + (r0y - r1y) / 8;
      const vx = (3 * (x1 - x0)) / 4 - (r0x + r1x) / 8;
      const vy = (3 * (y1 - y0)) / 4 - (r0y + r1y) / 8;
      points = Float64Array.of(x0, y0, mx, my);
      ins = Float64Array.of(r1x / 2, r1y / 2, vx, vy);
      outs = Float64Array.of(r0x / 2, r0y / 2, vx, vy);
    } else {
      if (closed) n -= 2; // the last point equals the first: dropped, its in tangent becomes the first's
      points = xy.slice(0, n);
      outs = tout.slice(0, n);
      ins = tin.slice(0, n);
      if (closed) {
        ins[0] = tin[n]!;
        ins[1] = tin[n + 1]!;
      }
    }
    const count = points.length / 2;
    // A plain loop: Float64Array.from({ length }, fn) costs a callback per knot (≈ 0.4 µs each, a third of build).
    const knots = new Float64Array(closed ? count + 1 : count);
    for (let i = 1; i < knots.length; i++) knots[i] = i;
    return checkFinite(createSplineData(2, closed, knots, points, ins, outs));
  }
}

/**
 * `fromSVGPath` below the facade: the validated data of each subpath's spline (the facade in `spline.ts` wraps
 * them and documents the conversion, its accuracy and its errors).
 */
export function parseSVGPathData(d: string, options?: SVGParseOptions): SplineData[] {
  if (typeof d !== 'string') throw new TypeError(`fromSVGPath: d must be a string, got ${describe(d)}`);
  if (d.length > MAX_SVG_PATH_LENGTH) {
    throw new RangeError(
      `fromSVGPath: d has ${d.length} characters, more than MAX_SVG_PATH_LENGTH = ${MAX_SVG_PATH_LENGTH}`,
    );
  }
  const tolerance = readSVGTolerance(options);
  return new Parser(d, tolerance).run();
}

/**
 * Reads `options.tolerance` of an SVG reader (`fromSVGPath`, `parseSVG`): `DEFAULT_TOLERANCE` when absent, else a
 * finite number > 0; `options` may have no other key.
 * @throws TypeError / RangeError naming `options`, the unknown key or `options.tolerance` and the value.
 */
export function readSVGTolerance(options: unknown): number {
  if (options === undefined) return DEFAULT_TOLERANCE;
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'options', ['tolerance']);
  const { tolerance } = options as SVGParseOptions;
  if (tolerance === undefined) return DEFAULT_TOLERANCE;
  const t = finiteNumber(tolerance, 'options.tolerance');
  if (!(t > 0)) throw new RangeError(`options.tolerance must be > 0, got ${describe(t)}`);
  return t;
}

class Parser {
  readonly #s: string;
  readonly #tolerance: number;
  #i = 0;
  readonly #out: SplineData[] = [];
  #path = new Subpath();
  #segments = 0;
  // Current point, subpath start, and the reflected control of the previous command (for S and T).
  #x = 0;
  #y = 0;
  #sx = 0;
  #sy = 0;
  #cx = 0;
  #cy = 0;
  #previous = ''; // upper-case letter of the previous command
  #command = 0; // offset of the command being converted, for value errors
  readonly #args = new Float64Array(7);
  readonly #arc: number[] = [];

  constructor(s: string, tolerance: number) {
    this.#s = s;
    this.#tolerance = tolerance;
  }

  run(): SplineData[] {
    const s = this.#s;
    this.#skipWsp();
    if (this.#i >= s.length) return this.#out;
    const first = s[this.#i];
    if (first !== 'M' && first !== 'm') throw syntax(s, this.#i, 'a moveto command (M or m)');
    while (this.#i < s.length) {
      const at = this.#i;
      const letter = s[at]!;
      if (!COMMANDS.includes(letter)) throw syntax(s, at, 'a command letter (one of MmLlHhVvCcSsQqTtAaZz)');
      this.#i++;
      this.#skipWsp();
      const upper = letter.toUpperCase();
      const relative = letter !== upper;
      if (upper === 'Z') {
        this.#command = at;
        this.#close();
        continue;
      }
      let op = upper;
      // Every group consumes input, so this ends.
      for (;;) {
        this.#command = this.#i;
        this.#readArguments(op);
        this.#apply(op, relative);
        if (op === 'M') op = 'L'; // extra pairs after a moveto are linetos (relative after m)
        // Another argument group follows after an optional comma; a comma must be followed by one.
        this.#skipWsp();
        const c = s.charCodeAt(this.#i);
        if (c === 44) {
          this.#i++;
          this.#skipWsp();
          if (!this.#startsNumber()) throw syntax(s, this.#i, 'a number');
        } else if (!this.#startsNumber()) break;
      }
    }
    this.#finish(false);
    return this.#out;
  }

  #skipWsp(): void {
    const s = this.#s;
    while (this.#i < s.length && isWsp(s.charCodeAt(this.#i))) this.#i++;
  }

  #startsNumber(): boolean {
    const c = this.#s.charCodeAt(this.#i);
    return isDigit(c) || c === 46 || c === 43 || c === 45; // digit . + -
  }

  /** Reads the argument group of `op` into #args; separators between arguments are wsp* ","? wsp*. */
  #readArguments(op: string): void {
    const n = ARITY[op]!;
    for (let k = 0; k < n; k++) {
      if (k > 0) this.#separator();
      if (op === 'A' && (k === 3 || k === 4)) this.#args[k] = this.#flag();
      else this.#args[k] = this.#number();
    }
  }

  #separator(): void {
    this.#skipWsp();
    if (this.#s.charCodeAt(this.#i) === 44) {
      this.#i++;
      this.#skipWsp();
    }
  }

  #flag(): number {
    const c = this.#s.charCodeAt(this.#i);
    if (c !== 48 && c !== 49) throw syntax(this.#s, this.#i, 'an arc flag (0 or 1)');
    this.#i++;
    return c - 48;
  }

  /** number ::= sign? (digit+ ("." digit*)? | "." digit+) (("e" | "E") sign? digit+)? */
  #number(): number {
    const s = this.#s;
    const start = this.#i;
    let j = start;
    let c = s.charCodeAt(j);
    if (c === 43 || c === 45) c = s.charCodeAt(++j);
    let digits = 0;
    while (isDigit(c)) {
      c = s.charCodeAt(++j);
      digits++;
    }
    if (c === 46) {
      c = s.charCodeAt(++j);
      while (isDigit(c)) {
        c = s.charCodeAt(++j);
        digits++;
      }
    }
    if (digits === 0) throw syntax(s, start, 'a number');
    if (c === 101 || c === 69) {
      c = s.charCodeAt(++j);
      if (c === 43 || c === 45) c = s.charCodeAt(++j);
      if (!isDigit(c)) throw syntax(s, j, 'a digit of the exponent');
      while (isDigit(c)) c = s.charCodeAt(++j);
    }
    this.#i = j;
    const text = s.slice(start, j);
    const value = Number(text);
    if (!(Math.abs(value) <= MAX_SVG_COORDINATE)) {
      throw new RangeError(
        `fromSVGPath: the number ${text.length > 40 ? `${text.slice(0, 40)}…` : text} at offset ${start} is beyond ±${MAX_SVG_COORDINATE}`,
      );
    }
    return value;
  }

  /** Checks resolved coordinates against MAX_SVG_COORDINATE. */
  #check(...values: number[]): void {
    for (const v of values) {
      if (!(Math.abs(v) <= MAX_SVG_COORDINATE)) {
        throw new RangeError(
          `fromSVGPath: the command at offset ${this.#command} reaches the coordinate ${v}, beyond ±${MAX_SVG_COORDINATE}`,
        );
      }
    }
  }

  #count(more: number): void {
    this.#segments += more;
    if (this.#segments > MAX_SVG_SEGMENTS) {
      throw new RangeError(
        `fromSVGPath: the command at offset ${this.#command} makes more than MAX_SVG_SEGMENTS = ${MAX_SVG_SEGMENTS} segments`,
      );
    }
  }

  /** A straight segment from the current point to (x, y): tangents = chord. */
  #line(x: number, y: number): void {
    this.#count(1);
    const dx = x - this.#x;
    const dy = y - this.#y;
    this.#check(dx, dy);
    this.#path.add(this.#x, this.#y, dx, dy, dx, dy, x, y);
    this.#x = x;
    this.#y = y;
  }

  /** The cubic B0 = current point, B1, B2, B3 = (x, y). */
  #cubic(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void {
    this.#count(1);
    const r0x = 3 * (x1 - this.#x);
    const r0y = 3 * (y1 - this.#y);
    const r1x = 3 * (x - x2);
    const r1y = 3 * (y - y2);
    this.#check(r0x, r0y, r1x, r1y);
    this.#path.add(this.#x, this.#y, r0x, r0y, r1x, r1y, x, y);
    this.#x = x;
    this.#y = y;
  }

  /** The quadratic Q0 = current point, Q1, Q2 = (x, y), degree-elevated exactly. */
  #quadratic(x1: number, y1: number, x: number, y: number): void {
    this.#count(1);
    const r0x = 2 * (x1 - this.#x);
    const r0y = 2 * (y1 - this.#y);
    const r1x = 2 * (x - x1);
    const r1y = 2 * (y - y1);
    this.#check(r0x, r0y, r1x, r1y);
    this.#path.add(this.#x, this.#y, r0x, r0y, r1x, r1y, x, y);
    this.#x = x;
    this.#y = y;
  }

  #apply(op: string, relative: boolean): void {
    const a = this.#args;
    const ox = relative ? this.#x : 0;
    const oy = relative ? this.#y : 0;
    let previous = op;
    switch (op) {
      case 'M': {
        const x = ox + a[0]!;
        const y = oy + a[1]!;
        this.#check(x, y);
        this.#finish(false);
        this.#x = this.#sx = x;
        this.#y = this.#sy = y;
        break;
      }
      case 'L':
      case 'H':
      case 'V': {
        const x = op === 'V' ? this.#x : ox + a[0]!;
        const y = op === 'H' ? this.#y : op === 'V' ? oy + a[0]! : oy + a[1]!;
        this.#check(x, y);
        this.#line(x, y);
        break;
      }
      case 'C':
      case 'S': {
        let x1: number;
        let y1: number;
        let k = 0;
        if (op === 'C') {
          x1 = ox + a[0]!;
          y1 = oy + a[1]!;
          k = 2;
        } else if (this.#previous === 'C' || this.#previous === 'S') {
          x1 = 2 * this.#x - this.#cx;
          y1 = 2 * this.#y - this.#cy;
        } else {
          x1 = this.#x;
          y1 = this.#y;
        }
        const x2 = ox + a[k]!;
        const y2 = oy + a[k + 1]!;
        const x = ox + a[k + 2]!;
        const y = oy + a[k + 3]!;
        this.#check(x1, y1, x2, y2, x, y);
        this.#cubic(x1, y1, x2, y2, x, y);
        this.#cx = x2;
        this.#cy = y2;
        break;
      }
      case 'Q':
      case 'T': {
        let x1: number;
        let y1: number;
        let k = 0;
        if (op === 'Q') {
          x1 = ox + a[0]!;
          y1 = oy + a[1]!;
          k = 2;
        } else if (this.#previous === 'Q' || this.#previous === 'T') {
          x1 = 2 * this.#x - this.#cx;
          y1 = 2 * this.#y - this.#cy;
        } else {
          x1 = this.#x;
          y1 = this.#y;
        }
        const x = ox + a[k]!;
        const y = oy + a[k + 1]!;
        this.#check(x1, y1, x, y);
        this.#quadratic(x1, y1, x, y);
        this.#cx = x1;
        this.#cy = y1;
        break;
      }
      default: {
        // 'A': rx ry rotation large-arc sweep x y
        const x = ox + a[5]!;
        const y = oy + a[6]!;
        this.#check(x, y);
        this.#ellipticalArc(a[0]!, a[1]!, a[2]!, a[3] === 1, a[4] === 1, x, y);
        previous = 'A';
      }
    }
    this.#previous = previous;
  }

  #ellipticalArc(rx: number, ry: number, rotation: number, large: boolean, sweep: boolean, x: number, y: number) {
    const x0 = this.#x;
    const y0 = this.#y;
    if (x === x0 && y === y0) return; // §F.6.2: equal end points omit the arc
    if (rx === 0 || ry === 0) {
      this.#line(x, y); // §F.6.2: a zero radius makes a straight line
      return;
    }
    const arc = endpointToCenter(x0, y0, rx, ry, rotation, large, sweep, x, y);
    const radius = Math.max(arc.rx, arc.ry);
    if (!Number.isFinite(radius) || !Number.isFinite(arc.dtheta)) {
      // Only at the edges of double range: corrected radii beyond it (rx = 1e-150, ry = 1e150 across a span of 1e10)
      // or end points ~1e-300 apart relative to the radii.
      throw new RangeError(`fromSVGPath: the arc at offset ${this.#command} is beyond double precision`);
    }
    const limit = MAX_SVG_SEGMENTS - this.#segments;
    const n = arcPieceCount(arc.dtheta, radius, this.#tolerance, limit);
    if (!(n <= limit)) this.#count(Number.isFinite(n) ? n : MAX_SVG_SEGMENTS + 1);
    const out = this.#arc;
    out.length = 0;
    centerArcToCubics(arc, n, x0, y0, x, y, out);
    for (let j = 0; j < out.length; j += 6) {
      this.#check(out[j]!, out[j + 1]!, out[j + 2]!, out[j + 3]!, out[j + 4]!, out[j + 5]!);
    }
    for (let j = 0; j < out.length; j += 6) {
      this.#cubic(out[j]!, out[j + 1]!, out[j + 2]!, out[j + 3]!, out[j + 4]!, out[j + 5]!);
    }
  }

  /**
   * Z: a closing line if the current point is not the start, then a closed spline; the current point returns. A
   * current point within {@link CLOSE_SLACK} of the start, relative to the subpath's largest coordinate (the rounding
   * that relative commands accumulate, e.g. `m.1 .2 a… .3 0 a… -.3 0 z`), is the start: it is snapped onto it and no
   * closing segment is added (SVG's rule: a closing line of zero length draws nothing).
   */
  #close(): void {
    if (this.#path.segments > 0) {
      if (this.#x !== this.#sx || this.#y !== this.#sy) {
        const slack = CLOSE_SLACK * this.#path.scale();
        if (Math.abs(this.#x - this.#sx) <= slack && Math.abs(this.#y - this.#sy) <= slack) this.#path.snapEnd();
        else this.#line(this.#sx, this.#sy);
      }
      this.#finish(true);
    }
    this.#x = this.#sx;
    this.#y = this.#sy;
    this.#previous = 'Z';
    // Z takes no arguments: what follows must be a command or the end.
    if (this.#i < this.#s.length && !COMMANDS.includes(this.#s[this.#i]!)) {
      throw syntax(this.#s, this.#i, 'a command letter after Z');
    }
  }

  #finish(closed: boolean): void {
    if (this.#path.segments > 0) this.#out.push(this.#path.build(closed));
    this.#path = new Subpath();
  }
}
