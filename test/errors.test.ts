// docs/design.md §5: every bad input gets a TypeError or RangeError naming the argument, the index and the value.
import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../src/index.ts';
import { thrown } from './support/assert.ts';

const P = [
  [0, 0],
  [1, 2],
  [3, 1],
  [4, 4],
];
const T = [
  [1, 0],
  [1, 1],
  [0, 1],
  [1, 0],
];

function expectError(f: () => unknown, type: typeof TypeError | typeof RangeError, message: RegExp): void {
  const error = thrown(f);
  expect(error, 'expected a throw').toBeInstanceOf(type);
  expect((error as Error).message).toMatch(message);
}

describe('coordinates', () => {
  test.each([
    ['a string', '1', TypeError, /points\[2\]\[1\] must be a finite number, got "1"/],
    ['null', null, TypeError, /points\[2\]\[1\] must be a finite number, got null/],
    ['undefined', undefined, TypeError, /points\[2\]\[1\] must be a finite number, got undefined/],
    ['NaN', Number.NaN, RangeError, /points\[2\]\[1\] must be a finite number, got NaN/],
    ['Infinity', Number.POSITIVE_INFINITY, RangeError, /points\[2\]\[1\] must be a finite number, got Infinity/],
    ['-Infinity', Number.NEGATIVE_INFINITY, RangeError, /points\[2\]\[1\] must be a finite number, got -Infinity/],
  ] as const)('%s in a point is rejected by interpolate and the constructor', (_, bad, type, message) => {
    const points = P.map((p) => [...p]) as unknown[][];
    points[2]![1] = bad;
    expectError(() => HermiteSpline.interpolate(points as number[][]), type, message);
    expectError(() => new HermiteSpline({ points: points as number[][], tangents: T }), type, message);
  });

  test('a NaN tangent names the tangent and its index', () => {
    const tangents = T.map((t) => [...t]);
    tangents[3]![0] = Number.NaN;
    expectError(
      () => new HermiteSpline({ points: P, tangents }),
      RangeError,
      /tangents\[3\]\[0\] must be a finite number, got NaN/,
    );
  });

  test('a point that is not an array is a TypeError naming it', () => {
    expectError(
      () => HermiteSpline.interpolate([[0, 0], 5 as unknown as number[], [1, 1]]),
      TypeError,
      /points\[1\] must be an array, got 5/,
    );
  });
});

describe('dimensions and counts', () => {
  test('mixed dimensions name the point and the expected dimension', () => {
    expectError(
      () =>
        HermiteSpline.interpolate([
          [0, 0],
          [1, 1],
          [2, 2, 2],
        ]),
      RangeError,
      /points\[2\] has 3 coordinates, expected 2, the dimension of points\[0\]/,
    );
  });
  test('a tangent of the wrong dimension is rejected', () => {
    expectError(
      () => new HermiteSpline({ points: P, tangents: [[1, 0], [1, 1], [0], [1, 0]] }),
      RangeError,
      /tangents\[2\] has 1 coordinates, expected 2/,
    );
  });
  test('too few points for a rule says how many and for whom', () => {
    expectError(
      () => HermiteSpline.interpolate([[1, 2]], { method: 'natural' }),
      RangeError,
      /points must hold at least 2 points for method 'natural', got 1/,
    );
    expectError(
      () => new HermiteSpline({ points: [[0]], tangents: [[1]] }),
      RangeError,
      /points must hold at least 2 points/,
    );
  });
  test('the wrong number of tangents is rejected', () => {
    expectError(
      () => new HermiteSpline({ points: P, tangents: T.slice(0, 3) }),
      RangeError,
      /tangents must hold 4 tangents, one per point, got 3/,
    );
  });
  test('tangents and inTangents together, or neither, is a TypeError', () => {
    expectError(
      () => new HermiteSpline({ points: P, tangents: T, inTangents: T, outTangents: T }),
      TypeError,
      /either tangents, or inTangents and outTangents/,
    );
    expectError(() => new HermiteSpline({ points: P, inTangents: T }), TypeError, /tangents are required/);
  });
  test('zero-dimensional points are rejected', () => {
    expectError(() => HermiteSpline.interpolate([[], []]), RangeError, /points\[0\] must have at least 1 coordinate/);
  });
});

