import { describe, expect, test } from 'vitest';
import {
  createDocument,
  documentToJSON,
  HermiteJSONRangeError,
  HermiteJSONTypeError,
  HermitePath,
  HermiteSpline,
  parseDocument,
} from '../../src/index.ts';
import { expectJSONError } from '../support/expect-json-error.ts';

const stroke = HermiteSpline.interpolate([
  [0, 0],
  [1, 2],
  [3, 1],
]);
const ring = HermitePath.fromSVGPath('M0 0H10V10H0Z M3 3V7H7V3Z', { fillRule: 'evenodd' });
const arc = HermitePath.fromSVGPath('M0 0A5 5 0 0 1 10 0');

describe('documents with compound paths (the optional `paths` list)', () => {
  test('create → JSON → parse keeps every path, its fill rule, notes and bits', () => {
    const doc = createDocument([{ name: 'stroke', spline: stroke }], {
      meta: { title: 'icons' },
      paths: [
        { name: 'ring', path: ring, meta: { color: '#0a7' } },
        { name: 'arc', path: arc, extensions: { 'app.layer': { visible: true } } },
      ],
    });
    const json = documentToJSON(doc);
    expect(json.paths?.map((p) => p.name)).toEqual(['ring', 'arc']);
    expect(json.paths?.[0]?.path.format).toBe('hermite-path');
    const back = parseDocument(JSON.stringify(json));
    expect(back.paths).toHaveLength(2);
    expect(back.paths![0]!.path).toBeInstanceOf(HermitePath);
    expect(back.paths![0]!.path.fillRule).toBe('evenodd');
    expect(back.paths![0]!.path.toSVGPath()).toBe(ring.toSVGPath());
    expect(back.paths![1]!.extensions).toEqual({ 'app.layer': { visible: true } });
    expect(documentToJSON(back)).toEqual(json);
  });

  test('documents without paths read and write exactly as before', () => {
    const old = { format: 'hermite', version: 1, splines: [{ name: 's', spline: stroke.toJSON() }] };
    const doc = parseDocument(JSON.stringify(old));
    expect(doc.paths).toBeUndefined();
    expect(documentToJSON(doc)).toEqual(old);
  });

  test('strict: paths, names, entries and the path form, each error at its JSON path', () => {
    const base = { format: 'hermite', version: 1, splines: [] };
    const good = { name: 'ring', path: ring.toJSON() };
    expectJSONError(() => parseDocument({ ...base, paths: {} }), HermiteJSONTypeError, 'paths');
    expectJSONError(
      () => parseDocument({ ...base, paths: [good, { ...good }] }),
      HermiteJSONRangeError,
      'paths[1].name',
      /already the name of paths\[0\]/,
    );
    expectJSONError(() => parseDocument({ ...base, paths: [{ ...good, x: 1 }] }), HermiteJSONRangeError, 'paths[0].x');
    expectJSONError(() => parseDocument({ ...base, paths: [{ name: 'a' }] }), HermiteJSONTypeError, 'paths[0].path');
    const bad = JSON.parse(JSON.stringify(good));
    bad.path.subpaths[1].points[0][1] = null;
    expectJSONError(
      () => parseDocument({ ...base, paths: [bad] }),
      HermiteJSONTypeError,
      'paths[0].path.subpaths[1].points[0][1]',
    );
    expectJSONError(
      () => createDocument([], { paths: [{ name: 'x', path: {} as HermitePath }] }),
      HermiteJSONTypeError,
      'options.paths[0].path',
    );
  });
});
