import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { sampleByLength, splineLength } from '../../src/measure/arc-length.ts';
import { dataOf } from '../../src/spline.ts';
import { extrude, lathe } from '../../src/sweep/extrude.ts';
import { rotationMinimizingFrames } from '../../src/sweep/frames.ts';
import { sweep } from '../../src/sweep/sweep.ts';
import { assertClose } from '../support/assert.ts';
import { cornerSquare, naturalCircle } from '../support/oracles.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';
import {
  allFinite,
  expectClosedOriented,
  linspace,
  normalAgreement,
  topology,
  weldByPosition,
} from '../support/sweep.ts';

const circle = naturalCircle;
/** A closed square with zero tangents at its corners: four straight segments meeting at corners. */
const square = cornerSquare();
const path = HermiteSpline.interpolate([
  [0, 0, 0],
  [0, 0, 2],
  [1, 1, 4],
  [3, 0, 4],
]);

/** Float32 rounding of unit normals: |n| = 1 ± 2⁻²³·√3 at most. */
const UNIT_FLOAT32 = 2e-7;

/** Distance from (x, y) to the polyline through the flat points `line`. */
function polylineDistance(line: Float64Array, x: number, y: number): number {
  let best = Infinity;
  for (let j = 0; j + 3 < line.length; j += 2) {
    const [ax, ay, bx, by] = [line[j]!, line[j + 1]!, line[j + 2]!, line[j + 3]!];
    const dx = bx - ax;
    const dy = by - ay;
    const t = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy || 1)));
    best = Math.min(best, Math.hypot(ax + t * dx - x, ay + t * dy - y));
  }
  return best;
}

describe('sweep: closed profile with caps', () => {
  test('gives a closed, consistently oriented mesh: V − E + F = 2, every edge in two opposite faces', () => {
    const r = rng(SEED);
    withSeed(SEED, () => {
      for (let trial = 0; trial < 8; trial++) {
        // Random gentle paths (the radius 0.2 tube stays inside the curvature radius) and profile counts.
        const p = HermiteSpline.interpolate(
          Array.from({ length: 4 }, (_, i) => [r.uniform(-1, 1), r.uniform(-1, 1), 3 * i]),
          { alpha: 0.5 },
        );
        const samples = r.int(2, 30);
        const profileSamples = r.int(4, 40);
        const welded = sweep(circle(0.2), p, { samples, profileSamples, caps: true, weld: true });
        expectClosedOriented(welded, undefined, 2);
        // Unwelded: seam and cap vertices are duplicated for uvs and flat cap normals; merged by position, the same.
        const split = sweep(circle(0.2), p, { samples, profileSamples, caps: true });
        expectClosedOriented(split, weldByPosition(split), 2);
        expect(split.positions.length).toBeGreaterThan(welded.positions.length);
        expect(topology(split).badEdges).toBeGreaterThan(0); // as an index graph it is open at the seams, as documented
      }
    });
  });

  test('vertex normals agree with the faces, are unit and point outwards', () => {
    for (const weld of [false, true]) {
      const mesh = sweep(circle(0.3), path, { samples: 40, profileSamples: 24, caps: true, weld });
      const { minCosine, unitError } = normalAgreement(mesh);
      // Side faces span 2π/24 of the profile: their normals are within ~8° of the vertex normals (cos > 0.97);
      // welded rims average side and cap normals (45°, cos ≈ 0.7).
      expect(minCosine).toBeGreaterThan(weld ? 0.6 : 0.95);
      expect(unitError).toBeLessThan(UNIT_FLOAT32);
    }
  });

  test('a concave (star) profile gets caps by ear clipping: closed, every cap triangle facing out', () => {
    const star = Array.from({ length: 10 }, (_, i) => {
      const a = (2 * Math.PI * i) / 10;
      const rr = i % 2 ? 0.4 : 1;
      return [rr * Math.cos(a), rr * Math.sin(a)];
    });
    const outline = new HermiteSpline({ points: star, tangents: star.map(() => [0, 0]), closed: true });
    const line = HermiteSpline.interpolate([
      [0, 0, 0],
      [0, 0, 1],
    ]);
    const mesh = sweep(outline, line, { samples: 2, profileSamples: 10, caps: true });
    expectClosedOriented(mesh, weldByPosition(mesh), 2);
    // Flat faces and flat caps: a cap triangle wound the wrong way (or a fan across the concave notches, which would
    // overlap) would give a cosine of −1 against the cap's ±z vertex normals.
    expect(normalAgreement(mesh).minCosine).toBeGreaterThan(1 - 1e-6);
  });

  test('a clockwise profile is reversed, so that normals still point out of the tube', () => {
    const clockwise = circle(0.3).reverse();
    const line = HermiteSpline.interpolate([
      [0, 0, 0],
      [0, 0, 5],
    ]);
    const mesh = sweep(clockwise, line, { samples: 3, profileSamples: 16 });
    const { positions: p, normals: n } = mesh;
    for (let i = 0; i < p.length; i += 3) {
      // Radially outwards from the z axis: n = (x, y, 0)/r (a cylinder; float32 and the profile's 1e-3 radial
      // wobble of a 4-point spline circle bound the angle).
      const rr = Math.hypot(p[i]!, p[i + 1]!);
      expect((n[i]! * p[i]! + n[i + 1]! * p[i + 1]!) / rr).toBeGreaterThan(0.99);
      expect(Math.abs(n[i + 2]!)).toBeLessThan(1e-6);
    }
  });
});

