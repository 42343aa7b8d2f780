// W2 total length of the 999-segment spline.
//   ours: length(a) on a fresh spline (no memoized table) at a = 1e-6, 1e-9, 1e-12 · three: getLength() with its
//   default arcLengthDivisions (200 chords over the whole curve) and with 100 per segment · bezier-js: Σ length() ·
//   paper: path.length on a fresh Path, and on a reused Path after an edit cleared its caches · kurbo:
//   BezPath::perimeter(a) (Σ CubicBez::arclen(a)) at the same three accuracies (bench/kurbo, its own process).
// Error: relative to the reference length (adaptive GL-16 per segment, bisected until halves and whole agree to
// 1e-15; its own uncertainty, from a second pass with GL-20, is printed in the notes).
import {
  bezierJsCurves,
  buildGeometry,
  freshSpline,
  loadBezierJs,
  loadPaper,
  loadThree,
  paperPath,
  randomPoints,
  threeCurve,
  versionOf,
} from '../lib/geometry.mjs';
import { kurboLabel, kurboSession } from '../lib/kurbo.mjs';
import { ms, row, sig, times, verdict } from '../lib/report.mjs';
import { timeCases } from '../lib/timing.mjs';

export async function run({ quick, timing }) {
  const g = buildGeometry(randomPoints(quick ? 50 : 1000));
  const { spline, segments, beziers, reference, points } = g;
  const title = `W2 total length (${segments} segments)`;
  const notes = [];
  const rows = [];
  reference.lengthTable();
  const L = reference.totalLength;
  notes.push(
    `Reference length ${L.toPrecision(17)}; its uncertainty (GL-16 vs GL-20, both adaptive at 1e-15) is ` +
      `${sig(reference.lengthUncertainty / L)} relative.`,
  );
  const rel = (x) => Math.abs(x - L) / L;
  const slow = quick ? {} : { rounds: 5, minRoundMs: 20 };

  const values = {};
  const accuracies = [1e-6, 1e-9, 1e-12];
  const cases = accuracies.map((a) => ({
    name: `hermite ${a}`,
    op: (s) => {
      values[`hermite ${a}`] = s.length(a);
    },
    prepare: () => freshSpline(spline),
  }));
  cases.push({ name: 'hermite warm', op: () => spline.length(1e-12) });
  const labels = {};

  const THREE = await loadThree();
  if (THREE) {
    for (const divisions of [undefined, 100 * segments]) {
      const curve = threeCurve(THREE, points);
      if (divisions) curve.arcLengthDivisions = divisions;
      const name = `three ${curve.arcLengthDivisions}`;
      labels[name] =
        `three ${versionOf('three')} (getLength, arcLengthDivisions = ${curve.arcLengthDivisions}` +
        `${divisions ? '' : ', the default'})`;
      cases.push({
        name,
        op: () => {
          values[name] = curve.getLength();
        },
        prepare: () => {
          curve.needsUpdate = true;
        },
        overrides: divisions ? slow : {},
      });
    }
  } else notes.push('three is not installed: skipped.');

  const Bezier = await loadBezierJs();
  if (Bezier) {
    const curves = bezierJsCurves(Bezier, beziers, segments);
    labels.bezier = `bezier-js ${versionOf('bezier-js')} (Σ length())`;
    cases.push({
      name: 'bezier',
      op: () => {
        let sum = 0;
        for (const c of curves) sum += c.length();
        values.bezier = sum;
      },
    });
  } else notes.push('bezier-js is not installed: skipped.');

  const paper = loadPaper();
  if (paper) {
    labels.paper = `paper ${versionOf('paper')} (Path.length, fresh Path)`;
    cases.push({
      name: 'paper',
      op: (path) => {
        values.paper = path.length;
      },
      prepare: () => {
        const path = paperPath(paper, beziers, segments);
        void path.curves; // build the Curve objects outside the timing; their lengths are not cached yet
        return path;
      },
    });
    // A user who keeps one Path and edits it: an edit calls Path#_changed with ChangeFlag.GEOMETRY (8), which
    // clears the path's and every curve's cached length; the Curve objects (and their JIT state) stay.
    labels['paper reused'] = `paper ${versionOf('paper')} (Path.length, reused Path, caches cleared by an edit)`;
    const reused = paperPath(paper, beziers, segments);
    void reused.curves;
    cases.push({
      name: 'paper reused',
      op: (path) => {
        values['paper reused'] = path.length;
      },
      prepare: () => {
        reused._changed(8);
        return reused;
      },
    });
  } else notes.push('paper is not installed: skipped.');

  // kurbo runs in its own process: one run per round, interleaved with the JS cases.
  const session = kurboSession({ command: 'arclen', beziers, accuracies });
  const kurboCases = [];
  if (session.skipped) notes.push(session.skipped);
  else {
    for (const a of accuracies)
      kurboCases.push(session.measured(`kurbo ${a}`, { accuracies: [a] }, (o) => o.results[0]));
    cases.push(...kurboCases);
  }
  const t = timeCases(cases, timing);
  session.close?.();
  const kurbo = {};
  kurboCases.forEach((c, i) => {
    kurbo[accuracies[i]] = { ms: t[c.name].ms, length: c.last.length };
  });
  const tOurs = t['hermite 1e-12'];
  const tWarm = t['hermite warm'];
  const eOurs = rel(values['hermite 1e-12']);
  for (const name of Object.keys(labels)) {
    rows.push({ library: labels[name], throughput: ms(t[name].ms), error: `${sig(rel(values[name]))} rel.` });
  }
  for (const a of accuracies) {
    const x = kurbo[a];
    if (!x) continue;
    rows.push({
      library: kurboLabel(`BezPath::perimeter(${a}); Rust, own process, one run per round`),
      throughput: ms(x.ms),
      error: `${sig(rel(x.length))} rel.`,
      goal: `(hermite length(${a}) is ${times(t[`hermite ${a}`].ms / x.ms)} kurbo's time)`,
    });
  }

  // The goals use the faster of paper's two ways (fresh and reused Path) and ours on a fresh spline.
  const goals = [verdict(`error ≤ 1e-12 rel.: ${sig(eOurs)}`, eOurs <= 1e-12)];
  let met = eOurs <= 1e-12;
  if (kurbo[1e-12]) {
    const r = tOurs.ms / kurbo[1e-12].ms;
    goals.push(verdict(`time ≤ 1.5× kurbo perimeter(1e-12): ${times(r)} kurbo's time`, r <= 1.5));
    met &&= r <= 1.5;
  }
  if (t.paper) {
    const fastest = Math.min(t.paper.ms, t['paper reused'].ms);
    const r = tOurs.ms / fastest;
    goals.push(verdict(`time ≤ paper's faster way: ${times(r)} its time`, r <= 1));
    met &&= r <= 1;
  }
  for (const a of [1e-6, 1e-9]) {
    rows.unshift({
      library: `hermite (length(${a}), fresh spline)`,
      throughput: ms(t[`hermite ${a}`].ms),
      error: `${sig(rel(values[`hermite ${a}`]))} rel.`,
    });
  }
  rows.unshift({
    library: 'hermite (length(1e-12), fresh spline)',
    throughput: `${ms(tOurs.ms)} (memoized repeat: ${ms(tWarm.ms)})`,
    error: `${sig(eOurs)} rel.`,
    goal: goals.join('; '),
    met,
  });
  return { title, rows: rows.map((r) => row({ workload: title, ...r })), notes };
}
