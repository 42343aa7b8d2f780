import { describe, expect, test } from 'vitest';
import { arcCubicError, arcPieceCount, endpointToCenter } from '../../src/io/svg-arc.ts';
import { MAX_SVG_COORDINATE, MAX_SVG_PATH_LENGTH, MAX_SVG_SEGMENTS } from '../../src/io/svg-parse.ts';
import { toSVGPath } from '../../src/io/svg-write.ts';
import { dataOf, fromSVGPath, type HermiteSpline } from '../../src/spline.ts';
import { thrown } from '../support/assert.ts';
import { QUARTER_ARC_HANDLE } from '../support/oracles.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

const K = QUARTER_ARC_HANDLE; // 4/3·tan(π/8) = 0.5522847…
const H = Math.SQRT1_2;

/** Every segment's Bézier controls [x0, y0, x1, y1, x2, y2, x3, y3]. */
function beziers(s: HermiteSpline): number[][] {
  const n = s.closed ? s.knots.length - 1 : s.knots.length - 1;
  return Array.from({ length: n }, (_, i) => Array.from(s.segmentBezier(i)));
}

/** Parses `d` and checks one open spline with these segment controls (to 1e-12, relative to 1). */
function expectSegments(d: string, expected: number[][], closed = false): HermiteSpline {
  const result = fromSVGPath(d);
  expect(result, d).toHaveLength(1);
  const s = result[0]!;
  expect(s.closed, `${d}: closed`).toBe(closed);
  const got = beziers(s);
  expect(got.length, `${d}: segments`).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    for (let k = 0; k < 8; k++) {
      expect(Math.abs(got[i]![k]! - expected[i]![k]!), `${d}: segment ${i} value ${k} = ${got[i]![k]}`).toBeLessThan(
        1e-12,
      );
    }
  }
  expect(Array.from(s.knots)).toEqual(Array.from({ length: expected.length + 1 }, (_, i) => i));
  return s;
}

/** The straight segment (x0, y0) → (x1, y1) as Bézier controls at thirds. */
function line(x0: number, y0: number, x1: number, y1: number): number[] {
  const dx = (x1 - x0) / 3;
  const dy = (y1 - y0) / 3;
  return [x0, y0, x0 + dx, y0 + dy, x1 - dx, y1 - dy, x1, y1];
}

function expectThrow(d: string, type: typeof SyntaxError | typeof RangeError | typeof TypeError, message: RegExp) {
  const error = thrown(() => fromSVGPath(d));
  expect(error, `${JSON.stringify(d)} should throw`).toBeInstanceOf(type);
  expect((error as Error).message).toMatch(message);
}

