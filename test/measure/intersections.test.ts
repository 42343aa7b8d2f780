import { describe, expect, test } from 'vitest';
import { HermiteSpline, type Intersection, intersections, splitAtIntersections } from '../../src/index.ts';
import { oracleIntersections } from '../support/intersection-oracle.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

/** All Béziers of a spline, flat (4·d numbers per segment). */
function beziersOf(s: HermiteSpline): Float64Array {
  const d = s.dimension;
  const out = new Float64Array(4 * d * s.segmentCount);
  for (let i = 0; i < s.segmentCount; i++) s.segmentBezier(i, out.subarray(4 * d * i, 4 * d * (i + 1)));
  return out;
}

/** Spline parameter of local t on segment i. */
function paramOf(s: HermiteSpline, i: number, t: number): number {
  const k = s.knots;
  return k[i]! + t * (k[i + 1]! - k[i]!);
}

function dist(p: ArrayLike<number>, q: ArrayLike<number>): number {
  let sum = 0;
  for (let k = 0; k < p.length; k++) sum += (p[k]! - q[k]!) ** 2;
  return Math.sqrt(sum);
}

/** A random Catmull–Rom spline of 4–10 points in [−1, 1]², random knots. */
function randomSpline(r: Rng, scale = 1): HermiteSpline {
  const n = r.int(4, 10);
  const points = r.points(n, 2).map((p) => p.map((x) => x * scale));
  const knots = [0];
  for (let i = 1; i < n; i++) knots.push(knots[i - 1]! + r.uniform(0.3, 2));
  return HermiteSpline.interpolate(points, { method: 'catmull-rom', knots });
}

/**
 * Checks `found` against the oracle's roots of a and b: a one-to-one match, each pair within `tol` in space (and the
 * reported point on both curves within accuracy).
 */
function matchOracle(a: HermiteSpline, b: HermiteSpline, found: Intersection[], accuracy: number, scale: number) {
  const roots = oracleIntersections(beziersOf(a), beziersOf(b), 2, 1e-6 * scale);
  const used = new Set<number>();
  for (const root of roots) {
    const ua = paramOf(a, root.segA, root.tA);
    const j = found.findIndex((f, i) => !used.has(i) && dist(f.point, root.point) <= accuracy);
    expect(j, `oracle root at ua = ${ua} (${root.point}) missed`).toBeGreaterThanOrEqual(0);
    used.add(j);
  }
  expect(found.length, 'results without an oracle root (extra or duplicated)').toBe(roots.length);
  for (const f of found) {
    // a(ua) and b(ub) both within accuracy of the point (a(ua) is the point itself).
    expect(dist(a.point(f.ua), f.point)).toBeLessThanOrEqual(accuracy);
    expect(dist(b.point(f.ub), f.point)).toBeLessThanOrEqual(accuracy);
  }
  return roots.length;
}

describe('intersections against the subdivision oracle', () => {
  test('random pairs of splines: none missed, none extra, sorted by ua', () => {
    const r = rng(SEED);
    withSeed(SEED, () => {
      let total = 0;
      for (let trial = 0; trial < 25; trial++) {
        const a = randomSpline(r);
        const b = randomSpline(r);
        // accuracy 1e-10 on unit data: far above the rounding floor (2^-44), far below the spacing of roots.
        const found = intersections(a, b, { accuracy: 1e-10 });
        total += matchOracle(a, b, found, 1e-10, 1);
        for (let i = 1; i < found.length; i++) expect(found[i]!.ua).toBeGreaterThanOrEqual(found[i - 1]!.ua);
        for (const f of found) expect(f.kind).toBe('crossing');
      }
      // The trials must actually cross (otherwise the test could not fail).
      expect(total).toBeGreaterThan(50);
    });
  });

  test('scales from 1e-7 to 1e7: the same intersections, with the accuracy scaled', () => {
    for (const scale of [1e-7, 1e-3, 1, 1e3, 1e7]) {
      const r = rng(SEED + 1);
      withSeed(SEED + 1, () => {
        for (let trial = 0; trial < 5; trial++) {
          const a = randomSpline(r, scale);
          const b = randomSpline(r, scale);
          const found = intersections(a, b, { accuracy: 1e-10 * scale });
          matchOracle(a, b, found, 1e-10 * scale, scale);
          // The default accuracy is relative (1e-9 × size): the same count without the option.
          expect(intersections(a, b).length).toBe(found.length);
        }
      });
    }
  });
});

