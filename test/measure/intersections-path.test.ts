import { describe, expect, test } from 'vitest';
import { HermitePath, HermiteSpline, intersections } from '../../src/index.ts';

describe('intersections with HermitePath arguments', () => {
  test("a path's self-intersections between subpaths carry ia and ib", () => {
    const p = HermitePath.fromSVGPath('M0 0 L2 2 M0 2 L2 0');
    const found = intersections(p, undefined, { accuracy: 1e-9 });
    expect(found.map((r) => [r.ia, r.ib, r.kind])).toEqual([[0, 1, 'crossing']]);
    // The lines' parameters run 0 … 1 (one segment each, the SVG knots): they cross at their middles, at (1, 1).
    expect(found[0]!.ua).toBeCloseTo(0.5, 12);
    expect(found[0]!.ub).toBeCloseTo(0.5, 12);
    expect(Array.from(found[0]!.point)).toEqual([expect.closeTo(1, 12), expect.closeTo(1, 12)]);
    expect(p.intersections()).toEqual(found.map((r) => ({ ...r })));
  });

  test('a path against a spline: ia on the path side only, sorted by ia then ua', () => {
    const squares = HermitePath.fromSVGPath('M0 0 H1 V1 H0 Z M2 0 H3 V1 H2 Z');
    const line = HermiteSpline.interpolate([
      [-1, 0.5],
      [4, 0.5],
    ]);
    const found = intersections(squares, line, { accuracy: 1e-9 });
    expect(found.map((r) => [r.ia, r.ib])).toEqual([
      [0, undefined],
      [0, undefined],
      [1, undefined],
      [1, undefined],
    ]);
    for (const r of found) expect(r.kind).toBe('crossing');
    const xs = found.map((r) => r.point[0]!).sort((x, y) => x - y);
    expect(xs.map((x) => Math.round(x * 1e9) / 1e9)).toEqual([0, 1, 2, 3]);
    // The other way round: ib on the path side.
    const back = intersections(line, squares, { accuracy: 1e-9 });
    expect(back.map((r) => r.ib).sort()).toEqual([0, 0, 1, 1]);
    expect(back.every((r) => r.ia === undefined)).toBe(true);
    // Path against path, and the method.
    expect(squares.intersections(HermitePath.fromSVGPath('M-1 0.5 H4'))).toHaveLength(4);
  });

  test('bad arguments', () => {
    const p = HermitePath.fromSVGPath('M0 0 L1 1');
    expect(() => intersections(p, {} as never)).toThrow(/b must be a HermiteSpline, got an object/);
    const space = HermiteSpline.interpolate([
      [0, 0, 0],
      [1, 1, 1],
    ]);
    expect(() => intersections(p, space)).toThrow(/b must have the dimension of a \(2\), got dimension 3/);
    expect(() => p.intersections(p, { accuracy: -1 })).toThrow(RangeError);
  });
});
