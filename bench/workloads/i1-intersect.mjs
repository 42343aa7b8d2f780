// I1 intersections: two 999-segment Catmull–Rom splines through 1,000 seeded random points each in the unit square
// (the shared geometry of bench/lib/geometry.mjs, two seeds), which cross about 2·10⁵ times.
//   ours: intersections(a, b, { accuracy: 1e-9 }) · paper: pathA.getIntersections(pathB) on the same Béziers ·
//   bezier-js: curve.intersects(other, 1e-4) per pair of segments whose bbox() overlap (a box cull, as its users
//   write it), for the first 2 segments of a against all of b (it is slow; timed and checked on that part). Its
//   threshold is 1e-4 because it prints t to 5 digits anyway; 1e-9 took ~70 ms per crossing.
// Errors against the independent oracle of the tests (test/support/intersection-oracle.ts: subdivision to 1e-6 boxes
// and Newton polish, loaded here through esbuild), on the crossings of the first 40 segments of a (the oracle is
// slow: ~1 ms per crossing): per library, the crossings it misses, the ones it reports twice or more (duplicates),
// results with no true crossing near them (extra), and the largest distance of a matched point. Each library's
// results on those segments are the ones scored (ours: ua < u_40; paper: curve index < 40). Totals are noted.
// Timing (each run takes seconds, on a shared 2-core machine): one interleaved round; ours after one warm-up run,
// the peers without one.
import { readFileSync } from 'node:fs';
import {
  bezierJsCurves,
  buildGeometry,
  freshSpline,
  hermite,
  loadBezierJs,
  loadPaper,
  paperPath,
  ROOT,
  randomPoints,
  SEED,
  versionOf,
} from '../lib/geometry.mjs';
import { ms, rate, row, sig, times, verdict } from '../lib/report.mjs';
import { timeCases } from '../lib/timing.mjs';

/** The oracle of the tests, transpiled by esbuild (it has no imports). */
async function loadOracle() {
  const esbuild = await import('esbuild');
  const source = readFileSync(`${ROOT}test/support/intersection-oracle.ts`, 'utf8');
  const { code } = esbuild.transformSync(source, { loader: 'ts', format: 'esm' });
  return import(`data:text/javascript;base64,${Buffer.from(code).toString('base64')}`);
}

/** Matches reported points (flat x, y) to the oracle's roots within `tol` (a grid of cell `tol`). */
function score(points, roots, tol) {
  const cell = (x) => Math.floor(x / tol);
  const grid = new Map();
  roots.forEach((r, i) => {
    const key = `${cell(r.point[0])},${cell(r.point[1])}`;
    const list = grid.get(key);
    if (list) list.push(i);
    else grid.set(key, [i]);
  });
  const hits = new Int32Array(roots.length);
  let extra = 0;
  let worst = 0;
  for (let p = 0; p < points.length; p += 2) {
    const x = points[p];
    const y = points[p + 1];
    let best = -1;
    let bestD = tol;
    for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (const i of grid.get(`${cell(x) + dx},${cell(y) + dy}`) ?? []) {
          const d = Math.hypot(roots[i].point[0] - x, roots[i].point[1] - y);
          if (d <= bestD) {
            bestD = d;
            best = i;
          }
        }
      }
    }
    if (best < 0) extra++;
    else {
      hits[best]++;
      worst = Math.max(worst, bestD);
    }
  }
  let missed = 0;
  let duplicates = 0;
  for (const h of hits) {
    if (h === 0) missed++;
    else duplicates += h - 1;
  }
  return { missed, duplicates, extra, worst };
}

const describeScore = (s) =>
  `${s.missed} missed, ${s.duplicates} duplicated, ${s.extra} extra; max ${sig(s.worst)} from the true point`;

