/**
 * From the editor's spline model to a `HermiteSpline`: the auto knots take their tangents from
 * `HermiteSpline.interpolate` with the spline's rule, and every other knot overrides them with its stored tangents.
 * Results are memoized per (immutable) model, so every consumer of one state shares one spline.
 * @module
 */
import { HermiteSegment, HermiteSpline, type InterpolateOptions, TANGENT_RULES, type TangentMethod } from 'hermite';
import type { Knot, SegmentModel, SplineModel, Vec } from './types.ts';

/** The spline of a model, and what happened while making it. */
export interface Built {
  /** The spline, or null with fewer than two knots. */
  readonly spline: HermiteSpline | null;
  /** Knots u_i of the spline (n, or n + 1 when closed); empty without a spline. */
  readonly knots: Float64Array;
  /** Whether the spline is closed (a closed model with fewer than three knots is drawn open). */
  readonly closed: boolean;
  /** The α actually used: the model's, or 0 when chord-length spacing was impossible (coincident knots). */
  readonly alpha: number;
  /** A note for the user when the model could not be built as asked, e.g. the fallback to uniform knots. */
  readonly warning: string | null;
}

/** Closed splines need three knots for every rule the editor offers. */
export const MIN_CLOSED_KNOTS = 3;

const cache = new WeakMap<SplineModel, Built>();

/** The rule's options for `interpolate`: only those the rule accepts (cardinal tension, Kochanek–Bartels TCB). */
export function ruleOptions(model: SplineModel): Record<string, unknown> {
  const accepted = TANGENT_RULES[model.rule].options;
  const out: Record<string, unknown> = {};
  if (model.rule === 'kochanek-bartels') {
    out.tension = model.knots.map((k) => k.tension);
    out.continuity = model.knots.map((k) => k.continuity);
    out.bias = model.knots.map((k) => k.bias);
  } else if (accepted.includes('tension')) {
    out.tension = model.tension;
  }
  return out;
}

function interpolate(model: SplineModel, closed: boolean, alpha: number): HermiteSpline {
  const points = model.knots.map((k) => [k.x, k.y]);
  const options = { method: model.rule, alpha, closed, ...ruleOptions(model) } as InterpolateOptions;
  return HermiteSpline.interpolate(points, options);
}

/** Whether knot i of n joins two segments of the built spline: any knot of a closed one, an inner one of an open. */
export function isJoin(b: Built, i: number, n: number): boolean {
  return b.spline !== null && (b.closed || (i > 0 && i < n - 1));
}

/** Knot spacing on either side of knot i: h_in = u_i − u_{i−1}, h_out = u_{i+1} − u_i; null where there is none. */
export function spacing(
  knots: ArrayLike<number>,
  count: number,
  closed: boolean,
  i: number,
): [number | null, number | null] {
  const hIn = i > 0 ? knots[i]! - knots[i - 1]! : closed ? knots[count]! - knots[count - 1]! : null;
  const hOut = i < count - 1 || closed ? knots[i + 1]! - knots[i]! : null;
  return [hIn, hOut];
}

/** The tangents dP/du of a manual knot from its stored R values (see {@link Knot}). */
export function manualTangents(knot: Knot, hIn: number | null, hOut: number | null): { inT: Vec; outT: Vec } {
  const div = (r: Vec, h: number): Vec => [r[0] / h, r[1] / h];
  if (knot.mode === 'C1') {
    const t = hOut !== null ? div(knot.outR, hOut) : div(knot.inR, hIn!);
    return { inT: t, outT: t };
  }
  const inT = hIn !== null ? div(knot.inR, hIn) : div(knot.outR, hOut!);
  const outT = hOut !== null ? div(knot.outR, hOut) : inT;
  return { inT, outT };
}

