// W8 parseSVG on an icon set: whole SVG documents (markup, groups with transforms, shapes) with `parseSVG`, and the
// path data alone against the parsers people use: svgpath (`svgpath(d).abs().unshort().unarc()`, its arcs as
// cubics) and paper.js without importSVG (`new paper.CompoundPath({ pathData: d, insert: false })`).
// No icon set is installed here, so the set is generated, deterministically (seeded): 24 × 24 icons in the style an
// optimizer (svgo) writes — compact relative commands with 1–2 decimals, every command letter including arcs and
// shorthand curves, 1–4 paths of 1–3 subpaths, groups with translate/rotate/scale, circles and rounded rects.
// Identical geometry is checked, parametrization-free: per path, the drawn segments' end points and exact boxes
// (the extrema of each cubic) must agree with ours; a closing Z of zero length draws nothing in all three.
import { hermite, loadPaper, rng, versionOf } from '../lib/geometry.mjs';
import { ms, rate, row, sig, times, verdict } from '../lib/report.mjs';
import { timeCases } from '../lib/timing.mjs';

const { HermitePath, parseSVG } = hermite;

/** The deterministic icon set: documents, and every path's d in document order. */
export function iconSet(count, seed) {
  const r = rng(seed);
  const f = (x) => String(Math.round(x * 100) / 100);
  const pick = (list) => list[Math.floor(r() * list.length)];
  const docs = [];
  const ds = [];
  for (let icon = 0; icon < count; icon++) {
    let body = '';
    const paths = 1 + Math.floor(r() * 4);
    for (let p = 0; p < paths; p++) {
      let d = '';
      const subpaths = 1 + Math.floor(r() * 3);
      for (let s = 0; s < subpaths; s++) {
        d += `M${f(2 + r() * 20)} ${f(2 + r() * 20)}`;
        const commands = 3 + Math.floor(r() * 10);
        for (let c = 0; c < commands; c++) {
          const v = () => f((r() - 0.5) * 8);
          const letter = pick(['l', 'h', 'v', 'c', 's', 'q', 't', 'a', 'L', 'C', 'c', 'c']);
          switch (letter) {
            case 'l':
              d += `l${v()} ${v()}`;
              break;
            case 'L':
              d += `L${f(2 + r() * 20)} ${f(2 + r() * 20)}`;
              break;
            case 'h':
              d += `h${v()}`;
              break;
            case 'v':
              d += `v${v()}`;
              break;
            case 'c':
              d += `c${v()} ${v()} ${v()} ${v()} ${v()} ${v()}`;
              break;
            case 'C':
              d += `C${f(2 + r() * 20)} ${f(2 + r() * 20)} ${f(2 + r() * 20)} ${f(2 + r() * 20)} ${f(2 + r() * 20)} ${f(2 + r() * 20)}`;
              break;
            case 's':
              d += `s${v()} ${v()} ${v()} ${v()}`;
              break;
            case 'q':
              d += `q${v()} ${v()} ${v()} ${v()}`;
              break;
            case 't':
              d += `t${v()} ${v()}`;
              break;
            default: {
              const rad = f(1 + r() * 6);
              d += `a${rad} ${rad} 0 ${r() < 0.5 ? 0 : 1} ${r() < 0.5 ? 0 : 1} ${v()} ${v()}`;
            }
          }
        }
        if (r() < 0.7) d += 'z';
      }
      ds.push(d);
      const transform = pick([
        '',
        ' transform="translate(1 -1)"',
        ' transform="rotate(90 12 12)"',
        ' transform="scale(.5)"',
      ]);
      body += transform ? `<g${transform}><path d="${d}"/></g>` : `<path d="${d}"/>`;
    }
    if (r() < 0.3) body += `<circle cx="${f(4 + r() * 16)}" cy="${f(4 + r() * 16)}" r="${f(1 + r() * 3)}"/>`;
    if (r() < 0.2) body += `<rect x="3" y="3" width="18" height="${f(6 + r() * 12)}" rx="2"/>`;
    docs.push(
      `<svg xmlns="http://www.w3.org/2000/svg" width="24" height="24" viewBox="0 0 24 24" fill="none">${body}</svg>`,
    );
  }
  return { docs, ds };
}

