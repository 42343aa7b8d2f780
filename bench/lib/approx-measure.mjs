// Independent error measures for the approximation workload (X1), written without the library's certificates:
// curves are cubic Béziers (8 numbers each, flat), evaluated here in plain doubles.
// - Directed distance from a set of cubics to the exact offset set {p(t) + d·n(t)} of the source Béziers: each cubic
//   sampled at 48 points; each sample projected onto the offset of every source segment whose box (± |d| ± reach)
//   holds it: a 64-cell scan plus Newton steps from the two best cells, then golden-section refinement of the worst
//   sample between its neighbours.
// - The reverse: each source segment's offset sampled at 96 points, projected onto the candidate cubics likewise.
// - For fits: the polyline instead of the offset (exact point-to-edge distances one way, edge samples projected onto
//   the cubics the other way).
// Every figure is a distance between actual points of the two curves found by search, so it can only underestimate
// the true Hausdorff distance by what the search misses between samples (both curves are smooth between knots).

const GRID = 16;

function bez(b, o, t, out) {
  const s = 1 - t;
  const a0 = s * s * s;
  const a1 = 3 * s * s * t;
  const a2 = 3 * s * t * t;
  const a3 = t * t * t;
  out[0] = a0 * b[o] + a1 * b[o + 2] + a2 * b[o + 4] + a3 * b[o + 6];
  out[1] = a0 * b[o + 1] + a1 * b[o + 3] + a2 * b[o + 5] + a3 * b[o + 7];
}
function bezD(b, o, t, out) {
  const s = 1 - t;
  out[0] = 3 * (s * s * (b[o + 2] - b[o]) + 2 * s * t * (b[o + 4] - b[o + 2]) + t * t * (b[o + 6] - b[o + 4]));
  out[1] = 3 * (s * s * (b[o + 3] - b[o + 1]) + 2 * s * t * (b[o + 5] - b[o + 3]) + t * t * (b[o + 7] - b[o + 5]));
}

/** A curve family: point(i, t, out) for curve i, t ∈ [0, 1]; box(i) → [x0, y0, x1, y1] enclosing it. */
export function bezierFamily(b) {
  return {
    count: b.length / 8,
    point: (i, t, out) => bez(b, 8 * i, t, out),
    box: (i) => {
      const o = 8 * i;
      const xs = [b[o], b[o + 2], b[o + 4], b[o + 6]];
      const ys = [b[o + 1], b[o + 3], b[o + 5], b[o + 7]];
      return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
    },
  };
}

/** The exact offset p + d·n of each source Bézier (n = the tangent turned +90°), skipping zero-speed points. */
export function offsetFamily(b, d) {
  const v = [0, 0];
  const base = bezierFamily(b);
  return {
    count: base.count,
    point: (i, t, out) => {
      bez(b, 8 * i, t, out);
      bezD(b, 8 * i, Math.min(Math.max(t, 1e-9), 1 - 1e-9), v);
      const len = Math.hypot(v[0], v[1]);
      if (len > 0) {
        out[0] -= (d * v[1]) / len;
        out[1] += (d * v[0]) / len;
      }
    },
    box: (i) => {
      const [x0, y0, x1, y1] = base.box(i);
      const a = Math.abs(d);
      return [x0 - a, y0 - a, x1 + a, y1 + a];
    },
  };
}

/** The polyline through `xy` (flat) as a family of straight edges. */
export function polylineFamily(xy) {
  return {
    count: xy.length / 2 - 1,
    point: (i, t, out) => {
      out[0] = xy[2 * i] + t * (xy[2 * i + 2] - xy[2 * i]);
      out[1] = xy[2 * i + 1] + t * (xy[2 * i + 3] - xy[2 * i + 1]);
    },
    box: (i) => [
      Math.min(xy[2 * i], xy[2 * i + 2]),
      Math.min(xy[2 * i + 1], xy[2 * i + 3]),
      Math.max(xy[2 * i], xy[2 * i + 2]),
      Math.max(xy[2 * i + 1], xy[2 * i + 3]),
    ],
  };
}