describe('every command, absolute and relative, against hand-computed controls', () => {
  test('M/m with implicit L/l repeats: straight segments with tangents = chord at both ends', () => {
    const segs = [line(10, 20, 30, 40), line(30, 40, 50, 20)];
    expectSegments('M 10 20 L 30 40 L 50 20', segs);
    expectSegments('M 10 20 30 40 50 20', segs);
    expectSegments('m 10 20 20 20 20 -20', segs);
    const s = expectSegments('M 10 20 l 20 20 20 -20', segs);
    expect(Array.from(s.outTangent(0))).toEqual([20, 20]);
    expect(Array.from(s.inTangent(1))).toEqual([20, 20]);
    expect(Array.from(s.outTangent(1))).toEqual([20, -20]);
  });

  test('corners stay corners: in and out tangents differ at a G0 join', () => {
    const s = expectSegments('M0 0 L1 0 L1 1', [line(0, 0, 1, 0), line(1, 0, 1, 1)]);
    expect(s.continuityAt(1)).toBe('G0');
  });

  test('H/h and V/v', () => {
    expectSegments('M1 2 H5', [line(1, 2, 5, 2)]);
    expectSegments('M1 2 h4', [line(1, 2, 5, 2)]);
    expectSegments('M1 2 H5 7', [line(1, 2, 5, 2), line(5, 2, 7, 2)]);
    expectSegments('M1 2 V6', [line(1, 2, 1, 6)]);
    expectSegments('M1 2 v4 -1', [line(1, 2, 1, 6), line(1, 6, 1, 5)]);
    expectSegments('M1 2 h3 v3 h-3 v-3', [line(1, 2, 4, 2), line(4, 2, 4, 5), line(4, 5, 1, 5), line(1, 5, 1, 2)]);
  });

  test('C/c are exact: R0 = 3(B1 − B0), R1 = 3(B3 − B2)', () => {
    const s = expectSegments('M0 0 C 1 2 3 4 5 6', [[0, 0, 1, 2, 3, 4, 5, 6]]);
    expect(Array.from(s.outTangent(0))).toEqual([3, 6]);
    expect(Array.from(s.inTangent(1))).toEqual([6, 6]);
    expectSegments('M1 1 c 1 2 3 4 5 6', [[1, 1, 2, 3, 4, 5, 6, 7]]);
    expectSegments('M0 0 C1 2 3 4 5 6 7 8 9 10 11 12', [
      [0, 0, 1, 2, 3, 4, 5, 6],
      [5, 6, 7, 8, 9, 10, 11, 12],
    ]);
    expectSegments('M0 0 c1 2 3 4 5 6 2 2 4 4 6 6', [
      [0, 0, 1, 2, 3, 4, 5, 6],
      [5, 6, 7, 8, 9, 10, 11, 12],
    ]);
  });

  test('S/s reflect the previous C/S control, else start at the current point', () => {
    const expected = [
      [0, 0, 1, 2, 3, 4, 5, 6],
      [5, 6, 7, 8, 9, 10, 11, 12],
    ];
    expectSegments('M0 0 C 1 2 3 4 5 6 S 9 10 11 12', expected);
    expectSegments('M0 0 C1 2 3 4 5 6 s 4 4 6 6', expected);
    expectSegments('M0 0 C1 2 3 4 5 6 S 9 10 11 12 13 14 15 16', [...expected, [11, 12, 13, 14, 13, 14, 15, 16]]);
    expectSegments('M0 0 S 3 4 5 6', [[0, 0, 0, 0, 3, 4, 5, 6]]);
    expectSegments('M0 0 Q 1 1 2 0 S 3 4 5 6', [
      [0, 0, 2 / 3, 2 / 3, 4 / 3, 2 / 3, 2, 0],
      [2, 0, 2, 0, 3, 4, 5, 6],
    ]);
  });

  test('Q/q are degree-elevated exactly: B1 = Q0 + ⅔(Q1 − Q0), B2 = Q2 + ⅔(Q1 − Q2)', () => {
    const s = expectSegments('M0 0 Q 3 3 6 0', [[0, 0, 2, 2, 4, 2, 6, 0]]);
    expect(Array.from(s.outTangent(0))).toEqual([6, 6]);
    expect(Array.from(s.inTangent(1))).toEqual([6, -6]);
    expectSegments('m1 1 q3 3 6 0', [[1, 1, 3, 3, 5, 3, 7, 1]]);
  });

  test('T/t reflect the previous Q/T control, else use the current point', () => {
    const qt = [
      [0, 0, 2, 2, 4, 2, 6, 0],
      [6, 0, 8, -2, 10, -2, 12, 0],
    ];
    expectSegments('M0 0 Q 3 3 6 0 T 12 0', qt);
    expectSegments('M0 0 q3 3 6 0 t 6 0', qt);
    expectSegments('M0 0 Q 3 3 6 0 T 12 0 18 0', [...qt, [12, 0, 14, 2, 16, 2, 18, 0]]);
    expectSegments('M0 0 T 6 0', [[0, 0, 0, 0, 2, 0, 6, 0]]);
    expectSegments('M0 0 C 1 1 2 2 3 3 T 6 3', [
      [0, 0, 1, 1, 2, 2, 3, 3],
      [3, 3, 3, 3, 4, 3, 6, 3],
    ]);
  });

  test('A/a: a semicircle is two quarter arcs with handles 4/3·tan(π/8)', () => {
    // Center (1, 0), radius 1, from θ = π to 2π (sweep = 1: increasing angle), through (1, −1).
    const expected = [
      [0, 0, 0, -K, 1 - K, -1, 1, -1],
      [1, -1, 1 + K, -1, 2, -K, 2, 0],
    ];
    expectSegments('M0 0 A 1 1 0 0 1 2 0', expected);
    expectSegments('m0 0 a1 1 0 0 1 2 0', expected);
    expectSegments('M0 0 A -1 -1 0 0 1 2 0', expected); // negative radii count by absolute value (§F.6.6)
    expectSegments('M0 0 A 1 1 0 0 0 2 0', [
      [0, 0, 0, K, 1 - K, 1, 1, 1],
      [1, 1, 1 + K, 1, 2, K, 2, 0],
    ]);
  });

  test('A: the four flag combinations pick the four arcs through (0, 0) and (1, 1)', () => {
    const cases = [
      ['0 0', [1 - H, H], 1],
      ['0 1', [H, 1 - H], 1],
      ['1 0', [-H, 1 + H], 3],
      ['1 1', [1 + H, -H], 3],
    ] as const;
    for (const [flags, mid, pieces] of cases) {
      const [s] = fromSVGPath(`M0 0 A 1 1 0 ${flags} 1 1`);
      expect(s!.knots.length - 1, flags).toBe(pieces);
      const p = s!.point(pieces / 2); // the middle of the arc (a piece end or a piece's symmetric midpoint)
      expect(Math.abs(p[0]! - mid[0]) + Math.abs(p[1]! - mid[1]), flags).toBeLessThan(1e-12);
      expect(Array.from(s!.knotPoint(pieces))).toEqual([1, 1]);
    }
  });

  test('A: too-small radii are scaled up (§F.6.6), a zero radius is a line, equal end points omit the arc', () => {
    const [big] = fromSVGPath('M0 0 A 0.5 0.5 0 0 1 4 0');
    expect(big!.knots.length - 1).toBe(2);
    expect(Math.hypot(big!.point(1)[0]! - 2, big!.point(1)[1]! + 2)).toBeLessThan(1e-12);
    expectSegments('M0 0 A 0 1 0 0 1 2 0', [line(0, 0, 2, 0)]);
    expectSegments('M0 0 a 1 0 30 1 1 2 0', [line(0, 0, 2, 0)]);
    expect(fromSVGPath('M0 0 A 1 1 0 0 1 0 0')).toEqual([]);
    expectSegments('M0 0 A 1 1 0 0 1 0 0 L 1 1', [line(0, 0, 1, 1)]);
  });

  test('Z/z: a closing line of nonzero length is a segment and the spline is closed', () => {
    const s = expectSegments('M0 0 L 1 0 L 1 1 Z', [line(0, 0, 1, 0), line(1, 0, 1, 1), line(1, 1, 0, 0)], true);
    expect(s.knotPoint(0)).toEqual(new Float64Array([0, 0]));
    expect(Array.from(s.inTangent(0))).toEqual([-1, -1]); // the closing line arrives at p0
    expectSegments('M0 0 L1 0 L1 1 L0 0 z', [line(0, 0, 1, 0), line(1, 0, 1, 1), line(1, 1, 0, 0)], true);
    expectSegments('M0 0 L1 0 z', [line(0, 0, 1, 0), line(1, 0, 0, 0)], true);
  });

  test('Z after a single segment back to the start: the segment is split at t = ½, no zero-length segment', () => {
    // De Casteljau at ½ of B = (0,0) (1,1) (2,-1) (0,0): B(½) = (9/8, 0); halves (0,0)(½,½)(1,¼)(9/8,0) and back.
    const s = expectSegments(
      'M0 0 C 1 1 2 -1 0 0 Z',
      [
        [0, 0, 0.5, 0.5, 1, 0.25, 1.125, 0],
        [1.125, 0, 1.25, -0.25, 1, -0.5, 0, 0],
      ],
      true,
    );
    expect(s.closed).toBe(true);
  });

  test('Z after an arc that ends at the start up to rounding adds no segment (SVG: a zero-length close draws nothing)', () => {
    // 0.1 + 0.3 − 0.3 = 0.10000000000000003 ≠ 0.1: the relative arcs return to the start only up to rounding.
    const [s] = fromSVGPath('m0.1 0.2 a 0.15 0.15 0 0 1 0.3 0 a 0.15 0.15 0 0 1 -0.3 0 z');
    expect(s!.closed).toBe(true);
    expect(s!.segmentCount).toBe(4); // two quarter pieces per half circle, no closing segment
    expect(s!.pointCount).toBe(4); // no duplicate knot
    expect(Array.from(s!.point(s!.domain[1]))).toEqual([0.1, 0.2]);
    for (let i = 0; i < s!.segmentCount; i++) {
      const b = s!.segmentBezier(i);
      expect(Math.hypot(b[6]! - b[0]!, b[7]! - b[1]!), `segment ${i}`).toBeGreaterThan(0.1);
    }
    // A real short closing line (1e-7 at scale 10, far above rounding) stays a segment.
    const [t] = fromSVGPath('M10 10 A 5 5 0 1 1 10 10.0000001 z');
    expect(t!.segmentCount).toBe(5);
  });

  test('after Z the next subpath starts at the closed one’s start; m is relative to it', () => {
    const result = fromSVGPath('M1 1 L2 1 L2 2 Z L 5 5 z m 1 1 h 1');
    expect(result).toHaveLength(3);
    expect(result.map((s) => s.closed)).toEqual([true, true, false]);
    expect(beziers(result[1]!)).toEqual([line(1, 1, 5, 5), line(5, 5, 1, 1)]);
    expect(beziers(result[2]!)).toEqual([line(2, 2, 3, 2)]);
  });

  test('one spline per subpath; subpaths that draw nothing give none', () => {
    expect(fromSVGPath('')).toEqual([]);
    expect(fromSVGPath(' \t\n ')).toEqual([]);
    expect(fromSVGPath('M1 1')).toEqual([]);
    expect(fromSVGPath('M1 1 Z')).toEqual([]);
    expect(fromSVGPath('M1 1 M2 2 Z z')).toEqual([]);
    const result = fromSVGPath('M0 0 L1 1 M5 5 M6 6 L7 7 Z M 9 9');
    expect(result).toHaveLength(2);
    expect(beziers(result[0]!)).toEqual([line(0, 0, 1, 1)]);
    expect(result[1]!.closed).toBe(true);
  });

  test('a zero-length drawn command stays, as a zero-length segment', () => {
    expectSegments('M1 1 L1 1', [[1, 1, 1, 1, 1, 1, 1, 1]]);
  });
});

