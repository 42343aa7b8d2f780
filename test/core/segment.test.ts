import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { HERMITE, powerCoefficients } from '../../src/core/basis.ts';
import {
  bezierToHermite,
  hermitePowerCoefficients,
  hermiteToBezier,
  MAX_QUADRATICS,
  reverseSegment,
  segmentDerivative,
  segmentPoint,
  segmentPointBlend,
  segmentPointMatrix,
  segmentQuadraticCount,
  segmentToQuadratics,
  splitSegment,
  subsegment,
} from '../../src/core/segment.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { geometryOf, PARABOLA } from '../support/oracles.ts';
import { fcParams } from '../support/rng.ts';

const EPS = Number.EPSILON;
const maxAbs = (v: ArrayLike<number>) => Array.from(v).reduce((m, x) => Math.max(m, Math.abs(x)), 0);
const param = fc.double({ min: 0, max: 1, noNaN: true });
const weights = fc.oneof(fc.constant(1), fc.double({ min: -3, max: 3, noNaN: true }));

/** A random segment: dim ∈ {1, 2, 3, 5}, coordinates uniform in [−1, 1] times 10^e, e ∈ [−7, 7]. */
const segments = fc.constantFrom(1, 2, 3, 5).chain((dim) =>
  fc.record({
    dim: fc.constant(dim),
    g: fc
      .tuple(
        fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 4 * dim, maxLength: 4 * dim }),
        fc.integer({ min: -7, max: 7 }),
      )
      .map(([v, e]) => Float64Array.from(v, (x) => x * 10 ** e)),
  }),
);

/** g with the weight applied to the tangents: the curve the TechNote's weighted form describes. */
function weighted(g: Float64Array, dim: number, w: number): Float64Array {
  return Float64Array.from(g, (v, i) => (i >= 2 * dim ? w * v : v));
}

/**
 * Absolute rounding floor for comparing evaluations: 16ε·max(|P0|, |P1|, |wR0|, |wR1|). For t ∈ [0, 1] the blending
 * functions are bounded (|b1|, |b2| ≤ 1, |b3|, |b4| ≤ 4/27) and the half-interval Horner terms sum to ≤ 4.5·max|g|, so
 * each evaluation is within ~6ε·max|g| of the exact value; two of them differ by at most twice that. A relative
 * tolerance alone would fail where a coordinate cancels to ~0. In the subnormal range rounding is absolute (≤ ½·2⁻¹⁰⁷⁴
 * per operation), hence the 16·MIN_VALUE term.
 */
const floor = (g: ArrayLike<number>) => 16 * EPS * maxAbs(g) + 16 * Number.MIN_VALUE;

/** Cubic Bézier by de Casteljau, an independent oracle. */
function deCasteljau(b: ArrayLike<number>, dim: number, t: number): Float64Array {
  return Float64Array.from({ length: dim }, (_, k) => {
    const lerp = (x: number, y: number) => x + t * (y - x);
    const [b0, b1, b2, b3] = [0, 1, 2, 3].map((i) => b[i * dim + k]!) as [number, number, number, number];
    const [c0, c1, c2] = [lerp(b0, b1), lerp(b1, b2), lerp(b2, b3)];
    return lerp(lerp(c0, c1), lerp(c1, c2));
  });
}

