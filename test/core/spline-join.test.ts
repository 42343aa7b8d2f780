import { describe, expect, test } from 'vitest';
import { HermitePath, HermiteSpline } from '../../src/index.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

/** Max distance between a(u) and b(u + shift) over a sample of a's domain. */
function sameCurve(a: HermiteSpline, b: HermiteSpline, shift = 0): number {
  const [u0, u1] = a.domain;
  let worst = 0;
  for (let j = 0; j <= 50; j++) {
    const u = u0 + ((u1 - u0) * j) / 50;
    const p = a.point(u);
    const q = b.point(u + shift);
    worst = Math.max(worst, Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!));
  }
  return worst;
}

function randomSpline(seed: number, closed: boolean): HermiteSpline {
  const r = rng(seed);
  const n = r.int(3, 7);
  const knots = [0];
  for (let i = 1; i < n + (closed ? 1 : 0); i++) knots.push(knots[i - 1]! + r.uniform(0.3, 2));
  return new HermiteSpline({
    points: r.points(n, 2, -5, 5),
    inTangents: r.points(n, 2, -5, 5),
    outTangents: r.points(n, 2, -5, 5),
    knots,
    closed,
  });
}

// Pieces are copies of the original segments (same doubles) or the same cubic on shifted knots: t is computed from
// shifted u, which rounds at ≲ 1e-15 relative, so 1e-12 at coordinates ≲ 100 is a bound with margin.
const SAME = 1e-12;

describe('splitAtKnot, join, toLine (seeded)', () => {
  test('split an open spline at an interior knot and join it back: the same curve, the same knots', () => {
    const seed = SEED;
    withSeed(seed, () => {
      for (let trial = 0; trial < 50; trial++) {
        const s = randomSpline(seed + trial, false);
        const i = 1 + (trial % (s.pointCount - 2));
        const [left, right] = s.splitAtKnot(i) as [HermiteSpline, HermiteSpline];
        expect(left.domain).toEqual([s.domain[0], s.knots[i]]);
        expect(right.domain).toEqual([s.knots[i], s.domain[1]]);
        expect(sameCurve(left, s)).toBeLessThan(SAME);
        expect(sameCurve(right, s)).toBeLessThan(SAME);
        const back = left.join(right); // equal points: merged, a's in-tangent and b's out-tangent kept
        expect(Array.from(back.knots)).toEqual(Array.from(s.knots));
        expect(back.toJSON()).toEqual(s.toJSON());
      }
    });
  });

  test('split a closed spline at a knot: one open spline once around from that knot', () => {
    const seed = SEED + 100;
    withSeed(seed, () => {
      for (let trial = 0; trial < 30; trial++) {
        const s = randomSpline(seed + trial, true);
        const i = trial % s.pointCount;
        const [open] = s.splitAtKnot(i) as [HermiteSpline];
        expect(open.closed).toBe(false);
        expect(open.pointCount).toBe(s.pointCount + 1);
        expect(open.segmentCount).toBe(s.segmentCount);
        expect(Array.from(open.knotPoint(0))).toEqual(Array.from(s.knotPoint(i)));
        expect(Array.from(open.knotPoint(open.pointCount - 1))).toEqual(Array.from(s.knotPoint(i)));
        // open(u) = s(u) on its domain (wrapping after the seam: s is periodic).
        expect(sameCurve(open, s)).toBeLessThan(SAME);
        // Joining its end to its start closes it again: the same curve.
        const closed = open.join(open);
        expect(closed.closed).toBe(true);
        expect(closed.pointCount).toBe(s.pointCount);
        expect(sameCurve(closed, s)).toBeLessThan(SAME);
      }
    });
  });

  test('join bridges different ends with a line (or merges them), then applies the continuity', () => {
    const a = HermitePath.fromSVGPath('M0 0C1 1 2 1 3 0').subpaths[0]!;
    const b = HermitePath.fromSVGPath('M4 0C5 -1 6 -1 7 0').subpaths[0]!;
    const line = a.join(b);
    expect(line.segmentCount).toBe(3);
    expect(Array.from(line.segmentBezier(1))).toEqual([3, 0, 3 + 1 / 3, 0, 4 - 1 / 3, 0, 4, 0]);
    expect(sameCurve(a, line)).toBeLessThan(SAME);
    expect(sameCurve(b, line, 2)).toBeLessThan(SAME); // b continues after the bridge (spacing 1, a's mean)
    const merged = a.join(b, { connection: 'merge' });
    expect(merged.segmentCount).toBe(2);
    expect(Array.from(merged.knotPoint(1))).toEqual([3.5, 0]);
    for (const continuity of ['G1', 'C1', 'C2'] as const) {
      const j = a.join(b, { connection: 'merge', continuity });
      expect(['G1', 'C1', 'C2'].indexOf(j.continuityAt(1))).toBeGreaterThanOrEqual(
        ['G1', 'C1', 'C2'].indexOf(continuity),
      );
    }
    const smoothClose = a.join(a, { continuity: 'C1' });
    expect(smoothClose.closed).toBe(true);
    expect(smoothClose.continuityAt(0)).not.toBe('G0');
    expect(() => smoothClose.join(a)).toThrow(/closed/);
    expect(() => a.join({} as HermiteSpline)).toThrow(/next must be a HermiteSpline/);
    expect(() => a.join(b, { connection: 'bridge' as never })).toThrow(/options.connection/);
  });

  test('toLine: R0 = R1 = P1 − P0, the other segments kept', () => {
    const s = HermitePath.fromSVGPath('M0 0C1 1 2 1 3 0C4 -1 5 -1 6 0').subpaths[0]!;
    const t = s.toLine(0);
    // R0 = R1 = P1 − P0 = (3, 0): Bézier controls at thirds of the chord.
    expect(Array.from(t.segmentBezier(0))).toEqual([0, 0, 1, 0, 2, 0, 3, 0]);
    expect(Array.from(t.segmentBezier(1))).toEqual(Array.from(s.segmentBezier(1)));
    expect(t.length()).toBeCloseTo(3 + s.segment(1).length(), 9);
    expect(() => s.toLine(2)).toThrow(/segment must be an integer segment index in \[0, 1\], got 2/);
    expect(() => s.splitAtKnot(0)).toThrow(/interior knot/);
  });
});

