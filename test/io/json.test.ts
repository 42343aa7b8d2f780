// JSON input and output: exact round trips of splines and documents, and every validation error with its JSON path.
import { describe, expect, test } from 'vitest';
import {
  createDocument,
  documentToJSON,
  type HermiteDocument,
  parseDocument,
  splineFromJSON,
} from '../../src/hermite-document.ts';
import {
  checkWritable,
  SPLINE_FORMAT,
  type SplineJSON,
  splineOptionsFromJSON,
  splineToJSON,
} from '../../src/io/json.ts';
import { DOCUMENT_FORMAT } from '../../src/io/json-document.ts';
import {
  HermiteJSONRangeError,
  HermiteJSONSyntaxError,
  HermiteJSONTypeError,
  JSON_LIMITS,
} from '../../src/io/json-read.ts';
import { dataOf, HermiteSpline } from '../../src/spline.ts';
import { thrown } from '../support/assert.ts';
import { expectJSONError, type JSONErrorClass } from '../support/expect-json-error.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

/** A coordinate of varied magnitude: plain, integer, tiny, subnormal, large. */
function value(r: Rng): number {
  const kind = r.int(0, 5);
  if (kind === 0) return r.uniform(-10, 10);
  if (kind === 1) return r.int(-5, 5);
  if (kind === 2) return r.uniform(-1, 1) * 10 ** r.int(-300, -100);
  if (kind === 3) return r.next() < 0.5 ? 5e-324 : -Number.MIN_VALUE * r.int(1, 1000);
  // Large, but within MAX_COORDINATE = 1e100 once tangents are multiplied by knot intervals ≤ 10 and combined
  // (≤ 6×) into power coefficients (issue 15 item 6 lowered the accepted range from ~1e308 to 1e100).
  if (kind === 4) return r.uniform(-1, 1) * 10 ** r.int(50, 97);
  return r.uniform(-1, 1) / 3;
}

function vectors(r: Rng, n: number, d: number): number[][] {
  return Array.from({ length: n }, () => Array.from({ length: d }, () => value(r)));
}

/** A random spline: 1–4-D, open or closed, C1 or broken tangents, default or random knots. */
function randomSpline(r: Rng): HermiteSpline {
  const d = r.int(1, 4);
  const closed = r.next() < 0.5;
  const n = r.int(2, 9);
  const points = vectors(r, n, d);
  let knots: number[] | undefined;
  if (r.next() < 0.7) {
    knots = [r.uniform(-100, 100)];
    for (let i = 1; i < (closed ? n + 1 : n); i++) knots.push(knots[i - 1]! + r.uniform(1e-3, 10));
  }
  if (r.next() < 0.5) return new HermiteSpline({ points, tangents: vectors(r, n, d), knots, closed });
  return new HermiteSpline({ points, inTangents: vectors(r, n, d), outTangents: vectors(r, n, d), knots, closed });
}

function bitsEqual(a: Float64Array, b: Float64Array): boolean {
  return a.length === b.length && a.every((x, i) => Object.is(x, b[i]));
}

/** Fails unless the two splines have the same dimension, closure, knots, points and tangents, bit for bit. */
function expectSameSpline(actual: HermiteSpline, expected: HermiteSpline, what = 'spline'): void {
  expect(actual.dimension, `${what}.dimension`).toBe(expected.dimension);
  expect(actual.closed, `${what}.closed`).toBe(expected.closed);
  expect(actual.pointCount, `${what}.pointCount`).toBe(expected.pointCount);
  expect(bitsEqual(actual.knots, expected.knots), `${what}.knots`).toBe(true);
  for (let i = 0; i < expected.pointCount; i++) {
    expect(bitsEqual(actual.knotPoint(i), expected.knotPoint(i)), `${what}.knotPoint(${i})`).toBe(true);
    expect(bitsEqual(actual.inTangent(i), expected.inTangent(i)), `${what}.inTangent(${i})`).toBe(true);
    expect(bitsEqual(actual.outTangent(i), expected.outTangent(i)), `${what}.outTangent(${i})`).toBe(true);
  }
}

type ErrorClass = JSONErrorClass;

const LINE: SplineJSON = {
  format: 'hermite-spline',
  version: 1,
  dimension: 2,
  closed: false,
  knots: [0, 1, 3],
  points: [
    [0, 0],
    [1, 2],
    [3, 1],
  ],
  tangents: [
    [1, 0],
    [1, 1],
    [0, 1],
  ],
};

/** A deep copy of `LINE` (or of `base`) as mutable plain data, with `patch` applied. */
function spline(patch: Record<string, unknown> = {}, base: object = LINE): Record<string, unknown> {
  return { ...JSON.parse(JSON.stringify(base)), ...patch };
}

function documentWith(entries: unknown[]): Record<string, unknown> {
  return { format: 'hermite', version: 1, splines: entries };
}

/** A valid document of four entries whose third has `entry` patched in. */
function docWithThird(patch: Record<string, unknown>): Record<string, unknown> {
  const entries: Record<string, unknown>[] = ['a', 'b', 'c', 'd'].map((name) => ({ name, spline: spline() }));
  entries[2] = { ...entries[2], ...patch };
  return documentWith(entries);
}

