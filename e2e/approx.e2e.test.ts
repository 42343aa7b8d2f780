/**
 * The approximation tools in Chromium: a pencil stroke is fitted by fewer knots within its tolerance; Simplify drops
 * knots within its tolerance and undoes; Offset path of a circle-like path is at the distance; Outline stroke of an
 * open stroke is a closed nonzero path. Each is one undo step.
 */
import { fromSVGPath, type HermiteSpline } from 'hermite';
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
