/**
 * The contract between `HermiteSpline.interpolate` and the tangent rules in this folder.
 * One file per rule; each exports a {@link TangentRule} and a pure function over flat `Float64Array`s.
 * @module
 */

/** An end condition without data: the rule's `'default'`, `'natural'`, or `'not-a-knot'` (natural method only). */
export interface PlainEnds {
  /**
   * `'default'`: the rule's own end rule (natural for the local rules, PCHIP for monotone, Akima's for akima);
   * `'natural'`: second derivative zero at both ends; `'not-a-knot'`: third derivative continuous across the second
   * and the second-to-last knots.
   */
  readonly kind: 'default' | 'natural' | 'not-a-knot';
}

/**
 * Phantom-point ends of the three-point rules (catmull-rom, cardinal, kochanek-bartels, finite-difference): the end
 * knot gets the rule's own formula with a phantom neighbour p₋₁ beyond it (and p_n at the other end).
 * `'reflect'`: p₋₁ = 2p₀ − p₁ across a mirrored interval h₋₁ = h₀ (three.js `CatmullRomCurve3`), so its chord velocity
 * is v₀. `'duplicate'`: p₋₁ = p₀ (d3-shape `curveCatmullRom`, paper.js `smooth('catmull-rom')`): a zero chord
 * velocity across h₋₁ = |p₀ − p₋₁|^α = 0 when α > 0, and across h₋₁ = h₀ when α = 0 or the knots are given.
 */
export interface PhantomEnds {
  /** `'reflect'` or `'duplicate'`. */
  readonly kind: 'reflect' | 'duplicate';
  /** The α the knots came from (0 for uniform or given knots). */
  readonly alpha: number;
}

/** Clamped ends: the end tangents dP/du are given. */
export interface ClampedEnds {
  /** Always `'clamped'`. */
  readonly kind: 'clamped';
  /** The tangent at the first knot, of the spline's dimension. */
  readonly start: Float64Array;
  /** The tangent at the last knot, of the spline's dimension. */
  readonly end: Float64Array;
}

/**
 * The condition at one end of an open spline, as SciPy's `CubicSpline(bc_type=(start, end))` takes it per end:
 * x″ = 0 (`'natural'`, SciPy's `(2, 0)`), x‴ continuous across the second (second-to-last) knot (`'not-a-knot'`, the
 * natural rule only), or a given first or second derivative (`(1, value)`, `(2, value)`), per unit of u.
 */
export type EndCondition =
  | {
      /** x″ = 0 at the end. */
      readonly kind: 'natural';
    }
  | {
      /** x‴ continuous across the second (second-to-last) knot. */
      readonly kind: 'not-a-knot';
    }
  | {
      /** A given derivative. */
      readonly kind: 'derivative';
      /** 1 (the tangent) or 2. */
      readonly order: 1 | 2;
      /** The derivative, of the spline's dimension. */
      readonly value: Float64Array;
    };

/** A condition per end (`ends: [start, end]` with at least one end that is not a tangent vector). */
export interface PerEnds {
  /** Always `'per-end'`. */
  readonly kind: 'per-end';
  /** The condition at the first knot. */
  readonly start: EndCondition;
  /** The condition at the last knot. */
  readonly end: EndCondition;
}

/** End conditions after parsing: what the `ends` option asked for. */
export type ResolvedEnds = PlainEnds | ClampedEnds | PerEnds | PhantomEnds;

/** The geometry a tangent rule works on. All arrays are flat and point-major. */
export interface TangentProblem {
  /** Coordinates per point, ≥ 1. */
  readonly dimension: number;
  /** Number of points n. */
  readonly count: number;
  /** `n·dimension` coordinates. */
  readonly points: Float64Array;
  /** Strictly increasing knots: n values when open, n + 1 when closed (the last closes the loop back to point 0). */
  readonly knots: Float64Array;
  /** Whether segment n−1 runs from point n−1 back to point 0. */
  readonly closed: boolean;
  /** End conditions; ignored when `closed`. */
  readonly ends: ResolvedEnds;
}

/** Tangents dP/du per knot, flat `n·dimension`. `inTangents[i]` ends segment i−1; `outTangents[i]` starts segment i. */
export interface Tangents {
  /** Incoming tangents, one per point. */
  readonly inTangents: Float64Array;
  /** Outgoing tangents, one per point. Equal to `inTangents` for C1 rules (it may be the same array). */
  readonly outTangents: Float64Array;
}

/** A named tangent rule, as `HermiteSpline.interpolate` dispatches it by `method`. */
export interface TangentRule {
  /** The `method` name, e.g. `'catmull-rom'`. */
  readonly method: string;
  /** The fewest points the rule accepts on an open spline. */
  readonly minPoints: number;
  /** The fewest points the rule accepts on a closed spline. */
  readonly minPointsClosed: number;
  /** Rule-specific option keys, beyond the common `method`, `knots`, `alpha`, `ends` and `closed`. */
  readonly options: readonly string[];
  /**
   * The `ends` kinds the rule supports (`'default'` always). `'per-end'` conditions are accepted when each end's kind
   * is: `'natural'` and `{ derivative: 2 }` need `'natural'`, `{ derivative: 1 }` needs `'clamped'`, `'not-a-knot'`
   * needs `'not-a-knot'` (`kernel.ts` `checkProblem`).
   */
  readonly ends: readonly ResolvedEnds['kind'][];
  /**
   * Computes the tangents. `options` holds the caller's raw options; the rule validates its own keys and throws
   * a `TypeError` or `RangeError` naming the option, the index and the value.
   */
  tangents(problem: TangentProblem, options: Readonly<Record<string, unknown>>): Tangents;
}
