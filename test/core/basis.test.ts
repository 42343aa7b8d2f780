import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  B_SPLINE,
  BEZIER,
  basisConversionMatrix,
  blend,
  CATMULL_ROM,
  cardinal,
  constraintMatrix,
  convertBasis,
  HERMITE,
  powerCoefficients,
  powerDerivative,
  powerPoint,
} from '../../src/core/basis.ts';
import { identity4, invert4, multiply4, solve4 } from '../../src/math/matrix4.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { geometryOf, PARABOLA } from '../support/oracles.ts';
import { fcParams } from '../support/rng.ts';

const EPS = Number.EPSILON;
const STANDARD = [
  ['hermite', HERMITE],
  ['bezier', BEZIER],
  ['catmull-rom', CATMULL_ROM],
  ['b-spline', B_SPLINE],
] as const;

const unit = fc.double({ min: -1, max: 1, noNaN: true });
const param = fc.double({ min: 0, max: 1, noNaN: true });
const coefficients = fc.tuple(unit, unit, unit, unit); // [c3, c2, c1, c0] of a cubic
const poly = ([c3, c2, c1, c0]: readonly number[], t: number) => ((c3! * t + c2!) * t + c1!) * t + c0!;
const polyD = ([c3, c2, c1]: readonly number[], t: number) => (3 * c3! * t + 2 * c2!) * t + c1!;
const apply = (a: ArrayLike<number>, v: readonly number[]) =>
  [0, 1, 2, 3].map((i) => a[4 * i]! * v[0]! + a[4 * i + 1]! * v[1]! + a[4 * i + 2]! * v[2]! + a[4 * i + 3]! * v[3]!);
const dot4 = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!;
const maxAbs = (v: ArrayLike<number>) => Array.from(v).reduce((m, x) => Math.max(m, Math.abs(x)), 0);

// Independent oracles: the basis functions as printed in the literature, not derived from the matrices.
const bernstein = (t: number) => [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3];
const bSplineBasis = (t: number) => [
  (1 - t) ** 3 / 6,
  (3 * t ** 3 - 6 * t ** 2 + 4) / 6,
  (-3 * t ** 3 + 3 * t ** 2 + 3 * t + 1) / 6,
  t ** 3 / 6,
];

describe('constraintMatrix: M = A⁻¹', () => {
  it.each(STANDARD)('invert4(constraintMatrix(%s)) (Gauss–Jordan) equals the basis matrix to 1e-15', (name, M) => {
    const A = constraintMatrix(name);
    assertVectorClose(invert4(A), M, { abs: 1e-15 }, `${name}: A⁻¹`);
    assertVectorClose(multiply4(A, M), identity4(), { abs: 1e-15 }, `${name}: A·M`);
  });

  it('cardinal: invert4(constraintMatrix("cardinal", τ)) equals cardinal(τ) for τ ∈ [−1, 0.75]', () => {
    fc.assert(
      fc.property(fc.double({ min: -1, max: 0.75, noNaN: true }), (tension) => {
        // A has entries up to 3/s (s = (1 − τ)/2 ≥ 1/8), so cond(A) grows like 1/s: tolerance 1e-15/s.
        const s = (1 - tension) / 2;
        assertVectorClose(invert4(constraintMatrix('cardinal', tension)), cardinal(tension), { abs: 1e-15 / s });
      }),
      fcParams(),
    );
  });

  it('hermite rows are x(0), x(1), x′(0), x′(1) of the power form', () => {
    fc.assert(
      fc.property(coefficients, (c) => {
        const expected = [poly(c, 0), poly(c, 1), polyD(c, 0), polyD(c, 1)];
        assertVectorClose(apply(constraintMatrix('hermite'), c), expected, { abs: 4 * EPS });
      }),
      fcParams(),
    );
  });

  it('bezier rows (Bernstein identities) give control points whose Bernstein sum is the cubic', () => {
    fc.assert(
      fc.property(coefficients, param, (c, t) => {
        const g = apply(constraintMatrix('bezier'), c);
        assertClose(dot4(bernstein(t), g), poly(c, t), { abs: 16 * EPS });
      }),
      fcParams(),
    );
  });

  it('b-spline rows (blossom at uniform knots) give control points whose B-spline sum is the cubic', () => {
    fc.assert(
      fc.property(coefficients, param, (c, t) => {
        const g = apply(constraintMatrix('b-spline'), c); // |g| ≤ 12.7·max|c|
        assertClose(dot4(bSplineBasis(t), g), poly(c, t), { abs: 64 * EPS });
      }),
      fcParams(),
    );
  });

  it('catmull-rom rows interpolate x(0), x(1) with central-difference tangents (P1 − P−1)/2, (P2 − P0)/2', () => {
    fc.assert(
      fc.property(coefficients, (c) => {
        const [pm, p0, p1, p2] = apply(constraintMatrix('catmull-rom'), c) as [number, number, number, number];
        const expected = [poly(c, 0), poly(c, 1), polyD(c, 0), polyD(c, 1)];
        assertVectorClose([p0, p1, (p1 - pm) / 2, (p2 - p0) / 2], expected, { abs: 32 * EPS });
      }),
      fcParams(),
    );
  });

  it('rejects an unknown basis name and tension 1 (zero tangents determine no P−1, P2)', () => {
    expect(() => constraintMatrix('nurbs' as 'hermite')).toThrow(RangeError);
    expect(() => constraintMatrix('nurbs' as 'hermite')).toThrow(/name must be one of 'hermite'.*got "nurbs"/);
    expect(() => constraintMatrix('cardinal', 1)).toThrow(/tension must not be 1/);
    expect(() => constraintMatrix('cardinal', Number.NaN)).toThrow(/tension must be a finite number, got NaN/);
  });
});

