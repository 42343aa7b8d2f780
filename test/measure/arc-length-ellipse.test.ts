// The planar path of the arc-length bound (src/measure/arc-length-ellipse.ts): in 2-D the quadrature certifies each
// interval with the exact Bernstein ellipse through the nearest root of w = x′ + i·y′. These tests aim at what that
// path alone decides: roots of w near but outside the interval, clusters and double roots, w of degree 1 and 0, huge
// and tiny scales. The same curves embedded in 3-D (z = 0) take the disc path and must meet the same accuracy.
import { describe, expect, it } from 'vitest';
import type { SplineData } from '../../src/core/spline-data.ts';
import { HermiteSpline } from '../../src/index.ts';
import { lengthAt, parameterAtLength, segmentLength, splineLength } from '../../src/measure/arc-length.ts';
import { PLANAR_STATE, planarEllipse, planarSpeedRoots } from '../../src/measure/arc-length-ellipse.ts';
import { NOISE_FLOOR } from '../../src/measure/arc-length-quadrature.ts';
import { dataOf } from '../../src/spline.ts';
import { assertClose } from '../support/assert.ts';
import { refSegment } from '../support/reference-length.ts';
import { type Rng, rng, withSeed } from '../support/rng.ts';

type C = readonly [number, number];
const mul = (a: C, b: C): C => [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]];
const add = (a: C, b: C): C => [a[0] + b[0], a[1] + b[1]];
const scale = (a: C, k: number): C => [k * a[0], k * a[1]];

/**
 * The segment on knots [0, 1] with P(0) = 0 and P′(t) = w(t) = κ(t − r₁)(t − r₂) (or κ(t − r₁) when r₂ is null, κ
 * when both are), times `s`, in 2-D, or in 3-D with z = 0.
 */
function hodograph(kappa: C, r1: C | null, r2: C | null, s: number, dimension = 2): SplineData {
  // w = C0 + C1·t + C2·t².
  let c0: C = kappa;
  let c1: C = [0, 0];
  let c2: C = [0, 0];
  if (r1 !== null && r2 !== null) {
    c2 = kappa;
    c1 = scale(mul(kappa, add(r1, r2)), -1);
    c0 = mul(kappa, mul(r1, r2));
  } else if (r1 !== null) {
    c1 = kappa;
    c0 = scale(mul(kappa, r1), -1);
  }
  const end = add(add(c0, scale(c1, 1 / 2)), scale(c2, 1 / 3));
  const d1 = add(add(c0, c1), c2);
  const pad = (v: C) => (dimension === 3 ? [s * v[0], s * v[1], 0] : [s * v[0], s * v[1]]);
  return dataOf(
    new HermiteSpline({
      points: [pad([0, 0]), pad(end)],
      tangents: [pad(c0), pad(d1)],
      knots: [0, 1],
    }),
  );
}

/**
 * Reference ∫_{t0}^{t1} |P′| on segment 0: composite GL-20 on a mesh graded geometrically (50 halvings) towards each
 * cut (the real parts of the roots inside the interval, where √Q has its kinks or its narrow dips), with the speed
 * from `evaluateSegment` per coordinate (not the module's centred quartic). Its error is ≈ 1e-16 relative: a root at
 * distance δ from the axis is resolved by the cells of width ≈ δ about its real part.
 */
function reference(data: SplineData, cuts: readonly number[], t0 = 0, t1 = 1): number {
  return refSegment(data, 0, t0, t1, 20, 50, cuts);
}

/** A root near [0, 1]: real part in [−0.3, 1.3], imaginary part ±10^U(−9, 0), or exactly real (1 in 8). */
function nearRoot(r: Rng): C {
  const x = r.uniform(-0.3, 1.3);
  if (r.next() < 0.125) return [x, 0];
  return [x, (r.next() < 0.5 ? -1 : 1) * 10 ** r.uniform(-9, 0)];
}

const RELATIVE = [1e-4, 1e-8, 1e-12];

