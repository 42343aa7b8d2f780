#!/usr/bin/env node
// Bundle sizes: what an application ships when it imports a little of the library, next to its peers. Each entry is
// bundled by esbuild (minified, ESM, tree-shaken with the package's sideEffects: false) and gzip-compressed
// (level 9). `npm run bench:size` builds the library, measures the built dist/ and writes the table into
// bench/README.md between the size markers; `node bench/size.mjs --src` measures src/ directly (what
// test/package/size.test.ts checks against the target), without writing anything.
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const START = '<!-- size:start -->';
const END = '<!-- size:end -->';
/** The target of issue 17: interpolate + sample under 8 kB gzip. */
export const TARGET_BYTES = 8 * 1024;

/** The imports measured: `code` uses `H` for the library's entry (dist/index.js or src/index.ts). */
export const ENTRIES = [
  {
    id: 'segment',
    label: '`HermiteSegment` alone',
    code: `import { HermiteSegment } from H; console.log(new HermiteSegment({ p0: [0, 0], p1: [1, 0], r0: [1, 1], r1: [1, -1] }).point(0.5));`,
  },
  {
    id: 'interpolate-sample',
    label: 'interpolate + sample (free functions)',
    target: TARGET_BYTES,
    code: `import { interpolate, sample } from H; console.log(sample(interpolate([[0, 0], [1, 2], [3, 1]]), 100));`,
  },
  {
    id: 'class-interpolate-sample',
    label: 'interpolate + sample (the `HermiteSpline` class)',
    code: `import { HermiteSpline } from H; console.log(HermiteSpline.interpolate([[0, 0], [1, 2], [3, 1]]).sample(100));`,
  },
  {
    id: 'measure-svg',
    label: 'interpolate + length + nearest + SVG (free functions)',
    code: `import { interpolate, length, nearest, toSVGPath } from H; const s = interpolate([[0, 0], [1, 2], [3, 1]]); console.log(length(s), nearest(s, [1, 1]), toSVGPath(s));`,
  },
  {
    id: 'tracks-gltf',
    label: 'keyframe tracks + glTF export',
    code: `import { Clip, exportGLTF, KeyframeTrack } from H; const t = new KeyframeTrack({ times: [0, 1], values: [[0, 0, 0], [1, 2, 3]] }); console.log(exportGLTF(new Clip({ name: 'a', tracks: { 'n/translation': t } })));`,
  },
  { id: 'everything', label: 'everything (`import * as`)', code: `import * as all from H; console.log(all);` },
];
/** Peers, bundled the same way from node_modules. */
export const PEERS = [
  {
    id: 'd3-shape',
    label: 'd3-shape: `line` + `curveCatmullRom` (peer)',
    code: `import { curveCatmullRom, line } from 'd3-shape'; console.log(line().curve(curveCatmullRom.alpha(0.5))([[0, 0], [1, 2], [3, 1]]));`,
  },
  {
    id: 'bezier-js',
    label: 'bezier-js: `Bezier` (peer)',
    code: `import { Bezier } from 'bezier-js'; const b = new Bezier(0, 0, 1, 2, 2, 2, 3, 1); console.log(b.length(), b.project({ x: 1, y: 1 }));`,
  },
];

/** Minified and gzip sizes in bytes of one entry's bundle, and its module count. */
export async function bundleSize(code, entry) {
  const contents = code.replace(/from H;/g, `from ${JSON.stringify(entry)};`);
  const r = await build({
    stdin: { contents, resolveDir: ROOT, loader: 'js' },
    bundle: true,
    minify: true,
    format: 'esm',
    platform: 'neutral',
    mainFields: ['module', 'main'],
    write: false,
    metafile: true,
    logLevel: 'silent',
  });
  const bytes = r.outputFiles[0].contents;
  const inputs = Object.values(r.metafile.outputs)[0].inputs;
  const modules = Object.entries(inputs).filter(([f, i]) => !f.startsWith('<stdin>') && i.bytesInOutput > 0).length;
  return { minified: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length, modules };
}

/** Every entry and peer, measured: `[{ id, label, minified, gzip, modules, target? }]`. */
export async function measureAll(entry) {
  const rows = [];
  for (const e of [...ENTRIES, ...PEERS]) rows.push({ ...e, ...(await bundleSize(e.code, entry)) });
  return rows;
}

const kB = (n) => `${(n / 1024).toFixed(1)} kB`;

function table(rows) {
  const lines = ['| import | modules | minified | gzip | target |', '| --- | ---: | ---: | ---: | --- |'];
  for (const r of rows) {
    const target = r.target
      ? `< ${kB(r.target)}: ${r.gzip < r.target ? 'met' : `missed by ${kB(r.gzip - r.target)}`}`
      : '';
    lines.push(`| ${r.label} | ${r.modules} | ${kB(r.minified)} | ${kB(r.gzip)} | ${target} |`);
  }
  return lines.join('\n');
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const fromSrc = process.argv.includes('--src');
  const rows = await measureAll(fromSrc ? `${ROOT}src/index.ts` : `${ROOT}dist/index.js`);
  const text = table(rows);
  console.log(text);
  if (!fromSrc) {
    const esbuild = JSON.parse(readFileSync(`${ROOT}node_modules/esbuild/package.json`, 'utf8')).version;
    const readme = readFileSync(`${ROOT}bench/README.md`, 'utf8');
    const note = `esbuild ${esbuild}, \`--bundle --minify --format=esm\`, gzip -9; measured on dist/ by \`npm run bench:size\`.`;
    const block = `${START}\n${note}\n\n${text}\n${END}`;
    const at = readme.indexOf(START);
    const next = at >= 0 ? readme.slice(0, at) + block + readme.slice(readme.indexOf(END) + END.length) : readme;
    if (at < 0) console.error('bench/size: no size markers in bench/README.md; the table was not written');
    else writeFileSync(`${ROOT}bench/README.md`, next);
  }
}
