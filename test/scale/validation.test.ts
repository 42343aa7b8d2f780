/** Issue 15 item 10: every public export validates what it is given (docs/design.md §5). */
import { describe, expect, test } from 'vitest';
import {
  alphaKnots,
  formatFloat32,
  formatSVGNumber,
  HermiteSpline,
  parseTrackName,
  solveWeightedTime,
} from '../../src/index.ts';

const s = HermiteSpline.interpolate([
  [0, 0],
  [1, 1],
  [2, 0],
]);
const pts = Float64Array.of(0, 0, 1, 1, 3, 0);

describe('exports that skipped validation', () => {
  test('formatSVGNumber', () => {
    expect(() => formatSVGNumber(undefined as never)).toThrow(TypeError);
    expect(() => formatSVGNumber(undefined as never)).toThrow(/x must be a finite number, got undefined/);
    expect(() => formatSVGNumber(Number.NaN)).toThrow(/x must be a finite number, got NaN/);
    expect(() => formatSVGNumber(1.5, Number.NaN)).toThrow(/digits must be an integer in \[0, 20\], got NaN/);
    expect(formatSVGNumber(1.5, 0)).toBe('2');
  });

  test('alphaKnots', () => {
    expect(() => alphaKnots(pts, 2, Number.NaN, false)).toThrow(/alpha must be a finite number in \[0, 1\], got NaN/);
    for (const bad of ['1', true, [1]]) expect(() => alphaKnots(pts, 2, bad as never, false)).toThrow(TypeError);
    expect(() => alphaKnots(pts, 2, 0.5, 'no' as never)).toThrow(/closed must be a boolean/);
    expect(() => alphaKnots([0, 1] as never, 2, 0.5, false)).toThrow(/points must be a Float64Array/);
    expect(() => alphaKnots(pts, 4, 0.5, false)).toThrow(/points\.length 6 is not a multiple of dimension 4/);
    expect(Array.from(alphaKnots(pts, 2, 1, false))).toEqual([0, Math.SQRT2, Math.SQRT2 + Math.sqrt(5)]);
  });

  test('solveWeightedTime', () => {
    expect(() => solveWeightedTime(Number.NaN, 1 / 3, 1 / 3)).toThrow(/x must be a finite number, got NaN/);
    expect(() => solveWeightedTime(0.5, Number.NaN, 1 / 3)).toThrow(/wOut must be a number in \[0, 1\], got NaN/);
    expect(solveWeightedTime(0.25, 1 / 3, 1 / 3)).toBe(0.25);
  });

  test('formatFloat32, parseTrackName, fromData, continuityAt', () => {
    expect(() => formatFloat32('1' as never)).toThrow(/x must be a finite number, got "1"/);
    expect(() => parseTrackName(5 as never)).toThrow(/name must be a string, got 5/);
    expect(() => HermiteSpline.fromData({} as never)).toThrow(TypeError);
    expect(() => HermiteSpline.fromData({} as never)).toThrow(/data must be SplineData/);
    expect(() => s.continuityAt(Object.create(null))).toThrow(/i must be an integer/);
    expect(s.continuityAt(1)).toBe('C2');
  });
});
