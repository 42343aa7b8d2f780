import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { lengthAt, splineLength } from '../../src/measure/arc-length.ts';
import { dataOf } from '../../src/spline.ts';
import { angleAbout, rotationMinimizingFrames } from '../../src/sweep/frames.ts';
import { frenetFrames } from '../../src/sweep/frenet.ts';
import { assertClose } from '../support/assert.ts';
import { helix } from '../support/oracles.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';
import { cross, dot, linspace, orthonormalityError, rotationVector } from '../support/sweep.ts';

const at = (a: Float64Array, j: number) => a.subarray(3 * j, 3 * j + 3);
const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>) => {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
};

/** A random 3-D spline: 4–9 points in [−1, 1]³, catmull-rom (centripetal), open or closed. */
function randomPath(r: ReturnType<typeof rng>, closed: boolean): HermiteSpline {
  return HermiteSpline.interpolate(r.points(r.int(4, 9), 3), { alpha: 0.5, closed });
}

describe('orthonormality', () => {
  test('RMF and Frenet frames are orthonormal and right-handed to 1e-12 on random paths', () => {
    // Tolerance: each frame is normalized and made orthogonal by one Gram–Schmidt step and a cross product, so the
    // error is a few ε (measured ≤ 1e-15); 1e-12 is the contract of docs/design.md §7.6.
    const r = rng(SEED);
    withSeed(SEED, () => {
      for (let trial = 0; trial < 20; trial++) {
        const path = randomPath(r, trial % 2 === 1);
        const [u0, uN] = path.domain;
        const us = Array.from({ length: 50 }, () => r.uniform(u0 - 0.5, uN + 0.5)).sort((a, b) => a - b);
        expect(orthonormalityError(rotationMinimizingFrames(path, us))).toBeLessThan(1e-12);
        expect(orthonormalityError(frenetFrames(path, us))).toBeLessThan(1e-12);
      }
    });
  });
});

