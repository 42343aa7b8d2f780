/**
 * An independent oracle for curve–curve intersections, for the tests and the bench (which loads this file through
 * esbuild). It shares no code with the library: it works on plain cubic Bézier control points (d coordinates each,
 * 4·d numbers per segment) and uses plain recursive subdivision (de Casteljau halving of both curves, boxes of the
 * control points), down to boxes below `tiny`, then Newton's method on a(s) = b(t) from the box centre, accepted only
 * when it converges inside the box (widened by its width). Roots found twice (neighbouring boxes, or both sides of a
 * knot) are merged when they are the same place on both curves. Transversal crossings only: a touch (singular
 * Jacobian) may be missed, so random tests use generic curves. Cost O(n·m) box tests plus the subdivision.
 * No imports, so that the bench can load it on its own.
 */

/** One root: segment indices and local parameters on each curve, and the point. */
export interface OracleRoot {
  segA: number;
  tA: number;
  segB: number;
  tB: number;
  point: number[];
}

function bezierPoint(c: Float64Array, o: number, d: number, t: number, out: number[]): void {
  const s = 1 - t;
  const b0 = s * s * s;
  const b1 = 3 * s * s * t;
  const b2 = 3 * s * t * t;
  const b3 = t * t * t;
  for (let k = 0; k < d; k++) {
    out[k] = b0 * c[o + k]! + b1 * c[o + d + k]! + b2 * c[o + 2 * d + k]! + b3 * c[o + 3 * d + k]!;
  }
}

function bezierDerivative(c: Float64Array, o: number, d: number, t: number, out: number[]): void {
  const s = 1 - t;
  for (let k = 0; k < d; k++) {
    const p0 = c[o + k]!;
    const p1 = c[o + d + k]!;
    const p2 = c[o + 2 * d + k]!;
    const p3 = c[o + 3 * d + k]!;
    out[k] = 3 * (s * s * (p1 - p0) + 2 * s * t * (p2 - p1) + t * t * (p3 - p2));
  }
}

/** Halves the Bézier (4·d numbers) at ½: the two halves. */
function halve(p: number[], d: number): [number[], number[]] {
  const l: number[] = new Array(4 * d);
  const r: number[] = new Array(4 * d);
  for (let k = 0; k < d; k++) {
    const a = p[k]!;
    const b = p[d + k]!;
    const c = p[2 * d + k]!;
    const e = p[3 * d + k]!;
    const ab = (a + b) / 2;
    const bc = (b + c) / 2;
    const ce = (c + e) / 2;
    const abc = (ab + bc) / 2;
    const bce = (bc + ce) / 2;
    const m = (abc + bce) / 2;
    l[k] = a;
    l[d + k] = ab;
    l[2 * d + k] = abc;
    l[3 * d + k] = m;
    r[k] = m;
    r[d + k] = bce;
    r[2 * d + k] = ce;
    r[3 * d + k] = e;
  }
  return [l, r];
}

function box(p: number[], d: number): { lo: number[]; hi: number[]; size: number } {
  const lo: number[] = [];
  const hi: number[] = [];
  let size = 0;
  for (let k = 0; k < d; k++) {
    lo[k] = Math.min(p[k]!, p[d + k]!, p[2 * d + k]!, p[3 * d + k]!);
    hi[k] = Math.max(p[k]!, p[d + k]!, p[2 * d + k]!, p[3 * d + k]!);
    size = Math.max(size, hi[k]! - lo[k]!);
  }
  return { lo, hi, size };
}

/**
 * The transversal intersections of two chains of cubic Béziers (`a`, `b`: 4·d numbers per segment), to about 1e-14
 * relative, sorted by segA + tA. `tiny` is the box size (absolute) at which Newton takes over; `skip(i, j)` leaves a
 * pair of segments out (for a chain against itself: i ≥ j, which includes the identical pairs i = j).
 */
