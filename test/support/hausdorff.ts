/**
 * An independent measure of the Hausdorff distance between curves, for the approximation tests: both curves are
 * sampled densely (the library's certificates are not used), and each directed distance is
 * max_i dist(x_i, polyline of Y's samples). Y's chords are within their sagitta (gap²·κ/8) of Y; between two x samples
 * the distance, a smooth function where both curves are smooth, can exceed the sampled maximum by O(gap²·Δκ), both far
 * below the tolerances tested with the densities used (and `directedWithGap` adds the 1-Lipschitz half-gap term where a
 * strict upper bound is wanted at a coarse tolerance). Edges are
 * bucketed in a grid of cells of `reach`, so only distances ≤ reach are resolved (larger ones report `reach`, which
 * fails any test whose tolerance is below it).
 */
import type { HermiteSpline } from '../../src/spline.ts';

/** Dense samples of a curve as a flat [x0, y0, x1, y1, …] polyline. */
export type Samples = Float64Array;

/** `perSegment` samples per segment of a spline (the ends included, the closing point repeated when closed). */
export function sampleSpline(spline: HermiteSpline, perSegment: number): Samples {
  const knots = spline.knots;
  const n = knots.length - 1;
  const out = new Float64Array(2 * (n * perSegment + 1));
  let k = 0;
  for (let s = 0; s < n; s++) {
    for (let j = 0; j < perSegment; j++) {
      const p = spline.point(knots[s]! + ((knots[s + 1]! - knots[s]!) * j) / perSegment);
      out[k++] = p[0]!;
      out[k++] = p[1]!;
    }
  }
  const end = spline.point(knots[n]!);
  out[k++] = end[0]!;
  out[k++] = end[1]!;
  return out;
}

/** Samples of the exact offset set p(u) + d·n(u) of a spline, n = (−y′, x′)/|p′|, skipping points where p′ = 0. */
export function sampleOffset(spline: HermiteSpline, d: number, perSegment: number): Samples[] {
  const knots = spline.knots;
  const n = knots.length - 1;
  const runs: Samples[] = [];
  let run: number[] = [];
  let last: [number, number] | null = null;
  for (let s = 0; s < n; s++) {
    last = null;
    for (let j = 0; j <= perSegment; j++) {
      // Inside each segment only (the one-sided derivative), so that G0 knots give both normals.
      const t = j / perSegment;
      const u = knots[s]! + (knots[s + 1]! - knots[s]!) * Math.min(Math.max(t, 1e-12), 1 - 1e-12);
      const p = spline.point(u);
      const v = spline.derivative(u, 1);
      const len = Math.hypot(v[0]!, v[1]!);
      if (!(len > 1e-300)) continue;
      // A reversal of the direction (a zero of p′ inside the segment) is a jump of the normal: a new run.
      if (last && last[0] * v[0]! + last[1] * v[1]! < 0) {
        runs.push(Float64Array.from(run));
        run = [];
      }
      last = [v[0]! / len, v[1]! / len];
      run.push(p[0]! - (d * v[1]!) / len, p[1]! + (d * v[0]!) / len);
    }
    runs.push(Float64Array.from(run));
    run = [];
  }
  return runs;
}

function largestGap(xs: Samples): number {
  let g = 0;
  for (let i = 2; i < xs.length; i += 2) g = Math.max(g, Math.hypot(xs[i]! - xs[i - 2]!, xs[i + 1]! - xs[i - 1]!));
  return g;
}

function segmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const lx = bx - ax;
  const ly = by - ay;
  const l2 = lx * lx + ly * ly;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * lx + (py - ay) * ly) / l2)) : 0;
  return Math.hypot(px - ax - t * lx, py - ay - t * ly);
}

/** Directed distance sup over X of dist(x, Y) (upper bound as in the module comment), capped at `reach`. */
export function directed(xs: readonly Samples[], ys: readonly Samples[], reach: number): number {
  const cells = new Map<string, [Samples, number][]>();
  const key = (x: number, y: number) => `${Math.floor(x / reach)},${Math.floor(y / reach)}`;
  for (const y of ys) {
    for (let i = 0; i + 3 < y.length; i += 2) {
      const x0 = Math.floor(Math.min(y[i]!, y[i + 2]!) / reach);
      const x1 = Math.floor(Math.max(y[i]!, y[i + 2]!) / reach);
      const y0 = Math.floor(Math.min(y[i + 1]!, y[i + 3]!) / reach);
      const y1 = Math.floor(Math.max(y[i + 1]!, y[i + 3]!) / reach);
      for (let cx = x0; cx <= x1; cx++) {
        for (let cy = y0; cy <= y1; cy++) {
          const k = `${cx},${cy}`;
          const list = cells.get(k);
          if (list) list.push([y, i]);
          else cells.set(k, [[y, i]]);
        }
      }
    }
    if (y.length === 2) cells.set(key(y[0]!, y[1]!), [...(cells.get(key(y[0]!, y[1]!)) ?? []), [y, -1]]);
  }
  let worst = 0;
  for (const x of xs) {
    for (let i = 0; i < x.length; i += 2) {
      const px = x[i]!;
      const py = x[i + 1]!;
      const cx = Math.floor(px / reach);
      const cy = Math.floor(py / reach);
      let best = reach;
      for (let dx = -1; dx <= 1; dx++) {
        for (let dy = -1; dy <= 1; dy++) {
          for (const [y, j] of cells.get(`${cx + dx},${cy + dy}`) ?? []) {
            const dist =
              j < 0
                ? Math.hypot(px - y[0]!, py - y[1]!)
                : segmentDistance(px, py, y[j]!, y[j + 1]!, y[j + 2]!, y[j + 3]!);
            if (dist < best) best = dist;
          }
        }
      }
      worst = Math.max(worst, best);
    }
    worst = Math.max(worst, 0);
  }
  return worst;
}

/** {@link directed} plus half the largest gap between consecutive x samples: a strict upper bound (up to sagitta). */
export function directedWithGap(xs: readonly Samples[], ys: readonly Samples[], reach: number): number {
  let gap = 0;
  for (const x of xs) gap = Math.max(gap, largestGap(x));
  return directed(xs, ys, reach) + gap / 2;
}

/** The measured Hausdorff distance, both directions (each an upper bound as in the module comment). */
export function hausdorff(a: readonly Samples[], b: readonly Samples[], reach: number): number {
  return Math.max(directed(a, b, reach), directed(b, a, reach));
}
