/**
 * The editor's model, checked in Node (no browser): undo history, commands, the document round trip, import and
 * export text. It lives in the e2e project because the unit project only collects test/**; it needs no page.
 */
import { readFileSync } from 'node:fs';
import { fromSVGPath, HermiteSegment, HermiteSpline, parseDocument, splineFromJSON, TANGENT_METHODS } from 'hermite';
import { describe, expect, test } from 'vitest';
import { built, builtSegment } from '../editor/model/build.ts';
import {
  addKnot,
  type Edit,
  insertKnotAt,
  moveKnot,
  removeKnot,
  setClosed,
  setHandle,
  setKnotMode,
  setKnotTCB,
  setKnotZ,
  setRule,
  setWeight,
} from '../editor/model/commands.ts';
import { APP_VERSION, serialize, sessionFromJSON, toJSONDocument } from '../editor/model/document.ts';
import { EXAMPLE_CORNER, exampleSession } from '../editor/model/example.ts';
import { HISTORY_LIMIT, History } from '../editor/model/history.ts';
import { importText, svgFile, typeScriptSnippet } from '../editor/model/io.ts';
import { singlePathDoc } from '../editor/model/paths.ts';
import { Store } from '../editor/model/store.ts';
import type { Session } from '../editor/model/types.ts';

const apply = (s: Session, e: Edit | null): Session => (e ? { ...s, content: e.content } : s);
const roundTrip = (s: Session) => sessionFromJSON(serialize(s), exampleSession());

function segmentsOf(s: HermiteSpline): number[][] {
  return Array.from({ length: s.segmentCount }, (_, i) => Array.from(s.segmentBezier(i)));
}

describe('history', () => {
  test(`keeps ${HISTORY_LIMIT} steps, undoes and redoes all of them, and drops the oldest beyond`, () => {
    const h = new History(0);
    for (let i = 1; i <= HISTORY_LIMIT; i++) h.push(i, `step ${i}`);
    expect(h.depth).toBe(HISTORY_LIMIT);
    for (let i = HISTORY_LIMIT; i >= 1; i--) {
      expect(h.undo()).toBe(`step ${i}`);
      expect(h.present).toBe(i - 1);
    }
    expect(h.undo()).toBeNull();
    for (let i = 1; i <= HISTORY_LIMIT; i++) expect(h.redo()).toBe(`step ${i}`);
    expect(h.present).toBe(HISTORY_LIMIT);
    h.push(HISTORY_LIMIT + 1, 'one more');
    expect(h.depth).toBe(HISTORY_LIMIT);
    let undone = 0;
    while (h.undo() !== null) undone++;
    expect(undone).toBe(HISTORY_LIMIT);
    expect(h.present).toBe(1); // step 0 → 1 was dropped
  });

  test('one gesture (a merge key) is one step; seal starts a new one; a new push clears redo', () => {
    const h = new History('a');
    h.push('b', 'drag', 'g1');
    h.push('c', 'drag', 'g1');
    h.push('d', 'drag', 'g1');
    expect(h.depth).toBe(1);
    h.seal();
    h.push('e', 'drag', 'g1');
    expect(h.depth).toBe(2);
    expect(h.undo()).toBe('drag');
    expect(h.present).toBe('d');
    h.undo();
    expect(h.present).toBe('a');
    expect(h.canRedo).toBe(true);
    h.push('x', 'other');
    expect(h.canRedo).toBe(false);
  });

  test('the store makes 1,000 knot moves undoable one by one, with labels', () => {
    const store = new Store(exampleSession());
    const start = serialize(store.session);
    for (let i = 0; i < HISTORY_LIMIT; i++) {
      const k = store.content.doc.spline.knots[2]!;
      store.apply(moveKnot(store.content, 2, [k.x + 1, k.y]));
    }
    expect(store.content.doc.spline.knots[2]!.x).toBe(560 + HISTORY_LIMIT);
    expect(store.history.undoLabel).toBe('Moved P2');
    for (let i = 0; i < HISTORY_LIMIT; i++) expect(store.undo()).toBe('Moved P2');
    expect(store.undo()).toBeNull();
    expect(serialize(store.session)).toBe(start);
    for (let i = 0; i < HISTORY_LIMIT; i++) store.redo();
    expect(store.content.doc.spline.knots[2]!.x).toBe(560 + HISTORY_LIMIT);
  });
});

