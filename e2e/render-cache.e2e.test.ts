/**
 * The static-layer cache of a drag (editor/view/scene-cache.ts): while a knot of a long spline is dragged, the
 * frames drawn over the cached layer show the same picture as a full redraw, up to antialiasing where the redrawn
 * run meets the cached layer, and the knot really follows the pointer.
 */
import { HermiteSpline } from 'hermite';
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { knotClient, openEditor, shot, snapshot, splineOf, useHarness } from './editor.ts';

const h = useHarness();

/** A wavy open stroke of `n` auto knots, framed whole: denser than the scene's label and knot-glyph thresholds. */
function bigDocument(n: number): string {
  const points: number[][] = [];
  for (let i = 0; i < n; i++) {
    const t = i / (n - 1);
    points.push([
      40 + 1800 * t + 25 * Math.sin(i * 0.9),
      400 + 260 * Math.sin(t * Math.PI * 6) + 40 * Math.cos(i * 1.7),
    ]);
  }
  const spline = HermiteSpline.interpolate(points, { method: 'catmull-rom', alpha: 0.5 });
  return JSON.stringify({
    format: 'hermite',
    version: 1,
    meta: { app: 'hermite-editor', appVersion: 1, title: 'big', mode: 'spline', overlays: 'polygon,continuity,grid' },
    splines: [
      {
        name: 'spline',
        spline: spline.toJSON(),
        interpolation: { method: 'catmull-rom', alpha: 0.5 },
        meta: { role: 'spline', alpha: 0.5, tension: 0, closed: false, knotModes: 'a'.repeat(n), handles: '{}' },
      },
    ],
  });
}

/** Keeps a copy of the scene canvas's pixels under `name` in the page. */
function grab(page: Page, name: string): Promise<void> {
  return page.evaluate((name) => {
    const canvas = document.querySelector('#scene') as HTMLCanvasElement;
    const c = document.createElement('canvas');
    c.width = canvas.width;
    c.height = canvas.height;
    const g = c.getContext('2d', { willReadFrequently: true })!;
    g.drawImage(canvas, 0, 0);
    const w = window as unknown as Record<string, Uint8ClampedArray>;
    w[name] = g.getImageData(0, 0, c.width, c.height).data;
  }, name);
}

/** The fraction of pixels that differ by more than `tol` in a channel between two grabs. */
function differing(page: Page, a: string, b: string, tol: number): Promise<number> {
  return page.evaluate(
    ([a, b, tol]) => {
      const w = window as unknown as Record<string, Uint8ClampedArray>;
      const x = w[a as string]!;
      const y = w[b as string]!;
      let n = 0;
      for (let i = 0; i < x.length; i += 4)
        if (
          Math.abs(x[i]! - y[i]!) > (tol as number) ||
          Math.abs(x[i + 1]! - y[i + 1]!) > (tol as number) ||
          Math.abs(x[i + 2]! - y[i + 2]!) > (tol as number)
        )
          n++;
      return n / (x.length / 4);
    },
    [a, b, tol] as const,
  );
}

const frame = (page: Page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));

test('dragging a knot of a 1,500-knot spline over the cached layer draws what a full redraw draws', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.setInputFiles('#file', {
    name: 'big.json',
    mimeType: 'application/json',
    buffer: Buffer.from(bigDocument(1500)),
  });
  await page.waitForSelector('#editor[data-knots="1500"]');
  await page.keyboard.press('f');
  await frame(page);
  const cachedBefore = await page.evaluate(() => window.__hermite!.stats().cachedFrames);
  const from = await knotClient(page, 750);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= 12; i++) {
    await page.mouse.move(from.x + 6 * i, from.y - 4 * i);
    await frame(page);
  }
  await frame(page);
  await grab(page, 'cached');
  // The drag's frames were drawn over the static layer (the first move draws it).
  expect((await page.evaluate(() => window.__hermite!.stats().cachedFrames)) - cachedBefore).toBeGreaterThan(6);
  await page.mouse.up();
  await shot(page, 'e2e-render-cache');
  const moved = splineOf(await snapshot(page)).knotPoint(750);
  const to = await page.evaluate(([x, y]) => window.__hermite!.clientToWorld(x!, y!), [from.x + 72, from.y - 48]);
  // Chromium carries pointer coordinates as 32-bit floats: 1e-3 world units is far above that at this zoom.
  expect(Math.hypot(moved[0]! - to.x, moved[1]! - to.y)).toBeLessThan(1e-3);
  // A full redraw: an overlay off and on again changes the cache's key.
  await page.uncheck('input[data-overlay="grid"]');
  await frame(page);
  await page.check('input[data-overlay="grid"]');
  await frame(page);
  await frame(page);
  await grab(page, 'full');
  // The same picture: only antialiased pixels where the redrawn run overlaps the cached layer's neighbours may
  // differ (the run is about 20 segments, a few hundred pixels of 1280 × 800); 0.2 % allows ten times that.
  expect(await differing(page, 'cached', 'full', 48)).toBeLessThan(0.002);
  // And the picture is not trivially the same: moving the knot back changes it.
  await page.keyboard.press('Control+z');
  await frame(page);
  await frame(page);
  await grab(page, 'undone');
  expect(await differing(page, 'undone', 'full', 48)).toBeGreaterThan(0.0005);
  expect(ep.problems).toEqual([]);
  await ep.close();
});
