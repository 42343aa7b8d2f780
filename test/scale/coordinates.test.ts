/**
 * Issue 15 item 6: coordinates at every accepted scale. The accepted range is |coordinate| and every power
 * coefficient ≤ MAX_COORDINATE = 1e100 (docs/design.md §5); beyond it construction fails with a clear RangeError,
 * inside it the measurements are right.
 */
import { describe, expect, test } from 'vitest';
import { frenetFrames, fromSVGPath, HermiteSpline, MAX_COORDINATE, MAX_SVG_COORDINATE } from '../../src/index.ts';
import { assertClose } from '../support/assert.ts';

describe('coordinates up to MAX_COORDINATE are measured right; beyond it they are rejected', () => {
  test('the documented limit', () => {
    expect(MAX_COORDINATE).toBe(1e100);
    expect(MAX_SVG_COORDINATE).toBe(MAX_COORDINATE);
  });

  test("fromSVGPath('M0 0 L1e300 1e300') is rejected; at 1e99 the length is right", () => {
    expect(() => fromSVGPath('M0 0 L1e300 1e300')).toThrow(RangeError);
    expect(() => fromSVGPath('M0 0 L1e300 1e300')).toThrow(/beyond ±1e\+100/);
    const [line] = fromSVGPath('M0 0 L1e99 1e99');
    // A straight segment: the quadrature of a constant speed is exact up to rounding; 1e-12 relative.
    assertClose(line!.length(), Math.SQRT2 * 1e99, { rel: 1e-12 }, 'length');
  });

  test('length, nearest and Frenet frames of a curve at 1e99 are finite and right', () => {
    const a = 1e99;
    const s = HermiteSpline.interpolate(
      [
        [0, 0, 0],
        [a, 0, 0],
        [a, a, 0],
        [0, a, a],
      ],
      { method: 'catmull-rom' },
    );
    const unit = HermiteSpline.interpolate(
      [
        [0, 0, 0],
        [1, 0, 0],
        [1, 1, 0],
        [0, 1, 1],
      ],
      { method: 'catmull-rom' },
    );
    // Scaling by a power of ten is not exact in binary, so: the same curve scaled, to 1e-9 relative.
    assertClose(s.length(), a * unit.length(), { rel: 1e-9 }, 'length');
    const near = s.nearest([a / 2, -a, 0]);
    const nearUnit = unit.nearest([0.5, -1, 0]);
    assertClose(near.distance, a * nearUnit.distance, { rel: 1e-9 }, 'nearest distance');
    assertClose(near.u, nearUnit.u, { abs: 1e-9 }, 'nearest u');
    const frames = frenetFrames(s, [0.5, 1.5, 2.5]);
    const framesUnit = frenetFrames(unit, [0.5, 1.5, 2.5]);
    for (const key of ['tangents', 'normals', 'binormals'] as const) {
      const got = frames[key];
      const want = framesUnit[key];
      for (let j = 0; j < got.length; j++) assertClose(got[j]!, want[j]!, { abs: 1e-9 }, `${key}[${j}]`);
    }
    expect(Number.isFinite(s.curvature(1.5))).toBe(true);
    assertClose(s.curvature(1.5) * a, unit.curvature(1.5), { rel: 1e-9 }, 'curvature');
  });

  test('beyond MAX_COORDINATE the constructor and interpolate throw, naming the limit', () => {
    expect(() =>
      HermiteSpline.interpolate(
        [
          [0, 0],
          [1e154, 0],
        ],
        {},
      ),
    ).toThrow(/MAX_COORDINATE = 1e\+100/);
    expect(
      () =>
        new HermiteSpline({
          points: [
            [0, 0],
            [1, 0],
          ],
          tangents: [
            [1e200, 0],
            [1, 0],
          ],
        }),
    ).toThrow(/segment 0 .*MAX_COORDINATE = 1e\+100/);
  });
});
