// The `hermite` command line, run as a child process exactly as a user runs it (node cli/hermite.mjs …), against the
// built dist/ (npm test builds it before vitest; this file builds it when it is missing). Answers are checked
// against the library called in this process on the same input, and against exact values where they are known.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import {
  fitPoints,
  fromSVGPath,
  HermiteSpline,
  importGLTF,
  offset,
  parseDocument,
  parseGLB,
  parseOBJ,
  simplify,
} from '../../src/index.ts';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const BIN = join(ROOT, 'cli/hermite.mjs');
const HEART = join(ROOT, 'test/fixtures/icons/heart.svg');
const HEART_D =
  'M20.84 4.61a5.5 5.5 0 0 0-7.78 0L12 5.67l-1.06-1.06a5.5 5.5 0 0 0-7.78 7.78l1.06 1.06L12 21.23l7.78-7.78 1.06-1.06a5.5 5.5 0 0 0 0-7.78z';
let dir = '';

/** Runs the CLI; returns its exit code, stdout (as text, or bytes with `binary`) and stderr. */
function hermite(args: string[], input?: string | Uint8Array) {
  const r = spawnSync(process.execPath, [BIN, ...args], { cwd: dir, input, maxBuffer: 1 << 28 });
  return { code: r.status, stdout: r.stdout.toString('utf8'), bytes: r.stdout, stderr: r.stderr.toString('utf8') };
}

