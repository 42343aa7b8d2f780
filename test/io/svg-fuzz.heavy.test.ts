// Fuzzing fromSVGPath: 10⁴ random and mutated strings. The only allowed outcomes are an array of valid splines with
// finite data, or the documented errors (SyntaxError for malformed data, RangeError for limits and out-of-range
// values), each starting with "fromSVGPath:" and giving a character offset. Anything else fails with the input.
// Heavy: measured alone (one worker, CPU time) the 10⁴ strings take 0.9–1.1 s and the valid paths 0.3 s; the heavy
// project's timeout in vite.config.ts is set with a margin over the slowest heavy test.
import { describe, expect, test } from 'vitest';
import { toSVGPath } from '../../src/io/svg-write.ts';
import { dataOf, fromSVGPath, HermiteSpline } from '../../src/spline.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

const ALPHABET = 'MmZzLlHhVvCcSsQqTtAa0123456789.-+eE ,\t\n';
const JUNK = ['x', '<', '>', '"', '\u0000', '１', '∞', '\u00a0', 'NaN', 'Infinity', ';', '(', '1e999', '9'.repeat(30)];

/** The number spelled two ways that read back the same: plain, and compact (no leading zero). */
interface Num {
  readonly plain: string;
  readonly compact: string;
}

function randomNumber(r: Rng): Num {
  const kind = r.int(0, 5);
  let plain: string;
  if (kind === 0) plain = String(r.int(-20, 20));
  else if (kind === 1) plain = (r.uniform(-1, 1) * 10).toFixed(r.int(1, 3));
  else if (kind === 2) plain = `${r.int(1, 9)}.${r.int(0, 99)}e${r.int(-3, 2)}`;
  else if (kind === 3) plain = r.uniform(-1, 1).toFixed(2);
  else if (kind === 4) plain = String(r.int(0, 100) * 0.5);
  else plain = r.uniform(-100, 100).toFixed(4);
  const compact = plain.replace(/^(-?)0\./, '$1.');
  return { plain, compact };
}

type Token = { kind: 'number'; value: Num } | { kind: 'flag'; value: string };

interface Command {
  readonly letter: string;
  readonly groups: Token[][];
}

const ARITY: Record<string, number> = { M: 2, L: 2, H: 1, V: 1, C: 6, S: 4, Q: 4, T: 2, A: 7, Z: 0 };

function randomPath(r: Rng): Command[] {
  const commands: Command[] = [];
  const count = r.int(1, 8);
  for (let i = 0; i < count; i++) {
    let upper = i === 0 ? 'M' : 'MLHVCSQTAZ'[r.int(0, 9)]!;
    if (i > 0 && commands[i - 1]!.letter.toUpperCase() === 'Z' && upper === 'Z') upper = 'L';
    const letter = r.next() < 0.5 ? upper : upper.toLowerCase();
    const groups: Token[][] = [];
    const repeats = upper === 'Z' ? 0 : r.int(1, 3);
    for (let g = 0; g < repeats; g++) {
      const group: Token[] = [];
      for (let k = 0; k < ARITY[upper]!; k++) {
        if (upper === 'A' && (k === 3 || k === 4)) group.push({ kind: 'flag', value: r.next() < 0.5 ? '0' : '1' });
        else group.push({ kind: 'number', value: randomNumber(r) });
      }
      groups.push(group);
    }
    commands.push({ letter, groups });
  }
  return commands;
}

/** With spaces and commas everywhere they may go. */
function verbose(commands: Command[], r: Rng): string {
  const wsp = () => [' ', '  ', '\t', '\n', ' \r\n '][r.int(0, 4)]!;
  const sep = () => (r.next() < 0.3 ? `${wsp()},${wsp()}` : r.next() < 0.5 ? ',' : wsp());
  return commands
    .map(
      (c) =>
        `${c.letter}${wsp()}${c.groups.map((g) => g.map((t) => (t.kind === 'flag' ? t.value : t.value.plain)).join(sep())).join(sep())}`,
    )
    .join(wsp());
}

/** With the fewest separators the grammar allows. */
function compact(commands: Command[]): string {
  let out = '';
  for (const c of commands) {
    out += c.letter;
    let previous: Token | undefined;
    for (const token of c.groups.flat()) {
      const text = token.kind === 'flag' ? token.value : token.value.compact;
      if (previous !== undefined) {
        const prev = previous.kind === 'flag' ? previous.value : previous.value.compact;
        // After a flag nothing is needed (a flag is one character); after a number, only a sign or a second
        // decimal point ends it unambiguously.
        const needs =
          previous.kind === 'number' && !(text.startsWith('-') || (text.startsWith('.') && /[.eE]/.test(prev)));
        if (needs) out += ' ';
      }
      out += text;
      previous = token;
    }
  }
  return out;
}