describe('evaluation: eq [4] blending, eq [5] matrix and Horner agree', () => {
  it('segmentPointBlend, segmentPointMatrix and segmentPoint agree to 1e-15 relative in 1D, 2D, 3D and 5D', () => {
    fc.assert(
      fc.property(segments, param, weights, ({ dim, g }, t, w) => {
        const tol = { rel: 1e-15, abs: floor(weighted(g, dim, w)) };
        const horner = segmentPoint(g, dim, t, undefined, w);
        assertVectorClose(segmentPointBlend(g, dim, t, undefined, w), horner, tol, 'blend vs Horner');
        assertVectorClose(segmentPointMatrix(g, dim, t, undefined, w), horner, tol, 'matrix vs Horner');
      }),
      fcParams(),
    );
  });

  it('all three interpolate P0 at t = 0 and P1 at t = 1 exactly; the end derivatives are exactly wR0 and wR1', () => {
    const exact = { abs: 0 }; // |diff| ≤ 0: equal as numbers (+0 and −0 alike)
    fc.assert(
      fc.property(segments, weights, ({ dim, g }, w) => {
        const gw = weighted(g, dim, w);
        for (const f of [segmentPoint, segmentPointBlend, segmentPointMatrix]) {
          assertVectorClose(f(g, dim, 0, undefined, w), g.subarray(0, dim), exact, `${f.name}(0)`);
          assertVectorClose(f(g, dim, 1, undefined, w), g.subarray(dim, 2 * dim), exact, `${f.name}(1)`);
        }
        assertVectorClose(segmentDerivative(g, dim, 0, 1, undefined, w), gw.subarray(2 * dim, 3 * dim), exact, 'P′(0)');
        assertVectorClose(segmentDerivative(g, dim, 1, 1, undefined, w), gw.subarray(3 * dim), exact, 'P′(1)');
      }),
      fcParams(),
    );
  });

  it('x(t) = t³ (g = [0, 1, 0, 3]): point t³ and derivatives 3t², 6t, 6', () => {
    const g = [0, 1, 0, 3];
    fc.assert(
      fc.property(fc.double({ min: -2, max: 3, noNaN: true }), (t) => {
        const expected = [t ** 3, 3 * t * t, 6 * t, 6];
        for (let order = 0; order <= 3; order++) {
          const scale = 6 * (1 + Math.abs(t) ** 3); // magnitude of the Horner terms, extrapolation included
          assertClose(segmentDerivative(g, 1, t, order)[0]!, expected[order]!, { rel: 1e-15, abs: 8 * EPS * scale });
        }
      }),
      fcParams(),
    );
  });

  it('the parabola p0=(0,0), r0=(1,0), p1=(1,1), r1=(1,2) is exactly (t, t²)', () => {
    const g = geometryOf(PARABOLA);
    for (const t of [0, 0.25, 0.5, 0.75, 1]) expect(Array.from(segmentPoint(g, 2, t))).toEqual([t, t * t]);
    expect(Array.from(segmentDerivative(g, 2, 0.75, 3))).toEqual([0, 0]);
  });
});

describe('derivatives and power coefficients', () => {
  it('segmentDerivative (orders 1–3) equals the differentiated hermitePowerCoefficients', () => {
    fc.assert(
      fc.property(segments, param, weights, fc.integer({ min: 1, max: 3 }), ({ dim, g }, t, w, order) => {
        const c = hermitePowerCoefficients(g, dim, w);
        const d = segmentDerivative(g, dim, t, order, undefined, w);
        for (let k = 0; k < dim; k++) {
          const [c3, c2, c1] = [c[4 * k]!, c[4 * k + 1]!, c[4 * k + 2]!];
          const expected = [0, 3 * c3 * t * t + 2 * c2 * t + c1, 6 * c3 * t + 2 * c2, 6 * c3][order]!;
          // Derivative terms reach 6|c3| ≤ 36·max|g|: the floor scales by that.
          assertClose(d[k]!, expected, { rel: 1e-15, abs: 40 * floor(weighted(g, dim, w)) }, `order ${order}`);
        }
      }),
      fcParams(),
    );
  });

  it('hermitePowerCoefficients equals powerCoefficients(HERMITE, [P0, P1, wR0, wR1]); t³ gives [1, 0, 0, 0]', () => {
    expect(Array.from(hermitePowerCoefficients([0, 1, 0, 3], 1))).toEqual([1, 0, 0, 0]);
    fc.assert(
      fc.property(segments, weights, ({ dim, g }, w) => {
        const gw = weighted(g, dim, w);
        assertVectorClose(hermitePowerCoefficients(g, dim, w), powerCoefficients(HERMITE, gw, dim), {
          abs: 4 * floor(gw),
        });
      }),
      fcParams(),
    );
  });

  it('weight w is the same curve as tangents scaled by w, for every evaluator and derivative', () => {
    fc.assert(
      fc.property(segments, param, weights, fc.integer({ min: 0, max: 3 }), ({ dim, g }, t, w, order) => {
        const gw = weighted(g, dim, w);
        const tol = { rel: 1e-15, abs: 40 * floor(gw) };
        assertVectorClose(segmentDerivative(g, dim, t, order, undefined, w), segmentDerivative(gw, dim, t, order), tol);
        assertVectorClose(segmentPointBlend(g, dim, t, undefined, w), segmentPointBlend(gw, dim, t), tol);
        assertVectorClose(segmentPointMatrix(g, dim, t, undefined, w), segmentPointMatrix(gw, dim, t), tol);
      }),
      fcParams(),
    );
  });
});

