/**
 * Lottie spatial keys: a position that moves along a cubic Bézier path between two keys (the `to`/`ti` handles), at
 * the arc length given by the key's easing. This is not a Hermite function of time, so it is sampled: each segment is
 * split into pieces whose ends carry the exact position and velocity, and pieces are halved where the Hermite
 * interpolation is not within the tolerance of the exact motion at every check point (docs/lottie.md).
 *
 * The exact motion: with B(u) the Bézier (s_k, s_k + to, s_{k+1} + ti, s_{k+1}) of length L, s(u) its arc length and
 * e the easing Y(X⁻¹(x)) of the key's first dimension (lottie-web takes the first), the position at time fraction x
 * is B(s⁻¹(e(x)·L)) and its velocity is B′/|B′|·L·e′(x)/h. lottie-web itself walks a polyline of the Bézier, so what it
 * plays differs from this by that polyline's error (the e2e tests measure it).
 * @module
 */
import { createSplineData, evaluate, type SplineData } from '../core/spline-data.ts';
import { lengthAt, parameterAtLength, splineLength } from '../measure/arc-length.ts';
import { cubicBezierTrack } from './cubic-bezier.ts';
import type { LottieKey } from './lottie-keys.ts';

/** Check points per piece (interior, evenly spaced) at which the sampled motion is compared with the exact one. */
export const SPATIAL_CHECKS = 8;

/** Bisection depth at most: pieces no shorter than 2⁻²⁰ of a key interval. */
export const MAX_SPATIAL_DEPTH = 20;

/** The sampled keys of a spatial position property, and the worst error found at the check points. */
export interface SpatialSamples {
  readonly times: number[];
  readonly values: number[][];
  readonly inTangents: number[][];
  readonly outTangents: number[][];
  readonly interpolation: ('hermite' | 'step')[];
  readonly worstError: number;
}

interface Motion {
  readonly h: number;
  readonly length: number;
  readonly path: SplineData;
  readonly ease: ReturnType<typeof cubicBezierTrack> | null;
}

function motionOf(a: LottieKey, b: LottieKey, to: readonly number[], ti: readonly number[], h: number): Motion {
  const d = a.s.length;
  const points = new Float64Array(2 * d);
  const inT = new Float64Array(2 * d);
  const outT = new Float64Array(2 * d);
  for (let j = 0; j < d; j++) {
    points[j] = a.s[j]!;
    points[d + j] = b.s[j]!;
    outT[j] = 3 * (to[j] ?? 0);
    inT[d + j] = -3 * (ti[j] ?? 0);
  }
  const path = createSplineData(d, false, Float64Array.of(0, 1), points, inT, outT);
  const ox = a.o!.x[0]!;
  const oy = a.o!.y[0]!;
  const ix = a.i!.x[0]!;
  const iy = a.i!.y[0]!;
  const linear = ox === oy && ix === iy;
  return { h, length: splineLength(path, 1e-12), path, ease: linear ? null : cubicBezierTrack(ox, oy, ix, iy) };
}

const scratch = new Float64Array(64);
const derivative = new Float64Array(64);

/** The exact position (and velocity, per second) at time fraction x ∈ [0, 1] of a spatial segment. */
function exact(m: Motion, x: number, value: number[], velocity: number[], side = 0): void {
  const e = m.ease ? m.ease.valueScalar(x) : x;
  const de = m.ease ? m.ease.velocity(x)[0]! : 1;
  const d = m.path.dimension;
  const u = m.length > 0 ? parameterAtLength(m.path, e * m.length, 1e-10 * Math.max(m.length, 1e-300)) : x;
  evaluate(m.path, u, 0, scratch);
  evaluate(m.path, u, 1, derivative);
  let speed = 0;
  for (let j = 0; j < d; j++) speed += derivative[j]! ** 2;
  speed = Math.sqrt(speed);
  if (!(speed > 0)) {
    // A zero-length handle at an end: B′(u) ≈ B″·(u − end), so the direction is ±B″ (the limit of B′/|B′|).
    evaluate(m.path, u, 2, derivative);
    speed = Math.hypot(...Array.from(derivative.subarray(0, d))) * (side !== 0 ? side : u > 0.5 ? -1 : 1);
  }
  for (let j = 0; j < d; j++) {
    value[j] = scratch[j]!;
    velocity[j] = speed > 0 ? ((derivative[j]! / speed) * m.length * de) / m.h : 0;
  }
}

