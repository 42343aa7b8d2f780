import { describe, expect, test } from 'vitest';
import { cssLinearStops } from '../../src/animation/css-easing.ts';
import { cubicBezierTrack, toCSSCubicBezier } from '../../src/animation/cubic-bezier.ts';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import { cssCubicBezier, evalPolyline } from '../support/animation.ts';
import { assertClose } from '../support/assert.ts';
import { rng, SEED } from '../support/rng.ts';

/** Parses `linear(…)` as CSS Easing Level 2 defines it: missing first/last inputs are 0% and 100%. */
function parseLinear(css: string): { input: number; output: number }[] {
  const m = /^linear\((.*)\)$/.exec(css);
  if (!m) throw new Error(`not a linear() easing: ${css}`);
  const parts = m[1]!.split(',').map((s) => s.trim().split(/\s+/));
  return parts.map((p, i) => ({
    output: Number(p[0]),
    input: p[1] === undefined ? (i === 0 ? 0 : 1) : Number(p[1].replace('%', '')) / 100,
  }));
}

/**
 * The largest |track − polyline| on a dense grid (100 001 points) plus just around every stop. The input of a jump
 * itself is skipped: there CSS takes the later stop, while the track may hold the earlier value for that one instant
 * (e.g. a loop's last key), and so are the ends, where the easing is the limit from inside (a loop that completes
 * its fourth cycle at x = 1 ends on the last value, although the track restarts at that instant).
 */
function denseError(track: KeyframeTrack, stops: { input: number; output: number }[]): number {
  let worst = 0;
  // Also 0 and 1: the easing takes the one-sided limits from inside [0, 1] there (checked ±1e-9 below).
  const jumps = new Set([
    0,
    1,
    ...stops.filter((s, j) => j > 0 && stops[j - 1]!.input === s.input).map((s) => s.input),
  ]);
  const probe = (x: number) => {
    if (x < 0 || x > 1 || jumps.has(x)) return;
    worst = Math.max(worst, Math.abs(track.value(x)[0]! - evalPolyline(stops, x)));
  };
  for (let i = 0; i <= 100_000; i++) probe(i / 100_000);
  probe(1e-12);
  probe(1 - 1e-12);
  for (const s of stops) for (const e of [-1e-9, 1e-9]) probe(s.input + e);
  return worst;
}

const tracks: [string, () => KeyframeTrack][] = [
  ['smoothstep (two flat keys)', () => new KeyframeTrack({ times: [0, 1], values: [0, 1], tangentMode: 'flat' })],
  ['CSS ease as a weighted track', () => cubicBezierTrack(0.25, 0.1, 0.25, 1)],
  ['overshooting back-out', () => new KeyframeTrack({ times: [0, 0.7, 1], values: [0, 1.1, 1], tangentMode: 'auto' })],
  [
    'random auto-clamped keys',
    () => {
      const r = rng(SEED);
      const times = [0, ...Array.from({ length: 6 }, () => r.next()).sort(), 1];
      return new KeyframeTrack({ times, values: times.map(() => r.uniform(-1, 2)) });
    },
  ],
  [
    'a step in the middle (a jump)',
    () =>
      new KeyframeTrack({
        times: [0, 0.4, 0.6, 1],
        values: [0, 0.3, 0.8, 1],
        interpolation: ['hermite', 'step', 'hermite', 'hermite'],
      }),
  ],
  [
    'a fast loop (4 cycles on [0, 1], seams jump)',
    () => new KeyframeTrack({ times: [0, 0.1, 0.25], values: [0, 1, 0.2], tangentMode: 'smooth', wrap: 'loop' }),
  ],
  [
    'ping-pong and weights',
    () =>
      new KeyframeTrack({
        times: [0.1, 0.5],
        values: [0, 1],
        tangentMode: 'weighted',
        inWeights: 0.8,
        outWeights: 0.1,
        inTangents: [0, 0],
        outTangents: [3, 0],
        wrap: 'ping-pong',
      }),
  ],
];

