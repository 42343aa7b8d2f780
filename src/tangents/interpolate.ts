/**
 * Option parsing for `HermiteSpline.interpolate`: knots (explicit or from α), end conditions, closure, and the
 * dispatch to a tangent rule.
 * @module
 */

import { nextIndex } from '../base/cyclic.ts';
import { describe, knownKeys, numberInRange, oneOf, readKnots, readPoints, readVector } from '../base/validate.ts';
import { norm } from '../math/vector.ts';
import { TANGENT_METHODS, TANGENT_RULES, type TangentMethod } from './index.ts';
import type { EndCondition, ResolvedEnds, Tangents } from './types.ts';

/**
 * The condition at one end, as SciPy's `CubicSpline(bc_type=(start, end))` takes it: a tangent vector dP/du (SciPy
 * `(1, value)`), `'natural'` (x″ = 0), `'not-a-knot'` (the natural method only), or `{ derivative: 1 | 2, value }`
 * with a vector of the spline's dimension (SciPy `(1, value)` or `(2, value)`, per unit of u).
 */
export type EndSpec =
  | ArrayLike<number>
  | 'natural'
  | 'not-a-knot'
  | {
      /** Which derivative is given: 1 (a tangent) or 2. */
      readonly derivative: 1 | 2;
      /** Its value, a vector of the spline's dimension, per unit of u (per unit of u squared for 2). */
      readonly value: ArrayLike<number>;
    };

/**
 * End conditions: natural (second derivative zero), closed, not-a-knot (natural method), the peers' phantom points
 * (`'reflect'`: p₋₁ = 2p₀ − p₁ as three.js; `'duplicate'`: p₋₁ = p₀ as d3-shape and paper.js; the three-point rules
 * catmull-rom, cardinal, kochanek-bartels and finite-difference), or one condition per end, `[start, end]`
 * ({@link EndSpec}; two tangent vectors are the clamped ends).
 */
export type Ends = 'natural' | 'closed' | 'not-a-knot' | 'reflect' | 'duplicate' | readonly [EndSpec, EndSpec];

/** Options of `HermiteSpline.interpolate`. See docs/design.md §4 and docs/formulas.md for each rule. */
export interface InterpolateOptions {
  /** The tangent rule; default `'catmull-rom'`. */
  readonly method?: TangentMethod;
  /** Strictly increasing knots, one per point (n + 1 when closed). Default 0, 1, 2, … unless `alpha` is given. */
  readonly knots?: ArrayLike<number>;
  /** Knots from chord lengths, u_{i+1} = u_i + |p_{i+1} − p_i|^α from u_0 = 0; α ∈ [0, 1]: 0 uniform, ½ centripetal, 1 chordal. */
  readonly alpha?: number;
  /** Cardinal and Kochanek–Bartels tension: one number or one per point. τ = 0 is Catmull–Rom, τ = 1 zero tangents. */
  readonly tension?: number | ArrayLike<number>;
  /** Kochanek–Bartels continuity in [−1, 1]: one number or one per point. */
  readonly continuity?: number | ArrayLike<number>;
  /** Kochanek–Bartels bias in [−1, 1]: one number or one per point. */
  readonly bias?: number | ArrayLike<number>;
  /** End conditions; default `'natural'` for the local rules (see docs/design.md §4 for monotone and natural). */
  readonly ends?: Ends;
  /** Same as `ends: 'closed'`. */
  readonly closed?: boolean;
}

const COMMON_OPTIONS = ['method', 'knots', 'alpha', 'ends', 'closed'] as const;

/** What `interpolate` hands to the spline constructor. */
export interface Interpolated {
  readonly dimension: number;
  readonly closed: boolean;
  readonly knots: Float64Array;
  readonly points: Float64Array;
  readonly tangents: Tangents;
}

/**
 * Knots from chord lengths: u_0 = 0, u_{i+1} = u_i + |p_{i+1} − p_i|^α (and one more, back to p_0, when closed).
 * Yuksel, Schaefer & Keyser 2011 (docs/formulas.md F6): α = ½ is the only member of the family with no cusps or
 * self-intersections within a segment.
 * @throws TypeError / RangeError naming the argument for points that are not a Float64Array of whole points, an α
 *   that is not a number in [0, 1] (strings, booleans and arrays are not coerced), `closed` not a boolean.
 * @throws RangeError if α > 0 and two consecutive points coincide (or are so close that their knots round to the
 *   same value), since their knots would be equal.
 */
export function alphaKnots(points: Float64Array, dimension: number, alpha: number, closed: boolean): Float64Array {
  if (!(points instanceof Float64Array)) throw new TypeError(`points must be a Float64Array, got ${describe(points)}`);
  if (typeof dimension !== 'number' || !Number.isInteger(dimension) || dimension < 1) {
    throw new RangeError(`dimension must be an integer ≥ 1, got ${describe(dimension)}`);
  }
  if (points.length % dimension !== 0) {
    throw new RangeError(`points.length ${points.length} is not a multiple of dimension ${dimension}`);
  }
  if (typeof alpha !== 'number') throw new TypeError(`alpha must be a finite number in [0, 1], got ${describe(alpha)}`);
  if (!(alpha >= 0 && alpha <= 1))
    throw new RangeError(`alpha must be a finite number in [0, 1], got ${describe(alpha)}`);
  if (typeof closed !== 'boolean') throw new TypeError(`closed must be a boolean, got ${describe(closed)}`);
  const n = points.length / dimension;
  const segments = closed ? n : n - 1;
  const knots = new Float64Array(segments + 1);
  const chord = new Float64Array(dimension);
  for (let s = 0; s < segments; s++) {
    const next = nextIndex(s, n);
    for (let k = 0; k < dimension; k++) chord[k] = points[next * dimension + k]! - points[s * dimension + k]!;
    // Scaled Euclidean norm, so that tiny differences do not underflow to a zero distance.
    const distance = norm(chord, 0, dimension);
    knots[s + 1] = knots[s]! + (alpha === 0 ? 1 : distance ** alpha);
    if (alpha > 0 && !(knots[s + 1]! > knots[s]!)) {
      const why = distance === 0 ? 'coincide' : `are too close (distance ${distance})`;
      throw new RangeError(
        `points[${s}] and points[${next}] ${why}, so alpha = ${alpha} would give equal knots; remove the repeated point or use alpha = 0`,
      );
    }
  }
  return knots;
}

