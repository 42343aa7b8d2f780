/**
 * Lottie in the editor, in Chromium: importing a real file by the file picker, paste and drop (its shapes become
 * paths, its animated scale a Graph channel, one undo step), bad files that change nothing, the export read back with the library's `fromLottie`,
 * and the preview dialog that loads lottie-web in its own chunk and renders an `<svg>`.
 */
import { readFile } from 'node:fs/promises';
import { fromLottie, fromSVGPath, type HermiteSpline, lottieLayerTransform } from 'hermite';
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { readAnimationJSON } from '../editor/model/animation-meta.ts';
import { channelKeys } from '../editor/model/lottie.ts';
import { expectNoProblems, openEditor, shot, snapshot, useHarness } from './editor.ts';

const h = useHarness();

const STARFISH = 'test/fixtures/lottie/starfish.json';

async function openFile(page: Page, name: string, text: string): Promise<void> {
  await page.setInputFiles('#file', { name, mimeType: 'application/json', buffer: Buffer.from(text) });
}

async function download(page: Page, menuItem: string): Promise<{ name: string; data: Buffer }> {
  const waiting = page.waitForEvent('download');
  await page.click('#export-button');
  await page.click(menuItem);
  const d = await waiting;
  return { name: d.suggestedFilename(), data: await readFile((await d.path())!) };
}

const hookPaths = (page: Page) => page.evaluate(() => window.__hermite!.paths());

/** The largest difference between the Bézier control points of two splines (they must have as many segments). */
function bezierGap(a: HermiteSpline, b: HermiteSpline): number {
  expect(b.segmentCount).toBe(a.segmentCount);
  let worst = 0;
  for (let j = 0; j < a.segmentCount; j++) {
    const p = a.segmentBezier(j);
    const q = b.segmentBezier(j);
    for (let k = 0; k < p.length; k++) worst = Math.max(worst, Math.abs(p[k]! - q[k]!));
  }
  return worst;
}

test('a Lottie file opens: its shapes as paths, its animated scale in Graph, one undo step', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const before = await hookPaths(page);
  const text = await readFile(STARFISH, 'utf8');
  const ours = fromLottie(text);
  await openFile(page, 'starfish.json', text);
  await expect.poll(async () => (await hookPaths(page)).length).toBe(ours.shapes.length);
  const status = (await page.textContent('#status')) ?? '';
  expect(status).toContain('Imported starfish.json (Lottie');
  expect(status).toContain('Graph: scale ← Shape Layer 4/scale');
  expect(status).toContain(`skipped: ${ours.skipped.length}`);
  expect(status).toMatch(/sampled: \d+ tracks/);

  // Each path is its shape under the layer's transform at the in point. The editor re-derives the tangents from its
  // own knot model and prints toSVGPath, so the control points agree to rounding of the printed data (1e-6 px
  // relative on values of a few hundred px).
  const paths = await hookPaths(page);
  for (const [i, shape] of ours.shapes.entries()) {
    expect(paths[i]!.name).toBe(shape.name);
    const want = shape.path.transform(lottieLayerTransform(ours, shape.layer, ours.inPoint)).subpaths;
    expect(paths[i]!.subpaths.length).toBe(want.length);
    for (const [k, d] of paths[i]!.subpaths.entries()) {
      expect(bezierGap(fromSVGPath(d)[0]!, want[k]!)).toBeLessThan(1e-3);
    }
  }

  // Graph shows the scale track (percent / 100), key for key.
  const anim = readAnimationJSON((await snapshot(page)).extensions?.['editor.animation'], 'animation');
  const scale = channelKeys(ours.clip.tracks.get('Shape Layer 4/scale')!, 0, 1 / 100);
  expect(anim.scale).toEqual(scale);
  expect(anim.rotation).toEqual([]);
  await page.click('#mode-graph');
  await page.selectOption('#graph-channel', 'scale');
  await expect.poll(() => page.getAttribute('#editor', 'data-track-keys')).toBe(String(scale.length));
  await shot(page, 'lottie-import-graph');

  // One undo step brings the previous document back.
  await page.click('#mode-spline');
  await page.click('#undo');
  await expect.poll(() => hookPaths(page)).toEqual(before);

  // Paste and drop open it the same way.
  await page.evaluate((t) => {
    const data = new DataTransfer();
    data.setData('text/plain', t);
    document.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true }));
  }, text);
  await expect.poll(async () => (await hookPaths(page)).length).toBe(ours.shapes.length);
  expect(await page.textContent('#status')).toContain('Imported pasted text (Lottie');
  await page.click('#undo');
  await expect.poll(() => hookPaths(page)).toEqual(before);
  await page.evaluate((t) => {
    const data = new DataTransfer();
    data.items.add(new File([t], 'dropped.json', { type: 'application/json' }));
    document
      .querySelector('#view')!
      .dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  }, text);
  await expect.poll(async () => (await hookPaths(page)).length).toBe(ours.shapes.length);
  expect(await page.textContent('#status')).toContain('Imported dropped.json (Lottie');
  expectNoProblems(ep);
  await ep.close();
});

