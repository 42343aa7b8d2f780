// W9 SVG path parsing on large path data (issue 15 item 12): fromSVGPath on 1 MB of path data, against svgpath's
// parser on the same text. Two inputs: the 'M0 0 L' + '.1'.repeat(499990) (250k line segments of tightly
// packed numbers) and a 1 MB run of absolute cubic commands. Reported: time, MB/s of input, and the heap growth
// while the result is alive (the spline data alone is ~120 bytes per segment: knots, points, tangents, coefficients).
import { createRequire } from 'node:module';
import { ms, row } from '../lib/report.mjs';
import { timeCases } from '../lib/timing.mjs';

const require = createRequire(import.meta.url);

export async function run({ quick, timing }) {
  const lib = await import('../../dist/index.js');
  const size = quick ? 100_000 : 1_000_000;
  const lines = `M0 0 L${'.1'.repeat(2 * Math.floor((size - 6) / 4))}`; // an even count: whole pairs
  let cubic = 'M0 0';
  for (let i = 0; cubic.length < size - 40; i++) cubic += `C${i} 1 ${i + 0.5} 2 ${i + 1} 0`;
  let svgpath;
  try {
    svgpath = require('svgpath');
  } catch {
    svgpath = undefined;
  }
  const title = `W9 SVG path parsing (${(size / 1e6).toFixed(1)} MB of path data)`;
  const rows = [];
  const notes = [];
  for (const [label, d] of [
    ['L .1.1.1…', lines],
    ['C commands', cubic],
  ]) {
    let segments = 0;
    const cases = [
      {
        name: 'hermite',
        op: () => {
          segments = lib.fromSVGPath(d).reduce((a, s) => a + s.segmentCount, 0);
        },
      },
    ];
    if (svgpath) cases.push({ name: 'svgpath', op: () => svgpath(d).toString().length });
    const t = timeCases(cases, { ...timing, rounds: Math.min(timing.rounds, 5) });
    globalThis.gc?.();
    const before = process.memoryUsage().heapUsed;
    const keep = lib.fromSVGPath(d);
    const grown = process.memoryUsage().heapUsed - before;
    const mbps = d.length / 1e6 / (t.hermite.ms / 1000);
    rows.push({
      library: `hermite fromSVGPath (${label})`,
      throughput: `${ms(t.hermite.ms)} (${mbps.toFixed(2)} MB/s, ${segments} segments)`,
      error: `heap +${(grown / 1e6).toFixed(1)} MB for ${(d.length / 1e6).toFixed(2)} MB of text (${keep.length} subpaths)`,
    });
    if (svgpath)
      rows.push({ library: `svgpath (parse + toString, ${label})`, throughput: ms(t.svgpath.ms), error: '—' });
  }
  if (!svgpath) notes.push('svgpath is not installed: skipped.');
  return { title, rows: rows.map((x) => row({ workload: title, ...x })), notes };
}
