import { describe, expect, test } from 'vitest';
import { HermiteSpline, TANGENT_METHODS } from '../../src/index.ts';
import { HermitePatch } from '../../src/sweep/patch.ts';
import { HermiteSurface } from '../../src/sweep/surface.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';
import { allFinite, cross, normalAgreement, topology, weldByPosition } from '../support/sweep.ts';

type V3 = number[];
const corners = (f: (i: number, j: number) => V3) => [
  [f(0, 0), f(0, 1)],
  [f(1, 0), f(1, 1)],
];

/** A random bicubic polynomial surface f(u, v) = Σ a_pq u^p v^q (vector coefficients) and its exact derivatives. */
function polynomialSurface(r: ReturnType<typeof rng>) {
  const a = Array.from({ length: 16 }, () => [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)]);
  const fall = (n: number, k: number) => {
    let x = 1;
    for (let i = 0; i < k; i++) x *= n - i;
    return x;
  };
  const d = (u: number, v: number, du: number, dv: number): V3 => {
    const out = [0, 0, 0];
    for (let p = du; p < 4; p++) {
      for (let q = dv; q < 4; q++) {
        const w = fall(p, du) * fall(q, dv) * u ** (p - du) * v ** (q - dv);
        for (let k = 0; k < 3; k++) out[k]! += w * a[4 * p + q]![k]!;
      }
    }
    return out;
  };
  return d;
}