export async function run({ quick, timing }) {
  const n = quick ? 60 : 1000;
  const g1 = buildGeometry(randomPoints(n, SEED));
  const g2 = buildGeometry(randomPoints(n, SEED + 1));
  const title = `I1 intersections (two ${n - 1}-segment splines)`;
  const notes = [];
  const rows = [];
  const { oracleIntersections } = await loadOracle();
  const t0 = performance.now();
  const peerSegments = quick ? 10 : 40;
  const roots = oracleIntersections(g1.beziers.subarray(0, 8 * peerSegments), g2.beziers, 2, 1e-6);
  notes.push(
    `oracle: ${roots.length.toLocaleString('en-US')} crossings of the first ${peerSegments} segments of a ` +
      `in ${ms(performance.now() - t0)}.`,
  );
  const peerRoots = roots;
  // bezier-js takes ~50 ms per crossing even at threshold 1e-4: it gets the first 2 segments of a (~400 crossings).
  const bezierSegments = 2;
  const uLimit = g1.spline.knots[peerSegments];
  // A match is a reported point within 1e-7 of a true crossing (the closest two true crossings here are farther
  // apart than that, and every library reports far more accurately when it finds a crossing at all).
  const tol = 1e-7;

  let ours = [];
  const cases = [
    {
      name: 'hermite',
      op: () => (ours = hermite.intersections(g1.spline, g2.spline, { accuracy: 1e-9 })),
      overrides: { minRoundMs: 0, warmupMs: 0, warmupOps: 1 },
    },
  ];
  const slow = { minRoundMs: 0, warmupMs: 0, warmupOps: 0 };
  const peers = [];
  const paper = loadPaper();
  if (paper) {
    const pa = paperPath(paper, g1.beziers, g1.segments);
    const pb = paperPath(paper, g2.beziers, g2.segments);
    const peer = {
      name: 'paper',
      label: `paper ${versionOf('paper')} (getIntersections)`,
      points: [],
      roots,
      count: 0,
    };
    peers.push(peer);
    cases.push({
      name: 'paper',
      op: () => {
        const found = pa.getIntersections(pb);
        peer.total = found.length;
        peer.points = found
          .filter((loc) => loc.curve.index < peerSegments)
          .flatMap((loc) => [loc.point.x, loc.point.y]);
      },
      overrides: slow,
    });
  } else notes.push('paper is not installed: skipped.');

  const Bezier = await loadBezierJs();
  if (Bezier) {
    const ca = bezierJsCurves(Bezier, g1.beziers, g1.segments).slice(0, bezierSegments);
    const cb = bezierJsCurves(Bezier, g2.beziers, g2.segments);
    const boxA = ca.map((c) => c.bbox());
    const boxB = cb.map((c) => c.bbox());
    const peer = {
      name: 'bezier',
      label: `bezier-js ${versionOf('bezier-js')} (intersects(·, 1e-4) per box-culled pair; first ${bezierSegments} segments of a)`,
      points: [],
      roots: peerRoots.filter((r) => r.segA < bezierSegments),
    };
    peers.push(peer);
    cases.push({
      name: 'bezier',
      op: () => {
        const points = [];
        for (let i = 0; i < ca.length; i++) {
          const x = boxA[i];
          for (let j = 0; j < cb.length; j++) {
            const y = boxB[j];
            if (x.x.min > y.x.max || y.x.min > x.x.max || x.y.min > y.y.max || y.y.min > x.y.max) continue;
            for (const hit of ca[i].intersects(cb[j], 1e-4)) {
              const p = ca[i].get(Number(hit.split('/')[0]));
              points.push(p.x, p.y);
            }
          }
        }
        peer.points = points;
      },
      overrides: slow,
    });
  } else notes.push('bezier-js is not installed: skipped.');

  const fresh = [freshSpline(g1.spline), freshSpline(g2.spline)];
  const f0 = performance.now();
  hermite.intersections(fresh[0], fresh[1], { accuracy: 1e-9 });
  const freshMs = performance.now() - f0;
  const t = timeCases(cases, { ...timing, rounds: 1 });
  const ourScore = score(
    ours.filter((r) => r.ua < uLimit).flatMap((r) => [r.point[0], r.point[1]]),
    roots,
    tol,
  );
  const paperPeer = peers.find((p) => p.name === 'paper');
  notes.push(
    `totals over all segments: hermite ${ours.length.toLocaleString('en-US')}` +
      (paperPeer ? `, paper ${paperPeer.total.toLocaleString('en-US')}` : '') +
      ' intersections.',
  );
  notes.push(`hermite on fresh splines (box trees built in the call, one cold run): ${ms(freshMs)}.`);
  const kinds = {};
  for (const r of ours) kinds[r.kind] = (kinds[r.kind] ?? 0) + 1;
  notes.push(`hermite kinds: ${JSON.stringify(kinds)}.`);
  for (const peer of peers) {
    const s = score(peer.points, peer.roots, tol);
    // bezier-js prints t to 5 significant digits in its "t1/t2" strings, so its points are only ~1e-5 exact: it is
    // also scored with a match radius of 3e-4 (below the typical spacing of crossings here, ~2e-3).
    const loose = peer.name === 'bezier' ? `; within 3e-4: ${describeScore(score(peer.points, peer.roots, 3e-4))}` : '';
    rows.push({
      library: peer.label,
      throughput: rate(peer.name === 'paper' ? peer.total : peer.roots.length, t[peer.name].ms, 'crossings'),
      error: `within ${sig(tol)}: ${describeScore(s)}${loose}`,
    });
  }
  const complete = ourScore.missed === 0 && ourScore.duplicates === 0 && ourScore.extra === 0;
  const goals = [verdict(`every crossing once: ${describeScore(ourScore)}`, complete)];
  let met = complete;
  if (t.paper) {
    const ratio = t.hermite.ms / t.paper.ms;
    goals.push(verdict(`≤ ½ of paper's time: ${times(ratio)} its time`, ratio <= 0.5));
    met &&= ratio <= 0.5;
  }
  rows.unshift({
    library: 'hermite (intersections, accuracy 1e-9)',
    throughput: rate(ours.length, t.hermite.ms, 'crossings'),
    error: `within ${sig(tol)}: ${describeScore(ourScore)}`,
    goal: goals.join('; '),
    met,
  });
  return { title, rows: rows.map((x) => row({ workload: title, ...x })), notes };
}
