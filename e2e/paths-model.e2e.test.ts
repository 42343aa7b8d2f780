/**
 * The editor's document of paths, checked in Node (no browser): the round trip of many paths through the saved
 * document, old single-spline documents as one path, the exactness of transform, reverse, split and join on the
 * curves, copy of partial selections, and the pen's continuation of a first knot.
 */
import { HermitePath, type HermiteSpline } from 'hermite';
import { describe, expect, test } from 'vitest';
import { built } from '../editor/model/build.ts';
import { serialize, sessionFromJSON } from '../editor/model/document.ts';
import { exampleSession } from '../editor/model/example.ts';
import { importText } from '../editor/model/io.ts';
import {
  copiedSubpaths,
  deleteKnots,
  joinEnds,
  pastePath,
  reverseSubpaths,
  rotateAbout,
  splitAt,
  straightenSegments,
  transformKnots,
} from '../editor/model/path-commands.ts';
import { allRefs, reverseSpline, selectRefs } from '../editor/model/paths.ts';
import type { Content, Session, SplineModel } from '../editor/model/types.ts';

const ICON = `<svg xmlns="http://www.w3.org/2000/svg">
  <g transform="translate(10 20) rotate(30)"><path id="ring" fill-rule="evenodd" d="M 0 0 C 40 -20 80 20 120 0 L 120 120 L 0 120 Z M 30 30 L 30 90 Q 60 100 90 90 L 90 30 Z"/></g>
  <path id="open" d="M 200 0 C 220 40 260 40 280 0 S 340 -40 360 0"/>
</svg>`;

const icon = (): Session => importText(ICON, 'icon.svg', exampleSession()).session;
const curve = (m: SplineModel) => built(m).spline!;
const beziers = (s: HermiteSpline) => Array.from({ length: s.segmentCount }, (_, i) => Array.from(s.segmentBezier(i)));

/** Largest difference of two lists of Bézier control points. */
function diff(a: number[][], b: number[][]): number {
  expect(b.length).toBe(a.length);
  return Math.max(...a.flatMap((seg, i) => seg.map((v, k) => Math.abs(v - b[i]![k]!))));
}

describe('the document of paths', () => {
  test('many paths round-trip through the saved document exactly; the active subpath is the spline entry', () => {
    const s = icon();
    const doc = s.content.doc;
    expect(doc.paths.map((p) => [p.name, p.fillRule, p.subpaths.length])).toEqual([
      ['ring', 'evenodd', 2],
      ['open', 'nonzero', 1],
    ]);
    // The imported curves are the library's parse, transforms applied.
    const lib = HermitePath.fromSVGPath(
      'M 0 0 C 40 -20 80 20 120 0 L 120 120 L 0 120 Z M 30 30 L 30 90 Q 60 100 90 90 L 90 30 Z',
    );
    const c = Math.cos(Math.PI / 6);
    const sn = Math.sin(Math.PI / 6);
    const moved = lib.transform([c, sn, -sn, c, 10, 20]);
    // Rotation by 30° and the transform composition round differently in the last bits: 1e-12 of coordinates ~100.
    expect(diff(beziers(moved.subpaths[1]!), beziers(curve(doc.paths[0]!.subpaths[1]!)))).toBeLessThan(1e-10);
    const active = selectRefs(doc, [{ path: 0, sub: 1, index: 2 }]);
    const session = { ...s, content: active };
    const text = serialize(session);
    const json = JSON.parse(text);
    expect(json.splines.map((e: { name: string }) => e.name)).toEqual(['spline', 'segment', 'path0.0', 'path1.0']);
    expect(json.extensions['editor.paths'].paths[0].subpaths).toEqual(['path0.0', 'spline']);
    const back = sessionFromJSON(text, exampleSession());
    expect(back.content).toEqual(session.content);
    expect(serialize(back)).toBe(text);
    // A document of the single-spline editor opens as one path and saves without the extension.
    const one = JSON.parse(serialize(exampleSession()));
    expect(one.extensions['editor.paths']).toBeUndefined();
    expect(sessionFromJSON(one, exampleSession()).content.doc.paths).toHaveLength(1);
  });

  test('a bad editor.paths extension names the part at fault', () => {
    const s = icon();
    const json = JSON.parse(serialize(s));
    json.extensions['editor.paths'].paths[1].subpaths = ['nowhere'];
    expect(() => sessionFromJSON(json, exampleSession())).toThrow(
      'extensions["editor.paths"].paths[1].subpaths[0] names no entry: "nowhere"',
    );
    json.extensions['editor.paths'].paths[1].fillRule = 'odd';
    expect(() => sessionFromJSON(json, exampleSession())).toThrow(
      'extensions["editor.paths"].paths[1].fillRule must be "nonzero" or "evenodd", not "odd"',
    );
  });

  test('a library document of compound paths opens with every path', () => {
    const ring = HermitePath.fromSVGPath('M 0 0 L 10 0 L 10 10 Z M 2 2 L 2 8 L 8 8 Z', { fillRule: 'evenodd' });
    const text = JSON.stringify({
      format: 'hermite',
      version: 1,
      splines: [],
      paths: [{ name: 'ring', path: ring.toJSON() }],
    });
    const s = sessionFromJSON(text, exampleSession());
    expect(s.content.doc.paths.map((p) => [p.name, p.fillRule, p.subpaths.length])).toEqual([['ring', 'evenodd', 2]]);
  });
});