describe('HermitePatch', () => {
  const r = rng(SEED);
  const random = () => [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)];

  test('interpolates its corners, corner tangents and twists exactly', () => {
    withSeed(SEED, () => {
      for (let trial = 0; trial < 20; trial++) {
        const init = {
          points: corners(random),
          uTangents: corners(random),
          vTangents: corners(random),
          twists: corners(random),
        };
        const patch = new HermitePatch(init);
        for (const i of [0, 1]) {
          for (const j of [0, 1]) {
            // The blending functions are exactly 0 or 1 at the corners: equality, bit for bit.
            expect(Array.from(patch.point(i, j))).toEqual(init.points[i]![j]);
            expect(Array.from(patch.derivative(i, j, 1, 0))).toEqual(init.uTangents[i]![j]);
            expect(Array.from(patch.derivative(i, j, 0, 1))).toEqual(init.vTangents[i]![j]);
            expect(Array.from(patch.derivative(i, j, 1, 1))).toEqual(init.twists[i]![j]);
          }
        }
      }
    });
  });

  test('reproduces any bicubic polynomial, with all its partial derivatives (exact oracle)', () => {
    withSeed(SEED, () => {
      for (let trial = 0; trial < 10; trial++) {
        const f = polynomialSurface(r);
        const patch = new HermitePatch({
          points: corners((i, j) => f(i, j, 0, 0)),
          uTangents: corners((i, j) => f(i, j, 1, 0)),
          vTangents: corners((i, j) => f(i, j, 0, 1)),
          twists: corners((i, j) => f(i, j, 1, 1)),
        });
        for (let k = 0; k < 10; k++) {
          const u = r.uniform(-0.2, 1.2);
          const v = r.uniform(-0.2, 1.2);
          for (let du = 0; du <= 4; du++) {
            for (let dv = 0; dv <= 4; dv++) {
              // Coefficients ≤ 1 and |u|, |v| ≤ 1.2: values ≤ ~50·6², so 1e-12 absolute is ~1000 ulps of headroom.
              assertVectorClose(patch.derivative(u, v, du, dv), f(u, v, du, dv), { abs: 1e-12 }, `∂(${du},${dv})`);
            }
          }
        }
      }
    });
  });

  test('equals the matrix form U·M·G·Mᵀ·Vᵀ', () => {
    const M = [
      [2, -2, 1, 1],
      [-3, 3, -2, -1],
      [0, 0, 1, 0],
      [1, 0, 0, 0],
    ];
    const patch = new HermitePatch({
      points: corners(random),
      uTangents: corners(random),
      vTangents: corners(random),
      twists: corners(random),
    });
    const g = patch.geometry();
    for (let k = 0; k < 10; k++) {
      const [u, v] = [r.next(), r.next()];
      const U = [u ** 3, u ** 2, u, 1];
      const V = [v ** 3, v ** 2, v, 1];
      const UM = [0, 1, 2, 3].map((c) => U.reduce((s, x, i) => s + x * M[i]![c]!, 0));
      const VM = [0, 1, 2, 3].map((c) => V.reduce((s, x, i) => s + x * M[i]![c]!, 0));
      const expected = [0, 1, 2].map((c) => {
        let s = 0;
        for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) s += UM[i]! * g[(4 * i + j) * 3 + c]! * VM[j]!;
        return s;
      });
      assertVectorClose(patch.point(u, v), expected, { abs: 1e-14 }, 'S(u, v)');
    }
  });

  test('normal is the unit S_u × S_v; a collapsed edge gives the interior limit; a point patch gives 0', () => {
    const patch = new HermitePatch({
      points: corners(random),
      uTangents: corners(random),
      vTangents: corners(random),
    });
    const n = patch.normal(0.3, 0.6);
    const c = cross(patch.derivative(0.3, 0.6, 1, 0), 0, patch.derivative(0.3, 0.6, 0, 1), 0);
    const len = Math.hypot(...c);
    assertVectorClose(
      n,
      c.map((x) => x / len),
      { abs: 1e-15 },
      'normal',
    );
    // The edge v = 0 collapsed to the apex (0, 0, 1) (a triangular patch): S_u = 0 along it.
    const apex = [0, 0, 1];
    const cone = new HermitePatch({
      points: [
        [apex, [1, 0, 0]],
        [apex, [0, 1, 0]],
      ],
      uTangents: [
        [
          [0, 0, 0],
          [-1, 1, 0],
        ],
        [
          [0, 0, 0],
          [-1, 1, 0],
        ],
      ],
      vTangents: [
        [
          [1, 0, -1],
          [1, 0, -1],
        ],
        [
          [0, 1, -1],
          [0, 1, -1],
        ],
      ],
    });
    for (const u of [0, 0.5, 1]) {
      const limit = cone.normal(u, 0);
      const near = cone.normal(u, 1e-7);
      expect(Array.from(limit).every(Number.isFinite)).toBe(true);
      // The normal just inside converges to the edge limit linearly in the offset (1e-7 → ~1e-6 allowing u = 1).
      assertVectorClose(limit, near, { abs: 1e-5 }, `collapsed edge normal at u = ${u}`);
      assertClose(Math.hypot(...limit), 1, { abs: 1e-15 }, '|n|');
    }
    const zero = [0, 0, 0];
    const point = new HermitePatch({
      points: corners(() => [1, 2, 3]),
      uTangents: corners(() => zero),
      vTangents: corners(() => zero),
    });
    expect(Array.from(point.normal(0.5, 0.5))).toEqual([0, 0, 0]);
  });

  test('tessellate: (nu + 1)(nv + 1) vertices, counter-clockwise about S_u × S_v, uvs (u, v)', () => {
    const patch = new HermitePatch({
      points: [
        [
          [0, 0, 0],
          [0, 1, 0],
        ],
        [
          [1, 0, 0.5],
          [1, 1, 0],
        ],
      ],
      uTangents: corners(() => [1, 0, 0]),
      vTangents: corners(() => [0, 1, 0.3]),
      twists: corners(() => [0, 0, 0.4]),
    });
    const mesh = patch.tessellate(16, 10);
    expect(mesh.positions.length / 3).toBe(17 * 11);
    expect(mesh.indices.length / 3).toBe(2 * 16 * 10);
    // Face normals against vertex normals: a cell spans < 15° of turning of the normal here (cos > 0.95).
    expect(normalAgreement(mesh).minCosine).toBeGreaterThan(0.95);
    const last = mesh.uvs.length;
    expect(Array.from(mesh.uvs.subarray(last - 2))).toEqual([1, 1]);
    const t = topology(mesh);
    expect(t.misoriented).toBe(0);
    expect(t.euler).toBe(1); // a disc
  });
});

