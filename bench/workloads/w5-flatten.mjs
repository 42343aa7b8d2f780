// W5 flatten to 0.25 px: the geometry scaled to 1000 px (same seed), flattened by ours (flatten(0.25, sink) into a
// typed array), paper (path.flatten(0.25) on a fresh clone) and kurbo (kurbo::flatten(&path, 0.25, callback) into a
// Vec; bench/kurbo, its own process, one run per round).
// Error: the Hausdorff distance, both directions, between each polyline edge and the curve piece between its end
// vertices (vertex parameters recovered from the vertices; dense sampling with golden-section refinement), the
// maximum over edges; it bounds the global Hausdorff distance from above.
import { buildGeometry, loadPaper, paperPath, randomPoints, versionOf } from '../lib/geometry.mjs';
import { kurboLabel, kurboSession } from '../lib/kurbo.mjs';
import { ms, row, sig, times, verdict } from '../lib/report.mjs';
import { timeCases } from '../lib/timing.mjs';

const TOLERANCE = 0.25;
const SCALE = 1000;

export async function run({ quick, timing }) {
  const g = buildGeometry(randomPoints(quick ? 50 : 1000, undefined, SCALE));
  const { spline, segments, beziers, reference } = g;
  const title = `W5 flatten to ${TOLERANCE} px (${segments} segments, ${SCALE} px square)`;
  const notes = [];
  const rows = [];

  // A sink writing into a growable Float64Array.
  let buffer = new Float64Array(1 << 16);
  let n = 0;
  const push = (x, y) => {
    if (2 * n + 2 > buffer.length) {
      const bigger = new Float64Array(buffer.length * 2);
      bigger.set(buffer);
      buffer = bigger;
    }
    buffer[2 * n] = x;
    buffer[2 * n + 1] = y;
    n++;
  };
  const sink = { moveTo: push, lineTo: push, closePath() {} };
  let emitted = 0;
  const cases = [
    {
      name: 'hermite',
      op: () => {
        n = 0;
        emitted = spline.flatten(TOLERANCE, sink);
      },
    },
  ];
  const paper = loadPaper();
  let flattened;
  if (paper) {
    const template = paperPath(paper, beziers, segments);
    cases.push({
      name: 'paper',
      op: (path) => {
        path.flatten(TOLERANCE);
        flattened = path;
      },
      prepare: () => template.clone({ insert: false }),
    });
  } else notes.push('paper is not installed: skipped.');
  const session = kurboSession({ command: 'flatten', beziers, tolerance: TOLERANCE });
  const kurboCase = session.skipped ? undefined : session.measured('kurbo');
  if (kurboCase) cases.push(kurboCase);
  else notes.push(session.skipped);
  const t = timeCases(cases, timing);
  session.close?.();
  const tOurs = t.hermite;
  // The last run of ours wrote the buffer; run once more so that it holds exactly our polyline.
  n = 0;
  emitted = spline.flatten(TOLERANCE, sink);
  const ours = buffer.slice(0, 2 * n);
  // Vertices on the curve (ours, paper's) get their parameters back at 1e-6; kurbo's lie on its quadratic
  // approximations, within the tolerance of the curve, so they are matched at the tolerance.
  const hausdorff = (flat, count, onCurve = 1e-6) => {
    const { us, offCurve, maxMiss } = reference.recoverParameters(flat, count, onCurve);
    const h = reference.polylineHausdorff(flat, count, us);
    return { ...h, us, max: Math.max(h.curveToPolyline, h.polylineToCurve), offCurve, maxMiss };
  };
  const hOurs = hausdorff(ours, emitted);
  const describe = (h) =>
    `Hausdorff ${sig(h.max, 4)} px (curve→polyline ${sig(h.curveToPolyline, 4)}, polyline→curve ${sig(h.polylineToCurve, 4)})` +
    (h.offCurve ? `; ${h.offCurve} vertices off the curve by up to ${sig(h.maxMiss)}` : '');

  let pPaper;
  if (flattened) {
    const segs = flattened.segments;
    const flat = new Float64Array(2 * segs.length);
    segs.forEach((s, j) => {
      flat[2 * j] = s.point.x;
      flat[2 * j + 1] = s.point.y;
    });
    const h = hausdorff(flat, segs.length);
    // paper subdivides each curve by halving, at most 256 pieces (PathFlattener minSpan = 1/256).
    let capped = 0;
    for (let j = 0; j + 1 < segs.length; j++) if (h.us[j + 1] - h.us[j] <= 1 / 256 + 1e-12) capped++;
    notes.push(
      capped
        ? `paper: ${capped} pieces are at its cap of 256 pieces per curve (1/256 of a curve).`
        : "paper: no piece reached its cap of 256 pieces per curve (PathFlattener's minSpan 1/256).",
    );
    if (h.max > TOLERANCE) notes.push(`paper misses its tolerance: ${sig(h.max, 4)} px > ${TOLERANCE} px.`);
    pPaper = { ms: t.paper.ms, count: segs.length };
    rows.push({
      library: `paper ${versionOf('paper')} (Path.flatten)`,
      throughput: `${ms(t.paper.ms)}, ${segs.length.toLocaleString('en-US')} points`,
      error: describe(h),
    });
  }

  let pKurbo;
  if (kurboCase) {
    const k = kurboCase.last;
    const h = hausdorff(Float64Array.from(k.points), k.count, TOLERANCE);
    if (h.max > TOLERANCE) {
      notes.push(
        `kurbo misses its tolerance: ${sig(h.max, 4)} px > ${TOLERANCE} px (its vertices lie on its quadratic ` +
          'approximations of each cubic; the excess is on its edges).',
      );
    }
    pKurbo = { ms: t.kurbo.ms, count: k.count };
    // The count at equal error: ours flattened to the error kurbo achieved (counted, not timed).
    n = 0;
    const atKurbo = spline.flatten(h.max, sink);
    notes.push(
      `kurbo's polyline is ${sig(h.max, 4)} px from the curve; ours to that tolerance has ` +
        `${atKurbo.toLocaleString('en-US')} points (${sig(atKurbo / k.count)} of kurbo's ${k.count.toLocaleString('en-US')}).`,
    );
    rows.push({
      library: kurboLabel('kurbo::flatten; Rust, own process'),
      throughput: `${ms(t.kurbo.ms)}, ${k.count.toLocaleString('en-US')} points`,
      error: describe(h),
    });
  }

  const within = hOurs.max <= TOLERANCE * (1 + 1e-12);
  const goals = [verdict(`within ${TOLERANCE} px: ${sig(hOurs.max, 4)}`, within)];
  let met = within;
  if (pPaper) {
    const fewer = emitted < pPaper.count;
    const faster = tOurs.ms < pPaper.ms;
    goals.push(verdict(`fewer points than paper: ${sig(emitted / pPaper.count)} of paper's`, fewer));
    goals.push(verdict(`faster than paper: ${times(pPaper.ms / tOurs.ms)}`, faster));
    met &&= fewer && faster;
  }
  if (pKurbo) {
    const fewer = emitted <= pKurbo.count;
    const faster = tOurs.ms <= pKurbo.ms;
    goals.push(verdict(`≤ kurbo's points: ${sig(emitted / pKurbo.count)} of kurbo's`, fewer));
    goals.push(verdict(`≤ kurbo's time: ${times(tOurs.ms / pKurbo.ms)} its time`, faster));
    met &&= fewer && faster;
  }
  rows.unshift({
    library: 'hermite (flatten)',
    throughput: `${ms(tOurs.ms)}, ${emitted.toLocaleString('en-US')} points`,
    error: describe(hOurs),
    goal: goals.join('; '),
    met,
  });
  return { title, rows: rows.map((x) => row({ workload: title, ...x })), notes };
}