describe('the built spline', () => {
  test('auto knots take the rule’s tangents; a manual knot overrides them with its own', () => {
    const session = exampleSession();
    const model = session.content.doc.spline;
    const b = built(model);
    const auto = HermiteSpline.interpolate(
      model.knots.map((k) => [k.x, k.y]),
      { method: 'catmull-rom', alpha: 0.5 },
    );
    expect(Array.from(b.knots)).toEqual(Array.from(auto.knots));
    for (let i = 0; i < model.knots.length; i++) {
      if (i === EXAMPLE_CORNER) continue;
      expect(Array.from(b.spline!.outTangent(i))).toEqual(Array.from(auto.outTangent(i)));
    }
    const corner = model.knots[EXAMPLE_CORNER]!;
    const h = b.knots[EXAMPLE_CORNER + 1]! - b.knots[EXAMPLE_CORNER]!;
    expect(b.spline!.outTangent(EXAMPLE_CORNER)[0]).toBeCloseTo(corner.outR[0] / h, 12);
    expect(b.spline!.continuityAt(EXAMPLE_CORNER)).toBe('G0');
  });

  test('G0 → C1 is the library’s withContinuity(i, "C1")', () => {
    const s = exampleSession();
    const before = built(s.content.doc.spline).spline!;
    const after = apply(s, setKnotMode(s.content, EXAMPLE_CORNER, 'C1'));
    const spline = built(after.content.doc.spline).spline!;
    expect(spline.continuityAt(EXAMPLE_CORNER)).toMatch(/^C[12]$/);
    expect(spline.toSVGPath()).toBe(before.withContinuity(EXAMPLE_CORNER, 'C1').toSVGPath());
  });

  test('dragging a handle of a G1 knot turns the other handle and keeps its length', () => {
    const s0 = exampleSession();
    const s1 = apply(s0, setKnotMode(s0.content, 3, 'G1'));
    const k1 = s1.content.doc.spline.knots[3]!;
    const s2 = apply(s1, setHandle(s1.content, 3, 'out', [0, 300], false));
    const k2 = s2.content.doc.spline.knots[3]!;
    expect(k2.outR).toEqual([0, 300]);
    expect(k2.inR[0]).toBeCloseTo(0, 9);
    expect(k2.inR[1]).toBeCloseTo(Math.hypot(...k1.inR), 9);
    expect(built(s2.content.doc.spline).spline!.continuityAt(3)).toBe('G1');
  });

  test.each([
    ['catmull-rom', 0.37],
    ['catmull-rom', 0.1],
    ['catmull-rom', 0.95],
    ['akima', 0.3],
    ['cardinal', 0.12],
  ] as const)(
    'inserting a knot (%s, at %f of the domain) keeps the shape exactly and puts the knot on the curve',
    (rule, f) => {
      let s0 = exampleSession();
      s0 = apply(s0, setRule(s0.content, rule));
      const b0 = built(s0.content.doc.spline).spline!;
      const u = f * b0.domain[1];
      const s1 = apply(s0, insertKnotAt(s0.content, u));
      const model = s1.content.doc.spline;
      expect(model.knots).toHaveLength(9);
      const b1 = built(model).spline!;
      const seg = b0.locate(u).segment;
      const p = b0.point(u);
      expect(model.knots[seg + 1]!.x).toBeCloseTo(p[0]!, 9);
      expect(model.knots[seg + 1]!.y).toBeCloseTo(p[1]!, 9);
      for (let j = 0; j <= 400; j++) {
        const q = b0.point((j / 400) * b0.domain[1]);
        expect(b1.distance(q)).toBeLessThan(1e-7);
      }
      for (let j = 0; j <= 400; j++) {
        const q = b1.point((j / 400) * b1.domain[1]);
        expect(b0.distance(q)).toBeLessThan(1e-7);
      }
    },
  );

  test('a knot’s TCB changes only the two segments that meet there', () => {
    let s = exampleSession();
    s = apply(s, setRule(s.content, 'kochanek-bartels'));
    const before = segmentsOf(built(s.content.doc.spline).spline!);
    s = apply(s, setKnotTCB(s.content, 3, 'tension', 0.8));
    const after = segmentsOf(built(s.content.doc.spline).spline!);
    const changed = before.map((seg, i) => seg.some((v, k) => v !== after[i]![k]));
    expect(changed).toEqual(before.map((_, i) => i === 2 || i === 3));
  });

  test('every tangent rule builds the example, open and closed, without a fallback', () => {
    for (const rule of TANGENT_METHODS) {
      for (const closed of [false, true]) {
        let s = exampleSession();
        s = apply(s, setRule(s.content, rule));
        if (closed) s = apply(s, setClosed(s.content, true));
        const b = built(s.content.doc.spline);
        expect(b.warning, `${rule} closed=${closed}`).toBeNull();
        expect(b.spline!.segmentCount).toBe(closed ? 8 : 7);
        expect(b.spline!.closed).toBe(closed);
      }
    }
  });

  test('coincident knots with α > 0 fall back to even spacing with a warning instead of failing', () => {
    let s = exampleSession();
    const last = s.content.doc.spline.knots.at(-1)!;
    s = apply(s, addKnot(s.content, [last.x, last.y]));
    const b = built(s.content.doc.spline);
    expect(b.spline).not.toBeNull();
    expect(b.alpha).toBe(0);
    expect(b.warning).toMatch(/coincide/);
    expect(() => roundTrip(s)).not.toThrow();
  });
});