describe('compact numbers and separators', () => {
  test.each([
    ['M1.5.5-1-2', 'M 1.5 0.5 L -1 -2'],
    ['M0,0L10-5', 'M 0 0 L 10 -5'],
    ['M1e1-1E-1L2e+0.5e1', 'M 10 -0.1 L 2 5'],
    ['M-.5+.5l.5.5', 'M -0.5 0.5 L 0 1'],
    ['M1.2.3.4.5', 'M 1.2 0.3 L 0.4 0.5'],
    ['M 1. 2.L3.,4.', 'M 1 2 L 3 4'],
    ['  M 1 , 2 L 3 ,4  ', 'M 1 2 L 3 4'],
    ['M\t1\n2\r\fL3\r\n4', 'M 1 2 L 3 4'],
    ['M0 0a1 1 0 00 1 1', 'M 0 0 a 1 1 0 0 0 1 1'],
    ['M0 0a1 1 0 1110 10', 'M 0 0 a 1 1 0 1 1 10 10'],
    ['M0 0A1,1,0,0,1,2,0', 'M 0 0 A 1 1 0 0 1 2 0'],
    ['M0,0C1,2,3,4,5,6,7,8,9,10,11,12', 'M 0 0 C 1 2 3 4 5 6 C 7 8 9 10 11 12'],
    ['M0 0 0 0e0 00.5 1', 'M 0 0 L 0 0 L 0.5 1'],
  ])('%j parses as %j', (compact, spaced) => {
    const a = fromSVGPath(compact);
    const b = fromSVGPath(spaced);
    expect(a.length).toBe(b.length);
    expect(a.map((s) => toSVGPath(dataOf(s)))).toEqual(b.map((s) => toSVGPath(dataOf(s))));
    expect(a.length).toBe(1);
  });
});

