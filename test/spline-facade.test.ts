// The HermiteSpline methods delegate to the measurement and I/O modules; these tests check the wiring through the
// public API on analytic cases (the modules' own tests cover their accuracy in depth).
import { describe, expect, test } from 'vitest';
import { fromSVGPath, HermiteSpline, type PathSink } from '../src/index.ts';
import { assertClose, assertVectorClose } from './support/assert.ts';
import { PARABOLA, PARABOLA_LENGTH, PH_CUBIC, PH_CUBIC_LENGTH, splineOf } from './support/oracles.ts';

// P0=(0,0), R0=(1,0), P1=(1,1), R1=(1,2) on knots [0, 1] traces (u, u²) exactly.
const parabola = splineOf(PARABOLA);

describe('measurement methods', () => {
  test('nearest and distance: a point on the normal of (u, u²) at u = ½', () => {
    // The normal at (½, ¼) is (−1, 1)/√2; a point 0.1 along it has its foot at u = ½ exactly (the osculating radius
    // there is (1+1)^{3/2}/2 ≈ 1.41 > 0.1, so the foot is unique).
    const q = [0.5 - 0.1 / Math.SQRT2, 0.25 + 0.1 / Math.SQRT2];
    const r = parabola.nearest(q);
    assertClose(r.u, 0.5, { abs: 1e-14 }, 'u');
    assertClose(r.distance, 0.1, { abs: 1e-15 }, 'distance');
    assertVectorClose(r.point, [0.5, 0.25], { abs: 1e-15 }, 'point');
    expect(parabola.nearestSegment(q)).toBe(0);
    assertClose(parabola.distance(q), 0.1, { abs: 1e-15 }, 'distance()');
  });
  test('bounds are exact at the ends and at interior extrema; extrema lists the vertex', () => {
    const s = parabola.subspline(0, 1).reverse().reverse();
    const b = s.bounds();
    assertVectorClose(b.min, [0, 0], { abs: 1e-16 }, 'min');
    assertVectorClose(b.max, [1, 1], { abs: 1e-16 }, 'max');
    const wide = new HermiteSpline({
      points: [
        [-0.5, 0.25],
        [1, 1],
      ],
      tangents: [
        [1.5, -1.5],
        [1.5, 3],
      ],
      knots: [0, 1],
    });
    // This segment is (−0.5 + 1.5t, (−0.5 + 1.5t)²): y has its minimum 0 at t = ⅓.
    const w = wide.bounds();
    assertClose(w.min[1]!, 0, { abs: 1e-16 }, 'min y');
    const e = wide.extrema();
    expect(Array.from(e.axis)).toEqual([1]);
    assertClose(e.u[0]!, 1 / 3, { abs: 1e-15 }, 'extremum u');
  });
  test('curvature of (u, u²) is 2/(1 + 4u²)^{3/2}, and an S-curve has one inflection', () => {
    for (const u of [0, 0.25, 0.5, 1]) {
      assertClose(parabola.curvature(u), 2 / (1 + 4 * u * u) ** 1.5, { rel: 1e-14 }, `κ(${u})`);
    }
    const s = new HermiteSpline({
      points: [
        [0, 0],
        [1, 0],
      ],
      tangents: [
        [1, 1],
        [1, 1],
      ],
    });
    const inflections = s.inflections();
    expect(inflections.length).toBe(1);
    assertClose(inflections[0]!, 0.5, { abs: 1e-15 }, 'inflection at the middle by symmetry');
  });
});

describe('arc length methods', () => {
  const exact = PARABOLA_LENGTH;
  test('length of (u, u²) is ½√5 + ¼·ln(2 + √5) within the requested accuracy', () => {
    for (const accuracy of [1e-3, 1e-6, 1e-9, 1e-12]) {
      assertClose(parabola.length(accuracy), exact, { abs: accuracy }, `accuracy ${accuracy}`);
    }
  });
  test('the Pythagorean-hodograph cubic P0=(0,0), R0=(0,3), P1=(1,0), R1=(0,−3) has length exactly 2', () => {
    const ph = splineOf(PH_CUBIC);
    assertClose(ph.length(1e-12), PH_CUBIC_LENGTH, { abs: 1e-12 }, 'length');
    assertClose(ph.lengthAt(0.5, 1e-12), 1, { abs: 1e-12 }, 'half length by symmetry');
    assertClose(ph.parameterAtLength(1, 1e-12), 0.5, { abs: 1e-11 }, 'inverse');
    assertVectorClose(ph.pointAtLength(1, undefined, 1e-12), ph.point(0.5), { abs: 1e-11 }, 'pointAtLength');
  });
  test('sampleByLength spaces points by L/(count − 1)', () => {
    const s = HermiteSpline.interpolate(
      [
        [0, 0],
        [3, 1],
        [4, 5],
        [1, 6],
      ],
      { alpha: 0.5 },
    );
    const count = 50;
    const pts = s.sampleByLength(count, undefined, 1e-12);
    const step = s.length(1e-12) / (count - 1);
    for (let j = 0; j < count; j++) {
      const u = s.parameterAtLength(j * step, 1e-12);
      assertVectorClose(pts.subarray(2 * j, 2 * j + 2), s.point(u), { abs: 1e-9 }, `point ${j}`);
    }
    expect(() => s.sampleByLength(1)).toThrow(/count must be an integer ≥ 2, got 1/);
  });
});

