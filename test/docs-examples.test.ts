// Runs the @example block of every public item (each export of src/index.ts, and the members of its exported
// classes), as the API reference shows them, so that the examples cannot rot. The public API is in scope as it is
// after `import { … } from 'hermite'`; `import` lines are dropped. Many examples continue from a value the reader
// already has (`spline`, `track`, `clip`, an `element`…): SCOPE gives each of those names a small real value, and a
// browser stub where the example needs one. An example passes when it runs without throwing.
import assert from 'node:assert/strict';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { transformSync } from 'esbuild';
import { expect, test } from 'vitest';
import * as hermite from '../src/index.ts';

const SRC = fileURLToPath(new URL('../src/', import.meta.url));
const api = hermite as Record<string, unknown>;
/** Public name → the source file (relative to src/) that index.ts exports it from; a same-named internal is not it. */
const exportedFrom = new Map<string, string>();
for (const m of readFileSync(join(SRC, 'index.ts'), 'utf8').matchAll(
  /export (?:type )?\{([^}]*)\} from '\.\/([^']+)'/g,
)) {
  for (const item of m[1]!.split(',')) {
    const name = item
      .trim()
      .replace(/^type\s+/, '')
      .split(/\s+as\s+/)
      .pop()!;
    if (name) exportedFrom.set(name, m[2]!);
  }
}
const isPublic = (name: string, file: string) => exportedFrom.get(name) === file.slice(SRC.length) && name in api;
const H = hermite;

/** The values that examples assume the reader already has. */
function scope(): Record<string, unknown> {
  const spline = H.HermiteSpline.interpolate([
    [0, 0],
    [1, 2],
    [3, 3],
    [4, 0],
  ]);
  const moveTrack = new H.KeyframeTrack({
    times: [0, 1],
    values: [
      [0, 0, 0],
      [1, 2, 3],
    ],
  });
  const rotationTrack = new H.KeyframeTrack({
    times: [0, 1],
    values: [
      [0, 0, 0, 1],
      [0, 0, Math.SQRT1_2, Math.SQRT1_2],
    ],
    kind: 'rotation',
  });
  const bounceTrack = new H.KeyframeTrack({ times: [0, 0.5, 1], values: [0, 1, 0] });
  const clip = new H.Clip({ name: 'move', tracks: { 'node/translation': moveTrack } });
  const circle = H.HermiteSpline.interpolate(
    [
      [1, 0],
      [0, 1],
      [-1, 0],
      [0, -1],
    ],
    { method: 'natural', closed: true },
  );
  const glb = H.toGLB(
    H.sweep(
      circle,
      H.HermiteSpline.interpolate([
        [0, 0, 0],
        [0, 0, 2],
      ]),
    ),
  );
  const square = (x: number, y: number, w: number) =>
    H.HermiteSpline.interpolate(
      [
        [x, y],
        [x + w, y],
        [x + w, y + w],
        [x, y + w],
      ],
      { method: 'finite-difference', closed: true },
    );
  const wave = Array.from({ length: 60 }, (_, j) => [j / 6, Math.sin(j / 6)]);
  return {
    spline,
    // Approximation and path examples: points on a circle, a pen stroke, a dense spline, a square with a hole.
    points: Array.from({ length: 8 }, (_, j) => [Math.cos((j * Math.PI) / 4), Math.sin((j * Math.PI) / 4)]),
    stroke: wave,
    dense: H.HermiteSpline.interpolate(wave),
    outline: square(0, 0, 10),
    hole: square(3, 3, 4),
    path: H.HermitePath.fromSVGPath('M0 0H10V10H0Z M3 3V7H7V3Z'),
    a: H.HermiteSpline.interpolate([
      [0, 0],
      [1, 1],
    ]),
    b: H.HermiteSpline.interpolate([
      [1, 1],
      [2, 0],
    ]),
    track: bounceTrack,
    bounceTrack,
    moveTrack,
    rotationTrack,
    clip,
    original: clip,
    doc: H.createDocument([{ name: 'stroke', spline }]),
    element: {
      style: {} as Record<string, string>,
      animate: (keyframes: unknown, timing: unknown) => ({ keyframes, timing }),
    },
    localStorage: { getItem: (_key: string): string | null => null },
    fs: { promises: { readFile: async (_path: string) => glb } },
    text: JSON.stringify(spline),
    file: { size: glb.length },
  };
}

interface Example {
  where: string;
  code: string;
}

/** The @example blocks of the public items of one source file. */
function examplesOf(file: string): Example[] {
  const text = readFileSync(file, 'utf8');
  const out: Example[] = [];
  const commented =
    /\/\*\*((?:(?!\*\/)[\s\S])*?)\*\/\s*\n(\s*)(?:export\s+(?:abstract\s+)?(?:function|class|const|let)\s+(\w+)|(?:(?:static|get|readonly)\s+)*(#?\w+))/g;
  for (const m of text.matchAll(commented)) {
    const [, body, indent, exported, member] = m;
    let name: string | undefined;
    if (exported !== undefined) name = isPublic(exported, file) ? exported : undefined;
    else if (indent!.length > 0 && member && !member.startsWith('#')) {
      const owner = [...text.slice(0, m.index).matchAll(/export class (\w+)/g)].pop()?.[1];
      name = owner !== undefined && isPublic(owner, file) ? `${owner}.${member}` : undefined;
    }
    if (name === undefined) continue;
    for (const e of body!.matchAll(/@example\s*\n\s*\* ```ts\n([\s\S]*?)\n\s*\* ```/g)) {
      const code = e[1]!
        .split('\n')
        .map((line) => line.replace(/^\s*\* ?/, ''))
        .filter((line) => !/^import\s/.test(line))
        .join('\n');
      out.push({ where: `${file.slice(SRC.length)} ${name}`, code });
    }
  }
  return out;
}

const files: string[] = [];
const walk = (dir: string) => {
  for (const name of readdirSync(dir).sort()) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) walk(path);
    else if (name.endsWith('.ts')) files.push(path);
  }
};
walk(SRC);
const examples = files.flatMap(examplesOf);
const AsyncFunction = (async () => {}).constructor as new (
  ...args: string[]
) => (...values: unknown[]) => Promise<void>;

test('the public API has examples', () => {
  // 41 when this test was written; fewer means the extraction broke, not that examples were removed on purpose.
  expect(examples.length).toBeGreaterThanOrEqual(40);
});

test.each(examples.map((e) => [e.where, e.code] as const))('the example of %s runs', async (_where, code) => {
  const js = transformSync(code, { loader: 'ts', target: 'es2022' }).code;
  const values = { ...api, ...scope(), assert };
  // In a block of its own, so that an example may declare a name that the scope also gives (its own `clip`).
  await new AsyncFunction(...Object.keys(values), `{\n${js}\n}`)(...Object.values(values));
});