export function oracleIntersections(
  a: Float64Array,
  b: Float64Array,
  d: number,
  tiny: number,
  skip?: (i: number, j: number) => boolean,
): OracleRoot[] {
  const na = a.length / (4 * d);
  const nb = b.length / (4 * d);
  const roots: OracleRoot[] = [];
  const pa: number[] = [];
  const pb: number[] = [];
  const va: number[] = [];
  const vb: number[] = [];
  let scale = 0;
  for (const x of a) scale = Math.max(scale, Math.abs(x));
  for (const x of b) scale = Math.max(scale, Math.abs(x));
  const pad = 1e-13 * scale;
  const newton = (i: number, s: number, j: number, t: number, ws: number, wt: number, s0: number, t0: number) => {
    let x = s;
    let y = t;
    for (let it = 0; it < 30; it++) {
      bezierPoint(a, 4 * d * i, d, x, pa);
      bezierPoint(b, 4 * d * j, d, y, pb);
      bezierDerivative(a, 4 * d * i, d, x, va);
      bezierDerivative(b, 4 * d * j, d, y, vb);
      // Least squares for d > 2: (JᵀJ) δ = −Jᵀ F, J = [a′, −b′].
      let aa = 0;
      let ab = 0;
      let bb = 0;
      let fa = 0;
      let fb = 0;
      for (let k = 0; k < d; k++) {
        const f = pa[k]! - pb[k]!;
        aa += va[k]! * va[k]!;
        ab -= va[k]! * vb[k]!;
        bb += vb[k]! * vb[k]!;
        fa += va[k]! * f;
        fb -= vb[k]! * f;
      }
      const det = aa * bb - ab * ab;
      if (!(Math.abs(det) > 0)) return;
      const dx = (bb * fa - ab * fb) / det;
      const dy = (aa * fb - ab * fa) / det;
      x -= dx;
      y -= dy;
      if (Math.abs(dx) < 1e-16 && Math.abs(dy) < 1e-16) break;
    }
    if (!(x >= s0 - ws && x <= s0 + 2 * ws && y >= t0 - wt && y <= t0 + 2 * wt)) return;
    if (x < 0 || x > 1 || y < 0 || y > 1) return;
    bezierPoint(a, 4 * d * i, d, x, pa);
    bezierPoint(b, 4 * d * j, d, y, pb);
    let gap = 0;
    for (let k = 0; k < d; k++) gap = Math.max(gap, Math.abs(pa[k]! - pb[k]!));
    if (gap > 1e-12 * Math.max(scale, 1e-300)) return;
    roots.push({ segA: i, tA: x, segB: j, tB: y, point: pa.slice(0, d) });
  };
  const recurse = (
    i: number,
    p: number[],
    s0: number,
    ws: number,
    j: number,
    q: number[],
    t0: number,
    wt: number,
    depth: number,
  ) => {
    const bp = box(p, d);
    const bq = box(q, d);
    for (let k = 0; k < d; k++) if (bp.lo[k]! > bq.hi[k]! + pad || bq.lo[k]! > bp.hi[k]! + pad) return;
    if ((bp.size < tiny && bq.size < tiny) || depth > 60) {
      newton(i, s0 + ws / 2, j, t0 + wt / 2, ws, wt, s0, t0);
      return;
    }
    const [p0, p1] = halve(p, d);
    const [q0, q1] = halve(q, d);
    recurse(i, p0, s0, ws / 2, j, q0, t0, wt / 2, depth + 1);
    recurse(i, p0, s0, ws / 2, j, q1, t0 + wt / 2, wt / 2, depth + 1);
    recurse(i, p1, s0 + ws / 2, ws / 2, j, q0, t0, wt / 2, depth + 1);
    recurse(i, p1, s0 + ws / 2, ws / 2, j, q1, t0 + wt / 2, wt / 2, depth + 1);
  };
  for (let i = 0; i < na; i++) {
    const p = Array.from(a.subarray(4 * d * i, 4 * d * (i + 1)));
    for (let j = 0; j < nb; j++) {
      if (skip?.(i, j)) continue;
      const q = Array.from(b.subarray(4 * d * j, 4 * d * (j + 1)));
      recurse(i, p, 0, 1, j, q, 0, 1, 0);
    }
  }
  // Merge duplicates: the same place on both curves (global parameters within 1e-7, points within 1e-9 relative).
  roots.sort((x, y) => x.segA + x.tA - (y.segA + y.tA));
  const kept: OracleRoot[] = [];
  for (const r of roots) {
    let same = false;
    for (let m = kept.length - 1; m >= 0 && !same; m--) {
      const k = kept[m]!;
      if (r.segA + r.tA - (k.segA + k.tA) >= 1e-7) break;
      same =
        Math.abs(k.segB + k.tB - (r.segB + r.tB)) < 1e-7 &&
        Math.abs(k.segB + k.tB - (r.segB + r.tB)) < 1e-7 &&
        k.point.every((x, c) => Math.abs(x - r.point[c]!) <= 1e-9 * scale);
    }
    if (!same) kept.push(r);
  }
  return kept;
}
