// W3 1,001 points evenly spaced by arc length (1,000 equal arcs).
//   ours: sampleByLength(1001, out) at the default accuracy (1e-9; the goal's row) and at 1e-11 · three:
//   getSpacedPoints(1000) (default arcLengthDivisions = 200, and 100 per segment) · paper: path.getPointAt(j·L/1000)
//   · kurbo: per segment arclen(a) (the table), then inv_arclen(s − start, a) and eval, at a = 1e-9 and 1e-11, cold
//   (bench/kurbo, its own process, one run per round).
// Each library is timed cold (fresh objects: the arc-length tables are built inside the timing) and warm (repeat
// on the same object, tables cached).
// Error: chord-independent spacing error. Each returned point's parameter is recovered from the point itself
// (walking forward along the reference curve; every point lies on the curve), its arc length s_j taken from the
// reference, and the error is max_j |s_j − s_{j−1} − L/1000| with the reference L.
import {
  buildGeometry,
  freshSpline,
  loadPaper,
  loadThree,
  paperPath,
  randomPoints,
  threeCurve,
  versionOf,
} from '../lib/geometry.mjs';
import { kurboLabel, kurboSession } from '../lib/kurbo.mjs';
import { rate, row, sig, times, verdict } from '../lib/report.mjs';
import { timeCases } from '../lib/timing.mjs';

const ACCURACY = 1e-11;

