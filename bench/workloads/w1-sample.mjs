// W1 dense sampling: N points evenly spaced in u over the whole spline.
//   ours: spline.sample(N, out) · three: CatmullRomCurve3.getPoint(j/(N−1), target) · bezier-js: compute(t) on the
//   segment's Bezier · paper: curve.getPointAtTime(t) on the path's Curve · kurbo: CubicBez::eval(t) on the
//   segment (bench/kurbo) · C: the same loop compiled with cc -O3.
// Out of cache: 1,000,000 points (16 MB out) for ours (sample(), and the same loop writing two arrays xs, ys) and
// C's loop, interleaved and as a structure of arrays.
// Error: the largest distance of any returned point from the double-double reference point at the exact
// u_j = j·999/(N − 1).
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import {
  bezierJsCurves,
  buildGeometry,
  loadBezierJs,
  loadPaper,
  loadThree,
  paperPath,
  ROOT,
  randomPoints,
  threeCurve,
  versionOf,
} from '../lib/geometry.mjs';
import { kurboLabel, kurboSession } from '../lib/kurbo.mjs';
import { rate, row, sig, times, verdict } from '../lib/report.mjs';
import { timeCases } from '../lib/timing.mjs';

function maxDistance(a, b, count) {
  let m = 0;
  for (let j = 0; j < count; j++) m = Math.max(m, Math.hypot(a[2 * j] - b[2 * j], a[2 * j + 1] - b[2 * j + 1]));
  return m;
}

/** The C comparison: compile bench/c/sample.c with cc -O3 and run it on our coefficients. Undefined if no cc. */
function runC(g, count, rounds, ours, layout = 'interleaved') {
  let dir;
  try {
    execFileSync('cc', ['--version'], { stdio: 'ignore' });
  } catch {
    return { skipped: 'cc not found' };
  }
  try {
    dir = mkdtempSync(join(tmpdir(), 'hermite-bench-'));
    const exe = join(dir, 'sample');
    execFileSync('cc', ['-O3', '-o', exe, join(ROOT, 'bench/c/sample.c')], { stdio: 'pipe' });
    const { spline, segments } = g;
    const knots = spline.knots;
    // The same power coefficients as the library computes them (src/spline-data.ts createSplineData).
    const coefficients = new Float64Array(segments * 8);
    for (let s = 0; s < segments; s++) {
      const h = knots[s + 1] - knots[s];
      const p0 = spline.knotPoint(s);
      const p1 = spline.knotPoint(s + 1);
      const m0 = spline.outTangent(s);
      const m1 = spline.inTangent(s + 1);
      for (let k = 0; k < 2; k++) {
        const r0 = h * m0[k];
        const r1 = h * m1[k];
        const c = 8 * s + 4 * k;
        coefficients[c] = p0[k];
        coefficients[c + 1] = r0;
        coefficients[c + 2] = 3 * (p1[k] - p0[k]) - 2 * r0 - r1;
        coefficients[c + 3] = 2 * (p0[k] - p1[k]) + r0 + r1;
      }
    }
    const header = new Int32Array([2, segments, count, rounds]);
    const end = spline.knotPoint(segments);
    const input = Buffer.concat([
      Buffer.from(header.buffer),
      Buffer.from(knots.buffer, knots.byteOffset, knots.byteLength),
      Buffer.from(coefficients.buffer),
      Buffer.from(end.buffer, end.byteOffset, end.byteLength),
    ]);
    writeFileSync(join(dir, 'in.bin'), input);
    const extra = layout === 'soa' ? ['soa'] : [];
    const ns = Number(execFileSync(exe, [join(dir, 'in.bin'), join(dir, 'out.bin'), ...extra], { encoding: 'utf8' }));
    const bytes = readFileSync(join(dir, 'out.bin'));
    let out = new Float64Array(bytes.buffer, bytes.byteOffset, count * 2);
    if (layout === 'soa') out = interleave(out.subarray(0, count), out.subarray(count), count);
    const compiler = execFileSync('cc', ['--version'], { encoding: 'utf8' }).split('\n')[0];
    return { ms: ns / 1e6, out: Float64Array.from(out), compiler, identical: maxDistance(out, ours, count) };
  } catch (error) {
    return { skipped: `cc failed: ${String(error.message).split('\n')[0]}` };
  } finally {
    if (dir) rmSync(dir, { recursive: true, force: true });
  }
}