describe('commands on many knots', () => {
  test('an affine map of every knot of a subpath maps its curve exactly', () => {
    const s = icon();
    const c0: Content = s.content;
    const refs = allRefs(c0.doc).filter((r) => r.path === 0);
    const m = rotateAbout(0.7, [50, 50]);
    const edit = transformKnots(c0, refs, m, 'Rotated')!;
    for (const sub of [0, 1]) {
      const before = curve(c0.doc.paths[0]!.subpaths[sub]!);
      const after = curve(edit.content.doc.paths[0]!.subpaths[sub]!);
      // The map of the Bézier control points, to rounding (coordinates ~200: 1e-12 relative).
      const mapped = beziers(before).map((seg) =>
        seg.map((_, k) =>
          k % 2 === 0 ? m[0] * seg[k]! + m[2] * seg[k + 1]! + m[4] : m[1] * seg[k - 1]! + m[3] * seg[k]! + m[5],
        ),
      );
      expect(diff(mapped, beziers(after))).toBeLessThan(1e-9);
    }
    expect(edit.content.doc.paths[1]).toBe(c0.doc.paths[1]);
  });

  test('reverse, split and join keep the curves; straighten makes a line; delete prunes', () => {
    const s = icon();
    const open = s.content.doc.paths[1]!.subpaths[0]!;
    const rev = reverseSpline(open);
    const fwd = beziers(curve(open));
    const back = beziers(curve(rev))
      .reverse()
      .map((seg) => [seg[6]!, seg[7]!, seg[4]!, seg[5]!, seg[2]!, seg[3]!, seg[0]!, seg[1]!]);
    expect(diff(fwd, back)).toBeLessThan(1e-12);
    // Split the open path at its middle knot, then join the two pieces again: the same curve.
    const at = selectRefs(s.content.doc, [{ path: 1, sub: 0, index: 1 }]);
    const split = splitAt(at)!;
    expect(split.content.doc.paths[1]!.subpaths.length).toBe(2);
    const pieces = split.content.doc.paths[1]!.subpaths.flatMap((m) => beziers(curve(m)));
    expect(diff(fwd, pieces)).toBeLessThan(1e-12);
    const ends = selectRefs(split.content.doc, [
      { path: 1, sub: 0, index: 1 },
      { path: 1, sub: 1, index: 0 },
    ]);
    const joined = joinEnds(ends)!;
    expect(joined.content.doc.paths[1]!.subpaths.length).toBe(1);
    expect(diff(fwd, beziers(curve(joined.content.doc.paths[1]!.subpaths[0]!)))).toBeLessThan(1e-12);
    // Reversing a closed subpath keeps its knots' places on the curve.
    const ring = selectRefs(s.content.doc, [{ path: 0, sub: 0, index: 0 }]);
    expect(reverseSubpaths(ring)!.content.doc.paths[0]!.subpaths[0]!.knots[0]).toEqual(
      reverseSpline(s.content.doc.paths[0]!.subpaths[0]!).knots[0],
    );
    // Straighten the first segment of the open path: its control points on the chord, one third apart.
    const first = selectRefs(s.content.doc, [{ path: 1, sub: 0, index: 0 }]);
    const line = beziers(curve(straightenSegments(first)!.content.doc.paths[1]!.subpaths[0]!))[0]!;
    const [x0, y0, , , , , x3, y3] = line;
    const third = [
      x0! + (x3! - x0!) / 3,
      y0! + (y3! - y0!) / 3,
      x0! + (2 * (x3! - x0!)) / 3,
      y0! + (2 * (y3! - y0!)) / 3,
    ];
    expect(diff([line.slice(2, 6)], [third])).toBeLessThan(1e-12);
    // Deleting every knot of a path removes the path.
    const gone = deleteKnots(
      s.content,
      allRefs(s.content.doc).filter((r) => r.path === 1),
    )!;
    expect(gone.content.doc.paths.map((p) => p.name)).toEqual(['ring']);
    expect(gone.content.doc.spline).toBe(gone.content.doc.paths[0]!.subpaths[0]);
  });

  test('a copy of a run of knots has the same shape; a paste is a new path, selected', () => {
    const s = icon();
    const refs = [0, 1].map((index) => ({ path: 1, sub: 0, index }));
    const [run] = copiedSubpaths(s.content.doc, refs);
    expect(run!.knots.length).toBe(2);
    expect(diff([beziers(curve(s.content.doc.paths[1]!.subpaths[0]!))[0]!], beziers(curve(run!)))).toBeLessThan(1e-12);
    const pasted = pastePath(s.content, [run!], [5, 5], 'Pasted')!;
    expect(pasted.content.doc.paths.length).toBe(3);
    expect(pasted.content.doc.active).toEqual({ path: 2, sub: 0 });
    expect(pasted.content.selection).toEqual({
      kind: 'knots',
      items: [
        { path: 2, sub: 0, index: 0 },
        { path: 2, sub: 0, index: 1 },
      ],
    });
  });
});
