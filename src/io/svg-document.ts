/**
 * Whole SVG documents as compound-path data: `parseSVGDocument(text)` walks the markup (svg-markup.ts, a strict
 * tokenizer, no DOM) and turns every drawn shape into one {@link PathData}, with nested transforms applied exactly
 * and the inherited fill rule (`parseSVG` in hermite-path.ts wraps the result).
 *
 * What is read, and how:
 * - `<path>` (`d`, by `parseSVGPathData`), `<rect>` (x, y, width, height, rx, ry), `<circle>`, `<ellipse>`, `<line>`,
 *   `<polyline>`, `<polygon>` (svg-shapes.ts gives their equivalent path data, SVG 2 §10);
 * - containers `<svg>` (nested: its x, y and viewBox mapping with `preserveAspectRatio`), `<g>`, `<a>`, `<switch>`
 *   (every child drawn: no conditional processing);
 * - `transform` on every element (svg-transform.ts), composed parent · child and applied to the splines exactly
 *   (`svgMatrixData`: an affine image of a cubic is the same cubic mapped);
 * - `fill-rule` as an attribute or in `style="…"` (the style wins), inherited, `inherit` allowed; `display: none`
 *   (attribute or style) hides the element and its subtree;
 * - on the root `<svg>`: `viewBox`, `width`, `height`. Paths stay in the root's user units (the viewBox frame): the
 *   root's viewBox-to-viewport map is returned, not applied.
 * - lengths: numbers with px, in, cm, mm, pt, pc (96 px per inch); percentages of the root viewport (its viewBox, else
 *   its width and height); em/ex are refused (no font context).
 * What is never done: nothing is fetched (`<use>`, `<image>`, any `href` are ignored), nothing is evaluated
 * (`<script>`, `on…` attributes, `<style>` sheets are ignored), and `<defs>`, `<symbol>`, `<clipPath>`, `<mask>`,
 * `<marker>`, `<pattern>`, `<foreignObject>`, `<text>`, gradients, filters, metadata and elements of other
 * namespaces are skipped with their content. A DOCTYPE and undeclared entities are refused by the tokenizer.
 *
 * Accuracy: lines and Bézier commands are exact (up to one rounding per coordinate and per matrix product). Arcs,
 * circles, ellipses and rounded corners are within `tolerance` of the true curve in the output (root user units):
 * each is approximated to tolerance / σ, σ the largest stretch of its accumulated transform (`maxStretch`), with the
 * bound r·e(δ) of `arcCubicError`, and the exact affine map stretches no distance by more than σ.
 * @module
 */
import { DEFAULT_TOLERANCE } from '../base/constants.ts';
import { describe, finiteNumber, knownKeys } from '../base/validate.ts';
import type { SplineData } from '../core/spline-data.ts';
import { segmentCountOf } from '../core/spline-data.ts';
import { svgMatrixData } from '../path/affine.ts';
import { createPathData, type FillRule, type PathData } from '../path/path-data.ts';
import { type MarkupAttribute, scanMarkup } from './svg-markup.ts';
import { MAX_SVG_SEGMENTS, parseSVGPathData } from './svg-parse.ts';
import { ellipsePath, polyPath, rectPath } from './svg-shapes.ts';
import { IDENTITY, maxStretch, multiply, parseTransform, type SVGMatrix } from './svg-transform.ts';

/** The longest document `parseSVG` reads, in UTF-16 code units: 10⁷. Longer input throws a RangeError at once. */
export const MAX_SVG_DOCUMENT_LENGTH = 10_000_000;

/** The most elements a document may have: 10⁵ (each start tag counts). */
export const MAX_SVG_ELEMENTS = 100_000;

/** The deepest element nesting accepted: 256. */
export const MAX_SVG_DEPTH = 256;

/** Options of `parseSVG`. */
export interface SVGDocumentOptions {
  /**
   * Max distance between an arc (of a path, a circle, an ellipse or a rounded corner) and its cubic approximation,
   * in the root's user units after all transforms, > 0. Default `DEFAULT_TOLERANCE` (0.25).
   */
  readonly tolerance?: number;
}

