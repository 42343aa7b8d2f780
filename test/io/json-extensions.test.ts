// Document extensions: the structured slot of documents and entries, its round trip and every validation error.
import { describe, expect, test } from 'vitest';
import { createDocument, documentToJSON, parseDocument } from '../../src/hermite-document.ts';
import { HermiteJSONRangeError, HermiteJSONTypeError, JSON_LIMITS } from '../../src/io/json-read.ts';
import type { JSONValue } from '../../src/io/json-value.ts';
import { HermiteSpline } from '../../src/spline.ts';
import { expectJSONError, type JSONErrorClass } from '../support/expect-json-error.ts';
import { type Rng, rng, SEED } from '../support/rng.ts';

type ErrorClass = JSONErrorClass;

const line = () =>
  new HermiteSpline({
    points: [
      [0, 0],
      [1, 2],
    ],
    tangents: [
      [1, 0],
      [1, 0],
    ],
  });
const lineJSON = () => line().toJSON();
/** A document object with the given document and entry extensions. */
const doc = (extensions?: unknown, entry?: unknown) => ({
  format: 'hermite',
  version: 1,
  ...(extensions === undefined ? {} : { extensions }),
  splines: [{ name: 'a', spline: lineJSON(), ...(entry === undefined ? {} : { extensions: entry }) }],
});

/** A random JSON value of depth at most `depth`. */
function randomValue(r: Rng, depth: number): JSONValue {
  const kind = r.int(0, depth > 0 ? 6 : 4);
  if (kind === 0) return null;
  if (kind === 1) return r.next() < 0.5;
  if (kind === 2) return r.uniform(-1e6, 1e6) * 10 ** r.int(-300, 300);
  if (kind === 3) return r.int(-5, 5);
  if (kind === 4) return String.fromCodePoint(...Array.from({ length: r.int(0, 6) }, () => r.int(32, 0x2fff)));
  if (kind === 5) return Array.from({ length: r.int(0, 4) }, () => randomValue(r, depth - 1));
  return Object.fromEntries(Array.from({ length: r.int(0, 4) }, (_, i) => [`k${i}é`, randomValue(r, depth - 1)]));
}

describe('extensions round trip', () => {
  test(`random JSON values come back equal through text, frozen and copied (seed ${SEED})`, () => {
    const r = rng(SEED);
    for (let run = 0; run < 200; run++) {
      const ext = { 'test.a': randomValue(r, 5), 'test.b-c_2.d': randomValue(r, 3) };
      const entryExt = { 'test.entry': randomValue(r, 4) };
      const made = createDocument([{ name: 'a', spline: line(), extensions: entryExt }], { extensions: ext });
      expect(made.extensions, `seed ${SEED} run ${run}`).toEqual(ext);
      expect(made.extensions).not.toBe(ext);
      expect(Object.isFrozen(made.extensions)).toBe(true);
      const json = documentToJSON(made);
      expect(json.extensions).toEqual(ext);
      expect(json.splines[0]!.extensions).toEqual(entryExt);
      const back = parseDocument(JSON.stringify(json));
      expect(back.extensions).toEqual(ext);
      expect(back.splines[0]!.extensions).toEqual(entryExt);
      expect(JSON.stringify(documentToJSON(back))).toBe(JSON.stringify(json));
    }
  });

  test('deep copies: editing the input afterwards changes nothing; nested values are frozen', () => {
    const value = { keys: [[0, 1, 'auto']], wrap: { rotation: ['clamp', 'loop'] } };
    const made = createDocument([{ name: 'a', spline: line() }], { extensions: { 'editor.animation': value } });
    value.keys[0]![0] = 99;
    value.wrap.rotation = [];
    const kept = made.extensions!['editor.animation'] as { keys: number[][]; wrap: { rotation: string[] } };
    expect(kept.keys[0]![0]).toBe(0);
    expect(kept.wrap.rotation).toEqual(['clamp', 'loop']);
    expect(Object.isFrozen(kept.keys[0])).toBe(true);
    expect(Object.isFrozen(kept.wrap)).toBe(true);
  });

  test('a document without extensions is written as before: no extensions key', () => {
    const json = documentToJSON(createDocument([{ name: 'a', spline: line(), meta: { x: 1 } }], { meta: { t: 'x' } }));
    expect(Object.keys(json)).toEqual(['format', 'version', 'meta', 'splines']);
    expect(Object.keys(json.splines[0]!)).toEqual(['name', 'spline', 'meta']);
    const both = documentToJSON(
      createDocument([{ name: 'a', spline: line() }], { meta: { t: 'x' }, extensions: { 'a.b': 1 } }),
    );
    expect(Object.keys(both)).toEqual(['format', 'version', 'meta', 'extensions', 'splines']);
  });

  test('names, depth and sizes exactly at the limits are accepted', () => {
    const name = `a.${'b'.repeat(JSON_LIMITS.maxExtensionNameLength - 2)}`;
    let deep: JSONValue = 1;
    for (let i = 0; i < JSON_LIMITS.maxExtensionDepth; i++) deep = [deep];
    const many = Object.fromEntries(Array.from({ length: JSON_LIMITS.maxExtensions }, (_, i) => [`n.x${i}`, i]));
    const key = 'k'.repeat(JSON_LIMITS.maxExtensionKeyLength);
    const text = 's'.repeat(JSON_LIMITS.maxExtensionStringLength);
    for (const ext of [{ [name]: true }, { 'a.deep': deep }, many, { 'a.key': { [key]: text } }]) {
      expect(parseDocument(doc(ext)).extensions).toEqual(ext);
    }
  });
});

