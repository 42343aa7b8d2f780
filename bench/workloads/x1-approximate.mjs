// X1 approximation with proven bounds (issue 14): offset of the 999-segment Catmull–Rom spline by d = 0.01 at
// tolerances 1e-4 and 1e-6 (ours `offset`, kurbo `offset_cubic` per segment), fitting a deterministic 2,000-point
// freehand stroke at 1e-3 and 1e-5 (ours `fitPoints`, kurbo `fit_to_bezpath` and `fit_to_bezpath_opt`), and paper's
// `simplify` on the same stroke. Error: the Hausdorff distance, both directions, to the exact target (the offset set
// p + d·n, or the polyline through the points), measured independently by bench/lib/approx-measure.mjs.
import { bezierFamily, beziersOf, hausdorffBoth, offsetFamily, polylineFamily } from '../lib/approx-measure.mjs';
import { buildGeometry, hermite, loadPaper, randomPoints, rng, versionOf } from '../lib/geometry.mjs';
import { kurboLabel, kurboSession } from '../lib/kurbo.mjs';
import { ms, row, sig, times, verdict } from '../lib/report.mjs';
import { timeCases } from '../lib/timing.mjs';

const DISTANCE = 0.01;
const OFFSET_TOLERANCES = [1e-4, 1e-6];
const FIT_TOLERANCES = [1e-3, 1e-5];

/** A deterministic freehand-like stroke: a smoothly wandering heading, steps of 0.0015, jitter ±1e-4 (seeded). */
export function freehandStroke(n, seed = 7) {
  const r = rng(seed);
  const xy = new Float64Array(2 * n);
  let x = 0.1;
  let y = 0.5;
  let heading = 0;
  let turn = 0;
  for (let i = 0; i < n; i++) {
    turn = 0.98 * (turn + (r() - 0.5) * 0.02);
    heading += turn;
    x += 0.0015 * Math.cos(heading);
    y += 0.0015 * Math.sin(heading);
    xy[2 * i] = x + (r() - 0.5) * 2e-4;
    xy[2 * i + 1] = y + (r() - 0.5) * 2e-4;
  }
  return xy;
}

const count = (b) => b.length / 8;

