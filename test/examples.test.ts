// Runs every script of examples/ as a user runs it (node examples/<name>.mjs, importing 'hermite' from the built
// dist/ through the package's exports), with an output file where the script takes one. Each script asserts its
// own claims (node:assert), so a wrong answer fails here, not only a crash.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, expect, test } from 'vitest';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const scripts = readdirSync(join(ROOT, 'examples'))
  .filter((n) => n.endsWith('.mjs'))
  .sort();
/** Output files the scripts write when given one (the others print only). */
const OUTPUTS: Record<string, string[]> = {
  'chart-monotone.mjs': ['chart.svg'],
  'gltf-animation.mjs': ['clip.glb'],
  'svg-pipeline.mjs': [join(ROOT, 'test/fixtures/icons/heart.svg'), 'heart.svg'],
};
let dir = '';

beforeAll(() => {
  if (!existsSync(join(ROOT, 'dist/index.js'))) {
    const r = spawnSync('npm', ['run', 'build:lib'], { cwd: ROOT, stdio: 'inherit' });
    if (r.status !== 0) throw new Error('npm run build:lib failed');
  }
  dir = mkdtempSync(join(tmpdir(), 'hermite-examples-'));
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

test('the examples cover the issue’s five tasks', () => {
  expect(scripts).toEqual([
    'chart-monotone.mjs',
    'gltf-animation.mjs',
    'svg-pipeline.mjs',
    'three-sweep.mjs',
    'tour.mjs',
  ]);
});

test.each(scripts)('examples/%s runs', (name) => {
  const args = (OUTPUTS[name] ?? []).map((f) => (f.startsWith('/') ? f : join(dir, f)));
  const r = spawnSync(process.execPath, [join(ROOT, 'examples', name), ...args], { cwd: dir, encoding: 'utf8' });
  expect(r.stderr).toBe('');
  expect(r.status).toBe(0);
  expect(r.stdout.length).toBeGreaterThan(0);
  const written = args.filter((f) => f.startsWith(dir));
  for (const f of written) expect(readFileSync(f).length, f).toBeGreaterThan(100);
});