describe('path edits', () => {
  test('split, join, toLine, reverse, replace, insert, remove on subpaths', () => {
    const p = HermitePath.fromSVGPath('M0 0L1 0L1 1 M5 5L6 5 M6 5L6 6Z', { fillRule: 'evenodd' });
    expect(p.subpaths.length).toBe(3);
    const split = p.split(0, 1);
    expect(split.subpaths.length).toBe(4);
    expect(split.fillRule).toBe('evenodd');
    const joined = p.join(0, 1);
    expect(joined.subpaths.length).toBe(2);
    expect(joined.subpaths[0]!.segmentCount).toBe(4); // L, L, bridge, L
    expect(p.join(0, 0).subpaths[0]!.closed).toBe(true);
    expect(() => p.join(0, 2)).toThrow(/closed/);
    const reversed = p.reverse();
    expect(Array.from(reversed.subpaths[0]!.knotPoint(0))).toEqual([1, 1]);
    expect(reversed.contains([0.9, 0.2])).toBe(p.contains([0.9, 0.2]));
    expect(p.toLine(0, 0).subpaths[0]!.toSVGPath()).toBe(p.subpaths[0]!.toSVGPath());
    const spline = p.subpath(2);
    expect(p.withoutSubpath(2).subpaths.length).toBe(2);
    expect(p.withSubpath(0, spline).subpath(0)).toBe(spline);
    expect(p.insertSubpath(3, spline).subpaths.length).toBe(4);
    expect(() => p.insertSubpath(5, spline)).toThrow(/i must be an integer subpath index in \[0, 3\]/);
    expect(() => p.withSubpath(0, 'x' as never)).toThrow(/spline must be a HermiteSpline/);
  });
});
