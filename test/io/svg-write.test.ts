import { describe, expect, test } from 'vitest';
import { drawTo, type PathSink } from '../../src/core/path-sink.ts';
import { formatSVGNumber, MAX_SVG_DIGITS, SVGPathBuilder, toSVGPath } from '../../src/io/svg-write.ts';
import { dataOf, fromSVGPath, HermiteSpline } from '../../src/spline.ts';
import { STRAIGHT_3D, splineOf } from '../support/oracles.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

// Compile-time checks: a canvas context and a Path2D are PathSinks (tsc fails here if the protocol drifts).
const canvasIsASink = (ctx: CanvasRenderingContext2D): PathSink => ctx;
const path2dIsASink = (path: Path2D): PathSink => path;
void canvasIsASink;
void path2dIsASink;

/** A sink that records every call with its arguments. */
function recorder(): { calls: (string | number)[][]; sink: PathSink } {
  const calls: (string | number)[][] = [];
  return {
    calls,
    sink: {
      moveTo: (...a) => calls.push(['moveTo', ...a]),
      lineTo: (...a) => calls.push(['lineTo', ...a]),
      bezierCurveTo: (...a) => calls.push(['bezierCurveTo', ...a]),
      quadraticCurveTo: (...a) => calls.push(['quadraticCurveTo', ...a]),
      closePath: () => calls.push(['closePath']),
    },
  };
}

// P0 = (0, 0), P1 = (3, 0), R0 = (3, 3), R1 = (3, −3): B1 = (1, 1), B2 = (2, 1).
const arch = new HermiteSpline({
  points: [
    [0, 0],
    [3, 0],
  ],
  tangents: [
    [3, 3],
    [3, -3],
  ],
});

describe('formatSVGNumber', () => {
  test.each([
    [0, undefined, '0'],
    [-0, undefined, '0'],
    [1.5, undefined, '1.5'],
    [-2.25, undefined, '-2.25'],
    [1 / 3, undefined, '0.3333333333333333'],
    [1e-7, undefined, '0.0000001'],
    [-1.5e-7, undefined, '-0.00000015'],
    [1e21, undefined, '1000000000000000000000'],
    [-1.2345e25, undefined, '-12345000000000000000000000'],
    [123.456, 2, '123.46'],
    [1 / 3, 3, '0.333'],
    [2, 3, '2'],
    [0.5, 0, '1'], // toFixed rounds the exact binary value half away from zero
    [-0.0001, 2, '0'], // never "-0"
    [-0.4, 0, '0'],
    [1.005, 2, '1'], // 1.005 is 1.00499999999999989… in binary
    [1e21, 3, '1000000000000000000000'],
    [1.5e-7, 10, '0.00000015'],
  ] as const)('formatSVGNumber(%s, %s) === %j', (x, digits, expected) => {
    expect(formatSVGNumber(x, digits)).toBe(expected);
  });

  test('default output reads back to the same double, without exponent or -0, over the whole range', () => {
    withSeed(SEED, () => {
      const r = rng(SEED);
      const specials = [
        Number.MIN_VALUE,
        -Number.MIN_VALUE,
        Number.MAX_VALUE,
        Number.EPSILON,
        2 ** 53 + 2,
        0.1,
        1e-300,
      ];
      const values = [...specials];
      for (let i = 0; i < 2000; i++) values.push((r.next() - 0.5) * 10 ** r.uniform(-320, 308));
      for (const x of values) {
        const s = formatSVGNumber(x);
        expect(s, `${x}`).toMatch(/^-?\d+(\.\d+)?$/);
        expect(s).not.toBe('-0');
        expect(Number(s), s).toBe(x);
      }
      expect(formatSVGNumber(Number.MIN_VALUE)).toHaveLength(326);
    });
  });

  test('with digits the error is at most ½·10^−digits', () => {
    const r = rng(SEED + 1);
    for (let i = 0; i < 2000; i++) {
      const x = (r.next() - 0.5) * 10 ** r.uniform(-8, 8);
      const digits = r.int(0, 10);
      const s = formatSVGNumber(x, digits);
      expect(s).toMatch(/^-?\d+(\.\d+)?$/);
      expect(s).not.toBe('-0');
      expect(s.split('.')[1]?.length ?? 0).toBeLessThanOrEqual(digits);
      expect(Math.abs(Number(s) - x)).toBeLessThanOrEqual(0.5 * 10 ** -digits * (1 + 1e-9) + Math.abs(x) * 1e-15);
    }
  });
});

