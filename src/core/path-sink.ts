/**
 * The path-sink protocol: a streaming drawing target with the Canvas 2D method names (docs/design.md §7.1, after
 * d3-path's *context*). A `CanvasRenderingContext2D`, a `Path2D` and `SVGPathBuilder` (svg-write.ts) are all sinks, so the same
 * code draws to a canvas, builds SVG path data, or records calls in a test.
 *
 * Cubic Bézier is the interchange format: a Hermite segment is exactly the Bézier
 * B0 = P0, B1 = P0 + h·out/3, B2 = P1 − h·in/3, B3 = P1 (docs/formulas.md F2), so {@link drawTo} is lossless.
 * @module
 */

import { type SplineData, segmentBezier, segmentCountOf } from './spline-data.ts';

/**
 * A drawing target with Canvas 2D method names. Coordinates are in the spline's own length units; the sink applies
 * any transform. Structurally a `CanvasRenderingContext2D` and a `Path2D` are `PathSink`s.
 * @example
 * ```ts
 * const sink: PathSink = canvas.getContext('2d')!;
 * spline.drawTo(sink);
 * ```
 */
export interface PathSink {
  /** Starts a new subpath at (x, y). */
  moveTo(x: number, y: number): void;
  /** A straight line from the current point to (x, y). */
  lineTo(x: number, y: number): void;
  /** A cubic Bézier from the current point with controls (x1, y1), (x2, y2) to (x, y). */
  bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void;
  /** A quadratic Bézier from the current point with control (x1, y1) to (x, y). */
  quadraticCurveTo(x1: number, y1: number, x: number, y: number): void;
  /** Closes the subpath with a straight line back to its start point. */
  closePath(): void;
}

/**
 * The part of {@link PathSink} a polyline needs: what `flatten` writes to. Any `PathSink` (and so a canvas context)
 * is one.
 * @example
 * ```ts
 * const sink: PolylineSink = { moveTo: (x, y) => {}, lineTo: (x, y) => {}, closePath: () => {} };
 * ```
 */
export type PolylineSink = Pick<PathSink, 'moveTo' | 'lineTo' | 'closePath'>;

/**
 * Throws a RangeError naming the dimension unless the spline is planar (sinks take x, y).
 * @internal
 */
export function checkPlanar(data: SplineData, who: string): void {
  if (data.dimension !== 2) {
    throw new RangeError(`${who} needs a 2-dimensional spline (a sink takes x, y), got dimension ${data.dimension}`);
  }
}

/**
 * Throws a TypeError naming the first missing method unless `sink` has every method in `methods`.
 * @internal
 */
export function checkSink(sink: unknown, methods: readonly string[]): void {
  if (sink === null || (typeof sink !== 'object' && typeof sink !== 'function')) {
    throw new TypeError(
      `sink must be an object with ${methods.join(', ')}, got ${sink === null ? 'null' : typeof sink}`,
    );
  }
  for (const m of methods) {
    if (typeof (sink as Record<string, unknown>)[m] !== 'function') {
      throw new TypeError(`sink.${m} must be a function`);
    }
  }
}

const DRAW_METHODS = ['moveTo', 'bezierCurveTo', 'closePath'] as const;

/** One segment's control points, [B0, B1, B2, B3] in 2-D. */
const bezierScratch = new Float64Array(8);

/**
 * Draws a planar spline exactly: one `moveTo(p0)`, then one `bezierCurveTo` per segment i with the controls
 * B1 = p_i + h_i·out_i/3, B2 = p_{i+1} − h_i·in_{i+1}/3 and end p_{i+1} (docs/formulas.md F2; h_i = u_{i+1} − u_i),
 * then `closePath()` when the spline is closed (after the last segment, which already ends at p0).
 *
 * Exact: the Bézier is the segment itself, up to one rounding of each control coordinate. Cost O(segments), no
 * allocation. Zero-length segments and zero tangents are drawn as they are (degenerate Béziers).
 * @throws RangeError if the dimension is not 2; TypeError if `sink` lacks a method.
 * @example
 * ```ts
 * const calls: string[] = [];
 * drawTo(dataOf(spline), {
 *   moveTo: (x, y) => calls.push(`M${x},${y}`),
 *   lineTo: () => {}, quadraticCurveTo: () => {},
 *   bezierCurveTo: (a, b, c, d, x, y) => calls.push(`C${a},${b},${c},${d},${x},${y}`),
 *   closePath: () => calls.push('Z'),
 * });
 * ```
 */
export function drawTo(data: SplineData, sink: PathSink): void {
  checkPlanar(data, 'drawTo');
  checkSink(sink, DRAW_METHODS);
  const b = bezierScratch;
  const segments = segmentCountOf(data);
  sink.moveTo(data.points[0]!, data.points[1]!);
  for (let i = 0; i < segments; i++) {
    segmentBezier(data, i, b);
    sink.bezierCurveTo(b[2]!, b[3]!, b[4]!, b[5]!, b[6]!, b[7]!);
  }
  if (data.closed) sink.closePath();
}