function make(model: SplineModel): Built {
  const n = model.knots.length;
  if (n < 2) return { spline: null, knots: new Float64Array(0), closed: false, alpha: model.alpha, warning: null };
  const closed = model.closed && n >= MIN_CLOSED_KNOTS;
  let warning = model.closed && !closed ? `A closed spline needs ${MIN_CLOSED_KNOTS} knots: drawn open.` : null;
  let alpha = model.alpha;
  let auto: HermiteSpline;
  try {
    auto = interpolate(model, closed, alpha);
  } catch (error) {
    if (alpha === 0) throw error;
    warning = `${error instanceof Error ? error.message : String(error)}. Knots are spaced evenly until they part.`;
    alpha = 0;
    auto = interpolate(model, closed, alpha);
  }
  if (model.knots.every((k) => k.mode === 'auto')) return { spline: auto, knots: auto.knots, closed, alpha, warning };
  const knots = auto.knots;
  const points: Vec[] = [];
  const inTangents: ArrayLike<number>[] = [];
  const outTangents: ArrayLike<number>[] = [];
  for (let i = 0; i < n; i++) {
    const k = model.knots[i]!;
    points.push([k.x, k.y]);
    if (k.mode === 'auto') {
      inTangents.push(auto.inTangent(i));
      outTangents.push(auto.outTangent(i));
    } else {
      const [hIn, hOut] = spacing(knots, n, closed, i);
      const { inT, outT } = manualTangents(k, hIn, hOut);
      inTangents.push(inT);
      outTangents.push(outT);
    }
  }
  const spline = new HermiteSpline({ points, inTangents, outTangents, knots, closed });
  return { spline, knots, closed, alpha, warning };
}

/**
 * The spline of `model` (memoized). Never throws for a model the commands can make: a rule that cannot space the
 * knots by chord length (coincident neighbours with α > 0) falls back to α = 0 and says so in `warning`.
 */
export function built(model: SplineModel): Built {
  let b = cache.get(model);
  if (!b) {
    b = make(model);
    cache.set(model, b);
  }
  return b;
}

/**
 * The segment-local tangents of knot i of `spline` (its knots u, `count` points): inR = h_in·in_i,
 * outR = h_out·out_i (TechNote eq. [4]); an end knot of an open spline takes the spacing of its one side for both.
 */
export function knotR(
  spline: HermiteSpline,
  knots: ArrayLike<number>,
  count: number,
  closed: boolean,
  i: number,
): { inR: Vec; outR: Vec } {
  const [hIn, hOut] = spacing(knots, count, closed, i);
  const inT = spline.inTangent(i);
  const outT = spline.outTangent(i);
  const hi = hIn ?? hOut!;
  const ho = hOut ?? hIn!;
  return { inR: [hi * inT[0]!, hi * inT[1]!], outR: [ho * outT[0]!, ho * outT[1]!] };
}

/** The segment-local tangents of knot i as the built spline has them ({@link knotR}); zero without a spline. */
export function currentR(model: SplineModel, i: number): { inR: Vec; outR: Vec } {
  const b = built(model);
  if (!b.spline) return { inR: [0, 0], outR: [0, 0] };
  return knotR(b.spline, b.knots, model.knots.length, b.closed, i);
}

/** A curve the editor draws and measures: the spline, or segment mode's weighted segment (its t as the parameter). */
export type Curve = HermiteSpline | HermiteSegment;

const segmentCache = new WeakMap<SegmentModel, HermiteSegment>();

/**
 * Segment mode's curve, the weighted `HermiteSegment` P(t) = b1·P0 + b2·P1 + w·(b3·R0 + b4·R1), memoized; it draws
 * and measures itself (`drawTo`, `nearest`, `length`, `curvature`, `bounds`, …).
 */
export function builtSegment(model: SegmentModel): HermiteSegment {
  let segment = segmentCache.get(model);
  if (!segment) {
    const { p0, p1, r0, r1, weight } = model;
    segment = new HermiteSegment({ p0, p1, r0, r1, weight });
    segmentCache.set(model, segment);
  }
  return segment;
}

/** The rules offered, with their menu names. */
export const RULE_NAMES: Readonly<Record<TangentMethod, string>> = {
  'catmull-rom': 'Catmull–Rom',
  cardinal: 'Cardinal',
  'kochanek-bartels': 'Kochanek–Bartels (TCB)',
  natural: 'Natural (C2)',
  monotone: 'Monotone (PCHIP)',
  akima: 'Akima',
  makima: 'Modified Akima',
  'finite-difference': 'Finite difference',
};