/** xs, ys → x0 y0 x1 y1 … */
function interleave(xs, ys, count) {
  const out = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    out[2 * j] = xs[j];
    out[2 * j + 1] = ys[j];
  }
  return out;
}

/**
 * The structure-of-arrays variant of ours: sample()'s loop (the library's power coefficients, one pass per segment,
 * the same arithmetic, so bit-identical points) writing xs[j] and ys[j]. Written here, from the public API, not a
 * library call (bench/README.md says why).
 */
function soaSampler(spline) {
  const knots = spline.knots;
  const segments = spline.segmentCount;
  const c = new Float64Array(8 * segments);
  for (let s = 0; s < segments; s++) {
    const h = knots[s + 1] - knots[s];
    const p0 = spline.knotPoint(s);
    const p1 = spline.knotPoint(s + 1);
    const m0 = spline.outTangent(s);
    const m1 = spline.inTangent(s + 1);
    for (let k = 0; k < 2; k++) {
      const r0 = h * m0[k];
      const r1 = h * m1[k];
      const o = 8 * s + 4 * k;
      c[o] = p0[k];
      c[o + 1] = r0;
      c[o + 2] = 3 * (p1[k] - p0[k]) - 2 * r0 - r1;
      c[o + 3] = 2 * (p0[k] - p1[k]) + r0 + r1;
    }
  }
  const end = spline.knotPoint(segments);
  return (count, xs, ys) => {
    const last = segments;
    const u0 = knots[0];
    const step = (knots[last] - u0) / (count - 1);
    let j = 0;
    for (let s = 0; s < last && j < count - 1; s++) {
      const start = knots[s];
      const stop = s === last - 1 ? Number.POSITIVE_INFINITY : knots[s + 1];
      const h = knots[s + 1] - start;
      const b = 8 * s;
      const a0 = c[b];
      const a1 = c[b + 1];
      const a2 = c[b + 2];
      const a3 = c[b + 3];
      const b0 = c[b + 4];
      const b1 = c[b + 5];
      const b2 = c[b + 6];
      const b3 = c[b + 7];
      for (; j < count - 1; j++) {
        const u = u0 + j * step;
        if (u >= stop) break;
        const t = (u - start) / h;
        xs[j] = a0 + t * (a1 + t * (a2 + t * a3));
        ys[j] = b0 + t * (b1 + t * (b2 + t * b3));
      }
    }
    xs[count - 1] = end[0];
    ys[count - 1] = end[1];
  };
}

/** The reference points, double-double at the exact u_j = j·segments/(count − 1). */
function truthPoints(reference, segments, count) {
  const truth = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    const { s, t } = reference.localDD(j * segments, count - 1);
    reference.pointDD(s, t, truth, 2 * j);
  }
  return truth;
}

/** W1 out of cache: ours (sample() and the SoA loop) against C's loop, interleaved and SoA, at `count` points. */
function outOfCache(g, count, timing, notes) {
  const { spline, segments, reference } = g;
  const workload = `W1 dense sampling (${count.toLocaleString('en-US')} pts, out of cache)`;
  const truth = truthPoints(reference, segments, count);
  const ours = new Float64Array(2 * count);
  const xs = new Float64Array(count);
  const ys = new Float64Array(count);
  const soa = soaSampler(spline);
  const t = timeCases(
    [
      { name: 'sample', op: () => spline.sample(count, ours) },
      { name: 'soa', op: () => soa(count, xs, ys) },
    ],
    timing,
  );
  const eSample = maxDistance(ours, truth, count);
  const soaFlat = interleave(xs, ys, count);
  const rows = [];
  const cInter = runC(g, count, timing.rounds, ours);
  const cSoa = runC(g, count, timing.rounds, ours, 'soa');
  const goal = (ms) => {
    if (cSoa.skipped) return { goal: '—', met: null };
    const r = cSoa.ms / ms;
    return { goal: verdict(`≥ 0.6× C's SoA loop: ${times(r)}`, r >= 0.6), met: r >= 0.6 };
  };
  rows.push({
    workload,
    library: 'hermite (sample, interleaved x y)',
    throughput: rate(count, t.sample.ms, 'pts'),
    error: `${sig(eSample)} max |Δ|`,
    ...goal(t.sample.ms),
  });
  rows.push({
    workload,
    library: "hermite's loop writing xs, ys (SoA; in the bench, not a library call)",
    throughput: rate(count, t.soa.ms, 'pts'),
    error: `${sig(maxDistance(soaFlat, truth, count))} max |Δ| (max |SoA − sample| = ${sig(maxDistance(soaFlat, ours, count))})`,
    ...goal(t.soa.ms),
  });
  for (const [c, label] of [
    [cInter, 'interleaved x y'],
    [cSoa, 'SoA: xs, ys'],
  ]) {
    if (c.skipped) {
      notes.push(`C comparison at ${count.toLocaleString('en-US')} points skipped: ${c.skipped}.`);
      continue;
    }
    rows.push({
      workload,
      library: `C -O3, same loop, ${label}`,
      throughput: rate(count, c.ms, 'pts'),
      error: `${sig(maxDistance(c.out, truth, count))} max |Δ| (max |C − ours| = ${sig(c.identical)})`,
    });
  }
  return rows;
}

