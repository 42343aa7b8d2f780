/**
 * HermiteSegment's measures (src/hermite-segment.ts): length, lengthAt, parameterAtLength, pointAtLength,
 * parametersAtLengths, nearest, bounds, curvature, drawTo and toSVGPath — against analytic truth, and against
 * HermiteSpline on the same curve (the same code, so bit for bit), with the same error messages.
 */
import { describe, expect, it } from 'vitest';
import { HermiteSegment, HermiteSpline } from '../src/index.ts';
import { assertClose, assertVectorClose } from './support/assert.ts';
import { type Rng, rng, SEED, withSeed } from './support/rng.ts';

const ACCURACIES = [1e-3, 1e-6, 1e-9, 1e-12];

/** The parabola (t, t²), and its length ½√5 + ¼·ln(2 + √5). */
const PARABOLA = new HermiteSegment({ p0: [0, 0], p1: [1, 1], r0: [1, 0], r1: [1, 2] });
const PARABOLA_LENGTH = 0.5 * Math.sqrt(5) + 0.25 * Math.log(2 + Math.sqrt(5));

/** The same curve as a one-segment spline on knots [0, 1]: tangents w·R0, w·R1. */
function asSpline(s: HermiteSegment): HermiteSpline {
  const g = s.geometry;
  const d = s.dimension;
  const part = (i: number, w = 1) => Array.from(g.subarray(i * d, (i + 1) * d), (x) => w * x);
  return new HermiteSpline({ points: [part(0), part(1)], tangents: [part(2, s.weight), part(3, s.weight)] });
}

function randomSegment(r: Rng, dimension: number): HermiteSegment {
  const v = () => Array.from({ length: dimension }, () => r.uniform(-2, 2));
  return new HermiteSegment({ p0: v(), p1: v(), r0: v(), r1: v(), weight: r.uniform(0.5, 3) });
}

function message(f: () => unknown): string {
  try {
    f();
  } catch (e) {
    return `${(e as Error).constructor.name}: ${(e as Error).message}`;
  }
  return 'no error';
}

