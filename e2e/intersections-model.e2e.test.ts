/**
 * The editor's intersections, checked in Node (no browser): the document's count and kinds for shapes with known
 * answers (two crossings of a line through a circle, a figure-eight's one, a touch, an overlap's two ends), the
 * memo per document, the segment limit, and the exactness of the split: every piece lies on the original curve and
 * the pieces' lengths add up to it, for imported (manual) and Catmull–Rom (auto) knots, open and closed.
 */
import type { HermiteSpline } from 'hermite';
import { describe, expect, test } from 'vitest';
import { built } from '../editor/model/build.ts';
import { newKnot } from '../editor/model/commands.ts';
import { exampleSession } from '../editor/model/example.ts';
import { cutSubpath, documentIntersections, splitAtDocIntersections } from '../editor/model/intersections.ts';
import { importText } from '../editor/model/io.ts';
import type { Content, Doc, SplineModel } from '../editor/model/types.ts';

const svg = (body: string) => `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 500 250">${body}</svg>`;
const docOf = (body: string): Doc => importText(svg(body), 'test.svg', exampleSession()).session.content.doc;
const kinds = (doc: Doc, accuracy = 1e-3) => documentIntersections(doc, accuracy).items.map((r) => r.kind);
const curve = (m: SplineModel) => built(m).spline!;

const CIRCLE = '<circle cx="100" cy="100" r="50"/>';
const LINE = '<path d="M 20 70 L 180 90"/>';
const EIGHT = '<path d="M 300 200 C 500 20 250 20 450 200"/>';

/**
 * The pieces trace `whole`: 64 points of each piece lie on it (distance below `tol`) and the lengths add up to its
 * length (within `tol` per piece, the length's accuracy being 1e-9 of it).
 */
function expectTraces(whole: HermiteSpline, pieces: readonly SplineModel[], tol: number): void {
  let sum = 0;
  for (const m of pieces) {
    const s = curve(m);
    expect(s.closed).toBe(false);
    const pts = s.sample(64);
    for (let i = 0; i < 64; i++) expect(whole.distance([pts[2 * i]!, pts[2 * i + 1]!])).toBeLessThan(tol);
    sum += s.length(1e-9);
  }
  expect(Math.abs(sum - whole.length(1e-9))).toBeLessThan(tol * pieces.length);
}

describe('documentIntersections', () => {
  test('a line through a circle crosses it twice; a figure-eight crosses itself once', () => {
    expect(kinds(docOf(CIRCLE + LINE))).toEqual(['crossing', 'crossing']);
    const eight = documentIntersections(docOf(EIGHT), 1e-3).items;
    expect(eight.map((r) => r.kind)).toEqual(['crossing']);
    // Both places are on the one subpath, at two parameters; the loop of this symmetric cubic closes at x = 375.
    expect([eight[0]!.a.sub, eight[0]!.b.sub]).toEqual([0, 0]);
    expect(eight[0]!.a.u).not.toBeCloseTo(eight[0]!.b.u, 3);
    expect(eight[0]!.x).toBeCloseTo(375, 2); // accuracy 1e-3
    expect(kinds(docOf(CIRCLE + LINE + EIGHT))).toHaveLength(3);
  });

  test('a tangent line touches; a line lying along another gives the two ends of the overlap', () => {
    // The circle's lowest point is (100, 150), a knot of its four arcs, where the tangent is horizontal.
    expect(kinds(docOf(`${CIRCLE}<path d="M 0 150 L 200 150"/>`))).toEqual(['touching']);
    expect(kinds(docOf('<path d="M 0 0 L 100 0"/><path d="M 50 0 L 150 0"/>')).sort()).toEqual([
      'overlap-end',
      'overlap-start',
    ]);
  });

  test('hidden paths are left out; results are memoized per document; the segment limit caps and says so', () => {
    const doc = docOf(CIRCLE + LINE);
    expect(documentIntersections(doc, 1e-3)).toBe(documentIntersections(doc, 1e-3));
    const hidden = { ...doc, paths: doc.paths.map((p, i) => (i === 1 ? { ...p, visible: false } : p)) };
    expect(kinds(hidden)).toEqual([]);
    // The circle has 4 segments and the line 1: a limit of 4 searches the circle alone.
    const capped = documentIntersections(doc, 1e-3, 4);
    expect([capped.items.length, capped.searched, capped.total, capped.capped]).toEqual([0, 4, 5, true]);
    expect(documentIntersections(doc, 1e-3).capped).toBe(false);
  });
});

describe('splitting at intersections', () => {
  test('the line and the circle: cut pieces trace the curves exactly; one edit; the active subpath follows', () => {
    const doc = docOf(CIRCLE + LINE);
    const c: Content = {
      doc: { ...doc, active: { path: 1, sub: 0 }, spline: doc.paths[1]!.subpaths[0]! },
      selection: null,
    };
    const edit = splitAtDocIntersections(c, 1e-6)!;
    expect(edit.label).toBe('Split at 2 intersections: 2 more subpaths');
    const after = edit.content.doc;
    expect(after.paths[0]).toBe(doc.paths[0]); // the circle is not a target
    expect(after.paths[1]!.subpaths).toHaveLength(3);
    expect(after.active).toEqual({ path: 1, sub: 0 });
    expect(after.spline).toBe(after.paths[1]!.subpaths[0]);
    // Pieces of straight lines and cubics, cut by de Casteljau at the crossings: on the curve to rounding (1e-9 of ~100).
    expectTraces(curve(doc.paths[1]!.subpaths[0]!), after.paths[1]!.subpaths, 1e-7);
    // The circle (closed) cut at its two crossings: two open arcs.
    const u = documentIntersections(doc, 1e-6).items.map((r) => r.a.u);
    const arcs = cutSubpath(doc.paths[0]!.subpaths[0]!, u)!;
    expect(arcs).toHaveLength(2);
    expectTraces(curve(doc.paths[0]!.subpaths[0]!), arcs, 1e-7);
    // Nothing to split: no edit (no empty undo step).
    expect(splitAtDocIntersections({ doc: docOf(LINE), selection: null }, 1e-6)).toBeNull();
  });

  test('a Catmull–Rom zigzag of auto knots across itself keeps its shape; z is interpolated at the cuts', () => {
    const pts: [number, number][] = [
      [0, 0],
      [100, 100],
      [100, 0],
      [0, 100],
    ];
    const model: SplineModel = {
      knots: pts.map(([x, y], i) => newKnot(x, y, i)),
      closed: false,
      rule: 'catmull-rom',
      alpha: 0.5,
      tension: 0,
    };
    const base = docOf(LINE);
    const doc: Doc = { ...base, paths: [{ ...base.paths[0]!, subpaths: [model] }], spline: model };
    const found = documentIntersections(doc, 1e-6).items;
    expect(found.map((r) => r.kind)).toEqual(['crossing']);
    const edit = splitAtDocIntersections({ doc, selection: null }, 1e-6)!;
    const pieces = edit.content.doc.paths[0]!.subpaths;
    expect(pieces).toHaveLength(3);
    expectTraces(curve(model), pieces, 1e-7);
    // Every knot of the pieces is manual, so no later rule evaluation moves them; the cut knots' z lie between.
    expect(pieces.flatMap((p) => p.knots).every((k) => k.mode !== 'auto')).toBe(true);
    for (const k of pieces.flatMap((p) => p.knots)) expect(k.z >= 0 && k.z <= 3).toBe(true);
  });
});