describe('splineToJSON / splineFromJSON round trips', () => {
  test('random splines in 1–4-D, open and closed, C1 and broken, come back bit for bit', () => {
    withSeed(SEED, () => {
      const r = rng(SEED);
      for (let i = 0; i < 300; i++) {
        const s = randomSpline(r);
        const json = splineToJSON(dataOf(s));
        expectSameSpline(splineFromJSON(json), s, `object ${i}`);
        const text = JSON.stringify(json);
        expectSameSpline(splineFromJSON(JSON.parse(text)), s, `parsed ${i}`);
        expectSameSpline(splineFromJSON(text), s, `text ${i}`);
        expectSameSpline(new HermiteSpline(splineOptionsFromJSON(text)), s, `options ${i}`);
        expect(JSON.stringify(splineToJSON(dataOf(splineFromJSON(text))))).toBe(text);
      }
    });
  });

  test('splineToJSON writes tangents for a C1 spline and inTangents/outTangents for a broken one', () => {
    const c1 = HermiteSpline.interpolate([[0], [1], [3], [2]], { method: 'catmull-rom' });
    const json = splineToJSON(dataOf(c1));
    expect(Object.keys(json)).toEqual(['format', 'version', 'dimension', 'closed', 'knots', 'points', 'tangents']);
    const kb = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 1],
        [3, 0],
      ],
      { method: 'kochanek-bartels', continuity: 0.5 },
    );
    const broken = splineToJSON(dataOf(kb));
    expect(broken.tangents).toBeUndefined();
    expect(broken.inTangents).toHaveLength(3);
    expect(broken.outTangents).toHaveLength(3);
    expectSameSpline(splineFromJSON(broken), kb);
  });

  test('splineToJSON gives the documented form', () => {
    const s = new HermiteSpline({ points: LINE.points, tangents: LINE.tangents!, knots: LINE.knots });
    expect(splineToJSON(dataOf(s))).toEqual(LINE);
    const closed = new HermiteSpline({
      points: [[0], [1]],
      inTangents: [[1], [2]],
      outTangents: [[3], [4]],
      closed: true,
    });
    expect(splineToJSON(dataOf(closed))).toEqual({
      format: 'hermite-spline',
      version: 1,
      dimension: 1,
      closed: true,
      knots: [0, 1, 2],
      points: [[0], [1]],
      inTangents: [[1], [2]],
      outTangents: [[3], [4]],
    });
  });

  test('closed and knots may be omitted: false and 0, 1, 2, …', () => {
    const { closed: _c, knots: _k, ...bare } = LINE;
    const s = splineFromJSON(bare);
    expect(s.closed).toBe(false);
    expect(Array.from(s.knots)).toEqual([0, 1, 2]);
    expect(Array.from(splineFromJSON({ ...bare, closed: true }).knots)).toEqual([0, 1, 2, 3]);
  });

  test('−0 survives the object form; through JSON text it reads back as 0 (JSON has no −0)', () => {
    const s = new HermiteSpline({ points: [[-0], [1]], tangents: [[1], [-0]], knots: [-0, 1] });
    expectSameSpline(splineFromJSON(splineToJSON(dataOf(s))), s);
    const viaText = splineFromJSON(JSON.stringify(splineToJSON(dataOf(s))));
    expect(Object.is(viaText.knotPoint(0)[0], 0)).toBe(true);
    expect(Object.is(viaText.knots[0], 0)).toBe(true);
  });

  test('extreme doubles round trip through text exactly', () => {
    const xs = [
      1e100 / 8, // MAX_COORDINATE / 8: its coefficients 3(x1 − x0) stay within MAX_COORDINATE (was Number.MAX_VALUE / 8 before issue 15 item 6)
      -Number.MIN_VALUE,
      5e-324,
      2 ** -1074 * 3,
      0.1 + 0.2,
      1 / 3,
      -1e-300,
      2 ** 53 + 2,
    ];
    const points = xs.map((x) => [x, -x]);
    const s = new HermiteSpline({ points, tangents: points.map(() => [0, 0]) });
    expectSameSpline(splineFromJSON(JSON.stringify(splineToJSON(dataOf(s)))), s);
  });

  test('the parsed spline owns its data: changing the JSON afterwards changes nothing', () => {
    const json = spline();
    const s = splineFromJSON(json);
    (json.points as number[][])[0]![0] = 99;
    expect(s.knotPoint(0)[0]).toBe(0);
  });
});