describe('rotation about the tangent: RMF against Frenet on a helix', () => {
  // H(t) = (cos t, sin t, t/2): curvature a/(a² + b²) = 0.8, torsion τ = b/(a² + b²) = 0.4 per length, speed √1.25.
  const a = 1;
  const b = 0.5;
  const tau = b / (a * a + b * b);
  const perTurn = 64;
  const h = (2 * Math.PI) / perTurn;
  const path = helix(perTurn, 2, a, b);
  const [u0, uN] = path.domain;
  const knots = path.knots;

  /** Max over steps inside one segment of |ω·T_mid/Δs − expected|, with ω the rotation vector between frames. */
  function twistRates(m: number) {
    const us = linspace(u0, uN, m);
    const rmf = rotationMinimizingFrames(path, us);
    const frenet = frenetFrames(path, us);
    let rmfRate = 0;
    let frenetError = 0;
    let ds = 0;
    for (let j = 0; j < m - 1; j++) {
      // Frenet frames of a C1 spline jump at knots (P″ jumps there), so steps across a knot are skipped.
      if (us[j + 1]! >= knots[path.locate(us[j]!).segment + 1]!) continue;
      const mid = 0.5 * (us[j]! + us[j + 1]!);
      const d1 = path.derivative(mid, 1);
      const c = cross(d1, 0, path.derivative(mid, 2), 0);
      const torsion = dot(c, 0, path.derivative(mid, 3), 0) / dot(c, 0, c, 0); // the spline's own τ
      ds = Math.hypot(...d1) * (us[j + 1]! - us[j]!);
      for (const [frames, isRmf] of [
        [rmf, true],
        [frenet, false],
      ] as const) {
        const t = [0, 1, 2].map((k) => frames.tangents[3 * j + k]! + frames.tangents[3 * j + 3 + k]!);
        const rate = dot(rotationVector(frames, j), 0, t, 0) / Math.hypot(...t) / ds;
        if (isRmf) rmfRate = Math.max(rmfRate, Math.abs(rate));
        else frenetError = Math.max(frenetError, Math.abs(rate - torsion));
      }
    }
    return { rmfRate, frenetError, ds };
  }

  test('RMF: ω·T = 0 between consecutive frames; Frenet: ω·T = τ·Δs (second-order measurements)', () => {
    // ω from two frames Δs apart equals ∫Ω ds up to O(|Ω|³Δs³) (the commutator terms of the product of rotations)
    // and T_mid differs from the mean tangent by O(κ²Δs²), so |ω·T|/Δs errs by O(|Ω|³Δs²) with |Ω| = √(κ²+τ²) < 1:
    // the tolerance is Δs². Both errors must also fall by ≈ 4 when Δs halves, which shows they are the
    // measurement's and not the frames'. Frenet's rate, for contrast, is τ ≈ 0.4.
    const coarse = twistRates(2001);
    const fine = twistRates(4001);
    expect(coarse.rmfRate).toBeLessThan(coarse.ds ** 2);
    expect(coarse.frenetError).toBeLessThan(coarse.ds ** 2);
    expect(coarse.rmfRate / fine.rmfRate).toBeGreaterThan(3.5);
    expect(coarse.frenetError / fine.frenetError).toBeGreaterThan(3.5);
  });

  test('Frenet normal points to the axis; RMF turns against it at −τ per unit length (analytic helix)', () => {
    // The spline interpolates H with exact tangents, so |P″ − H″| ≤ h²/12·max|H⁗| = h²/12 (|H⁗| = a = 1, |H″| = 1):
    // N, the direction of P″'s normal part, is within ≈ 2·h²/12 = h²/6 of H's. RMF depends on the tangents only
    // (error O(h³)) and is computed to ≤ 1e-10, so the angle from the Frenet to the RMF normal, which for H is
    // θ0 − τ·s, carries the same h²/6.
    const us = linspace(u0, uN, 777);
    const frenet = frenetFrames(path, us);
    const rmf = rotationMinimizingFrames(path, us);
    const speed = Math.hypot(a, b);
    let previous = 0;
    let start = 0;
    for (let j = 0; j < us.length; j++) {
      const t = us[j]!;
      const towardsAxis = [-Math.cos(t), -Math.sin(t), 0];
      for (let k = 0; k < 3; k++)
        assertClose(frenet.normals[3 * j + k]!, towardsAxis[k]!, { abs: h ** 2 / 6 }, `N[${j}]`);
      let angle = angleAbout(at(frenet.tangents, j), at(frenet.normals, j), at(rmf.normals, j));
      if (j === 0) start = previous = angle;
      angle += 2 * Math.PI * Math.round((previous - angle) / (2 * Math.PI));
      previous = angle;
      assertClose(angle - start, -tau * speed * (t - u0), { abs: h ** 2 / 6 }, `RMF−Frenet angle at u = ${t}`);
    }
  });

  test('RMF frames do not depend on how densely us samples the path', () => {
    // The transport runs on its own grid (16 steps per knot interval, halved where T turns > 0.05 rad); requested
    // parameters only add steps. Measured differences 5e-11 over 11 rad of turning; 1e-9 leaves margin.
    const sparse = rotationMinimizingFrames(path, [u0, 3, uN]);
    const dense = rotationMinimizingFrames(path, linspace(u0, uN, 4001));
    const last = 4000;
    expect(maxDiff(at(sparse.normals, 2), at(dense.normals, last))).toBeLessThan(1e-9);
    expect(maxDiff(at(sparse.tangents, 2), at(dense.tangents, last))).toBeLessThan(1e-15);
  });
});

