/**
 * The intersections overlay and the "Split at intersections" command in Chromium: an imported SVG of a circle, a
 * line through it (2 crossings) and a figure-eight (1 self-crossing); the overlay's count, live while a knot is
 * dragged so that a crossing disappears; the split grows the subpaths by the expected number, as one undo step.
 */
import { fromSVGPath } from 'hermite';
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { expectNoProblems, openEditor, shot, toClient, useHarness } from './editor.ts';

const h = useHarness();

/** The library's own count of this document: circle × line 2 crossings, the figure-eight's loop 1 (checked in Node). */
const SVG = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 500 250">
  <circle id="ring" cx="100" cy="100" r="50"/>
  <path id="line" d="M 20 70 L 180 90"/>
  <path id="eight" d="M 300 200 C 500 20 250 20 450 200"/>
</svg>`;

const data = (page: Page, key: string) => page.getAttribute('#editor', `data-${key}`);
const paths = (page: Page) => page.evaluate(() => window.__hermite!.paths());
const undoDepth = (page: Page) => page.evaluate(() => window.__hermite!.stats().undoDepth);
const frame = (page: Page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));

test('the overlay counts crossings live; X splits the active path at them, one undo step', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.setInputFiles('#file', { name: 'cross.svg', mimeType: 'image/svg+xml', buffer: Buffer.from(SVG) });
  await expect.poll(() => data(page, 'paths')).toBe('3');
  expect(await data(page, 'subpaths')).toBe('3');
  // Off by default: no count.
  expect(await data(page, 'intersections')).toBeNull();
  await page.check('input[data-overlay="intersections"]');
  await expect.poll(() => data(page, 'intersections')).toBe('3');
  expect(await data(page, 'intersections-capped')).toBe('false');
  expect(await page.textContent('#intersections-count')).toBe('3');
  await shot(page, 'e2e-intersections-overlay');

  // Drag the line's end (180, 90) into the circle, to (120, 90): one crossing goes. The count follows during the drag.
  const from = await toClient(page, 180, 90);
  const to = await toClient(page, 120, 90);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move((from.x + to.x) / 2 + 1, from.y, { steps: 4 }); // (150.x, 90): still outside, 2 + 1
  await frame(page);
  expect(await data(page, 'intersections')).toBe('3');
  await page.mouse.move(to.x, to.y, { steps: 4 });
  await frame(page);
  expect(await data(page, 'intersections')).toBe('2'); // before the button is released
  await page.mouse.up();
  await expect.poll(() => data(page, 'intersections')).toBe('2');
  expect(await data(page, 'active')).toBe('1.0');

  // X splits the active path (the line) at its one crossing: one subpath more, one undo step; undo restores it.
  const before = await paths(page);
  const depth = await undoDepth(page);
  await page.locator('#view').focus();
  await page.keyboard.press('x');
  await expect.poll(() => data(page, 'subpaths')).toBe('4');
  expect(await undoDepth(page)).toBe(depth + 1);
  const split = await paths(page);
  expect(split[1]!.subpaths.length).toBe(2);
  expect(split[0]).toEqual(before[0]); // the circle is not cut
  // The two pieces trace the line: from its start to the crossing on the circle, from there to its (moved) end.
  const [p0, p1] = split[1]!.subpaths.map((d) => fromSVGPath(d)[0]!);
  const line = fromSVGPath(before[1]!.subpaths[0]!)[0]!;
  const end0 = p0!.knotPoint(p0!.pointCount - 1);
  // On the circle's four Béziers (¼ CSS pixel at this zoom is under 0.1 world units).
  expect(fromSVGPath(before[0]!.subpaths[0]!)[0]!.distance(end0)).toBeLessThan(0.1);
  expect(Array.from(p1!.knotPoint(0))).toEqual(Array.from(end0));
  expect(Array.from(p0!.knotPoint(0))).toEqual(Array.from(line.knotPoint(0)));
  expect(Array.from(p1!.knotPoint(p1!.pointCount - 1))).toEqual(Array.from(line.knotPoint(1)));
  await page.keyboard.press('Control+z');
  await expect.poll(() => data(page, 'subpaths')).toBe('3');
  expect(await paths(page)).toEqual(before);
  await expect.poll(() => data(page, 'intersections')).toBe('2');

  // The figure-eight, from the Edit menu: its loop cuts it twice (both parameters of the self-crossing), 2 more.
  const eight = await toClient(page, 300, 200);
  await page.mouse.click(eight.x, eight.y);
  expect(await data(page, 'active')).toBe('2.0');
  await page.click('#edit-button');
  await page.click('button[data-edit="split-intersections"]');
  await expect.poll(() => data(page, 'subpaths')).toBe('5');
  const pieces = (await paths(page))[2]!.subpaths.map((d) => fromSVGPath(d)[0]!);
  expect(pieces.length).toBe(3);
  // The middle piece is the loop: it starts and ends at the crossing (375, 110), within the overlay's ¼ pixel.
  const loop = pieces[1]!;
  for (const p of [loop.knotPoint(0), loop.knotPoint(loop.pointCount - 1)]) {
    expect(Math.hypot(p[0]! - 375, p[1]! - 110)).toBeLessThan(0.05);
  }
  expect(await page.textContent('#status')).toBe('Split at 1 intersection: 2 more subpaths');
  await page.keyboard.press('Control+z');
  await expect.poll(() => data(page, 'subpaths')).toBe('3');
  expectNoProblems(ep);
  await ep.close();
});

test('each kind has its own mark: a touch, the two ends of an overlap, crossings', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const kinds = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 250">
    <circle cx="100" cy="100" r="50"/>
    <path d="M 0 150 L 200 150"/>
    <path d="M 250 60 L 350 60"/>
    <path d="M 300 60 L 400 60 M 330 20 L 330 120"/>
  </svg>`;
  await page.setInputFiles('#file', { name: 'kinds.svg', mimeType: 'image/svg+xml', buffer: Buffer.from(kinds) });
  await expect.poll(() => data(page, 'paths')).toBe('4');
  await page.check('input[data-overlay="intersections"]');
  // The tangent touches the circle at (100, 150); the two horizontal lines overlap on 300…350 (2 ends); the vertical
  // line crosses both of them at x = 330, inside the overlap.
  await expect.poll(() => data(page, 'intersections')).toBe('5');
  await shot(page, 'e2e-intersections-kinds');
  expectNoProblems(ep);
  await ep.close();
});

