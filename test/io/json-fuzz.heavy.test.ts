// Fuzzing the JSON importers: 10⁴ random and mutated documents and splines, as JSON text and as objects, fed to
// parseDocument and splineFromJSON. The only allowed outcomes are a valid result (finite data, writable and readable
// again) or the documented errors: HermiteJSONTypeError / HermiteJSONRangeError whose message starts with their
// `path` (or the root's name), and HermiteJSONSyntaxError for text that is not JSON. Anything else fails, with the
// seed and the input.
// Heavy: measured alone (one worker, CPU time) the 10⁴ inputs take 1.4–1.7 s (8.7 s on the busy 2-core machine of
// issue 11) and the valid documents 0.25–0.4 s; the heavy project's timeout in vite.config.ts is set with a margin
// over the slowest heavy test.
import { describe, expect, test } from 'vitest';
import { documentToJSON, type HermiteDocument, parseDocument, splineFromJSON } from '../../src/hermite-document.ts';
import { splineToJSON } from '../../src/io/json.ts';
import type { SplineInterpolation } from '../../src/io/json-entry.ts';
import { HermiteJSONRangeError, HermiteJSONSyntaxError, HermiteJSONTypeError } from '../../src/io/json-read.ts';
import { dataOf, HermiteSpline } from '../../src/spline.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

const pick = <T>(r: Rng, list: readonly T[]): T => list[r.int(0, list.length - 1)]!;

function deepArray(levels: number): unknown {
  let a: unknown = [];
  for (let i = 0; i < levels; i++) a = [a];
  return a;
}

/** Values that break a document, made fresh on every call (so no mutation can link two inputs). */
const JUNK: readonly (() => unknown)[] = [
  () => null,
  () => undefined,
  () => Number.NaN,
  () => Infinity,
  () => -Infinity,
  () => -0,
  () => 1e308,
  () => -1e308,
  () => 5e-324,
  () => 2,
  () => 0.5,
  () => -1,
  () => 1.5,
  () => 65,
  () => '',
  () => 'x',
  () => '1',
  () => 'hermite',
  () => 'hermite-spline',
  () => 'natural',
  () => true,
  () => false,
  () => ({}),
  () => [],
  () => [[]],
  () => [Number.NaN],
  () => [1, 2],
  () => deepArray(1000),
  () => Array(65).fill(0),
  () => JSON.parse('{"__proto__": {"polluted": true}}'),
];
/** Huge sparse arrays, shared (allocating them per input would dominate the run); `slots` never enters them. */
const HUGE: readonly unknown[][] = [new Array(2_000_000), new Array(1_000_001), new Array(10_001)];
const junk = (r: Rng, huge = true): unknown => (huge && r.next() < 0.1 ? pick(r, HUGE) : pick(r, JUNK)());
const KEYS = ['__proto__', 'constructor', 'prototype', 'extra', 'tangents', 'inTangents', 'knots', 'meta', 'alpha', ''];

function randomPoints(r: Rng, n: number, d: number): number[][] {
  return r.points(n, d, -10, 10).map((p) => p.map((x) => (r.next() < 0.1 ? Math.round(x) : x)));
}

/** A valid spline: explicit tangents, C1 or broken, open or closed, 1–3-D. */
function explicitSpline(r: Rng): HermiteSpline {
  const d = r.int(1, 3);
  const n = r.int(2, 6);
  const closed = r.next() < 0.4;
  const points = randomPoints(r, n, d);
  const knots = r.next() < 0.5 ? undefined : Array.from({ length: closed ? n + 1 : n }, (_, i) => i * 0.5 + i * i);
  if (r.next() < 0.5) return new HermiteSpline({ points, tangents: randomPoints(r, n, d), knots, closed });
  return new HermiteSpline({
    points,
    inTangents: randomPoints(r, n, d),
    outTangents: randomPoints(r, n, d),
    knots,
    closed,
  });
}

/** A valid entry made by a rule, with its interpolation record. */
function interpolatedEntry(r: Rng): { spline: HermiteSpline; interpolation: SplineInterpolation } {
  const n = r.int(3, 6);
  const points = randomPoints(r, n, 2);
  const closed = r.next() < 0.3;
  const kind = r.int(0, 3);
  let interpolation: SplineInterpolation;
  if (kind === 0) interpolation = { method: 'catmull-rom', alpha: pick(r, [0, 0.5, 1]) };
  else if (kind === 1) interpolation = { method: 'cardinal', tension: r.uniform(-1, 1) };
  else if (kind === 2) {
    interpolation = {
      method: 'kochanek-bartels',
      tension: Array.from({ length: n }, () => r.uniform(-1, 1)),
      bias: r.uniform(-1, 1),
    };
  } else
    interpolation = closed
      ? { method: 'natural' }
      : {
          method: 'natural',
          ends: [
            [1, 0],
            [0, 1],
          ],
        };
  const spline = HermiteSpline.interpolate(points, { ...interpolation, closed });
  return { spline, interpolation };
}

