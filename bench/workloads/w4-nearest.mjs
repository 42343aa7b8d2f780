// W4 nearest point: 10,000 seeded random queries in the unit square.
//   ours: nearest(q, out) · paper: path.getNearestLocation(point) · bezier-js: min over the 999 curves of
//   project(point) (bezier-js has no multi-curve nearest; a user loops over the curves).
//   kurbo: ParamCurveNearest::nearest(q, 1e-12) on every segment whose tight bounding box can beat the best so far,
//   in index order and sorted by box distance (bench/kurbo, its own process, one run per round; all 10,000 queries).
// The JS peers are slow (every query visits every curve), so they answer the first 500 queries (timed and checked
// on those); ours answers all 10,000. The box tree ours builds on first use is warmed up (its build time is noted).
// Error: |distance − true distance| per query, the truth from brute force (every segment whose control hull can
// beat the best so far is sampled at 64 points, each sampled minimum refined by golden section and Newton).
import {
  bezierJsCurves,
  buildGeometry,
  freshSpline,
  loadBezierJs,
  loadPaper,
  paperPath,
  randomPoints,
  rng,
  versionOf,
} from '../lib/geometry.mjs';
import { kurboLabel, kurboSession, ONE_ROUND } from '../lib/kurbo.mjs';
import { ms, rate, row, sig, times, verdict } from '../lib/report.mjs';
import { timeCases } from '../lib/timing.mjs';

