/**
 * Import and export as text: JSON documents (the library's format, or one spline's JSON), SVG files and SVG path
 * data in; a standalone SVG of every path, the JSON document and a TypeScript snippet out. Nothing here touches the
 * DOM: an SVG file is read by the library's `parseSVG`, a strict tokenizer, never as markup of the page.
 * @module
 */
import { fromSVGPath, type HermiteSpline, parseSVG, splineFromJSON } from 'hermite';
import { built, builtSegment, type Curve, RULE_NAMES, ruleOptions } from './build.ts';
import { modelFromSpline, sessionFromJSON } from './document.ts';
import { importLottie, isLottie } from './lottie.ts';
import { newPath, withPaths } from './paths.ts';
import type { FillRule, PathModel, SegmentModel, Session, SplineModel } from './types.ts';

/** An opened import: the new session and a line for the status. */
export interface Imported {
  readonly session: Session;
  readonly label: string;
}

/**
 * Every drawn shape of an SVG file as a path, with its subpaths, fill rule and every transform applied (the
 * library's `parseSVG`: a strict tokenizer, never the DOM; scripts and event attributes are ignored, entities and
 * DOCTYPE refused, nothing fetched). Named after the element's `id`, else `Path n`.
 * @throws the parser's error, or a RangeError when the file draws no shape.
 */
function svgPaths(text: string, name: string): ReadPath[] {
  const doc = parseSVG(text);
  if (doc.paths.length === 0)
    throw new RangeError(`${name} has no shape to edit (no path, rect, circle, ellipse, line, polyline or polygon).`);
  return doc.paths.map((p, i) => ({
    name: doc.ids[i] ?? `Path ${i + 1}`,
    fillRule: p.fillRule,
    subpaths: p.subpaths,
  }));
}

/** One path read from SVG: its name, fill rule and subpaths. */
export interface ReadPath {
  readonly name: string;
  readonly fillRule: FillRule;
  readonly subpaths: readonly HermiteSpline[];
}

/** The subpaths of `paths` as editor models (2D splines with knots that match Catmull–Rom left auto). */
export function readPathModels(paths: readonly ReadPath[]): PathModel[] {
  return paths
    .map((p) => ({
      ...newPath(
        p.name,
        p.subpaths.map((s) => modelFromSpline(s, undefined)),
      ),
      fillRule: p.fillRule,
    }))
    .filter((p) => p.subpaths.length > 0);
}

function fromPaths(read: readonly ReadPath[], what: string, current: Session): Imported {
  const paths = readPathModels(read);
  if (paths.length === 0) throw new RangeError(`${what} draws nothing: no subpath has a segment.`);
  const doc = withPaths(current.content.doc, paths, { path: 0, sub: 0 });
  const subs = paths.reduce((n, p) => n + p.subpaths.length, 0);
  const knots = paths.reduce((n, p) => n + p.subpaths.reduce((m, s) => m + s.knots.length, 0), 0);
  const label =
    paths.length === 1 && subs === 1
      ? `Imported ${what}: ${knots} knots`
      : `Imported ${what}: ${paths.length} path${paths.length === 1 ? '' : 's'}, ${subs} subpaths, ${knots} knots`;
  return {
    session: {
      ...current,
      content: { doc, selection: null },
      mode: 'spline',
      views: { ...current.views, spline: null },
    },
    label,
  };
}

const fromSplines = (splines: HermiteSpline[], what: string, current: Session): Imported =>
  fromPaths([{ name: 'Path 1', fillRule: 'nonzero', subpaths: splines }], what, current);

/**
 * Reads text that is a JSON document, one spline's JSON, a Lottie file (`lottie.ts`), an SVG file or SVG path data,
 * and opens it over `current`. @throws the library's error (or the editor's, for what the library accepts but the editor cannot use).
 */