test('a document above the segment limit is searched in part, and the overlay says so', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  // A first path of 10 segments crossing a second once, then a zigzag of 4,000 segments: 4,010 > 4,000.
  const zigzag = Array.from({ length: 4000 }, (_, i) => `L ${i + 1} ${i % 2 === 0 ? 10 : 0}`).join(' ');
  const big = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 4000 100">
    <path d="M 0 50 ${Array.from({ length: 10 }, (_, i) => `L ${(i + 1) * 10} 50`).join(' ')}"/>
    <path d="M 50 40 L 50 60"/>
    <path d="M 0 0 ${zigzag}"/>
  </svg>`;
  await page.setInputFiles('#file', { name: 'big.svg', mimeType: 'image/svg+xml', buffer: Buffer.from(big) });
  await expect.poll(() => data(page, 'paths')).toBe('3');
  await page.check('input[data-overlay="intersections"]');
  await expect.poll(() => data(page, 'intersections-capped')).toBe('true');
  expect(await data(page, 'intersections')).toBe('1'); // the first two paths, searched whole
  expect(await page.textContent('#intersections-count')).toBe('1, capped');
  expect(await page.getAttribute('#intersections-check', 'title')).toContain('only its first 11 of 4011 segments');
  expectNoProblems(ep);
  await ep.close();
});