/**
 * The time fraction of an interior cusp of the path (B′(u) = 0 for 0 < u < 1, as when collinear handles overshoot
 * an end and the motion turns back), or null. The speed |B′| is minimized on 64 cells and refined by golden
 * section; a minimum below 1e-6·L is a cusp (golden section finds the double root of |B′|² to about √ε). Its time fraction x solves e(x)·L = s(u) by bisection.
 */
function cuspOf(m: Motion): number | null {
  if (!(m.length > 0)) return null;
  const d = m.path.dimension;
  const speed2 = (u: number) => {
    evaluate(m.path, u, 1, derivative);
    let q = 0;
    for (let j = 0; j < d; j++) q += derivative[j]! ** 2;
    return q;
  };
  let best = 0.5;
  let bestValue = Number.POSITIVE_INFINITY;
  for (let c = 1; c < 64; c++) {
    const q = speed2(c / 64);
    if (q < bestValue) {
      bestValue = q;
      best = c / 64;
    }
  }
  let lo = Math.max(best - 1 / 64, 0);
  let hi = Math.min(best + 1 / 64, 1);
  const g = (Math.sqrt(5) - 1) / 2;
  for (let step = 0; step < 80 && hi - lo > 1e-15; step++) {
    const a = hi - g * (hi - lo);
    const b = lo + g * (hi - lo);
    if (speed2(a) < speed2(b)) hi = b;
    else lo = a;
  }
  const u = (lo + hi) / 2;
  if (!(u > 1e-9 && u < 1 - 1e-9) || Math.sqrt(speed2(u)) > 1e-6 * m.length) return null;
  const target = lengthAt(m.path, u, 1e-10 * m.length) / m.length;
  let xl = 0;
  let xh = 1;
  for (let step = 0; step < 60; step++) {
    const x = (xl + xh) / 2;
    if ((m.ease ? m.ease.valueScalar(x) : x) < target) xl = x;
    else xh = x;
  }
  return (xl + xh) / 2;
}

/** Hermite value at fraction f ∈ [0, 1] of a piece of duration h between (p0, v0) and (p1, v1) (F1). */
function hermiteAt(p0: number, v0: number, p1: number, v1: number, h: number, f: number): number {
  const f2 = f * f;
  const f3 = f2 * f;
  return (2 * f3 - 3 * f2 + 1) * p0 + (f3 - 2 * f2 + f) * h * v0 + (-2 * f3 + 3 * f2) * p1 + (f3 - f2) * h * v1;
}

interface Sample {
  x: number;
  value: number[];
  velocity: number[];
}

/**
 * Adaptive bisection of [x0, x1]: a piece is kept when its Hermite interpolation is within `tolerance` of the exact
 * motion at `SPATIAL_CHECKS` interior points, or at depth `MAX_SPATIAL_DEPTH`; otherwise it is halved. Pieces go to
 * `out` in order (each with its start sample); returns the worst error found on the kept pieces.
 */