export function importText(text: string, name: string, current: Session): Imported {
  const trimmed = text.trim();
  if (trimmed === '') throw new RangeError(`${name} is empty.`);
  if (trimmed[0] === '{' || trimmed[0] === '[') {
    let format: unknown;
    let parsed: unknown;
    try {
      parsed = JSON.parse(text);
      format = (parsed as { format?: unknown } | null)?.format;
    } catch {
      format = undefined; // the library's parser reports the syntax error below
    }
    if (isLottie(parsed)) return importLottie(text, name, current); // the library reads its own key limits
    if (format === 'hermite-spline') {
      const spline = splineFromJSON(text);
      if (spline.dimension !== 2)
        throw new RangeError(`The spline has dimension ${spline.dimension}; the editor edits 2D splines.`);
      return fromSplines([spline], name, current);
    }
    const session = sessionFromJSON(text, current);
    const { paths, spline } = session.content.doc;
    const more = paths.length > 1 ? ` (${paths.length} paths)` : '';
    return { session, label: `Opened ${name}: ${spline.knots.length} knots${more}` };
  }
  if (trimmed[0] === '<') {
    return fromPaths(svgPaths(text, name), name, current);
  }
  return fromSplines(fromSVGPath(text), name, current);
}

// ---- Export -----------------------------------------------------------------------------------------------------

/** The curve of the current mode: the spline, or the weighted segment. */
export function currentCurve(session: Session): Curve | null {
  const { doc } = session.content;
  return session.mode === 'segment' ? builtSegment(doc.segment) : built(doc.spline).spline;
}

const xml = (s: string) =>
  s.replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&apos;' })[c]!);

/** A standalone SVG file whose one path is exactly `curve.toSVGPath()`, framed by the exact bounds. */
export function svgFile(curve: Curve, title: string): string {
  const d = curve.toSVGPath();
  const { min, max } = curve.bounds();
  const margin = Math.max(8, 0.05 * Math.max(max[0]! - min[0]!, max[1]! - min[1]!));
  const x = min[0]! - margin;
  const y = min[1]! - margin;
  const w = max[0]! - min[0]! + 2 * margin;
  const h = max[1]! - min[1]! + 2 * margin;
  const r = (v: number) => String(Math.round(v * 1000) / 1000);
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${r(x)} ${r(y)} ${r(w)} ${r(h)}" width="${r(w)}" height="${r(h)}">`,
    `  <title>${xml(title)}</title>`,
    `  <path d="${d}" fill="none" stroke="#1f2a44" stroke-width="3" stroke-linecap="round" stroke-linejoin="round"/>`,
    '</svg>',
    '',
  ].join('\n');
}

/** The SVG path data of subpaths: each subpath's exact `toSVGPath()` (with its `Z` when closed), in order. */
export function subpathData(subpaths: readonly SplineModel[]): string {
  return subpaths
    .map((s) => built(s).spline?.toSVGPath() ?? '')
    .filter((d) => d !== '')
    .join(' ');
}

/**
 * A standalone SVG file of every path of the document, in drawing order, each one `<path>` whose data is its
 * subpaths' exact `toSVGPath()` and with its `fill-rule`; hidden paths are written with `visibility="hidden"`.
 * Framed by the exact bounds of all of them. Null when no path has a segment.
 */
export function documentSVG(paths: readonly PathModel[], title: string): string | null {
  const items = paths.map((p) => ({ p, d: subpathData(p.subpaths) })).filter((x) => x.d !== '');
  if (items.length === 0) return null;
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = Number.NEGATIVE_INFINITY;
  for (const { p } of items) {
    for (const s of p.subpaths) {
      const spline = built(s).spline;
      if (!spline) continue;
      const { min, max } = spline.bounds();
      x0 = Math.min(x0, min[0]!);
      y0 = Math.min(y0, min[1]!);
      x1 = Math.max(x1, max[0]!);
      y1 = Math.max(y1, max[1]!);
    }
  }
  const margin = Math.max(8, 0.05 * Math.max(x1 - x0, y1 - y0));
  const r = (v: number) => String(Math.round(v * 1000) / 1000);
  const w = x1 - x0 + 2 * margin;
  const h = y1 - y0 + 2 * margin;
  const body = items.map(({ p, d }) => {
    const filled = p.subpaths.some((s) => s.closed);
    const fill = filled ? 'fill="#1f2a44" fill-opacity="0.12"' : 'fill="none"';
    const hidden = p.visible ? '' : ' visibility="hidden"';
    return `  <path d="${d}" id="${xml(p.name)}" fill-rule="${p.fillRule}" ${fill} stroke="#1f2a44" stroke-width="3" stroke-linecap="round" stroke-linejoin="round"${hidden}/>`;
  });
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${r(x0 - margin)} ${r(y0 - margin)} ${r(w)} ${r(h)}" width="${r(w)}" height="${r(h)}">`,
    `  <title>${xml(title)}</title>`,
    ...body,
    '</svg>',
    '',
  ].join('\n');
}

