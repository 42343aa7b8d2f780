import { describe, expect, test } from 'vitest';
import { flatten, MAX_FLATTEN_POINTS } from '../../src/approximate/flatten.ts';
import type { PolylineSink } from '../../src/core/path-sink.ts';
import { dataOf, HermiteSpline } from '../../src/spline.ts';
import { bezierCircle, STRAIGHT_3D, splineOf } from '../support/oracles.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

/** A sink that records the polyline and the calls. */
function recorder() {
  const xy: number[] = [];
  const calls: string[] = [];
  const sink: PolylineSink = {
    moveTo(x, y) {
      calls.push('M');
      xy.push(x, y);
    },
    lineTo(x, y) {
      calls.push('L');
      xy.push(x, y);
    },
    closePath() {
      calls.push('Z');
    },
  };
  return { xy, calls, sink };
}

function distanceToSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const lx = bx - ax;
  const ly = by - ay;
  const l2 = lx * lx + ly * ly;
  let t = l2 > 0 ? ((px - ax) * lx + (py - ay) * ly) / l2 : 0;
  t = Math.max(0, Math.min(1, t));
  return Math.hypot(px - ax - t * lx, py - ay - t * ly);
}

/** A uniform grid over the edges of a polyline: finds every edge within `reach` of a query point. */
class EdgeGrid {
  readonly #cells = new Map<string, number[]>();
  readonly #size: number;
  readonly #xy: ArrayLike<number>;

