#!/usr/bin/env node
// The editor's frame time: dragging one knot of a 2,000-knot spline in headless Chromium, and one knot of a
// 2,000-knot compound document (40 paths of two closed subpaths of 25 knots each, imported as SVG).
//
// Builds the app, serves it on 127.0.0.1 (a free port), opens it in Debian's Chromium, imports a 2,000-knot document
// through the app's own file input (every knot auto, Catmull–Rom with α = ½, so each move re-interpolates), frames
// it all (the worst case for drawing: every segment and knot on screen), and drags the middle knot one step per
// animation frame. It measures the full frame time a user sees, the interval between requestAnimationFrame callbacks
// (script, style, layout, canvas rasterization and compositing), and, per frame, the script time: the pointermove
// handler (command, history, derived spline) plus the scene draw (the app records each scene's draw time). Cases:
// default overlays, undo/redo of the drag, ten wheel-zoom steps, every overlay, every overlay with the 3D dock open.
//
//   node bench/editor-frame.mjs [--knots 2000] [--frames 120] [--check]   (--check exits 1 if p95 ≥ 16 ms)
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { build, preview } from 'vite';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? Number(args[i + 1]) : fallback;
};
const KNOTS = option('knots', 2000);
const FRAMES = option('frames', 120);
const BUDGET = 16;
const CONFIG = fileURLToPath(new URL('../vite.config.ts', import.meta.url));
const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** A long wavy stroke of `n` knots (SVG units, y down), as an editor document: all knots auto, Catmull–Rom α = ½. */
function bigDocument(n) {
  const points = [];
  for (let i = 0; i < n; i++) {
    const t = i / (n - 1);
    const x = 40 + 1800 * t + 25 * Math.sin(i * 0.9);
    const y = 400 + 260 * Math.sin(t * Math.PI * 6) + 40 * Math.cos(i * 1.7);
    points.push([x, y]);
  }
  // Finite-difference tangents on the centripetal knots (the editor recomputes auto tangents anyway).
  const knots = [0];
  for (let i = 1; i < n; i++)
    knots.push(knots[i - 1] + Math.sqrt(Math.hypot(points[i][0] - points[i - 1][0], points[i][1] - points[i - 1][1])));
  const tangents = points.map((_, i) => {
    const a = Math.max(0, i - 1);
    const b = Math.min(n - 1, i + 1);
    const du = knots[b] - knots[a];
    return [(points[b][0] - points[a][0]) / du, (points[b][1] - points[a][1]) / du];
  });
  return {
    format: 'hermite',
    version: 1,
    meta: {
      app: 'hermite-editor',
      appVersion: 1,
      title: `${n} knots`,
      mode: 'spline',
      selection: '',
      overlays: 'polygon,continuity,grid',
    },
    splines: [
      {
        name: 'spline',
        spline: { format: 'hermite-spline', version: 1, dimension: 2, closed: false, knots, points, tangents },
        interpolation: { method: 'catmull-rom', alpha: 0.5 },
        meta: { role: 'spline', alpha: 0.5, tension: 0, closed: false, knotModes: 'a'.repeat(n), handles: '{}' },
      },
    ],
  };
}

/**
 * A compound SVG of `n` knots: a grid of 40 ring-shaped paths (evenodd), each an outer and an inner closed wavy
 * contour of n / 80 cubic segments (Catmull–Rom control points, so every knot is a smooth manual knot once imported).
 */