function mutate(s: string, r: Rng): string {
  let out = s;
  for (let m = r.int(1, 4); m > 0; m--) {
    const i = r.int(0, out.length);
    const op = r.int(0, 4);
    const ch = r.next() < 0.85 ? ALPHABET[r.int(0, ALPHABET.length - 1)]! : JUNK[r.int(0, JUNK.length - 1)]!;
    if (op === 0) out = out.slice(0, i) + ch + out.slice(i);
    else if (op === 1) out = out.slice(0, i) + out.slice(i + 1);
    else if (op === 2) out = out.slice(0, i) + ch + out.slice(i + 1);
    else if (op === 3) out = out.slice(0, i) + out.slice(i, i + r.int(1, 8)).repeat(2) + out.slice(i + r.int(1, 8));
    else out = out.slice(i) + out.slice(0, i);
  }
  return out;
}

function randomString(r: Rng): string {
  let s = r.next() < 0.5 ? 'M' : '';
  for (let n = r.int(0, 40); n > 0; n--) {
    s += r.next() < 0.92 ? ALPHABET[r.int(0, ALPHABET.length - 1)]! : JUNK[r.int(0, JUNK.length - 1)]!;
  }
  return s;
}

/** Fails unless the outcome is allowed; returns 'ok' or the error's class name. */
function outcome(d: string, tolerance: number): string {
  let result: unknown;
  try {
    result = fromSVGPath(d, { tolerance });
  } catch (error) {
    const ok =
      (error instanceof SyntaxError || error instanceof RangeError) &&
      /^fromSVGPath: /.test(error.message) &&
      /offset \d+/.test(error.message);
    if (!ok) throw new Error(`fromSVGPath(${JSON.stringify(d)}) threw an undocumented error: ${String(error)}`);
    return (error as Error).name;
  }
  if (!Array.isArray(result)) throw new Error(`fromSVGPath(${JSON.stringify(d)}) returned a non-array`);
  for (const s of result) {
    if (!(s instanceof HermiteSpline) || s.dimension !== 2) throw new Error(`${JSON.stringify(d)}: not a 2-D spline`);
    const data = dataOf(s);
    const arrays = [data.points, data.inTangents, data.outTangents, data.coefficients, data.knots, s.sample(5)];
    for (const a of arrays) {
      if (!a.every(Number.isFinite)) throw new Error(`${JSON.stringify(d)}: non-finite spline data`);
    }
    if (data.count < 2) throw new Error(`${JSON.stringify(d)}: fewer than 2 points`);
    data.knots.forEach((u, i) => {
      if (u !== i) throw new Error(`${JSON.stringify(d)}: knots are not 0, 1, 2, …`);
    });
  }
  return 'ok';
}

describe('fromSVGPath fuzzing', () => {
  test('10⁴ random and mutated strings give splines or documented errors', () => {
    withSeed(SEED, () => {
      const r = rng(SEED);
      const tally: Record<string, number> = {};
      for (let i = 0; i < 10_000; i++) {
        const d = i % 10 < 3 ? randomString(r) : mutate(verbose(randomPath(r), r), r);
        const tolerance = [0.25, 1e-2, 1e-4][i % 3]!;
        const kind = outcome(d, tolerance);
        tally[kind] = (tally[kind] ?? 0) + 1;
      }
      // Every outcome class is exercised.
      expect(tally.ok).toBeGreaterThan(500);
      expect(tally.SyntaxError).toBeGreaterThan(500);
      expect(tally.RangeError ?? 0).toBeGreaterThan(0);
    });
  });

  test('valid random paths parse, and compact and verbose spellings give the same splines', () => {
    withSeed(SEED, () => {
      const r = rng(SEED + 1);
      for (let i = 0; i < 1000; i++) {
        const commands = randomPath(r);
        const a = verbose(commands, r);
        const b = compact(commands);
        const pa = fromSVGPath(a);
        const pb = fromSVGPath(b);
        const write = (list: HermiteSpline[]) => list.map((s) => `${toSVGPath(dataOf(s))}${s.closed ? '' : ' (open)'}`);
        expect(write(pb), `${JSON.stringify(a)} vs ${JSON.stringify(b)}`).toEqual(write(pa));
      }
    });
  });
});