describe('planar ellipse bound (2-D): roots of w = x′ + i·y′ near the interval, against analytic and reference lengths', () => {
  it('double roots (Pythagorean-hodograph cubics): ∫|κ||t − r|² = |κ|(((1 − x)³ + x³)/3 + y²), also on sub-intervals', () => {
    // |w| = |κ|·|t − r|² is a polynomial, so the truth is exact; the coefficients of w hold a double root, which
    // rounding splits by ≈ √ε: the cluster path. Scales 1e-7 … 1e7, r at distances 1e-8 … 1 from [0, 1].
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 60; i++) {
        const root: C = [r.uniform(-0.5, 1.5), (r.next() < 0.5 ? -1 : 1) * 10 ** r.uniform(-8, 0)];
        const kappa: C = [r.uniform(-2, 2), r.uniform(-2, 2)];
        const s = 10 ** r.uniform(-7, 7);
        const k = s * Math.hypot(...kappa);
        const [x, y] = root;
        const primitive = (t: number) => k * (((t - x) ** 3 + x ** 3) / 3 + y * y * t);
        const truth = primitive(1);
        const t0 = r.uniform(0, 0.5);
        const t1 = r.uniform(0.5, 1);
        for (const dimension of [2, 3]) {
          const data = hodograph(kappa, root, root, s, dimension);
          for (const rel of RELATIVE) {
            const a = rel * truth;
            // The contract: within `a`, or the rounding floor 64ε of the value when that is larger.
            const tol = { abs: a + NOISE_FLOOR * truth };
            assertClose(splineLength(data, a), truth, tol, `case ${i}, ${dimension}-D, r=${root}, s=${s}, at ${rel}`);
            const sub = primitive(t1) - primitive(t0);
            assertClose(segmentLength(data, 0, t0, t1, a), sub, tol, `case ${i}, ${dimension}-D, [${t0}, ${t1}]`);
          }
        }
      }
    });
  });

  it('two distinct roots near, on or far from the interval, scales 1e-7 … 1e7: 2-D and 3-D within accuracy', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (let i = 0; i < 80; i++) {
        const r1 = nearRoot(r);
        // The second root: another near one, a mirror pair, or far away (a small leading coefficient in disguise).
        const pick = r.next();
        const r2: C =
          pick < 0.5 ? nearRoot(r) : pick < 0.75 ? [r1[0], -r1[1]] : [r.uniform(-1e4, 1e4), r.uniform(-1e4, 1e4)];
        const kappa: C = [r.uniform(-2, 2), r.uniform(-2, 2)];
        const s = 10 ** r.uniform(-7, 7) / (1 + Math.hypot(...r2));
        const data2 = hodograph(kappa, r1, r2, s, 2);
        const data3 = hodograph(kappa, r1, r2, s, 3);
        const truth = reference(data2, [r1[0], r2[0]]);
        const t0 = r.uniform(0, 0.5);
        const t1 = r.uniform(0.5, 1);
        const sub = reference(data2, [r1[0], r2[0]], t0, t1);
        for (const rel of RELATIVE) {
          const a = rel * truth;
          // Reference error ≈ 1e-16 relative; the rounding floor 64ε of the value is allowed by the contract.
          const tol = { abs: a + NOISE_FLOOR * truth };
          for (const [dimension, data] of [
            [2, data2],
            [3, data3],
          ] as const) {
            const what = `case ${i}, ${dimension}-D, r1=${r1}, r2=${r2}, s=${s}, at ${rel}`;
            assertClose(splineLength(data, a), truth, tol, what);
            assertClose(segmentLength(data, 0, t0, t1, a), sub, tol, `${what} on [${t0}, ${t1}]`);
            assertClose(lengthAt(data, t1, a), reference(data2, [r1[0], r2[0]], 0, t1), tol, `${what}: lengthAt`);
          }
          // The inverse lands within `a` in arc length (reference arc length at the returned parameter).
          const target = 0.37 * truth;
          const u = parameterAtLength(data2, target, a);
          assertClose(reference(data2, [r1[0], r2[0]], 0, u), target, tol, `case ${i}: inverse at ${rel}`);
        }
      }
    });
  });

  it('w of degree 1 (parabolas) and 0 (uniform lines), lines with w of degree 2, at scales 1e-7, 1, 1e7', () => {
    // (t, c·t²): |w| = √(1 + 4c²t²), length = (1/2)√(1 + 4c²) + asinh(2c)/(4c). A root of w at t = i/(2c).
    const parabola = (c: number) => 0.5 * Math.sqrt(1 + 4 * c * c) + Math.asinh(2 * c) / (4 * c);
    for (const s of [1e-7, 1, 1e7]) {
      for (const c of [1e-3, 0.1, 1, 30]) {
        // w = s·(t − i/(2c)): the curve (s·t²/2, −s·t/(2c)), speed (s/2c)·√(1 + 4c²t²).
        const data = hodograph([s, 0], [0, 1 / (2 * c)], null, 1, 2);
        const truth = (s / (2 * c)) * parabola(c);
        for (const rel of RELATIVE) {
          const a = rel * truth;
          assertClose(splineLength(data, a), truth, { abs: a + NOISE_FLOOR * truth }, `parabola c=${c}, s=${s}`);
        }
      }
      // Constant w: a line at uniform speed, length |κ|·s; w of degree 2 with real roots: a line that backtracks.
      const line = hodograph([3, -4], null, null, s, 2);
      assertClose(splineLength(line, 1e-12 * s), 5 * s, { rel: 1e-14 }, `uniform line at ${s}`);
      const back = hodograph([0.6, 0.8], [0.25, 0], [0.75, 0], s, 2);
      // Length = ∫₀¹ |(t − ¼)(t − ¾)| dt·s; (t − ¼)(t − ¾) = t² − t + 3/16 has the antiderivative F.
      const F = (t: number) => t ** 3 / 3 - t ** 2 / 2 + (3 / 16) * t;
      const tv = F(0.25) - F(0) - (F(0.75) - F(0.25)) + (F(1) - F(0.75));
      for (const rel of RELATIVE) {
        const a = rel * s * tv;
        assertClose(splineLength(back, a), s * tv, { abs: a + NOISE_FLOOR * s * tv }, `backtracking line, s=${s}`);
      }
    }
  });

  it('regression: GL-4 on an interval with ρ ≈ 13 errs by 6.7e-14; the n-point bound needs ρ^(2−2n), not ρ^(−2n)', () => {
    // Found by 50,000 seeded (segment, accuracy) pairs: Trefethen's Thm 19.3 counts n + 1 nodes, and with the exact
    // ellipse the missing factor ρ² ≈ 175 let GL-4 through with a bound of 5.5e-14 against an error of 6.7e-14.
    const k = 0.004529887969092992;
    const at = (v: number[]) => v.map((x) => k * x);
    const data = dataOf(
      new HermiteSpline({
        points: [at([-0.5596048436127603, -0.8422881946898997]), at([-0.17351536732167006, 0.39355537528172135])],
        tangents: [at([1.9240248827263713, -0.3263959279283881]), at([2.040290401317179, -1.3893618271686137])],
        knots: [0, 1],
      }),
    );
    const [t0, t1] = [0.42836941743735224, 0.5346024120226502];
    // The roots of w lie at 0.845 − 0.073i and 0.097 + 0.108i, far from [t0, t1]: no cut is needed there.
    const truth = reference(data, [], t0, t1);
    for (const a of [1e-12, 5.55e-14, 2e-14]) {
      assertClose(segmentLength(data, 0, t0, t1, a), truth, { abs: a + NOISE_FLOOR * truth }, `at ${a}`);
    }
  });

  it('the roots and certified ellipses: true roots lie outside every ellipse accepted (seeded, near-double roots too)', () => {
    const r = rng();
    withSeed(r.seed, () => {
      const state = new Float64Array(PLANAR_STATE);
      const out = new Float64Array(2);
      let accepted = 0;
      for (let i = 0; i < 2000; i++) {
        const r1 = nearRoot(r);
        const r2: C = r.next() < 0.3 ? [r1[0] + 10 ** r.uniform(-12, -4), r1[1]] : nearRoot(r);
        const data = hodograph([r.uniform(-2, 2), r.uniform(-2, 2)], r1, r2, 10 ** r.uniform(-7, 7), 2);
        planarSpeedRoots(data.coefficients, 0, state);
        expect(state[0]).toBe(2);
        for (let j = 0; j < 8; j++) expect(Number.isNaN(state[j])).toBe(false);
        const h = 2 ** -r.int(1, 12);
        const m = h + (1 - 2 * h) * r.next();
        if (!planarEllipse(state, m, h, out)) continue;
        accepted++;
        const rho = out[0]!;
        expect(rho).toBeGreaterThan(1);
        expect(out[1]).toBeGreaterThan(0);
        // The intended roots (the coefficients round them by ≈ ε·cond, inside δ) must be outside E_ρ: a(r) ≥ a(ρ).
        const axis = 0.5 * h * (rho + 1 / rho);
        for (const [x, y] of [r1, r2]) {
          const ar = 0.5 * (Math.hypot(x - m + h, y) + Math.hypot(x - m - h, y));
          expect(ar, `case ${i}: root (${x}, ${y}) vs [${m - h}, ${m + h}]`).toBeGreaterThanOrEqual(axis);
        }
      }
      expect(accepted).toBeGreaterThan(500);
      // Double roots at height y above the midpoint of an interval of half-width 100y: ρ_root − 1 ≈ 0.01 there, while
      // rounding splits the roots of w by ≈ √ε·|r| ≈ 1e-8 — comparable to y. Only their δ keeps the ellipse clear.
      let near = 0;
      for (const y of [1e-5, 3e-6, 1e-6, 3e-7, 1e-7]) {
        for (const x of [0.5, 0.3 + 1e-9, 0.7 - 3e-9]) {
          for (let j = 0; j < 16; j++) {
            const kappa: C = [Math.cos(j), Math.sin(j)];
            const root: C = [x, j % 2 === 0 ? y : -y];
            planarSpeedRoots(hodograph(kappa, root, root, 1, 2).coefficients, 0, state);
            for (const f of [1, 2, 5, 20, 100]) {
              const h = f * y;
              if (!planarEllipse(state, x, h, out)) continue;
              near++;
              const axis = 0.5 * h * (out[0]! + 1 / out[0]!);
              expect(Math.hypot(h, y), `double root (${x}, ${y}), h = ${h}`).toBeGreaterThanOrEqual(axis);
            }
          }
        }
      }
      expect(near).toBeGreaterThan(100);
    });
  });

  it('degenerate w: zero, constant, linear, exact double root at an end or inside; never NaN', () => {
    const state = new Float64Array(PLANAR_STATE);
    const out = new Float64Array(2);
    const zero = hodograph([0, 0], null, null, 1, 2);
    planarSpeedRoots(zero.coefficients, 0, state);
    expect([state[0], state[1]]).toEqual([0, 0]);
    expect(splineLength(zero, 1e-12)).toBe(0);
    const constant = hodograph([3, 4], null, null, 1, 2);
    planarSpeedRoots(constant.coefficients, 0, state);
    expect([state[0], state[1]]).toEqual([0, 5]);
    expect(planarEllipse(state, 0.5, 0.5, out)).toBe(true);
    expect([out[0], out[1]]).toEqual([512, 5]);
    // Exact double roots on [0, 1] (√Q = |κ|(t − x)², analytic, zero at x): the disc path takes over next to them.
    for (const x of [0, 0.5, 1]) {
      const data = hodograph([1, 1], [x, 0], [x, 0], 1, 2);
      const truth = (Math.SQRT2 * ((1 - x) ** 3 + x ** 3)) / 3;
      planarSpeedRoots(data.coefficients, 0, state);
      expect(state[0]).toBe(2);
      expect(planarEllipse(state, x === 1 ? 0.75 : 0.25, 0.25, out)).toBe(false);
      for (const rel of RELATIVE) {
        const a = rel * truth;
        assertClose(splineLength(data, a), truth, { abs: a + NOISE_FLOOR * truth }, `double root at ${x}, ${rel}`);
      }
    }
    // A cusp: a simple real root of w at ½ (speed |t − ½|·|t − ½ − 2i/3|), split at and integrated to the kink.
    const cusp = hodograph([1, 0], [0.5, 0], [0.5, 2 / 3], 1, 2);
    const truth = reference(cusp, [0.5]);
    for (const rel of RELATIVE) {
      const a = rel * truth;
      assertClose(splineLength(cusp, a), truth, { abs: a + NOISE_FLOOR * truth }, `cusp at ${rel}`);
    }
  });
});