/** The exact box of the cubic [x0, y0, …, x3, y3]: its ends and the roots of its derivative in (0, 1). */
function cubicBox(b) {
  const box = [Math.min(b[0], b[6]), Math.min(b[1], b[7]), Math.max(b[0], b[6]), Math.max(b[1], b[7])];
  for (let k = 0; k < 2; k++) {
    const [p0, p1, p2, p3] = [b[k], b[k + 2], b[k + 4], b[k + 6]];
    const a = -p0 + 3 * p1 - 3 * p2 + p3;
    const bb = 2 * (p0 - 2 * p1 + p2);
    const c = p1 - p0;
    const ts = [];
    if (Math.abs(a) < 1e-12) {
      if (bb !== 0) ts.push(-c / bb);
    } else {
      const disc = bb * bb - 4 * a * c;
      if (disc >= 0) ts.push((-bb + Math.sqrt(disc)) / (2 * a), (-bb - Math.sqrt(disc)) / (2 * a));
    }
    for (const t of ts) {
      if (!(t > 0 && t < 1)) continue;
      const u = 1 - t;
      const x = u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
      box[k] = Math.min(box[k], x);
      box[k + 2] = Math.max(box[k + 2], x);
    }
  }
  return box;
}

/** Our drawn segments of a path, as cubics. */
function oursSegments(path) {
  const out = [];
  for (const s of path.subpaths) for (let i = 0; i < s.segmentCount; i++) out.push(Array.from(s.segmentBezier(i)));
  return out;
}

/** svgpath's segments (absolute, no shorthands, arcs as cubics) as cubics; Z of nonzero length is a line. */
function svgpathSegments(sp) {
  const out = [];
  let x = 0;
  let y = 0;
  let sx = 0;
  let sy = 0;
  const line = (nx, ny) => out.push([x, y, x, y, nx, ny, nx, ny]);
  for (const seg of sp.segments) {
    const [c] = seg;
    if (c === 'M') {
      [x, y] = [seg[1], seg[2]];
      [sx, sy] = [x, y];
      continue;
    }
    if (c === 'L') line(seg[1], seg[2]);
    else if (c === 'H') line(seg[1], y);
    else if (c === 'V') line(x, seg[1]);
    else if (c === 'C') {
      // unarc() writes every piece of an arc into one 'C' segment: 6 numbers per cubic.
      for (let k = 1; k + 5 < seg.length; k += 6) {
        out.push([x, y, ...seg.slice(k, k + 6)]);
        [x, y] = [seg[k + 4], seg[k + 5]];
      }
      continue;
    } else if (c === 'Q') {
      const [qx, qy, ex, ey] = seg.slice(1);
      out.push([
        x,
        y,
        x + (2 / 3) * (qx - x),
        y + (2 / 3) * (qy - y),
        ex + (2 / 3) * (qx - ex),
        ey + (2 / 3) * (qy - ey),
        ex,
        ey,
      ]);
    } else if (c === 'Z' || c === 'z') {
      if (x !== sx || y !== sy) line(sx, sy);
      [x, y] = [sx, sy];
      continue;
    }
    const last = out[out.length - 1];
    [x, y] = [last[6], last[7]];
  }
  return out;
}

/** paper's curves of a CompoundPath (or Path), as cubics. */
function paperSegments(item) {
  const paths = item.children ?? [item];
  const out = [];
  for (const p of paths) for (const c of p.curves) out.push(c.getValues());
  return out;
}

/** Largest difference of end points and boxes between two segment lists, or ∞ when the counts differ. */
function compare(a, b) {
  if (a.length !== b.length) return Number.POSITIVE_INFINITY;
  let worst = 0;
  for (let i = 0; i < a.length; i++) {
    const ba = cubicBox(a[i]);
    const bb = cubicBox(b[i]);
    for (const k of [0, 1, 6, 7]) worst = Math.max(worst, Math.abs(a[i][k] - b[i][k]));
    for (let k = 0; k < 4; k++) worst = Math.max(worst, Math.abs(ba[k] - bb[k]));
  }
  return worst;
}