export async function run({ quick, timing }) {
  const g = buildGeometry(randomPoints(quick ? 50 : 1000));
  const { spline, segments, beziers, reference, points } = g;
  const count = quick ? 101 : 1001;
  const arcs = count - 1;
  const title = `W3 ${count.toLocaleString('en-US')} arc-length-spaced points`;
  const notes = [];
  const rows = [];
  reference.lengthTable();
  const L = reference.totalLength;

  /** The spacing error of a flat list of points, and how many points were not on the curve. */
  const spacingError = (flat) => {
    const { us, offCurve, maxMiss } = reference.recoverParameters(flat, count, 1e-9);
    let worst = 0;
    let worstPosition = 0;
    let prev = 0;
    for (let j = 1; j < count; j++) {
      const s = reference.lengthAt(us[j]);
      worst = Math.max(worst, Math.abs(s - prev - L / arcs));
      worstPosition = Math.max(worstPosition, Math.abs(s - (L * j) / arcs));
      prev = s;
    }
    const off = offCurve ? ` (${offCurve} points off the curve by up to ${sig(maxMiss)})` : '';
    return { worst, worstPosition, text: `${sig(worst)} max spacing error${off}` };
  };

  const slow = quick ? {} : { minRoundMs: 20 };
  const out = new Float64Array(2 * count);
  const outDefault = new Float64Array(2 * count);
  const cases = [
    {
      name: 'hermite default cold',
      op: (s) => s.sampleByLength(count, outDefault),
      prepare: () => freshSpline(spline),
    },
    { name: 'hermite default warm', op: () => spline.sampleByLength(count, outDefault) },
    { name: 'hermite cold', op: (s) => s.sampleByLength(count, out, ACCURACY), prepare: () => freshSpline(spline) },
    { name: 'hermite warm', op: () => spline.sampleByLength(count, out, ACCURACY) },
  ];
  const peers = [];
  const both = (t0, t1) => `${rate(count, t0.ms, 'pts')} cold · ${rate(count, t1.ms, 'pts')} warm`;

  const THREE = await loadThree();
  if (THREE) {
    for (const divisions of [undefined, 100 * segments]) {
      const curve = threeCurve(THREE, points);
      if (divisions) curve.arcLengthDivisions = divisions;
      const name = `three ${curve.arcLengthDivisions}`;
      const peer = {
        name,
        label:
          `three ${versionOf('three')} (getSpacedPoints, arcLengthDivisions = ${curve.arcLengthDivisions}` +
          `${divisions ? '' : ', the default'})`,
        got: undefined,
      };
      peers.push(peer);
      const overrides = divisions ? slow : {};
      cases.push(
        {
          name: `${name} cold`,
          op: () => {
            peer.got = curve.getSpacedPoints(arcs);
          },
          prepare: () => {
            curve.needsUpdate = true;
          },
          overrides,
        },
        { name: `${name} warm`, op: () => curve.getSpacedPoints(arcs), overrides },
      );
    }
  } else notes.push('three is not installed: skipped.');

  const paper = loadPaper();
  if (paper) {
    const peer = { name: 'paper', label: `paper ${versionOf('paper')} (Path.getPointAt)`, got: undefined };
    peers.push(peer);
    const sample = (path) => {
      const length = path.length;
      const pts = [];
      for (let j = 0; j < count; j++) pts.push(path.getPointAt(j === arcs ? length : (length * j) / arcs));
      peer.got = pts;
    };
    const warmPath = paperPath(paper, beziers, segments);
    cases.push(
      {
        name: 'paper cold',
        op: sample,
        prepare: () => {
          const path = paperPath(paper, beziers, segments);
          void path.curves;
          return path;
        },
      },
      { name: 'paper warm', op: () => sample(warmPath) },
    );
  } else notes.push('paper is not installed: skipped.');

  const session = kurboSession({ command: 'inv_arclen', beziers, count, accuracies: [1e-9, ACCURACY] });
  const kurboCases = [];
  if (session.skipped) notes.push(session.skipped);
  else {
    for (const a of [1e-9, ACCURACY]) {
      kurboCases.push(session.measured(`kurbo ${a}`, { accuracies: [a] }, (o) => ({ a, ...o.results[0] })));
    }
    cases.push(...kurboCases);
  }

  const t = timeCases(cases, timing);
  session.close?.();
  const tCold = t['hermite default cold'];
  const tWarm = t['hermite default warm'];
  const eOurs = spacingError(outDefault);
  const eTight = spacingError(out);
  notes.push(
    `hermite: spacing error ${sig(eOurs.worst)} at the default accuracy (1e-9), ${sig(eTight.worst)} with accuracy ` +
      `${ACCURACY}; largest |s_j − j·L/${arcs}| = ${sig(eOurs.worstPosition)} and ${sig(eTight.worstPosition)}.`,
  );
  rows.push({
    library: `hermite (sampleByLength, accuracy ${ACCURACY})`,
    throughput: both(t['hermite cold'], t['hermite warm']),
    error: eTight.text,
  });
  for (const c of kurboCases) {
    const k = c.last;
    rows.push({
      library: kurboLabel(`arclen + inv_arclen(·, ${k.a}) per segment, cold; Rust, own process`),
      throughput: `${rate(count, t[c.name].ms, 'pts')} cold`,
      error: spacingError(Float64Array.from(k.points)).text,
    });
  }
  for (const peer of peers) {
    const flat = new Float64Array(2 * count);
    peer.got.forEach((p, j) => {
      flat[2 * j] = p.x;
      flat[2 * j + 1] = p.y;
    });
    rows.push({
      library: peer.label,
      throughput: both(t[`${peer.name} cold`], t[`${peer.name} warm`]),
      error: spacingError(flat).text,
    });
  }

  const coldRate = (count / tCold.ms) * 1000;
  const warmRate = (count / tWarm.ms) * 1000;
  const met = eOurs.worst <= 1e-10 && coldRate >= 1e6 && warmRate >= 1e6;
  rows.unshift({
    library: 'hermite (sampleByLength, default accuracy 1e-9)',
    throughput: both(tCold, tWarm),
    error: eOurs.text,
    goal: [
      verdict(`spacing error ≤ 1e-10: ${sig(eOurs.worst)}`, eOurs.worst <= 1e-10),
      verdict(`≥ 1M pts/s cold (tables built in the call): ${times(coldRate / 1e6)}`, coldRate >= 1e6),
      verdict(`≥ 1M pts/s warm: ${times(warmRate / 1e6)}`, warmRate >= 1e6),
    ].join('; '),
    met,
  });
  return { title, rows: rows.map((r) => row({ workload: title, ...r })), notes };
}
