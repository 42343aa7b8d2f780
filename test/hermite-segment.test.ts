// The HermiteSegment facade (src/hermite-segment.ts) delegates to the pure segment functions of src/core/segment.ts
// (their own tests are in test/core/segment.test.ts): the weight, copies, split/subsegment/reverse and validation.
import { describe, expect, it } from 'vitest';
import { hermiteToBezier, segmentDerivative, segmentPoint, segmentToQuadratics } from '../src/core/segment.ts';
import { HermiteSegment } from '../src/hermite-segment.ts';
import { assertVectorClose } from './support/assert.ts';

describe('HermiteSegment facade', () => {
  const init = { p0: [0, 0, 1], p1: [1, 2, 0], r0: [3, 0, -1], r1: [0, 3, 2], weight: 1.7 };
  const g = Float64Array.of(0, 0, 1, 1, 2, 0, 3, 0, -1, 0, 3, 2);

  it('methods equal the pure functions with the weight; geometry is a copy', () => {
    const s = new HermiteSegment(init);
    expect([s.dimension, s.weight]).toEqual([3, 1.7]);
    expect(Array.from(s.point(0.3))).toEqual(Array.from(segmentPoint(g, 3, 0.3, undefined, 1.7)));
    expect(Array.from(s.derivative(0.3, 2))).toEqual(Array.from(segmentDerivative(g, 3, 0.3, 2, undefined, 1.7)));
    expect(Array.from(s.toBezier())).toEqual(Array.from(hermiteToBezier(g, 3, undefined, 1.7)));
    s.geometry.fill(9);
    expect(Array.from(s.geometry)).toEqual(Array.from(g));
  });

  it('split and subsegment bake the weight in (weight 1) and reproduce the weighted curve; reverse keeps it', () => {
    const s = new HermiteSegment(init);
    const [left, right] = s.split(0.4);
    const tol = { abs: 1e-14 * 5.1 };
    expect([left.weight, right.weight, s.reverse().weight]).toEqual([1, 1, 1.7]);
    assertVectorClose(left.point(0.5), s.point(0.2), tol);
    assertVectorClose(right.point(0.5), s.point(0.7), tol);
    assertVectorClose(s.subsegment(0.2, 0.6).point(0.5), s.point(0.4), tol);
    assertVectorClose(s.reverse().point(0.25), s.point(0.75), tol);
  });

  it('fromBezier(toBezier()) is the same curve; toQuadratics matches segmentToQuadratics', () => {
    const s = new HermiteSegment(init);
    const b = s.toBezier();
    const back = HermiteSegment.fromBezier(b.subarray(0, 3), b.subarray(3, 6), b.subarray(6, 9), b.subarray(9));
    assertVectorClose(back.point(0.6), s.point(0.6), { abs: 1e-14 * 5.1 });
    expect(s.toQuadratics(0.01).count).toBe(segmentToQuadratics(g, 3, 0.01, undefined, 1.7).count);
  });

  it('the constructor validates: mixed dimensions, NaN coordinates, weight and unknown keys are named', () => {
    expect(() => new HermiteSegment({ ...init, r0: [1, 2] })).toThrow(/r0 must have 3 coordinates, got 2/);
    expect(() => new HermiteSegment({ ...init, p1: [1, Number.NaN, 0] })).toThrow(
      /p1\[1\] must be a finite number, got NaN/,
    );
    expect(() => new HermiteSegment({ ...init, weight: Number.POSITIVE_INFINITY })).toThrow(
      /weight must be a finite number, got Infinity/,
    );
    expect(() => new HermiteSegment({ ...init, tension: 0 } as typeof init)).toThrow(
      /init\.tension is not a known option/,
    );
    expect(() => new HermiteSegment(null as unknown as typeof init)).toThrow(TypeError);
  });
});