describe('intersections on analytic curves', () => {
  test('a loop: (u², u³ − u) on [−1.5, 1.5] crosses itself at u = −1 and u = 1, at (1, 0)', () => {
    // One cubic segment reproduces the cubic exactly (Hermite data from P and P′ at the ends).
    const P = (u: number) => [u * u, u * u * u - u];
    const V = (u: number) => [2 * u, 3 * u * u - 1];
    const loop = new HermiteSpline({ points: [P(-1.5), P(1.5)], tangents: [V(-1.5), V(1.5)], knots: [-1.5, 1.5] });
    const found = intersections(loop, undefined, { accuracy: 1e-10 });
    expect(found).toHaveLength(1);
    const [x] = found;
    expect(x!.kind).toBe('crossing');
    // Transversal crossing (angle ≈ 90°): the polish reaches a few ulps; 1e-12 is far below accuracy and above that.
    expect(Math.abs(x!.ua + 1)).toBeLessThan(1e-12);
    expect(Math.abs(x!.ub - 1)).toBeLessThan(1e-12);
    expect(dist(x!.point, [1, 0])).toBeLessThan(1e-12);
    // Split into several segments (the loop across knots): the same answer.
    const knots = [-1.5, -0.7, 0.2, 1.1, 1.5];
    const split = new HermiteSpline({ points: knots.map(P), tangents: knots.map(V), knots });
    const again = intersections(split, undefined, { accuracy: 1e-10 });
    expect(again).toHaveLength(1);
    expect(Math.abs(again[0]!.ua + 1) + Math.abs(again[0]!.ub - 1)).toBeLessThan(1e-12);
  });

  test('a line through a circle-like closed spline: two crossings, on both curves', () => {
    const n = 8;
    const ring = Array.from({ length: n }, (_, i) => [
      Math.cos((2 * Math.PI * i) / n),
      Math.sin((2 * Math.PI * i) / n),
    ]);
    const circle = HermiteSpline.interpolate(ring, { method: 'catmull-rom', closed: true });
    const line = HermiteSpline.interpolate([
      [-2, 0.3],
      [2, 0.3],
    ]);
    const accuracy = 1e-9;
    const found = intersections(line, circle, { accuracy });
    expect(found.map((f) => f.kind)).toEqual(['crossing', 'crossing']);
    for (const f of found) {
      expect(Math.abs(f.point[1]! - 0.3)).toBeLessThanOrEqual(accuracy);
      expect(circle.distance(f.point)).toBeLessThanOrEqual(accuracy);
      expect(dist(circle.point(f.ub), f.point)).toBeLessThanOrEqual(accuracy);
    }
    expect(found[0]!.point[0]).toBeLessThan(0);
    expect(found[1]!.point[0]).toBeGreaterThan(0);
    // The circle alone has no self-intersection (its consecutive segments only share knots).
    expect(intersections(circle)).toEqual([]);
    // The pieces: the line in three, the circle in two, meeting at the intersection points.
    const pieces = splitAtIntersections(line, circle, { accuracy });
    expect(pieces.a).toHaveLength(3);
    expect(pieces.b).toHaveLength(2);
    expect(dist(pieces.a[0]!.point(pieces.a[0]!.domain[1]), found[0]!.point)).toBeLessThan(1e-12);
    const arcEnds = pieces.b.flatMap((p) => [p.point(p.domain[0]), p.point(p.domain[1])]);
    for (const f of found) expect(Math.min(...arcEnds.map((e) => dist(e, f.point)))).toBeLessThan(1e-12);
  });

  test('identical curves: one overlap, its two ends; a partly identical copy: the ends of the shared part', () => {
    const r = rng(SEED + 2);
    withSeed(SEED + 2, () => {
      const a = randomSpline(r);
      const copy = new HermiteSpline({
        points: Array.from({ length: a.pointCount }, (_, i) => Array.from(a.knotPoint(i))),
        inTangents: Array.from({ length: a.pointCount }, (_, i) => Array.from(a.inTangent(i))),
        outTangents: Array.from({ length: a.pointCount }, (_, i) => Array.from(a.outTangent(i))),
        knots: a.knots,
      });
      const [u0, uN] = a.domain;
      const same = intersections(a, copy, { accuracy: 1e-9 });
      expect(same.map((f) => f.kind)).toEqual(['overlap-start', 'overlap-end']);
      expect(same[0]!.ua).toBeCloseTo(u0, 12);
      expect(same[1]!.ua).toBeCloseTo(uN, 12);
      // A piece of a, on a's own parameters, from 30 % to 70 % of the domain (cut inside segments).
      const lo = u0 + 0.3 * (uN - u0);
      const hi = u0 + 0.7 * (uN - u0);
      const part = a.subspline(lo, hi);
      const shared = intersections(a, part, { accuracy: 1e-9 });
      expect(shared.filter((f) => f.kind.startsWith('overlap')).map((f) => f.kind)).toEqual([
        'overlap-start',
        'overlap-end',
      ]);
      const start = shared.find((f) => f.kind === 'overlap-start')!;
      const end = shared.find((f) => f.kind === 'overlap-end')!;
      // Overlap ends from exact projection of the end points: within 1e-9 in parameter on unit-scale data.
      expect(Math.abs(start.ua - lo)).toBeLessThan(1e-9);
      expect(Math.abs(end.ua - hi)).toBeLessThan(1e-9);
      expect(Math.abs(start.ub - lo)).toBeLessThan(1e-9);
      expect(Math.abs(end.ub - hi)).toBeLessThan(1e-9);
    });
  });

  test('a tangential touch: the parabola (u, u²) on the line y = 0, once, with the stated accuracy', () => {
    const parabola = new HermiteSpline({
      points: [
        [-1, 1],
        [1, 1],
      ],
      tangents: [
        [1, -2],
        [1, 2],
      ],
      knots: [-1, 1],
    });
    const line = HermiteSpline.interpolate(
      [
        [-1, 0],
        [1, 0],
      ],
      { knots: [-1, 1] },
    );
    // (Below ~1e-10 the touch costs more: the boxes along the stretch √(2·rounding·R) where the curves are within rounding
    // of each other number about that stretch / accuracy.)
    for (const accuracy of [1e-4, 1e-7, 1e-10]) {
      const found = intersections(parabola, line, { accuracy });
      expect(found).toHaveLength(1);
      expect(found[0]!.kind).toBe('touching');
      // Stated bound: along the tangent within √(2·accuracy·R), R = 1/κ_rel = 1/2 (κ = 2 at the vertex).
      const bound = Math.sqrt(2 * accuracy * 0.5);
      const achieved = Math.abs(found[0]!.ua);
      expect(achieved).toBeLessThanOrEqual(bound);
      expect(Math.abs(found[0]!.ub)).toBeLessThanOrEqual(bound);
      expect(Math.abs(found[0]!.point[1]!)).toBeLessThanOrEqual(accuracy);
    }
  });

  test('shared end points: once each, as touching; a lens with both ends shared: two results', () => {
    const a = HermiteSpline.interpolate([
      [0, 0],
      [1, 1],
      [2, 0],
    ]);
    const b = HermiteSpline.interpolate([
      [2, 0],
      [3, 1],
      [4, -1],
    ]);
    const found = intersections(a, b, { accuracy: 1e-9 });
    expect(found).toHaveLength(1);
    expect(found[0]!.kind).toBe('touching');
    expect(found[0]!.ua).toBe(a.domain[1]);
    expect(found[0]!.ub).toBe(b.domain[0]);
    const below = HermiteSpline.interpolate([
      [0, 0],
      [1, -1],
      [2, 0],
    ]);
    const lens = intersections(a, below, { accuracy: 1e-9 });
    expect(lens.map((f) => [f.ua, f.ub])).toEqual([
      [a.domain[0], below.domain[0]],
      [a.domain[1], below.domain[1]],
    ]);
  });

  test('near-parallel curves: a crossing at a tiny angle once, and no result for a gap above accuracy', () => {
    const a = HermiteSpline.interpolate([
      [0, 0],
      [1, 0],
    ]);
    const slope = 1e-6;
    const b = HermiteSpline.interpolate([
      [0, -0.3 * slope],
      [1, 0.7 * slope],
    ]);
    const accuracy = 1e-9;
    const found = intersections(a, b, { accuracy });
    expect(found).toHaveLength(1);
    expect(found[0]!.kind).toBe('crossing');
    // At angle θ ≈ 1e-6 the crossing point is conditioned 1/θ; the polish still gets it to ≪ accuracy.
    expect(Math.abs(found[0]!.point[0]! - 0.3)).toBeLessThanOrEqual(accuracy);
    const c = HermiteSpline.interpolate([
      [0, 1e-6],
      [1, 1e-6 + 1e-8],
    ]);
    expect(intersections(a, c, { accuracy })).toEqual([]);
  });

  test('curves that meet at a knot of both: one crossing, at the two knots', () => {
    const a = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 1],
        [2, 0.5],
      ],
      { method: 'catmull-rom' },
    );
    const b = HermiteSpline.interpolate(
      [
        [0, 2],
        [1, 1],
        [2, 1.8],
      ],
      { method: 'catmull-rom' },
    );
    const found = intersections(a, b, { accuracy: 1e-9 });
    const at = found.filter((f) => dist(f.point, [1, 1]) < 1e-9);
    expect(at).toHaveLength(1);
    expect(at[0]!.ua).toBeCloseTo(a.knots[1]!, 9);
    expect(at[0]!.ub).toBeCloseTo(b.knots[1]!, 9);
  });

  test('3-D: "meet" is "closer than accuracy"', () => {
    const P = (u: number, z: number) => [u * u, u * u * u - u, z * u];
    const V = (u: number, z: number) => [2 * u, 3 * u * u - 1, z];
    const loop = (z: number) =>
      new HermiteSpline({ points: [P(-1.5, z), P(1.5, z)], tangents: [V(-1.5, z), V(1.5, z)], knots: [-1.5, 1.5] });
    // z = 0: the plane loop; z = 1e-3·u: the branches pass 2e-3 apart at (1, 0).
    expect(intersections(loop(0), undefined, { accuracy: 1e-9 })).toHaveLength(1);
    expect(intersections(loop(1e-3), undefined, { accuracy: 1e-9 })).toEqual([]);
    const near = intersections(loop(1e-3), undefined, { accuracy: 3e-3 });
    expect(near).toHaveLength(1);
    expect(Math.abs(near[0]!.ua + 1)).toBeLessThan(1e-3);
  });
});