describe('sweep: counts, seams and uvs', () => {
  test('samples rings × profileSamples stations, seams duplicated for uvs unless welded', () => {
    const mesh = sweep(circle(0.3), path, { samples: 10, profileSamples: 8 });
    // Open path: 10 rings; closed profile: 8 stations + 1 seam column (u = 1).
    expect(mesh.positions.length / 3).toBe(10 * 9);
    expect(mesh.indices.length / 3).toBe(2 * 9 * 8);
    const welded = sweep(circle(0.3), path, { samples: 10, profileSamples: 8, weld: true });
    expect(welded.positions.length / 3).toBe(80);
    // uvs: u along the profile from 0 to 1, v along the path from 0 to 1 (arc-length fractions).
    const us = new Set<number>();
    const vs = new Set<number>();
    for (let i = 0; i < mesh.uvs.length; i += 2) {
      us.add(mesh.uvs[i]!);
      vs.add(mesh.uvs[i + 1]!);
    }
    expect(Math.min(...us)).toBe(0);
    expect(Math.max(...us)).toBe(1);
    expect([...vs].sort((a, b) => a - b)).toEqual(linspace(0, 1, 10).map(Math.fround));
  });

  test('rings are evenly spaced in arc length', () => {
    // A straight path with a non-uniform speed (tangents 1 and 7): rings evenly spaced in u would bunch at the start.
    // Ring centres (the mean of the 4 symmetric stations of the circle) must sit at z = 4j/10, to float32 rounding.
    const uneven = new HermiteSpline({
      points: [
        [0, 0, 0],
        [0, 0, 4],
      ],
      tangents: [
        [0, 0, 1],
        [0, 0, 7],
      ],
    });
    const mesh = sweep(circle(0.3), uneven, { samples: 11, profileSamples: 4, weld: true });
    for (let j = 0; j < 11; j++) {
      let z = 0;
      for (let i = 0; i < 4; i++) z += mesh.positions[3 * (4 * j + i) + 2]!;
      assertClose(z / 4, (4 * j) / 10, { abs: 1e-6 }, `ring ${j} height`);
    }
  });

  test('a closed path (torus) joins its last ring to the first: V − E + F = 0', () => {
    const loop = HermiteSpline.interpolate(
      [
        [3, 0, 0],
        [0, 3, 0.5],
        [-3, 0, 0],
        [0, -3, -0.5],
      ],
      { closed: true },
    );
    const welded = sweep(circle(0.5), loop, { samples: 48, profileSamples: 16, weld: true });
    expectClosedOriented(welded, undefined, 0);
    const split = sweep(circle(0.5), loop, { samples: 48, profileSamples: 16 });
    expectClosedOriented(split, weldByPosition(split), 0);
    expect(normalAgreement(split).minCosine).toBeGreaterThan(0.9);
    // The duplicated seam ring (v = 1) has exactly the positions of ring 0.
    const columns = 17;
    for (let i = 0; i < 3 * columns; i++) expect(split.positions[48 * 3 * columns + i]).toBe(split.positions[i]);
  });
});

