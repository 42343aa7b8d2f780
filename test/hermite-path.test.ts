import { describe, expect, test } from 'vitest';
import { HermitePath, HermiteSpline, parseSVG } from '../src/index.ts';

describe('HermitePath, first checks', () => {
  test('a square with a square hole: winding and both fill rules', () => {
    const ring = HermitePath.fromSVGPath('M0 0H10V10H0Z M3 3V7H7V3Z', { fillRule: 'evenodd' });
    expect(ring.subpaths).toHaveLength(2);
    expect(ring.winding([1, 1])).toBe(1);
    expect(ring.winding([5, 5])).toBe(0); // the hole runs the other way
    expect(ring.contains([1, 1])).toBe(true);
    expect(ring.contains([5, 5])).toBe(false);
    expect(ring.contains([11, 5])).toBe(false);
    const same = HermitePath.fromSVGPath('M0 0H10V10H0Z M3 3H7V7H3Z');
    expect(same.winding([5, 5])).toBe(2);
    expect(same.contains([5, 5])).toBe(true);
    expect(same.withFillRule('evenodd').contains([5, 5])).toBe(false);
  });

  test('bounds, length, nearest over all subpaths, transform, SVG round trip', () => {
    const p = HermitePath.fromSVGPath('M0 0H10V10H0Z M3 3V7H7V3Z');
    expect(Array.from(p.bounds().max)).toEqual([10, 10]);
    expect(p.length()).toBeCloseTo(56, 12);
    const n = p.nearest([5, 5.5]);
    expect(n.subpath).toBe(1);
    expect(n.distance).toBeCloseTo(1.5, 14);
    const moved = p.transform([1, 0, 0, 1, -20, -30]);
    expect(Array.from(moved.bounds().min)).toEqual([-20, -30]);
    const back = HermitePath.fromSVGPath(p.toSVGPath());
    expect(back.toSVGPath()).toBe(p.toSVGPath());
  });

  test('constructor checks its subpaths and fill rule', () => {
    const s3 = HermiteSpline.interpolate([
      [0, 0, 0],
      [1, 1, 1],
    ]);
    expect(() => new HermitePath([s3])).toThrow(/subpaths\[0\] must be a 2-dimensional spline/);
    expect(() => new HermitePath([{} as HermiteSpline])).toThrow(TypeError);
    expect(() => new HermitePath([], { fillRule: 'odd' as 'evenodd' })).toThrow(/fillRule/);
  });

  test('parseSVG: transforms, shapes, viewBox', () => {
    const doc = parseSVG(
      '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24" width="48"><g transform="translate(-20,-30)"><path d="M20 30h10v10h-10z"/></g></svg>',
    );
    expect(doc.viewBox).toEqual([0, 0, 24, 24]);
    expect(doc.width).toBe(48);
    expect(doc.height).toBe(null);
    expect(doc.paths).toHaveLength(1);
    expect(Array.from(doc.paths[0]!.bounds().min)).toEqual([0, 0]);
  });
});