describe('analytic truth', () => {
  it('a straight segment: length |P1 − P0| at any speed; lengthAt and parameterAtLength follow the speed', () => {
    const chord = Math.hypot(3, 4, 12); // 13
    // Constant speed (tangents = the chord) and the ease-in-out of zero tangents, x = P0 + (3t² − 2t³)(P1 − P0).
    const uniform = new HermiteSegment({ p0: [0, 0, 0], p1: [3, 4, 12], r0: [3, 4, 12], r1: [3, 4, 12] });
    const eased = new HermiteSegment({ p0: [0, 0, 0], p1: [3, 4, 12], r0: [0, 0, 0], r1: [0, 0, 0] });
    for (const a of ACCURACIES) {
      assertClose(uniform.length(a), chord, { abs: a }, `uniform length at ${a}`);
      assertClose(eased.length(a), chord, { abs: a }, `eased length at ${a}`);
      for (const t of [0.1, 0.5, 0.8]) {
        // lengthAt is within ¾·accuracy; the inverse within accuracy in arc length, so accuracy/speed in t.
        assertClose(uniform.lengthAt(t, a), chord * t, { abs: 0.75 * a }, `uniform lengthAt(${t})`);
        assertClose(
          eased.lengthAt(t, a),
          chord * (3 * t * t - 2 * t * t * t),
          { abs: 0.75 * a },
          `eased lengthAt(${t})`,
        );
        assertClose(uniform.parameterAtLength(chord * t, a), t, { abs: a / chord }, `uniform t at s = 13·${t}`);
        assertVectorClose(uniform.pointAtLength(chord * t, undefined, a), [3 * t, 4 * t, 12 * t], { abs: a });
      }
    }
    expect(uniform.lengthAt(-1)).toBe(0);
    expect(uniform.lengthAt(2)).toBe(uniform.length());
    expect(uniform.parameterAtLength(-1)).toBe(0);
    expect(uniform.parameterAtLength(100)).toBe(1);
    expect(Array.from(uniform.pointAtLength(100))).toEqual([3, 4, 12]);
  });

  it('the parabola (t, t²): its closed-form length, also as a weighted segment (w = 2, R halved)', () => {
    const weighted = new HermiteSegment({ p0: [0, 0], p1: [1, 1], r0: [0.5, 0], r1: [0.5, 1], weight: 2 });
    for (const a of ACCURACIES) {
      assertClose(PARABOLA.length(a), PARABOLA_LENGTH, { abs: a }, `parabola length at ${a}`);
      assertClose(weighted.length(a), PARABOLA_LENGTH, { abs: a }, `weighted parabola length at ${a}`);
      // s(t) = ½t√(1 + 4t²) + ¼·asinh(2t).
      const s = (t: number) => 0.5 * t * Math.sqrt(1 + 4 * t * t) + 0.25 * Math.asinh(2 * t);
      assertClose(PARABOLA.lengthAt(0.3, a), s(0.3), { abs: 0.75 * a }, 's(0.3)');
      // |s(t) − target| ≤ a and the speed is ≥ 1, so t is within a.
      assertClose(PARABOLA.parameterAtLength(s(0.6), a), 0.6, { abs: a }, 't at s(0.6)');
      const ts = PARABOLA.parametersAtLengths([0, s(0.25), s(0.5), s(0.75), 10], undefined, a);
      assertVectorClose(ts, [0, 0.25, 0.5, 0.75, 1], { abs: a });
    }
  });

  it('curvature of known cubics: (t, t²), (t, t³), (t, t², t³); 0 in 1D', () => {
    const cubic = new HermiteSegment({ p0: [0, 0], p1: [1, 1], r0: [1, 0], r1: [1, 3] }); // (t, t³)
    const twisted = new HermiteSegment({ p0: [0, 0, 0], p1: [1, 1, 1], r0: [1, 0, 0], r1: [1, 2, 3] }); // (t, t², t³)
    for (const t of [0, 0.2, 0.5, 0.9, 1, 1.5]) {
      // A few ε relative to |P″|/|P′|², the accuracy contract; 1e-14 leaves room for the reference's own rounding.
      assertClose(PARABOLA.curvature(t), 2 / (1 + 4 * t * t) ** 1.5, { rel: 1e-14, abs: 1e-15 }, `(t, t²) at ${t}`);
      assertClose(cubic.curvature(t), (6 * t) / (1 + 9 * t ** 4) ** 1.5, { rel: 1e-14, abs: 1e-15 }, `(t, t³) at ${t}`);
      const k3 = (2 * Math.sqrt(9 * t ** 4 + 9 * t * t + 1)) / (1 + 4 * t * t + 9 * t ** 4) ** 1.5;
      assertClose(twisted.curvature(t), k3, { rel: 1e-14 }, `(t, t², t³) at ${t}`);
    }
    // Reversed, the plane curve turns the other way: the sign of κ flips.
    assertClose(PARABOLA.reverse().curvature(0.5), -PARABOLA.curvature(0.5), { rel: 1e-15 }, 'reversed');
    expect(new HermiteSegment({ p0: [0], p1: [1], r0: [5], r1: [-2] }).curvature(0.3)).toBe(0);
    // Zero tangents and equal points: a point, locally straight, κ = 0 (never NaN).
    expect(new HermiteSegment({ p0: [1, 1], p1: [1, 1], r0: [0, 0], r1: [0, 0] }).curvature(0.5)).toBe(0);
  });

  it('nearest on a line: the foot of the perpendicular inside, the end point beyond', () => {
    const line = new HermiteSegment({ p0: [0, 0], p1: [4, 0], r0: [4, 0], r1: [4, 0] });
    const inside = line.nearest([1, 3]);
    // Exact up to rounding: a few ε of the segment's scale (4).
    assertClose(inside.t, 0.25, { abs: 1e-15 }, 't');
    assertVectorClose(inside.point, [1, 0], { abs: 4e-15 });
    assertClose(inside.distance, 3, { abs: 4e-15 }, 'distance');
    const beyond = line.nearest([6, 1]);
    expect(beyond.t).toBe(1);
    expect(Array.from(beyond.point)).toEqual([4, 0]);
    expect(beyond.distance).toBe(Math.hypot(2, 1));
    // On the eased line the foot is where 3t² − 2t³ = ¼: t by bisection.
    const eased = new HermiteSegment({ p0: [0, 0], p1: [4, 0], r0: [0, 0], r1: [0, 0] });
    let lo = 0;
    let hi = 0.5;
    for (let i = 0; i < 200; i++) {
      const m = 0.5 * (lo + hi);
      if (3 * m * m - 2 * m * m * m < 0.25) lo = m;
      else hi = m;
    }
    const e = eased.nearest([1, -2]);
    assertClose(e.t, lo, { abs: 1e-12 }, 'eased t');
    assertClose(e.distance, 2, { abs: 4e-15 }, 'eased distance');
    // `out` is filled and returned; its point array is reused.
    const out = { t: -1, point: new Float64Array(2), distance: -1 };
    expect(line.nearest([1, 3], out)).toBe(out);
    expect(out.t).toBe(inside.t);
    expect(Array.from(out.point)).toEqual(Array.from(inside.point));
  });

  it('bounds of known curves: the end points and the interior extrema of each coordinate', () => {
    // x = 3t² − 2t³ ∈ [0, 1]; y = 3t − 3t², largest ¾ at t = ½.
    const arch = new HermiteSegment({ p0: [0, 0], p1: [1, 0], r0: [0, 3], r1: [0, -3] }).bounds();
    assertVectorClose(arch.min, [0, 0], { abs: 1e-16 });
    assertVectorClose(arch.max, [1, 0.75], { abs: 1e-16 });
    // x = t(1 − t)², P0 = P1 = 0: out to 4/27 at t = ⅓ and back.
    const loop = new HermiteSegment({ p0: [0], p1: [0], r0: [1], r1: [0] }).bounds();
    expect(loop.min[0]).toBe(0);
    assertClose(loop.max[0]!, 4 / 27, { abs: 1e-16 }, 'loop max');
    // A weight stretches the tangents: w = 2 doubles the loop.
    const wide = new HermiteSegment({ p0: [0], p1: [0], r0: [1], r1: [0], weight: 2 }).bounds();
    assertClose(wide.max[0]!, 8 / 27, { abs: 1e-16 }, 'weighted loop max');
  });
});

