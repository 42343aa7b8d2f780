/**
 * `ends: 'reflect'` and `ends: 'duplicate'` (issue 15 item 5) against the peers that use them, on the same points:
 * three.js `CatmullRomCurve3` reflects a phantom point p₋₁ = 2p₀ − p₁ at each end; d3-shape `curveCatmullRom` and
 * paper.js `Path#smooth({ type: 'catmull-rom' })` duplicate the end points.
 */
import { createRequire } from 'node:module';
// @ts-expect-error d3-shape ships no types (no @types/d3-shape in the devDependencies)
import { curveCatmullRom, line } from 'd3-shape';
import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { assertClose } from '../support/assert.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

const require = createRequire(import.meta.url);
// three's package types do not declare the curve classes here; its CommonJS build is the same code.
const { CatmullRomCurve3, Vector3 } = require('three');

/** Random points with consecutive distances in [0.3, 3] (three.js and d3 treat distances^α below 1e-4 specially). */
function walk(r: Rng, n: number, d: number): number[][] {
  const pts = [Array.from({ length: d }, () => r.uniform(-2, 2))];
  while (pts.length < n) {
    const step = Array.from({ length: d }, () => r.uniform(-1, 1));
    const len = Math.hypot(...step);
    if (len < 0.1) continue;
    const s = r.uniform(0.3, 3) / len;
    pts.push(pts[pts.length - 1]!.map((x, k) => x + s * step[k]!));
  }
  return pts;
}

const cubic = (b: number[], w: number) =>
  (1 - w) ** 3 * b[0]! + 3 * (1 - w) ** 2 * w * b[1]! + 3 * (1 - w) * w * w * b[2]! + w ** 3 * b[3]!;

/** Ours at local t = w of segment i. */
function ours(s: HermiteSpline, i: number, w: number): Float64Array {
  const k = s.knots;
  return s.point(k[i]! + w * (k[i + 1]! - k[i]!));
}

// Both sides evaluate the same cubic per segment in different forms (Hermite/power vs Bézier or three's Hermite
// polynomial with its own tangent formula): rounding of a few ulps of the coordinates (≤ 30) and the knot sums; 1e-12.
const TOL = { abs: 1e-12 };

describe("ends: 'reflect' equals three.js CatmullRomCurve3 (phantom points 2p₀ − p₁)", () => {
  test.each([
    ['centripetal', 0.5],
    ['chordal', 1],
    ['catmullrom', 0],
  ] as const)('%s (alpha %s), every segment', (type, alpha) =>
    withSeed(SEED + 11, () => {
      const r = rng(SEED + 11);
      for (let run = 0; run < 10; run++) {
        const n = r.int(2, 8);
        const pts = walk(r, n, 3);
        const curve = new CatmullRomCurve3(
          pts.map(([x, y, z]: number[]) => new Vector3(x, y, z)),
          false,
          type,
          0.5,
        );
        const s = HermiteSpline.interpolate(pts, { method: 'catmull-rom', alpha, ends: 'reflect' });
        for (let i = 0; i < n - 1; i++) {
          for (const w of [0, 0.125, 0.5, 0.8, 1]) {
            const p = curve.getPoint((i + w) / (n - 1));
            const q = ours(s, i, w);
            const at = `run ${run}, segment ${i}, w ${w}`;
            assertClose(q[0]!, p.x, TOL, `x ${at}`);
            assertClose(q[1]!, p.y, TOL, `y ${at}`);
            assertClose(q[2]!, p.z, TOL, `z ${at}`);
          }
        }
      }
    }),
  );
});

/** d3's path commands through a recording context: the Bézier control points of each segment. */
function d3Beziers(pts: number[][], alpha: number): number[][] {
  const out: number[][] = [];
  let last = [0, 0];
  const context = {
    moveTo: (x: number, y: number) => {
      last = [x, y];
    },
    lineTo: (x: number, y: number) => {
      out.push([
        last[0]!,
        last[1]!,
        (2 * last[0]! + x) / 3,
        (2 * last[1]! + y) / 3,
        (last[0]! + 2 * x) / 3,
        (last[1]! + 2 * y) / 3,
        x,
        y,
      ]);
      last = [x, y];
    },
    bezierCurveTo: (x1: number, y1: number, x2: number, y2: number, x: number, y: number) => {
      out.push([last[0]!, last[1]!, x1, y1, x2, y2, x, y]);
      last = [x, y];
    },
    closePath: () => {},
  };
  line()
    .curve(curveCatmullRom.alpha(alpha))
    .context(context as never)(pts as [number, number][]);
  return out;
}

