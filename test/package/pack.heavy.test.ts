// The package as a user gets it: `npm pack` (as `npm publish` would, with dist/ already built), `npm install
// <tarball>` into a fresh directory (offline: the package has no dependencies), then require(), import, the types
// and the `hermite` bin there. Heavy: packing, installing and a tsc run take 10–30 s on a busy 2-core machine.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, expect, test } from 'vitest';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
let dir = '';
let pkg = '';

const node = (args: string[], input?: string) =>
  spawnSync(process.execPath, args, { cwd: dir, input, encoding: 'utf8' });

beforeAll(() => {
  if (!existsSync(join(ROOT, 'dist/index.js'))) execFileSync('npm', ['run', 'build:lib'], { cwd: ROOT });
  dir = mkdtempSync(join(tmpdir(), 'hermite-install-'));
  const tarball = execFileSync('npm', ['pack', '--ignore-scripts', '--silent', '--pack-destination', dir], {
    cwd: ROOT,
    encoding: 'utf8',
  }).trim();
  writeFileSync(join(dir, 'package.json'), '{ "name": "consumer", "private": true }\n');
  execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', `./${tarball}`], {
    cwd: dir,
    stdio: 'pipe',
  });
  pkg = join(dir, 'node_modules/hermite');
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

test('require("hermite") works (require(esm), Node ≥ 20.19) and gives the same module as import', () => {
  const cjs = node([
    '-e',
    `const { HermiteSpline } = require('hermite');
     const s = HermiteSpline.interpolate([[0, 0], [3, 4]]);
     console.log(s.length());`,
  ]);
  expect(cjs.stderr.replace(/^.*ExperimentalWarning.*\n|^.*--trace-warnings.*\n/gm, '')).toBe('');
  expect(cjs.stdout).toBe('5\n'); // a straight segment from (0, 0) to (3, 4)
  const esm = node([
    '--input-type=module',
    '-e',
    `import { HermiteSpline } from 'hermite';
     import { createRequire } from 'node:module';
     const required = createRequire(import.meta.url)('hermite');
     console.log(required.HermiteSpline === HermiteSpline, HermiteSpline.interpolate([[0], [2]]).length());`,
  ]);
  expect(esm.stdout).toBe('true 2\n');
});

test('the tarball holds dist, src, cli, the LICENSE, README and CHANGELOG, and no tests', () => {
  const names = readdirSync(pkg).sort();
  expect(names).toEqual(['CHANGELOG.md', 'LICENSE', 'README.md', 'cli', 'dist', 'package.json', 'src']);
});

test('every source map and declaration map resolves to a shipped source file', () => {
  let maps = 0;
  const walk = (d: string) => {
    for (const e of readdirSync(d, { withFileTypes: true })) {
      const p = join(d, e.name);
      if (e.isDirectory()) walk(p);
      else if (e.name.endsWith('.map')) {
        maps++;
        const map = JSON.parse(readFileSync(p, 'utf8')) as { sources: string[]; sourceRoot?: string };
        for (const s of map.sources)
          expect(existsSync(resolve(dirname(p), map.sourceRoot ?? '', s)), `${p}: ${s}`).toBe(true);
      }
    }
  };
  walk(join(pkg, 'dist'));
  expect(maps).toBeGreaterThan(100); // a .js.map and a .d.ts.map per module
});

test('@internal items are stripped from the declarations', () => {
  const dts = readFileSync(join(pkg, 'dist/spline.d.ts'), 'utf8');
  expect(dts).toContain('class HermiteSpline');
  expect(dts).not.toMatch(/\bfromData\b|\bfunction dataOf\b/);
});

test('TypeScript consumers type-check from .mts and .cts files (module node20)', () => {
  writeFileSync(
    join(dir, 'a.mts'),
    "import { HermiteSpline } from 'hermite';\nexport const n: number = HermiteSpline.interpolate([[0, 0], [1, 1]]).length();\n",
  );
  writeFileSync(
    join(dir, 'b.cts'),
    "import hermite = require('hermite');\nexport const n: number = hermite.HermiteSpline.interpolate([[0], [1]]).length();\n",
  );
  const tsc = join(ROOT, 'node_modules/typescript/bin/tsc');
  const r = node([tsc, '--noEmit', '--strict', '--module', 'node20', '--skipLibCheck', 'a.mts', 'b.cts']);
  expect(r.stdout + r.stderr).toBe('');
  expect(r.status).toBe(0);
});

test('the hermite bin runs from the installed package on a real SVG icon', () => {
  const bin = join(dir, 'node_modules/.bin/hermite');
  const icon = readFileSync(join(ROOT, 'test/fixtures/icons/heart.svg'), 'utf8');
  const r = spawnSync(bin, ['measure', '-', '--json'], { cwd: dir, input: icon, encoding: 'utf8' });
  expect(r.stderr).toBe('');
  expect(r.status).toBe(0);
  expect(JSON.parse(r.stdout)).toMatchObject({ dimension: 2, closed: true });
  expect(spawnSync(bin, ['--version'], { encoding: 'utf8' }).stdout).toBe(
    `${JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')).version}\n`,
  );
});
