/**
 * `HermitePath`: an immutable compound path — ordered 2-D subpaths, each an open or closed `HermiteSpline`, and a
 * fill rule — the facade over {@link PathData} (`path/`), and `parseSVG`, which reads whole SVG documents into them.
 * @module
 */
import { describe, knownKeys, readVector } from './base/validate.ts';
import type { PathSink } from './core/path-sink.ts';
import type { JoinOptions } from './core/spline-join.ts';
import { type PathJSON, pathDataFromJSON, pathToJSON } from './io/json-path.ts';
import { parseSVGDocument, type SVGDocumentData, type SVGDocumentOptions } from './io/svg-document.ts';
import { parseSVGPathData, type SVGParseOptions } from './io/svg-parse.ts';
import { SVGPathBuilder, type SVGPathOptions } from './io/svg-write.ts';
import type { Bounds } from './measure/bounds.ts';
import { nearestAmong } from './measure/nearest.ts';
import {
  createPathData,
  drawPath,
  type FillRule,
  type PathData,
  pathBounds,
  pathLength,
  transformPath,
} from './path/path-data.ts';
import {
  checkSubpathIndex,
  insertSubpaths,
  joinSubpaths,
  replaceSubpath,
  reversePath,
  splitSubpath,
  subpathToLine,
} from './path/path-edit.ts';
import { containsPoint, windingNumber } from './path/winding.ts';
import { dataOf, HermiteSpline } from './spline.ts';

export type { FillRule } from './path/path-data.ts';

/** Options of the {@link HermitePath} constructor. */
export interface HermitePathOptions {
  /** `'nonzero'` (default) or `'evenodd'`, as SVG's `fill-rule`. */
  readonly fillRule?: FillRule;
}

/** Options of {@link HermitePath.fromSVGPath}: the arc tolerance of `fromSVGPath` and the fill rule. */
export interface HermitePathSVGOptions extends SVGParseOptions, HermitePathOptions {}

/** The nearest point of a compound path to a query: which subpath, where on it, and how far. */
export interface PathNearestResult {
  /** Index of the subpath holding the nearest point (ties: the smaller index). */
  subpath: number;
  /** Spline parameter on that subpath, in its domain. */
  u: number;
  /** The nearest point, [x, y]. */
  point: Float64Array;
  /** |point − q|, length units. */
  distance: number;
  /** The segment of that subpath holding the point (at a shared knot, the one starting there). */
  segment: number;
  /** Local parameter on that segment, t ∈ [0, 1]. */
  t: number;
}

/** Module-private key for wrapping validated data without copying or re-checking. */
const DATA: unique symbol = Symbol('PathData');

let readPath: (path: HermitePath) => PathData;

/**
 * A compound path: ordered subpaths (open or closed 2-D `HermiteSpline`s) and a fill rule, as SVG's `<path>` is.
 * Immutable: every method that changes something returns a new path. Open subpaths are filled as if closed by a
 * straight line (SVG's rule); that line is not drawn or measured.
 *
 * @example
 * ```ts
 * const ring = HermitePath.fromSVGPath('M0 0H10V10H0Z M3 3V7H7V3Z', { fillRule: 'evenodd' });
 * ring.contains([5, 5]); // false: inside the hole
 * ring.contains([1, 1]); // true
 * ```
 */
export class HermitePath {
  readonly #data: PathData;
  readonly #subpaths: readonly HermiteSpline[];

  static {
    readPath = (path) => path.#data;
  }

  /**
   * A path from its subpaths, in drawing order (each a 2-D `HermiteSpline`, open or closed; none is copied, as
   * splines are immutable) and a fill rule. An empty list makes an empty path (it draws nothing).
   * @throws TypeError when `subpaths` is not an array of `HermiteSpline`s (naming `subpaths[i]`); RangeError for a
   *   subpath that is not 2-D or an unknown `options.fillRule`.
   * @example
   * ```ts
   * const p = new HermitePath([outline, hole], { fillRule: 'evenodd' });
   * ```
   */
  constructor(subpaths: readonly HermiteSpline[], options?: HermitePathOptions) {
    const wrapped = (subpaths as { [DATA]?: PathData } | null)?.[DATA];
    if (wrapped !== undefined) {
      this.#data = wrapped;
      this.#subpaths = Object.freeze(wrapped.subpaths.map((d) => HermiteSpline.fromData(d)));
      return;
    }
    if (!Array.isArray(subpaths)) {
      throw new TypeError(`subpaths must be an array of HermiteSpline, got ${describe(subpaths)}`);
    }
    const list = subpaths.map((s, i) => {
      if (!(s instanceof HermiteSpline)) {
        throw new TypeError(`subpaths[${i}] must be a HermiteSpline, got ${describe(s)}`);
      }
      return s;
    });
    this.#data = createPathData(list.map(dataOf), readFillRule(options));
    this.#subpaths = Object.freeze(list);
  }