describe('documents', () => {
  function sampleDocument(): HermiteDocument {
    const points = [
      [0, 0.6],
      [2.4, 1.2],
      [6, 2.8],
      [4.7, 4.4],
    ];
    return createDocument(
      [
        {
          name: 'stroke',
          spline: HermiteSpline.interpolate(points, { method: 'catmull-rom', alpha: 0.5 }),
          interpolation: { method: 'catmull-rom', alpha: 0.5 },
          meta: { color: '#0a7', locked: false, width: 1.5, note: null },
        },
        {
          name: 'loop',
          spline: HermiteSpline.interpolate(points, {
            method: 'kochanek-bartels',
            closed: true,
            tension: [0, 0.1, 0.2, 0.3],
            bias: 0.5,
          }),
          interpolation: { method: 'kochanek-bartels', tension: [0, 0.1, 0.2, 0.3], bias: 0.5 },
        },
        {
          name: 'clamped',
          spline: HermiteSpline.interpolate(points, {
            method: 'natural',
            ends: [
              [1, 0],
              [0, 1],
            ],
          }),
          interpolation: {
            method: 'natural',
            ends: [
              [1, 0],
              [0, 1],
            ],
          },
        },
        { name: 'bare', spline: new HermiteSpline({ points: [[0], [1]], tangents: [[1], [1]] }) },
      ],
      { meta: { title: 'Cursive e', activeSpline: 'stroke' } },
    );
  }

  test('createDocument → documentToJSON → JSON text → parseDocument is exact', () => {
    const doc = sampleDocument();
    const json = documentToJSON(doc);
    expect(json.format).toBe(DOCUMENT_FORMAT);
    expect(json.splines.map((e) => e.spline.format)).toEqual(Array(4).fill(SPLINE_FORMAT));
    const text = JSON.stringify(json);
    for (const input of [text, JSON.parse(text), json]) {
      const back = parseDocument(input);
      expect(back.meta).toEqual(doc.meta);
      expect(back.splines.map((e) => e.name)).toEqual(['stroke', 'loop', 'clamped', 'bare']);
      back.splines.forEach((e, i) => {
        const original = doc.splines[i]!;
        expectSameSpline(e.spline, original.spline, e.name);
        expect(e.interpolation).toEqual(original.interpolation);
        expect(e.meta).toEqual(original.meta);
      });
      expect(JSON.stringify(documentToJSON(back))).toBe(text);
    }
  });

  test('random documents round trip through text', () => {
    withSeed(SEED, () => {
      const r = rng(SEED + 7);
      for (let i = 0; i < 30; i++) {
        const splines = Array.from({ length: r.int(0, 5) }, (_, k) => ({ name: `s${k}`, spline: randomSpline(r) }));
        const text = JSON.stringify(documentToJSON(createDocument(splines)));
        const back = parseDocument(text);
        back.splines.forEach((e, k) => {
          expectSameSpline(e.spline, splines[k]!.spline, e.name);
        });
      }
    });
  });

  test('documents and entries are frozen; an empty document is valid', () => {
    const doc = sampleDocument();
    expect(Object.isFrozen(doc)).toBe(true);
    expect(Object.isFrozen(doc.splines)).toBe(true);
    expect(Object.isFrozen(doc.splines[0])).toBe(true);
    expect(Object.isFrozen(doc.splines[0]!.meta)).toBe(true);
    expect(Object.isFrozen(doc.splines[1]!.interpolation!.tension)).toBe(true);
    expect(parseDocument('{"format":"hermite","version":1,"splines":[]}').splines).toEqual([]);
  });

  test('the interpolation record replays: re-interpolating gives the stored spline', () => {
    const doc = parseDocument(JSON.stringify(documentToJSON(sampleDocument())));
    for (const { spline: s, interpolation } of doc.splines) {
      if (interpolation === undefined) continue;
      const points = Array.from({ length: s.pointCount }, (_, i) => s.knotPoint(i));
      const knots = interpolation.alpha === undefined ? s.knots : undefined;
      expectSameSpline(HermiteSpline.interpolate(points, { ...interpolation, closed: s.closed, knots }), s);
    }
  });

  test('createDocument copies its inputs', () => {
    const tension = [0, 0.5, 0];
    const meta: Record<string, string> = { a: 'x' };
    const s = HermiteSpline.interpolate([[0], [1], [2]], { method: 'cardinal', tension });
    const doc = createDocument([{ name: 'n', spline: s, interpolation: { method: 'cardinal', tension }, meta }]);
    tension[0] = 1;
    meta.a = 'y';
    expect(doc.splines[0]!.interpolation!.tension).toEqual([0, 0.5, 0]);
    expect(doc.splines[0]!.meta).toEqual({ a: 'x' });
  });
});

