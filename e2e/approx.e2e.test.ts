/**
 * The approximation tools in Chromium: a pencil stroke is fitted by fewer knots within its tolerance; Simplify drops
 * knots within its tolerance and undoes; Offset path of a circle-like path is at the distance; Outline stroke of an
 * open stroke is a closed nonzero path. Each is one undo step.
 */
import { fromSVGPath, HermiteSpline } from 'hermite';
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { expectNoProblems, openEditor, shot, toWorld, useHarness } from './editor.ts';

const h = useHarness();

type PathsData = { name: string; visible: boolean; fillRule: string; subpaths: string[]; knots: number }[];
const paths = (page: Page): Promise<PathsData> => page.evaluate(() => window.__hermite!.paths());
const undoDepth = (page: Page) => page.evaluate(() => window.__hermite!.stats().undoDepth);
/** CSS pixels per world unit. */
const zoom = async (page: Page) => {
  const a = await toWorld(page, 0, 0);
  const b = await toWorld(page, 100, 0);
  return 100 / (b.x - a.x);
};
const splinesOf = (p: PathsData[number]): HermiteSpline[] => p.subpaths.flatMap((d) => fromSVGPath(d));
/** The distance from a point to the nearest of some splines. */
const distance = (splines: HermiteSpline[], q: readonly number[]) =>
  Math.min(...splines.map((s) => s.nearest(q).distance));

/** A circle-ish stroke of `n` pointer moves about the client point (cx, cy), radius r CSS pixels. */
function circle(cx: number, cy: number, r: number, n: number, turns = 0.85): { x: number; y: number }[] {
  return Array.from({ length: n + 1 }, (_, i) => {
    const a = (2 * Math.PI * turns * i) / n;
    return { x: cx + r * Math.cos(a), y: cy + r * Math.sin(a) * 0.8 };
  });
}

async function strokeWithPencil(page: Page, pts: { x: number; y: number }[]): Promise<void> {
  await page.focus('#view');
  await page.keyboard.press('n');
  await page.mouse.move(pts[0]!.x, pts[0]!.y);
  await page.mouse.down();
  for (const p of pts.slice(1)) await page.mouse.move(p.x, p.y);
  await page.mouse.up();
}

test('the pencil draws one new path of fewer knots, within its tolerance of the drawn points', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const before = await paths(page);
  const depth = await undoDepth(page);
  const box = (await page.locator('#view').boundingBox())!;
  const pts = circle(box.x + box.width / 2, box.y + box.height / 2, 150, 80);
  await page.fill('#pencil-tolerance', '1.5');
  await page.dispatchEvent('#pencil-tolerance', 'change');
  await strokeWithPencil(page, pts);
  expect(await page.getAttribute('#editor', 'data-tool')).toBe('pencil');
  await expect.poll(async () => (await paths(page)).length).toBe(before.length + 1);
  expect(await undoDepth(page)).toBe(depth + 1);
  const made = (await paths(page)).at(-1)!;
  expect(made.knots).toBeGreaterThanOrEqual(2);
  expect(made.knots).toBeLessThan(pts.length / 4);
  const splines = splinesOf(made);
  // Every drawn point is within the tolerance (1.5 CSS px, in world units at this zoom) of the fitted path; the
  // slack of 0.05 px covers the 32-bit pointer coordinates and the SVG path data's decimal rounding.
  const tol = (1.5 + 0.05) / (await zoom(page));
  for (const p of pts.filter((_, i) => i % 5 === 0)) {
    const w = await toWorld(page, p.x, p.y);
    expect(distance(splines, [w.x, w.y])).toBeLessThanOrEqual(tol);
  }
  await shot(page, 'e2e-approx-pencil');
  await page.keyboard.press('Control+z');
  await expect.poll(async () => (await paths(page)).length).toBe(before.length);
  expectNoProblems(ep);
  await ep.close();
});

async function openSVG(page: Page, name: string, text: string): Promise<void> {
  await page.setInputFiles('#file', { name, mimeType: 'image/svg+xml', buffer: Buffer.from(text) });
  await expect.poll(() => page.getAttribute('#editor', 'data-paths')).toBe('1');
}

async function runDialog(page: Page, kind: string, amount: number, extra?: () => Promise<void>): Promise<string> {
  await page.click('#edit-button');
  await page.click(`button[role="menuitem"][data-edit="${kind}"]`);
  await page.fill('#approx-amount-number', String(amount));
  if (extra) await extra();
  const readout = (await page.textContent('#approx-readout')) ?? '';
  return readout;
}

/** `n` points along each spline, by parameter. */
function samples(splines: HermiteSpline[], n = 40): number[][] {
  return splines.flatMap((s) => {
    const flat = s.sample(n);
    return Array.from({ length: n }, (_, i) => [flat[2 * i]!, flat[2 * i + 1]!]);
  });
}

