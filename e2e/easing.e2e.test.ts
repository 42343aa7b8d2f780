/**
 * Graph mode's Easing section: the presets (CSS keywords exact; back/elastic approximations and their computed
 * error checked against an independent dense sampling), a preset applied as one undoable edit, the segment's
 * `cubic-bezier()` shown and copied, the comparison lane, and the animated preview stopping when hidden or paused.
 */
import { type HermiteDocumentJSON, toCSSCubicBezier } from 'hermite';
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { readAnimationJSON } from '../editor/model/animation-meta.ts';
import { easingPreset, easingPresets, segmentEasing } from '../editor/model/easing.ts';
import { ARTIFACTS, expectNoProblems, openEditor, snapshot, useHarness } from './editor.ts';

const h = useHarness();

const attr = async (page: Page, name: string) => (await page.getAttribute('#editor', `data-${name}`)) ?? '';
const progressKeys = async (page: Page) =>
  readAnimationJSON(
    ((await snapshot(page)) as HermiteDocumentJSON).extensions?.['editor.animation'],
    'extensions["editor.animation"]',
  ).progress;

test('the CSS keywords are the spec’s control points, exactly', () => {
  // CSS Easing Functions Level 1 §2.2.1.
  const spec: Record<string, string> = {
    linear: 'cubic-bezier(0, 0, 1, 1)',
    ease: 'cubic-bezier(0.25, 0.1, 0.25, 1)',
    'ease-in': 'cubic-bezier(0.42, 0, 1, 1)',
    'ease-out': 'cubic-bezier(0, 0, 0.58, 1)',
    'ease-in-out': 'cubic-bezier(0.42, 0, 0.58, 1)',
  };
  for (const [id, css] of Object.entries(spec)) {
    const p = easingPreset(id)!;
    expect(toCSSCubicBezier(p.track), id).toBe(css);
    expect(p.exact).toBeNull();
    expect(p.maxError).toBe(0);
  }
});

test('the back and elastic approximations state the error they have', () => {
  const lines: string[] = [];
  for (const p of easingPresets()) {
    if (!p.exact) continue;
    // Independent check: 200,001 equally spaced samples. The stated error is a local maximum found by refinement, so
    // it is at least the dense grid's maximum (minus rounding, 1e-12) and, the error being smooth between keys with
    // slopes below ~50, at most the grid's maximum plus 50 × half the 5e-6 spacing.
    let grid = 0;
    for (let i = 0; i <= 200_000; i++) {
      const x = i / 200_000;
      grid = Math.max(grid, Math.abs(p.track.valueScalar(x) - p.exact(x)));
    }
    expect(p.maxError, p.id).toBeGreaterThanOrEqual(grid - 1e-12);
    expect(p.maxError, p.id).toBeLessThanOrEqual(grid + 50 * 2.5e-6);
    lines.push(`${p.label}: ${p.track.keyCount} keys, max error ${p.maxError.toExponential(3)}`);
  }
  console.log(lines.join('\n'));
  // easings.net's back curves are single cubic-bezier() curves; the formulas are cubics, so the exact presets equal
  // them to rounding (1e-12: a few ulps of values of size ~1 through the evaluation); the elastic tracks have 28 keys.
  expect(toCSSCubicBezier(easingPreset('back-out')!.track)).toBe('cubic-bezier(0.34, 1.56, 0.64, 1)');
  for (const id of ['back-in-exact', 'back-out-exact', 'back-in-out-exact'])
    expect(easingPreset(id)!.maxError, id).toBeLessThan(1e-12);
  expect(toCSSCubicBezier(easingPreset('back-out-exact')!.track)).toMatch(/^cubic-bezier\(0\.3333333333333333, 1\.567/);
  expect(easingPreset('elastic-out')!.track.keyCount).toBe(28);
  expect(easingPreset('elastic-out')!.maxError).toBeLessThan(1e-3);
  expect(toCSSCubicBezier(easingPreset('elastic-out')!.track)).toBeNull();
});

test('a preset applied to the channel, its cubic-bezier() copied, compared, previewed; screenshot', async () => {
  const ep = await openEditor(h, { permissions: ['clipboard-read', 'clipboard-write'] });
  const { page } = ep;
  await page.click('#mode-graph');
  // Five keys, none selected: no single segment to show.
  expect(await page.inputValue('#easing-css')).toBe('');
  expect(await page.isDisabled('#easing-copy')).toBe(true);
  await page.selectOption('#easing-preset', 'ease');
  await page.click('#easing-apply');
  const keys = await progressKeys(page);
  expect(keys.map((k) => [k.t, k.v])).toEqual([
    [0, 0],
    [2, 1],
  ]);
  expect(segmentEasing(keys, 0)!.css).toBe('cubic-bezier(0.25, 0.1, 0.25, 1)');
  await expect.poll(() => page.inputValue('#easing-css')).toBe('cubic-bezier(0.25, 0.1, 0.25, 1)');
  await page.click('#easing-copy');
  await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).toBe('cubic-bezier(0.25, 0.1, 0.25, 1)');
  // One undo step brings the five keys back.
  await page.keyboard.press('Control+z');
  await expect.poll(async () => (await progressKeys(page)).length).toBe(5);
  await page.keyboard.press('Control+Shift+z');
  await expect.poll(async () => (await progressKeys(page)).length).toBe(2);

  // The comparison lane follows the select.
  await page.selectOption('#easing-compare', 'back-out');
  expect(await page.isVisible('#easing-box-b')).toBe(true);
  await page.selectOption('#easing-preset', 'back-out');
  expect(await page.textContent('#easing-preset-hint')).toMatch(/max error \d/);

  // The preview runs: its phase moves, and box A is at the easing's value of that phase.
  expect(await attr(page, 'easing-preview')).toBe('running');
  const x0 = await attr(page, 'easing-x');
  await expect.poll(() => attr(page, 'easing-x')).not.toBe(x0);
  const [x, a] = await page.evaluate(() => [
    Number(document.getElementById('editor')!.dataset.easingX),
    Number(document.getElementById('editor')!.dataset.easingA),
  ]);
  // 1e-4: the phase is reported to 4 decimals and the easing's slope is at most 1.6 here (ease).
  expect(Math.abs(a - easingPreset('ease')!.track.valueScalar(x))).toBeLessThan(1.6e-4 + 1e-6);
  await page.locator('#easing-section').scrollIntoViewIfNeeded();
  await page.locator('#easing-section').screenshot({ path: `${ARTIFACTS}e2e-easing-panel.png` });

  // Paused by its button; stopped outside Graph mode.
  await page.click('#easing-preview-play');
  expect(await attr(page, 'easing-preview')).toBe('stopped');
  expect(await page.getAttribute('#easing-preview-play', 'aria-pressed')).toBe('false');
  await page.click('#easing-preview-play');
  expect(await attr(page, 'easing-preview')).toBe('running');
  await page.click('#mode-spline');
  await expect.poll(() => attr(page, 'easing-preview')).toBe('stopped');
  await page.selectOption('#easing-compare', '').catch(() => undefined); // hidden now; nothing to do
  await page.click('#mode-graph');
  await expect.poll(() => attr(page, 'easing-preview')).toBe('running');
  await page.selectOption('#easing-compare', '');
  expect(await page.isVisible('#easing-box-b')).toBe(false);
  expectNoProblems(ep);
  await ep.close();
});