/** What `parseSVGDocument` returns: path data per drawn element, and the root's viewport attributes. */
export interface SVGDocumentData {
  /** One per drawn shape, in document order. */
  readonly paths: readonly PathData[];
  /** The root viewBox [minX, minY, width, height], or null. */
  readonly viewBox: readonly [number, number, number, number] | null;
  /** The root width in px, or null (absent, `auto` or a percentage). */
  readonly width: number | null;
  /** The root height in px, or null. */
  readonly height: number | null;
  /** Per path, its element's `id`, or null. */
  readonly ids: readonly (string | null)[];
}

const SVG_NS = 'http://www.w3.org/2000/svg';
const SHAPES = new Set(['path', 'rect', 'circle', 'ellipse', 'line', 'polyline', 'polygon']);
const CONTAINERS = new Set(['svg', 'g', 'a', 'switch']);
const UNITS: Readonly<Record<string, number>> = {
  '': 1,
  px: 1,
  in: 96,
  cm: 96 / 2.54,
  mm: 96 / 25.4,
  pt: 4 / 3,
  pc: 16,
};

interface Frame {
  readonly matrix: SVGMatrix;
  readonly fillRule: FillRule;
  /** The subtree is not drawn. */
  readonly skip: boolean;
  readonly defaultNS: string | null;
  readonly prefixes: Readonly<Record<string, string>>;
}

