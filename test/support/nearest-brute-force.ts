/**
 * An independent nearest-point oracle: brute force over every segment (no hierarchy, no culling). The power form of
 * each segment is rebuilt from its Bézier control points (docs/formulas.md F2), the quintic (P − q)·P′ is multiplied out
 * generically, and every root in [0, 1] and both ends are compared, with distances measured through `spline.point`.
 */
import type { HermiteSpline } from '../../src/index.ts';
import { polynomialRoots } from '../../src/math/poly-roots.ts';

/** The nearest of all candidates: its spline parameter u and its distance to q. */
export function bruteForceNearest(spline: HermiteSpline, q: readonly number[]): { u: number; distance: number } {
  const d = spline.dimension;
  const knots = spline.knots;
  const roots = new Float64Array(6);
  let best = { u: Number.NaN, distance: Number.POSITIVE_INFINITY };
  const consider = (u: number) => {
    const p = spline.point(u);
    const dist = Math.hypot(...Array.from(p, (x, k) => x - q[k]!));
    if (dist < best.distance) best = { u, distance: dist };
  };
  for (let s = 0; s < spline.segmentCount; s++) {
    const b = spline.segmentBezier(s);
    const quintic = [0, 0, 0, 0, 0, 0];
    for (let k = 0; k < d; k++) {
      const [b0, b1, b2, b3] = [b[k]!, b[d + k]!, b[2 * d + k]!, b[3 * d + k]!];
      const power = [b0 - q[k]!, 3 * (b1 - b0), 3 * (b2 - 2 * b1 + b0), b3 - 3 * b2 + 3 * b1 - b0];
      const derivative = [power[1]!, 2 * power[2]!, 3 * power[3]!];
      for (let i = 0; i < 4; i++) for (let j = 0; j < 3; j++) quintic[i + j]! += power[i]! * derivative[j]!;
    }
    const h = knots[s + 1]! - knots[s]!;
    consider(knots[s]!);
    consider(knots[s + 1]!);
    const n = polynomialRoots(roots, quintic, 0, 1);
    for (let i = 0; i < n; i++) consider(knots[s]! + roots[i]! * h);
  }
  return best;
}
