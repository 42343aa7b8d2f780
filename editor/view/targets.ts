/**
 * What the pointer can be over: a knot, a handle, a segment control, or a point of the curve.
 * @module
 */
import type { Selection } from '../model/types.ts';
import type { ApproxPreview } from './approx-preview.ts';

export type Target =
  | NonNullable<Selection>
  | { readonly kind: 'curve'; readonly u: number; readonly x: number; readonly y: number };

/** The transient, unsaved state the top layer draws: hover, the probe on the curve, the pen's rubber band. */
export interface Transient {
  hover: Target | null;
  /** A point of the curve with a caption (spline: nearest to the pointer; segment: the t cursor). */
  probe: { x: number; y: number; t: number; caption: string } | null;
  /** The pen tool: from the last knot to the pointer, world coordinates. */
  pen: { from: [number, number] | null; to: [number, number] } | null;
  /** A pending out handle of the knot being pulled by the pen, world coordinates. */
  pull: { at: [number, number]; tip: [number, number] } | null;
  /** A box selection's rubber band, world corners. */
  box?: { a: [number, number]; b: [number, number] } | null;
  /** The approximation tools' preview: the pencil's raw stroke, or the result of a pending offset/outline/simplify. */
  approx?: ApproxPreview | null;
}

export function emptyTransient(): Transient {
  return { hover: null, probe: null, pen: null, pull: null };
}