function compoundSVG(n) {
  const per = Math.max(3, Math.round(n / 80));
  const contour = (cx, cy, r, wave, reverse) => {
    const pts = [];
    for (let i = 0; i < per; i++) {
      const a = ((reverse ? -i : i) / per) * 2 * Math.PI;
      const rr = r + wave * Math.sin(5 * a);
      pts.push([cx + rr * Math.cos(a), cy + rr * Math.sin(a)]);
    }
    const f = (v) => v.toFixed(3);
    let d = `M ${f(pts[0][0])} ${f(pts[0][1])}`;
    for (let i = 0; i < per; i++) {
      const p0 = pts[(i + per - 1) % per];
      const p1 = pts[i];
      const p2 = pts[(i + 1) % per];
      const p3 = pts[(i + 2) % per];
      const c1 = [p1[0] + (p2[0] - p0[0]) / 6, p1[1] + (p2[1] - p0[1]) / 6];
      const c2 = [p2[0] - (p3[0] - p1[0]) / 6, p2[1] - (p3[1] - p1[1]) / 6];
      d += ` C ${f(c1[0])} ${f(c1[1])} ${f(c2[0])} ${f(c2[1])} ${f(p2[0])} ${f(p2[1])}`;
    }
    return `${d} Z`;
  };
  const paths = [];
  for (let row = 0; row < 5; row++) {
    for (let col = 0; col < 8; col++) {
      const cx = 80 + col * 150;
      const cy = 80 + row * 150;
      paths.push(
        `<path id="ring ${row * 8 + col + 1}" fill-rule="evenodd" d="${contour(cx, cy, 60, 6, false)} ${contour(cx, cy, 30, 4, true)}"/>`,
      );
    }
  }
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1280 800">\n${paths.join('\n')}\n</svg>\n`;
}

const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * (s.length - 1)))];
  return { n: s.length, median: q(0.5), p95: q(0.95), max: s.at(-1), mean: s.reduce((a, b) => a + b, 0) / s.length };
};
const ms = (x) => `${x.toFixed(2)} ms`;