describe('output methods', () => {
  test('drawTo emits one exact cubic per segment, and closePath when closed', () => {
    const calls: string[] = [];
    const sink: PathSink = {
      moveTo: (x, y) => calls.push(`M ${x} ${y}`),
      lineTo: (x, y) => calls.push(`L ${x} ${y}`),
      bezierCurveTo: (a, b, c, d, x, y) => calls.push(`C ${a} ${b} ${c} ${d} ${x} ${y}`),
      quadraticCurveTo: (a, b, x, y) => calls.push(`Q ${a} ${b} ${x} ${y}`),
      closePath: () => calls.push('Z'),
    };
    parabola.drawTo(sink);
    // B1 = P0 + R0/3 and B2 = P1 − R1/3, computed as written (so 1 − 1/3, not 2/3).
    expect(calls).toEqual(['M 0 0', `C ${1 / 3} 0 ${1 - 1 / 3} ${1 - 2 / 3} 1 1`]);
    calls.length = 0;
    HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 0],
        [1, 1],
      ],
      { ends: 'closed' },
    ).drawTo(sink);
    expect(calls.filter((c) => c.startsWith('C')).length).toBe(3);
    expect(calls.at(-1)).toBe('Z');
  });
  test('flatten stays within tolerance of (u, u²) and returns its vertex count', () => {
    const points: number[][] = [];
    const n = parabola.flatten(1e-3, {
      moveTo: (x, y) => points.push([x, y]),
      lineTo: (x, y) => points.push([x, y]),
      closePath: () => {},
    });
    expect(n).toBe(points.length);
    // Every chord midpoint lies within the tolerance of the curve (the chord error peaks near the midpoint).
    for (let i = 1; i < points.length; i++) {
      const mid = [(points[i - 1]![0]! + points[i]![0]!) / 2, (points[i - 1]![1]! + points[i]![1]!) / 2];
      expect(parabola.distance(mid)).toBeLessThanOrEqual(1e-3);
    }
  });
  test('toSVGPath and fromSVGPath round-trip the Bézier controls', () => {
    const s = HermiteSpline.interpolate(
      [
        [0, 0],
        [10, 5],
        [20, -5],
        [30, 0],
      ],
      { alpha: 0.5 },
    );
    const d = s.toSVGPath({ digits: 6 });
    expect(d.startsWith('M0 0C') || d.startsWith('M 0 0 C') || d.startsWith('M0,0C')).toBe(true);
    const [back] = fromSVGPath(d);
    expect(back!.segmentCount).toBe(3);
    for (let i = 0; i < 3; i++)
      assertVectorClose(back!.segmentBezier(i), s.segmentBezier(i), { abs: 5e-7 }, `segment ${i}`);
  });
  test('toJSON and fromJSON round-trip exactly, through a JSON string too', () => {
    const s = new HermiteSpline({
      points: [
        [0.1, 0.2, 0.3],
        [1, 2, 3],
        [Math.PI, Math.E, -1],
      ],
      inTangents: [
        [1, 0, 0],
        [0.3, -0.7, 1e-9],
        [1, 1, 1],
      ],
      outTangents: [
        [1, 0, 0],
        [0.5, 0.25, -3],
        [1, 1, 1],
      ],
      knots: [0, 0.7, 2],
    });
    for (const back of [HermiteSpline.fromJSON(s.toJSON()), HermiteSpline.fromJSON(JSON.stringify(s))]) {
      expect(Array.from(back.knots)).toEqual(Array.from(s.knots));
      for (let i = 0; i < 3; i++) {
        expect(Array.from(back.knotPoint(i))).toEqual(Array.from(s.knotPoint(i)));
        expect(Array.from(back.inTangent(i))).toEqual(Array.from(s.inTangent(i)));
        expect(Array.from(back.outTangent(i))).toEqual(Array.from(s.outTangent(i)));
      }
    }
  });
});
