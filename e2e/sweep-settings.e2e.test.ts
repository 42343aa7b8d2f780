/**
 * The 3D dock's frames (RMF/Frenet) and radius are saved in the document's `editor.sweep3d` extension and come back
 * after a reload.
 */
import { expect, test } from 'vitest';
import { expectNoProblems, openEditor, snapshot, useHarness, waitReady, waitSaved } from './editor.ts';

const h = useHarness();

test('the 3D dock keeps its Frenet choice and its radius across a reload', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#view-3d');
  await page.locator('#dock-3d .sweep3d').waitFor();
  const dock = page.locator('.sweep3d');
  await expect.poll(() => dock.getAttribute('data-radius')).toMatch(/\d/);
  await page.getByRole('button', { name: 'Frenet', exact: true }).click();
  expect(await dock.getAttribute('data-frames')).toBe('frenet');
  // A radius between the slider's ends, set as a keyboard or drag would leave it (input, then change).
  const slider = page.getByLabel('Radius', { exact: true });
  const [lo, hi] = (await slider.evaluate((s: HTMLInputElement) => [Number(s.min), Number(s.max)])) as [number, number];
  const radius = lo + 0.3 * (hi - lo);
  await slider.evaluate((s: HTMLInputElement, r: number) => {
    s.value = String(r);
    s.dispatchEvent(new Event('input', { bubbles: true }));
    s.dispatchEvent(new Event('change', { bubbles: true }));
  }, radius);
  const shown = Number(await dock.getAttribute('data-radius'));
  expect(Math.abs(shown - radius)).toBeLessThan(1e-9 * Math.max(1, radius)); // the slider's value round trip
  await waitSaved(page);
  const saved = (await snapshot(page)).extensions?.['editor.sweep3d'] as { frames: string; radius: number };
  expect(saved).toEqual({ frames: 'frenet', radius: shown });
  await page.reload();
  await waitReady(page);
  await page.locator('#dock-3d .sweep3d').waitFor();
  await expect.poll(() => page.locator('.sweep3d').getAttribute('data-frames')).toBe('frenet');
  await expect.poll(async () => Number(await page.locator('.sweep3d').getAttribute('data-radius'))).toBe(shown);
  expect(await page.getAttribute('.sweep3d button[aria-pressed="true"]', 'title')).toMatch(/Frenet/);
  // WebGL driver performance notes are the GPU's, not the editor's (as in sweep-dock.e2e.test.ts).
  expectNoProblems({ ...ep, problems: ep.problems.filter((p) => !p.includes('GL Driver Message')) });
  await ep.close();
});