describe('toSVGPath golden strings', () => {
  test('one segment: M 0 0 C 1 1 2 1 3 0', () => {
    expect(toSVGPath(dataOf(arch))).toBe('M 0 0 C 1 1 2 1 3 0');
  });

  test('knot spacing scales the handles: h = 2 doubles R', () => {
    const s = new HermiteSpline({
      points: [
        [0, 0],
        [6, 0],
      ],
      tangents: [
        [3, 3],
        [3, -3],
      ],
      knots: [0, 2],
    });
    expect(toSVGPath(dataOf(s))).toBe('M 0 0 C 2 2 4 2 6 0');
  });

  test('a closed spline ends with Z after the segment back to p0', () => {
    const s = new HermiteSpline({
      points: [
        [0, 0],
        [3, 0],
      ],
      tangents: [
        [0, 0],
        [0, 0],
      ],
      closed: true,
    });
    expect(toSVGPath(dataOf(s))).toBe('M 0 0 C 0 0 3 0 3 0 C 3 0 0 0 0 0 Z');
  });

  test('digits rounds, drops trailing zeros, and writes no -0', () => {
    const s = new HermiteSpline({
      points: [
        [-0.0001, 1 / 3],
        [2, -2 / 3],
      ],
      tangents: [
        [1, 0],
        [1, 1],
      ],
    });
    expect(toSVGPath(dataOf(s), { digits: 2 })).toBe('M 0 0.33 C 0.33 0.33 1.67 -1 2 -0.67');
    expect(toSVGPath(dataOf(s), { digits: 0 })).toBe('M 0 0 C 0 0 2 -1 2 -1');
  });

  test('huge and tiny coordinates are written in plain notation', () => {
    const s = new HermiteSpline({
      points: [
        [1e22, 1e-8],
        [0, 0],
      ],
      tangents: [
        [0, 0],
        [0, 0],
      ],
    });
    expect(toSVGPath(dataOf(s))).toBe(
      'M 10000000000000000000000 0.00000001 C 10000000000000000000000 0.00000001 0 0 0 0',
    );
  });

  test('SVGPathBuilder writes L, Q and Z too', () => {
    const b = new SVGPathBuilder({ digits: 2 });
    b.moveTo(0, 0);
    b.lineTo(1 / 3, 1);
    b.quadraticCurveTo(1, 2, 3, -0.001);
    b.closePath();
    expect(b.toString()).toBe('M 0 0 L 0.33 1 Q 1 2 3 0 Z');
    expect(new SVGPathBuilder().toString()).toBe('');
  });
});

