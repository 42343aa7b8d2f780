/**
 * The 3D dock in Chromium: the sweep panel loads only when the dock opens, sweeps the spline, rebuilds when a knot's
 * height changes in the inspector (one undo step), and the height round-trips through the saved document.
 */
import { expect, test } from 'vitest';
import {
  type EditorPage,
  expectNoProblems,
  knotClient,
  knotStateOf,
  openEditor,
  shot,
  snapshot,
  useHarness,
  waitReady,
  waitSaved,
} from './editor.ts';

const h = useHarness();

/** The editor's problems, less Chromium's GPU performance notes (reading WebGL pixels for screenshots stalls). */
function expectClean(ep: EditorPage): void {
  expectNoProblems({ ...ep, problems: ep.problems.filter((p) => !p.includes('GL Driver Message')) });
}

test('the 3D dock sweeps the spline and follows the knot heights', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const loadedSweep = () =>
    page.evaluate(() => performance.getEntriesByType('resource').some((e) => /sweep3d|three/i.test(e.name)));
  // Closed: nothing of the 3D view is loaded or shown.
  expect(await page.getAttribute('#view-3d', 'aria-pressed')).toBe('false');
  expect(await page.isHidden('#dock-3d')).toBe(true);
  expect(await page.locator('.sweep3d').count()).toBe(0);
  expect(await loadedSweep()).toBe(false);

  await page.click('#view-3d');
  expect(await page.getAttribute('#view-3d', 'aria-pressed')).toBe('true');
  await page.locator('#dock-3d .sweep3d').waitFor();
  expect(await loadedSweep()).toBe(true);
  await expect.poll(() => page.locator('.sweep3d').getAttribute('data-vertices')).toMatch(/^[1-9]\d*$/);
  const heights0 = await page.getAttribute('#dock-3d', 'data-heights');
  expect(heights0).toMatch(/^0(,0)+$/);
  const settle = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await settle();
  const before = await page.locator('.sweep3d-viewport').screenshot();

  // Select P1 and give it a height in the inspector.
  const p1 = await knotClient(page, 1);
  await page.mouse.click(p1.x, p1.y);
  await expect.poll(() => page.getAttribute('#editor', 'data-selection')).toBe('knot:1');
  const depth = Number(await page.getAttribute('#editor', 'data-undo-depth'));
  await page.fill('#knot-z', '80');
  await page.press('#knot-z', 'Enter');
  await expect.poll(() => page.getAttribute('#dock-3d', 'data-heights')).toMatch(/^0,80(,0)+$/);
  expect(Number(await page.getAttribute('#editor', 'data-undo-depth'))).toBe(depth + 1);
  expect(knotStateOf(await snapshot(page)).z![1]).toBe(80);
  await expect
    .poll(async () => Buffer.compare(before, await page.locator('.sweep3d-viewport').screenshot()) !== 0)
    .toBe(true);
  expect(Number(await page.locator('.sweep3d').getAttribute('data-vertices'))).toBeGreaterThan(0);
  await settle();
  await shot(page, 'e2e-sweep-dock');

  // Undo restores the height, in the inspector and in the sweep.
  await page.click('#undo');
  await expect.poll(() => page.inputValue('#knot-z')).toBe('0');
  await expect.poll(() => page.getAttribute('#dock-3d', 'data-heights')).toBe(heights0);
  expect(knotStateOf(await snapshot(page)).z).toBeUndefined();

  // Closing the dock gives the canvas its room back.
  await page.click('#view-3d');
  expect(await page.getAttribute('#view-3d', 'aria-pressed')).toBe('false');
  expect(await page.isHidden('#dock-3d')).toBe(true);
  // The open state is saved: open, reload, and the dock is open again; closed, reload, closed.
  await page.click('#view-3d');
  await waitSaved(page);
  expect((await snapshot(page)).meta!.dock3d).toBe(true);
  await page.reload();
  await waitReady(page);
  await page.locator('#dock-3d .sweep3d').waitFor();
  expect(await page.getAttribute('#view-3d', 'aria-pressed')).toBe('true');
  await page.click('#view-3d');
  await waitSaved(page);
  await page.reload();
  await waitReady(page);
  expect(await page.isHidden('#dock-3d')).toBe(true);
  expectClean(ep);
  await ep.close();
});

test('the Export menu downloads the swept mesh as OBJ and GLB, opening the dock', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#export-button');
  const [obj] = await Promise.all([page.waitForEvent('download'), page.click('#export-obj')]);
  expect(obj.suggestedFilename()).toMatch(/\.obj$/);
  const text = await (await obj.createReadStream()).toArray();
  expect(Buffer.concat(text).toString('utf8')).toMatch(/^v /m);
  expect(await page.getAttribute('#view-3d', 'aria-pressed')).toBe('true');
  await page.click('#export-button');
  const [glb] = await Promise.all([page.waitForEvent('download'), page.click('#export-glb')]);
  expect(glb.suggestedFilename()).toMatch(/\.glb$/);
  const bytes = Buffer.concat(await (await glb.createReadStream()).toArray());
  expect(bytes.subarray(0, 4).toString('latin1')).toBe('glTF');
  // The dock's own buttons name their files after the document too, both alike.
  const base = obj.suggestedFilename().replace(/\.obj$/, '');
  const [obj2] = await Promise.all([page.waitForEvent('download'), page.click('#dock-3d button:text("Export OBJ")')]);
  const [glb2] = await Promise.all([page.waitForEvent('download'), page.click('#dock-3d button:text("Export GLB")')]);
  expect([obj2.suggestedFilename(), glb2.suggestedFilename()]).toEqual([`${base}.obj`, `${base}.glb`]);
  expectClean(ep);
  await ep.close();
});