export async function run({ quick, timing }) {
  const g = buildGeometry(randomPoints(quick ? 50 : 1000));
  const { spline, segments, beziers, reference } = g;
  const total = quick ? 50 : 10_000;
  const peerCount = quick ? 10 : 500;
  const title = `W4 nearest point (${total.toLocaleString('en-US')} queries)`;
  const notes = [];
  const rows = [];

  const r = rng(7);
  const queries = [];
  for (let i = 0; i < total; i++) queries.push(Float64Array.of(r(), r()));
  const truth = queries.map((q) => reference.nearest(q[0], q[1]).distance);

  /** Largest |d − truth| over the first `n` queries, and how many beat the truth (a truth failure) by > 1e-15. */
  const check = (distances, n) => {
    let worst = 0;
    let below = 0;
    for (let i = 0; i < n; i++) {
      const e = distances[i] - truth[i];
      worst = Math.max(worst, Math.abs(e));
      if (e < -1e-15) below++;
    }
    return { worst, below };
  };

  const result = { u: 0, point: new Float64Array(2), distance: 0, segment: 0, t: 0 };
  const distances = new Float64Array(total);
  const cases = [
    {
      name: 'hermite',
      op: () => {
        for (let i = 0; i < total; i++) distances[i] = spline.nearest(queries[i], result).distance;
      },
    },
    { name: 'hermite first query', op: (s) => s.nearest(queries[0]), prepare: () => freshSpline(spline) },
  ];
  const slow = quick ? {} : { minRoundMs: 0, warmupMs: 0, warmupOps: 1 };
  const peers = [];

  const paper = loadPaper();
  if (paper) {
    const path = paperPath(paper, beziers, segments);
    const pts = queries.slice(0, peerCount).map((q) => new paper.Point(q[0], q[1]));
    const d = new Float64Array(peerCount);
    peers.push({
      name: 'paper',
      label: `paper ${versionOf('paper')} (getNearestLocation; first ${peerCount.toLocaleString('en-US')} queries)`,
      d,
    });
    cases.push({
      name: 'paper',
      op: () => {
        for (let i = 0; i < peerCount; i++) {
          const loc = path.getNearestLocation(pts[i]);
          d[i] = loc.point.getDistance(pts[i]);
        }
      },
      overrides: slow,
    });
  } else notes.push('paper is not installed: skipped.');

  const Bezier = await loadBezierJs();
  if (Bezier) {
    const curves = bezierJsCurves(Bezier, beziers, segments);
    const d = new Float64Array(peerCount);
    peers.push({
      name: 'bezier',
      label:
        `bezier-js ${versionOf('bezier-js')} (min of project over all curves; ` +
        `first ${peerCount.toLocaleString('en-US')} queries)`,
      d,
    });
    cases.push({
      name: 'bezier',
      op: () => {
        for (let i = 0; i < peerCount; i++) {
          const q = { x: queries[i][0], y: queries[i][1] };
          let best = Infinity;
          for (const c of curves) {
            const p = c.project(q);
            const dist = Math.hypot(p.x - q.x, p.y - q.y);
            if (dist < best) best = dist;
          }
          d[i] = best;
        }
      },
      overrides: slow,
    });
  } else notes.push('bezier-js is not installed: skipped.');

  const KURBO_ACCURACY = 1e-12;
  // kurbo answers the first 2,000 queries (≈ 0.3 s a run on this machine), one cull per run.
  const kurboCount = Math.min(total, 2000);
  const flatQueries = new Float64Array(2 * kurboCount);
  for (let i = 0; i < kurboCount; i++) flatQueries.set(queries[i], 2 * i);
  const session = kurboSession({ command: 'nearest', beziers, queries: flatQueries, accuracy: KURBO_ACCURACY });
  const kurboCases = [];
  if (session.skipped) notes.push(session.skipped);
  else {
    // The program times both culls on every run; each case reports one of them.
    for (const cull of ['index', 'sorted']) {
      kurboCases.push(
        session.measured(
          `kurbo ${cull}`,
          { culls: [cull], timing: { ...ONE_ROUND, warmupOps: 1, minRoundMs: 0 } },
          (o) => ({
            boxMs: o.boxMs,
            ...o.results[0],
          }),
        ),
      );
    }
    cases.push(...kurboCases);
  }
  const t = timeCases(cases, timing);
  session.close?.();
  const tOurs = t.hermite;
  const tPaper = t.paper;
  const eOurs = check(distances, total);
  notes.push(
    `hermite: the first query on a fresh spline (box tree build included) takes ${ms(t['hermite first query'].ms)}.`,
  );
  if (eOurs.below) notes.push(`hermite beat the brute-force truth on ${eOurs.below} queries (truth missed a minimum).`);
  for (const peer of peers) {
    const e = check(peer.d, peerCount);
    rows.push({
      library: peer.label,
      throughput: rate(peerCount, t[peer.name].ms, 'queries'),
      error: `${sig(e.worst)} max |Δd|`,
    });
  }

  let kurboBest;
  for (const c of kurboCases) {
    const k = c.last;
    const e = check(k.distances, kurboCount);
    const tk = t[c.name];
    if (!kurboBest || tk.ms < kurboBest.ms) kurboBest = { ms: tk.ms, worst: e.worst, cull: k.cull };
    rows.push({
      library: kurboLabel(
        `nearest(q, ${KURBO_ACCURACY}) with a box cull, ${k.cull === 'index' ? 'segments in order' : 'boxes sorted by distance'}; ` +
          `${sig(k.visitedPerQuery)} segments per query; first ${kurboCount.toLocaleString('en-US')} queries; Rust, own process`,
      ),
      throughput: rate(kurboCount, tk.ms, 'queries'),
      error: `${sig(e.worst)} max |Δd|`,
    });
  }
  if (kurboCases.length)
    notes.push(`kurbo: its ${beziers.length / 8} bounding boxes take ${ms(kurboCases[0].last.boxMs)} (not timed).`);

  const qps = (total / tOurs.ms) * 1000;
  const goals = [
    verdict(`every query within 1e-12: max ${sig(eOurs.worst)}`, eOurs.worst <= 1e-12),
    verdict(`≥ 20,000 queries/s: ${times(qps / 20_000)}`, qps >= 20_000),
  ];
  let metKurbo = true;
  if (kurboBest) {
    const r = ((kurboBest.ms / kurboCount) * total) / tOurs.ms;
    const as = eOurs.worst <= Math.max(kurboBest.worst, 1e-15);
    metKurbo = r >= 10 && as;
    goals.push(
      verdict(
        `≥ 10× kurbo's faster cull (${kurboBest.cull}) at its error or better: ${times(r)}, error ${sig(eOurs.worst)} vs ${sig(kurboBest.worst)}`,
        metKurbo,
      ),
    );
  }
  if (tPaper) goals.push(`${times(((tPaper.ms / peerCount) * total) / tOurs.ms)} paper's speed`);
  rows.unshift({
    library: 'hermite (nearest)',
    throughput: rate(total, tOurs.ms, 'queries'),
    error: `${sig(eOurs.worst)} max |Δd|`,
    goal: goals.join('; '),
    met: eOurs.worst <= 1e-12 && qps >= 20_000 && metKurbo,
  });
  return { title, rows: rows.map((x) => row({ workload: title, ...x })), notes };
}