describe('drawTo(data, sink)', () => {
  test('one moveTo, one bezierCurveTo per segment with the exact controls of segmentBezier, closePath when closed', () => {
    withSeed(SEED, () => {
      const r = rng(SEED + 2);
      for (const closed of [false, true]) {
        const points = r.points(5, 2, -10, 10);
        const knots = [0, 0.5, 2, 2.25, 4, 7].slice(0, closed ? 6 : 5);
        const s = new HermiteSpline({
          points,
          inTangents: r.points(5, 2, -5, 5),
          outTangents: r.points(5, 2, -5, 5),
          knots,
          closed,
        });
        const { calls, sink } = recorder();
        drawTo(dataOf(s), sink);
        const segments = closed ? 5 : 4;
        expect(calls).toHaveLength(1 + segments + (closed ? 1 : 0));
        expect(calls[0]).toEqual(['moveTo', ...points[0]!]);
        for (let i = 0; i < segments; i++) {
          const b = s.segmentBezier(i);
          expect(calls[1 + i]).toEqual(['bezierCurveTo', ...Array.from(b.subarray(2))]);
        }
        if (closed) expect(calls.at(-1)).toEqual(['closePath']);
      }
    });
  });

  test('a non-planar spline is a RangeError naming the dimension', () => {
    const s3 = splineOf(STRAIGHT_3D);
    expect(() => drawTo(dataOf(s3), recorder().sink)).toThrow(RangeError);
    expect(() => drawTo(dataOf(s3), recorder().sink)).toThrow(/dimension 3/);
    expect(() => toSVGPath(dataOf(s3))).toThrow(/dimension 3/);
  });

  test('a sink missing bezierCurveTo is a TypeError', () => {
    const bad = { moveTo() {}, closePath() {} } as unknown as PathSink;
    expect(() => drawTo(dataOf(arch), bad)).toThrow(/sink.bezierCurveTo/);
    expect(() => drawTo(dataOf(arch), null as unknown as PathSink)).toThrow(TypeError);
  });
});

describe('toSVGPath options', () => {
  test.each([-1, 1.5, MAX_SVG_DIGITS + 1, Number.NaN, '2'])('digits %s is rejected', (digits) => {
    expect(() => toSVGPath(dataOf(arch), { digits: digits as number })).toThrow(/options.digits/);
  });
  test('an unknown option is rejected', () => {
    expect(() => toSVGPath(dataOf(arch), { precision: 3 } as never)).toThrow(/options.precision is not a known option/);
  });
});

describe('round trip fromSVGPath(toSVGPath(s))', () => {
  test('reproduces points and Bézier controls within 10^−digits, and exactly (to the ulp) by default', () => {
    withSeed(SEED, () => {
      const r = rng(SEED + 3);
      for (let trial = 0; trial < 60; trial++) {
        const closed = trial % 3 === 0;
        const n = r.int(2, 7);
        const scale = 10 ** r.uniform(-3, 4);
        const knots = [0];
        for (let i = 0; i < (closed ? n : n - 1); i++) knots.push(knots[i]! + r.uniform(0.2, 3));
        const s = new HermiteSpline({
          points: r.points(n, 2, -scale, scale),
          inTangents: r.points(n, 2, -scale, scale),
          outTangents: r.points(n, 2, -scale, scale),
          knots,
          closed,
        });
        const digits = trial % 4 === 0 ? undefined : r.int(0, 8);
        const parsed = fromSVGPath(toSVGPath(dataOf(s), digits === undefined ? undefined : { digits }));
        expect(parsed).toHaveLength(1);
        const p = parsed[0]!;
        expect(p.closed).toBe(closed);
        const segments = closed ? n : n - 1;
        // Default output: the controls come back through R = 3(B1 − B0), B1 = B0 + R/3, a few ulps.
        const bound = digits === undefined ? 8 * Number.EPSILON * 4 * scale : 0.5 * 10 ** -digits + 1e-12 * scale;
        for (let i = 0; i < n; i++) {
          const a = s.knotPoint(i);
          const b = p.knotPoint(i);
          for (let k = 0; k < 2; k++) expect(Math.abs(a[k]! - b[k]!), `point ${i}`).toBeLessThanOrEqual(bound);
        }
        for (let i = 0; i < segments; i++) {
          const a = s.segmentBezier(i);
          const b = p.segmentBezier(i);
          for (let k = 0; k < 8; k++)
            expect(Math.abs(a[k]! - b[k]!), `segment ${i} control ${k}`).toBeLessThanOrEqual(bound);
        }
        expect(Array.from(p.knots)).toEqual(Array.from({ length: segments + 1 }, (_, i) => i));
      }
    });
  });
});

