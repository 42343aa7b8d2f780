import { describe, expect, test } from 'vitest';
import { nextIndex, previousIndex } from '../../src/base/cyclic.ts';
import { checkOrder, checkOutVector, exactOutVector, outVector } from '../../src/base/validate.ts';

describe('nextIndex / previousIndex', () => {
  test('step by one and wrap at the ends of the cycle', () => {
    expect([0, 1, 2, 3, 4].map((i) => nextIndex(i, 5))).toEqual([1, 2, 3, 4, 0]);
    expect([0, 1, 2, 3, 4].map((i) => previousIndex(i, 5))).toEqual([4, 0, 1, 2, 3]);
    expect(nextIndex(0, 1)).toBe(0);
    expect(previousIndex(0, 1)).toBe(0);
    for (let n = 1; n < 9; n++) for (let i = 0; i < n; i++) expect(previousIndex(nextIndex(i, n), n)).toBe(i);
  });
});

describe('checkOutVector / outVector', () => {
  test('accept a long enough Float64Array and return it; outVector allocates for undefined', () => {
    const a = new Float64Array(4);
    expect(checkOutVector(a, 3)).toBe(a);
    expect(checkOutVector(a, 4)).toBe(a);
    expect(outVector(a, 2)).toBe(a);
    const fresh = outVector(undefined, 3);
    expect(fresh).toBeInstanceOf(Float64Array);
    expect(Array.from(fresh)).toEqual([0, 0, 0]);
  });

  test('reject short arrays, other arrays and undefined where required, naming the argument and the length', () => {
    expect(() => checkOutVector(new Float64Array(2), 3)).toThrow(
      new TypeError('out must be a Float64Array of length ≥ 3, got a Float64Array'),
    );
    expect(() => outVector(new Float32Array(3) as never, 3, 'tangent')).toThrow(
      new TypeError('tangent must be a Float64Array of length ≥ 3, got a Float32Array'),
    );
    expect(() => checkOutVector(undefined, 1, 'out.point')).toThrow(
      new TypeError('out.point must be a Float64Array of length ≥ 1, got undefined'),
    );
    expect(() => outVector([0, 0] as never, 2)).toThrow(TypeError);
  });
});

describe('exactOutVector', () => {
  test('takes exactly `length` entries, allocates for undefined, and names the argument otherwise', () => {
    const a = new Float64Array(4);
    expect(exactOutVector(a, 4)).toBe(a);
    expect(exactOutVector(undefined, 16).length).toBe(16);
    expect(() => exactOutVector(new Float64Array(3), 4)).toThrow(
      new RangeError('out must be a Float64Array of length 4, got one of length 3'),
    );
    expect(() => exactOutVector(new Float64Array(5), 4, 'outLeft')).toThrow(RangeError);
    expect(() => exactOutVector([0, 0, 0, 0] as never, 4)).toThrow(
      new TypeError('out must be a Float64Array of length 4, got an array of length 4'),
    );
  });
});

describe('checkOrder', () => {
  test('accepts integers ≥ 0 and names the argument and value otherwise', () => {
    expect(checkOrder(0)).toBe(0);
    expect(checkOrder(7, 'du')).toBe(7);
    expect(() => checkOrder(1.5)).toThrow(new RangeError('order must be an integer ≥ 0, got 1.5'));
    expect(() => checkOrder(-1, 'dv')).toThrow(new RangeError('dv must be an integer ≥ 0, got -1'));
    expect(() => checkOrder('1')).toThrow(new RangeError('order must be an integer ≥ 0, got "1"'));
    expect(() => checkOrder(Number.NaN)).toThrow(RangeError);
  });
});