describe('the document', () => {
  test('round-trips exactly: document, rule, modes, handles, TCB, view, selection, mode and overlays', () => {
    let s = exampleSession();
    s = apply(s, setRule(s.content, 'kochanek-bartels'));
    s = apply(s, setKnotTCB(s.content, 2, 'bias', -0.4));
    s = apply(s, setKnotMode(s.content, 4, 'G1'));
    s = apply(s, insertKnotAt(s.content, 1.234));
    s = apply(s, setClosed(s.content, true));
    s = apply(s, setWeight(s.content, 2.25));
    s = {
      ...s,
      content: { ...s.content, selection: { kind: 'out', index: 4 } },
      views: { spline: { cx: 12.5, cy: -3.25, scale: 1.75 }, segment: null },
      overlays: { ...s.overlays, comb: true, ticks: true },
      mode: 'segment',
    };
    const text = serialize(s);
    const back = sessionFromJSON(text, exampleSession());
    expect(serialize(back)).toBe(text);
    expect(back).toEqual(s);
    // It is a valid library document whose spline is the one drawn.
    const doc = parseDocument(text);
    expect(doc.splines[0]!.spline.toSVGPath()).toBe(built(s.content.doc.spline).spline!.toSVGPath());
    expect(doc.splines[0]!.interpolation?.method).toBe('kochanek-bartels');
  });

  test('a library document made by a rule opens with auto knots; edited tangents stay exactly', () => {
    const points = [
      [0, 0],
      [100, 50],
      [200, 0],
      [300, 80],
    ];
    const rule = HermiteSpline.interpolate(points, { method: 'cardinal', tension: 0.5 });
    const json = {
      format: 'hermite',
      version: 1,
      splines: [{ name: 'a', spline: rule.toJSON(), interpolation: { method: 'cardinal', tension: 0.5 } }],
    };
    const opened = sessionFromJSON(json, exampleSession());
    expect(opened.content.doc.spline.knots.every((k) => k.mode === 'auto')).toBe(true);
    expect(opened.content.doc.spline.rule).toBe('cardinal');
    expect(built(opened.content.doc.spline).spline!.toSVGPath()).toBe(rule.toSVGPath());

    const edited = rule.withTangent(1, 'out', [500, -20]);
    const json2 = { ...json, splines: [{ ...json.splines[0]!, spline: edited.toJSON() }] };
    const opened2 = sessionFromJSON(json2, exampleSession());
    expect(opened2.content.doc.spline.knots.map((k) => k.mode)).toEqual(['auto', 'G0', 'auto', 'auto']);
    expect(built(opened2.content.doc.spline).spline!.toSVGPath()).toBe(edited.toSVGPath());
  });

  test('the snapshot is the library’s JSON document', () => {
    const snap = toJSONDocument(exampleSession());
    expect(snap.format).toBe('hermite');
    expect(snap.splines.map((e) => e.name)).toEqual(['spline', 'segment']);
    expect(snap.meta?.app).toBe('hermite-editor');
  });
});