describe('intersections: bad input', () => {
  const a = HermiteSpline.interpolate([
    [0, 0],
    [1, 1],
  ]);
  test('accuracy ≤ 0, NaN, not a number; unknown options; non-splines; dimension < 2; mixed dimensions', () => {
    expect(() => intersections(a, a, { accuracy: 0 })).toThrow(RangeError);
    expect(() => intersections(a, a, { accuracy: -1 })).toThrow(/options.accuracy must be > 0, got -1/);
    expect(() => intersections(a, a, { accuracy: Number.NaN })).toThrow(/options.accuracy must be a finite number/);
    expect(() => intersections(a, a, { accuracy: '1' as unknown as number })).toThrow(TypeError);
    expect(() => intersections(a, a, { tolerance: 1 } as never)).toThrow(/options.tolerance is not a known option/);
    expect(() => intersections({} as never, a)).toThrow(/a must be a HermiteSpline, got an object/);
    expect(() => intersections(a, [1, 2] as never)).toThrow(TypeError);
    const line1 = HermiteSpline.interpolate([[0], [1]]);
    expect(() => intersections(line1)).toThrow(/a must have dimension ≥ 2/);
    const space = HermiteSpline.interpolate([
      [0, 0, 0],
      [1, 1, 1],
    ]);
    expect(() => intersections(a, space)).toThrow(/b must have the dimension of a \(2\), got dimension 3/);
    expect(() => a.intersections(space)).toThrow(RangeError);
  });
  test('the method delegates', () => {
    const b = HermiteSpline.interpolate([
      [0, 1],
      [1, 0],
    ]);
    expect(a.intersections(b)).toEqual(intersections(a, b));
    expect(a.intersections(b)[0]!.point[0]).toBeCloseTo(0.5, 12);
  });
});
