/**
 * Independent oracles for the animation tests: written from the specifications, sharing no code with src/animation.
 */
import type { Rng } from './rng.ts';

/** Strictly increasing times: a random start in [−2, 2] and spacings in [lo, hi]. */
export function randomTimes(r: Rng, n: number, lo = 0.1, hi = 2, start = r.uniform(-2, 2)): number[] {
  const t = [start];
  for (let i = 1; i < n; i++) t.push(t[i - 1]! + r.uniform(lo, hi));
  return t;
}

/**
 * glTF 2.0 Appendix C, CUBICSPLINE, verbatim: t_d = t_{k+1} − t_k, t = (t_c − t_k)/t_d,
 * v_t = (2t³ − 3t² + 1)·v_k + t_d·(t³ − 2t² + t)·b_k + (−2t³ + 3t²)·v_{k+1} + t_d·(t³ − t²)·a_{k+1}.
 * Outside the keys it clamps (the glTF rule). `a`, `b`: in- and out-tangents per key.
 */
export function gltfCubicSpline(tc: number, times: number[], v: number[][], a: number[][], b: number[][]): number[] {
  const n = times.length;
  if (tc <= times[0]!) return v[0]!.slice();
  if (tc >= times[n - 1]!) return v[n - 1]!.slice();
  let k = 0;
  while (times[k + 1]! <= tc) k++;
  const td = times[k + 1]! - times[k]!;
  const t = (tc - times[k]!) / td;
  const t2 = t * t;
  const t3 = t2 * t;
  return v[k]!.map(
    (_, j) =>
      (2 * t3 - 3 * t2 + 1) * v[k]![j]! +
      td * (t3 - 2 * t2 + t) * b[k]![j]! +
      (-2 * t3 + 3 * t2) * v[k + 1]![j]! +
      td * (t3 - t2) * a[k + 1]![j]!,
  );
}

/** glTF 2.0 Appendix C spherical linear interpolation, verbatim (a = arccos|d|, s = d/|d|). */
export function gltfSlerp(q0: number[], q1: number[], t: number): number[] {
  const d = q0.reduce((acc, x, i) => acc + x * q1[i]!, 0);
  const a = Math.acos(Math.min(1, Math.abs(d)));
  const s = d / Math.abs(d);
  if (a < 1e-9) return q0.slice();
  return q0.map((x, i) => (Math.sin(a * (1 - t)) / Math.sin(a)) * x + s * (Math.sin(a * t) / Math.sin(a)) * q1[i]!);
}

/**
 * CSS `cubic-bezier(x1, y1, x2, y2)` at progress p, by bisection on x(u) (60 halvings: u to 2⁻⁶⁰), independent of the
 * library's Newton solver. CSS Easing Functions Level 1 §2.2.
 */
export function cssCubicBezier(x1: number, y1: number, x2: number, y2: number, p: number): number {
  const bez = (a: number, b: number, u: number) => 3 * (1 - u) * (1 - u) * u * a + 3 * (1 - u) * u * u * b + u * u * u;
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < 60; i++) {
    const mid = 0.5 * (lo + hi);
    if (bez(x1, x2, mid) < p) lo = mid;
    else hi = mid;
  }
  return bez(y1, y2, 0.5 * (lo + hi));
}

/** CSS `linear()` stops evaluated at x (piecewise linear; inputs in [0, 1]). */
export function evalPolyline(stops: readonly { input: number; output: number }[], x: number): number {
  let j = 0;
  while (j + 2 < stops.length && stops[j + 1]!.input <= x) j++;
  const a = stops[j]!;
  const b = stops[j + 1]!;
  if (b.input === a.input) return b.output;
  return a.output + ((b.output - a.output) * (x - a.input)) / (b.input - a.input);
}

/** One-sided second derivatives at the ends of a cubic Hermite segment (F1): x″(0⁺) and x″(h⁻), per second². */
export function hermiteSecondDerivatives(x0: number, x1: number, m0: number, m1: number, h: number) {
  const r0 = h * m0;
  const r1 = h * m1;
  return {
    start: (-6 * x0 + 6 * x1 - 4 * r0 - 2 * r1) / (h * h),
    end: (6 * x0 - 6 * x1 + 2 * r0 + 4 * r1) / (h * h),
  };
}