function refine(
  m: Motion,
  x0: number,
  x1: number,
  s0: { value: number[]; velocity: number[] },
  s1: { value: number[]; velocity: number[] },
  tolerance: number,
  depth: number,
  out: Sample[],
): number {
  const d = m.path.dimension;
  const duration = m.h * (x1 - x0);
  const value = new Array<number>(d);
  const velocity = new Array<number>(d);
  let error = 0;
  for (let c = 1; c <= SPATIAL_CHECKS; c++) {
    const f = c / (SPATIAL_CHECKS + 1);
    exact(m, x0 + f * (x1 - x0), value, velocity);
    let e2 = 0;
    for (let j = 0; j < d; j++) {
      e2 += (hermiteAt(s0.value[j]!, s0.velocity[j]!, s1.value[j]!, s1.velocity[j]!, duration, f) - value[j]!) ** 2;
    }
    error = Math.max(error, Math.sqrt(e2));
  }
  if (error <= tolerance || depth >= MAX_SPATIAL_DEPTH) {
    out.push({ x: x0, value: s0.value, velocity: s0.velocity });
    return error;
  }
  const xm = (x0 + x1) / 2;
  const mid = { value: new Array<number>(d), velocity: new Array<number>(d) };
  exact(m, xm, mid.value, mid.velocity);
  const left = refine(m, x0, xm, s0, mid, tolerance, depth + 1, out);
  return Math.max(left, refine(m, xm, x1, mid, s1, tolerance, depth + 1, out));
}

/**
 * Samples the keys of a spatial property (module header): every key stays a key, and each spatial segment is bisected
 * adaptively until its Hermite pieces are within `tolerance` at `SPATIAL_CHECKS` check points each (a measured worst
 * error, reported, not a proven bound); an interior cusp becomes a key. Hold keys give step segments.
 * @param spatial per segment, the `to`/`ti` handles (null for a segment without them: a straight path).
 */
export function sampleSpatial(
  keys: readonly LottieKey[],
  spatial: readonly ({ to: readonly number[]; ti: readonly number[] } | null)[],
  frameRate: number,
  tolerance: number,
): SpatialSamples {
  const d = keys[0]!.s.length;
  const out: SpatialSamples = {
    times: [],
    values: [],
    inTangents: [],
    outTangents: [],
    interpolation: [],
    worstError: 0,
  };
  let worst = 0;
  const push = (time: number, value: number[], vin: number[], vout: number[], how: 'hermite' | 'step') => {
    out.times.push(time);
    out.values.push(value);
    out.inTangents.push(vin);
    out.outTangents.push(vout);
    out.interpolation.push(how);
  };
  let incoming = new Array<number>(d).fill(0);
  for (let k = 0; k + 1 < keys.length; k++) {
    const a = keys[k]!;
    const b = keys[k + 1]!;
    const t0 = a.t / frameRate;
    const h = b.t / frameRate - t0;
    if (a.hold || !a.o || !a.i) {
      push(t0, [...a.s], incoming, new Array<number>(d).fill(0), 'step');
      incoming = new Array<number>(d).fill(0);
      continue;
    }
    const m = motionOf(a, b, spatial[k]?.to ?? [], spatial[k]?.ti ?? [], h);
    const cusp = cuspOf(m);
    const spans =
      cusp === null
        ? [[0, 1]]
        : [
            [0, cusp],
            [cusp, 1],
          ];
    for (const [si, [x0, x1]] of spans.entries()) {
      // One-sided velocities at the cusp: incoming at the end of span 0, outgoing at the start of span 1.
      const start = { value: new Array<number>(d), velocity: new Array<number>(d) };
      const end = { value: new Array<number>(d), velocity: new Array<number>(d) };
      exact(m, x0!, start.value, start.velocity, cusp !== null && si === 1 ? 1 : 0);
      exact(m, x1!, end.value, end.velocity, cusp !== null && si === 0 ? -1 : 0);
      if (si === 0) start.value = [...a.s];
      const pieces: Sample[] = [];
      worst = Math.max(worst, refine(m, x0!, x1!, start, end, tolerance, 0, pieces));
      for (const [p, piece] of pieces.entries()) {
        push(t0 + h * piece.x, piece.value, p === 0 ? incoming : piece.velocity, piece.velocity, 'hermite');
      }
      incoming = end.velocity;
    }
  }
  const last = keys[keys.length - 1]!;
  push(last.t / frameRate, [...last.s], incoming, new Array<number>(d).fill(0), 'hermite');
  return { ...out, worstError: worst };
}