describe('knots', () => {
  test('non-increasing knots name the first bad index and both values', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { knots: [0, 1, 1, 2] }),
      RangeError,
      /options\.knots\[2\] = 1 must be greater than options\.knots\[1\] = 1: knots must be strictly increasing/,
    );
    expectError(
      () => new HermiteSpline({ points: P, tangents: T, knots: [0, 2, 1, 3] }),
      RangeError,
      /knots\[2\] = 1 must be greater than knots\[1\] = 2/,
    );
  });
  test('the wrong number of knots is rejected, with n + 1 for closed splines', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { knots: [0, 1, 2] }),
      RangeError,
      /options\.knots must hold 4 values, got 3/,
    );
    expectError(
      () => HermiteSpline.interpolate(P, { knots: [0, 1, 2, 3], ends: 'closed' }),
      RangeError,
      /options\.knots must hold 5 values, got 4/,
    );
  });
  test('a NaN knot is named', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { knots: [0, 1, Number.NaN, 3] }),
      RangeError,
      /options\.knots\[2\] must be a finite number, got NaN/,
    );
  });
  test('knots and alpha together are rejected', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { knots: [0, 1, 2, 3], alpha: 0.5 }),
      RangeError,
      /knots and options\.alpha cannot both be given/,
    );
  });
  test('coincident points with alpha > 0 name both indices', () => {
    expectError(
      () =>
        HermiteSpline.interpolate(
          [
            [0, 0],
            [1, 1],
            [1, 1],
            [2, 0],
          ],
          { alpha: 0.5 },
        ),
      RangeError,
      /points\[1\] and points\[2\] coincide, so alpha = 0.5 would give equal knots/,
    );
    // alpha = 0 keeps uniform knots, which repeated points do not break.
    expect(() =>
      HermiteSpline.interpolate(
        [
          [0, 0],
          [1, 1],
          [1, 1],
          [2, 0],
        ],
        { alpha: 0 },
      ),
    ).not.toThrow();
  });
  test('points so close that their α-knots round together are rejected, not turned into NaN', () => {
    expectError(
      // Knots 0, 1000, then 1000 + (1e-30)^½ = 1000 + 1e-15, which rounds to 1000.
      () =>
        HermiteSpline.interpolate(
          [
            [1e6, 0],
            [0, 0],
            [1e-30, 0],
          ],
          { alpha: 0.5 },
        ),
      RangeError,
      /points\[1\] and points\[2\] are too close \(distance 1e-30\), so alpha = 0\.5 would give equal knots/,
    );
  });
  test('alpha outside [0, 1] is rejected', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { alpha: 1.5 }),
      RangeError,
      /options\.alpha must be in \[0, 1\], got 1\.5/,
    );
  });
});