function readTolerance(options: unknown): number {
  if (options === undefined) return DEFAULT_TOLERANCE;
  if (options === null || typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  knownKeys(options, 'options', ['tolerance']);
  const { tolerance } = options as SVGDocumentOptions;
  if (tolerance === undefined) return DEFAULT_TOLERANCE;
  const t = finiteNumber(tolerance, 'options.tolerance');
  if (!(t > 0)) throw new RangeError(`options.tolerance must be > 0, got ${describe(t)}`);
  return t;
}

/** A strict number (SVG's `<number>`), the whole string but surrounding spaces. */
const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?/;

class DocumentReader {
  readonly #tolerance: number;
  readonly #stack: Frame[] = [];
  readonly paths: PathData[] = [];
  readonly ids: (string | null)[] = [];
  viewBox: [number, number, number, number] | null = null;
  width: number | null = null;
  height: number | null = null;
  #elements = 0;
  #segments = 0;
  // The root viewport, for percentages: [width, height] in user units.
  #viewport: [number, number] | null = null;

  constructor(tolerance: number) {
    this.#tolerance = tolerance;
  }

  open(name: string, attributes: readonly MarkupAttribute[], offset: number): void {
    if (++this.#elements > MAX_SVG_ELEMENTS) {
      throw new RangeError(`parseSVG: more than MAX_SVG_ELEMENTS = ${MAX_SVG_ELEMENTS} elements at offset ${offset}`);
    }
    const parent = this.#stack[this.#stack.length - 1];
    const attrs = new Map<string, MarkupAttribute>();
    let defaultNS = parent?.defaultNS ?? null;
    let prefixes = parent?.prefixes ?? {};
    for (const a of attributes) {
      if (a.name === 'xmlns') defaultNS = a.value;
      else if (a.name.startsWith('xmlns:')) prefixes = { ...prefixes, [a.name.slice(6)]: a.value };
      else if (!a.name.includes(':')) attrs.set(a.name, a);
    }
    const colon = name.indexOf(':');
    const ns = colon < 0 ? defaultNS : (prefixes[name.slice(0, colon)] ?? '');
    const local = colon < 0 ? name : name.slice(colon + 1);
    const isSVG = ns === SVG_NS || ns === null;
    if (parent === undefined) {
      if (!isSVG || local !== 'svg') {
        throw new SyntaxError(`parseSVG: the root element must be <svg>, got <${name}> at offset ${offset}`);
      }
      this.#readRoot(attrs);
    }
    const base: Frame = parent ?? {
      matrix: IDENTITY,
      fillRule: 'nonzero',
      skip: false,
      defaultNS,
      prefixes,
    };
    const hidden = !isSVG || base.skip || (!SHAPES.has(local) && !CONTAINERS.has(local));
    if (hidden || this.#style(attrs, 'display') === 'none') {
      this.#stack.push({ ...base, skip: true, defaultNS, prefixes });
      return;
    }
    let matrix = base.matrix;
    if (local === 'svg' && parent !== undefined) matrix = multiply(matrix, this.#nestedViewport(attrs));
    const transform = attrs.get('transform');
    if (transform !== undefined) matrix = multiply(matrix, parseTransform(transform.value, transform.offset));
    const fillRule = this.#fillRule(attrs, base.fillRule);
    // A shape's children (<title>, <animate>, …) are not drawn.
    this.#stack.push({ matrix, fillRule, skip: SHAPES.has(local), defaultNS, prefixes });
    if (SHAPES.has(local)) this.#shape(local, attrs, matrix, fillRule, offset);
  }

  close(): void {
    this.#stack.pop();
  }

  #fail(a: MarkupAttribute, what: string): never {
    throw new RangeError(
      `parseSVG: ${what} in the "${a.name}" attribute at offset ${a.offset}: ${JSON.stringify(a.value.slice(0, 40))}`,
    );
  }

  /** The value of a presentation property: from `style="…"` if there, else the attribute. */
  #style(attrs: Map<string, MarkupAttribute>, property: string): string | undefined {
    const style = attrs.get('style');
    if (style !== undefined) {
      let found: string | undefined;
      for (const declaration of style.value.split(';')) {
        const colon = declaration.indexOf(':');
        if (colon < 0) continue;
        if (declaration.slice(0, colon).trim().toLowerCase() === property) {
          found = declaration
            .slice(colon + 1)
            .replace(/!important/i, '')
            .trim();
        }
      }
      if (found !== undefined) return found;
    }
    return attrs.get(property)?.value.trim();
  }

  #fillRule(attrs: Map<string, MarkupAttribute>, inherited: FillRule): FillRule {
    const value = this.#style(attrs, 'fill-rule');
    if (value === undefined || value === 'inherit') return inherited;
    if (value === 'nonzero' || value === 'evenodd') return value;
    const a = attrs.get('style') ?? attrs.get('fill-rule')!;
    return this.#fail(a, `fill-rule must be nonzero, evenodd or inherit, got ${JSON.stringify(value)}`);
  }

  /** A `<length>` in user units; `axis` says what a percentage is of. */
  #length(a: MarkupAttribute | undefined, axis: 'x' | 'y' | 'r'): number | undefined {
    if (a === undefined) return undefined;
    const v = a.value.trim();
    const m = NUMBER.exec(v);
    if (m === null) return this.#fail(a, 'expected a length');
    const x = Number(m[0]);
    const unit = v.slice(m[0].length);
    if (!Number.isFinite(x)) return this.#fail(a, 'the number is not finite');
    if (unit === '%') {
      const vp = this.#viewport;
      if (vp === null) return this.#fail(a, 'a percentage needs a root viewBox or width and height');
      const ref = axis === 'x' ? vp[0] : axis === 'y' ? vp[1] : Math.sqrt((vp[0] ** 2 + vp[1] ** 2) / 2);
      return (x / 100) * ref;
    }
    const scale = Object.hasOwn(UNITS, unit) ? UNITS[unit] : undefined;
    if (scale === undefined) return this.#fail(a, `the unit "${unit}" is not supported (px, in, cm, mm, pt, pc, %)`);
    return x * scale;
  }

  /** Whitespace/comma separated numbers (viewBox, points). */
  #numbers(a: MarkupAttribute): number[] {
    const out: number[] = [];
    const s = a.value;
    let i = 0;
    const skip = () => {
      while (i < s.length && /[\s,]/.test(s[i]!)) i++;
    };
    skip();
    while (i < s.length) {
      const m = NUMBER.exec(s.slice(i, i + 64));
      if (m === null) this.#fail(a, `expected a number at value offset ${i}`);
      const x = Number(m[0]);
      if (!Number.isFinite(x)) this.#fail(a, 'a number is not finite');
      out.push(x);
      i += m[0].length;
      skip();
    }
    return out;
  }

  #viewBoxOf(a: MarkupAttribute | undefined): [number, number, number, number] | null {
    if (a === undefined) return null;
    const v = this.#numbers(a);
    if (v.length !== 4 || !(v[2]! >= 0 && v[3]! >= 0)) this.#fail(a, 'viewBox must be 4 numbers, width and height ≥ 0');
    return [v[0]!, v[1]!, v[2]!, v[3]!];
  }

  /** A root width/height: px, or null for absent, `auto` and percentages. */
  #rootLength(a: MarkupAttribute | undefined): number | null {
    if (a === undefined) return null;
    const v = a.value.trim();
    if (v === 'auto' || v.endsWith('%')) return null;
    return this.#length(a, 'x')!;
  }

  #readRoot(attrs: Map<string, MarkupAttribute>): void {
    this.viewBox = this.#viewBoxOf(attrs.get('viewBox'));
    this.width = this.#rootLength(attrs.get('width'));
    this.height = this.#rootLength(attrs.get('height'));
    if (this.viewBox !== null) this.#viewport = [this.viewBox[2], this.viewBox[3]];
    else if (this.width !== null && this.height !== null) this.#viewport = [this.width, this.height];
  }

  /** A nested `<svg>`: translate(x, y) and its viewBox mapped into width × height by `preserveAspectRatio`. */
  #nestedViewport(attrs: Map<string, MarkupAttribute>): SVGMatrix {
    const x = this.#length(attrs.get('x'), 'x') ?? 0;
    const y = this.#length(attrs.get('y'), 'y') ?? 0;
    const box = this.#viewBoxOf(attrs.get('viewBox'));
    const vp = this.#viewport;
    const w = this.#length(attrs.get('width'), 'x') ?? vp?.[0];
    const h = this.#length(attrs.get('height'), 'y') ?? vp?.[1];
    if (box === null || w === undefined || h === undefined || box[2] === 0 || box[3] === 0) {
      return [1, 0, 0, 1, x, y];
    }
    let sx = w / box[2];
    let sy = h / box[3];
    const par = (attrs.get('preserveAspectRatio')?.value ?? 'xMidYMid meet').trim().split(/\s+/);
    const align = par[0] ?? 'xMidYMid';
    let tx = x - box[0] * sx;
    let ty = y - box[1] * sy;
    if (align !== 'none') {
      const s = par[1] === 'slice' ? Math.max(sx, sy) : Math.min(sx, sy);
      sx = sy = s;
      const fx = align.startsWith('xMin') ? 0 : align.startsWith('xMax') ? 1 : 0.5;
      const fy = align.endsWith('YMin') ? 0 : align.endsWith('YMax') ? 1 : 0.5;
      tx = x - box[0] * s + fx * (w - box[2] * s);
      ty = y - box[1] * s + fy * (h - box[3] * s);
    }
    return [sx, 0, 0, sy, tx, ty];
  }

  #shape(name: string, attrs: Map<string, MarkupAttribute>, matrix: SVGMatrix, fillRule: FillRule, offset: number) {
    let d: string;
    let source: MarkupAttribute | undefined;
    const len = (n: string, axis: 'x' | 'y' | 'r') => this.#length(attrs.get(n), axis);
    switch (name) {
      case 'path':
        source = attrs.get('d');
        d = source?.value ?? '';
        break;
      case 'rect':
        d = rectPath((n) => len(n, n === 'x' || n === 'width' || n === 'rx' ? 'x' : 'y'));
        break;
      case 'circle': {
        const r = len('r', 'r') ?? 0;
        d = ellipsePath(len('cx', 'x') ?? 0, len('cy', 'y') ?? 0, r, r);
        break;
      }
      case 'ellipse': {
        const auto = (n: string) =>
          attrs.get(n)?.value.trim() === 'auto' ? undefined : len(n, n === 'rx' ? 'x' : 'y');
        const rx = auto('rx');
        const ry = auto('ry');
        d = ellipsePath(len('cx', 'x') ?? 0, len('cy', 'y') ?? 0, rx ?? ry ?? 0, ry ?? rx ?? 0);
        break;
      }
      case 'line':
        d = `M${len('x1', 'x') ?? 0} ${len('y1', 'y') ?? 0}L${len('x2', 'x') ?? 0} ${len('y2', 'y') ?? 0}`;
        break;
      default: {
        const points = attrs.get('points');
        const list = points === undefined ? [] : this.#numbers(points);
        if (points !== undefined && list.length % 2 !== 0) this.#fail(points, 'points must hold pairs of numbers');
        d = polyPath(list, name === 'polygon');
      }
    }
    if (d === '') return;
    const stretch = maxStretch(matrix);
    const tolerance =
      stretch > 0 && Number.isFinite(this.#tolerance / stretch) ? this.#tolerance / stretch : this.#tolerance;
    let subpaths: SplineData[];
    try {
      subpaths = parseSVGPathData(d, { tolerance });
    } catch (e) {
      throw this.#relocate(e, name, source, offset);
    }
    if (subpaths.length === 0) return;
    const identity = matrix.every((v, i) => v === IDENTITY[i]);
    if (!identity) subpaths = subpaths.map((s) => svgMatrixData(s, matrix));
    for (const s of subpaths) this.#segments += segmentCountOf(s);
    if (this.#segments > MAX_SVG_SEGMENTS) {
      throw new RangeError(
        `parseSVG: the <${name}> at offset ${offset} makes more than MAX_SVG_SEGMENTS = ${MAX_SVG_SEGMENTS} segments in the document`,
      );
    }
    this.paths.push(createPathData(subpaths, fillRule));
    this.ids.push(attrs.get('id')?.value ?? null);
  }

  /** A path-data error with its offset moved into the document (or kept relative when references were decoded). */
  #relocate(e: unknown, name: string, source: MarkupAttribute | undefined, offset: number): unknown {
    if (!(e instanceof SyntaxError || e instanceof RangeError)) return e;
    const where = source === undefined ? `<${name}> at offset ${offset}` : `the d attribute at offset ${source.offset}`;
    let message = e.message.replace(/^fromSVGPath: /, '');
    if (source !== undefined) {
      message = message.replace(/at offset (\d+)/, (_, k: string) =>
        source.decoded ? `at offset ${k} of the value` : `at offset ${source.offset + Number(k)}`,
      );
    }
    const Kind = e instanceof SyntaxError ? SyntaxError : RangeError;
    return new Kind(`parseSVG: in ${where}: ${message}`);
  }
}