export async function run({ quick, timing }) {
  const count = quick ? 50 : 2000;
  const { docs, ds } = iconSet(count, 20261218);
  const chars = docs.reduce((n, d) => n + d.length, 0);
  const dChars = ds.reduce((n, d) => n + d.length, 0);
  const title = `W8 parseSVG (${count} generated icons, ${ds.length} paths)`;
  const notes = [
    `No icon set is installed, so a deterministic one is generated (seeded, svgo-style compact path data with every ` +
      `command, groups with transforms, circles and rounded rects): ${(chars / 1e6).toFixed(2)} MB of documents, ` +
      `${(dChars / 1e6).toFixed(2)} MB of path data.`,
  ];
  let svgpath;
  try {
    svgpath = (await import('svgpath')).default;
  } catch {
    notes.push('svgpath is not installed: skipped.');
  }
  const paper = loadPaper();
  if (!paper) notes.push('paper is not installed: skipped.');
  let docsOut;
  let oursOut;
  let spOut;
  let paperOut;
  const cases = [
    { name: 'documents', op: () => (docsOut = docs.map((t) => parseSVG(t))) },
    { name: 'ours', op: () => (oursOut = ds.map((d) => HermitePath.fromSVGPath(d))) },
  ];
  if (svgpath) cases.push({ name: 'svgpath', op: () => (spOut = ds.map((d) => svgpath(d).abs().unshort().unarc())) });
  if (paper) {
    cases.push({
      name: 'paper',
      op: () => (paperOut = ds.map((d) => new paper.CompoundPath({ pathData: d, insert: false }))),
    });
  }
  const t = timeCases(cases, timing);
  const drawn = docsOut.reduce((n, doc) => n + doc.paths.length, 0);
  const rows = [];
  rows.push({
    library: 'hermite parseSVG (whole documents: markup, transforms, shapes)',
    throughput: `${rate(count, t.documents.ms, 'icons')}, ${sig(chars / 1e3 / t.documents.ms)} MB/s (${ms(t.documents.ms)})`,
    error: `${drawn} paths drawn; circles and arcs within tolerance 0.25`,
  });
  const oursSegs = oursOut.map(oursSegments);
  const segments = oursSegs.reduce((n, s) => n + s.length, 0);
  rows.push({
    library: 'hermite HermitePath.fromSVGPath (path data only)',
    throughput: `${rate(ds.length, t.ours.ms, 'paths')}, ${sig(dChars / 1e3 / t.ours.ms)} MB/s (${ms(t.ours.ms)})`,
    error: `${segments.toLocaleString('en-US')} segments (the reference)`,
  });
  for (const [name, label, out, segs] of [
    ['svgpath', `svgpath ${versionOf('svgpath')} (abs().unshort().unarc())`, spOut, svgpathSegments],
    ['paper', `paper ${versionOf('paper')} (new CompoundPath({ pathData }), no importSVG)`, paperOut, paperSegments],
  ]) {
    if (!t[name]) continue;
    // Paths without arcs must agree to rounding; arcs are each library's own cubic approximation (ours within the
    // tolerance of the true ellipse, with the fewest pieces of ≤ 90°), reported separately.
    let worst = 0;
    let worstArc = 0;
    let mismatched = 0;
    let arcPaths = 0;
    out.forEach((item, i) => {
      const e = compare(oursSegs[i], segs(item));
      const arcs = /[aA]/.test(ds[i]);
      if (arcs) arcPaths++;
      if (!Number.isFinite(e)) {
        // Another segmentation (svgpath cuts an arc of exactly 180° — up to rounding — into 3 pieces, we into 2):
        // compare the point sets instead, by the distance of their points to our path (exact nearest).
        mismatched++;
        let far = 0;
        for (const b of segs(item)) {
          for (let j = 0; j <= 16; j++) {
            const t = j / 16;
            const u = 1 - t;
            const q = [0, 1].map(
              (k) => u * u * u * b[k] + 3 * u * u * t * b[k + 2] + 3 * u * t * t * b[k + 4] + t * t * t * b[k + 6],
            );
            far = Math.max(far, oursOut[i].nearest(q).distance);
          }
        }
        worstArc = Math.max(worstArc, far);
      } else if (arcs) worstArc = Math.max(worstArc, e);
      else worst = Math.max(worst, e);
    });
    const ratio = t[name].ms / t.ours.ms;
    // Identical: paths without arcs equal to 1e-9 at 24 px (~3e5 ulps: far below any visible difference, far above
    // the rounding of either library); arc paths within 2·(the quarter-circle cubic's error, 2.7e-4·r ≤ 2e-3 at the
    // set's radii ≤ 7), as two approximations of one ellipse can be.
    const identical = worst <= 1e-9 && worstArc <= 4e-3;
    rows.push({
      library: label,
      throughput: `${rate(ds.length, t[name].ms, 'paths')}, ${sig(dChars / 1e3 / t[name].ms)} MB/s (${ms(t[name].ms)})`,
      error:
        `max |Δ| of segment ends and boxes vs ours: ${sig(worst)} without arcs, ${sig(worstArc)} with arcs ` +
        `(${arcPaths} paths; ${mismatched} cut into other pieces, compared by distance to our path)`,
      goal: [
        verdict(`fromSVGPath faster than ${name}: ${times(ratio)}`, ratio > 1),
        verdict('identical geometry', identical),
      ].join('; '),
      met: ratio > 1 && identical,
    });
  }
  return { title, rows: rows.map((x) => row({ workload: title, ...x })), notes };
}