describe('split, subsegment, reverse', () => {
  it('splitSegment at t: left(s) = P(s·t) and right(s) = P(t + s(1 − t)) to 1e-14 of the geometry size', () => {
    fc.assert(
      fc.property(segments, param, param, weights, ({ dim, g }, t, s, w) => {
        const [left, right] = splitSegment(g, dim, t, undefined, undefined, w);
        const tol = { abs: 1e-14 * maxAbs(weighted(g, dim, w)) };
        assertVectorClose(segmentPoint(left, dim, s), segmentPoint(g, dim, s * t, undefined, w), tol, 'left');
        assertVectorClose(
          segmentPoint(right, dim, s),
          segmentPoint(g, dim, t + s * (1 - t), undefined, w),
          tol,
          'right',
        );
      }),
      fcParams(),
    );
  });

  it('subsegment(t0, t1)(s) = P(t0 + s(t1 − t0)), also reversed (t1 < t0) and extrapolated', () => {
    const ts = fc.double({ min: -0.5, max: 1.5, noNaN: true });
    fc.assert(
      fc.property(segments, ts, ts, param, weights, ({ dim, g }, t0, t1, s, w) => {
        const piece = subsegment(g, dim, t0, t1, undefined, w);
        // Extrapolating to |t| ≤ 1.5 grows the Horner terms by at most 1.5³: scale the floor with it.
        const tol = { abs: 1e-14 * 3.4 * maxAbs(weighted(g, dim, w)) };
        assertVectorClose(segmentPoint(piece, dim, s), segmentPoint(g, dim, t0 + s * (t1 - t0), undefined, w), tol);
      }),
      fcParams(),
    );
  });

  it('reverseSegment(s) = P(1 − s); reversing twice is exactly the identity; in place (out = g) works', () => {
    fc.assert(
      fc.property(segments, param, ({ dim, g }, s) => {
        const r = reverseSegment(g, dim);
        assertVectorClose(segmentPoint(r, dim, s), segmentPoint(g, dim, 1 - s), { abs: floor(g) });
        expect(Array.from(reverseSegment(r, dim))).toEqual(Array.from(g));
        const copy = g.slice();
        expect(reverseSegment(copy, dim, copy)).toBe(copy);
        expect(Array.from(copy)).toEqual(Array.from(r));
      }),
      fcParams(),
    );
  });

  it('splitSegment in place (outLeft = g) gives the same pieces; splitting at t = 0 leaves a point on the left', () => {
    const g = Float64Array.of(0, 1, 0, 3);
    const [left0, right0] = splitSegment(g, 1, 0.5);
    const copy = g.slice();
    splitSegment(copy, 1, 0.5, copy);
    expect(Array.from(copy)).toEqual(Array.from(left0));
    expect(Array.from(right0)).toEqual([0.125, 1, 0.375, 1.5]);
    expect(Array.from(splitSegment(g, 1, 0)[0])).toEqual([0, 0, 0, 0]);
  });
});