describe('the same code as HermiteSpline on the same curve', () => {
  it(`random weighted segments, 1-D to 3-D: each measure is the one-segment spline's, bit for bit (seed ${SEED})`, () => {
    withSeed(SEED, () => {
      const r = rng(SEED);
      for (let trial = 0; trial < 30; trial++) {
        const dimension = 1 + (trial % 3);
        const seg = randomSegment(r, dimension);
        const spline = asSpline(seg);
        for (const a of [1e-4, 1e-10]) {
          const L = spline.length(a);
          expect(seg.length(a)).toBe(L);
          const t = r.uniform(0, 1);
          expect(seg.lengthAt(t, a)).toBe(spline.lengthAt(t, a));
          const s = r.uniform(0, L);
          expect(seg.parameterAtLength(s, a)).toBe(spline.parameterAtLength(s, a));
          expect(Array.from(seg.pointAtLength(s, undefined, a))).toEqual(
            Array.from(spline.pointAtLength(s, undefined, a)),
          );
          const lengths = [0, 0.3 * L, s, L];
          lengths.sort((x, y) => x - y);
          expect(Array.from(seg.parametersAtLengths(lengths, undefined, a))).toEqual(
            Array.from(spline.parametersAtLengths(lengths, undefined, a)),
          );
        }
        const q = Array.from({ length: dimension }, () => r.uniform(-3, 3));
        const near = seg.nearest(q);
        const expected = spline.nearest(q);
        expect([near.t, near.distance, ...near.point]).toEqual([expected.u, expected.distance, ...expected.point]);
        expect(seg.bounds()).toEqual(spline.bounds());
        for (const t of [0, r.uniform(0, 1), 1]) expect(seg.curvature(t)).toBe(spline.curvature(t));
        if (dimension === 2) expect(seg.toSVGPath({ digits: 12 })).toBe(spline.toSVGPath({ digits: 12 }));
      }
    });
  });

  it(`a spline's segment(i) measures what the spline measures over [u_i, u_{i+1}] (seed ${SEED})`, () => {
    withSeed(SEED, () => {
      const r = rng(SEED + 1);
      const spline = HermiteSpline.interpolate(r.points(8, 2, 0, 10), { alpha: 0.5 });
      const knots = spline.knots;
      const a = 1e-10;
      for (let i = 0; i < spline.segmentCount; i++) {
        const seg = spline.segment(i);
        const h = knots[i + 1]! - knots[i]!;
        // Each side within ¾·a of the truth (lengthAt's budget), the difference of two within 1.5·a.
        assertClose(seg.length(a), spline.lengthAt(knots[i + 1]!, a) - spline.lengthAt(knots[i]!, a), { abs: 2 * a });
        // Curvature is geometric: the same in t and in u, up to the rounding of the h-scaled coefficients.
        for (const t of [0.1, 0.5, 0.9]) {
          assertClose(seg.curvature(t), spline.curvature(knots[i]! + t * h), { rel: 1e-12 }, `κ, segment ${i}`);
        }
        const q = [r.uniform(0, 10), r.uniform(0, 10)];
        const near = seg.nearest(q);
        // Nearest within the segment is at least as far as the nearest on the whole spline.
        expect(near.distance).toBeGreaterThanOrEqual(spline.distance(q) - 1e-12);
      }
    });
  });

  it('drawTo emits moveTo(P0) and the Bézier of toBezier, as the spline does', () => {
    const seg = new HermiteSegment({ p0: [1, 2], p1: [4, 0], r0: [3, 3], r1: [1, -2], weight: 1.75 });
    const record = () => {
      const calls: (string | number)[][] = [];
      const sink = {
        moveTo: (...a: number[]) => calls.push(['M', ...a]),
        lineTo: (...a: number[]) => calls.push(['L', ...a]),
        quadraticCurveTo: (...a: number[]) => calls.push(['Q', ...a]),
        bezierCurveTo: (...a: number[]) => calls.push(['C', ...a]),
        closePath: () => calls.push(['Z']),
      };
      return { calls, sink };
    };
    const mine = record();
    seg.drawTo(mine.sink);
    const theirs = record();
    asSpline(seg).drawTo(theirs.sink);
    const b = Array.from(seg.toBezier());
    expect(mine.calls).toEqual([
      ['M', b[0]!, b[1]!],
      ['C', ...b.slice(2)],
    ]);
    expect(mine.calls).toEqual(theirs.calls);
    expect(seg.toSVGPath()).toBe(asSpline(seg).toSVGPath());
  });
});

