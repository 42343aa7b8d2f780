/**
 * The view in Chromium: a crisp HiDPI canvas that follows the window, wheel zoom about the pointer, panning, Ctrl-drag
 * grid snapping, framing, and every overlay toggled in both modes (it also takes the README's screenshot).
 */
import { expect, test } from 'vitest';
import { gridStep } from '../editor/view/grid.ts';
import {
  ARTIFACTS,
  canvasHash,
  drag,
  expectNoProblems,
  knotClient,
  openEditor,
  POINTER,
  shot,
  snapshot,
  splineOf,
  toClient,
  toWorld,
  useHarness,
} from './editor.ts';

const h = useHarness();

test('a crisp HiDPI canvas that follows the window; zoom, pan, Ctrl-snap, F frames all; O closes', async () => {
  const ep = await openEditor(h, { deviceScaleFactor: 2 });
  const { page } = ep;
  const geometry = () =>
    page.$eval('#view', (c) => ({
      w: (c as HTMLCanvasElement).width,
      h: (c as HTMLCanvasElement).height,
      cw: c.clientWidth,
      ch: c.clientHeight,
    }));
  const g = await geometry();
  expect(Math.abs(g.w - 2 * g.cw)).toBeLessThanOrEqual(1);
  expect(Math.abs(g.h - 2 * g.ch)).toBeLessThanOrEqual(1);
  // Wheel zoom keeps the world point under the pointer.
  // Wheel events carry whole-pixel client coordinates (a MouseEvent's clientX is an integer), so aim at one.
  const k3 = await knotClient(page, 3);
  const c = { x: Math.round(k3.x), y: Math.round(k3.y) };
  const before = await toWorld(page, c.x, c.y);
  const zoom = async () => {
    const a = await toClient(page, 0, 0);
    const b = await toClient(page, 100, 0);
    return (b.x - a.x) / 100;
  };
  const z0 = await zoom();
  await page.mouse.move(c.x, c.y);
  await page.mouse.wheel(0, -300);
  await expect.poll(zoom).toBeGreaterThan(z0 * 1.1);
  expect(Number((await snapshot(page)).meta?.splineViewScale)).toBeCloseTo(await zoom(), 9);
  const after = await toWorld(page, c.x, c.y);
  expect(after.x).toBeCloseTo(before.x, POINTER);
  expect(after.y).toBeCloseTo(before.y, POINTER);
  // Pan: the middle button, then Space-drag, move the view with the pointer.
  const view = async () => {
    const m = (await snapshot(page)).meta!;
    return { x: Number(m.splineViewX), y: Number(m.splineViewY), scale: Number(m.splineViewScale) };
  };
  const v0 = await view();
  await page.mouse.move(300, 300);
  await page.mouse.down({ button: 'middle' });
  await page.mouse.move(360, 340, { steps: 4 });
  await page.mouse.up({ button: 'middle' });
  const v1 = await view();
  expect(v1.x).toBeCloseTo(v0.x - 60 / v0.scale, POINTER);
  expect(v1.y).toBeCloseTo(v0.y - 40 / v0.scale, POINTER);
  await page.keyboard.down(' ');
  await drag(page, { x: 320, y: 320 }, { x: 300, y: 330 }, 4);
  await page.keyboard.up(' ');
  const v2 = await view();
  expect(v2.x).toBeCloseTo(v1.x + 20 / v1.scale, POINTER);
  expect(v2.y).toBeCloseTo(v1.y - 10 / v1.scale, POINTER);
  // Ctrl-drag snaps the knot to the grid step of this zoom.
  const k5 = await knotClient(page, 5);
  await page.keyboard.down('Control');
  await drag(page, k5, { x: k5.x + 37.3, y: k5.y - 21.7 });
  await page.keyboard.up('Control');
  const step = gridStep(v2.scale);
  const snapped = splineOf(await snapshot(page)).knotPoint(5);
  for (const v of snapped) expect(Math.abs(v / step - Math.round(v / step))).toBeLessThan(1e-9);
  // F frames everything again; the window shrinks and the canvas follows, still at 2×.
  await page.keyboard.press('f');
  await page.setViewportSize({ width: 900, height: 640 });
  await expect.poll(async () => (await geometry()).w).toBeLessThan(g.w);
  const small = await geometry();
  expect(Math.abs(small.w - 2 * small.cw)).toBeLessThanOrEqual(1);
  await page.keyboard.press('o');
  const closed = splineOf(await snapshot(page));
  expect(closed.closed).toBe(true);
  expect(closed.segmentCount).toBe(closed.pointCount);
  await shot(page, 'e2e-hidpi-closed');
  expectNoProblems(ep);
  await ep.close();
});

test('every overlay toggles and changes the picture, in both modes; the README screenshot', async () => {
  const ep = await openEditor(h, { viewport: { width: 1440, height: 880 } });
  const { page } = ep;
  const keys = ['polygon', 'comb', 'ticks', 'dots', 'continuity', 'grid'] as const;
  for (const mode of ['segment', 'spline'] as const) {
    await page.click(`#mode-${mode}`);
    await expect.poll(() => page.getAttribute('#editor', 'data-mode')).toBe(mode);
    for (const key of keys) {
      const box = page.locator(`input[data-overlay="${key}"]`);
      const layer = key === 'dots' ? '#view' : '#scene';
      const before = await canvasHash(page, layer);
      await box.setChecked(!(await box.isChecked()));
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const overlays = String((await snapshot(page)).meta?.overlays).split(',');
      expect(overlays.includes(key)).toBe(await box.isChecked());
      // A single segment has no joins, so its continuity overlay has nothing to show.
      if (!(mode === 'segment' && key === 'continuity'))
        expect(await canvasHash(page, layer), `${mode} ${key}`).not.toBe(before);
    }
    for (const key of keys)
      await page
        .locator(`input[data-overlay="${key}"]`)
        .setChecked(['polygon', 'continuity', 'grid', 'comb'].includes(key));
  }
  // The README picture: the example with the comb, and P3 selected.
  const c = await knotClient(page, 3);
  await page.mouse.click(c.x, c.y);
  await page.mouse.move(c.x + 300, c.y + 40);
  await page.screenshot({ path: `${ARTIFACTS}editor.png` });
  expectNoProblems(ep);
  await ep.close();
});
