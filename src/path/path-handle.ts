/**
 * The link from a facade path (`HermitePath`) to its validated {@link PathData}, for the layers below the facades
 * (the document writer) that take a user's path but must not import the class: the facade registers each
 * instance's data once, in its constructor; anything else has no data and is refused. As `core/spline-handle.ts`.
 * @module
 */
import type { PathData } from './path-data.ts';

/**
 * What the layers below the facades see of a path given by the user: a `HermitePath`, found by identity.
 * @example
 * ```ts
 * const handle: PathHandle = HermitePath.fromSVGPath('M0 0L1 1');
 * ```
 */
export interface PathHandle {
  /** `'nonzero'` or `'evenodd'`. */
  readonly fillRule: string;
}

const registry = new WeakMap<object, PathData>();

/** Records `data` as the validated data of `owner` (called once, by the facade's constructor). */
export function attachPathData(owner: PathHandle, data: PathData): void {
  registry.set(owner, data);
}

/** The data registered for `value`, or `undefined` for anything that is not a facade path. */
export function pathDataOfHandle(value: unknown): PathData | undefined {
  return typeof value === 'object' && value !== null ? registry.get(value) : undefined;
}
