/**
 * Rough edges of issue 16, each with real input: an empty-canvas click clears the "Selected knot P3" status; a
 * cleared number field gets its value back on Enter (knot x, key value, key weight) without editing anything; the
 * In/Out weight fields are blank and disabled with no key selected; a failed import explains itself in a sentence;
 * double-click insert names the knots it made manual; a pen finished after a drag selects the end knot.
 */
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import {
  ARTIFACTS,
  drag,
  expectNoProblems,
  knotClient,
  knotStateOf,
  openEditor,
  snapshot,
  splineOf,
  toClient,
  useHarness,
} from './editor.ts';

const h = useHarness();

const depth = async (page: Page) => Number(await page.getAttribute('#editor', 'data-undo-depth'));

test('spline mode: an empty-canvas click clears the selection status; a cleared x field comes back on Enter', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const k = await knotClient(page, 3);
  await page.mouse.click(k.x, k.y);
  await expect.poll(() => page.textContent('#status')).toMatch(/^Selected knot P3/);
  const x = await page.inputValue('#knot-x');
  const before = JSON.stringify(await snapshot(page));
  const d = await depth(page);
  await page.fill('#knot-x', '');
  await page.press('#knot-x', 'Enter');
  expect(await page.inputValue('#knot-x')).toBe(x);
  expect(await depth(page)).toBe(d);
  expect(JSON.stringify(await snapshot(page))).toBe(before);
  // A corner of the canvas, far from the curve.
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.click(box.x + 12, box.y + box.height - 12);
  await expect.poll(() => page.textContent('#status')).toBe('Nothing selected');
  expectNoProblems(ep);
  await ep.close();
});

test('graph mode: weight fields blank without a key; a cleared value or weight field comes back on Enter', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-graph');
  expect(await page.inputValue('#key-in-w')).toBe('');
  expect(await page.isDisabled('#key-in-w')).toBe(true);
  await page.focus('#graph');
  await page.keyboard.press('Tab'); // key 0
  await page.keyboard.press('Tab'); // key 1
  expect(await page.getAttribute('#editor', 'data-key-selection')).toBe('1');
  expect(await page.inputValue('#key-in-w')).toBe('0.3333');
  const v = await page.inputValue('#key-v');
  expect(v).toBe('0.35');
  const d = await depth(page);
  await page.fill('#key-v', '');
  await page.press('#key-v', 'Enter');
  expect(await page.inputValue('#key-v')).toBe(v);
  expect(await depth(page)).toBe(d);
  // A weighted key's weight field, cleared, also comes back.
  await page.selectOption('#key-mode', 'weighted');
  expect(await page.isDisabled('#key-out-w')).toBe(false);
  const w = await page.inputValue('#key-out-w');
  const d2 = await depth(page);
  await page.fill('#key-out-w', '');
  await page.press('#key-out-w', 'Enter');
  expect(await page.inputValue('#key-out-w')).toBe(w);
  expect(await depth(page)).toBe(d2);
  // Escape on the graph deselects: the weight fields go blank and disabled again.
  await page.focus('#graph');
  await page.keyboard.press('Escape');
  await expect.poll(() => page.getAttribute('#editor', 'data-key-selection')).toBe('');
  expect(await page.inputValue('#key-in-w')).toBe('');
  expect(await page.inputValue('#key-out-w')).toBe('');
  expect(await page.isDisabled('#key-out-w')).toBe(true);
  expectNoProblems(ep);
  await ep.close();
});

test('a failed import says what went wrong in a sentence, with the library’s message under Details', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.evaluate(() => {
    const data = new DataTransfer();
    data.setData('text/plain', 'h 10 v 10');
    document.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true }));
  });
  await expect.poll(() => page.isVisible('#error')).toBe(true);
  expect(await page.textContent('#error-summary')).toBe(
    'The SVG path data is not valid: it must start with a move (M) and have all its numbers.',
  );
  // The detail is there but folded: one click on Details shows it.
  expect(await page.isVisible('#error-text')).toBe(false);
  expect(await page.textContent('#error-text')).toMatch(/^pasted text: .*moveto/);
  await page.click('#error summary');
  expect(await page.isVisible('#error-text')).toBe(true);
  await page.locator('#error').screenshot({ path: `${ARTIFACTS}e2e-error-banner.png` });
  await page.click('#error-close');
  expectNoProblems(ep);
  await ep.close();
});

test('double-click insert says which knots stopped being auto to keep the shape', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const doc0 = await snapshot(page);
  const s0 = splineOf(doc0);
  const before = knotStateOf(doc0).modes;
  const p = s0.point((s0.knots[1]! + s0.knots[2]!) / 2);
  const c = await toClient(page, p[0]!, p[1]!);
  await page.mouse.dblclick(c.x, c.y);
  await expect.poll(() => page.getAttribute('#editor', 'data-knots')).toBe(String(s0.pointCount + 1));
  const after = knotStateOf(await snapshot(page)).modes;
  // The knots that were auto ('a') and are not now: the new P2 and its neighbours, each named in the status.
  const was = [...before.slice(0, 2), 'a', ...before.slice(2)];
  const frozen = [...after].flatMap((m, i) => (was[i] === 'a' && m !== 'a' ? [`P${i}`] : []));
  expect(frozen.length).toBeGreaterThan(0);
  const status = (await page.textContent('#status')) ?? '';
  expect(status).toMatch(/^Inserted P2 on the curve; to keep the shape, .* \(were auto\)/);
  for (const name of frozen) expect(status).toMatch(new RegExp(`\\b${name} (G1|G0|C1)\\b`));
  expect(status.match(/\bP\d+ (G1|G0|C1)\b/g)!.length).toBe(frozen.length);
  expectNoProblems(ep);
  await ep.close();
});

test('a pen that finishes with a drag leaves the end knot selected, not its undrawn out handle', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#new');
  await expect.poll(() => page.getAttribute('#editor', 'data-tool')).toBe('pen');
  const box = (await page.locator('#view').boundingBox())!;
  const at = (fx: number, fy: number) => ({ x: box.x + fx * box.width, y: box.y + fy * box.height });
  for (const c of [at(0.2, 0.7), at(0.45, 0.3)]) await page.mouse.click(c.x, c.y);
  const d0 = at(0.7, 0.6);
  await drag(page, d0, { x: d0.x + 80, y: d0.y - 30 });
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('out:2'); // while drawing: the pulled handle
  await page.keyboard.press('Enter');
  expect(await page.getAttribute('#editor', 'data-tool')).toBe('select');
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('knot:2');
  expect(await page.inputValue('#knot-x')).not.toBe('');
  expectNoProblems(ep);
  await ep.close();
});