describe('Hermite ⇄ cubic Bézier (F2)', () => {
  it('hermiteToBezier of the parabola (t, t²) is [(0,0), (⅓,0), (⅔,⅓), (1,1)]', () => {
    expect(Array.from(hermiteToBezier(geometryOf(PARABOLA), 2))).toEqual([0, 0, 1 / 3, 0, 1 - 1 / 3, 1 - 2 / 3, 1, 1]);
  });

  it('bezierToHermite(hermiteToBezier(g)) = g to 16ε·max|g| (a round trip through P0 + R0/3)', () => {
    fc.assert(
      fc.property(segments, ({ dim, g }) => {
        assertVectorClose(bezierToHermite(hermiteToBezier(g, dim), dim), g, { rel: 1e-15, abs: floor(g) });
      }),
      fcParams(),
    );
  });

  it('de Casteljau on hermiteToBezier(g, w) equals the weighted Hermite curve pointwise', () => {
    fc.assert(
      fc.property(segments, param, weights, ({ dim, g }, t, w) => {
        const b = hermiteToBezier(g, dim, undefined, w);
        const tol = { rel: 1e-15, abs: floor(weighted(g, dim, w)) };
        assertVectorClose(deCasteljau(b, dim, t), segmentPoint(g, dim, t, undefined, w), tol);
      }),
      fcParams(),
    );
  });
});