function randomDocument(r: Rng): unknown {
  const splines = Array.from({ length: r.int(0, 4) }, (_, i) => {
    const made = r.next() < 0.5 ? interpolatedEntry(r) : { spline: explicitSpline(r) };
    const meta = r.next() < 0.3 ? { color: '#f00', width: r.int(1, 4), locked: r.next() < 0.5, note: null } : undefined;
    const json = splineToJSON(dataOf(made.spline));
    return { name: `spline ${i}`, ...made, spline: json, ...(meta ? { meta } : {}) };
  });
  return { format: 'hermite', version: 1, ...(r.next() < 0.3 ? { meta: { title: 'fuzz' } } : {}), splines };
}

/** Every [container, key] of `root`, to a bounded depth and breadth (huge and deep junk is a leaf). */
function slots(root: unknown): [Record<string | number, unknown>, string | number][] {
  const out: [Record<string | number, unknown>, string | number][] = [];
  const stack: [unknown, number][] = [[root, 0]];
  while (stack.length > 0) {
    const [node, depth] = stack.pop()!;
    if (node === null || typeof node !== 'object' || depth > 6 || (Array.isArray(node) && node.length > 1000)) continue;
    const container = node as Record<string | number, unknown>;
    const keys = Array.isArray(node)
      ? Array.from({ length: Math.min(node.length, 40) }, (_, i) => i)
      : Object.keys(node);
    for (const key of keys) {
      out.push([container, key]);
      stack.push([container[key], depth + 1]);
    }
  }
  return out;
}

function mutateObject(root: unknown, r: Rng): unknown {
  const copy = { value: JSON.parse(JSON.stringify(root)) };
  for (let m = r.int(1, 3); m > 0; m--) {
    const all = slots(copy);
    if (all.length === 0) break;
    const [container, key] = pick(r, all);
    const op = r.int(0, 5);
    const isArray = Array.isArray(container);
    if (op === 0) {
      if (isArray) (container as unknown as unknown[]).splice(key as number, 1);
      else delete container[key];
    } else if (op === 1) container[key] = junk(r);
    else if (op === 2) {
      const target = container[key];
      if (target !== null && typeof target === 'object' && !Array.isArray(target)) {
        Object.defineProperty(target, pick(r, KEYS), {
          value: junk(r),
          enumerable: true,
          writable: true,
          configurable: true,
        });
      } else container[key] = junk(r);
    } else if (op === 3 && isArray) (container as unknown as unknown[]).push(container[key]);
    else if (op === 4 && isArray && (container as unknown as unknown[]).length > 1) {
      const other = r.int(0, (container as unknown as unknown[]).length - 1);
      [container[key], container[other]] = [container[other], container[key]];
    } else if (typeof container[key] === 'number')
      container[key] = (container[key] as number) * pick(r, [1e300, -1, 0]);
    else container[key] = junk(r);
  }
  return copy.value;
}

const CHARS = '{}[]",:0123456789.-+eE \ntrufalsn\\';
const JUNK_TEXT = ['NaN', 'Infinity', '1e400', '"__proto__":{},', '\u0000', '\ufeff', '//', ',', 'null', '"x"', '𝑥'];

function mutateText(s: string, r: Rng): string {
  let out = s;
  for (let m = r.int(1, 3); m > 0; m--) {
    const i = r.int(0, out.length);
    const op = r.int(0, 4);
    const ch = r.next() < 0.8 ? pick(r, [...CHARS]) : pick(r, JUNK_TEXT);
    if (op === 0) out = out.slice(0, i);
    else if (op === 1) out = out.slice(0, i) + ch + out.slice(i + 1);
    else if (op === 2) out = out.slice(0, i) + ch + out.slice(i);
    else if (op === 3) out = out.slice(0, i) + out.slice(i + r.int(1, 6));
    else out = out.slice(0, i) + out.slice(i, i + r.int(1, 12)).repeat(2) + out.slice(i + r.int(1, 12));
  }
  return out;
}

function randomValue(r: Rng, depth = 0): unknown {
  const kind = r.int(0, depth > 2 ? 3 : 5);
  if (kind === 0) return junk(r, false);
  if (kind === 1) return r.uniform(-10, 10);
  if (kind === 2) return pick(r, ['format', 'hermite', 'splines', 'points']);
  if (kind === 3) return null;
  if (kind === 4) return Array.from({ length: r.int(0, 4) }, () => randomValue(r, depth + 1));
  const keys = ['format', 'version', 'splines', 'name', 'spline', 'points', 'tangents', 'dimension', 'knots'];
  return Object.fromEntries(Array.from({ length: r.int(0, 5) }, () => [pick(r, keys), randomValue(r, depth + 1)]));
}

function checkSpline(s: unknown, what: string): void {
  if (!(s instanceof HermiteSpline)) throw new Error(`${what}: not a HermiteSpline`);
  const data = dataOf(s);
  const arrays = [data.points, data.inTangents, data.outTangents, data.knots, data.coefficients, s.sample(5)];
  for (const a of arrays) if (!a.every(Number.isFinite)) throw new Error(`${what}: non-finite spline data`);
  if (data.count < 2) throw new Error(`${what}: fewer than 2 points`);
}