describe('spline validation errors name the JSON path', () => {
  test.each<[string, unknown, ErrorClass, string, RegExp]>([
    ['null', null, HermiteJSONTypeError, '', /^spline must be an object, got null$/],
    ['an array', [], HermiteJSONTypeError, '', /^spline must be an object, got an array/],
    ['no format', spline({ format: undefined }), HermiteJSONTypeError, 'format', /^format is required/],
    ['a format number', spline({ format: 1 }), HermiteJSONTypeError, 'format', /^format must be 'hermite-spline'/],
    ['an unknown format', spline({ format: 'x' }), HermiteJSONRangeError, 'format', /got "x"$/],
    ['a document format', spline({ format: 'hermite' }), HermiteJSONRangeError, 'format', /parseDocument/],
    ['no version', spline({ version: undefined }), HermiteJSONTypeError, 'version', /^version is required/],
    ['version "1"', spline({ version: '1' }), HermiteJSONTypeError, 'version', /^version must be the number 1/],
    [
      'version 2',
      spline({ version: 2, extra: true }),
      HermiteJSONRangeError,
      'version',
      /^version 2 is not supported: this library reads 'hermite-spline' version 1$/,
    ],
    ['an unknown key', spline({ color: 'red' }), HermiteJSONRangeError, 'color', /^color is not a known key; expected/],
    ['an odd key', spline({ 'a b': 1 }), HermiteJSONRangeError, '["a b"]', /^\["a b"\] is not a known key/],
    ['constructor', spline({ constructor: {} }), HermiteJSONRangeError, 'constructor', /^constructor is not allowed$/],
    ['prototype', spline({ prototype: 1 }), HermiteJSONRangeError, 'prototype', /^prototype is not allowed$/],
    ['no dimension', spline({ dimension: undefined }), HermiteJSONTypeError, 'dimension', /^dimension is required/],
    ['dimension "2"', spline({ dimension: '2' }), HermiteJSONTypeError, 'dimension', /must be an integer in \[1, 64\]/],
    ['dimension 0', spline({ dimension: 0 }), HermiteJSONRangeError, 'dimension', /in \[1, 64\], got 0$/],
    ['dimension 1.5', spline({ dimension: 1.5 }), HermiteJSONRangeError, 'dimension', /got 1\.5$/],
    ['dimension 65', spline({ dimension: 65 }), HermiteJSONRangeError, 'dimension', /got 65$/],
    [
      'dimension 3',
      spline({ dimension: 3 }),
      HermiteJSONRangeError,
      'points[0]',
      /has 2 coordinates, expected dimension = 3/,
    ],
    [
      'closed "yes"',
      spline({ closed: 'yes' }),
      HermiteJSONTypeError,
      'closed',
      /^closed must be a boolean, got "yes"$/,
    ],
    ['no points', spline({ points: undefined }), HermiteJSONTypeError, 'points', /^points is required/],
    ['points {}', spline({ points: {} }), HermiteJSONTypeError, 'points', /^points must be an array, got an object$/],
    [
      'one point',
      spline({ points: [[0, 0]], tangents: [[0, 0]], knots: [0] }),
      HermiteJSONRangeError,
      'points',
      /at least 2 points, got 1/,
    ],
    [
      'a point "p"',
      spline({ points: [[0, 0], 'p', [3, 1]] }),
      HermiteJSONTypeError,
      'points[1]',
      /must be an array, got "p"$/,
    ],
    [
      'a short point',
      spline({ points: [[0, 0], [1], [3, 1]] }),
      HermiteJSONRangeError,
      'points[1]',
      /has 1 coordinates, expected dimension = 2/,
    ],
    [
      'a string coordinate',
      spline({
        points: [
          [0, 0],
          [1, 'x'],
          [3, 1],
        ],
      }),
      HermiteJSONTypeError,
      'points[1][1]',
      /^points\[1\]\[1\] must be a finite number, got "x"$/,
    ],
    [
      'a null coordinate',
      spline({
        points: [
          [0, 0],
          [1, null],
          [3, 1],
        ],
      }),
      HermiteJSONTypeError,
      'points[1][1]',
      /got null$/,
    ],
    [
      'NaN',
      spline({
        points: [
          [0, 0],
          [1, Number.NaN],
          [3, 1],
        ],
      }),
      HermiteJSONRangeError,
      'points[1][1]',
      /must be a finite number, got NaN$/,
    ],
    [
      'Infinity',
      spline({
        tangents: [
          [1, 0],
          [1, 1],
          [0, -Infinity],
        ],
      }),
      HermiteJSONRangeError,
      'tangents[2][1]',
      /got -Infinity$/,
    ],
    [
      'no tangents',
      spline({ tangents: undefined }),
      HermiteJSONTypeError,
      'tangents',
      /^tangents is required: .*inTangents and outTangents/,
    ],
    [
      'inTangents alone',
      spline({ tangents: undefined, inTangents: LINE.tangents }),
      HermiteJSONTypeError,
      'outTangents',
      /^outTangents is required/,
    ],
    [
      'outTangents alone',
      spline({ tangents: undefined, outTangents: LINE.tangents }),
      HermiteJSONTypeError,
      'inTangents',
      /^inTangents is required/,
    ],
    [
      'both forms',
      spline({ inTangents: LINE.tangents, outTangents: LINE.tangents }),
      HermiteJSONRangeError,
      'inTangents',
      /cannot be given with tangents/,
    ],
    [
      'two tangents',
      spline({
        tangents: [
          [1, 0],
          [1, 1],
        ],
      }),
      HermiteJSONRangeError,
      'tangents',
      /must hold 3 tangents, one per point, got 2/,
    ],
    [
      'a short out-tangent',
      spline({ tangents: undefined, inTangents: LINE.tangents, outTangents: [[1, 0], [1], [0, 1]] }),
      HermiteJSONRangeError,
      'outTangents[1]',
      /has 1 coordinates/,
    ],
    ['knots "0,1,3"', spline({ knots: '0,1,3' }), HermiteJSONTypeError, 'knots', /must be an array, got "0,1,3"$/],
    [
      'two knots',
      spline({ knots: [0, 1] }),
      HermiteJSONRangeError,
      'knots',
      /must hold 3 knots, one per point, got 2$/,
    ],
    [
      'three knots closed',
      spline({ closed: true }),
      HermiteJSONRangeError,
      'knots',
      /must hold 4 knots, one per point and one more for a closed spline, got 3$/,
    ],
    [
      'equal knots',
      spline({ knots: [0, 1, 1] }),
      HermiteJSONRangeError,
      'knots[2]',
      /^knots\[2\] = 1 must be greater than knots\[1\] = 1: knots must be strictly increasing$/,
    ],
    ['a knot "2"', spline({ knots: [0, 1, '2'] }), HermiteJSONTypeError, 'knots[2]', /got "2"$/],
    [
      'a knot span overflow',
      spline({ knots: [-1e308, 1e308, 1.5e308] }),
      HermiteJSONRangeError,
      'knots[1]',
      /^knots\[1\] − knots\[0\] overflows to Infinity$/,
    ],
    [
      'a coefficient overflow',
      spline({
        knots: [0, 1e10, 2e10],
        tangents: [
          [1e300, 0],
          [1, 1],
          [0, 1],
        ],
      }),
      HermiteJSONRangeError,
      '',
      /^spline segment 0 .*overflows/,
    ],
  ])('%s', (_, input, type, path, message) => {
    expectJSONError(() => splineFromJSON(input), type, path, message);
  });

  test('__proto__ from JSON.parse is an own key, and is rejected without polluting Object.prototype', () => {
    const text = `{"__proto__": {"polluted": true}, ${JSON.stringify(LINE).slice(1)}`;
    const obj = JSON.parse(text);
    expect(Object.keys(obj)).toContain('__proto__');
    expectJSONError(() => splineFromJSON(obj), HermiteJSONRangeError, '__proto__', /^__proto__ is not allowed$/);
    expectJSONError(() => splineFromJSON(text), HermiteJSONRangeError, '__proto__', /^__proto__ is not allowed$/);
    expect(({} as { polluted?: boolean }).polluted).toBeUndefined();
  });

  test('inherited properties do not count', () => {
    const inherited = Object.create(spline());
    expectJSONError(() => splineFromJSON(inherited), HermiteJSONTypeError, 'format', /^format is required/);
  });

  test('the error classes are TypeError, RangeError and SyntaxError, with a path', () => {
    const t = new HermiteJSONTypeError('a.b', 'a.b must be x');
    expect(t).toBeInstanceOf(TypeError);
    expect(t.name).toBe('HermiteJSONTypeError');
    expect(new HermiteJSONRangeError('', 'r')).toBeInstanceOf(RangeError);
    expect(new HermiteJSONSyntaxError('s', 3)).toBeInstanceOf(SyntaxError);
    expect(new HermiteJSONSyntaxError('s', 3).path).toBe('');
  });
});