describe('sweep: tolerance', () => {
  const line = HermiteSpline.interpolate([
    [0, 0, 0],
    [0, 0, 4],
  ]);

  test('profile chords stay within the tolerance of the profile curve', () => {
    for (const tolerance of [0.05, 0.005, 0.0005]) {
      const mesh = sweep(circle(1), line, { tolerance });
      // Along a straight path the mesh deviates from the swept surface only by the profile's chords. Edge midpoints
      // of the first ring against the dense polyline of the profile (4000 chords: its own sagitta is < 1e-6).
      const dense = circle(1).sample(4001);
      const ring = [];
      for (let i = 0; i < mesh.positions.length; i += 3) {
        if (mesh.positions[i + 2] === 0) ring.push([mesh.positions[i]!, mesh.positions[i + 1]!]);
      }
      let worst = 0;
      for (let k = 0; k + 1 < ring.length; k++) {
        const mx = 0.5 * (ring[k]![0]! + ring[k + 1]![0]!);
        const my = 0.5 * (ring[k]![1]! + ring[k + 1]![1]!);
        worst = Math.max(worst, polylineDistance(dense, mx, my));
      }
      expect(worst).toBeLessThan(tolerance + 1e-6);
      expect(worst).toBeGreaterThan(tolerance / 20); // not wildly oversampled
    }
  });

  test('a wider profile on a curved path gets more rings (the frame-turn sagitta)', () => {
    // Radius R needs frame turns θ ≤ 2·acos(1 − tolerance/(2R)) per ring: R = 50 at tolerance 0.01 allows 0.028 rad,
    // while R = 0.01 is limited by the centre line's chords alone (33 rings here, turning ≈ 0.06 rad each).
    const rings = (r: number) =>
      sweep(circle(r), path, { tolerance: 0.01, profileSamples: 8, weld: true }).positions.length / 24;
    expect(rings(50)).toBeGreaterThan(1.5 * rings(0.01));
  });
});