/** paper's handles after smooth({ type: 'catmull-rom', factor }): the Bézier control points of each segment. */
function paperBeziers(pts: number[][], factor: number): number[][] {
  const paper = require('paper/dist/paper-core.js');
  paper.setup(new paper.Size(1, 1));
  const path = new paper.Path({ segments: pts, insert: false });
  path.smooth({ type: 'catmull-rom', factor });
  return path.curves.map((c: { points: { x: number; y: number }[] }) => c.points.flatMap((p) => [p.x, p.y]));
}

describe("ends: 'duplicate' equals d3-shape curveCatmullRom and paper.js smooth('catmull-rom') (end points doubled)", () => {
  const cases = [
    ['d3 curveCatmullRom.alpha(0.5)', 0.5, d3Beziers],
    ['d3 curveCatmullRom.alpha(1)', 1, d3Beziers],
    ['paper smooth catmull-rom factor 0.5', 0.5, paperBeziers],
    ['paper smooth catmull-rom factor 1', 1, paperBeziers],
    ['paper smooth catmull-rom factor 0', 0, paperBeziers],
  ] as const;
  test.each(cases)('%s, every segment', (_name, alpha, peer) =>
    withSeed(SEED + 12, () => {
      const r = rng(SEED + 12);
      for (let run = 0; run < 10; run++) {
        const n = r.int(2, 8);
        const pts = walk(r, n, 2);
        const beziers = peer(pts, alpha);
        expect(beziers.length).toBe(n - 1);
        const s = HermiteSpline.interpolate(pts, { method: 'catmull-rom', alpha, ends: 'duplicate' });
        if (n === 2 && peer === d3Beziers) {
          // d3 draws two points as lineTo, the chord at uniform speed; ours (as paper) has zero end tangents there,
          // so the same straight segment, eased: compare the geometry (distance from the chord).
          const [a, b] = pts as [number[], number[]];
          for (const w of [0.125, 0.5, 0.8]) {
            const q = ours(s, 0, w);
            const cross = (b[0]! - a[0]!) * (q[1]! - a[1]!) - (b[1]! - a[1]!) * (q[0]! - a[0]!);
            assertClose(cross, 0, TOL, `on the chord, run ${run}`);
          }
          continue;
        }
        for (let i = 0; i < n - 1; i++) {
          const b = beziers[i]!;
          for (const w of [0, 0.125, 0.5, 0.8, 1]) {
            const q = ours(s, i, w);
            const at = `run ${run}, segment ${i}, w ${w}`;
            assertClose(q[0]!, cubic([b[0]!, b[2]!, b[4]!, b[6]!], w), TOL, `x ${at}`);
            assertClose(q[1]!, cubic([b[1]!, b[3]!, b[5]!, b[7]!], w), TOL, `y ${at}`);
          }
        }
      }
    }),
  );

  test("the end tangents: 'reflect' gives the chord velocity, 'duplicate' zero (alpha > 0) or half of it (alpha 0)", () => {
    const pts = [
      [0, 0],
      [4, 3],
      [5, 7],
    ];
    const reflect = HermiteSpline.interpolate(pts, { method: 'catmull-rom', alpha: 0.5, ends: 'reflect' });
    const h0 = Math.sqrt(5);
    expect(Array.from(reflect.outTangent(0))).toEqual([4 / h0, 3 / h0]);
    const dup = HermiteSpline.interpolate(pts, { method: 'catmull-rom', alpha: 0.5, ends: 'duplicate' });
    expect(Array.from(dup.outTangent(0))).toEqual([0, 0]);
    expect(Array.from(dup.inTangent(2))).toEqual([0, 0]);
    const uniform = HermiteSpline.interpolate(pts, { method: 'catmull-rom', ends: 'duplicate' });
    expect(Array.from(uniform.outTangent(0))).toEqual([2, 1.5]);
  });

  test('the phantom ends are for the three-point rules only', () => {
    expect(() => HermiteSpline.interpolate([[0], [1], [3]], { method: 'natural', ends: 'reflect' })).toThrow(
      /options\.ends = "reflect" is not supported by method 'natural'/,
    );
    expect(() => HermiteSpline.interpolate([[0], [1], [3]], { method: 'monotone', ends: 'duplicate' })).toThrow(
      /options\.ends = "duplicate" is not supported by method 'monotone'/,
    );
  });
});
