// The subpath entries (hermite/animation, hermite/core, hermite/io, hermite/measure, hermite/path, hermite/sweep) and the free
// functions: each subpath export is the very binding the root exports under that name, every subpath in
// package.json has its entry file, and each free function is its HermiteSpline method bit for bit.
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import * as animation from '../../src/entry/animation.ts';
import * as core from '../../src/entry/core.ts';
import * as io from '../../src/entry/io.ts';
import * as measure from '../../src/entry/measure.ts';
import * as path from '../../src/entry/path.ts';
import * as sweep from '../../src/entry/sweep.ts';
import * as root from '../../src/index.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

const entries = { animation, core, io, measure, path, sweep };
const pkg = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8'));

test('package.json exports each subpath entry, with types, import and default', () => {
  for (const name of Object.keys(entries)) {
    expect(pkg.exports[`./${name}`]).toEqual({
      types: `./dist/entry/${name}.d.ts`,
      import: `./dist/entry/${name}.js`,
      default: `./dist/entry/${name}.js`,
    });
  }
});

test.each(Object.entries(entries))('hermite/%s exports the root’s bindings', (_name, entry) => {
  const names = Object.keys(entry);
  expect(names.length).toBeGreaterThan(3);
  for (const n of names) expect((entry as Record<string, unknown>)[n], n).toBe((root as Record<string, unknown>)[n]);
});

describe('free functions', () => {
  test('each equals its method bit for bit on random splines', () => {
    withSeed(SEED, () => {
      const r = rng(SEED);
      for (let k = 0; k < 20; k++) {
        const n = r.int(2, 8);
        const s =
          k % 2
            ? root.HermiteSpline.interpolate(r.points(n, 2, -3, 3), { method: 'natural', closed: k % 4 === 1 })
            : new root.HermiteSpline({
                points: r.points(n, 2, -3, 3),
                inTangents: r.points(n, 2, -5, 5),
                outTangents: r.points(n, 2, -5, 5),
              });
        const [u0, uN] = s.domain;
        const u = u0 + r.uniform(0, 1) * (uN - u0);
        const q = [r.uniform(-2, 2), r.uniform(-2, 2)];
        expect(root.point(s, u)).toEqual(s.point(u));
        expect(root.derivative(s, u, 2)).toEqual(s.derivative(u, 2));
        expect(root.sample(s, 17)).toEqual(s.sample(17));
        expect(root.length(s)).toBe(s.length());
        expect(root.parameterAtLength(s, 0.3 * s.length())).toBe(s.parameterAtLength(0.3 * s.length()));
        expect(root.pointAtLength(s, 0.3 * s.length())).toEqual(s.pointAtLength(0.3 * s.length()));
        expect(root.sampleByLength(s, 9)).toEqual(s.sampleByLength(9));
        expect(root.nearest(s, q)).toEqual(s.nearest(q));
        expect(root.bounds(s)).toEqual(s.bounds());
        expect(root.curvature(s, u)).toBe(s.curvature(u));
        expect(root.toSVGPath(s)).toBe(s.toSVGPath());
        expect(root.toSplineJSON(s)).toEqual(s.toJSON());
      }
    });
  });

  test('interpolate gives the light value of HermiteSpline.interpolate, usable by every free function', () => {
    const points = [
      [0, 0],
      [1, 2],
      [3, 3],
      [4, 0],
    ];
    const options = { method: 'catmull-rom', alpha: 0.5 } as const;
    const light = root.interpolate(points, options);
    const full = root.HermiteSpline.interpolate(points, options);
    expect(light).toEqual({ dimension: 2, closed: false });
    expect(Object.isFrozen(light)).toBe(true);
    expect(root.sample(light, 50)).toEqual(full.sample(50));
    expect(root.toSplineJSON(light)).toEqual(full.toJSON());
    expect(root.length(light)).toBe(full.length());
    const upgraded = root.HermiteSpline.from(light);
    expect(upgraded.toSVGPath()).toBe(full.toSVGPath());
    expect(upgraded.nearest([1, 1])).toEqual(full.nearest([1, 1]));
    expect(root.HermiteSpline.from(full)).toBe(full);
    expect(() => root.HermiteSpline.from({ dimension: 2, closed: false })).toThrow(TypeError);
    // The frames and sweeps take it too.
    const path = root.interpolate([
      [0, 0, 0],
      [0, 0, 2],
      [1, 1, 4],
    ]);
    expect(root.rotationMinimizingFrames(path, [0, 1, 2]).tangents.length).toBe(9);
  });

  test('a value that is not a spline is rejected by name', () => {
    expect(() => root.sample({ dimension: 2, closed: false }, 5)).toThrow(
      new TypeError('spline must be a HermiteSpline or a spline from interpolate(), got an object'),
    );
    expect(() => root.sample(root.interpolate([[0], [1]]), 1)).toThrow(
      new RangeError('count must be an integer ≥ 2, got 1'),
    );
  });
});