beforeAll(() => {
  if (!existsSync(join(ROOT, 'dist/index.js'))) {
    const r = spawnSync('npm', ['run', 'build:lib'], { cwd: ROOT, stdio: 'inherit' });
    if (r.status !== 0) throw new Error('npm run build:lib failed');
  }
  dir = mkdtempSync(join(tmpdir(), 'hermite-cli-'));
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('hermite', () => {
  test('--version prints the package version; --help lists every command', () => {
    const version = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')).version;
    expect(hermite(['--version'])).toMatchObject({ code: 0, stdout: `${version}\n` });
    const help = hermite(['--help']);
    expect(help.code).toBe(0);
    for (const c of ['convert', 'interpolate', 'sample', 'fit', 'simplify', 'offset', 'measure'])
      expect(help.stdout).toContain(`  ${c} `);
    for (const c of ['convert', 'interpolate', 'sample', 'measure']) {
      const h = hermite([c, '--help']);
      expect(h.code).toBe(0);
      expect(h.stdout).toMatch(new RegExp(`^Usage: hermite ${c}`));
      expect(h.stdout).toContain('--debug');
    }
  });

  test('errors are one line for people, exit 2 for usage and 1 for input, and --debug adds the stack', () => {
    const unknown = hermite(['frobnicate']);
    expect(unknown.code).toBe(2);
    expect(unknown.stderr.split('\n')[0]).toBe(
      "hermite: unknown command 'frobnicate' (commands: convert, interpolate, sample, fit, simplify, offset, measure)",
    );
    const option = hermite(['sample', 'x.json', '--colour']);
    expect(option.code).toBe(2);
    expect(option.stderr).toMatch(/^hermite: Unknown option '--colour'/);
    const missing = hermite(['measure', 'missing.json']);
    expect(missing).toMatchObject({ code: 1, stderr: 'hermite: cannot read missing.json: no such file\n' });
    writeFileSync(join(dir, 'bad.csv'), '0,0\n1,x\n');
    const bad = hermite(['interpolate', 'bad.csv']);
    expect(bad).toMatchObject({ code: 1, stderr: 'hermite: line 2, field 2: "x" is not a finite number\n' });
    expect(bad.stderr).not.toContain('    at ');
    const library = hermite(['interpolate', '-', '--method', 'spline'], '0,0\n1,1\n');
    expect(library.code).toBe(1);
    expect(library.stderr.split('\n')).toHaveLength(2); // one line and the final newline
    expect(library.stderr).toContain('got "spline"'); // the library's own message names the value
    const debug = hermite(['interpolate', 'bad.csv', '--debug']);
    expect(debug.code).toBe(1);
    expect(debug.stderr).toContain('    at ');
  });

  test('interpolate points.csv --method centripetal --out curve.svg draws the library’s curve', () => {
    const points = [
      [0, 0],
      [1, 2],
      [3, 3],
      [4, 0],
    ];
    writeFileSync(join(dir, 'points.csv'), `x,y\n${points.map((p) => p.join(',')).join('\n')}\n`);
    const r = hermite(['interpolate', 'points.csv', '--method', 'centripetal', '--out', 'curve.svg']);
    expect(r).toMatchObject({ code: 0, stdout: '', stderr: '' });
    const svg = readFileSync(join(dir, 'curve.svg'), 'utf8');
    const d = /<path d="([^"]+)"/.exec(svg)?.[1];
    const expected = HermiteSpline.interpolate(points, { method: 'catmull-rom', alpha: 0.5 });
    expect(d).toBe(expected.toSVGPath()); // exact path data, the same doubles
  });

  test('sample curve.json --count 1000 --by length --out points.csv: equal arcs', () => {
    // A straight segment of length 5 at uneven speed: equal arcs in length are equal steps along the line.
    const line = new HermiteSpline({
      points: [
        [0, 0],
        [3, 4],
      ],
      tangents: [
        [1, 4 / 3],
        [5, 20 / 3],
      ],
    });
    writeFileSync(join(dir, 'curve.json'), JSON.stringify(line.toJSON()));
    const r = hermite(['sample', 'curve.json', '--count', '1000', '--by', 'length', '--out', 'points.csv']);
    expect(r.code).toBe(0);
    const rows = readFileSync(join(dir, 'points.csv'), 'utf8').trim().split('\n');
    expect(rows[0]).toBe('x,y');
    expect(rows).toHaveLength(1001);
    let worst = 0;
    rows.slice(1).forEach((row, j) => {
      const [x, y] = row.split(',').map(Number);
      worst = Math.max(worst, Math.hypot(x! - (3 * j) / 999, y! - (4 * j) / 999));
    });
    // Each point is within the arc-length accuracy (1e-9 by default) of its target, plus decimal rounding.
    expect(worst).toBeLessThan(1e-8);
    const uniform = hermite(['sample', '-', '--count', '3'], JSON.stringify(line.toJSON()));
    expect(uniform.stdout).toBe(`x,y\n${[0, 0.5, 1].map((u) => Array.from(line.point(u)).join(',')).join('\n')}\n`);
  });

  test('measure on a real SVG icon: length, bounds, extrema and inflections as the library gives them', () => {
    const [heart] = fromSVGPath(HEART_D);
    const r = hermite(['measure', HEART, '--json']);
    expect(r.code).toBe(0);
    const m = JSON.parse(r.stdout);
    expect(m.length).toBe(heart!.length());
    expect(m.bounds).toEqual({ min: Array.from(heart!.bounds().min), max: Array.from(heart!.bounds().max) });
    expect(m.extrema.map((e: { u: number }) => e.u)).toEqual(Array.from(heart!.extrema().u));
    expect(m.inflections).toEqual(Array.from(heart!.inflections()));
    expect(m.closed).toBe(true);
    // The heart spans x ∈ [2.1, 21.9] (two arcs of radius 5.5 around x = 7.6… and 16.4…), y up to 21.23 at its tip.
    expect(m.bounds.max[1]).toBeCloseTo(21.23, 12);
    const text = hermite(['measure', HEART]);
    expect(text.stdout).toMatch(/^path1: 2-D, closed, \d+ segments/);
    expect(text.stdout).toContain('  length       ');
  });

  test('convert the icon through every format and back', () => {
    const [heart] = fromSVGPath(HEART_D);
    expect(hermite(['convert', HEART, 'heart.json']).code).toBe(0);
    const doc = parseDocument(readFileSync(join(dir, 'heart.json'), 'utf8'));
    expect(doc.splines[0]!.spline.toSVGPath()).toBe(heart!.toSVGPath()); // lossless
    expect(hermite(['convert', 'heart.json', 'again.svg']).code).toBe(0);
    expect(readFileSync(join(dir, 'again.svg'), 'utf8')).toContain(`d="${heart!.toSVGPath()}"`);

    expect(hermite(['convert', 'heart.json', 'heart.glb']).code).toBe(0);
    const clip = importGLTF(new Uint8Array(readFileSync(join(dir, 'heart.glb'))));
    const track = clip.tracks.get('path1/translation')!;
    const knots = heart!.knots;
    for (const u of [knots[1]!, (knots[2]! + knots[3]!) / 2]) {
      const p = track.value(u);
      const q = heart!.point(u);
      // glTF stores float32: each coordinate within 2⁻²⁴ relative of values ≤ 22 (≈ 1.3e-6), evaluated in doubles.
      expect(Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!)).toBeLessThan(1e-5);
      expect(p[2]).toBe(0);
    }
    expect(hermite(['convert', 'heart.glb', 'from-glb.json']).code).toBe(0);
    expect(parseDocument(readFileSync(join(dir, 'from-glb.json'), 'utf8')).splines[0]!.spline.dimension).toBe(3);

    expect(hermite(['convert', 'heart.json', 'heart.obj', '--radius', '0.5']).code).toBe(0);
    const obj = parseOBJ(readFileSync(join(dir, 'heart.obj'), 'utf8'));
    expect(obj.indices.length).toBeGreaterThan(0);
    expect(hermite(['convert', 'heart.json', 'tube.glb', '--to', 'glb-mesh']).code).toBe(0);
    expect(parseGLB(new Uint8Array(readFileSync(join(dir, 'tube.glb')))).positions.length).toBeGreaterThan(0);

    const csv = hermite(['convert', HEART, '-', '--to', 'csv', '--count', '5']);
    expect(csv.stdout.split('\n')[1]).toBe(Array.from(heart!.point(heart!.domain[0])).join(','));
  });

  test('fit, simplify and offset give the library’s curves', () => {
    // Points on a line: the fit is the line (one segment), exactly as fitPoints gives it.
    const points = Array.from({ length: 21 }, (_, j) => [j / 2, j / 4]);
    writeFileSync(join(dir, 'line.csv'), points.map((p) => p.join(',')).join('\n'));
    const fit = hermite(['fit', 'line.csv', '--tolerance', '0.01', '--out', 'fit.json']);
    expect(fit).toMatchObject({ code: 0, stderr: '' });
    const fitted = parseDocument(readFileSync(join(dir, 'fit.json'), 'utf8')).splines[0]!.spline;
    expect(fitted.toSVGPath()).toBe(fitPoints(points, { tolerance: 0.01, corners: false }).toSVGPath());
    expect(fitted.segmentCount).toBe(1);

    const [heart] = fromSVGPath(HEART_D);
    const simple = hermite(['simplify', HEART, '--tolerance', '0.1', '--to', 'svg']);
    expect(simple.code).toBe(0);
    expect(simple.stdout).toContain(`d="${simplify(heart!, { tolerance: 0.1 }).toSVGPath()}"`);

    // A straight segment from (0, 0) to (10, 0), offset by 1: left of travel in a y-up frame is +y.
    const line = new HermiteSpline({
      points: [
        [0, 0],
        [10, 0],
      ],
      tangents: [
        [10, 0],
        [10, 0],
      ],
    });
    writeFileSync(join(dir, 'segment.json'), JSON.stringify(line));
    const off = hermite(['offset', 'segment.json', '--distance', '1', '--tolerance', '1e-6', '--to', 'json']);
    expect(off.code).toBe(0);
    const moved = parseDocument(off.stdout).splines[0]!.spline;
    expect(moved.toSVGPath()).toBe(offset(line, 1, { tolerance: 1e-6 }).subpaths[0]!.toSVGPath());
    expect(Array.from(moved.point(moved.domain[0]))).toEqual([0, 1]);
    expect(hermite(['offset', 'segment.json']).code).toBe(2); // --distance is required
  });

  test('stdin and stdout with -, and several files with --out-dir', () => {
    const piped = hermite(['convert', '-', '-', '--to', 'svg'], HEART_D);
    expect(piped.code).toBe(0);
    expect(piped.stdout).toContain(`d="${fromSVGPath(HEART_D)[0]!.toSVGPath()}"`);
    writeFileSync(join(dir, 'a.csv'), '0,0\n1,1\n2,0\n');
    writeFileSync(join(dir, 'b.csv'), '0,0\n0,1\n');
    const batch = hermite(['convert', 'a.csv', 'b.csv', '--out-dir', '.', '--to', 'json']);
    expect(batch).toMatchObject({ code: 0, stderr: '' }); // no progress bar: stderr is not a terminal
    expect(parseDocument(readFileSync(join(dir, 'b.json'), 'utf8')).splines[0]!.spline.pointCount).toBe(2);
  });
});

describe('progressBar', () => {
  test('draws on a terminal only, once per percent, and clears its line at the end', async () => {
    const { progressBar } = await import('../../cli/progress.mjs');
    const written: string[] = [];
    const tty = { isTTY: true, columns: 80, write: (s: string) => written.push(s) };
    const bar = progressBar(tty, 1000, 'points');
    for (let i = 1; i <= 1000; i++) bar.tick(i);
    bar.end();
    expect(written).toHaveLength(102); // 0 % (ticks 1–9), 1 %, …, 100 % and the clearing write
    expect(written[100]).toMatch(/\] 100% 1000\/1000 points$/);
    expect(written[101]).toBe('\r\x1b[2K');
    const pipe: string[] = [];
    const quiet = progressBar({ isTTY: false, write: (s: string) => pipe.push(s) }, 1000, 'points');
    quiet.tick(500);
    quiet.end();
    expect(pipe).toEqual([]);
  });
});