describe('degenerate input and errors', () => {
  it('a point segment: length 0, every inverse at the ends, nearest the point', () => {
    const point = new HermiteSegment({ p0: [2, 3], p1: [2, 3], r0: [0, 0], r1: [0, 0] });
    expect(point.length()).toBe(0);
    expect(point.lengthAt(0.5)).toBe(0);
    expect(point.parameterAtLength(0)).toBe(0);
    expect(point.parameterAtLength(1)).toBe(1);
    expect(point.nearest([5, 7])).toEqual({ t: 0, point: Float64Array.of(2, 3), distance: 5 });
    expect(point.bounds()).toEqual({ min: Float64Array.of(2, 3), max: Float64Array.of(2, 3) });
  });

  it("the spline's messages, naming t where the spline names u", () => {
    const seg = PARABOLA;
    const spline = asSpline(seg);
    const same: [() => unknown, () => unknown][] = [
      [() => seg.length(0), () => spline.length(0)],
      [() => seg.length(Number.NaN), () => spline.length(Number.NaN)],
      [() => seg.lengthAt(0.5, -1), () => spline.lengthAt(0.5, -1)],
      [() => seg.parameterAtLength(Number.POSITIVE_INFINITY), () => spline.parameterAtLength(Number.POSITIVE_INFINITY)],
      [() => seg.pointAtLength(1, new Float64Array(1)), () => spline.pointAtLength(1, new Float64Array(1))],
      [() => seg.parametersAtLengths([2, 1]), () => spline.parametersAtLengths([2, 1])],
      [() => seg.nearest([1]), () => spline.nearest([1])],
      [() => seg.nearest([1, Number.NaN]), () => spline.nearest([1, Number.NaN])],
      [() => seg.drawTo({} as never), () => spline.drawTo({} as never)],
      [() => seg.toSVGPath({ digits: 99 }), () => spline.toSVGPath({ digits: 99 })],
      [
        () => new HermiteSegment({ p0: [0], p1: [1], r0: [0], r1: [0] }).toSVGPath(),
        () => new HermiteSpline({ points: [[0], [1]], tangents: [[0], [0]] }).toSVGPath(),
      ],
    ];
    for (const [mine, theirs] of same) {
      expect(message(mine)).not.toBe('no error');
      expect(message(mine)).toBe(message(theirs));
    }
    for (const [mine, theirs] of [
      [() => seg.lengthAt(Number.NaN), () => spline.lengthAt(Number.NaN)],
      [() => seg.curvature('x' as unknown as number), () => spline.curvature('x' as unknown as number)],
    ] as const) {
      expect(message(mine)).toMatch(/^TypeError: t must be a finite number|^RangeError: t must be a finite number/);
      expect(message(mine)).toBe(message(theirs).replace(': u ', ': t '));
    }
  });

  it('weighted tangents that overflow are a RangeError, not NaN', () => {
    const huge = new HermiteSegment({ p0: [0, 0], p1: [1, 0], r0: [1e308, 0], r1: [0, 0], weight: 3 });
    expect(() => huge.length()).toThrow(RangeError);
    expect(() => huge.nearest([0, 0])).toThrow(/the segment overflows: .*non-finite coefficient \(Infinity\)/);
  });
});