describe('elliptical arcs: the cubic approximation stays within tolerance of the true ellipse', () => {
  test('arcCubicError is the max radial error of the 4/3·tan(θ/4) cubic (dense sampling)', () => {
    for (const theta of [0.1, 0.5, 1, Math.PI / 2]) {
      const k = (4 / 3) * Math.tan(theta / 4);
      const b = [1, 0, 1, k, Math.cos(theta) + k * Math.sin(theta), Math.sin(theta) - k * Math.cos(theta)];
      b.push(Math.cos(theta), Math.sin(theta));
      let max = 0;
      let min = 0;
      for (let j = 0; j <= 20000; j++) {
        const t = j / 20000;
        const s = 1 - t;
        const w = [s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t];
        const x = w[0]! * b[0]! + w[1]! * b[2]! + w[2]! * b[4]! + w[3]! * b[6]!;
        const y = w[0]! * b[1]! + w[1]! * b[3]! + w[2]! * b[5]! + w[3]! * b[7]!;
        const e = Math.hypot(x, y) - 1;
        max = Math.max(max, e);
        min = Math.min(min, e);
      }
      const e = arcCubicError(theta);
      expect(max, `θ = ${theta}`).toBeLessThanOrEqual(e * (1 + 1e-9) + 1e-15);
      expect(max).toBeGreaterThan(0.999 * e);
      expect(min).toBeGreaterThan(-1e-15); // the cubic bulges outward only
    }
    expect(arcCubicError(Math.PI / 2)).toBeCloseTo(2.7253e-4, 7); // the well-known quarter-circle figure
  });

  test('arcPieceCount is the fewest pieces of ≤ 90° that meet the tolerance', () => {
    expect(arcPieceCount(2 * Math.PI, 1, 0.25)).toBe(4);
    expect(arcPieceCount(Math.PI / 2, 1, 2.7e-4)).toBe(2);
    expect(arcPieceCount(Math.PI / 2, 1, 2.73e-4)).toBe(1);
    const r = rng(SEED + 5);
    for (let i = 0; i < 200; i++) {
      const sweep = r.uniform(0.01, 2 * Math.PI);
      const radius = 10 ** r.uniform(-3, 6);
      const tol = 10 ** r.uniform(-9, 0);
      const n = arcPieceCount(sweep, radius, tol);
      expect(sweep / n).toBeLessThanOrEqual(Math.PI / 2 + 1e-15);
      expect(radius * arcCubicError(sweep / n)).toBeLessThanOrEqual(tol);
      if (n > Math.ceil(sweep / (Math.PI / 2))) expect(radius * arcCubicError(sweep / (n - 1))).toBeGreaterThan(tol);
    }
  });

  // Ellipse E(θ) = c + R(φ)·(rx cos θ, ry sin θ); the path is written from its endpoints with the matching flags.
  const ellipses = [
    { cx: 0, cy: 0, rx: 1, ry: 1, phi: 0, theta1: 0.3, dtheta: 2.5 },
    { cx: 5, cy: -2, rx: 3, ry: 1, phi: 30, theta1: -1, dtheta: 4.5 }, // large arc, sweep 1
    { cx: 5, cy: -2, rx: 3, ry: 1, phi: 30, theta1: 2, dtheta: -5.9 }, // large arc, sweep 0
    { cx: -1, cy: 4, rx: 0.5, ry: 7, phi: -110, theta1: 4, dtheta: -1.2 }, // small arc, sweep 0
    { cx: 100, cy: 50, rx: 80, ry: 20, phi: 45, theta1: 0, dtheta: Math.PI - 1e-6 },
    { cx: 0, cy: 0, rx: 1e4, ry: 2e3, phi: 12.5, theta1: 1, dtheta: 6.2 },
  ];
  test.each([0.25, 1e-2, 1e-4, 1e-7])('rotated ellipses, all flag combinations, at tolerance %s', (tolerance) => {
    for (const e of ellipses) {
      const cos = Math.cos((e.phi * Math.PI) / 180);
      const sin = Math.sin((e.phi * Math.PI) / 180);
      const at = (theta: number) => [
        e.cx + e.rx * Math.cos(theta) * cos - e.ry * Math.sin(theta) * sin,
        e.cy + e.rx * Math.cos(theta) * sin + e.ry * Math.sin(theta) * cos,
      ];
      const [x0, y0] = at(e.theta1);
      const [x1, y1] = at(e.theta1 + e.dtheta);
      const large = Math.abs(e.dtheta) > Math.PI ? 1 : 0;
      const sweep = e.dtheta > 0 ? 1 : 0;
      const d = `M ${x0} ${y0} A ${e.rx} ${e.ry} ${e.phi} ${large} ${sweep} ${x1} ${y1}`;
      const [s, ...rest] = fromSVGPath(d, { tolerance });
      expect(rest).toHaveLength(0);
      const pieces = s!.knots.length - 1;
      expect(pieces).toBe(arcPieceCount(e.dtheta, Math.max(e.rx, e.ry), tolerance));
      expect(Array.from(s!.knotPoint(0))).toEqual([x0, y0]);
      expect(Array.from(s!.knotPoint(pieces))).toEqual([x1, y1]);
      const scale = Math.max(Math.abs(e.cx), Math.abs(e.cy)) + Math.max(e.rx, e.ry);
      const slack = 64 * Number.EPSILON * scale; // rounding of the center form and the samples
      const samples = s!.sample(200 * pieces + 1);
      let worst = 0;
      for (let j = 0; j < samples.length; j += 2) {
        // Back to the unit circle: q = diag(1/rx, 1/ry)·R(−φ)·(X − c).
        const dx = samples[j]! - e.cx;
        const dy = samples[j + 1]! - e.cy;
        const qx = (cos * dx + sin * dy) / e.rx;
        const qy = (-sin * dx + cos * dy) / e.ry;
        const rho = Math.hypot(qx, qy);
        // The ellipse point at the same angle is an upper bound on the distance to the ellipse.
        const [ex, ey] = at(Math.atan2(qy, qx));
        const dist = Math.hypot(samples[j]! - ex!, samples[j + 1]! - ey!);
        expect(dist, `${d}: sample ${j / 2}, ρ = ${rho}`).toBeLessThanOrEqual(tolerance + slack);
        worst = Math.max(worst, dist);
        // And the sample is on the right arc: its angle lies within [θ1, θ1 + Δθ] in the sweep direction.
        const along =
          (((Math.sign(e.dtheta) * (Math.atan2(qy, qx) - e.theta1)) % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
        expect(Math.min(along, 2 * Math.PI - along) < 1e-9 || along <= Math.abs(e.dtheta) + 1e-9, `${d}: angle`).toBe(
          true,
        );
      }
      if (tolerance <= 1e-4) expect(worst).toBeGreaterThan(1e-3 * tolerance); // the test sees real error
    }
  });

  test('endpointToCenter recovers the center form of §F.6.5', () => {
    const a = endpointToCenter(0, 0, 1, 1, 0, false, true, 2, 0);
    expect([a.cx, a.cy, a.rx, a.ry, a.theta1, a.dtheta]).toEqual([1, 0, 1, 1, Math.PI, Math.PI]);
    const b = endpointToCenter(0, 0, 1, 1, 90, true, false, 1, 1);
    expect(b.cx).toBeCloseTo(0, 14);
    expect(b.cy).toBeCloseTo(1, 14);
    expect(b.dtheta).toBeCloseTo((-3 * Math.PI) / 2, 14);
  });
});

describe('malformed input: SyntaxError with the offset and what was expected', () => {
  test.each([
    ['L 0 0', 'a moveto command \\(M or m\\) at offset 0, found "L"'],
    ['<path d="M0 0"/>', 'a moveto command \\(M or m\\) at offset 0, found "<"'],
    ['M', 'a number at offset 1, found end of input'],
    ['M 0', 'a number at offset 3, found end of input'],
    ['M 0 0 L 1 x', 'a number at offset 10, found "x"'],
    ['M 0 0 X', 'a command letter \\(one of MmLlHhVvCcSsQqTtAaZz\\) at offset 6, found "X"'],
    ['M 0 0 1e', 'a digit of the exponent at offset 8, found end of input'],
    ['M 0 0 1e+x', 'a digit of the exponent at offset 9, found "x"'],
    ['M 0 0 A 1 1 0 2 0 1 1', 'an arc flag \\(0 or 1\\) at offset 14, found "2"'],
    ['M 0,,0', 'a number at offset 4, found ","'],
    ['M 0 0 L 1 1, L 2 2', 'a number at offset 13, found "L"'],
    ['M 0 0 , L 1 1', 'a number at offset 8, found "L"'],
    ['M 0 0 L,1 1', 'a number at offset 7, found ","'],
    ['M0 0 Z 1', 'a command letter after Z at offset 7, found "1"'],
    ['M0 0 L1 1 Z,', 'a command letter after Z at offset 11, found ","'],
    ['M 0 0 L .', 'a number at offset 8, found "."'],
    ['M 0 0 L - 1', 'a number at offset 8, found "-"'],
    ['M 0 0 L １ 2', 'a number at offset 8, found "１"'],
    ['M 0 0 C 1 2 3 4 5', 'a number at offset 17, found end of input'],
  ])('%j', (d, message) => {
    expectThrow(d, SyntaxError, new RegExp(`^fromSVGPath: expected ${message}$`));
  });

  test('numbers and coordinates beyond ±MAX_SVG_COORDINATE are a RangeError with the offset', () => {
    expect(MAX_SVG_COORDINATE).toBe(1e300);
    expectThrow('M 1e999 0', RangeError, /the number 1e999 at offset 2 is beyond/);
    expectThrow('M 0 -2e300', RangeError, /offset 4/);
    expectThrow('M0 0 L 1e300 0 l 1e300 0', RangeError, /command at offset 17 reaches the coordinate 2e\+300/);
  });

  test('bad arguments and options', () => {
    expect(() => fromSVGPath(42 as unknown as string)).toThrow(TypeError);
    expect(() => fromSVGPath('M0 0', { tolerance: 0 })).toThrow(/options.tolerance must be > 0/);
    expect(() => fromSVGPath('M0 0', { tolerance: Number.NaN })).toThrow(RangeError);
    expect(() => fromSVGPath('M0 0', { tolerance: '1' as unknown as number })).toThrow(TypeError);
    expect(() => fromSVGPath('M0 0', { tol: 1 } as never)).toThrow(/options.tol is not a known option/);
  });
});

describe('limits and linear time', () => {
  test('d longer than MAX_SVG_PATH_LENGTH is a RangeError naming the length', () => {
    expectThrow(`M0 0${' '.repeat(MAX_SVG_PATH_LENGTH)}`, RangeError, /d has 1000004 characters, more than/);
  });

  test('more than MAX_SVG_SEGMENTS segments is a RangeError (an arc at an absurd tolerance)', () => {
    expect(() => fromSVGPath('M0 0 A 1e6 1e6 0 1 1 1 0', { tolerance: 1e-300 })).toThrow(
      new RegExp(`command at offset 7 makes more than MAX_SVG_SEGMENTS = ${MAX_SVG_SEGMENTS}`),
    );
  });

  test('a path of MAX_SVG_PATH_LENGTH characters parses (linear time: it finishes within the test timeout; bench/ measures speed)', () => {
    const body = ' 1 1'.repeat((MAX_SVG_PATH_LENGTH - 4) / 4);
    const d = `m0 0${body}`;
    expect(d.length).toBe(MAX_SVG_PATH_LENGTH);
    const [s] = fromSVGPath(d);
    expect(s!.knots.length).toBe(249_999 + 1);
    expect(Array.from(s!.knotPoint(249_999))).toEqual([249_999, 249_999]);
    // A huge number and a long run of separators fail or pass in one pass too.
    expect(() => fromSVGPath(`M${'9'.repeat(MAX_SVG_PATH_LENGTH - 3)} 0`)).toThrow(RangeError);
    expect(() => fromSVGPath(`M0${' '.repeat(MAX_SVG_PATH_LENGTH - 3)}x`)).toThrow(/offset 999999/);
  });
});

describe('round trip with toSVGPath', () => {
  test('absolute cubic output of a relative path', () => {
    const [s] = fromSVGPath('m1 1 c1 1 2 2 3 3 s 1 1 2 2 z');
    expect(toSVGPath(dataOf(s!), { digits: 6 })).toBe(
      'M 1 1 C 2 2 3 3 4 4 C 5 5 5 5 6 6 C 4.333333 4.333333 2.666667 2.666667 1 1 Z',
    );
  });

  test('parse(write(parse(d))) reproduces the splines exactly, for arcs too', () => {
    withSeed(SEED, () => {
      const d = 'M0 0 Q 1 2 3 0 T 6 0 A 2 1 20 1 0 9 3 L 9 9 H 0 Z M 20 20 c 1 2 3 4 5 6 s 1 1 3 -3';
      const first = fromSVGPath(d, { tolerance: 1e-3 });
      const again = fromSVGPath(first.map((s) => toSVGPath(dataOf(s))).join(' '));
      expect(again.length).toBe(first.length);
      for (let i = 0; i < first.length; i++) {
        expect(again[i]!.closed).toBe(first[i]!.closed);
        const a = beziers(first[i]!).flat();
        const b = beziers(again[i]!).flat();
        expect(b.length).toBe(a.length);
        for (let k = 0; k < a.length; k++) expect(Math.abs(a[k]! - b[k]!)).toBeLessThan(1e-13);
      }
    });
  });
});
