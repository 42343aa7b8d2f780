/**
 * SVG basic shapes (SVG 2 §10, "Basic shapes") as the path data that is equivalent to them, which the path-data
 * reader then converts (exactly for lines, to within its tolerance for the elliptical arcs of circles, ellipses and
 * rounded corners: see svg-arc.ts). Each function takes the shape's geometry attributes, already read as numbers in
 * user units, and returns `d`, or `''` when the shape draws nothing.
 * @module
 */

/** The geometry attributes of a shape, by name, in user units (`undefined` when absent). */
export type ShapeAttributes = (name: string) => number | undefined;

/** A number as path data that reads back to the same double (`String` is the shortest round trip). */
function num(x: number): string {
  return String(x);
}

/**
 * `<rect>`: x, y, width, height, with corner radii rx, ry resolved as SVG 2 §10.2 says: an absent (or negative)
 * radius takes the other's value, both absent is 0, then each is clamped to half the side. No rounded corner when
 * either radius is 0. Drawn clockwise on screen from (x + rx, y), as the spec's equivalent path; zero-length sides are
 * left out, so a fully rounded side has no zero-length segment. Width or height ≤ 0 draws nothing.
 * @example
 * ```ts
 * rectPath((n) => ({ width: 10, height: 5 })[n]); // "M0 0H10V5H0Z"
 * ```
 */
export function rectPath(get: ShapeAttributes): string {
  const x = get('x') ?? 0;
  const y = get('y') ?? 0;
  const w = get('width') ?? 0;
  const h = get('height') ?? 0;
  if (!(w > 0 && h > 0)) return '';
  let rx = get('rx');
  let ry = get('ry');
  if (rx !== undefined && rx < 0) rx = undefined;
  if (ry !== undefined && ry < 0) ry = undefined;
  rx ??= ry ?? 0;
  ry ??= rx;
  rx = Math.min(rx, w / 2);
  ry = Math.min(ry, h / 2);
  const x1 = x + w;
  const y1 = y + h;
  if (rx === 0 || ry === 0) return `M${num(x)} ${num(y)}H${num(x1)}V${num(y1)}H${num(x)}Z`;
  const arc = (ex: number, ey: number) => `A${num(rx)} ${num(ry)} 0 0 1 ${num(ex)} ${num(ey)}`;
  const xa = x + rx;
  const xb = x1 - rx;
  const ya = y + ry;
  const yb = y1 - ry;
  let d = `M${num(xa)} ${num(y)}`;
  if (xb > xa) d += `H${num(xb)}`;
  d += arc(x1, ya);
  if (yb > ya) d += `V${num(yb)}`;
  d += arc(xb, y1);
  if (xb > xa) d += `H${num(xa)}`;
  d += arc(x, yb);
  if (yb > ya) d += `V${num(ya)}`;
  d += `${arc(xa, y)}Z`;
  return d;
}

/**
 * `<circle>` (r) and `<ellipse>` (rx, ry) centred at (cx, cy): four quarter arcs from (cx + rx, cy), clockwise on
 * screen, as SVG 2 §10.3–10.4. A radius ≤ 0 draws nothing. (`<ellipse>` with one radius absent or `auto` uses the
 * other, SVG 2's `auto`.)
 * @example
 * ```ts
 * ellipsePath(1, 1, 2, 2); // "M3 1A2 2 0 0 1 1 3A2 2 0 0 1 -1 1A2 2 0 0 1 1 -1A2 2 0 0 1 3 1Z"
 * ```
 */
export function ellipsePath(cx: number, cy: number, rx: number, ry: number): string {
  if (!(rx > 0 && ry > 0)) return '';
  const arc = (ex: number, ey: number) => `A${num(rx)} ${num(ry)} 0 0 1 ${num(ex)} ${num(ey)}`;
  return `M${num(cx + rx)} ${num(cy)}${arc(cx, cy + ry)}${arc(cx - rx, cy)}${arc(cx, cy - ry)}${arc(cx + rx, cy)}Z`;
}

/**
 * `<polyline>` and `<polygon>`: the `points` list as `M p0 L p1 …` (with `Z` for a polygon). Fewer than two points
 * draw nothing.
 * @example
 * ```ts
 * polyPath([0, 0, 1, 0, 1, 1], true); // "M0 0L1 0L1 1Z"
 * ```
 */
export function polyPath(points: readonly number[], closed: boolean): string {
  if (points.length < 4) return '';
  let d = `M${num(points[0]!)} ${num(points[1]!)}`;
  for (let i = 2; i + 1 < points.length; i += 2) d += `L${num(points[i]!)} ${num(points[i + 1]!)}`;
  return closed ? `${d}Z` : d;
}
