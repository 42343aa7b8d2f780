/**
 * An accessibility audit with axe-core (a devDependency, injected into the page) in every mode of the editor, with
 * a knot selected, the 3D dock open, the Export menu open and the Easing section in use: no serious or critical
 * violation.
 */
import { fileURLToPath } from 'node:url';
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { knotClient, openEditor, useHarness } from './editor.ts';

const h = useHarness();
const AXE = fileURLToPath(new URL('../node_modules/axe-core/axe.min.js', import.meta.url));

interface Violation {
  id: string;
  impact: string | null;
  help: string;
  nodes: { target: string[]; failureSummary?: string }[];
}

/** The serious and critical violations axe-core finds in the page as it is now, one line each. */
async function audit(page: Page): Promise<string[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.addScriptTag({ path: AXE });
  const violations = await page.evaluate(
    async () =>
      (await (window as unknown as { axe: { run(): Promise<{ violations: Violation[] }> } }).axe.run()).violations,
  );
  return violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .flatMap((v) => v.nodes.map((n) => `${v.id} (${v.impact}) ${n.target.join(' ')}: ${n.failureSummary ?? v.help}`));
}

test('axe-core finds no serious or critical violation in any mode', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const found: Record<string, string[]> = {};
  found.spline = await audit(page);
  const k = await knotClient(page, 3);
  await page.mouse.click(k.x, k.y);
  found['spline, knot selected'] = await audit(page);
  await page.click('#export-button');
  found['export menu'] = await audit(page);
  await page.keyboard.press('Escape');
  await page.click('#view-3d');
  await page.waitForSelector('#dock-3d[data-loaded="true"]');
  found['3D dock'] = await audit(page);
  await page.click('#view-3d');
  await page.click('#mode-segment');
  found.segment = await audit(page);
  // Segment mode's table of control points has no empty header (axe-core's empty-table-header, a minor rule).
  expect(
    await page.evaluate(() => [...document.querySelectorAll('th')].filter((th) => !th.textContent?.trim()).length),
  ).toBe(0);
  await page.click('#mode-graph');
  found.graph = await audit(page);
  // The Easing section with a segment shown (its cubic-bezier() field and Copy enabled) and a comparison lane.
  await page.click('#easing-apply');
  await page.selectOption('#easing-compare', 'back-out');
  found['graph, easing'] = await audit(page);
  expect(found).toEqual({
    spline: [],
    'spline, knot selected': [],
    'export menu': [],
    '3D dock': [],
    segment: [],
    graph: [],
    'graph, easing': [],
  });
  await ep.close();
});

test('Home on a focused slider moves the slider to its minimum and leaves the view alone', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.move(box.x + box.width / 3, box.y + box.height / 3);
  const fitted = await page.textContent('#hud-zoom');
  await page.mouse.wheel(0, -300); // zoom in, so framing would change the view
  await expect.poll(() => page.textContent('#hud-zoom')).not.toBe(fitted);
  const zoom = await page.textContent('#hud-zoom');
  await page.focus('#alpha');
  await page.keyboard.press('Home');
  expect(await page.inputValue('#alpha')).toBe('0');
  expect(await page.textContent('#hud-zoom')).toBe(zoom);
  // On the canvas, Home still frames everything.
  await page.focus('#view');
  await page.keyboard.press('Home');
  await expect.poll(() => page.textContent('#hud-zoom')).toBe(fitted);
  await ep.close();
});

test('the Export menu follows the ARIA menu pattern: arrows, Home, End, Escape', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const focused = () => page.evaluate(() => document.activeElement?.id ?? '');
  await page.focus('#export-button');
  await page.keyboard.press('ArrowDown');
  expect(await page.isVisible('#export-menu')).toBe(true);
  expect(await focused()).toBe('export-svg');
  await page.keyboard.press('ArrowDown');
  expect(await focused()).toBe('export-json');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowUp');
  expect(await focused()).toBe('copy-ts'); // wraps to the last
  await page.keyboard.press('Home');
  expect(await focused()).toBe('export-svg');
  await page.keyboard.press('End');
  expect(await focused()).toBe('copy-ts');
  await page.keyboard.press('Escape');
  expect(await page.isVisible('#export-menu')).toBe(false);
  expect(await focused()).toBe('export-button');
  expect(await page.getAttribute('#export-button', 'aria-expanded')).toBe('false');
  await ep.close();
});