describe('closed paths', () => {
  const r = rng(SEED ^ 0x51);
  const loops = Array.from({ length: 6 }, () => randomPath(r, true));

  test('the frame closes after the twist correction, and the correction is linear in arc length', () => {
    withSeed(SEED ^ 0x51, () => {
      for (const path of loops) {
        const [u0, uN] = path.domain;
        const us = linspace(u0, uN, 301);
        const frames = rotationMinimizingFrames(path, us);
        const raw = rotationMinimizingFrames(path, us, { closure: 'none' });
        // Same point, and the closing twist φ undone exactly: rounding of one rotation, 1e-12.
        for (const key of ['tangents', 'normals', 'binormals'] as const) {
          expect(maxDiff(at(frames[key], 0), at(frames[key], 300))).toBeLessThan(1e-12);
        }
        const phi = angleAbout(at(raw.tangents, 300), at(raw.normals, 300), at(raw.normals, 0));
        expect(Math.abs(phi)).toBeGreaterThan(1e-6); // the test is not vacuous: the raw frame does not close
        const data = dataOf(path);
        const L = splineLength(data, 1e-13);
        for (let j = 0; j <= 300; j += 30) {
          const share = angleAbout(at(raw.tangents, j), at(raw.normals, j), at(frames.normals, j));
          // The share is φ·s(u)/L; both sides use arc length to ≤ 1e-12 relative, so they agree to ~1e-11 (φ ≤ π).
          assertClose(share, (phi * lengthAt(data, us[j]!, 1e-13)) / L, { abs: 1e-8 }, `twist share at u = ${us[j]}`);
        }
      }
    });
  });

  test("closure: 'parameter' spreads the twist linearly in u", () => {
    const path = loops[0]!;
    const [u0, uN] = path.domain;
    const us = linspace(u0, uN, 41);
    const frames = rotationMinimizingFrames(path, us, { closure: 'parameter' });
    const raw = rotationMinimizingFrames(path, us, { closure: 'none' });
    const phi = angleAbout(at(raw.tangents, 40), at(raw.normals, 40), at(raw.normals, 0));
    for (let j = 0; j <= 40; j++) {
      const share = angleAbout(at(raw.tangents, j), at(raw.normals, j), at(frames.normals, j));
      assertClose(share, (phi * (us[j]! - u0)) / (uN - u0), { abs: 1e-12 }, `share at ${j}`);
    }
  });

  test('frames continue consistently past the seam of a closed path (period-periodic)', () => {
    const path = loops[1]!;
    const [u0, uN] = path.domain;
    const P = uN - u0;
    const us = [u0 + 0.3, u0 + 0.3 + P, u0 + 0.3 + 2 * P];
    const frames = rotationMinimizingFrames(path, us);
    // Each turn adds φ·1 of correction to a raw frame that lost φ: equal to rounding (1e-11 over 3 turns).
    expect(maxDiff(at(frames.normals, 0), at(frames.normals, 1))).toBeLessThan(1e-11);
    expect(maxDiff(at(frames.normals, 0), at(frames.normals, 2))).toBeLessThan(1e-11);
  });
});

describe('roll and the initial normal', () => {
  const path = HermiteSpline.interpolate([
    [0, 0, 0],
    [1, 0.5, 1],
    [2, 1.5, 1],
    [3, 1, 0],
  ]);
  const us = linspace(0, 3, 31);
  const base = rotationMinimizingFrames(path, us);

  test('a constant roll c turns N towards B by c: N′ = N cos c + B sin c', () => {
    const c = 0.7;
    const rolled = rotationMinimizingFrames(path, us, { roll: c });
    for (let j = 0; j < us.length; j++) {
      for (let k = 0; k < 3; k++) {
        const expected = base.normals[3 * j + k]! * Math.cos(c) + base.binormals[3 * j + k]! * Math.sin(c);
        assertClose(rolled.normals[3 * j + k]!, expected, { abs: 1e-14 }, `N[${j}][${k}]`);
      }
    }
  });

  test('a per-knot roll track takes its values at the knots and is a Hermite track in between', () => {
    const roll = [0, 1, -0.5, 2];
    const sorted = [0, 1, 1.5, 2, 3];
    const rolled = rotationMinimizingFrames(path, sorted, { roll });
    const plain = rotationMinimizingFrames(path, sorted);
    const track = HermiteSpline.interpolate(
      roll.map((x) => [x]),
      { knots: [0, 1, 2, 3] },
    );
    for (let j = 0; j < 5; j++) {
      const angle = angleAbout(at(plain.tangents, j), at(plain.normals, j), at(rolled.normals, j));
      const expected = j === 2 ? track.point(1.5)[0]! : roll[[0, 1, -1, 2, 3][j]!]!;
      const wrapped = expected - 2 * Math.PI * Math.round(expected / (2 * Math.PI));
      assertClose(angle, wrapped, { abs: 1e-13 }, `roll at ${j}`);
    }
  });

  test('a closed path with n + 1 roll values winds: a full 2π twist still closes', () => {
    const loop = HermiteSpline.interpolate(
      [
        [1, 0, 0],
        [0, 1, 0.3],
        [-1, 0, 0],
        [0, -1, -0.3],
      ],
      { closed: true, method: 'natural' },
    );
    const [u0, uN] = loop.domain;
    const ls = linspace(u0, uN, 9);
    // Values at the knots 0…4 rising linearly to 2π: the track is exactly r(u) = (π/2)·u (a linear winding plus a
    // periodic spline through zeros).
    const wound = rotationMinimizingFrames(loop, ls, { roll: [0, 0.5, 1, 1.5, 2].map((x) => x * Math.PI) });
    const plain = rotationMinimizingFrames(loop, ls);
    expect(maxDiff(at(wound.normals, 0), at(wound.normals, 8))).toBeLessThan(1e-12);
    // Halfway round (u = 2 of 4), the winding has added π.
    const half = angleAbout(at(plain.tangents, 4), at(plain.normals, 4), at(wound.normals, 4));
    assertClose(Math.abs(half), Math.PI, { abs: 1e-12 }, 'half-way roll');
  });

  test('options.normal sets N at us[0] (orthogonalized); the default is the least aligned axis', () => {
    const given = rotationMinimizingFrames(path, [0], { normal: [0, 0, 5] });
    const t = at(given.tangents, 0);
    const n = [0, 0, 5].map((x, k) => x - dot([0, 0, 5], 0, t, 0) * t[k]!);
    const len = Math.hypot(...n);
    for (let k = 0; k < 3; k++) assertClose(given.normals[k]!, n[k]! / len, { abs: 1e-15 }, `N[${k}]`);
    // T(0) ∝ (1, 0.x, 1.x): its smallest component is y, so the default N is e_y orthogonalized.
    const e = [0, 1, 0].map((x, k) => x - t[1]! * t[k]!);
    const el = Math.hypot(...e);
    for (let k = 0; k < 3; k++) assertClose(base.normals[k]!, e[k]! / el, { abs: 1e-15 }, `default N[${k}]`);
  });
});