describe('cardinal(tension)', () => {
  it('cardinal(0) is bit-for-bit CATMULL_ROM', () => {
    expect(Array.from(cardinal(0))).toEqual(Array.from(CATMULL_ROM));
  });

  it('interpolates P0, P1 with end tangents s(P1 − P−1), s(P2 − P0), s = (1 − τ)/2 (τ = 1: zero tangents)', () => {
    const tensions = fc.oneof(fc.constant(1), fc.double({ min: -2, max: 2, noNaN: true }));
    fc.assert(
      fc.property(tensions, fc.tuple(unit, unit, unit, unit), (tension, g) => {
        const M = cardinal(tension);
        const s = (1 - tension) / 2;
        const at = (t: number, order: number) => dot4(blend(M, t, undefined, order), g);
        const expected = [g[1], g[2], s * (g[2] - g[0]), s * (g[3] - g[1])];
        assertVectorClose([at(0, 0), at(1, 0), at(0, 1), at(1, 1)], expected, { abs: 16 * EPS });
      }),
      fcParams(),
    );
  });

  it('rejects a non-finite or non-number tension, naming it', () => {
    expect(() => cardinal(Number.NaN)).toThrow(RangeError);
    expect(() => cardinal(Number.POSITIVE_INFINITY)).toThrow(/tension must be a finite number, got Infinity/);
    expect(() => cardinal('0.5' as unknown as number)).toThrow(TypeError);
  });
});