describe('documents saved before document extensions (app version 1)', () => {
  const fixture = (name: string) => readFileSync(new URL(`../test/fixtures/editor/${name}`, import.meta.url), 'utf8');
  // Saved by the editor of app version 1 (every structured part as chunked text in meta: anim and handles are
  // continued in anim.1 and handles.1), with the session that editor opened it as.
  const v1 = fixture('editor-v1.hermite.json');
  // The single-spline editor's session, and that spline as the one path of a document of paths.
  const single: Session = JSON.parse(fixture('editor-v1.session.json'));
  // The fixture is the record of what that editor opened; overlays added since open off (here: intersections).
  const opened: Session = {
    ...single,
    overlays: { ...single.overlays, intersections: false },
    content: { ...single.content, doc: singlePathDoc(single.content.doc) },
  };

  test('an old document opens as the editor that saved it opened it, and is saved again as version 2', () => {
    const meta = JSON.parse(v1).meta;
    expect(meta.appVersion).toBe(1);
    expect(typeof meta['anim.1']).toBe('string');
    const session = sessionFromJSON(v1, exampleSession());
    expect(session).toEqual(opened);
    const text = serialize(session);
    const json = JSON.parse(text);
    expect(json.meta.appVersion).toBe(APP_VERSION);
    expect(Object.keys(json.meta).some((k) => /^(anim|track|graphWindow)(\.\d+)?$/.test(k))).toBe(false);
    expect(Object.keys(json.splines[0].meta)).toEqual(['role', 'alpha', 'tension', 'closed']);
    expect(Object.keys(json.extensions)).toEqual(['editor.animation', 'editor.graphWindow']);
    expect(Object.keys(json.splines[0].extensions['editor.knots'])).toEqual(['modes', 'handles', 'z', 'tcb']);
    const again = sessionFromJSON(text, exampleSession());
    expect(again).toEqual(opened);
    expect(serialize(again)).toBe(text);
  });

  test('errors in an old document still name the meta key', () => {
    const edit = (
      f: (doc: { meta: Record<string, unknown>; splines: { meta: Record<string, unknown> }[] }) => void,
    ) => {
      const doc = JSON.parse(v1);
      f(doc);
      return () => sessionFromJSON(doc, exampleSession());
    };
    expect(
      edit((d) => {
        d.meta.anim = '[]';
        delete d.meta['anim.1'];
      }),
    ).toThrow('meta.anim must be an object');
    expect(
      edit((d) => {
        d.splines[0]!.meta.handles = '{';
      }),
    ).toThrow('splines[spline].meta.handles is not valid JSON text');
    expect(
      edit((d) => {
        d.splines[0]!.meta.knotModes = 'aa';
      }),
    ).toThrow(/^splines\[spline\]\.meta\.knotModes must have one of "a01c" per knot \(320 knots\)$/);
    // Without appVersion (the earliest documents) the meta form is read too.
    expect(
      edit((d) => {
        delete d.meta.appVersion;
      })(),
    ).toEqual(opened);
  });

  test('a version-2 document names the extension in its errors', () => {
    const json = JSON.parse(serialize(sessionFromJSON(v1, exampleSession())));
    const bad = (f: (d: typeof json) => void) => {
      const d = structuredClone(json);
      f(d);
      return () => sessionFromJSON(d, exampleSession());
    };
    expect(bad((d) => (d.extensions['editor.animation'] = []))).toThrow(
      'extensions["editor.animation"] must be an object',
    );
    expect(bad((d) => (d.extensions['editor.animation'].scale[0][0] = 1e9))).toThrow(
      'extensions["editor.animation"].scale[1] must have finite t and v, in increasing time',
    );
    expect(bad((d) => (d.splines[0].extensions['editor.knots'].modes = 'a'))).toThrow(
      'splines[spline].extensions["editor.knots"].modes must have one of "a01c" per knot (320 knots)',
    );
    expect(bad((d) => (d.splines[0].extensions['editor.knots'].handles = { 1: [0] }))).toThrow(
      'splines[spline].extensions["editor.knots"].handles["1"] must be 4 finite numbers',
    );
    // The meta strings of version 1 are not read in a version-2 document.
    expect(bad((d) => (d.meta.anim = '[]'))()).toEqual(opened);
    // A bad window is a view, not an error: it is dropped.
    expect(bad((d) => (d.extensions['editor.graphWindow'].t1 = -5))().graph).toBeUndefined();
  });
});