describe('segmentToQuadratics (F18)', () => {
  const quadAt = (q: Float64Array, dim: number, i: number, s: number, k: number) =>
    (1 - s) ** 2 * q[3 * i * dim + k]! +
    2 * s * (1 - s) * q[(3 * i + 1) * dim + k]! +
    s * s * q[(3 * i + 2) * dim + k]!;
  const bezierD3Norm = (g: Float64Array, dim: number) => {
    const b = hermiteToBezier(g, dim);
    const d3 = Array.from({ length: dim }, (_, k) => b[3 * dim + k]! - 3 * b[2 * dim + k]! + 3 * b[dim + k]! - b[k]!);
    return Math.hypot(...d3);
  };
  // Cubics that really are cubic (|d3| > 1e-3 of the size, far from underflow), tolerances from the one-quad error down to 1/2000 of it.
  const cases = fc
    .tuple(segments, fc.double({ min: 1, max: 2000, noNaN: true }))
    .filter(([{ dim, g }]) => maxAbs(g) > 1e-100 && bezierD3Norm(g, dim) > 1e-3 * maxAbs(g));

  // The slowest unit test, 0.9–1.5 s of CPU alone across runs: the unit timeout in vite.config.ts is set from it.
  it('the bound is exact: sampled |C − Q| (2000 samples per piece + golden-section refinement) reaches it within 1e-9 relative, ≤ tolerance', () => {
    fc.assert(
      fc.property(cases, ([{ dim, g }, ratio]) => {
        const tolerance = ((Math.sqrt(3) / 36) * bezierD3Norm(g, dim)) / ratio;
        const { count, quads, bound } = segmentToQuadratics(g, dim, tolerance);
        expect(bound).toBeLessThanOrEqual(tolerance);
        const cubic = new Float64Array(dim);
        const distance = (i: number, s: number) => {
          segmentPoint(g, dim, (i + s) / count, cubic);
          return Math.hypot(...Array.from(cubic, (c, k) => c - quadAt(quads, dim, i, s, k)));
        };
        let worst = 0;
        for (let i = 0; i < count; i++) {
          let best = 0;
          for (let j = 0; j <= 2000; j++) if (distance(i, j / 2000) > distance(i, best)) best = j / 2000;
          let [a, b] = [Math.max(0, best - 1 / 2000), Math.min(1, best + 1 / 2000)];
          for (let step = 0; step < 60; step++) {
            const m1 = b - 0.618 * (b - a);
            const m2 = a + 0.618 * (b - a);
            if (distance(i, m1) < distance(i, m2)) a = m1;
            else b = m2;
          }
          worst = Math.max(worst, distance(i, (a + b) / 2));
        }
        assertClose(worst, bound, { rel: 1e-9 }, `max |C − Q| over ${count} pieces`);
      }),
      fcParams(60),
    );
  });

  it('count is kurbo’s ⌈(|d3|²/(432·tol²))^(1/6)⌉ and minimal: count − 1 pieces would exceed the tolerance', () => {
    fc.assert(
      fc.property(cases, ([{ dim, g }, ratio]) => {
        const d3 = bezierD3Norm(g, dim);
        const tolerance = ((Math.sqrt(3) / 36) * d3) / ratio;
        const { count } = segmentQuadraticCount(g, dim, tolerance);
        const x = (d3 ** 2 / (432 * tolerance ** 2)) ** (1 / 6);
        // At an exact tie (x within 1e-12 of an integer) rounding may pick either side; elsewhere they must agree.
        if (Math.abs(x - Math.round(x)) > 1e-12 * x) expect(count).toBe(Math.max(1, Math.ceil(x)));
        if (count > 1) expect(((Math.sqrt(3) / 36) * d3) / (count - 1) ** 3).toBeGreaterThan(tolerance * (1 - 1e-12));
      }),
      fcParams(),
    );
  });

  it('a cubic that is really a quadratic gives 1 piece, bound 0 and its exact quadratic control point', () => {
    const { count, quads, bound } = segmentToQuadratics(geometryOf(PARABOLA), 2, 1e-9); // (t, t²)
    expect({ count, bound, quads: Array.from(quads) }).toEqual({ count: 1, bound: 0, quads: [0, 0, 0.5, 0, 1, 1] });
  });

  it('pieces join exactly (Q2 of piece i is Q0 of piece i + 1) from P0 to P1; out is used as a view', () => {
    const g = Float64Array.of(0, 0, 4, 0, 10, 10, 10, -10);
    const { count } = segmentQuadraticCount(g, 2, 1e-3);
    const out = new Float64Array(3 * count * 2 + 5);
    const { quads } = segmentToQuadratics(g, 2, 1e-3, out);
    expect(quads.buffer).toBe(out.buffer);
    expect(quads.length).toBe(6 * count);
    expect([quads[0], quads[1], quads[6 * count - 2], quads[6 * count - 1]]).toEqual([0, 0, 4, 0]);
    for (let i = 0; i + 1 < count; i++)
      expect(quads.slice((3 * i + 2) * 2, (3 * i + 3) * 2)).toEqual(quads.slice((3 * i + 3) * 2, (3 * i + 4) * 2));
  });

  it('count is minimal at an exact tie: |d3| = 1 and tolerance = (√3/36)/8 give 2 pieces with bound = tolerance', () => {
    const g = Float64Array.of(0, 1, 0, 3); // t³: d3 = 2(P0 − P1) + R0 + R1 = 1
    const tie = Math.sqrt(3) / 36 / 8;
    expect(segmentQuadraticCount(g, 1, tie)).toEqual({ count: 2, bound: tie });
    expect(segmentQuadraticCount(g, 1, tie * (1 - 2 * EPS)).count).toBe(3);
    expect(() => segmentToQuadratics(Float64Array.of(0, 1, Number.NaN, 3), 1, 0.1)).toThrow(
      /g\[2\] must be a finite number/,
    );
  });

  it('tolerance must be a finite number > 0, and small enough tolerances stop at MAX_QUADRATICS', () => {
    const g = [0, 1, 0, 3];
    for (const bad of [0, -1])
      expect(() => segmentToQuadratics(g, 1, bad)).toThrow(/tolerance must be > 0, got -?[01]/);
    expect(() => segmentToQuadratics(g, 1, Number.NaN)).toThrow(RangeError);
    expect(() => segmentToQuadratics(g, 1, Number.NaN)).toThrow(/tolerance must be a finite number, got NaN/);
    expect(() => segmentToQuadratics(g, 1, 1e-30)).toThrow(new RegExp(`MAX_QUADRATICS = ${MAX_QUADRATICS}`));
    expect(() => segmentToQuadratics(g, 1, 1e-3, new Float64Array(2))).toThrow(
      /out must be a Float64Array of length ≥ 3·count·dim = \d+/,
    );
  });
});