describe('blend(M, t, out, order)', () => {
  it('HERMITE gives eq [4]: b1 = 2t³−3t²+1, b2 = −2t³+3t², b3 = t³−2t²+t, b4 = t³−t², and their derivatives', () => {
    const exact = [
      (t: number) => [2 * t ** 3 - 3 * t ** 2 + 1, -2 * t ** 3 + 3 * t ** 2, t ** 3 - 2 * t ** 2 + t, t ** 3 - t ** 2],
      (t: number) => [6 * t * t - 6 * t, -6 * t * t + 6 * t, 3 * t * t - 4 * t + 1, 3 * t * t - 2 * t],
      (t: number) => [12 * t - 6, -12 * t + 6, 6 * t - 4, 6 * t - 2],
      () => [12, -12, 6, 6],
    ];
    fc.assert(
      fc.property(fc.double({ min: -2, max: 3, noNaN: true }), fc.integer({ min: 0, max: 3 }), (t, order) => {
        const scale = 1 + Math.abs(t) ** 3; // the size of the monomials: rounding is relative to it
        assertVectorClose(blend(HERMITE, t, undefined, order), exact[order]!(t), { abs: 32 * EPS * scale });
      }),
      fcParams(),
    );
  });

  it('BEZIER gives the Bernstein polynomials and B_SPLINE the uniform B-spline basis functions', () => {
    fc.assert(
      fc.property(param, (t) => {
        assertVectorClose(blend(BEZIER, t), bernstein(t), { abs: 8 * EPS });
        assertVectorClose(blend(B_SPLINE, t), bSplineBasis(t), { abs: 8 * EPS });
      }),
      fcParams(),
    );
  });

  it('blends sum to 1 and their derivatives to 0 (affine invariance); for HERMITE b1 + b2 = 1', () => {
    fc.assert(
      fc.property(param, fc.integer({ min: 0, max: 3 }), fc.double({ min: -1, max: 1, noNaN: true }), (t, n, tau) => {
        for (const M of [BEZIER, CATMULL_ROM, B_SPLINE, cardinal(tau)]) {
          const b = blend(M, t, undefined, n);
          assertClose(b[0]! + b[1]! + b[2]! + b[3]!, n === 0 ? 1 : 0, { abs: 64 * EPS });
        }
        const h = blend(HERMITE, t, undefined, n);
        assertClose(h[0]! + h[1]!, n === 0 ? 1 : 0, { abs: 32 * EPS });
      }),
      fcParams(),
    );
  });

  it('rejects bad t, order, matrix and out, naming the argument and value', () => {
    expect(() => blend(HERMITE, Number.NaN)).toThrow(RangeError);
    expect(() => blend(HERMITE, Number.NaN)).toThrow(/^t must be a finite number, got NaN$/);
    expect(() => blend(HERMITE, 0.5, undefined, 4)).toThrow(/order must be an integer in 0\.\.3, got 4/);
    expect(() => blend(HERMITE, 0.5, undefined, 1.5)).toThrow(/order must be an integer in 0\.\.3, got 1\.5/);
    expect(() => blend(new Float64Array(15), 0)).toThrow(/M must hold 16 entries.*got 15/);
    expect(() => blend([...HERMITE.slice(0, 15), Number.NaN], 0)).toThrow(/M\[15\] must be a finite number, got NaN/);
    expect(() => blend(HERMITE, 0, new Float64Array(3))).toThrow(RangeError);
    expect(() => blend(HERMITE, 0, new Float64Array(3))).toThrow(
      /out must be a Float64Array of length 4, got one of length 3/,
    );
    expect(() => blend(HERMITE, 0, [0, 0, 0, 0] as unknown as Float64Array)).toThrow(TypeError);
  });
});

describe('basisConversionMatrix(from, to)', () => {
  it('HERMITE → BEZIER is [[1,0,0,0],[1,0,⅓,0],[0,1,0,−⅓],[0,1,0,0]], correctly rounded', () => {
    expect(Array.from(basisConversionMatrix(HERMITE, BEZIER))).toEqual([
      1,
      0,
      0,
      0,
      1,
      0,
      1 / 3,
      0,
      0,
      1,
      0,
      -1 / 3,
      0,
      1,
      0,
      0,
    ]);
  });

  it('B_SPLINE → BEZIER is ⅙[[1,4,1,0],[0,4,2,0],[0,2,4,0],[0,1,4,1]], correctly rounded', () => {
    const expected = [1, 4, 1, 0, 0, 4, 2, 0, 0, 2, 4, 0, 0, 1, 4, 1].map((k) => k / 6);
    expect(Array.from(basisConversionMatrix(B_SPLINE, BEZIER))).toEqual(expected);
  });

  it('the exact integer path equals Gauss–Jordan solve4(M_to, M_from) to 1e-15 for all 16 pairs (identity on the diagonal)', () => {
    for (const [nameFrom, from] of STANDARD) {
      for (const [nameTo, to] of STANDARD) {
        const exact = basisConversionMatrix(from, to);
        const what = `${nameFrom} → ${nameTo}`;
        assertVectorClose(exact, solve4(to, from), { abs: 1e-15 * Math.max(1, maxAbs(exact)) }, what);
        if (from === to) expect(Array.from(exact)).toEqual(Array.from(identity4()));
      }
    }
  });

  it('recognises a standard basis by content: a copy of HERMITE converts identically', () => {
    const copy = Float64Array.from(HERMITE);
    expect(Array.from(basisConversionMatrix(copy, B_SPLINE))).toEqual(
      Array.from(basisConversionMatrix(HERMITE, B_SPLINE)),
    );
  });

  it('throws a RangeError when the target basis is singular, e.g. cardinal(1)', () => {
    expect(() => basisConversionMatrix(HERMITE, cardinal(1))).toThrow(RangeError);
    expect(() => basisConversionMatrix(HERMITE, cardinal(1))).toThrow(/to is singular/);
    expect(() => basisConversionMatrix(cardinal(1), HERMITE)).not.toThrow();
  });
});