describe('extension errors name the JSON path', () => {
  const R = HermiteJSONRangeError;
  const T = HermiteJSONTypeError;
  class Point {
    x = 1;
  }
  test.each<[string, unknown, ErrorClass, string, RegExp]>([
    ['an array', [], T, 'extensions', /^extensions must be an object, got an array/],
    ['null', null, T, 'extensions', /^extensions must be an object, got null$/],
    [
      'a name without namespace',
      { editor: 1 },
      R,
      'extensions.editor',
      /is not a valid extension name: use 'namespace.name'/,
    ],
    ['an empty part', { 'a..b': 1 }, R, 'extensions["a..b"]', /is not a valid extension name/],
    ['a digit first', { '1a.b': 1 }, R, 'extensions["1a.b"]', /is not a valid extension name/],
    ['a space', { 'a.b c': 1 }, R, 'extensions["a.b c"]', /is not a valid extension name/],
    [
      'a long name',
      { [`a.${'b'.repeat(JSON_LIMITS.maxExtensionNameLength)}`]: 1 },
      R,
      `extensions["a.${'b'.repeat(38)}…"]`,
      /at most JSON_LIMITS.maxExtensionNameLength = 100 characters/,
    ],
    ['undefined', { 'a.b': undefined }, T, 'extensions["a.b"]', /must be a JSON value \(null, a boolean/],
    ['a function', { 'a.b': { f: () => 1 } }, T, 'extensions["a.b"].f', /must be a JSON value/],
    ['a Map', { 'a.b': new Map() }, T, 'extensions["a.b"]', /must be a JSON value .*, got an object$/],
    ['a Date', { 'a.b': [new Date(0)] }, T, 'extensions["a.b"][0]', /must be a JSON value/],
    ['a typed array', { 'a.b': Float64Array.of(1) }, T, 'extensions["a.b"]', /got a Float64Array$/],
    ['a class instance', { 'a.b': new Point() }, T, 'extensions["a.b"]', /must be a JSON value/],
    ['a hole', { 'a.b': Object.assign(new Array(3), { 0: 1, 2: 3 }) }, T, 'extensions["a.b"][1]', /got undefined$/],
    ['NaN', { 'a.b': { x: [0, Number.NaN] } }, R, 'extensions["a.b"].x[1]', /must be a finite number, got NaN$/],
    ['a bigint', { 'a.b': 1n }, T, 'extensions["a.b"]', /must be a JSON value/],
  ])('%s', (_, ext, type, path, message) => {
    expectJSONError(() => parseDocument(doc(ext)), type, path, message);
  });

  test('__proto__, constructor and prototype are refused as names and as keys at any depth', () => {
    for (const key of ['__proto__', 'constructor', 'prototype']) {
      const text = (inner: string) => `{"format":"hermite","version":1,"extensions":${inner},"splines":[]}`;
      expectJSONError(() => parseDocument(text(`{"${key}":1}`)), R, `extensions.${key}`, /is not allowed$/);
      expectJSONError(
        () => parseDocument(text(`{"a.b":{"ok":[{"${key}":{"polluted":true}}]}}`)),
        R,
        `extensions["a.b"].ok[0].${key}`,
        /is not allowed$/,
      );
    }
    expect(({} as { polluted?: boolean }).polluted).toBeUndefined();
  });

  test('1e400 in the text is Infinity and refused with its path', () => {
    const text = `{"format":"hermite","version":1,"extensions":{"a.b":[1e400]},"splines":[]}`;
    expectJSONError(() => parseDocument(text), R, 'extensions["a.b"][0]', /got Infinity$/);
  });

  test(`nesting deeper than JSON_LIMITS.maxExtensionDepth = ${JSON_LIMITS.maxExtensionDepth}, and cycles, are refused unwalked`, () => {
    const text = `{"format":"hermite","version":1,"extensions":{"a.b":${'['.repeat(100_000)}${']'.repeat(100_000)}},"splines":[]}`;
    expectJSONError(
      () => parseDocument(text),
      R,
      `extensions["a.b"]${'[0]'.repeat(JSON_LIMITS.maxExtensionDepth)}`,
      /nests deeper than JSON_LIMITS\.maxExtensionDepth = 32 levels$/,
    );
    const cycle: Record<string, unknown> = {};
    cycle.self = cycle;
    expectJSONError(
      () => createDocument([], { extensions: { 'a.b': cycle as never } }),
      R,
      `options.extensions["a.b"]${'.self'.repeat(JSON_LIMITS.maxExtensionDepth)}`,
      /nests deeper/,
    );
  });

  test('size limits: names per object, values per document (a sparse array is not walked), keys and strings', () => {
    const many = Object.fromEntries(Array.from({ length: JSON_LIMITS.maxExtensions + 1 }, (_, i) => [`n.x${i}`, i]));
    expectJSONError(
      () => parseDocument(doc(many)),
      R,
      'extensions',
      /^extensions has 101 extensions, more than JSON_LIMITS\.maxExtensions = 100$/,
    );
    expectJSONError(
      () => parseDocument(doc({ 'a.b': new Array(JSON_LIMITS.maxExtensionValues) })),
      R,
      'extensions["a.b"]',
      /takes the input past JSON_LIMITS\.maxExtensionValues = 1048576 values in extensions$/,
    );
    // The budget is the whole document's: half in an entry (read first), half in the document, is too much.
    const half = Array.from({ length: JSON_LIMITS.maxExtensionValues / 2 }, () => 0);
    expect(() => parseDocument(doc({ 'a.b': half }))).not.toThrow();
    expectJSONError(
      () => parseDocument(doc({ 'a.b': half }, { 'a.c': half })),
      R,
      'extensions["a.b"]',
      /maxExtensionValues/,
    );
    expectJSONError(
      () => parseDocument(doc({ 'a.b': { ['k'.repeat(JSON_LIMITS.maxExtensionKeyLength + 1)]: 1 } })),
      R,
      `extensions["a.b"].${'k'.repeat(JSON_LIMITS.maxExtensionKeyLength + 1)}`,
      /is a key of 1001 characters, more than JSON_LIMITS\.maxExtensionKeyLength = 1000$/,
    );
    expectJSONError(
      () => parseDocument(doc({ 'a.b': ['s'.repeat(JSON_LIMITS.maxExtensionStringLength + 1)] })),
      R,
      'extensions["a.b"][0]',
      /has 1048577 characters, more than JSON_LIMITS\.maxExtensionStringLength = 1048576$/,
    );
  });

  test('entries and createDocument name their own paths', () => {
    expectJSONError(
      () => parseDocument(doc(undefined, { 'editor.knots': { z: [0, Number.POSITIVE_INFINITY] } })),
      R,
      'splines[0].extensions["editor.knots"].z[1]',
      /^splines\[0\]\.extensions\["editor\.knots"\]\.z\[1\] must be a finite number, got Infinity$/,
    );
    expectJSONError(
      () => createDocument([{ name: 'a', spline: line(), extensions: { x: 1 } }]),
      R,
      'entries[0].extensions.x',
      /is not a valid extension name/,
    );
    expectJSONError(
      () => createDocument([], { extensions: 5 as never }),
      T,
      'options.extensions',
      /must be an object, got 5$/,
    );
    expectJSONError(
      () => documentToJSON({ ...createDocument([]), extensions: { 'a.b': undefined } } as never),
      T,
      'extensions["a.b"]',
      /must be a JSON value/,
    );
  });
});