  /**
   * @internal Wraps validated path data (from `path/` or `io/`) without checking again; for modules of this library
   * only (not exported from index.ts).
   */
  static fromData(data: PathData): HermitePath {
    return new HermitePath({ [DATA]: data } as unknown as HermiteSpline[]);
  }

  /**
   * Every subpath of one SVG path-data string (`d`), as `fromSVGPath` converts them (exact for all commands but arcs,
   * which are within `options.tolerance`), with `options.fillRule` (default `'nonzero'`). Empty `d` gives an empty
   * path. A closing `Z` after a segment that already ends at the start (to within rounding of relative commands)
   * adds no zero-length segment.
   * @throws SyntaxError with the character offset for malformed path data; RangeError / TypeError as `fromSVGPath`
   *   and for an unknown fill rule.
   * @example
   * ```ts
   * HermitePath.fromSVGPath('M0 0L10 0L0 10Z M20 0h5v5z').subpaths.length; // 2
   * ```
   */
  static fromSVGPath(d: string, options?: HermitePathSVGOptions): HermitePath {
    let parse: SVGParseOptions | undefined;
    let fillRule: unknown;
    if (options !== undefined) {
      if (options === null || typeof options !== 'object') {
        throw new TypeError(`options must be an object, got ${describe(options)}`);
      }
      knownKeys(options, 'options', ['tolerance', 'fillRule']);
      parse = options.tolerance === undefined ? undefined : { tolerance: options.tolerance };
      fillRule = options.fillRule;
    }
    return HermitePath.fromData(createPathData(parseSVGPathData(d, parse), fillRule ?? 'nonzero'));
  }

  /** The subpaths in drawing order (a frozen array of immutable splines). */
  get subpaths(): readonly HermiteSpline[] {
    return this.#subpaths;
  }

  /** `'nonzero'` or `'evenodd'`: how {@link contains} (and a renderer) decides what is inside. */
  get fillRule(): FillRule {
    return this.#data.fillRule;
  }