describe('convertBasis(from, to, g, dimension)', () => {
  const bases = [...STANDARD.map(([, M]) => M), cardinal(0.3), cardinal(1)];
  const targets = [...STANDARD.map(([, M]) => M), cardinal(-0.4)];

  it('preserves the curve: [t³ t² t 1]·M_from·g_from = [t³ t² t 1]·M_to·g_to, in 1 to 5 dimensions', () => {
    const arb = fc
      .integer({ min: 1, max: 5 })
      .chain((dim) =>
        fc.tuple(
          fc.constant(dim),
          fc.integer({ min: 0, max: bases.length - 1 }),
          fc.integer({ min: 0, max: targets.length - 1 }),
          fc.array(unit, { minLength: 4 * dim, maxLength: 4 * dim }),
          param,
        ),
      );
    fc.assert(
      fc.property(arb, ([dim, i, j, g, t]) => {
        const from = bases[i]!;
        const to = targets[j]!;
        const converted = convertBasis(from, to, g, dim);
        // Rounding is relative to the largest control value of either form (B-spline controls can be ~13× larger).
        const scale = Math.max(maxAbs(g), maxAbs(converted));
        const bf = blend(from, t);
        const bt = blend(to, t);
        for (let k = 0; k < dim; k++) {
          const column = (v: ArrayLike<number>) => [0, 1, 2, 3].map((c) => v[c * dim + k]!);
          assertClose(dot4(bt, column(converted)), dot4(bf, column(g)), { abs: 64 * EPS * scale }, `coordinate ${k}`);
        }
      }),
      fcParams(),
    );
  });

  it('round trips from → to → from to 1e-14 of the geometry size', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 3 }),
        fc.integer({ min: 0, max: 4 }),
        fc.array(unit, { minLength: 8, maxLength: 8 }),
        (i, j, g) => {
          const from = targets[i]!;
          const to = targets[j]!;
          const back = convertBasis(to, from, convertBasis(from, to, g, 2), 2);
          assertVectorClose(back, g, { abs: 1e-14 * Math.max(1e-300, maxAbs(g)) });
        },
      ),
      fcParams(),
    );
  });

  it('Hermite → Bézier gives [P0, P0 + R0/3, P1 − R1/3, P1]; nested and flat geometry agree exactly', () => {
    const nested = [
      [0, 0],
      [1, 0],
      [3, 3],
      [3, -3],
    ];
    const flat = convertBasis(HERMITE, BEZIER, nested, 2);
    expect(Array.from(flat)).toEqual([0, 0, 1, 1, 0, 1, 1, 0]);
    expect(Array.from(convertBasis(HERMITE, BEZIER, nested.flat(), 2))).toEqual(Array.from(flat));
  });

  it('rejects bad geometry and dimension, naming the index and value', () => {
    const ok = [
      [0, 0],
      [1, 1],
      [0, 0],
      [1, 1],
    ];
    expect(() => convertBasis(HERMITE, BEZIER, [[0, 0], [1], [0, 0], [0, 0]], 2)).toThrow(
      /g\[1\] has 1 coordinates, expected dimension = 2/,
    );
    expect(() => convertBasis(HERMITE, BEZIER, [0, 0, 1, 1, 0, 0, 1], 2)).toThrow(
      /g must hold 4·dimension = 8 numbers for dimension 2, got 7/,
    );
    expect(() =>
      convertBasis(
        HERMITE,
        BEZIER,
        [
          [0, 0],
          [Number.NaN, 1],
          [0, 0],
          [1, 1],
        ],
        2,
      ),
    ).toThrow(/g\[1\]\[0\] must be a finite number, got NaN/);
    expect(() => convertBasis(HERMITE, BEZIER, ok, 0)).toThrow(/dimension must be an integer ≥ 1, got 0/);
    expect(() => convertBasis(HERMITE, BEZIER, ok, 2, new Float64Array(4))).toThrow(
      /out must be a Float64Array of length 8/,
    );
  });
});