  /** Edges are (xy[2i], xy[2i+1]) → (xy[2i+2], xy[2i+3]) for each listed i; each is binned with its box ± reach. */
  constructor(xy: ArrayLike<number>, edges: readonly number[], reach: number) {
    this.#xy = xy;
    let total = 0;
    for (const i of edges) total += Math.hypot(xy[2 * i + 2]! - xy[2 * i]!, xy[2 * i + 3]! - xy[2 * i + 1]!);
    this.#size = Math.max(reach, total / Math.max(1, edges.length), 1e-300);
    for (const i of edges) {
      const x0 = Math.min(xy[2 * i]!, xy[2 * i + 2]!) - reach;
      const x1 = Math.max(xy[2 * i]!, xy[2 * i + 2]!) + reach;
      const y0 = Math.min(xy[2 * i + 1]!, xy[2 * i + 3]!) - reach;
      const y1 = Math.max(xy[2 * i + 1]!, xy[2 * i + 3]!) + reach;
      for (let cx = Math.floor(x0 / this.#size); cx <= Math.floor(x1 / this.#size); cx++) {
        for (let cy = Math.floor(y0 / this.#size); cy <= Math.floor(y1 / this.#size); cy++) {
          const key = `${cx},${cy}`;
          const list = this.#cells.get(key);
          if (list) list.push(i);
          else this.#cells.set(key, [i]);
        }
      }
    }
  }

  /** The distance to the nearest edge if one is within `reach`, else +∞ (a lower bound is never returned). */
  distance(px: number, py: number): number {
    const list = this.#cells.get(`${Math.floor(px / this.#size)},${Math.floor(py / this.#size)}`) ?? [];
    const xy = this.#xy;
    let best = Number.POSITIVE_INFINITY;
    for (const i of list) {
      const d = distanceToSegment(px, py, xy[2 * i]!, xy[2 * i + 1]!, xy[2 * i + 2]!, xy[2 * i + 3]!);
      if (d < best) best = d;
    }
    return best;
  }
}

/**
 * Checks both directions of the Hausdorff bound by dense sampling:
 *  - every dense curve sample is within tolerance of the polyline;
 *  - every polyline vertex lies on the curve, and every edge point is within tolerance of it, measured against a
 *    fine polyline of the curve whose own chord error e_fine = max|P″|/(8N²) (per segment) is added as slack;
 *  - every knot is a vertex, in order.
 * Returns the largest curve → polyline distance divided by the tolerance.
 */
function checkHausdorff(spline: HermiteSpline, xy: number[], closed: boolean, tolerance: number): number {
  const data = dataOf(spline);
  const segments = closed ? data.count : data.count - 1;
  const c = data.coefficients;
  const scale = Math.max(1, ...Array.from(data.points, Math.abs));
  const slack = 1e-9 * tolerance + 1e-13 * scale; // rounding of the evaluations
  // The polyline; a closed one returns to vertex 0.
  const vertices = closed ? [...xy, xy[0]!, xy[1]!] : xy;
  const count = vertices.length / 2;
  let k = 0;
  for (let s = 1; s <= segments; s++) {
    const p = spline.knotPoint(s % data.count);
    while (k < count && !(vertices[2 * k]! === p[0] && vertices[2 * k + 1]! === p[1])) k++;
    expect(k, `knot ${s} is a vertex, in order`).toBeLessThan(count);
  }
  // The fine polyline of the curve.
  const fine: number[] = [];
  let fineError = 0;
  const point = new Float64Array(2);
  for (let s = 0; s < segments; s++) {
    const i = 8 * s;
    const m = Math.max(
      Math.hypot(2 * c[i + 2]!, 2 * c[i + 6]!),
      Math.hypot(2 * c[i + 2]! + 6 * c[i + 3]!, 2 * c[i + 6]! + 6 * c[i + 7]!),
    );
    const n = Math.min(20000, Math.max(64, Math.ceil(Math.sqrt(m / (8 * 0.01 * tolerance)))));
    fineError = Math.max(fineError, m / (8 * n * n));
    const u0 = data.knots[s]!;
    const h = data.knots[s + 1]! - u0;
    for (let j = s === 0 ? 0 : 1; j <= n; j++) {
      spline.point(j === n ? data.knots[s + 1]! : u0 + (h * j) / n, point);
      fine.push(point[0]!, point[1]!);
    }
  }
  const edges = (length: number) => Array.from({ length: length / 2 - 1 }, (_, i) => i);
  const polyline = new EdgeGrid(vertices, edges(vertices.length), tolerance + slack);
  let worst = 0;
  for (let j = 0; j < fine.length; j += 2) {
    const dist =
      count === 1
        ? Math.hypot(fine[j]! - vertices[0]!, fine[j + 1]! - vertices[1]!)
        : polyline.distance(fine[j]!, fine[j + 1]!);
    if (!(dist <= tolerance + slack)) {
      throw new Error(
        `curve sample ${j / 2} (${fine[j]}, ${fine[j + 1]}) is farther than tolerance ${tolerance} from the polyline`,
      );
    }
    worst = Math.max(worst, dist / tolerance);
  }
  const curve = new EdgeGrid(fine, edges(fine.length), tolerance + fineError + slack);
  for (let v = 0; v < count; v++) {
    const vx = vertices[2 * v]!;
    const vy = vertices[2 * v + 1]!;
    const onCurve = curve.distance(vx, vy);
    if (!(onCurve <= fineError + slack))
      throw new Error(`vertex ${v} is ${onCurve} off the curve (fine error ${fineError})`);
    if (v === count - 1) break;
    for (const f of [0.25, 0.5, 0.75]) {
      const dist = curve.distance(vx + f * (vertices[2 * v + 2]! - vx), vy + f * (vertices[2 * v + 3]! - vy));
      if (!(dist <= tolerance + fineError + slack)) {
        throw new Error(`edge ${v} at ${f} is ${dist} from the curve > tolerance ${tolerance}`);
      }
    }
  }
  return worst;
}

/** Random planar splines of the kinds users make: interpolated, free tangents (loops, cusps), closed, non-uniform. */
function randomSpline(r: ReturnType<typeof rng>, kind: number): HermiteSpline {
  const n = r.int(2, 6);
  const points = r.points(n, 2, -10, 10);
  switch (kind % 4) {
    case 0:
      return HermiteSpline.interpolate(points, { method: 'catmull-rom', alpha: 0.5 });
    case 1:
      return new HermiteSpline({
        points,
        inTangents: r.points(n, 2, -40, 40),
        outTangents: r.points(n, 2, -40, 40),
      });
    case 2:
      return HermiteSpline.interpolate(r.points(Math.max(3, n), 2, -10, 10), { method: 'natural', ends: 'closed' });
    default: {
      const knots = [0];
      for (let i = 1; i < n; i++) knots.push(knots[i - 1]! + r.uniform(0.1, 3));
      return new HermiteSpline({ points, tangents: r.points(n, 2, -15, 15), knots });
    }
  }
}

describe('flatten(data, tolerance, sink): Hausdorff distance ≤ tolerance', () => {
  const tolerances = [1e-4, 1e-3, 1e-2, 0.1, 1, 10];
  test.each(tolerances)('random splines at tolerance %s, both directions, dense sampling', (tolerance) => {
    withSeed(SEED, () => {
      const r = rng(SEED + Math.round(-Math.log10(tolerance) * 7919));
      let worst = 0;
      for (let trial = 0; trial < 12; trial++) {
        const spline = randomSpline(r, trial);
        const { xy, calls, sink } = recorder();
        const emitted = flatten(dataOf(spline), tolerance, sink);
        expect(emitted).toBe(xy.length / 2);
        expect(calls[0]).toBe('M');
        expect(calls.at(-1)).toBe(spline.closed ? 'Z' : 'L');
        worst = Math.max(worst, checkHausdorff(spline, xy, spline.closed, tolerance));
      }
      // The greedy steps are tight: the worst sample uses most of the budget (a sanity check of the test itself).
      if (tolerance <= 0.1) expect(worst).toBeGreaterThan(0.5);
    });
  });

  test('at 1e7 and 1e-7 coordinate scales with a proportional tolerance', () => {
    for (const scale of [1e7, 1e-7]) {
      const s = HermiteSpline.interpolate(
        [
          [0, 0],
          [scale, 2 * scale],
          [3 * scale, -scale],
          [4 * scale, 0],
        ],
        { method: 'catmull-rom' },
      );
      const { xy, sink } = recorder();
      flatten(dataOf(s), 1e-3 * scale, sink);
      checkHausdorff(s, xy, false, 1e-3 * scale);
    }
  });
});

describe('flatten point counts', () => {
  // A circle of radius r from 4 Bézier quarter arcs (handle 4/3·tan(π/8)): a polyline with vertices on a circle and
  // deviation ≤ tol needs ≥ π/acos(1 − tol/r) edges; the flattening should be within a few percent of that.
  const circle = bezierCircle;

  test.each([1e-1, 1e-2, 1e-3, 1e-4])(
    'a circle of radius 100 at tolerance %s needs close to the optimal count',
    (tol) => {
      const s = circle(100);
      const { xy, sink } = recorder();
      const n = flatten(dataOf(s), tol, sink);
      const optimal = Math.PI / Math.acos(1 - tol / 100);
      expect(n).toBeGreaterThanOrEqual(Math.floor(optimal) - 1); // the cubic is a near-circle, so this is a sanity check
      expect(n).toBeLessThanOrEqual(1.06 * optimal + 4);
      checkHausdorff(s, xy, true, tol + 100 * 2.8e-4); // the cubic circle is within 2.7e-4·r of the true one
    },
  );

  test('counts scale as tolerance^(−1/2): 100× smaller tolerance, about 10× the points', () => {
    const s = HermiteSpline.interpolate(rng(SEED).points(8, 2, -10, 10), { method: 'catmull-rom', alpha: 0.5 });
    const count = (tol: number) => flatten(dataOf(s), tol, recorder().sink);
    const ratio = count(1e-6) / count(1e-4);
    expect(ratio).toBeGreaterThan(9);
    expect(ratio).toBeLessThan(10.5);
  });

  test('never more than the uniform bound Σ⌈√(max|P″|/(8·tolerance))⌉ + 1', () => {
    const r = rng(SEED + 1);
    for (let trial = 0; trial < 40; trial++) {
      const s = randomSpline(r, trial);
      const data = dataOf(s);
      const tol = 10 ** r.uniform(-4, 1);
      const c = data.coefficients;
      let bound = 1;
      for (let i = 0; i < c.length; i += 8) {
        const m = Math.max(
          Math.hypot(2 * c[i + 2]!, 2 * c[i + 6]!),
          Math.hypot(2 * c[i + 2]! + 6 * c[i + 3]!, 2 * c[i + 6]! + 6 * c[i + 7]!),
        );
        bound += Math.max(1, Math.ceil(Math.sqrt(m / (8 * tol))));
      }
      expect(flatten(data, tol, recorder().sink)).toBeLessThanOrEqual(bound);
    }
  });
});

describe('flatten degenerate cases', () => {
  test('a straight segment with uneven speed is one edge (the normal bound ignores speed changes)', () => {
    const s = new HermiteSpline({
      points: [
        [0, 0],
        [10, 0],
      ],
      tangents: [
        [1, 0],
        [29, 0],
      ],
    });
    const { xy, calls, sink } = recorder();
    expect(flatten(dataOf(s), 1e-6, sink)).toBe(2);
    expect(xy).toEqual([0, 0, 10, 0]);
    expect(calls).toEqual(['M', 'L']);
  });

  test('a straight segment that doubles back is covered, overshoot included', () => {
    // Tangents pointing backwards: the curve overshoots both ends of the chord.
    const s = new HermiteSpline({
      points: [
        [0, 0],
        [1, 0],
      ],
      tangents: [
        [-3, 0],
        [-3, 0],
      ],
    });
    const { xy, sink } = recorder();
    flatten(dataOf(s), 1e-3, sink);
    checkHausdorff(s, xy, false, 1e-3);
    expect(Math.min(...xy.filter((_, i) => i % 2 === 0))).toBeLessThan(-0.2);
  });

  test('zero tangents (cusps) and a zero-length segment', () => {
    const s = new HermiteSpline({
      points: [
        [0, 0],
        [4, 3],
        [4, 3],
        [8, 0],
      ],
      tangents: [
        [0, 0],
        [0, 0],
        [0, 0],
        [0, 0],
      ],
    });
    const { xy, sink } = recorder();
    const n = flatten(dataOf(s), 1e-3, sink);
    expect(n).toBe(xy.length / 2);
    // The zero-length segment adds no vertex: (4, 3) appears once.
    expect(xy.filter((x, i) => i % 2 === 0 && x === 4 && xy[i + 1] === 3)).toHaveLength(1);
    checkHausdorff(s, xy, false, 1e-3);
  });

  test('a closed spline ends with closePath and does not repeat its first vertex', () => {
    const s = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 0],
        [1, 1],
      ],
      { method: 'catmull-rom', ends: 'closed' },
    );
    const { xy, calls, sink } = recorder();
    const n = flatten(dataOf(s), 0.01, sink);
    expect(calls.at(-1)).toBe('Z');
    expect(calls.filter((c) => c === 'Z')).toHaveLength(1);
    expect(n).toBe(xy.length / 2);
    expect([xy.at(-2), xy.at(-1)]).not.toEqual([0, 0]);
    checkHausdorff(s, xy, true, 0.01);
  });