/**
 * Reads an SVG document into path data (the facade `parseSVG` documents the result and wraps it): see the module
 * comment for what is read and what is refused.
 * @throws TypeError for a non-string `text` or bad options; RangeError for a document longer than
 *   {@link MAX_SVG_DOCUMENT_LENGTH}, more than {@link MAX_SVG_ELEMENTS} elements, nesting deeper than
 *   {@link MAX_SVG_DEPTH}, more than `MAX_SVG_SEGMENTS` segments, or a bad attribute value (with its offset);
 *   SyntaxError with an offset for malformed markup, a DOCTYPE, an undeclared entity or bad path data.
 * @example
 * ```ts
 * parseSVGDocument('<svg><rect width="2" height="1"/></svg>').paths.length; // 1
 * ```
 */
export function parseSVGDocument(text: string, options?: SVGDocumentOptions): SVGDocumentData {
  if (typeof text !== 'string') throw new TypeError(`parseSVG: text must be a string, got ${describe(text)}`);
  if (text.length > MAX_SVG_DOCUMENT_LENGTH) {
    throw new RangeError(
      `parseSVG: the document has ${text.length} characters, more than MAX_SVG_DOCUMENT_LENGTH = ${MAX_SVG_DOCUMENT_LENGTH}`,
    );
  }
  const reader = new DocumentReader(readTolerance(options));
  scanMarkup(text, reader, MAX_SVG_DEPTH);
  return Object.freeze({
    paths: Object.freeze(reader.paths),
    viewBox:
      reader.viewBox === null ? null : (Object.freeze(reader.viewBox) as readonly [number, number, number, number]),
    width: reader.width,
    height: reader.height,
    ids: Object.freeze(reader.ids),
  });
}