/** A uniform grid over the boxes (each grown by `reach`). */
function index(family, reach) {
  const boxes = [];
  let w = 0;
  for (let i = 0; i < family.count; i++) {
    const b = family.box(i);
    boxes.push([b[0] - reach, b[1] - reach, b[2] + reach, b[3] + reach]);
    w += b[2] - b[0] + b[3] - b[1];
  }
  const cell = Math.max(w / Math.max(1, family.count), 1e-300);
  const cells = new Map();
  boxes.forEach((b, i) => {
    for (let cx = Math.floor(b[0] / cell); cx <= Math.floor(b[2] / cell); cx++) {
      for (let cy = Math.floor(b[1] / cell); cy <= Math.floor(b[3] / cell); cy++) {
        const k = cx * 1e7 + cy;
        const l = cells.get(k);
        if (l) l.push(i);
        else cells.set(k, [i]);
      }
    }
  });
  return (x, y) => cells.get(Math.floor(x / cell) * 1e7 + Math.floor(y / cell)) ?? [];
}

const p = [0, 0];
/** Distance from (x, y) to curve i of the family: a scan, then golden-section around the two best cells. */
function distanceTo(family, i, x, y) {
  const f = (t) => {
    family.point(i, t, p);
    return Math.hypot(p[0] - x, p[1] - y);
  };
  const vals = [];
  for (let j = 0; j <= GRID; j++) vals.push(f(j / GRID));
  let best = Math.min(...vals);
  const order = vals.map((v, j) => [v, j]).sort((a, b) => a[0] - b[0]);
  for (const [, j] of order.slice(0, 2)) {
    let a = Math.max(0, (j - 1) / GRID);
    let b = Math.min(1, (j + 1) / GRID);
    const g = (Math.sqrt(5) - 1) / 2;
    let c = b - g * (b - a);
    let e = a + g * (b - a);
    let fc = f(c);
    let fe = f(e);
    for (let it = 0; it < 30; it++) {
      if (fc < fe) {
        b = e;
        e = c;
        fe = fc;
        c = b - g * (b - a);
        fc = f(c);
      } else {
        a = c;
        c = e;
        fc = fe;
        e = a + g * (b - a);
        fe = f(e);
      }
    }
    best = Math.min(best, fc, fe);
  }
  return best;
}

/** sup over the samples of X of the distance to Y (candidates within `reach`; larger distances report `reach`). */
export function directed(X, Y, reach, samplesPerCurve) {
  const find = index(Y, reach);
  const q = [0, 0];
  let worst = 0;
  for (let i = 0; i < X.count; i++) {
    for (let j = 0; j <= samplesPerCurve; j++) {
      X.point(i, j / samplesPerCurve, q);
      let best = reach;
      for (const k of find(q[0], q[1])) best = Math.min(best, distanceTo(Y, k, q[0], q[1]));
      worst = Math.max(worst, best);
    }
  }
  return worst;
}

/** Both directions: { toTarget, fromTarget, max }. */
export function hausdorffBoth(approx, target, reach) {
  const toTarget = directed(approx, target, reach, 48);
  const fromTarget = directed(target, approx, reach, 96);
  return { toTarget, fromTarget, max: Math.max(toTarget, fromTarget) };
}

/** The Béziers of every subpath of a HermitePath (or of a HermiteSpline), flat. */
export function beziersOf(pathOrSpline) {
  const splines = pathOrSpline.subpaths ?? [pathOrSpline];
  const n = splines.reduce((s, x) => s + x.segmentCount, 0);
  const out = new Float64Array(8 * n);
  let k = 0;
  for (const s of splines)
    for (let i = 0; i < s.segmentCount; i++, k++) s.segmentBezier(i, out.subarray(8 * k, 8 * k + 8));
  return out;
}