describe('degenerate paths', () => {
  test('a straight path: frames are finite and constant, and Frenet falls back to the RMF rule', () => {
    const line = HermiteSpline.interpolate([
      [0, 0, 0],
      [1, 2, 3],
      [3, 6, 9],
    ]);
    const us = linspace(-0.5, 2.5, 25);
    const rmf = rotationMinimizingFrames(line, us);
    const frenet = frenetFrames(line, us);
    expect(orthonormalityError(frenet)).toBeLessThan(1e-12);
    // Zero curvature everywhere: Frenet has no binormal and takes the RMF's initial-normal rule, then transports
    // it (exactly constant on a line). Both are the same frames to rounding.
    for (const key of ['tangents', 'normals', 'binormals'] as const) {
      expect(maxDiff(frenet[key], rmf[key])).toBeLessThan(1e-15);
      expect(maxDiff(rmf[key].subarray(0, 3), rmf[key].subarray(3 * 24))).toBeLessThan(1e-15);
    }
  });

  test('a straight start before a curve: Frenet transports the first defined frame backwards', () => {
    const path = new HermiteSpline({
      points: [
        [0, 0, 0],
        [1, 0, 0],
        [2, 1, 1],
      ],
      tangents: [
        [1, 0, 0],
        [1, 0, 0],
        [1, 1, 1],
      ],
    });
    const frenet = frenetFrames(path, [0, 0.5, 1.5]);
    expect(orthonormalityError(frenet)).toBeLessThan(1e-12);
    // Segment 0 is a straight line (no binormal): its frames are the one at u = 1.5 carried back by parallel
    // transport, which on a line is constant: equal to rounding, and orthogonal to the line.
    expect(maxDiff(at(frenet.normals, 0), at(frenet.normals, 1))).toBeLessThan(1e-15);
    expect(Math.abs(frenet.normals[0]!)).toBeLessThan(1e-15);
    // Parallel transport from u = 1.5 back to 0.5 keeps N in the plane spanned by N(1.5) and the tangents there.
    expect(orthonormalityError(frenetFrames(path, [1.5]))).toBeLessThan(1e-12);
  });

  test('a cusp (the path stops and turns back): T jumps to the other side, RMF turns minimally, nothing is NaN', () => {
    // Segment 0 arrives at (1, 0, 0) along +x with zero speed; segment 1 leaves it back towards the origin, also
    // with zero speed: P′(1) = 0 on both sides.
    const cusp = new HermiteSpline({
      points: [
        [0, 0, 0],
        [1, 0, 0],
        [0, 0.2, 0.1],
      ],
      tangents: [
        [1, 0.3, 0],
        [0, 0, 0],
        [-1, 0, 0],
      ],
    });
    const us = [0.5, 0.999, 1, 1.001, 1.5];
    const rmf = rotationMinimizingFrames(cusp, us);
    const frenet = frenetFrames(cusp, us);
    expect(orthonormalityError(rmf)).toBeLessThan(1e-12);
    expect(orthonormalityError(frenet)).toBeLessThan(1e-12);
    // The tangent before the cusp points +x, after it back towards −x: the directions P″ gives on each side.
    // One-sided limits at the cusp: −P″ of segment 0 at its end, ∝ (4, −0.6, 0), and +P″ of segment 1 at its start,
    // ∝ (−4, 1.2, 0.6); 0.001 away, T is within O(0.001) of them.
    const before = [4, -0.6, 0].map((x) => x / Math.hypot(4, 0.6));
    const after = [-4, 1.2, 0.6].map((x) => x / Math.hypot(4, 1.2, 0.6));
    expect(dot(rmf.tangents, 3, before, 0)).toBeGreaterThan(0.999);
    expect(dot(rmf.tangents, 9, after, 0)).toBeGreaterThan(0.999);
    expect(dot(frenet.tangents, 9, after, 0)).toBeGreaterThan(0.999);
    // Across the cusp RMF turns by the minimal rotation from the arriving to the leaving tangent (a vanishing
    // fillet): rotate N(0.999) about T(0.999) × T(1.001) by their angle and compare (the smooth turning over the
    // ±0.001 on either side adds O(0.001)).
    const k = cross(rmf.tangents, 3, rmf.tangents, 9);
    const sin = Math.hypot(...k);
    const cos = dot(rmf.tangents, 3, rmf.tangents, 9);
    const axis = k.map((x) => x / sin);
    const n = at(rmf.normals, 1);
    const kn = cross(axis, 0, n, 0);
    const along = dot(axis, 0, n, 0) * (1 - cos);
    const turned = [0, 1, 2].map((c) => n[c]! * cos + kn[c]! * sin + axis[c]! * along);
    expect(dot(turned, 0, rmf.normals, 9)).toBeGreaterThan(0.999);
    // At the cusp itself, T comes from P″ of the segment starting there (the right-hand limit).
    const d2 = cusp.derivative(1, 2);
    const d2n = Math.hypot(...d2);
    for (let k = 0; k < 3; k++) assertClose(rmf.tangents[6 + k]!, d2[k]! / d2n, { abs: 1e-12 }, `T(1)[${k}]`);
  });

  test('a zero-length segment carries the tangent and a path that is one point uses the x axis', () => {
    const stall = new HermiteSpline({
      points: [
        [0, 0, 0],
        [0, 0, 0],
        [0, 1, 0],
      ],
      tangents: [
        [0, 0, 0],
        [0, 0, 0],
        [0, 1, 0],
      ],
    });
    const frames = rotationMinimizingFrames(stall, [0, 0.5, 1, 1.5]);
    expect(orthonormalityError(frames)).toBeLessThan(1e-12);
    expect(orthonormalityError(frenetFrames(stall, [0, 0.5, 1, 1.5]))).toBeLessThan(1e-12);
    const dot0 = new HermiteSpline({
      points: [
        [1, 1, 1],
        [1, 1, 1],
      ],
      tangents: [
        [0, 0, 0],
        [0, 0, 0],
      ],
    });
    const still = rotationMinimizingFrames(dot0, [0, 1]);
    expect(Array.from(still.tangents)).toEqual([1, 0, 0, 1, 0, 0]);
    expect(orthonormalityError(frenetFrames(dot0, [0.5]))).toBeLessThan(1e-12);
  });
});