describe('JSON text', () => {
  test('malformed text is a HermiteJSONSyntaxError with the position', () => {
    for (const f of [splineFromJSON, parseDocument, splineOptionsFromJSON]) {
      const error = thrown(() => f('{"format": "hermite", ]'));
      expect(error).toBeInstanceOf(HermiteJSONSyntaxError);
      expect((error as HermiteJSONSyntaxError).position).toBe(22);
      expect((error as Error).message).toMatch(/^(spline|document): the input is not valid JSON: /);
      expect((error as Error).cause).toBeInstanceOf(SyntaxError);
    }
    expectJSONError(() => parseDocument(''), HermiteJSONSyntaxError, '', /not valid JSON/);
  });

  test('a leading byte-order mark is skipped', () => {
    expect(parseDocument('\ufeff{"format":"hermite","version":1,"splines":[]}').splines).toEqual([]);
  });

  test('1e400 parses to Infinity and is rejected with its path', () => {
    const text = JSON.stringify(LINE).replace('[1,2]', '[1,1e400]');
    expectJSONError(() => splineFromJSON(text), HermiteJSONRangeError, 'points[1][1]', /got Infinity$/);
  });

  test(`text longer than JSON_LIMITS.maxLength = ${JSON_LIMITS.maxLength} is rejected before parsing`, () => {
    const long = ' '.repeat(JSON_LIMITS.maxLength + 1);
    expectJSONError(
      () => parseDocument(long),
      HermiteJSONRangeError,
      '',
      /more than JSON_LIMITS\.maxLength = 16777216/,
    );
    expectJSONError(() => splineFromJSON(long), HermiteJSONRangeError, '', /^spline: the JSON text has 16777217/);
  });

  test('deep nesting is not recursed into: the schema fixes the depth', () => {
    const deep = `${'['.repeat(100_000)}${']'.repeat(100_000)}`;
    expectJSONError(() => parseDocument(deep), HermiteJSONTypeError, '', /^document must be an object, got an array/);
    const doc = `{"format":"hermite","version":1,"meta":{"a":${deep}},"splines":[]}`;
    expectJSONError(() => parseDocument(doc), HermiteJSONTypeError, 'meta.a', /must be a string, a finite number/);
  });
});