describe('sweep: tracks and frames', () => {
  test('scale track: each ring is the profile scaled by σ(u); σ = 0 collapses a ring and its triangles vanish', () => {
    const line = HermiteSpline.interpolate([
      [0, 0, 0],
      [0, 0, 2],
    ]);
    const cone = sweep(circle(1), line, { samples: 5, profileSamples: 12, scale: [0, 1], caps: true });
    expect(allFinite(cone)).toBe(true);
    // Radius at height z is σ(z/2)·|profile point|; σ is the linear track (catmull-rom through two values).
    for (let i = 0; i < cone.positions.length; i += 3) {
      const z = cone.positions[i + 2]!;
      const rr = Math.hypot(cone.positions[i]!, cone.positions[i + 1]!);
      expect(rr).toBeLessThanOrEqual(z / 2 + 1e-6);
    }
    // The tip cap is omitted (all its triangles have coincident corners); merged by position the cone is closed.
    expectClosedOriented(cone, weldByPosition(cone), 2);
    expect(() => sweep(circle(1), line, { scale: -1 })).toThrow(/options.scale must be ≥ 0, got -1/);
    expect(() => sweep(circle(1), line, { scale: () => Number.NaN })).toThrow(/options.scale\(0\) must return/);
  });

  test('roll twists the rings: extrude a square with roll [0, π/2]', () => {
    const twisted = extrude(square, 1, { samples: 2, roll: [0, Math.PI / 2] });
    // The top ring (z = 1) is the square turned by π/2 about +z: (x, y) → (−y, x).
    const top = new Set<string>();
    for (let i = 0; i < twisted.positions.length; i += 3) {
      if (twisted.positions[i + 2] === 1)
        top.add(`${Math.round(twisted.positions[i]! * 1e6)},${Math.round(twisted.positions[i + 1]! * 1e6)}`);
    }
    for (const [x, y] of [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ]) {
      expect(top.has(`${Math.round(-y! * 1e6)},${Math.round(x! * 1e6)}`)).toBe(true);
    }
  });

  test("frames: 'frenet' uses Frenet normals: on a helix path the profile's x axis points to the axis", () => {
    const turns = 1;
    const pts = Array.from({ length: 33 }, (_, i) => {
      const t = (2 * Math.PI * turns * i) / 32;
      return [Math.cos(t), Math.sin(t), t / 4];
    });
    const helixPath = HermiteSpline.interpolate(pts, { method: 'natural' });
    // A one-point-wide "profile" at (0.1, 0): a segment from (0.1, 0) to (0.1, 0.001).
    const dotProfile = HermiteSpline.interpolate([
      [0.1, 0],
      [0.1, 0.001],
    ]);
    const frenet = sweep(dotProfile, helixPath, { samples: 9, frames: 'frenet' });
    for (let i = 0; i < frenet.positions.length; i += 6) {
      // The vertex lies 0.1 from the path towards the axis: its distance from the z axis is ≈ 1 − 0.1.
      expect(Math.hypot(frenet.positions[i]!, frenet.positions[i + 1]!)).toBeCloseTo(0.9, 2);
    }
    const rmf = sweep(dotProfile, helixPath, { samples: 9 });
    let off = 0;
    for (let i = 0; i < rmf.positions.length; i += 6)
      off = Math.max(off, Math.abs(Math.hypot(rmf.positions[i]!, rmf.positions[i + 1]!) - 0.9));
    expect(off).toBeGreaterThan(0.01); // RMF drifts away from the Frenet normal (the twist the editor shows)
  });

  test('the sweep uses the same frames as rotationMinimizingFrames (normal and roll options included)', () => {
    // A profile whose first station is (1, 0): vertex 0 of ring j is P(u_j) + N_j, with u_j evenly spaced in arc
    // length (sampleByLength, the same parameters the sweep uses).
    const stub = HermiteSpline.interpolate([
      [1, 0],
      [1, 1e-3],
    ]);
    const options = { normal: [1, 0, 0], roll: [0, 0.5, 1, 0.2] };
    const mesh = sweep(stub, path, { samples: 7, ...options });
    const us = new Float64Array(7);
    const data = dataOf(path);
    sampleByLength(data, 7, new Float64Array(21), 1e-10 * splineLength(data), us);
    const frames = rotationMinimizingFrames(path, us, options);
    const columns = mesh.positions.length / 3 / 7;
    for (let j = 0; j < 7; j++) {
      const p = path.point(us[j]!);
      for (let k = 0; k < 3; k++) {
        // Float32 positions of coordinates ≤ 5: 5·2⁻²⁴ ≈ 3e-7.
        assertClose(
          mesh.positions[3 * columns * j + k]!,
          p[k]! + frames.normals[3 * j + k]!,
          { abs: 1e-6 },
          `ring ${j}`,
        );
      }
    }
  });
});