describe('powerCoefficients(M, g, dimension)', () => {
  it('HERMITE with g = [0, 1, 0, 3] is x(t) = t³: [1, 0, 0, 0]; 2D layout is coordinate-major', () => {
    expect(Array.from(powerCoefficients(HERMITE, [0, 1, 0, 3], 1))).toEqual([1, 0, 0, 0]);
    // (t, t²): x = t → [0, 0, 1, 0], y = t² → [0, 1, 0, 0]
    expect(Array.from(powerCoefficients(HERMITE, geometryOf(PARABOLA), 2))).toEqual([0, 0, 1, 0, 0, 1, 0, 0]);
  });

  it('powerDerivative of powerCoefficients equals Σ blend(M, t, order)·g for every basis and order 0..3', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 3 }),
        fc.array(unit, { minLength: 12, maxLength: 12 }),
        param,
        fc.integer({ min: 0, max: 3 }),
        (i, g, t, order) => {
          const M = STANDARD[i]![1];
          const c = powerCoefficients(M, g, 3);
          const viaPower = powerDerivative(c, 3, t, order);
          const b = blend(M, t, undefined, order);
          for (let k = 0; k < 3; k++) {
            const expected = b[0]! * g[k]! + b[1]! * g[3 + k]! + b[2]! * g[6 + k]! + b[3]! * g[9 + k]!;
            // Derivative blends reach 12 in magnitude (order 2 at t = 1), coefficients 6: 128ε covers both forms.
            assertClose(viaPower[k]!, expected, { abs: 128 * EPS * Math.max(1e-300, maxAbs(g)) });
          }
        },
      ),
      fcParams(),
    );
  });
});

describe('powerPoint / powerDerivative bad input', () => {
  it('names a non-finite coefficient (typed or plain array) and rejects strings and a wrong length', () => {
    expect(() => powerPoint(Float64Array.of(1, Number.NaN, 0, 0), 1, 0.5)).toThrow(
      /c\[1\] must be a finite number, got NaN/,
    );
    expect(() => powerPoint([1, 0, 0, Number.POSITIVE_INFINITY], 1, 0.5)).toThrow(/c\[3\] must be a finite number/);
    expect(() => powerPoint(['1', 0, 0, 0] as unknown as number[], 1, 0.5)).toThrow(TypeError);
    expect(() => powerPoint(new Float64Array(7), 2, 0.5)).toThrow(/c must hold 4·dimension = 8 numbers, got 7/);
    expect(() => powerDerivative([1, 0, 0, 0], 1, 0.5, 5)).toThrow(/order must be an integer in 0\.\.3, got 5/);
  });
});

describe('math/matrix4', () => {
  it('invert4(A)·A = I for random diagonally dominant A (cond ≲ 10), to 1e-14', () => {
    fc.assert(
      fc.property(fc.array(unit, { minLength: 16, maxLength: 16 }), (entries) => {
        const a = Float64Array.from(entries, (v, i) => (i % 5 === 0 ? 4 + v : v));
        assertVectorClose(multiply4(invert4(a), a), identity4(), { abs: 1e-14 });
      }),
      fcParams(),
    );
  });

  it('pivots: a matrix with a zero leading entry inverts exactly (permutation)', () => {
    const p = Float64Array.of(0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0);
    const pt = Float64Array.of(0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0);
    expect(Array.from(invert4(p))).toEqual(Array.from(pt));
  });

  it('multiply4 may write into one of its inputs', () => {
    const a = Float64Array.from(HERMITE);
    const expected = multiply4(HERMITE, constraintMatrix('hermite'));
    expect(Array.from(multiply4(a, constraintMatrix('hermite'), a))).toEqual(Array.from(expected));
  });

  it('throws a RangeError for a singular matrix and names a bad entry', () => {
    expect(() => invert4(cardinal(1))).toThrow(/a is singular/);
    expect(() => invert4([1, 2, 3])).toThrow(/a must hold 16 entries/);
    expect(() => multiply4(HERMITE, [...HERMITE.slice(0, 3), Number.POSITIVE_INFINITY, ...HERMITE.slice(4)])).toThrow(
      /b\[3\] must be a finite number, got Infinity/,
    );
  });
});