describe('import and export', () => {
  const current = exampleSession();

  test('SVG path data and SVG files open with the exact curve; markup is only scanned as text', () => {
    const d = 'M10 20 C 40 0 80 0 110 20 S 180 60 200 20 L 240 40';
    const expected = fromSVGPath(d)[0]!.toSVGPath();
    const a = importText(d, 'pasted text', current);
    expect(built(a.session.content.doc.spline).spline!.toSVGPath()).toBe(expected);
    const file = `<?xml version="1.0"?><!-- <path d="M0 0 L 1 1"/> --><svg xmlns="http://www.w3.org/2000/svg"><script>alert(1)</script><path fill="none" d="${d.replace('S', '&#83;')}"/><path d='M 0 0 L 5 5'/></svg>`;
    const b = importText(file, 'icon.svg', current);
    expect(built(b.session.content.doc.spline).spline!.toSVGPath()).toBe(expected);
    // Every <path> is a path of the document now (the comment's is not: markup is scanned as text).
    expect(b.label).toBe('Imported icon.svg: 2 paths, 2 subpaths, 6 knots');
    expect(b.session.content.doc.paths.map((p) => p.subpaths.length)).toEqual([1, 1]);
  });

  test('bad input throws the library’s message', () => {
    const msg = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        return (e as Error).message;
      }
      return 'no error';
    };
    expect(msg(() => importText('M 0 0 L 10 x', 'p', current))).toBe(msg(() => fromSVGPath('M 0 0 L 10 x')));
    const bad = '{"format":"hermite","version":2,"splines":[]}';
    expect(msg(() => importText(bad, 'f.json', current))).toBe(msg(() => parseDocument(bad)));
    expect(msg(() => importText('{"format": "hermite", ', 'f.json', current))).toBe(
      msg(() => parseDocument('{"format": "hermite", ')),
    );
    const spline =
      '{"format":"hermite-spline","version":1,"dimension":2,"points":[[0,0],[1,"x"]],"tangents":[[1,0],[1,0]]}';
    expect(msg(() => importText(spline, 's.json', current))).toBe(msg(() => splineFromJSON(spline)));
  });

  test('the SVG file’s path is exactly toSVGPath, and the snippet rebuilds the same curve', () => {
    for (const s of [current, apply(current, setKnotMode(current.content, 2, 'G0'))]) {
      const spline = built(s.content.doc.spline).spline!;
      const file = svgFile(spline, 'A <title> & "quotes"');
      expect(/<path d="([^"]*)"/.exec(file)![1]).toBe(spline.toSVGPath());
      expect(file).toContain('A &lt;title&gt; &amp; &quot;quotes&quot;');
      const code = typeScriptSnippet(s).replace(/^import .*$/m, '');
      const rebuilt = new Function('HermiteSpline', `${code}\nreturn spline;`)(HermiteSpline) as HermiteSpline;
      expect(rebuilt.toSVGPath()).toBe(spline.toSVGPath());
    }
    const seg = { ...current, mode: 'segment' as const };
    const code = typeScriptSnippet(seg).replace(/^import .*$/m, '');
    const rebuilt = new Function('HermiteSegment', `${code}\nreturn segment;`)(HermiteSegment) as HermiteSegment;
    expect(Array.from(rebuilt.toBezier())).toEqual(Array.from(builtSegment(seg.content.doc.segment).toBezier()));
  });
});