describe('SVGPathBuilder fast number path', () => {
  test('writes exactly what formatSVGNumber writes, at every magnitude and sign', () => {
    const r = rng(SEED + 77);
    withSeed(r.seed, () => {
      for (let i = 0; i < 5000; i++) {
        // Magnitudes 1e-12 … 1e24 straddle both fast-path edges (1e-6 and 1e21); also ±0 and exact edges.
        const x = i < 4 ? [0, -0, 1e-6, 1e21][i]! : (r.next() < 0.5 ? -1 : 1) * 10 ** r.uniform(-12, 24);
        const b = new SVGPathBuilder();
        b.moveTo(x, -x);
        expect(b.toString()).toBe(`M ${formatSVGNumber(x)} ${formatSVGNumber(-x)}`);
      }
    });
  });
});

describe('round trip bound (issue 15 item 11b)', () => {
  /** The proven bound of the default round trip per control coordinate (README, `fromSVGPath`): u(|B| + 3.000001·|B − P|). */
  const bound = (b: number, p: number) => 2 ** -53 * (Math.abs(b) + 3.000001 * Math.abs(b - p));

  test('points come back exactly and each control within 2⁻⁵³(|B| + 3.000001|B − P|), cancellation included', () => {
    withSeed(SEED, () => {
      const r = rng(SEED + 11);
      let inexact = 0;
      for (let trial = 0; trial < 400; trial++) {
        const n = r.int(2, 5);
        // Mixed scales: control points far from their end point (|B − P| ≫ |B|) stress the subtraction.
        const scale = 10 ** r.uniform(-6, 8);
        const spread = 10 ** r.uniform(0, 6);
        const knots = [0];
        for (let i = 0; i < n - 1; i++) knots.push(knots[i]! + r.uniform(0.1, 4));
        const s = new HermiteSpline({
          points: r.points(n, 2, -scale, scale),
          inTangents: r.points(n, 2, -scale * spread, scale * spread),
          outTangents: r.points(n, 2, -scale * spread, scale * spread),
          knots,
        });
        const p = fromSVGPath(toSVGPath(dataOf(s)))[0]!;
        for (let i = 0; i < n - 1; i++) {
          const a = s.segmentBezier(i);
          const b = p.segmentBezier(i);
          for (const k of [0, 1, 6, 7]) expect(b[k], `segment ${i} end ${k}`).toBe(a[k]); // B0, B3: read exactly
          for (const k of [2, 3, 4, 5]) {
            const end = k < 4 ? a[k - 2]! : a[k + 2]!; // B1 belongs to B0, B2 to B3
            const error = Math.abs(a[k]! - b[k]!);
            if (error > 0) inexact++;
            expect(error, `segment ${i} control ${k}: ${a[k]} → ${b[k]}`).toBeLessThanOrEqual(bound(a[k]!, end));
          }
        }
      }
      // The bound is not vacuous: without exactness some controls do move (if none did, "exact" would be true).
      expect(inexact).toBeGreaterThan(0);
    });
  });

  test('known cases: M0 0 C.1 … gives B1 = 0.10000000000000002 (1 ulp), M3 0 C.2 … moves B1 by 6.1e-16 (22 ulps of 0.2, 1.4 of 3)', () => {
    // 0.1 → 3·0.1 = 0.30000000000000004 → /3 = 0.10000000000000002: the product rounds up, the quotient keeps it.
    const one = fromSVGPath('M0 0C.1 0 1 0 1 0')[0]!.segmentBezier(0)[2]!;
    expect(one).toBe(0.10000000000000002);
    expect(Math.abs(one - 0.1)).toBeLessThanOrEqual(bound(0.1, 0));
    // |B1 − P0| = 2.8 ≫ |B1| = 0.2: the bound is ≈ 3·2⁻⁵³·2.8, many ulps of B1 itself (hence "of max(|P|, |B|)").
    const far = fromSVGPath('M3 0C.2 0 1 0 1 0')[0]!.segmentBezier(0)[2]!;
    expect(far).toBe(0.20000000000000062);
    expect(Math.abs(far - 0.2)).toBeLessThanOrEqual(bound(0.2, 3));
  });
});