  /** A path with the same subpaths and another fill rule. @throws RangeError for an unknown rule. */
  withFillRule(fillRule: FillRule): HermitePath {
    return HermitePath.fromData(createPathData(this.#data.subpaths, fillRule));
  }

  /**
   * Subpath i (extracting one subpath; the same as `subpaths[i]`, with the index checked).
   * @throws RangeError naming `i` for a non-index.
   */
  subpath(i: number): HermiteSpline {
    return this.#subpaths[checkSubpathIndex(this.#data, i, 'i')]!;
  }

  /**
   * A path with subpath i replaced by `spline` (a 2-D `HermiteSpline`); the other subpaths and the fill rule kept.
   * @throws RangeError naming `i`; TypeError when `spline` is not a HermiteSpline; RangeError if it is not 2-D.
   * @example
   * ```ts
   * path.withSubpath(0, path.subpath(0).reverse());
   * ```
   */
  withSubpath(i: number, spline: HermiteSpline): HermitePath {
    return HermitePath.fromData(replaceSubpath(this.#data, i, [splineData(spline, 'spline')]));
  }

  /** A path without subpath i. @throws RangeError naming `i`. */
  withoutSubpath(i: number): HermitePath {
    return HermitePath.fromData(replaceSubpath(this.#data, i, []));
  }

  /**
   * A path with `spline` inserted before subpath i (i = `subpaths.length` appends).
   * @throws RangeError naming `i`; TypeError / RangeError for a spline that is not a 2-D HermiteSpline.
   */
  insertSubpath(i: number, spline: HermiteSpline): HermitePath {
    return HermitePath.fromData(insertSubpaths(this.#data, i, [splineData(spline, 'spline')]));
  }

  /**
   * Subpath i split at its knot `knot`, exactly: an open subpath becomes two in its place, a closed one becomes open
   * at that knot (`HermiteSpline.splitAtKnot`).
   * @throws RangeError for a bad subpath index or knot (an end knot of an open subpath).
   */
  split(i: number, knot: number): HermitePath {
    return HermitePath.fromData(splitSubpath(this.#data, i, knot));
  }

  /**
   * The end of open subpath i joined to the start of open subpath j, with the continuity and connection options of
   * `HermiteSpline.join`; the result takes i's place and j is removed. `join(i, i)` closes subpath i.
   * @throws RangeError for bad indices, a closed subpath or an unknown option.
   * @example
   * ```ts
   * HermitePath.fromSVGPath('M0 0L1 0M1 0L1 1').join(0, 1).subpaths.length; // 1
   * ```
   */
  join(i: number, j: number, options?: JoinOptions): HermitePath {
    return HermitePath.fromData(joinSubpaths(this.#data, i, j, options));
  }

  /** Segment `segment` of subpath i made straight (`HermiteSpline.toLine`). @throws RangeError for bad indices. */
  toLine(i: number, segment: number): HermitePath {
    return HermitePath.fromData(subpathToLine(this.#data, i, segment));
  }

  /** Every subpath traced backwards, in the same order (`HermiteSpline.reverse`); `contains` is unchanged. */
  reverse(): HermitePath {
    return HermitePath.fromData(reversePath(this.#data));
  }

  /**
   * SVG path data of the whole path: each subpath as `HermiteSpline.toSVGPath` writes it (`M`, one exact `C` per
   * segment, `Z` when closed), joined by spaces. `options.digits` as there. An empty path gives `''`.
   * @example
   * ```ts
   * HermitePath.fromSVGPath('M0 0L1 0L0 1Z').toSVGPath(); // "M 0 0 C … Z"
   * ```
   */
  toSVGPath(options?: SVGPathOptions): string {
    const builder = new SVGPathBuilder(options);
    drawPath(this.#data, builder);
    return builder.toString();
  }

  /**
   * Draws every subpath into a Canvas-2D-style sink, exactly (`moveTo`, `bezierCurveTo` per segment, `closePath`
   * when closed), as one path: `path.drawTo(ctx); ctx.fill(path.fillRule)`.
   * @throws TypeError naming a missing method of `sink`.
   */
  drawTo(sink: PathSink): void {
    drawPath(this.#data, sink);
  }

  /**
   * The exact axis-aligned bounds of all subpaths, `{ min: [x, y], max: [x, y] }` (a few ulps). An empty path gives
   * min = +∞, max = −∞ (the empty box).
   */
  bounds(): Bounds {
    return pathBounds(this.#data);
  }

  /**
   * The total arc length of the drawn subpaths, within `accuracy` (absolute, default `DEFAULT_ACCURACY`), each
   * subpath measured as `HermiteSpline.length`. Implicit closing lines of open subpaths are not counted.
   * @throws RangeError for an accuracy that is not a positive finite number.
   */
  length(accuracy?: number): number {
    return pathLength(this.#data, accuracy);
  }

  /**
   * The exact nearest point of the path to q = [x, y]: `{ subpath, u, point, distance, segment, t }`, with one
   * bounding-box tree over the segments of all subpaths (built once per path), and the quintic method, accuracy and
   * conventions of `HermiteSpline.nearest`. Ties go to the smaller subpath index, then the smaller u.
   * @throws RangeError for an empty path; TypeError / RangeError naming `q` for a bad query.
   */
  nearest(q: ArrayLike<number>): PathNearestResult {
    const r = nearestAmong(this.#data.subpaths, q);
    return { subpath: r.curve, u: r.u, point: r.point, distance: r.distance, segment: r.segment, t: r.t };
  }

  /**
   * The exact image under the SVG matrix `[a, b, c, d, e, f]` (x′ = a·x + c·y + e, y′ = b·x + d·y + f): points by
   * the whole map, tangents by its linear part, so each subpath is the same cubic curve mapped (no refit). The fill
   * rule is kept.
   * @throws TypeError / RangeError naming `matrix[i]` for a matrix that is not 6 finite numbers.
   * @example
   * ```ts
   * path.transform([1, 0, 0, 1, -20, -30]); // translate(-20, -30)
   * ```
   */
  transform(matrix: readonly number[] | ArrayLike<number>): HermitePath {
    return HermitePath.fromData(transformPath(this.#data, matrix));
  }

  /**
   * The winding number of the path around q = [x, y], exact (no sampling): see `windingNumber` in path/winding.ts
   * (docs/formulas.md F21). Positive for counter-clockwise turns in a y-up frame; open subpaths count as closed by
   * a line. For q on the curve (within a few ulps) it is the value of a point just beside it.
   */
  winding(q: ArrayLike<number>): number {
    const v = readVector(q, 'q', 2);
    return windingNumber(this.#data, v[0]!, v[1]!);
  }

  /**
   * The versioned, lossless JSON form: `{ format: 'hermite-path', version: 1, fillRule, subpaths }`, each subpath
   * in the spline's own JSON form (`HermiteSpline.toJSON`); every double round-trips exactly (but −0). See
   * docs/formats.md.
   * @example
   * ```ts
   * HermitePath.fromJSON(JSON.stringify(path)).toSVGPath() === path.toSVGPath(); // true
   * ```
   */
  toJSON(): PathJSON {
    return pathToJSON(this.#data);
  }

  /**
   * Reads the JSON form of {@link toJSON} (an object or JSON text), strictly: unknown keys, formats and versions are
   * refused, every subpath must be a valid 2-D spline, and errors name the JSON path of the first problem, e.g.
   * `subpaths[1].points[0][1] must be a finite number, got "x"`.
   * @throws HermiteJSONTypeError / HermiteJSONRangeError (with `path`), HermiteJSONSyntaxError for text that is not
   *   JSON.
   */
  static fromJSON(json: unknown): HermitePath {
    return HermitePath.fromData(pathDataFromJSON(json));
  }

  /**
   * Whether q = [x, y] is inside under the fill rule: winding ≠ 0 (`'nonzero'`) or odd (`'evenodd'`), from the exact
   * winding number (see {@link winding}; no sampling). For q on the curve, either answer may come back.
   * @throws TypeError / RangeError naming `q` for a bad query.
   */
  contains(q: ArrayLike<number>): boolean {
    const v = readVector(q, 'q', 2);
    return containsPoint(this.#data, v[0]!, v[1]!);
  }
}

/**
 * The path data behind a path, for the library's own modules. Not part of the public API: do not modify it.
 * @internal
 */
export function pathDataOf(path: HermitePath): PathData {
  return readPath(path);
}

function splineData(value: unknown, name: string) {
  if (!(value instanceof HermiteSpline)) throw new TypeError(`${name} must be a HermiteSpline, got ${describe(value)}`);
  return dataOf(value);
}

function readFillRule(options: unknown): FillRule {
  if (options === undefined) return 'nonzero';
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'options', ['fillRule']);
  const { fillRule } = options as HermitePathOptions;
  return createPathData([], fillRule ?? 'nonzero').fillRule;
}

/** A parsed SVG document: its paths (one per drawn element) and the root `<svg>`'s geometry. */
export interface SVGDocument {
  /** One path per drawn shape element, in document order, in the root's user units (viewBox coordinates). */
  readonly paths: readonly HermitePath[];
  /** The root `viewBox` as [minX, minY, width, height], or `null` when absent. */
  readonly viewBox: readonly [number, number, number, number] | null;
  /** The root `width` in CSS px (absolute units converted), or `null` when absent or a percentage. */
  readonly width: number | null;
  /** The root `height` in CSS px, or `null` when absent or a percentage. */
  readonly height: number | null;
  /** Per path, the `id` of its element, or `null`. */
  readonly ids: readonly (string | null)[];
}

/**
 * Reads a whole SVG document (text) into compound paths: every `<path>`, `<rect>` (with `rx`/`ry`), `<circle>`,
 * `<ellipse>`, `<line>`, `<polyline>` and `<polygon>` that is drawn, each one {@link HermitePath} with its
 * inherited `fill-rule` and every nested `transform` applied exactly. See `parseSVGDocument` (io/svg-document.ts)
 * for the grammar, the security rules (no DTD, no entities beyond the five predefined and numeric references, no
 * fetching, scripts ignored), the limits and the accuracy: arcs, circles, ellipses and rounded corners are within
 * `options.tolerance` of the true curves in the output coordinates (the bound of `arcCubicError`, with the tolerance
 * divided by the transform's largest stretch).
 * @throws SyntaxError with a character offset for malformed markup, a DOCTYPE or an unknown entity; RangeError with
 *   an offset for a limit or a bad attribute value; TypeError for non-string input or bad options.
 * @example
 * ```ts
 * const doc = parseSVG('<svg viewBox="0 0 24 24"><g transform="translate(2 2)"><circle r="10" cx="10" cy="10"/></g></svg>');
 * doc.paths[0].bounds(); // ≈ { min: [2, 2], max: [22, 22] }
 * ```
 */
export function parseSVG(text: string, options?: SVGDocumentOptions): SVGDocument {
  const doc: SVGDocumentData = parseSVGDocument(text, options);
  return Object.freeze({
    paths: Object.freeze(doc.paths.map((p) => HermitePath.fromData(p))),
    viewBox: doc.viewBox,
    width: doc.width,
    height: doc.height,
    ids: doc.ids,
  });
}