describe('CSS linear() export', () => {
  test.each(tracks)('%s: within the tolerance everywhere, and the reported error bounds the dense error', (_, make) => {
    const track = make();
    for (const tolerance of [1e-2, 1e-3, 1e-4]) {
      const result = cssLinearStops(track, { tolerance });
      const stops = parseLinear(result.css);
      expect(stops).toEqual(result.stops.map((s) => ({ input: s.input, output: s.output })));
      expect(result.maxError).toBeLessThanOrEqual(tolerance);
      // The dense check can only find less than the exact maximum (up to ~1e-15 rounding of the evaluation).
      const dense = denseError(track, stops);
      expect(dense).toBeLessThanOrEqual(result.maxError + 1e-12);
      // And the exact maximum is attained: dense sampling gets close to it (the greedy fills the budget).
      expect(dense).toBeGreaterThan(result.maxError * 0.5);
      for (let j = 1; j < stops.length; j++) expect(stops[j]!.input).toBeGreaterThanOrEqual(stops[j - 1]!.input);
    }
  });

  test('few stops: about tolerance^(−1/2), and no more than uniformly spaced stops need', () => {
    const track = tracks[0]![1]();
    const coarse = cssLinearStops(track, { tolerance: 1e-2 }).stops.length;
    const fine = cssLinearStops(track, { tolerance: 1e-4 }).stops.length;
    expect(fine / coarse).toBeGreaterThan(6);
    expect(fine / coarse).toBeLessThan(14);
    // Uniform stops on smoothstep: the chord error of x²-like curvature |f″| ≤ 6 is 6·Δ²/8 ⇒ Δ = √(8·1e-4/6).
    const uniform = Math.ceil(1 / Math.sqrt((8 * 1e-4) / 6)) + 1;
    expect(fine).toBeLessThanOrEqual(uniform);
    expect(cssLinearStops(new KeyframeTrack({ times: [0, 1], values: [0, 1], interpolation: 'linear' })).css).toBe(
      'linear(0, 1)',
    );
  });

  test('a jump becomes two stops at the same input', () => {
    const track = tracks[4]![1]();
    const { stops } = cssLinearStops(track, { tolerance: 1e-3 });
    const at = stops.filter((s) => s.input === 0.6);
    expect(at.map((s) => s.output)).toEqual([0.3, 0.8]);
  });

  test('rejects what is not a 1-D track or not a tolerance', () => {
    const t2 = new KeyframeTrack({
      times: [0, 1],
      values: [
        [0, 0],
        [1, 1],
      ],
    });
    expect(() => cssLinearStops(t2)).toThrow(/needs a 1-D vector track, got a 2-D vector track/);
    expect(() => cssLinearStops({} as never)).toThrow(TypeError);
    expect(() => cssLinearStops(tracks[0]![1](), { tolerance: 0 })).toThrow(/tolerance must be > 0, got 0/);
    expect(() => cssLinearStops(tracks[0]![1](), { tolerance: Number.NaN })).toThrow(RangeError);
  });
});

describe('CSS cubic-bezier() export', () => {
  const curve = (css: string) => css.match(/-?[\d.]+(e-?\d+)?/g)!.map(Number) as [number, number, number, number];

  test('a Hermite or weighted pair of keys (0, 0) → (1, 1) is exactly its cubic-bezier', () => {
    const r = rng(SEED + 1);
    for (let run = 0; run < 50; run++) {
      const weighted = run % 2 === 1;
      const [m0, m1] = [r.uniform(-3, 6), r.uniform(-3, 6)];
      const track = new KeyframeTrack({
        times: [0, 1],
        values: [0, 1],
        inTangents: [m0, m1],
        outTangents: [m0, m1],
        tangentMode: weighted ? 'weighted' : 'free',
        outWeights: [r.uniform(0.05, 1), 0.5],
        inWeights: [0.5, r.uniform(0.05, 1)],
      });
      const css = toCSSCubicBezier(track)!;
      const [x1, y1, x2, y2] = curve(css);
      for (let i = 0; i <= 200; i++) {
        const p = i / 200;
        // The library solves the time cubic by Newton, the oracle by bisection: both to ~1e-16 in u; the slope of the
        // value in u is ≤ ~20, so 1e-13.
        assertClose(track.value(p)[0]!, cssCubicBezier(x1, y1, x2, y2, p), { abs: 1e-13 }, `${css} at ${p}`);
      }
    }
  });

  test('the named CSS easings round-trip through cubicBezierTrack', () => {
    const named: [number, number, number, number][] = [
      [0.25, 0.1, 0.25, 1],
      [0.42, 0, 1, 1],
      [0, 0, 0.58, 1],
      [0.42, 0, 0.58, 1],
      [0.68, -0.6, 0.32, 1.6],
    ];
    for (const [x1, y1, x2, y2] of named) {
      const track = cubicBezierTrack(x1, y1, x2, y2);
      for (let i = 0; i <= 100; i++) {
        const p = i / 100;
        assertClose(
          track.value(p)[0]!,
          cssCubicBezier(x1, y1, x2, y2, p),
          { abs: 1e-13 },
          `(${x1}, ${y1}, ${x2}, ${y2}) at ${p}`,
        );
      }
      const back = curve(toCSSCubicBezier(track)!);
      // y1 goes through the slope y1/x1 and back: one rounding each way.
      for (const [k, v] of [x1, y1, x2, y2].entries())
        assertClose(back[k]!, v, { abs: 1e-15, rel: 4e-16 }, `component ${k}`);
    }
  });

  test('anything else is null', () => {
    expect(toCSSCubicBezier(new KeyframeTrack({ times: [0, 0.5, 1], values: [0, 0.5, 1] }))).toBeNull();
    expect(toCSSCubicBezier(new KeyframeTrack({ times: [0, 1], values: [0, 2] }))).toBeNull();
    expect(toCSSCubicBezier(new KeyframeTrack({ times: [0, 2], values: [0, 1] }))).toBeNull();
    expect(toCSSCubicBezier(new KeyframeTrack({ times: [0, 1], values: [0, 1], interpolation: 'step' }))).toBeNull();
    expect(toCSSCubicBezier(new KeyframeTrack({ times: [0, 1], values: [0, 1], interpolation: 'linear' }))).toBe(
      'cubic-bezier(0, 0, 1, 1)',
    );
    expect(() => cubicBezierTrack(0, 1, 0.5, 1)).toThrow(/x1 = 0 needs y1 = 0/);
    expect(() => cubicBezierTrack(1.2, 0, 0.5, 1)).toThrow(/x1 must be in \[0, 1\], got 1.2/);
  });
});