describe('degenerate input', () => {
  test('a zero-area (collinear) closed profile: a flat ribbon with unit normals ±B and zero-area caps', () => {
    const flat = HermiteSpline.interpolate(
      [
        [-1, 0],
        [0, 0],
        [1, 0],
      ],
      { closed: true },
    );
    const mesh = sweep(flat, path, { samples: 6, profileSamples: 9, caps: true });
    expect(allFinite(mesh)).toBe(true);
    expect(normalAgreement(mesh).unitError).toBeLessThan(UNIT_FLOAT32);
    // The side normals are S_v × D with S_v = ±N (the profile runs along x ↦ N): exactly orthogonal to the
    // ribbon's in-plane direction N, and close to ±B (the exact ribbon normal N × T = −B; the finite difference D
    // tilts it towards T by O(Δs·κ)).
    const frames = rotationMinimizingFrames(path, [0]);
    for (let i = 0; i < 10 * 3; i += 3) {
      const n = [mesh.normals[i]!, mesh.normals[i + 1]!, mesh.normals[i + 2]!];
      const alongN = n[0]! * frames.normals[0]! + n[1]! * frames.normals[1]! + n[2]! * frames.normals[2]!;
      const alongB = n[0]! * frames.binormals[0]! + n[1]! * frames.binormals[1]! + n[2]! * frames.binormals[2]!;
      expect(Math.abs(alongN)).toBeLessThan(1e-6);
      expect(Math.abs(alongB)).toBeGreaterThan(0.9);
    }
    // Caps: zero-area triangles, but finite unit normals ±T.
    expect(mesh.indices.length / 3).toBeGreaterThan(2 * 9 * 5);
  });

  test('a straight path and a path with a cusp give finite meshes', () => {
    const straight = HermiteSpline.interpolate([
      [0, 0, 0],
      [1, 1, 1],
      [2, 2, 2],
    ]);
    for (const frames of ['rmf', 'frenet'] as const) {
      expect(allFinite(sweep(circle(0.2), straight, { samples: 5, frames }))).toBe(true);
    }
    const cusp = new HermiteSpline({
      points: [
        [0, 0, 0],
        [1, 0, 0],
        [0, 0.5, 0.5],
      ],
      tangents: [
        [1, 0, 0],
        [0, 0, 0],
        [-1, 0, 0],
      ],
    });
    for (const frames of ['rmf', 'frenet'] as const) {
      const mesh = sweep(circle(0.1), cusp, { samples: 21, frames, caps: true });
      expect(allFinite(mesh)).toBe(true);
      expect(normalAgreement(mesh).unitError).toBeLessThan(UNIT_FLOAT32);
    }
    // A profile with a cusp (zero tangent at a knot, turning back): finite, unit normals.
    const spike = new HermiteSpline({
      points: [
        [0, 0],
        [1, 0],
        [0, 0.3],
      ],
      tangents: [
        [1, 0],
        [0, 0],
        [-1, 0],
      ],
    });
    const mesh = sweep(spike, path, { samples: 5 });
    expect(allFinite(mesh)).toBe(true);
    expect(normalAgreement(mesh).unitError).toBeLessThan(UNIT_FLOAT32);
  });
});

describe('bad input', () => {
  test('names the option and the value', () => {
    const open = HermiteSpline.interpolate([
      [0, 0],
      [1, 1],
    ]);
    expect(() => sweep(open, path, { caps: true })).toThrow(/options.caps needs a closed profile/);
    expect(() => sweep(circle(1), path, { samples: 4, tolerance: 0.1 })).toThrow(/not both/);
    expect(() => sweep(circle(1), path, { samples: 1 })).toThrow(/options.samples must be an integer ≥ 2, got 1/);
    expect(() => sweep(circle(1), path, { profileSamples: 3 })).toThrow(/profileSamples must be ≥ 4/);
    expect(() => sweep(circle(1), path, { tolerance: 0 })).toThrow(/options.tolerance must be a finite number > 0/);
    expect(() => sweep(circle(1), path, { frames: 'bishop' as 'rmf' })).toThrow(/options.frames must be one of/);
    expect(() => sweep(circle(1), path, { frames: 'frenet', normal: [1, 0, 0] })).toThrow(/applies to frames: 'rmf'/);
    expect(() => sweep(path, path)).toThrow(/profile must be a 2-D spline, got dimension 3/);
    expect(() => sweep(circle(1), circle(1))).toThrow(/path must be a 3-D spline/);
    expect(() => sweep(circle(1), path, { sample: 3 } as object)).toThrow(/options.sample is not a known option/);
    expect(() => extrude(circle(1), 0)).toThrow(/depth must be a finite number ≠ 0/);
    expect(() => lathe(circle(1), [0, 0, 0], 8)).toThrow(/axis must not be the zero vector/);
    expect(() => lathe(circle(1), [0, 1, 0], 2)).toThrow(/segments must be an integer ≥ 3/);
    expect(() => lathe(circle(1), [0, 1, 0], 8, { caps: true })).toThrow(/partial revolution/);
  });
});
