/**
 * Structural edits of compound paths, as data: replacing, removing and inserting subpaths, and the spline edits of
 * core/spline-join.ts and core/spline-edit.ts (split at a knot, join, reverse, straight segment) applied to one
 * subpath. Every function returns new {@link PathData} with the same fill rule; the other subpaths are shared, not
 * copied (the data is immutable).
 * @module
 */
import { describe } from '../base/validate.ts';
import type { SplineData } from '../core/spline-data.ts';
import { reverseData } from '../core/spline-edit.ts';
import { type JoinOptions, joinData, splitAtKnotData, toLineData } from '../core/spline-join.ts';
import { createPathData, type PathData } from './path-data.ts';

/**
 * Checks a subpath index of `path`: an integer in [0, subpaths − 1] (or [0, subpaths] with `end`, for insertion).
 * @throws RangeError naming `name` and the value.
 * @example
 * ```ts
 * checkSubpathIndex(path, 0, 'i'); // 0
 * ```
 */
export function checkSubpathIndex(path: PathData, i: unknown, name: string, end = false): number {
  const n = path.subpaths.length + (end ? 1 : 0);
  if (typeof i !== 'number' || !Number.isInteger(i) || i < 0 || i >= n) {
    const range = n === 0 ? 'none (the path is empty)' : `[0, ${n - 1}]`;
    throw new RangeError(`${name} must be an integer subpath index in ${range}, got ${describe(i)}`);
  }
  return i;
}

/**
 * Subpath i replaced by `replacement` (any number of subpaths, none to remove it), in place.
 * @throws RangeError for a bad index or a replacement that is not 2-D.
 * @example
 * ```ts
 * replaceSubpath(path, 1, []); // path without its subpath 1
 * ```
 */
export function replaceSubpath(path: PathData, i: number, replacement: readonly SplineData[]): PathData {
  const index = checkSubpathIndex(path, i, 'i');
  const list = path.subpaths.slice();
  list.splice(index, 1, ...replacement);
  return createPathData(list, path.fillRule);
}

/**
 * `subpaths` inserted before subpath i (i = the subpath count appends).
 * @throws RangeError for a bad index or a subpath that is not 2-D.
 * @example
 * ```ts
 * insertSubpaths(path, path.subpaths.length, [circle]); // appended
 * ```
 */
export function insertSubpaths(path: PathData, i: number, subpaths: readonly SplineData[]): PathData {
  const index = checkSubpathIndex(path, i, 'i', true);
  const list = path.subpaths.slice();
  list.splice(index, 0, ...subpaths);
  return createPathData(list, path.fillRule);
}

/**
 * Subpath i split at its knot `knot` (`splitAtKnotData`): an open subpath becomes two in its place, a closed one
 * becomes open at that knot.
 * @throws RangeError for a bad subpath index or knot (an end knot of an open subpath).
 * @example
 * ```ts
 * splitSubpath(path, 0, 2);
 * ```
 */
export function splitSubpath(path: PathData, i: number, knot: number): PathData {
  const index = checkSubpathIndex(path, i, 'i');
  return replaceSubpath(path, index, splitAtKnotData(path.subpaths[index]!, knot));
}

/**
 * The end of open subpath i joined to the start of open subpath j (`joinData`, with its `continuity` and
 * `connection` options): the joined subpath takes i's place and j is removed; i = j closes subpath i.
 * @throws RangeError for bad indices, a closed subpath or an unknown option.
 * @example
 * ```ts
 * joinSubpaths(path, 0, 1, { continuity: 'G1' });
 * ```
 */
export function joinSubpaths(path: PathData, i: number, j: number, options?: JoinOptions): PathData {
  const a = checkSubpathIndex(path, i, 'i');
  const b = checkSubpathIndex(path, j, 'j');
  const joined = joinData(path.subpaths[a]!, path.subpaths[b]!, options);
  const list = path.subpaths.slice();
  list[a] = joined;
  if (b !== a) list.splice(b, 1);
  return createPathData(list, path.fillRule);
}

/**
 * Segment `segment` of subpath i made straight (`toLineData`: R0 = R1 = P1 − P0).
 * @throws RangeError for a bad subpath or segment index.
 * @example
 * ```ts
 * subpathToLine(path, 0, 3);
 * ```
 */
export function subpathToLine(path: PathData, i: number, segment: number): PathData {
  const index = checkSubpathIndex(path, i, 'i');
  return replaceSubpath(path, index, [toLineData(path.subpaths[index]!, segment)]);
}

/**
 * Every subpath reversed (`reverseData`: the same curves traced backwards, each join keeping its continuity), in
 * the same order. Winding numbers change sign, so `contains` is unchanged under both fill rules.
 * @example
 * ```ts
 * reversePath(path).subpaths[0]; // the first subpath, backwards
 * ```
 */
export function reversePath(path: PathData): PathData {
  return createPathData(path.subpaths.map(reverseData), path.fillRule);
}
