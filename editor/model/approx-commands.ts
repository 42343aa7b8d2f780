/**
 * The approximation commands (the library's `fitPoints`, `simplify`, `offset` and `strokeOutline`, docs/approximation.md):
 * a freehand stroke fitted as a new path, the active path simplified in place, and the active path's offset or stroke
 * outline added as a new path. Each is one {@link Edit}, so one undo step. Tolerances and widths are world units.
 * @module
 */
import {
  fitPoints,
  HermitePath,
  type HermiteSpline,
  offset,
  type StrokeOptions,
  simplify,
  strokeOutline,
} from 'hermite';
import { built } from './build.ts';
import type { Edit } from './commands.ts';
import { modelFromSpline } from './document.ts';
import { freshPathName, newPath, withPaths } from './paths.ts';
import type { Content, PathModel, SplineModel, Vec } from './types.ts';

const plural = (n: number, what: string) => `${n} ${what}${n === 1 ? '' : 's'}`;

/** The editor models of a library path's subpaths (two or more knots each). */
function modelsOf(splines: readonly HermiteSpline[]): SplineModel[] {
  return splines.filter((s) => s.pointCount >= 2).map((s) => modelFromSpline(s, undefined));
}

/** `paths` with `subpaths` appended as a new nonzero path on top, which becomes active; the selection goes. */
function addPath(c: Content, subpaths: readonly SplineModel[], base: string, label: string): Edit | null {
  if (subpaths.length === 0) return null;
  const paths = [...c.doc.paths, newPath(freshPathName(c.doc.paths, base), subpaths)];
  return { content: { doc: withPaths(c.doc, paths, { path: paths.length - 1, sub: 0 }), selection: null }, label };
}

/** The knots of every subpath of a path model. */
export const knotCount = (p: PathModel | undefined): number =>
  p ? p.subpaths.reduce((n, s) => n + s.knots.length, 0) : 0;

/**
 * The freehand stroke `points` (world) fitted by `fitPoints` within `tolerance` (world units, corners kept as G0
 * knots), added as a new path. Null for fewer than two distinct points.
 */
export function addFittedStroke(c: Content, points: readonly Vec[], tolerance: number): Edit | null {
  const distinct = points.filter((p, i) => i === 0 || p[0] !== points[i - 1]![0] || p[1] !== points[i - 1]![1]);
  if (distinct.length < 2) return null;
  const spline = fitPoints(distinct, { tolerance, corners: true });
  const label = `Drew a freehand path: ${plural(distinct.length, 'point')} fitted by ${plural(spline.pointCount, 'knot')}`;
  return addPath(c, modelsOf([spline]), 'Stroke', label);
}

/** The active path as a library path (its subpaths of two or more knots), or null. */
export function activeHermitePath(c: Content): HermitePath | null {
  const p = c.doc.paths[c.doc.active.path];
  if (!p) return null;
  const splines = p.subpaths.map((s) => built(s).spline).filter((s): s is HermiteSpline => s !== null);
  return splines.length ? new HermitePath(splines, { fillRule: p.fillRule }) : null;
}

/** The active path simplified within `tolerance` (world units), in place; null when no knot goes. */
export function simplifyActive(c: Content, tolerance: number): Edit | null {
  const i = c.doc.active.path;
  const p = c.doc.paths[i];
  const path = activeHermitePath(c);
  if (!p || !path) return null;
  const subpaths = modelsOf(simplify(path, { tolerance }).subpaths);
  // Subpaths of fewer than two knots draw nothing and are kept as they are.
  const kept = p.subpaths.filter((s) => built(s).spline === null);
  const next = { ...p, subpaths: [...subpaths, ...kept] };
  const before = knotCount(p);
  const after = knotCount(next);
  if (after >= before) return null;
  const paths = c.doc.paths.slice();
  paths[i] = next;
  const doc = withPaths(c.doc, paths, { path: i, sub: Math.min(c.doc.active.sub, next.subpaths.length - 1) });
  return { content: { doc, selection: null }, label: `Simplified ${p.name}: ${before} → ${after} knots` };
}

/** The offset of every subpath of the active path at signed `distance` (world units), as a new path. */
export function offsetActive(c: Content, distance: number, tolerance: number): Edit | null {
  const path = activeHermitePath(c);
  if (!path || distance === 0) return null;
  const subs = path.subpaths.flatMap((s) => offset(s, distance, { tolerance }).subpaths);
  const name = c.doc.paths[c.doc.active.path]!.name;
  return addPath(c, modelsOf(subs), 'Offset', `Offset ${name} by ${distance}`);
}

/** The outline of the active path's stroke (`width`, joins, caps in world units), as a new filled path. */
export function outlineActive(c: Content, stroke: StrokeOptions): Edit | null {
  const path = activeHermitePath(c);
  if (!path) return null;
  const subs = strokeOutline(path, stroke).subpaths;
  const name = c.doc.paths[c.doc.active.path]!.name;
  return addPath(c, modelsOf(subs), 'Outline', `Outlined the stroke of ${name} (width ${stroke.width})`);
}