export async function run({ quick, timing }) {
  const g = buildGeometry(randomPoints(quick ? 50 : 1000));
  const { spline, segments, beziers } = g;
  const strokeN = quick ? 200 : 2000;
  const stroke = freehandStroke(strokeN);
  const strokePoints = Array.from({ length: strokeN }, (_, i) => [stroke[2 * i], stroke[2 * i + 1]]);
  const title = `X1 offset d = ${DISTANCE} (${segments} segments) and fit of a ${strokeN}-point stroke`;
  const notes = [];
  const rows = [];
  const one = { ...timing, rounds: quick ? 1 : 3, warmupOps: 1, warmupMs: 0, minRoundMs: 0, maxRepsPerRound: 1 };

  // Offsets.
  const offsetSession = kurboSession({ command: 'offset', beziers, distance: DISTANCE, tolerances: OFFSET_TOLERANCES });
  if (offsetSession.skipped) notes.push(`kurbo offset: ${offsetSession.skipped}`);
  let kurboOffset;
  try {
    kurboOffset = offsetSession.skipped ? undefined : offsetSession.run();
  } catch (error) {
    notes.push(`kurbo offset failed: ${error.message}`);
  } finally {
    offsetSession.close?.();
  }
  const target = offsetFamily(beziers, DISTANCE);
  for (const tol of OFFSET_TOLERANCES) {
    let path;
    const t = timeCases(
      [{ name: 'hermite', op: () => (path = hermite.offset(spline, DISTANCE, { tolerance: tol })) }],
      one,
    );
    const ours = beziersOf(path);
    const e = hausdorffBoth(bezierFamily(ours), target, 50 * tol);
    const k = kurboOffset?.results.find((r) => r.tolerance === tol);
    const goals = [verdict(`within ${tol}: ${sig(e.max / tol)}× the tolerance`, e.max <= tol)];
    let met = e.max <= tol;
    if (k) {
      const kb = Float64Array.from(k.cubics);
      const ke = hausdorffBoth(bezierFamily(kb), target, 50 * tol);
      goals.push(verdict(`segments ≤ kurbo's: ${count(ours)} vs ${k.count}`, count(ours) <= k.count));
      met &&= count(ours) <= k.count;
      rows.push({
        library: kurboLabel(`offset_cubic, tolerance ${tol}`),
        throughput: `${ms(k.ms)}, ${k.count.toLocaleString('en-US')} cubics`,
        error: `Hausdorff ${sig(ke.max, 3)} (${sig(ke.max / tol)}× the tolerance; to target ${sig(ke.toTarget, 3)}, from target ${sig(ke.fromTarget, 3)})`,
      });
      notes.push(`offset at ${tol}: ours ${sig(t.hermite.ms / k.ms)}× kurbo's time.`);
    }
    rows.splice(rows.length - (k ? 1 : 0), 0, {
      library: `hermite (offset, tolerance ${tol})`,
      throughput: `${ms(t.hermite.ms)}, ${count(ours).toLocaleString('en-US')} cubics`,
      error: `Hausdorff ${sig(e.max, 3)} (to target ${sig(e.toTarget, 3)}, from target ${sig(e.fromTarget, 3)})`,
      goal: goals.join('; '),
      met,
    });
  }

  // Fits.
  const poly = polylineFamily(stroke);
  const fitSession = kurboSession({ command: 'fit', points: stroke, tolerances: FIT_TOLERANCES });
  let kurboFit;
  if (fitSession.skipped) notes.push(`kurbo fit: ${fitSession.skipped}`);
  else {
    try {
      kurboFit = fitSession.run({
        timing: { warmupOps: 0, warmupMs: 0, rounds: 1, minRoundMs: 0, maxRepsPerRound: 1 },
      });
    } catch (error) {
      notes.push(`kurbo fit failed: ${error.message}`);
    } finally {
      fitSession.close();
    }
  }
  const paper = loadPaper();
  for (const tol of FIT_TOLERANCES) {
    let curve;
    const t = timeCases(
      [{ name: 'hermite', op: () => (curve = hermite.fitPoints(strokePoints, { tolerance: tol })) }],
      {
        ...timing,
        ...(quick ? {} : { rounds: 5, minRoundMs: 0, maxRepsPerRound: 1 }),
      },
    );
    const ours = beziersOf(curve);
    const e = hausdorffBoth(bezierFamily(ours), poly, 50 * tol);
    const goals = [verdict(`within ${tol}: ${sig(e.max / tol)}× the tolerance`, e.max <= tol)];
    let met = e.max <= tol;
    const peerRows = [];
    for (const method of ['fit_to_bezpath', 'fit_to_bezpath_opt']) {
      const k = kurboFit?.results.find((r) => r.tolerance === tol && r.method === method);
      if (!k) continue;
      const ke = hausdorffBoth(bezierFamily(Float64Array.from(k.cubics)), poly, 1e3 * tol);
      goals.push(verdict(`segments ≤ ${method}'s: ${count(ours)} vs ${k.count}`, count(ours) <= k.count));
      met &&= count(ours) <= k.count;
      if (method === 'fit_to_bezpath_opt') {
        goals.push(verdict(`≥ 10× faster than ${method}: ${times(k.ms / t.hermite.ms)}`, k.ms >= 10 * t.hermite.ms));
        met &&= k.ms >= 10 * t.hermite.ms;
      }
      peerRows.push({
        library: kurboLabel(`${method}, tolerance ${tol}`),
        throughput: `${ms(k.ms)}, ${k.count} cubics`,
        error: `Hausdorff ${sig(ke.max, 3)} (${sig(ke.max / tol)}× the tolerance)`,
      });
    }
    if (paper) {
      const path = new paper.Path({ segments: strokePoints, insert: false });
      const t0 = performance.now();
      // paper's PathFitter compares squared distances (findMaxError) with its tolerance: tol² for a distance tol.
      path.simplify(tol * tol);
      const pms = performance.now() - t0;
      const pb = new Float64Array(8 * path.curves.length);
      path.curves.forEach((c, i) => {
        pb.set(c.getValues(), 8 * i);
      });
      const pe = hausdorffBoth(bezierFamily(pb), poly, 1e3 * tol);
      peerRows.push({
        library: `paper ${versionOf('paper')} (Path.simplify(${sig(tol * tol)}), one call)`,
        throughput: `${ms(pms)}, ${count(pb)} cubics`,
        error: `Hausdorff ${sig(pe.max, 3)} (${sig(pe.max / tol)}× the tolerance)`,
      });
    }
    rows.push({
      library: `hermite (fitPoints, tolerance ${tol})`,
      throughput: `${ms(t.hermite.ms)}, ${count(ours)} cubics`,
      error: `Hausdorff ${sig(e.max, 3)} (to polyline ${sig(e.toTarget, 3)}, from polyline ${sig(e.fromTarget, 3)})`,
      goal: goals.join('; '),
      met,
    });
    rows.push(...peerRows);
  }
  notes.push(
    'Errors are measured by bench/lib/approx-measure.mjs (sampling plus golden-section search on the exact target), not by the library.',
  );
  return { title, rows: rows.map((x) => row({ workload: title, ...x })), notes };
}
