import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { extrude, lathe } from '../../src/sweep/extrude.ts';
import { cornerSquare } from '../support/oracles.ts';
import { expectClosedOriented, normalAgreement, weldByPosition } from '../support/sweep.ts';

/** A closed square with zero tangents at its corners: four straight segments meeting at corners. */
const square = cornerSquare();

describe('extrude and lathe', () => {
  test('extrude(square, 1) is a unit cube: 8 corners, sharp normals, closed', () => {
    const cube = extrude(square, 1, { profileSamples: 4 });
    expectClosedOriented(cube, weldByPosition(cube), 2);
    expect(new Set(Array.from(weldByPosition(cube))).size).toBe(8);
    const { minCosine } = normalAgreement(cube);
    expect(minCosine).toBeGreaterThan(1 - 1e-6); // flat faces: every vertex normal equals its face's
    const below = extrude(square, -2, { profileSamples: 4 });
    let zmin = Infinity;
    let zmax = -Infinity;
    for (let i = 2; i < below.positions.length; i += 3) {
      zmin = Math.min(zmin, below.positions[i]!);
      zmax = Math.max(zmax, below.positions[i]!);
    }
    expect([zmin, zmax]).toEqual([-2, 0]);
    expect(normalAgreement(below).minCosine).toBeGreaterThan(1 - 1e-6);
  });

  test('lathe of a half circle is a closed sphere with outward normals, its vertices on the profile', () => {
    const arc = HermiteSpline.interpolate(
      [
        [0, -1],
        [Math.SQRT1_2, -Math.SQRT1_2],
        [1, 0],
        [Math.SQRT1_2, Math.SQRT1_2],
        [0, 1],
      ],
      { method: 'natural' },
    );
    const ball = lathe(arc, [0, 0, 2], 24, { profileSamples: 17 });
    expectClosedOriented(ball, weldByPosition(ball), 2);
    const dense = arc.sample(20001);
    for (let i = 0; i < ball.positions.length; i += 3) {
      const [x, y, z] = [ball.positions[i]!, ball.positions[i + 1]!, ball.positions[i + 2]!];
      // (distance from the axis, height) is a profile point: within the dense sampling's 1e-4 and float32.
      const rr = Math.hypot(x, y);
      let best = Infinity;
      for (let j = 0; j < dense.length; j += 2) best = Math.min(best, Math.hypot(dense[j]! - rr, dense[j + 1]! - z));
      expect(best).toBeLessThan(2e-4);
      const n = [ball.normals[i]!, ball.normals[i + 1]!, ball.normals[i + 2]!];
      expect(n[0]! * x + n[1]! * y + n[2]! * z).toBeGreaterThan(0.9 * Math.hypot(x, y, z));
    }
    expect(normalAgreement(ball).minCosine).toBeGreaterThan(0.9);
  });

  test('a partial lathe of a closed profile with caps is closed; a full one (torus) too', () => {
    const ring = HermiteSpline.interpolate(
      [
        [2, 0],
        [2.5, 0.5],
        [3, 0],
        [2.5, -0.5],
      ],
      { closed: true, method: 'natural' },
    );
    const part = lathe(ring, [0, 1, 0], 12, { angle: Math.PI, caps: true, profileSamples: 12 });
    expectClosedOriented(part, weldByPosition(part), 2);
    const full = lathe(ring, [0, 1, 0], 12, { weld: true, profileSamples: 12 });
    expectClosedOriented(full, undefined, 0);
    expect(normalAgreement(part).minCosine).toBeGreaterThan(0.9);
  });
});
