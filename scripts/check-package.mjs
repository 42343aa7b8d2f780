#!/usr/bin/env node
// Checks the package as npm would publish it (run by `npm test` after `npm run build:lib`):
// 1. publint --strict: package.json fields, exports, files and bin point at what the tarball holds;
// 2. @arethetypeswrong/cli on the packed tarball: the types resolve, and say the same as the runtime, under node10,
//    node16 (ESM and CJS) and bundler resolution. One rule is ignored, with a reason: `cjs-resolves-to-esm`. attw
//    (its bundled TypeScript 5.6) predates require(esm), but Node ≥ 20.19, our `engines`, loads this ESM-only package
//    with require(); test/package/pack.heavy.test.ts installs the tarball and proves it.
// Offline: both tools read only the local package. The tarball is packed with --ignore-scripts (dist/ is built).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
if (!existsSync(join(root, 'dist/index.js'))) {
  console.error('check-package: dist/ is missing; run npm run build:lib first');
  process.exit(1);
}
const bin = (name) => join(root, 'node_modules/.bin', name);
const run = (cmd, args) =>
  execFileSync(cmd, args, { cwd: root, stdio: 'inherit', env: { ...process.env, NO_COLOR: '1' } });
const dir = mkdtempSync(join(tmpdir(), 'hermite-pack-'));
try {
  run(bin('publint'), ['run', '--strict', '--pack', 'npm', '.']);
  const name = execFileSync('npm', ['pack', '--ignore-scripts', '--silent', '--pack-destination', dir], {
    cwd: root,
    encoding: 'utf8',
  }).trim();
  run(bin('attw'), [
    join(dir, name),
    '--ignore-rules',
    'cjs-resolves-to-esm',
    '--no-definitely-typed',
    '--no-emoji',
    '--no-color',
  ]);
  console.log('check-package: publint and attw are clean');
} catch {
  console.error('check-package: the package has problems (see above)');
  process.exitCode = 1;
} finally {
  rmSync(dir, { recursive: true, force: true });
}