describe('bad input', () => {
  const path = HermiteSpline.interpolate([
    [0, 0, 0],
    [1, 1, 1],
  ]);
  test('names the argument and the value', () => {
    const flat = HermiteSpline.interpolate([
      [0, 0],
      [1, 1],
    ]);
    expect(() => rotationMinimizingFrames(flat, [0])).toThrow(/path must be a 3-D spline, got dimension 2/);
    expect(() => rotationMinimizingFrames({} as HermiteSpline, [0])).toThrow(TypeError);
    expect(() => rotationMinimizingFrames(path, [0, 1, 0.5])).toThrow(/us\[2\] = 0.5 is less than us\[1\] = 1/);
    expect(() => rotationMinimizingFrames(path, [Number.NaN])).toThrow(/us\[0\] must be a finite number, got NaN/);
    expect(() => rotationMinimizingFrames(path, [])).toThrow(/at least 1/);
    expect(() => rotationMinimizingFrames(path, [0], { normal: [2, 2, 2] })).toThrow(/parallel to the tangent/);
    expect(() => rotationMinimizingFrames(path, [0], { normal: [0, 0, 0] })).toThrow(/must not be zero/);
    expect(() => rotationMinimizingFrames(path, [0], { roll: [1, 2, 3] })).toThrow(
      /options.roll must be one number or 2/,
    );
    expect(() => rotationMinimizingFrames(path, [0], { closure: 'twist' as 'none' })).toThrow(/options.closure/);
    expect(() => rotationMinimizingFrames(path, [0], { rol: 1 } as object)).toThrow(
      /options.rol is not a known option/,
    );
    expect(() => frenetFrames(path, ['1' as unknown as number])).toThrow(TypeError);
  });
});