test('a bad Lottie file shows the error and changes nothing', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const doc = await snapshot(page);
  const good = JSON.parse(await readFile(STARFISH, 'utf8'));
  const { fr: _, ...noFrameRate } = good;
  const cases: [string, string][] = [
    ['truncated.json', JSON.stringify(good).slice(0, 500)],
    ['no-frame-rate.json', JSON.stringify(noFrameRate)],
    ['version-9.json', JSON.stringify({ ...good, v: '9.0.0' })],
    ['proto.json', '{"v":"5.7.0","fr":30,"ip":0,"op":30,"w":10,"h":10,"layers":[],"__proto__":{"x":1}}'],
  ];
  for (const [name, text] of cases) {
    await openFile(page, name, text);
    await expect.poll(() => page.textContent('#error-text')).toMatch(new RegExp(`^${name}: .+`));
    expect(await page.isVisible('#error')).toBe(true);
    expect(await snapshot(page)).toEqual(doc);
    await page.click('#error-close');
  }
  await ep.close();
});

test('Export › Lottie file reads back with fromLottie as the same paths; the preview plays it in lottie-web', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const { name, data } = await download(page, '#export-lottie');
  const title = (await snapshot(page)).meta?.title;
  expect(name).toMatch(/\.lottie\.json$/);
  expect(
    title === undefined ||
      name.startsWith(
        String(title)
          .toLowerCase()
          .replace(/[^a-z0-9]+/g, '-'),
      ),
  ).toBe(true);
  const back = fromLottie(data.toString('utf8'));
  const visible = (await hookPaths(page)).filter((p) => p.visible && p.subpaths.length > 0);
  expect(back.paths.length).toBe(visible.length);
  for (const [i, p] of visible.entries()) {
    expect(back.paths[i]!.fillRule).toBe(p.fillRule);
    expect(back.paths[i]!.subpaths.length).toBe(p.subpaths.length);
    // The writer keeps the Bézier control points (as JSON numbers); toSVGPath prints them rounded: 1e-3 px.
    for (const [k, d] of p.subpaths.entries()) {
      expect(bezierGap(fromSVGPath(d)[0]!, back.paths[i]!.subpaths[k]!)).toBeLessThan(1e-3);
    }
  }
  // The default animation's rotation and scale are the layer's rotation and scale, key for key.
  const anim = readAnimationJSON((await snapshot(page)).extensions?.['editor.animation'], 'animation');
  const rotation = back.clip.tracks.get('hermite/rotation')!;
  expect(Array.from(rotation.times)).toEqual(anim.rotation.map((k) => k.t));
  for (const k of anim.rotation) expect(rotation.valueScalar(k.t)).toBeCloseTo(k.v, 9);
  const scale = back.clip.tracks.get('hermite/scale')!;
  for (const k of anim.scale) expect(scale.value(k.t)[0]).toBeCloseTo(100 * k.v, 9);

  // The preview: lottie-web is not loaded until asked for, then comes in its own chunk and renders an <svg>.
  const loaded = () =>
    page.evaluate(() => performance.getEntriesByType('resource').some((e) => /lottie/i.test(e.name)));
  expect(await loaded()).toBe(false);
  await page.click('#export-button');
  await page.click('#preview-lottie');
  await page.waitForSelector('#lottie-dialog[data-loaded="true"]');
  expect(await loaded()).toBe(true);
  await page.locator('#lottie-stage svg').waitFor();
  expect(await page.locator('#lottie-stage svg path').count()).toBeGreaterThan(0);
  // Pause, then scrub: the slider sets the frame.
  await page.click('#lottie-play');
  expect(await page.textContent('#lottie-play')).toBe('Play');
  const max = Number(await page.getAttribute('#lottie-frame', 'max'));
  expect(max).toBeGreaterThan(10);
  await page.fill('#lottie-frame', String(Math.round(max / 2)));
  await expect.poll(() => page.textContent('#lottie-frame-out')).toBe(`${Math.round(max / 2)} / ${max}`);
  await shot(page, 'lottie-preview');
  await page.click('#lottie-dialog button[type="submit"]');
  await expect.poll(() => page.locator('#lottie-stage svg').count()).toBe(0);

  // Opening the exported file again: the same paths (moved by the layer's placement in the composition) and the
  // rotation and scale channels key for key. The writer's easing handles are fractions of each interval, so times,
  // values and slopes come back to rounding (1e-9 relative).
  await openFile(page, name, data.toString('utf8'));
  await expect.poll(() => page.textContent('#status')).toContain(`Imported ${name} (Lottie`);
  expect((await hookPaths(page)).length).toBe(visible.length);
  const again = readAnimationJSON((await snapshot(page)).extensions?.['editor.animation'], 'animation');
  for (const c of ['rotation', 'scale'] as const) {
    expect(again[c].length).toBe(anim[c].length);
    for (const [i, k] of again[c].entries()) {
      const want = anim[c][i]!;
      expect(k.t).toBeCloseTo(want.t, 9);
      expect(k.v).toBeCloseTo(want.v, 9);
    }
  }
  expectNoProblems(ep);
  await ep.close();
});