export async function run({ quick, timing }) {
  const count = quick ? 2_000 : 100_000;
  const g = buildGeometry(randomPoints(quick ? 50 : 1000));
  const { spline, segments, beziers, reference, points } = g;
  const title = `W1 dense sampling (${count.toLocaleString('en-US')} pts)`;
  const notes = [];
  const rows = [];

  const truth = truthPoints(reference, segments, count);

  // Each library's loop is its own function literal (its own call sites and type feedback); they are timed
  // interleaved, round by round.
  const cases = [];
  const outputs = {};
  const ours = new Float64Array(2 * count);
  cases.push({ name: 'hermite', op: () => spline.sample(count, ours) });

  const THREE = await loadThree();
  if (THREE) {
    const curve = threeCurve(THREE, points);
    const v = new THREE.Vector3();
    const out = new Float64Array(2 * count);
    outputs.three = out;
    cases.push({
      name: 'three',
      op: () => {
        for (let j = 0; j < count; j++) {
          curve.getPoint(j / (count - 1), v);
          out[2 * j] = v.x;
          out[2 * j + 1] = v.y;
        }
      },
    });
    // three's own sampling call, which allocates a Vector3 per point: for context, not for the goal.
    const outAll = new Float64Array(2 * count);
    outputs.threeAll = outAll;
    cases.push({
      name: 'three getPoints',
      op: () => {
        const list = curve.getPoints(count - 1);
        for (let j = 0; j < count; j++) {
          outAll[2 * j] = list[j].x;
          outAll[2 * j + 1] = list[j].y;
        }
      },
    });
  } else notes.push('three is not installed: skipped.');

  const Bezier = await loadBezierJs();
  if (Bezier) {
    const curves = bezierJsCurves(Bezier, beziers, segments);
    const out = new Float64Array(2 * count);
    outputs.bezier = out;
    cases.push({
      name: 'bezier',
      op: () => {
        for (let j = 0; j < count; j++) {
          const u = (j * segments) / (count - 1);
          const i = Math.min(Math.floor(u), segments - 1);
          const p = curves[i].compute(u - i);
          out[2 * j] = p.x;
          out[2 * j + 1] = p.y;
        }
      },
    });
  } else notes.push('bezier-js is not installed: skipped.');

  const paper = loadPaper();
  if (paper) {
    const curves = paperPath(paper, beziers, segments).curves;
    const out = new Float64Array(2 * count);
    outputs.paper = out;
    cases.push({
      name: 'paper',
      op: () => {
        for (let j = 0; j < count; j++) {
          const u = (j * segments) / (count - 1);
          const i = Math.min(Math.floor(u), segments - 1);
          const p = curves[i].getPointAtTime(u - i);
          out[2 * j] = p.x;
          out[2 * j + 1] = p.y;
        }
      },
    });
  } else notes.push('paper is not installed: skipped.');

  const session = kurboSession({ command: 'eval', beziers, count });
  const kurboCase = session.skipped ? undefined : session.measured('kurbo');
  if (kurboCase) cases.push(kurboCase);
  else notes.push(session.skipped);
  const t = timeCases(cases, timing);
  session.close?.();
  const tOurs = t.hermite;
  const eOurs = maxDistance(ours, truth, count);
  const tThree = t.three;
  const tBez = t.bezier;
  if (tThree) {
    notes.push(
      `three's CatmullRomCurve3('catmullrom', tension 0.5) is the same uniform curve as ours with end tangents p1 − p0 ` +
        `(its reflected phantom points): max |three − ours| over the ${count.toLocaleString('en-US')} samples = ` +
        `${sig(maxDistance(outputs.three, ours, count))}.`,
    );
    rows.push({
      library: `three ${versionOf('three')} (CatmullRomCurve3.getPoint)`,
      throughput: rate(count, tThree.ms, 'pts'),
      error: `${sig(maxDistance(outputs.three, truth, count))} max |Δ|`,
    });
    rows.push({
      library: `three ${versionOf('three')} (CatmullRomCurve3.getPoints(${count - 1}), allocating; context only)`,
      throughput: rate(count, t['three getPoints'].ms, 'pts'),
      error: `${sig(maxDistance(outputs.threeAll, truth, count))} max |Δ|`,
      goal: `(hermite is ${times(t['three getPoints'].ms / tOurs.ms)} this)`,
    });
  }
  if (tBez) {
    rows.push({
      library: `bezier-js ${versionOf('bezier-js')} (compute)`,
      throughput: rate(count, tBez.ms, 'pts'),
      error: `${sig(maxDistance(outputs.bezier, truth, count))} max |Δ|`,
    });
  }
  if (t.paper) {
    rows.push({
      library: `paper ${versionOf('paper')} (Curve.getPointAtTime)`,
      throughput: rate(count, t.paper.ms, 'pts'),
      error: `${sig(maxDistance(outputs.paper, truth, count))} max |Δ|`,
    });
  }

  // The floor: the reference evaluated at u_j rounded to a double, against the exact u_j (every library rounds u).
  let floor = 0;
  const p = new Float64Array(2);
  for (let j = 0; j < count; j++) {
    const u = (j * segments) / (count - 1);
    const s = Math.min(Math.floor(u), segments - 1);
    reference.pointDD(s, [u - s, 0], p);
    floor = Math.max(floor, Math.hypot(p[0] - truth[2 * j], p[1] - truth[2 * j + 1]));
  }
  notes.push(
    `The error floor of any double-precision sampler here is ${sig(floor)}: the reference point at u_j rounded to a ` +
      `double vs at the exact u_j = j·${segments}/${count - 1} (ulp(u) = ${sig(2 ** (Math.floor(Math.log2(segments)) - 52))} ` +
      `near u = ${segments}, times the speed).`,
  );

  if (kurboCase) {
    const k = t.kurbo;
    rows.push({
      library: kurboLabel('CubicBez::eval on the segment; Rust, own process, one run per round'),
      throughput: rate(count, k.ms, 'pts'),
      error: `${sig(maxDistance(kurboCase.last.points, truth, count))} max |Δ|`,
      goal: `(hermite is ${times(k.ms / tOurs.ms)} this)`,
    });
  }

  const c = runC(g, count, timing.rounds, ours);
  let goalC = '';
  if (c.skipped) notes.push(`C comparison skipped: ${c.skipped}.`);
  else {
    rows.push({
      library: `C -O3 (${c.compiler}), same loop and coefficients`,
      throughput: rate(count, c.ms, 'pts'),
      error: `${sig(maxDistance(c.out, truth, count))} max |Δ| (max |C − ours| = ${sig(c.identical)})`,
    });
    const ratio = tOurs.ms / c.ms;
    goalC = verdict(`within 2× of C: ${times(ratio)} C's time`, ratio <= 2);
  }

  const goals = [];
  let met = true;
  if (tThree) {
    const r = tThree.ms / tOurs.ms;
    goals.push(verdict(`≥ 40× three: ${times(r)}`, r >= 40));
    met &&= r >= 40;
  }
  if (tBez) {
    const r = tBez.ms / tOurs.ms;
    goals.push(verdict(`≥ 10× bezier-js: ${times(r)}`, r >= 10));
    met &&= r >= 10;
  }
  if (goalC) goals.push(goalC);
  rows.unshift({
    library: `hermite (sample)`,
    throughput: rate(count, tOurs.ms, 'pts'),
    error: `${sig(eOurs)} max |Δ|`,
    goal: goals.join('; '),
    met,
  });
  const big = quick ? 20_000 : 1_000_000;
  const outRows = outOfCache(g, big, timing, notes);
  return { title, rows: [...rows.map((r) => row({ workload: title, ...r })), ...outRows.map((r) => row(r))], notes };
}
