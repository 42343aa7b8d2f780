/**
 * Documents of many paths in Chromium: a multi-contour SVG icon imports whole (every shape, every subpath, the
 * transforms applied); a box selection moves as one undo step and scales with its frame; copy and paste a path
 * through the clipboard; join two ends and split again from the keyboard and the Edit menu; the exported SVG reads
 * back as the same paths, named after the edited title; old single-spline behaviour stays.
 */
import { readFile } from 'node:fs/promises';
import { fromSVGPath, type HermiteSpline, parseSVG } from 'hermite';
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import {
  drag,
  expectNoProblems,
  openEditor,
  shot,
  snapshot,
  splineOf,
  toClient,
  toWorld,
  useHarness,
} from './editor.ts';

const h = useHarness();

/** An icon of two shapes: a square ring (outer contour and a hole, evenodd) inside a translated group, and a dot. */
const ICON = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200">
  <g transform="translate(-20,-30)">
    <path id="ring" fill-rule="evenodd" d="M 60 60 L 180 60 L 180 180 L 60 180 Z M 90 90 L 90 150 L 150 150 L 150 90 Z"/>
  </g>
  <circle id="dot" cx="160" cy="40" r="15"/>
</svg>`;

type PathsData = { name: string; visible: boolean; fillRule: string; subpaths: string[]; knots: number }[];

const paths = (page: Page): Promise<PathsData> => page.evaluate(() => window.__hermite!.paths());
const data = (page: Page, key: string) => page.getAttribute('#editor', `data-${key}`);
const undoDepth = (page: Page) => page.evaluate(() => window.__hermite!.stats().undoDepth);

async function openSVG(page: Page, name: string, text: string): Promise<void> {
  await page.setInputFiles('#file', { name, mimeType: 'image/svg+xml', buffer: Buffer.from(text) });
}

/** Every subpath of a path's data, rebuilt by the library. */
const splinesOf = (d: string) => fromSVGPath(d);

/** The largest coordinate difference between two splines of the same shape (their Bézier control points). */
function maxDiff(a: HermiteSpline, b: HermiteSpline, dx = 0, dy = 0): number {
  expect(b.segmentCount).toBe(a.segmentCount);
  let m = 0;
  for (let i = 0; i < a.segmentCount; i++) {
    const pa = a.segment(i).toBezier();
    const pb = b.segment(i).toBezier();
    for (let k = 0; k < pa.length; k++) m = Math.max(m, Math.abs(pb[k]! - pa[k]! - (k % 2 === 0 ? dx : dy)));
  }
  return m;
}

test('a multi-contour icon imports whole; a box selection moves as one step and undoes; the frame scales it', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await openSVG(page, 'icon.svg', ICON);
  await expect.poll(() => data(page, 'paths')).toBe('2');
  expect(await data(page, 'subpaths')).toBe('3');
  // The same paths as the library reads: every subpath exact, the group's translation applied, the fill rules kept.
  const lib = parseSVG(ICON);
  const got = await paths(page);
  expect(got.map((p) => [p.name, p.fillRule, p.subpaths.length])).toEqual([
    ['ring', 'evenodd', 2],
    ['dot', 'nonzero', 1],
  ]);
  expect(got.map((p) => p.subpaths)).toEqual(lib.paths.map((p) => p.subpaths.map((s) => s.toSVGPath())));
  // The group's translate(-20, -30): the ring's outer corner is at (40, 30). A closing Z after a line back to the
  // start adds no segment: four knots, four segments.
  const outer = splinesOf(got[0]!.subpaths[0]!)[0]!;
  expect(Array.from(outer.knotPoint(0))).toEqual([40, 30]);
  expect(outer.pointCount).toBe(4);
  expect(await page.textContent('#status')).toBe('Imported icon.svg: 2 paths, 3 subpaths, 12 knots');
  expect(await page.locator('#paths-list li').count()).toBe(2);
  await shot(page, 'e2e-paths-icon');

  // Box select the hole (world 60…140 × 50…130 holds its four knots, none of the outer contour's or the dot's).
  const a = await toClient(page, 60, 50);
  const b = await toClient(page, 140, 130);
  await drag(page, a, b);
  expect(await data(page, 'selected')).toBe('4');
  expect(await data(page, 'active')).toBe('0.1');
  const before = await paths(page);
  const depth = await undoDepth(page);
  // Drag a selected knot: the whole selection moves, exactly by the pointer's world offset.
  const k = await toClient(page, 70, 60);
  const to = { x: k.x + 40, y: k.y + 20 };
  await drag(page, k, to);
  const w0 = await toWorld(page, k.x, k.y);
  const w1 = await toWorld(page, to.x, to.y);
  const moved = await paths(page);
  const hole0 = splinesOf(before[0]!.subpaths[1]!)[0]!;
  const hole1 = splinesOf(moved[0]!.subpaths[1]!)[0]!;
  // Chromium carries pointer coordinates as 32-bit floats: about 1e-4 world units at this zoom.
  expect(maxDiff(hole0, hole1, w1.x - w0.x, w1.y - w0.y)).toBeLessThan(1e-3);
  expect(moved[0]!.subpaths[0]).toBe(before[0]!.subpaths[0]); // the outer contour stays
  expect(moved[1]).toEqual(before[1]);
  expect(await undoDepth(page)).toBe(depth + 1);
  await page.keyboard.press('Control+z');
  expect(await paths(page)).toEqual(before);
  await page.keyboard.press('Control+y');
  expect(await paths(page)).toEqual(moved);

  // Ctrl+A selects every knot; the south-east handle of the frame scales about the north-west corner, one step.
  await page.locator('#view').focus();
  await page.keyboard.press('Control+a');
  expect(await data(page, 'selected')).toBe('12');
  await shot(page, 'e2e-paths-select-all');
  const all = await paths(page);
  const depth2 = await undoDepth(page);
  const frame = await page.evaluate(() => {
    let x0 = Infinity;
    let y0 = Infinity;
    let x1 = -Infinity;
    let y1 = -Infinity;
    const doc = window.__hermite!.snapshot();
    for (const e of doc.splines) {
      if (e.name === 'segment') continue;
      for (const [x, y] of e.spline.points as [number, number][]) {
        x0 = Math.min(x0, x);
        y0 = Math.min(y0, y);
        x1 = Math.max(x1, x);
        y1 = Math.max(y1, y);
      }
    }
    return { x0, y0, x1, y1 };
  });
  const se = await toClient(page, frame.x1, frame.y1);
  // The handle sits 10 CSS pixels outside the knots' box.
  const grab = { x: se.x + 10, y: se.y + 10 };
  const nw = await toClient(page, frame.x0, frame.y0);
  const release = { x: grab.x + (se.x - nw.x), y: grab.y + (se.y - nw.y) };
  await drag(page, grab, release);
  expect(await undoDepth(page)).toBe(depth2 + 1);
  const scaled = await paths(page);
  const s0 = splinesOf(all[1]!.subpaths[0]!)[0]!;
  const s1 = splinesOf(scaled[1]!.subpaths[0]!)[0]!;
  // Twice the size about the north-west corner: the dot's centre goes from c to 2c − corner.
  const c0 = s0.bounds();
  const c1 = s1.bounds();
  const [ax, ay] = [frame.x0, frame.y0];
  const tol = 0.05; // the handle is grabbed 10 px outside the knots: the factor is off 2 by 10 px over the box, < 4 %
  expect(Math.abs(c1.min[0]! - (2 * c0.min[0]! - ax)) / (frame.x1 - frame.x0)).toBeLessThan(tol);
  expect(Math.abs(c1.min[1]! - (2 * c0.min[1]! - ay)) / (frame.y1 - frame.y0)).toBeLessThan(tol);
  // Esc clears the selection.
  await page.keyboard.press('Escape');
  expect(await data(page, 'selected')).toBe('0');
  await page.keyboard.press('Control+z');
  expect(await paths(page)).toEqual(all);

  // A bad import changes nothing.
  const snap = await snapshot(page);
  await openSVG(page, 'bad.svg', '<svg><path d="M 0 0 L"/></svg>');
  await expect.poll(() => page.isVisible('#error')).toBe(true);
  expect(await snapshot(page)).toEqual(snap);
  expectNoProblems(ep);
  await ep.close();
});

test('copy and paste a path through the clipboard; duplicate; cut', async () => {
  const ep = await openEditor(h, { permissions: ['clipboard-read', 'clipboard-write'] });
  const { page } = ep;
  await openSVG(page, 'icon.svg', ICON);
  await expect.poll(() => data(page, 'paths')).toBe('2');
  // A click on the ring's row selects its knots (the list shows the top of the drawing first).
  await page.click('#paths-list li[data-path="0"] .count');
  expect(await data(page, 'selected')).toBe('8');
  await page.locator('#view').focus();
  await page.keyboard.press('Control+c');
  const text = await page.evaluate(() => navigator.clipboard.readText());
  const ring = (await paths(page))[0]!;
  expect(text).toBe(ring.subpaths.join(' '));
  const depth = await undoDepth(page);
  await page.keyboard.press('Control+v');
  await expect.poll(() => data(page, 'paths')).toBe('3');
  expect(await undoDepth(page)).toBe(depth + 1);
  const pasted = (await paths(page))[2]!;
  expect(pasted.subpaths.length).toBe(2);
  // The editor's own copy pastes with every knot as it was, 10 units down and right.
  ring.subpaths.forEach((d, j) => {
    expect(maxDiff(splinesOf(d)[0]!, splinesOf(pasted.subpaths[j]!)[0]!, 10, 10)).toBeLessThan(1e-9);
  });
  expect(await data(page, 'selected')).toBe('8'); // the pasted knots are selected
  // Path data from elsewhere pastes as a new path too, and the undo takes it away again.
  await page.evaluate(() => navigator.clipboard.writeText('M 0 0 L 100 0 L 100 100 Z'));
  await page.keyboard.press('Control+v');
  await expect.poll(() => data(page, 'paths')).toBe('4');
  expect(splineOf(await snapshot(page)).closed).toBe(true);
  await page.keyboard.press('Control+z');
  expect(await data(page, 'paths')).toBe('3');
  // Duplicate (Ctrl+D) and cut (Edit menu).
  await page.keyboard.press('Control+d');
  await expect.poll(() => data(page, 'paths')).toBe('4');
  await page.click('#edit-button');
  await page.click('[data-edit="cut"]');
  // Cut writes the clipboard first (asynchronous), then deletes: wait for it rather than for a fixed time.
  await expect.poll(() => data(page, 'paths')).toBe('3');
  expectNoProblems(ep);
  await ep.close();
});

test('join two ends from the keyboard; split again from the Edit menu; reverse and straighten', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const two = `<svg xmlns="http://www.w3.org/2000/svg"><path d="M 100 100 C 150 50 200 50 250 100"/><path d="M 300 100 C 350 150 400 150 450 100"/></svg>`;
  await openSVG(page, 'two.svg', two);
  await expect.poll(() => data(page, 'paths')).toBe('2');
  const [p1, p2] = await paths(page);
  // Click the first path's end, Shift-click the second's start.
  await page.mouse.click(...xy(await toClient(page, 250, 100)));
  await page.keyboard.down('Shift');
  await page.mouse.click(...xy(await toClient(page, 300, 100)));
  await page.keyboard.up('Shift');
  expect(await data(page, 'selected')).toBe('2');
  await page.keyboard.press('j');
  expect(await data(page, 'paths')).toBe('1');
  const joined = await paths(page);
  expect(joined[0]!.subpaths.length).toBe(1);
  const s = splinesOf(joined[0]!.subpaths[0]!)[0]!;
  expect(s.pointCount).toBe(4);
  // The two curves are kept exactly, with a new segment between the ends.
  const a = splinesOf(p1!.subpaths[0]!)[0]!;
  const b = splinesOf(p2!.subpaths[0]!)[0]!;
  expect(Array.from(s.segment(0).toBezier())).toEqual(Array.from(a.segment(0).toBezier()));
  expect(Array.from(s.segment(2).toBezier())).toEqual(Array.from(b.segment(0).toBezier()));
  expect(await page.textContent('#status')).toBe('Joined two ends');
  // Split at the joined end knot (P1) from the Edit menu: two subpaths of the same path, the same curves.
  await page.mouse.click(...xy(await toClient(page, 250, 100)));
  await page.click('#edit-button');
  await page.click('[data-edit="split"]');
  const split = await paths(page);
  expect(split.length).toBe(1);
  expect(split[0]!.subpaths.length).toBe(2);
  expect(split[0]!.subpaths[0]).toBe(p1!.subpaths[0]);
  // Reverse (R) runs the active subpath backwards: the same curve.
  await page.locator('#view').focus();
  await page.keyboard.press('r');
  const rev = splinesOf((await paths(page))[0]!.subpaths[1]!)[0]!;
  expect(Array.from(rev.knotPoint(0))).toEqual([450, 100]);
  // L makes the segment that leaves the selected knot straight.
  await page.mouse.click(...xy(await toClient(page, 450, 100)));
  await page.keyboard.press('l');
  const line = splinesOf((await paths(page))[0]!.subpaths[1]!)[0]!
    .segment(0)
    .toBezier();
  // Control points on the chord from (450, 100) to (300, 100).
  expect([line[1], line[3], line[5]]).toEqual([100, 100, 100]);
  // Undo steps back through each, to the two paths as imported.
  for (let i = 0; i < 4; i++) await page.keyboard.press('Control+z');
  expect(await paths(page)).toEqual([p1, p2]);
  expectNoProblems(ep);
  await ep.close();
});

test('export SVG reads back as the same paths, named after the edited title; a screenshot of the compound icon', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await openSVG(page, 'icon.svg', ICON);
  await expect.poll(() => data(page, 'paths')).toBe('2');
  await page.fill('#doc-title', 'Ring and dot');
  await page.press('#doc-title', 'Enter');
  expect(await data(page, 'title')).toBe('Ring and dot');
  // Hide the dot: hidden paths are exported too, marked hidden.
  await page.uncheck('#paths-list li[data-path="1"] input[type="checkbox"]');
  const waiting = page.waitForEvent('download');
  await page.click('#export-button');
  await page.click('#export-svg');
  const d = await waiting;
  expect(d.suggestedFilename()).toBe('ring-and-dot.svg');
  const svg = (await readFile(await d.path())).toString('utf8');
  expect(svg).toContain('<title>Ring and dot</title>');
  const back = parseSVG(svg);
  const ours = await paths(page);
  expect(back.paths.length).toBe(ours.length);
  back.paths.forEach((p, i) => {
    expect(p.fillRule).toBe(ours[i]!.fillRule);
    expect(p.subpaths.map((s) => s.toSVGPath())).toEqual(ours[i]!.subpaths);
  });
  expect(svg).toContain('visibility="hidden"');
  // The file opens again as the same paths.
  await page.check('#paths-list li[data-path="1"] input[type="checkbox"]');
  const shown = await paths(page);
  await openSVG(page, 'ring-and-dot.svg', svg);
  await expect.poll(async () => (await paths(page)).map((p) => p.subpaths)).toEqual(shown.map((p) => p.subpaths));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
  await page.screenshot({ path: '/tmp/hermite-compound.png' });
  await shot(page, 'e2e-paths-export');
  expectNoProblems(ep);
  await ep.close();
});

test('the pen continues a selected first knot, and Shift starts a new subpath in the same path', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await openSVG(
    page,
    'line.svg',
    '<svg xmlns="http://www.w3.org/2000/svg"><path d="M 100 100 L 200 100 L 300 150"/></svg>',
  );
  await expect.poll(() => data(page, 'total-knots')).toBe('3');
  // (The view frames the line: every click below is on the canvas, away from the knots.)
  // Select the first knot, take the pen, click: the subpath continues from that end (reversed, the same curve).
  await page.mouse.click(...xy(await toClient(page, 100, 100)));
  await page.keyboard.press('p');
  await page.mouse.click(...xy(await toClient(page, 150, 145)));
  const one = splinesOf((await paths(page))[0]!.subpaths[0]!)[0]!;
  expect(one.pointCount).toBe(4);
  expect(Array.from(one.knotPoint(2))).toEqual([100, 100]);
  const end = await toWorld(page, ...xy(await toClient(page, 150, 145)));
  expect(one.knotPoint(3)[0]).toBeCloseTo(end.x, 3);
  // Finish, then Shift-click with the pen: a new subpath of the same path, drawn on by the next clicks.
  await page.keyboard.press('Enter');
  await page.keyboard.press('p');
  await page.keyboard.down('Shift');
  await page.mouse.click(...xy(await toClient(page, 120, 130)));
  await page.keyboard.up('Shift');
  await page.mouse.click(...xy(await toClient(page, 250, 110)));
  const now = await paths(page);
  expect(now.length).toBe(1);
  expect(now[0]!.subpaths.length).toBe(2);
  expect(await data(page, 'active')).toBe('0.1');
  expect(await data(page, 'knots')).toBe('2');
  // Each pen click is one undo step (the new subpath with its first knot is one).
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  expect((await paths(page))[0]!.subpaths.length).toBe(1);
  expectNoProblems(ep);
  await ep.close();
});

const xy = (p: { x: number; y: number }): [number, number] => [p.x, p.y];