/** Starts a requestAnimationFrame loop in the page that records every callback's timestamp. */
async function startFrames(page) {
  await page.evaluate(() => {
    const f = { times: [], on: true };
    window.__frames = f;
    const tick = (t) => {
      f.times.push(t);
      if (f.on) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
}

/** Stops the loop; returns the intervals between consecutive frames, milliseconds (rasterization included). */
async function stopFrames(page) {
  const times = await page.evaluate(() => {
    window.__frames.on = false;
    return window.__frames.times;
  });
  return times.slice(1).map((t, i) => t - times[i]);
}

const nextFrame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));

function report(label, rows) {
  console.log(`\n${label}`);
  for (const [name, st, extra = ''] of rows)
    console.log(
      `  ${name.padEnd(22)}median ${ms(st.median)}  p95 ${ms(st.p95)}  max ${ms(st.max)}  (n = ${st.n})${extra}`,
    );
}

async function measure(page, label) {
  // Instrument the pointermove handler: from a capturing listener on window to one on the canvas added after the app's.
  await page.evaluate(() => {
    const m = { moves: [], start: 0 };
    window.__bench = m;
    const canvas = document.querySelector('#view');
    window.addEventListener(
      'pointermove',
      () => {
        m.start = performance.now();
      },
      { capture: true },
    );
    canvas.addEventListener('pointermove', () => m.moves.push(performance.now() - m.start));
  });
  const doc = await page.evaluate(() => window.__hermite.snapshot());
  const p = doc.splines[0].spline.points[Math.floor(doc.splines[0].spline.points.length / 2)];
  const at = await page.evaluate(([x, y]) => window.__hermite.worldToClient(x, y), p);
  const before = (await page.evaluate(() => window.__hermite.stats())).sceneTimes.length;
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  await startFrames(page);
  for (let i = 1; i <= FRAMES; i++) {
    const a = (i / FRAMES) * 2 * Math.PI;
    await page.mouse.move(at.x + 120 * Math.sin(a), at.y - 80 * (1 - Math.cos(a)));
    await nextFrame(page);
  }
  const frames = await stopFrames(page);
  await page.mouse.up();
  const m = await page.evaluate(() => ({ moves: window.__bench.moves }));
  const scene = (await page.evaluate(() => window.__hermite.stats())).sceneTimes.slice(before).slice(-FRAMES);
  const undoDepth = (await page.evaluate(() => window.__hermite.stats())).undoDepth;
  const n = Math.min(m.moves.length, scene.length);
  const work = Array.from({ length: n }, (_, i) => m.moves[m.moves.length - n + i] + scene[scene.length - n + i]);
  // The drag really moved the knot, as one undo step.
  const after = await page.evaluate(() => window.__hermite.snapshot());
  const mid = Math.floor(after.splines[0].spline.points.length / 2);
  const end = await page.evaluate(([x, y]) => window.__hermite.clientToWorld(x, y), [at.x, at.y]);
  const moved = after.splines[0].spline.points[mid];
  if (Math.hypot(moved[0] - end.x, moved[1] - end.y) > 1e-3) {
    throw new Error(`the knot did not follow the drag: ${moved} vs ${end.x},${end.y}`);
  }
  const over = work.filter((w) => w >= BUDGET).length;
  const result = {
    label,
    frame: stats(frames),
    handler: stats(m.moves),
    scene: stats(scene),
    work: stats(work),
    over,
    undoDepth,
  };
  report(label, [
    ['full frame (rAF→rAF)', result.frame],
    ['pointermove handler', result.handler],
    ['scene draw', result.scene],
    ['script per frame', result.work, `; ${over} over ${BUDGET} ms`],
  ]);
  return result;
}

/** Ten wheel-zoom steps at the canvas centre, each followed by a frame; the whole time and each frame. */
async function measureZoom(page) {
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const totals = [];
  let frames = [];
  for (const dir of [-1, 1, -1, 1]) {
    await startFrames(page);
    const t0 = await page.evaluate(() => performance.now());
    for (let i = 0; i < 10; i++) {
      await page.mouse.wheel(0, dir * 100);
      await nextFrame(page);
    }
    await nextFrame(page);
    totals.push((await page.evaluate(() => performance.now())) - t0);
    frames = frames.concat(await stopFrames(page));
  }
  const result = { label: 'zoom', frame: stats(frames), tenSteps: stats(totals) };
  report('ten wheel-zoom steps (4 runs)', [
    ['full frame (rAF→rAF)', result.frame],
    ['ten steps in all', result.tenSteps],
  ]);
  return result;
}

/** Undo and redo of a drag: from the key press to the frame after the one that shows it. */
async function measureUndo(page) {
  await page.locator('#view').focus();
  const times = [];
  let frames = [];
  for (let i = 0; i < 10; i++) {
    await startFrames(page);
    const t0 = await page.evaluate(() => performance.now());
    await page.keyboard.press(i % 2 ? 'Control+Shift+Z' : 'Control+Z');
    await nextFrame(page);
    await nextFrame(page);
    times.push((await page.evaluate(() => performance.now())) - t0);
    frames = frames.concat(await stopFrames(page));
  }
  const result = { label: 'undo', frame: stats(frames), keyToFrame: stats(times) };
  report('undo / redo of a drag (10 presses)', [
    ['full frame (rAF→rAF)', result.frame],
    ['key press to frame', result.keyToFrame],
  ]);
  return result;
}

const outDir = await mkdtemp(join(tmpdir(), 'hermite-bench-'));
let server;
let browser;
let failed = false;
try {
  await build({ configFile: CONFIG, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  server = await preview({
    configFile: CONFIG,
    logLevel: 'warn',
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0, strictPort: true, open: false },
  });
  const url = `http://127.0.0.1:${server.httpServer.address().port}/`;
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
    ],
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForSelector('#editor[data-ready="true"]');
  const text = JSON.stringify(bigDocument(KNOTS));
  const t0 = Date.now();
  await page.setInputFiles('#file', { name: 'big.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await page.waitForFunction((n) => document.querySelector('#editor').dataset.knots === String(n), KNOTS);
  console.log(
    `Chromium ${browser.version()}, ${KNOTS} knots (${(text.length / 1024).toFixed(0)} KiB) imported in ${Date.now() - t0} ms; ${FRAMES} drag frames at 1280×800`,
  );
  const results = [await measure(page, 'default overlays (control polygon, continuity, grid)')];
  const undo = await measureUndo(page);
  const zoom = await measureZoom(page);
  await page.keyboard.press('f');
  for (const key of ['comb', 'ticks', 'dots']) await page.check(`input[data-overlay="${key}"]`);
  results.push(await measure(page, 'every overlay (+ curvature comb, arc-length ticks, speed dots)'));
  await page.click('#view-3d');
  await page.waitForSelector('#dock-3d[data-open="true"]');
  await nextFrame(page);
  results.push(await measure(page, 'every overlay and the 3D dock open'));
  await page.click('#view-3d');
  await page.waitForSelector('#dock-3d[data-open="false"]', { state: 'attached' });
  for (const key of ['comb', 'ticks', 'dots']) await page.uncheck(`input[data-overlay="${key}"]`);
  // The compound document: every path drawn, the active subpath with its handles and labels.
  const svg = compoundSVG(KNOTS);
  await page.setInputFiles('#file', { name: 'compound.svg', mimeType: 'image/svg+xml', buffer: Buffer.from(svg) });
  await page.waitForFunction(
    (n) => document.querySelector('#editor').dataset.totalKnots === String(n),
    80 * Math.round(KNOTS / 80),
  );
  const counts = await page.evaluate(() => ({ ...document.querySelector('#editor').dataset }));
  console.log(
    `\nCompound document: ${counts.paths} paths, ${counts.subpaths} subpaths, ${counts.totalKnots} knots (SVG ${(svg.length / 1024).toFixed(0)} KiB)`,
  );
  results.push(await measure(page, 'compound document, default overlays (drag a knot of one subpath)'));
  if (errors.length) throw new Error(`page errors: ${errors.join('; ')}`);
  const p95 = results[0].work.p95;
  console.log(
    `\nResult: dragging a knot of a ${KNOTS}-knot spline: full frames ${ms(results[0].frame.median)} median, ${ms(results[0].frame.p95)} p95 (default overlays); ${ms(results[1].frame.p95)} p95 (every overlay); ${ms(results[2].frame.p95)} p95 (3D dock). Script ${ms(results[0].work.median)} per frame (p95 ${ms(p95)}).`,
  );
  const compound = results[3];
  console.log(
    `Result: dragging a knot of the ${counts.totalKnots}-knot compound document costs ${ms(compound.work.median)} per frame (p95 ${ms(compound.work.p95)}).`,
  );
  failed = args.includes('--check') && !(p95 < BUDGET && compound.work.p95 < BUDGET);
  // For bench/run.mjs (row W7): the default-overlay figures, in milliseconds.
  const artifacts = fileURLToPath(new URL('../artifacts/', import.meta.url));
  await mkdir(artifacts, { recursive: true });
  const [main, all, dock, comp] = results;
  const frameOf = (r) => ({ medianMs: r.frame.median, p95Ms: r.frame.p95, maxMs: r.frame.max });
  const summary = { knots: KNOTS, frames: FRAMES, medianMs: main.work.median, p95Ms: p95, maxMs: main.work.max };
  const full = {
    defaultOverlays: frameOf(main),
    everyOverlay: frameOf(all),
    dock3d: frameOf(dock),
    zoom: { ...frameOf(zoom), tenStepsMedianMs: zoom.tenSteps.median },
    undo: { ...frameOf(undo), keyToFrameMedianMs: undo.keyToFrame.median, keyToFrameP95Ms: undo.keyToFrame.p95 },
  };
  const everyOverlay = { medianMs: all.work.median, p95Ms: all.work.p95 };
  const compoundDoc = {
    knots: Number(counts.totalKnots),
    paths: Number(counts.paths),
    medianMs: comp.work.median,
    p95Ms: comp.work.p95,
  };
  await writeFile(
    join(artifacts, 'editor-frame.json'),
    `${JSON.stringify({ ...summary, everyOverlay, fullFrames: full, compound: compoundDoc }, null, 2)}\n`,
  );
} finally {
  await browser?.close();
  await server?.close();
  await rm(outDir, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
