/** Issue 15 item 8: finite input never gives non-finite output silently; each case is a clear RangeError. */
import { describe, expect, test } from 'vitest';
import { extrude, HermiteSpline, parseOBJ, sweep, toOBJ } from '../../src/index.ts';

const square = HermiteSpline.interpolate(
  [
    [0, 0],
    [1, 0],
    [1, 1],
    [0, 1],
  ],
  { ends: 'closed' },
);
const path = HermiteSpline.interpolate([
  [0, 0, 0],
  [0, 0, 1],
  [0, 1, 2],
]);

describe('non-finite output from finite input', () => {
  test('parseOBJ rejects what toOBJ cannot write (beyond float32), naming the line', () => {
    expect(() => parseOBJ('v 1e300 0 0\n')).toThrow(/line 1: '1e300' is beyond the float32 range/);
    const mesh = parseOBJ('v 1e38 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n');
    expect(toOBJ(mesh)).toContain('v 1e+38 0 0');
  });

  test('sweep with scale 1e300 and extrude by 1e300 are RangeErrors, not Infinity or NaN positions', () => {
    expect(() => sweep(square, path, { scale: 1e300 })).toThrow(/options\.scale .*beyond the float32 range/);
    expect(() => extrude(square, 1e300)).toThrow(/depth = 1e\+300 is beyond the float32 range/);
    for (const v of extrude(square, 1e30).positions) expect(Number.isFinite(v)).toBe(true);
  });

  test('curvature far outside the domain is a RangeError naming u, not NaN', () => {
    const s = HermiteSpline.interpolate([
      [0, 0],
      [1, 2],
      [3, 1],
    ]);
    expect(() => s.curvature(1e300)).toThrow(/u = 1e\+300 .*overflows/);
    expect(() => s.curvatures([0.5, -1e300])).toThrow(/us\[1\] = -1e\+300 .*overflows/);
    expect(Number.isFinite(s.curvature(50))).toBe(true);
  });
});