test('Simplify drops knots within its tolerance as one undo step, and undo restores', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  // A wave through 61 knots, the library's own spline: dense for its shape.
  const pts = Array.from({ length: 61 }, (_, i) => [10 * i, 100 + 60 * Math.sin(i / 6)]);
  const wave = HermiteSpline.interpolate(pts, { method: 'catmull-rom' });
  await openSVG(page, 'wave.svg', `<svg xmlns="http://www.w3.org/2000/svg"><path d="${wave.toSVGPath()}"/></svg>`);
  const before = (await paths(page))[0]!;
  expect(before.knots).toBe(61);
  const depth = await undoDepth(page);
  const tol = 0.5;
  const readout = await runDialog(page, 'simplify', tol);
  expect(readout).toMatch(/^Knots: 61 → \d+$/);
  await page.click('#approx-apply');
  await expect.poll(async () => (await paths(page))[0]!.knots).toBeLessThan(61);
  const after = (await paths(page))[0]!;
  expect(readout).toBe(`Knots: 61 → ${after.knots}`);
  expect(after.knots).toBeLessThan(20);
  expect(await undoDepth(page)).toBe(depth + 1);
  // Both ways within the tolerance; 1e-3 covers the path data's decimal rounding.
  const a = splinesOf(before);
  const b = splinesOf(after);
  for (const q of samples(a)) expect(distance(b, q)).toBeLessThanOrEqual(tol + 1e-3);
  for (const q of samples(b)) expect(distance(a, q)).toBeLessThanOrEqual(tol + 1e-3);
  await page.keyboard.press('Control+z');
  await expect.poll(async () => (await paths(page))[0]!.knots).toBe(61);
  expect((await paths(page))[0]!.subpaths).toEqual(before.subpaths);
  expectNoProblems(ep);
  await ep.close();
});

test('Offset path of a circle-like path is at the distance; Outline stroke of an open stroke is closed and nonzero', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await openSVG(page, 'ring.svg', '<svg xmlns="http://www.w3.org/2000/svg"><circle cx="200" cy="150" r="80"/></svg>');
  const ring = (await paths(page))[0]!;
  const depth = await undoDepth(page);
  const d = 12;
  expect(await runDialog(page, 'offset', d)).toMatch(/^Result: 1 subpath, \d+ knots$/);
  await page.click('#approx-apply');
  await expect.poll(async () => (await paths(page)).length).toBe(2);
  expect(await undoDepth(page)).toBe(depth + 1);
  const off = (await paths(page))[1]!;
  expect(off.subpaths[0]).toMatch(/Z\s*$/i);
  // The offset's tolerance is 0.1 CSS px at this zoom; 1e-3 covers the path data's rounding.
  const tol = 0.1 / (await zoom(page)) + 1e-3;
  const src = splinesOf(ring);
  for (const q of samples(splinesOf(off))) expect(Math.abs(distance(src, q) - d)).toBeLessThanOrEqual(tol);
  await page.keyboard.press('Control+z');
  await expect.poll(async () => (await paths(page)).length).toBe(1);

  // An open S-stroke, outlined with round joins and square caps.
  await openSVG(
    page,
    's.svg',
    '<svg xmlns="http://www.w3.org/2000/svg"><path d="M 50 200 C 150 50 250 350 350 200"/></svg>',
  );
  const s = (await paths(page))[0]!;
  const w = 30;
  await runDialog(page, 'outline', w, async () => {
    await page.selectOption('#approx-join', 'round');
    await page.selectOption('#approx-cap', 'square');
  });
  await shot(page, 'e2e-approx-outline-preview');
  await page.click('#approx-apply');
  await expect.poll(async () => (await paths(page)).length).toBe(2);
  const outline = (await paths(page))[1]!;
  expect(outline.fillRule).toBe('nonzero');
  expect(outline.subpaths.length).toBeGreaterThan(0);
  for (const d of outline.subpaths) expect(d).toMatch(/Z\s*$/i);
  // Every outline point is at most w/2 from the stroke (w/2·√2 at the square caps' corners).
  const stroke = splinesOf(s);
  const pts = samples(splinesOf(outline));
  for (const q of pts) expect(distance(stroke, q)).toBeLessThanOrEqual((w / 2) * Math.SQRT2 + tol);
  // Most of the boundary runs along the sides, at exactly w/2.
  const sides = pts.filter((q) => Math.abs(distance(stroke, q) - w / 2) <= tol).length;
  expect(sides).toBeGreaterThan(pts.length / 2);
  await shot(page, 'e2e-approx-outline');
  expectNoProblems(ep);
  await ep.close();
});