describe('HermiteSurface', () => {
  const r = rng(SEED ^ 0xbeef);
  const grid = (m: number, n: number, f: (i: number, j: number) => V3) =>
    Array.from({ length: m }, (_, i) => Array.from({ length: n }, (_, j) => f(i, j)));

  test('interpolates the grid exactly at every pair of knots, for every tangent rule', () => {
    withSeed(SEED ^ 0xbeef, () => {
      const pts = grid(6, 5, () => [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)]);
      const uKnots = [0, 0.5, 1.7, 2, 3.1, 4];
      for (const method of TANGENT_METHODS) {
        const s = HermiteSurface.interpolate(pts, { method, u: { knots: uKnots } });
        for (let i = 0; i < 6; i++) {
          for (let j = 0; j < 5; j++) expect(Array.from(s.point(uKnots[i]!, j))).toEqual(pts[i]![j]);
        }
      }
    });
  });

  test('reproduces a bilinear function f = a + b·u + c·v + d·u·v with every rule (tangents and twists exact)', () => {
    const [a, b, c, d] = [0, 1, 2, 3].map(() => [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)]);
    const f = (u: number, v: number) => [0, 1, 2].map((k) => a![k]! + b![k]! * u + c![k]! * v + d![k]! * u * v);
    const uKnots = [0, 1, 1.5, 3];
    const vKnots = [0, 2, 2.5];
    const pts = grid(4, 3, (i, j) => f(uKnots[i]!, vKnots[j]!));
    for (const method of TANGENT_METHODS) {
      const s = HermiteSurface.interpolate(pts, { method, u: { knots: uKnots }, v: { knots: vKnots } });
      for (let k = 0; k < 20; k++) {
        const u = r.uniform(0, 3);
        const v = r.uniform(0, 2.5);
        // Linear data gives exact tangents for every rule; values ≤ ~10, rounding ≤ 1e-14.
        assertVectorClose(s.point(u, v), f(u, v), { abs: 1e-13 }, `${method} S(${u}, ${v})`);
        assertVectorClose(s.derivative(u, v, 1, 1), d!, { abs: 1e-12 }, `${method} twist`);
      }
    }
  });

  test('iso-curves on knot lines are the library splines through the rows and columns', () => {
    const pts = grid(5, 4, () => [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)]);
    const uKnots = [0, 1, 2.5, 3, 4];
    for (const method of ['natural', 'catmull-rom', 'monotone'] as const) {
      const s = HermiteSurface.interpolate(pts, { method, u: { knots: uKnots } });
      for (let j = 0; j < 4; j++) {
        const column = HermiteSpline.interpolate(
          pts.map((row) => row[j]!),
          { method, knots: uKnots },
        );
        for (const u of [0.3, 1.9, 2.7, 3.99]) {
          assertVectorClose(s.point(u, j), column.point(u), { abs: 1e-14 }, `${method} column ${j} at u = ${u}`);
          assertVectorClose(s.derivative(u, j, 1, 0), column.derivative(u), { abs: 1e-13 }, `${method} ∂u`);
        }
      }
    }
  });

  test("'natural' gives a C2 surface (de Boor's bicubic spline): second derivatives agree across knot lines", () => {
    const pts = grid(5, 5, () => [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)]);
    const s = HermiteSurface.interpolate(pts, { method: 'natural' });
    for (const v of [0.3, 1.5, 3.2]) {
      for (const [du, dv] of [
        [1, 0],
        [2, 0],
        [1, 1],
        [0, 2],
      ] as const) {
        // Left limit by the patch ending at u = 2 (evaluated at s = 1), right by the one starting there.
        const left = s.patch(1, Math.floor(v)).derivative(1, v - Math.floor(v), du, dv);
        const right = s.patch(2, Math.floor(v)).derivative(0, v - Math.floor(v), du, dv);
        // Knots are 0, 1, …: local and global derivatives coincide. Solve residuals ≈ 1e-15, values ≤ ~20.
        assertVectorClose(left, right, { abs: 1e-12 }, `∂(${du},${dv}) across u = 2 at v = ${v}`);
      }
    }
  });

  test('closed directions wrap; a torus grid tessellates to a closed mesh (V − E + F = 0)', () => {
    const m = 8;
    const n = 6;
    const pts = grid(m, n, (i, j) => {
      const a = (2 * Math.PI * i) / m;
      const b = (2 * Math.PI * j) / n;
      return [(2 + Math.cos(b)) * Math.cos(a), (2 + Math.cos(b)) * Math.sin(a), Math.sin(b)];
    });
    const s = HermiteSurface.interpolate(pts, { u: { closed: true }, v: { closed: true } });
    const [u0, uN, v0, vN] = s.domain;
    expect([u0, uN, v0, vN]).toEqual([0, m, 0, n]);
    assertVectorClose(s.point(m + 0.25, 1), s.point(0.25, 1), { abs: 1e-14 }, 'wraps in u');
    const welded = s.tessellate(24, 18, { weld: true });
    const t = topology(welded);
    expect([t.euler, t.badEdges, t.misoriented]).toEqual([0, 0, 0]);
    const split = s.tessellate(24, 18);
    const ts = topology(split, weldByPosition(split));
    expect([ts.euler, ts.badEdges, ts.misoriented]).toEqual([0, 0, 0]);
    expect(allFinite(split)).toBe(true);
    // Outward normals: away from the tube's core circle.
    for (let i = 0; i < split.positions.length; i += 3) {
      const [x, y, z] = [split.positions[i]!, split.positions[i + 1]!, split.positions[i + 2]!];
      const rr = Math.hypot(x, y);
      const core = [(2 * x) / rr, (2 * y) / rr, 0];
      const out = [x - core[0]!, y - core[1]!, z];
      const dotp = out[0]! * split.normals[i]! + out[1]! * split.normals[i + 1]! + out[2]! * split.normals[i + 2]!;
      expect(dotp).toBeGreaterThan(0);
    }
  });

  test('bad input names the index and the option', () => {
    expect(() => HermiteSurface.interpolate([[[0, 0, 0]]])).toThrow(/at least 2 rows/);
    expect(() =>
      HermiteSurface.interpolate([
        [
          [0, 0, 0],
          [1, 0, 0],
        ],
        [[0, 1, 0]],
      ]),
    ).toThrow(/grid\[1\] has 1 points, expected 2/);
    const ok = [
      [
        [0, 0, 0],
        [1, 0, 0],
      ],
      [
        [0, 1, 0],
        [1, 1, Number.NaN],
      ],
    ];
    expect(() => HermiteSurface.interpolate(ok)).toThrow(/grid\[1\]\[1\]\[2\] must be a finite number, got NaN/);
    const fine = ok.map((row) => row.map((p) => p.map((x) => (Number.isNaN(x) ? 0 : x))));
    expect(() => HermiteSurface.interpolate(fine, { u: { alpha: 0.5 } as object })).toThrow(
      /options.u.alpha is not a known option/,
    );
    expect(() => HermiteSurface.interpolate(fine, { u: { knots: [0, 0] } })).toThrow(/strictly increasing/);
    expect(() => new HermitePatch({ points: [[[0]]] } as never)).toThrow(
      /points must be a 2×2 array of vectors \(\[i\]\[j\]\), got 1 rows/,
    );
  });
});