describe('knot heights (the 3D sweep)', () => {
  test('setKnotZ is one step, round-trips in the editor.knots extension (z), and old documents load with z = 0', () => {
    const s = exampleSession();
    expect(s.content.doc.spline.knots.every((k) => k.z === 0)).toBe(true);
    expect(setKnotZ(s.content, 1, 0)).toBeNull();
    const edit = setKnotZ(s.content, 1, 42.5)!;
    const s2: Session = { ...s, content: edit.content };
    const knotsOf = (session: Session) =>
      toJSONDocument(session).splines.find((e) => e.name === 'spline')!.extensions!['editor.knots'] as {
        z?: number[];
      };
    expect(knotsOf(s2).z![1]).toBe(42.5);
    expect(roundTrip(s2).content.doc.spline.knots.map((k) => k.z)).toEqual(
      edit.content.doc.spline.knots.map((k) => k.z),
    );
    expect(knotsOf(s).z).toBeUndefined();
    expect(roundTrip(s).content.doc.spline.knots.every((k) => k.z === 0)).toBe(true);
  });

  test('an inserted knot takes its height linearly between its neighbours; moves and deletes keep heights', () => {
    const s = exampleSession();
    let c = setKnotZ(s.content, 0, 10)!.content;
    c = setKnotZ(c, 1, 30)!.content;
    const b = built(c.doc.spline);
    const u = (b.knots[0]! + b.knots[1]!) / 2;
    const ins = insertKnotAt(c, u)!.content;
    const zs = ins.doc.spline.knots.map((k) => k.z);
    expect(zs[0]).toBe(10);
    expect(zs[1]).toBeCloseTo(20, 12);
    expect(zs[2]).toBe(30);
    expect(moveKnot(ins, 2, [1, 2])!.content.doc.spline.knots[2]!.z).toBe(30);
    expect(removeKnot(ins, 1)!.content.doc.spline.knots.map((k) => k.z)).toEqual([10, 30, ...zs.slice(3)]);
  });

  test('a spline of one knot keeps its height through a save (meta.soloKnot x,y,z)', () => {
    const s = exampleSession();
    const one = { ...s.content.doc.spline, knots: [{ ...s.content.doc.spline.knots[0]!, z: 12.5 }] };
    const s1: Session = { ...s, content: { ...s.content, doc: { ...s.content.doc, spline: one } } };
    const back = roundTrip(s1).content.doc.spline.knots;
    expect(back.map((k) => [k.x, k.y, k.z])).toEqual([[one.knots[0]!.x, one.knots[0]!.y, 12.5]]);
    const flat = { ...one, knots: [{ ...one.knots[0]!, z: 0 }] };
    const s0: Session = { ...s, content: { ...s.content, doc: { ...s.content.doc, spline: flat } } };
    expect(toJSONDocument(s0).meta!.soloKnot).toBe(`${flat.knots[0]!.x},${flat.knots[0]!.y}`);
    expect(roundTrip(s0).content.doc.spline.knots[0]!.z).toBe(0);
  });
});