/** Fails unless the outcome is allowed; returns 'ok' or the error's class name. */
function outcome(f: () => unknown, root: 'document' | 'spline', input: unknown): string {
  const show = () => (typeof input === 'string' ? JSON.stringify(input.slice(0, 300)) : describeInput(input));
  let result: unknown;
  try {
    result = f();
  } catch (error) {
    if (error instanceof HermiteJSONSyntaxError) {
      if (error.path !== '' || !error.message.startsWith(`${root}: `)) throw new Error(`bad SyntaxError for ${show()}`);
    } else if (error instanceof HermiteJSONTypeError || error instanceof HermiteJSONRangeError) {
      if (typeof error.path !== 'string' || !error.message.startsWith(error.path === '' ? root : error.path)) {
        throw new Error(`the message does not start with the path ${error.path}: ${error.message}; input ${show()}`);
      }
      // The reader checks everything the constructor checks: a constructor error means the reader missed it.
      if (error.message.includes('is not a valid spline')) throw new Error(`${error.message}; input ${show()}`);
    } else {
      throw new Error(`an undocumented error for ${show()}: ${String(error)}`);
    }
    return (error as Error).name;
  }
  if (root === 'spline') checkSpline(result, show());
  else {
    const doc = result as HermiteDocument;
    if (!Object.isFrozen(doc) || !Array.isArray(doc.splines)) throw new Error(`${show()}: not a frozen document`);
    doc.splines.forEach((e, i) => {
      checkSpline(e.spline, `${show()} splines[${i}]`);
    });
    const numbers = JSON.stringify(doc, (_, v) => {
      if (typeof v === 'number' && !Number.isFinite(v)) throw new Error(`${show()}: a non-finite number ${v}`);
      return v instanceof HermiteSpline ? null : v;
    });
    if (numbers.includes('undefined')) throw new Error(`${show()}: undefined in the result`);
    parseDocument(JSON.stringify(documentToJSON(doc))); // what was read can be written and read again
  }
  return 'ok';
}

function describeInput(input: unknown): string {
  try {
    const text = JSON.stringify(input, (_, v) => (Array.isArray(v) && v.length > 50 ? `[array ${v.length}]` : v));
    return text === undefined ? String(input) : text.slice(0, 300);
  } catch {
    return String(input);
  }
}

describe('JSON fuzzing', () => {
  test('10⁴ random and mutated inputs give valid results or documented errors', () => {
    withSeed(SEED, () => {
      const r = rng(SEED);
      const tally: Record<string, number> = {};
      // Pools of valid inputs to mutate: building a spline costs more than reading one.
      const docs = Array.from({ length: 200 }, () => randomDocument(r));
      const docTexts = docs.map((d) => JSON.stringify(d));
      const splines = Array.from({ length: 200 }, () => splineToJSON(dataOf(explicitSpline(r))));
      const splineTexts = splines.map((d) => JSON.stringify(d));
      for (let i = 0; i < 10_000; i++) {
        const kind = i % 10;
        const j = r.int(0, 199);
        let input: unknown;
        let root: 'document' | 'spline' = 'document';
        if (kind < 3) input = mutateText(docTexts[j]!, r);
        else if (kind < 6) input = mutateObject(docs[j], r);
        else if (kind < 9) {
          root = 'spline';
          input = kind === 6 ? mutateText(splineTexts[j]!, r) : mutateObject(splines[j], r);
        } else {
          root = r.next() < 0.5 ? 'spline' : 'document';
          input = r.next() < 0.5 ? randomValue(r) : mutateText(JSON.stringify(randomValue(r)) ?? 'undefined', r);
        }
        const f = root === 'document' ? () => parseDocument(input) : () => splineFromJSON(input);
        const name = outcome(f, root, input);
        tally[name] = (tally[name] ?? 0) + 1;
      }
      expect(({} as { polluted?: unknown }).polluted).toBeUndefined();
      // Every outcome class is exercised.
      expect(tally.ok).toBeGreaterThan(500);
      expect(tally.HermiteJSONTypeError).toBeGreaterThan(500);
      expect(tally.HermiteJSONRangeError).toBeGreaterThan(500);
      expect(tally.HermiteJSONSyntaxError).toBeGreaterThan(500);
    });
  });

  test('valid random documents parse, from text and from objects, and write back the same text', () => {
    withSeed(SEED, () => {
      const r = rng(SEED + 1);
      for (let i = 0; i < 300; i++) {
        const doc = randomDocument(r);
        const text = JSON.stringify(doc);
        expect(JSON.stringify(documentToJSON(parseDocument(text)))).toBe(text);
        expect(JSON.stringify(documentToJSON(parseDocument(doc)))).toBe(text);
      }
    });
  });
});