/** A tangent vector end (not a string and not a `{ derivative, value }` object). */
function isTangent(v: unknown): boolean {
  return typeof v === 'object' && v !== null && typeof (v as { length?: unknown }).length === 'number';
}

function clampedEnds(start: EndCondition, end: EndCondition): ResolvedEnds {
  return {
    kind: 'clamped',
    start: (start as { value: Float64Array }).value,
    end: (end as { value: Float64Array }).value,
  };
}

const END_SPEC_KEYS = ['derivative', 'value'];

/** Reads one end of `ends: [start, end]` ({@link EndSpec}). */
function readEndSpec(v: unknown, name: string, dimension: number): EndCondition {
  if (v === 'natural') return { kind: 'natural' };
  if (v === 'not-a-knot') return { kind: 'not-a-knot' };
  if (isTangent(v)) return { kind: 'derivative', order: 1, value: readVector(v, name, dimension) };
  if (typeof v === 'object' && v !== null) {
    knownKeys(v, name, END_SPEC_KEYS);
    const { derivative, value } = v as { derivative?: unknown; value?: unknown };
    if (derivative !== 1 && derivative !== 2) {
      throw new RangeError(`${name}.derivative must be 1 or 2, got ${describe(derivative)}`);
    }
    return { kind: 'derivative', order: derivative, value: readVector(value, `${name}.value`, dimension) };
  }
  throw new RangeError(
    `${name} must be a tangent vector, 'natural', 'not-a-knot' or { derivative: 1 | 2, value }, got ${describe(v)}`,
  );
}

/** Validates the options, computes the knots and runs the tangent rule. */
export function interpolateData(points: ArrayLike<ArrayLike<number>>, options: InterpolateOptions = {}): Interpolated {
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  const method =
    options.method === undefined ? 'catmull-rom' : oneOf(options.method, 'options.method', TANGENT_METHODS);
  const rule = TANGENT_RULES[method];
  knownKeys(options, 'options', [...COMMON_OPTIONS, ...rule.options]);

  if (options.closed !== undefined && typeof options.closed !== 'boolean') {
    throw new TypeError(`options.closed must be a boolean, got ${describe(options.closed)}`);
  }
  const closed = options.ends === 'closed' || options.closed === true;
  if (closed && options.ends !== undefined && options.ends !== 'closed') {
    throw new RangeError(`options.ends must be 'closed' or omitted for a closed spline, got ${describe(options.ends)}`);
  }
  const minPoints = closed ? rule.minPointsClosed : rule.minPoints;
  const why = `method '${method}'${closed ? ' on a closed spline' : ''}`;
  const { data, dimension, count } = readPoints(points, 'points', minPoints, why);

  if (options.knots !== undefined && options.alpha !== undefined) {
    throw new RangeError('options.knots and options.alpha cannot both be given: alpha computes the knots');
  }
  let knots: Float64Array;
  if (options.knots !== undefined) {
    knots = readKnots(options.knots, 'options.knots', closed ? count + 1 : count);
  } else {
    const alpha = options.alpha === undefined ? 0 : numberInRange(options.alpha, 'options.alpha', 0, 1);
    knots = alphaKnots(data, dimension, alpha, closed);
  }

  let ends: ResolvedEnds = { kind: 'default' };
  const e = options.ends;
  if (!closed && e !== undefined) {
    if (e === 'natural') ends = { kind: 'natural' };
    else if (e === 'not-a-knot') ends = { kind: 'not-a-knot' };
    else if (e === 'reflect' || e === 'duplicate') ends = { kind: e, alpha: options.alpha ?? 0 };
    else if (typeof e === 'object' && e !== null && (e as ArrayLike<unknown>).length === 2) {
      const pair = e as readonly [unknown, unknown];
      const start = readEndSpec(pair[0], 'options.ends[0]', dimension);
      const end = readEndSpec(pair[1], 'options.ends[1]', dimension);
      ends = isTangent(pair[0]) && isTangent(pair[1]) ? clampedEnds(start, end) : { kind: 'per-end', start, end };
    } else {
      throw new RangeError(
        `options.ends must be 'natural', 'closed', 'not-a-knot', 'reflect', 'duplicate' or [start, end] (each a tangent, 'natural', 'not-a-knot' or { derivative, value }), got ${describe(e)}`,
      );
    }
    if (ends.kind === 'per-end') {
      for (const [i, c] of [ends.start, ends.end].entries()) {
        const needs = c.kind === 'derivative' ? (c.order === 1 ? 'clamped' : 'natural') : c.kind;
        if (!rule.ends.includes(needs)) {
          throw new RangeError(
            `options.ends[${i}] = ${describe((e as readonly unknown[])[i])} is not supported by method '${method}'`,
          );
        }
      }
    } else if (!rule.ends.includes(ends.kind)) {
      throw new RangeError(`options.ends = ${describe(e)} is not supported by method '${method}'`);
    }
  }
  const tangents = rule.tangents(
    { dimension, count, points: data, knots, closed, ends },
    options as Record<string, unknown>,
  );
  return { dimension, closed, knots, points: data, tangents };
}