describe('options', () => {
  test('an unknown method lists the choices', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { method: 'bspline' as never }),
      RangeError,
      /options\.method must be one of 'catmull-rom', 'cardinal', .* got "bspline"/,
    );
  });
  test('an unknown end condition is rejected', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { ends: 'periodic' as never }),
      RangeError,
      /options\.ends must be 'natural', 'closed', 'not-a-knot', 'reflect', 'duplicate' or \[start, end\] \(each a tangent, 'natural', 'not-a-knot' or \{ derivative, value \}\), got "periodic"/,
    );
  });
  test('not-a-knot is only for the natural method', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { method: 'catmull-rom', ends: 'not-a-knot' }),
      RangeError,
      /not supported by method 'catmull-rom'/,
    );
  });
  test('clamped end tangents of the wrong dimension are rejected', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { ends: [[1, 0], [1]] }),
      RangeError,
      /options\.ends\[1\] must have 2 coordinates, got 1/,
    );
  });
  test('a misspelt option is rejected rather than ignored', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { method: 'catmull-rom', tension: 0.5 } as never),
      RangeError,
      /options\.tension is not a known option/,
    );
    expectError(
      () => HermiteSpline.interpolate(P, { aplha: 0.5 } as never),
      RangeError,
      /options\.aplha is not a known option/,
    );
  });
  test('TCB outside [-1, 1] names the parameter and index', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { method: 'kochanek-bartels', tension: 2 }),
      RangeError,
      /tension must be in \[-1, 1\], got 2/,
    );
    expectError(
      () => HermiteSpline.interpolate(P, { method: 'kochanek-bartels', bias: [0, 0, -1.5, 0] }),
      RangeError,
      /bias\[2\] must be in \[-1, 1\], got -1\.5/,
    );
  });
  test('closed must be a boolean and agree with ends', () => {
    expectError(
      () => HermiteSpline.interpolate(P, { closed: 'yes' as never }),
      TypeError,
      /options\.closed must be a boolean, got "yes"/,
    );
    expectError(
      () => HermiteSpline.interpolate(P, { closed: true, ends: 'natural' }),
      RangeError,
      /options\.ends must be 'closed' or omitted/,
    );
  });
  test('options that are not an object are a TypeError', () => {
    expectError(() => HermiteSpline.interpolate(P, 5 as never), TypeError, /options must be an object, got 5/);
    expectError(() => new HermiteSpline(null as never), TypeError, /options must be an object, got null/);
  });
});

describe('method arguments', () => {
  const s = HermiteSpline.interpolate(P);
  test('u must be finite', () => {
    expectError(() => s.point(Number.NaN), RangeError, /u must be a finite number, got NaN/);
    expectError(() => s.derivative('1' as never), TypeError, /u must be a finite number, got "1"/);
  });
  test('derivative order must be a non-negative integer', () => {
    expectError(() => s.derivative(0.5, 1.5), RangeError, /order must be an integer ≥ 0, got 1\.5/);
    expectError(() => s.derivative(0.5, -1), RangeError, /order must be an integer ≥ 0, got -1/);
  });
  test('sample count must be an integer ≥ 2', () => {
    expectError(() => s.sample(1), RangeError, /count must be an integer ≥ 2, got 1/);
  });
  test('out must be a big enough Float64Array', () => {
    expectError(() => s.point(0, new Float64Array(1)), TypeError, /out must be a Float64Array of length ≥ 2/);
    expectError(() => s.sample(10, new Float64Array(19)), TypeError, /out must be a Float64Array of length ≥ 20/);
  });
  test('sampleAt names the bad parameter', () => {
    expectError(() => s.sampleAt([0, Number.NaN]), RangeError, /us\[1\] must be a finite number, got NaN/);
  });
  test('indices are checked', () => {
    expectError(() => s.knotPoint(4), RangeError, /i must be an integer point index in \[0, 3\], got 4/);
    expectError(() => s.segmentBezier(3), RangeError, /i must be an integer segment index in \[0, 2\], got 3/);
    expectError(
      () => s.continuityAt(0),
      RangeError,
      /i must be a join in \[1, 2\] \(the two end knots of an open spline are not joins\), got 0/,
    );
    expectError(
      () => s.withContinuity(1, 'C3' as never),
      RangeError,
      /kind must be one of 'G0', 'G1', 'C1', 'C2', got "C3"/,
    );
    expectError(() => s.withTangent(1, 'left' as never, [0, 0]), RangeError, /side must be one of 'in', 'out', 'both'/);
    expectError(() => s.withPoint(1, [0]), RangeError, /p must have 2 coordinates, got 1/);
  });
});

describe('overflow', () => {
  test('finite input whose cubic overflows is rejected, never evaluated to Infinity or NaN', () => {
    expectError(
      () => new HermiteSpline({ points: [[0], [1]], tangents: [[1e308], [1e308]], knots: [0, 10] }),
      RangeError,
      /segment 0 overflows: its points, tangents and knot interval give a non-finite coefficient/,
    );
    expectError(
      () => HermiteSpline.interpolate([[-1.5e308], [1.5e308], [-1.5e308]], { method: 'catmull-rom' }),
      RangeError,
      /overflows|beyond ±MAX_COORDINATE/,
    );
  });
});