const num = (x: number) => String(x === 0 ? 0 : x);
const rows = (vs: readonly (readonly number[])[], indent: string) =>
  vs.map((v) => `${indent}[${v.map(num).join(', ')}],`).join('\n');
const vecs = (s: HermiteSpline, f: (i: number) => Float64Array) =>
  Array.from({ length: s.pointCount }, (_, i) => Array.from(f(i)));

function splineSnippet(model: SplineModel, title: string): string {
  const b = built(model);
  const s = b.spline;
  if (!s) return "// The spline needs at least two knots.\nimport { HermiteSpline } from 'hermite';\n";
  const points = vecs(s, (i) => s.knotPoint(i));
  const head = `import { HermiteSpline } from 'hermite';\n\n// ${title}: ${s.pointCount} knots, ${s.segmentCount} segments.\n`;
  if (model.knots.every((k) => k.mode === 'auto')) {
    const opts: Record<string, unknown> = { method: model.rule, ...ruleOptions(model) };
    if (b.alpha > 0) opts.alpha = b.alpha;
    if (b.closed) opts.ends = 'closed';
    const text = Object.entries(opts)
      .map(
        ([k, v]) =>
          `${k}: ${typeof v === 'string' ? `'${v}'` : Array.isArray(v) ? `[${v.map(num).join(', ')}]` : num(v as number)}`,
      )
      .join(', ');
    return `${head}// Tangents: ${RULE_NAMES[model.rule]}.\nconst spline = HermiteSpline.interpolate(\n  [\n${rows(points, '    ')}\n  ],\n  { ${text} },\n);\n`;
  }
  const inT = vecs(s, (i) => s.inTangent(i));
  const outT = vecs(s, (i) => s.outTangent(i));
  const equal = inT.every((v, i) => v[0] === outT[i]![0] && v[1] === outT[i]![1]);
  const tangents = equal
    ? `  tangents: [\n${rows(outT, '    ')}\n  ],\n`
    : `  inTangents: [\n${rows(inT, '    ')}\n  ],\n  outTangents: [\n${rows(outT, '    ')}\n  ],\n`;
  return `${head}// Tangents are dP/du; the auto knots' come from ${RULE_NAMES[model.rule]}.\nconst spline = new HermiteSpline({\n  points: [\n${rows(points, '    ')}\n  ],\n${tangents}  knots: [${Array.from(s.knots, num).join(', ')}],\n  closed: ${b.closed},\n});\n`;
}

function segmentSnippet(s: SegmentModel): string {
  const v = (p: readonly number[]) => `[${p.map(num).join(', ')}]`;
  return `import { HermiteSegment } from 'hermite';\n\n// The TechNote segment: P(t) = b1·P0 + b2·P1 + w·(b3·R0 + b4·R1).\nconst segment = new HermiteSegment({\n  p0: ${v(s.p0)},\n  p1: ${v(s.p1)},\n  r0: ${v(s.r0)},\n  r1: ${v(s.r1)},\n  weight: ${num(s.weight)},\n});\nconst bezier = segment.toBezier(); // [B0, B1, B2, B3], flat\n`;
}

/** A TypeScript snippet that rebuilds the current curve with the library. */
export function typeScriptSnippet(session: Session): string {
  const { doc } = session.content;
  return session.mode === 'segment' ? segmentSnippet(doc.segment) : splineSnippet(doc.spline, doc.title);
}