describe('document validation errors name the JSON path', () => {
  const entry = (patch: Record<string, unknown> = {}) => ({ name: 'e', spline: spline(), ...patch });
  test.each<[string, unknown, ErrorClass, string, RegExp]>([
    ['null', null, HermiteJSONTypeError, '', /^document must be an object, got null$/],
    ['a number', 3, HermiteJSONTypeError, '', /^document must be an object, got 3$/],
    ['no format', { version: 1, splines: [] }, HermiteJSONTypeError, 'format', /^format is required: 'hermite'$/],
    [
      'a spline format',
      { ...LINE },
      HermiteJSONRangeError,
      'format',
      /got "hermite-spline" \(that is a single spline: read it with splineFromJSON\)$/,
    ],
    [
      'an unknown format',
      { format: 'svg', version: 1, splines: [] },
      HermiteJSONRangeError,
      'format',
      /^format must be 'hermite', got "svg"$/,
    ],
    [
      'version 2 with new keys',
      { format: 'hermite', version: 2, layers: [] },
      HermiteJSONRangeError,
      'version',
      /^version 2 is not supported: this library reads 'hermite' version 1$/,
    ],
    [
      'version 1.5',
      { format: 'hermite', version: 1.5, splines: [] },
      HermiteJSONRangeError,
      'version',
      /^version 1\.5 is not supported/,
    ],
    ['version null', { format: 'hermite', version: null, splines: [] }, HermiteJSONTypeError, 'version', /got null$/],
    [
      'an unknown key',
      { ...documentWith([]), layers: [] },
      HermiteJSONRangeError,
      'layers',
      /^layers is not a known key; expected one of format, version, meta, extensions, splines, paths$/,
    ],
    ['no splines', { format: 'hermite', version: 1 }, HermiteJSONTypeError, 'splines', /^splines is required/],
    [
      'splines {}',
      documentWith({} as unknown as unknown[]),
      HermiteJSONTypeError,
      'splines',
      /must be an array, got an object/,
    ],
    [
      'an entry null',
      documentWith([entry(), null]),
      HermiteJSONTypeError,
      'splines[1]',
      /^splines\[1\] must be an object, got null$/,
    ],
    [
      'an entry key',
      docWithThird({ color: 1 }),
      HermiteJSONRangeError,
      'splines[2].color',
      /expected one of name, spline, interpolation, meta, extensions$/,
    ],
    [
      'no name',
      docWithThird({ name: undefined }),
      HermiteJSONTypeError,
      'splines[2].name',
      /^splines\[2\]\.name is required: a string$/,
    ],
    ['a name 7', docWithThird({ name: 7 }), HermiteJSONTypeError, 'splines[2].name', /must be a string, got 7$/],
    ['an empty name', docWithThird({ name: '' }), HermiteJSONRangeError, 'splines[2].name', /at least 1 character/],
    [
      'a long name',
      docWithThird({ name: 'n'.repeat(1001) }),
      HermiteJSONRangeError,
      'splines[2].name',
      /has 1001 characters, more than JSON_LIMITS\.maxNameLength = 1000/,
    ],
    [
      'a duplicate name',
      docWithThird({ name: 'a' }),
      HermiteJSONRangeError,
      'splines[2].name',
      /= "a" is already the name of splines\[0\]$/,
    ],
    [
      'no spline',
      docWithThird({ spline: undefined }),
      HermiteJSONTypeError,
      'splines[2].spline',
      /is required: a 'hermite-spline' object$/,
    ],
    [
      'a spline string',
      docWithThird({ spline: 'M0 0' }),
      HermiteJSONTypeError,
      'splines[2].spline',
      /must be an object, got "M0 0"$/,
    ],
    [
      'a bad coordinate',
      docWithThird({
        spline: spline({
          points: [
            [0, 0],
            [1, 2],
            [3, 1],
            [4, 4],
            [5, 5],
            [6, 'x'],
          ],
          tangents: Array(6).fill([0, 0]),
          knots: undefined,
        }),
      }),
      HermiteJSONTypeError,
      'splines[2].spline.points[5][1]',
      /^splines\[2\]\.spline\.points\[5\]\[1\] must be a finite number, got "x"$/,
    ],
    [
      'a spline version',
      docWithThird({ spline: spline({ version: 3 }) }),
      HermiteJSONRangeError,
      'splines[2].spline.version',
      /^splines\[2\]\.spline\.version 3 is not supported/,
    ],
    [
      'a spline key',
      docWithThird({ spline: spline({ name: 'x' }) }),
      HermiteJSONRangeError,
      'splines[2].spline.name',
      /is not a known key/,
    ],
    [
      'interpolation []',
      docWithThird({ interpolation: [] }),
      HermiteJSONTypeError,
      'splines[2].interpolation',
      /must be an object, got an array/,
    ],
    [
      'no method',
      docWithThird({ interpolation: {} }),
      HermiteJSONTypeError,
      'splines[2].interpolation.method',
      /is required: one of 'catmull-rom', /,
    ],
    [
      'method 3',
      docWithThird({ interpolation: { method: 3 } }),
      HermiteJSONTypeError,
      'splines[2].interpolation.method',
      /got 3$/,
    ],
    [
      'method "bezier"',
      docWithThird({ interpolation: { method: 'bezier' } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.method',
      /must be one of .*'natural'.*, got "bezier"$/,
    ],
    [
      'tension for catmull-rom',
      docWithThird({ interpolation: { method: 'catmull-rom', tension: 0.5 } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.tension',
      /is not a known key; expected one of method, alpha, ends$/,
    ],
    [
      'knots in interpolation',
      docWithThird({ interpolation: { method: 'natural', knots: [0, 1, 2] } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.knots',
      /is not a known key/,
    ],
    [
      'alpha 2',
      docWithThird({ interpolation: { method: 'catmull-rom', alpha: 2 } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.alpha',
      /must be in \[0, 1\], got 2$/,
    ],
    [
      'alpha "½"',
      docWithThird({ interpolation: { method: 'catmull-rom', alpha: '½' } }),
      HermiteJSONTypeError,
      'splines[2].interpolation.alpha',
      /must be a finite number/,
    ],
    [
      'tension "x"',
      docWithThird({ interpolation: { method: 'cardinal', tension: 'x' } }),
      HermiteJSONTypeError,
      'splines[2].interpolation.tension',
      /must be a number or an array of 3 numbers, got "x"$/,
    ],
    [
      'tension of 2',
      docWithThird({ interpolation: { method: 'cardinal', tension: [0, 1] } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.tension',
      /must be one number or 3 numbers, one per point, got 2$/,
    ],
    [
      'bias 2',
      docWithThird({ interpolation: { method: 'kochanek-bartels', bias: [0, 2, 0] } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.bias[1]',
      /must be in \[-1, 1\], got 2$/,
    ],
    [
      'ends "loose"',
      docWithThird({ interpolation: { method: 'natural', ends: 'loose' } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.ends',
      /must be 'natural', 'not-a-knot' or \[startTangent, endTangent\], got "loose"$/,
    ],
    [
      'ends 1',
      docWithThird({ interpolation: { method: 'natural', ends: 1 } }),
      HermiteJSONTypeError,
      'splines[2].interpolation.ends',
      /got 1$/,
    ],
    [
      'ends of 1',
      docWithThird({ interpolation: { method: 'natural', ends: [[0, 0]] } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.ends',
      /must be \[startTangent, endTangent\]/,
    ],
    [
      'a short end',
      docWithThird({ interpolation: { method: 'natural', ends: [[0, 0], [1]] } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.ends[1]',
      /has 1 coordinates, expected dimension = 2$/,
    ],
    [
      'not-a-knot for catmull-rom',
      docWithThird({ interpolation: { method: 'catmull-rom', ends: 'not-a-knot' } }),
      HermiteJSONRangeError,
      'splines[2].interpolation.ends',
      /is not supported by method 'catmull-rom'$/,
    ],
    [
      'ends on a closed spline',
      docWithThird({
        spline: spline({ closed: true, knots: [0, 1, 2, 3] }),
        interpolation: { method: 'natural', ends: 'natural' },
      }),
      HermiteJSONRangeError,
      'splines[2].interpolation.ends',
      /must be omitted for a closed spline/,
    ],
    [
      'a rule that cannot apply',
      docWithThird({
        spline: spline({
          closed: true,
          knots: [0, 1, 2],
          points: [
            [0, 0],
            [1, 1],
          ],
          tangents: [
            [0, 0],
            [0, 0],
          ],
        }),
        interpolation: { method: 'catmull-rom' },
      }),
      HermiteJSONRangeError,
      'splines[2].interpolation',
      /^splines\[2\]\.interpolation cannot be applied to this spline: points must hold at least 3 points/,
    ],
    [
      'alpha on coincident points',
      docWithThird({
        spline: spline({
          points: [
            [0, 0],
            [0, 0],
            [3, 1],
          ],
        }),
        interpolation: { method: 'catmull-rom', alpha: 0.5 },
      }),
      HermiteJSONRangeError,
      'splines[2].interpolation',
      /cannot be applied to this spline: points\[0\] and points\[1\] coincide/,
    ],
    ['meta []', docWithThird({ meta: [] }), HermiteJSONTypeError, 'splines[2].meta', /must be an object, got an array/],
    [
      'a nested meta',
      docWithThird({ meta: { a: { b: 1 } } }),
      HermiteJSONTypeError,
      'splines[2].meta.a',
      /must be a string, a finite number, a boolean or null, got an object$/,
    ],
    ['meta NaN', docWithThird({ meta: { a: Number.NaN } }), HermiteJSONRangeError, 'splines[2].meta.a', /got NaN$/],
    [
      'meta constructor',
      docWithThird({ meta: { constructor: 'x' } }),
      HermiteJSONRangeError,
      'splines[2].meta.constructor',
      /is not allowed$/,
    ],
    [
      'meta empty key',
      docWithThird({ meta: { '': 1 } }),
      HermiteJSONRangeError,
      'splines[2].meta[""]',
      /meta keys have 1 to 100 characters$/,
    ],
    [
      'meta long string',
      docWithThird({ meta: { a: 's'.repeat(10_001) } }),
      HermiteJSONRangeError,
      'splines[2].meta.a',
      /more than JSON_LIMITS\.maxMetaStringLength = 10000$/,
    ],
    [
      'meta 101 keys',
      { ...documentWith([]), meta: Object.fromEntries(Array.from({ length: 101 }, (_, i) => [`k${i}`, i])) },
      HermiteJSONRangeError,
      'meta',
      /^meta has 101 keys, more than JSON_LIMITS\.maxMetaKeys = 100$/,
    ],
  ])('%s', (_, input, type, path, message) => {
    expectJSONError(() => parseDocument(input), type, path, message);
  });

  test('__proto__ is rejected at every level, from JSON text and from JSON.parse', () => {
    const cases: [string, string][] = [
      ['{"__proto__":{},"format":"hermite","version":1,"splines":[]}', '__proto__'],
      ['{"format":"hermite","version":1,"splines":[{"__proto__":{"x":1},"name":"a"}]}', 'splines[0].__proto__'],
      [
        `{"format":"hermite","version":1,"splines":[{"name":"a","spline":{"__proto__":[],${JSON.stringify(LINE).slice(1)}}]}`,
        'splines[0].spline.__proto__',
      ],
      [
        `{"format":"hermite","version":1,"splines":[{"name":"a","spline":${JSON.stringify(LINE)},"interpolation":{"method":"natural","__proto__":1}}]}`,
        'splines[0].interpolation.__proto__',
      ],
      [
        `{"format":"hermite","version":1,"splines":[{"name":"a","spline":${JSON.stringify(LINE)},"meta":{"__proto__":"x"}}]}`,
        'splines[0].meta.__proto__',
      ],
    ];
    for (const [text, path] of cases) {
      const message = new RegExp(`^${path.replace(/[[\].]/g, '\\$&')} is not allowed$`);
      expectJSONError(() => parseDocument(text), HermiteJSONRangeError, path, message);
      expectJSONError(() => parseDocument(JSON.parse(text)), HermiteJSONRangeError, path, message);
    }
    expect(({} as { x?: unknown }).x).toBeUndefined();
  });
});

describe('limits', () => {
  test(`more than JSON_LIMITS.maxSplines = ${JSON_LIMITS.maxSplines} entries`, () => {
    const splines = new Array(JSON_LIMITS.maxSplines + 1);
    expectJSONError(
      () => parseDocument(documentWith(splines)),
      HermiteJSONRangeError,
      'splines',
      /^splines has 10001 splines, more than JSON_LIMITS\.maxSplines = 10000$/,
    );
  });

  test(`more than JSON_LIMITS.maxPoints = ${JSON_LIMITS.maxPoints} points (a sparse array is not walked)`, () => {
    const points = new Array(JSON_LIMITS.maxPoints + 1);
    expectJSONError(
      () => splineFromJSON(spline({ points })),
      HermiteJSONRangeError,
      'points',
      /^points has 1000001 points, more than JSON_LIMITS\.maxPoints = 1000000$/,
    );
  });

  test(`more than JSON_LIMITS.maxNumbers = ${JSON_LIMITS.maxNumbers} numbers, before any is read`, () => {
    const count = 140_000;
    const input = spline({ dimension: 64, points: new Array(count), tangents: new Array(count), knots: undefined });
    expectJSONError(
      () => splineFromJSON(input),
      HermiteJSONRangeError,
      '',
      /^spline takes the input past JSON_LIMITS\.maxNumbers/,
    );
    // Across a document, the count is cumulative.
    const big = spline({ dimension: 64, points: new Array(70_000), tangents: new Array(70_000), knots: undefined });
    const doc = documentWith([{ name: 'a', spline: big }]);
    expectJSONError(
      () => parseDocument(doc),
      HermiteJSONTypeError,
      'splines[0].spline.points[0]',
      /must be an array, got undefined/,
    );
    const two = documentWith(['a', 'b'].map((name) => ({ name, spline: big })));
    (two.splines as { spline: unknown }[])[0]!.spline = spline();
    expectJSONError(() => parseDocument(two), HermiteJSONTypeError, 'splines[1].spline.points[0]', /got undefined/);
  });

  test('writers enforce the limits too, so everything written can be read', () => {
    const d = JSON_LIMITS.maxDimension + 1;
    const wide = new HermiteSpline({
      points: [Array(d).fill(0), Array(d).fill(1)],
      tangents: [Array(d).fill(0), Array(d).fill(0)],
    });
    expectJSONError(
      () => splineToJSON(dataOf(wide)),
      HermiteJSONRangeError,
      '',
      /^spline has dimension 65, more than JSON_LIMITS\.maxDimension = 64$/,
    );
    expectJSONError(
      () => createDocument([{ name: 'w', spline: wide }]),
      HermiteJSONRangeError,
      'entries[0].spline',
      /^entries\[0\]\.spline has dimension 65/,
    );
    expect(() => checkWritable(dataOf(wide), 'x', 'spline')).toThrow(/^x has dimension 65/);
    // Finite input whose coefficients overflow never becomes a spline, so it can never be written.
    expect(
      () => new HermiteSpline({ points: [[0], [1], [2]], tangents: [[0], [0], [1e308]], knots: [0, 1, 11] }),
    ).toThrow(/segment 1 overflows/);
  });
});

describe('createDocument and documentToJSON validate their input', () => {
  const s = new HermiteSpline({ points: [[0], [1]], tangents: [[1], [1]] });
  test.each<[string, () => unknown, ErrorClass, string, RegExp]>([
    [
      'entries {}',
      () => createDocument({} as never),
      HermiteJSONTypeError,
      'entries',
      /^entries must be an array, got an object$/,
    ],
    [
      'a JSON spline',
      () => createDocument([{ name: 'a', spline: LINE as never }]),
      HermiteJSONTypeError,
      'entries[0].spline',
      /must be a HermiteSpline, got an object$/,
    ],
    [
      'a duplicate name',
      () =>
        createDocument([
          { name: 'a', spline: s },
          { name: 'a', spline: s },
        ]),
      HermiteJSONRangeError,
      'entries[1].name',
      /is already the name of entries\[0\]$/,
    ],
    [
      'an unknown option',
      () => createDocument([], { title: 'x' } as never),
      HermiteJSONRangeError,
      'options.title',
      /is not a known key; expected one of meta, extensions, paths$/,
    ],
    [
      'bad options.meta',
      () => createDocument([], { meta: { a: [] as never } }),
      HermiteJSONTypeError,
      'options.meta.a',
      /got an array of length 0$/,
    ],
    [
      'a bad interpolation',
      () => createDocument([{ name: 'a', spline: s, interpolation: { method: 'spline' as never } }]),
      HermiteJSONRangeError,
      'entries[0].interpolation.method',
      /got "spline"$/,
    ],
    [
      'a tampered document',
      () => documentToJSON({ ...createDocument([]), extra: 1 } as never),
      HermiteJSONRangeError,
      'extra',
      /^extra is not a known key/,
    ],
    [
      'a document of JSON splines',
      () => documentToJSON(documentWith([{ name: 'a', spline: LINE }]) as never),
      HermiteJSONTypeError,
      'splines[0].spline',
      /must be a HermiteSpline/,
    ],
  ])('%s', (_, f, type, path, message) => {
    expectJSONError(f, type, path, message);
  });
});