describe('bad input names the argument and value', () => {
  const g = [0, 1, 0, 3];
  it('wrong geometry length and dimension', () => {
    expect(() => segmentPoint([0, 1, 0], 1, 0.5)).toThrow(RangeError);
    expect(() => segmentPoint([0, 1, 0, 3, 4, 5, 6], 2, 0.5)).toThrow(
      /g must hold 4·dim = 8 numbers \[P0, P1, R0, R1\], got 7/,
    );
    expect(() => splitSegment(g, 0, 0.5)).toThrow(/dim must be an integer ≥ 1, got 0/);
    expect(() => hermiteToBezier(g, 1.5)).toThrow(/dim must be an integer ≥ 1, got 1\.5/);
  });

  it('NaN t, non-finite weight and a t outside [0, 1] for splitSegment', () => {
    for (const f of [segmentPoint, segmentPointBlend, segmentPointMatrix]) {
      expect(() => f(g, 1, Number.NaN)).toThrow(/^t must be a finite number, got NaN$/);
      expect(() => f(g, 1, 0.5, undefined, Number.NEGATIVE_INFINITY)).toThrow(
        /weight must be a finite number, got -Infinity/,
      );
    }
    expect(() => subsegment(g, 1, 0, Number.NaN)).toThrow(/t1 must be a finite number, got NaN/);
    expect(() => splitSegment(g, 1, 1.5)).toThrow(/t must be in \[0, 1\], got 1\.5/);
  });

  it('order outside 0..3 is a RangeError, a non-number order a TypeError', () => {
    for (const order of [4, -1, 1.5])
      expect(() => segmentDerivative(g, 1, 0.5, order)).toThrow(
        new RegExp(`order must be an integer in 0\\.\\.3, got ${order}`),
      );
    expect(() => segmentDerivative(g, 1, 0.5, '1' as unknown as number)).toThrow(TypeError);
  });

  it('a NaN coordinate is reported by index instead of returning NaN (plain and typed arrays); overflow too', () => {
    const nan = Number.NaN;
    for (const f of [segmentPoint, segmentPointBlend, segmentPointMatrix]) {
      expect(() => f([0, nan, 0, 3], 1, 0.5)).toThrow(/g\[1\] must be a finite number, got NaN/);
      expect(() => f(Float64Array.of(0, 1, nan, 3), 1, 0.5)).toThrow(/g\[2\] must be a finite number, got NaN/);
    }
    expect(() => segmentDerivative(Float64Array.of(0, 1, 0, nan), 1, 0.5, 3)).toThrow(/g\[3\] must be a finite number/);
    expect(() => segmentPointBlend([0, 1, 0, undefined as unknown as number], 1, 0.5)).toThrow(
      /g\[3\] must be a finite number, got undefined/,
    );
    expect(() => segmentPoint([1e308, -1e308, 1e308, 1e308], 1, 0.5)).toThrow(/overflow/);
    expect(() => reverseSegment([0, 1, Number.NaN, 3], 1)).toThrow(/g\[2\] must be a finite number, got NaN/);
    expect(() => bezierToHermite(Float64Array.of(0, 1, Number.NaN, 3), 1)).toThrow(/b\[2\] must be a finite number/);
    expect(() => segmentPoint(g, 1, 0.5, new Float64Array(2))).toThrow(/out must be a Float64Array of length 1/);
  });

  it('a string or null coordinate is a TypeError, not silently coerced', () => {
    const bad = ['0', 1, 0, 3] as unknown as number[];
    for (const f of [segmentPoint, segmentPointBlend, segmentPointMatrix]) {
      expect(() => f(bad, 1, 0.5)).toThrow(TypeError);
      expect(() => f(bad, 1, 0.5)).toThrow(/g\[0\] must be a finite number, got "0"/);
    }
    expect(() => splitSegment([0, null, 0, 3] as unknown as number[], 1, 0.5)).toThrow(
      /g\[1\] must be a finite number, got null/,
    );
  });
});