  test('a huge tolerance keeps only the knots', () => {
    const s = HermiteSpline.interpolate(rng(SEED + 2).points(5, 2), { method: 'catmull-rom' });
    const { xy, sink } = recorder();
    expect(flatten(dataOf(s), 1e6, sink)).toBe(5);
    expect(xy).toEqual(Array.from(dataOf(s).points));
  });
});

describe('flatten errors', () => {
  const line = new HermiteSpline({
    points: [
      [0, 0],
      [1, 1],
    ],
    tangents: [
      [1, 1],
      [1, 1],
    ],
  });
  const curve = HermiteSpline.interpolate(
    [
      [0, 0],
      [100, 100],
      [200, 0],
    ],
    { method: 'catmull-rom' },
  );
  test.each([0, -1, Number.NaN, Number.POSITIVE_INFINITY])('tolerance %s is a RangeError', (tol) => {
    expect(() => flatten(dataOf(line), tol, recorder().sink)).toThrow(RangeError);
    expect(() => flatten(dataOf(line), tol, recorder().sink)).toThrow(/tolerance/);
  });
  test('a non-number tolerance is a TypeError', () => {
    expect(() => flatten(dataOf(line), '1' as unknown as number, recorder().sink)).toThrow(TypeError);
  });
  test('3-D and 1-D splines are a RangeError naming the dimension', () => {
    const s3 = splineOf(STRAIGHT_3D);
    expect(() => flatten(dataOf(s3), 0.1, recorder().sink)).toThrow(/dimension 3/);
    const s1 = new HermiteSpline({ points: [[0], [1]], tangents: [[1], [1]] });
    expect(() => flatten(dataOf(s1), 0.1, recorder().sink)).toThrow(/dimension 1/);
  });
  test('a tolerance that could need more than MAX_FLATTEN_POINTS throws before drawing', () => {
    const { calls, sink } = recorder();
    expect(() => flatten(dataOf(curve), 1e-15, sink)).toThrow(/MAX_FLATTEN_POINTS/);
    expect(calls).toEqual([]);
    expect(MAX_FLATTEN_POINTS).toBe(1e7);
  });
  test('a sink without lineTo is a TypeError', () => {
    const bad = { moveTo() {}, closePath() {} } as unknown as PolylineSink;
    expect(() => flatten(dataOf(line), 0.1, bad)).toThrow(/sink.lineTo/);
  });
});
