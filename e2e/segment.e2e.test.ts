/**
 * Segment mode, the TechNote demo, in Chromium: dragging P0 and R1, the weight slider, the blending plot and its t
 * cursor, and the Hermite ⇄ Bézier switch — each checked against what the library predicts.
 */
import { BEZIER, blend, HERMITE, HermiteSegment, HermiteSpline } from 'hermite';
import { expect, test } from 'vitest';
import {
  canvasHash,
  drag,
  drawnPath,
  expectNoProblems,
  metaOf,
  openEditor,
  shot,
  snapshot,
  splineOf,
  toClient,
  toWorld,
  useHarness,
} from './editor.ts';

const h = useHarness();

type V = [number, number];

/** P0, P1, R0, R1 and w of the snapshot's segment entry. */
async function segment(page: import('playwright-core').Page) {
  const doc = await snapshot(page);
  const s = splineOf(doc, 'segment');
  const v = (a: Float64Array): V => [a[0]!, a[1]!];
  const weight = metaOf(doc, 'segment').weight as number;
  const scale = metaOf(doc, 'segment').handleScale as number;
  return { p0: v(s.knotPoint(0)), p1: v(s.knotPoint(1)), r0: v(s.outTangent(0)), r1: v(s.inTangent(1)), weight, scale };
}

/** The path the library predicts for a weighted segment: its exact Bézier, as toSVGPath writes it. */
function predicted(g: { p0: V; p1: V; r0: V; r1: V; weight: number }): string {
  const w = g.weight;
  const seg = new HermiteSegment({ p0: g.p0, p1: g.p1, r0: g.r0, r1: g.r1, weight: w });
  const b = seg.toBezier();
  const fromSegment = HermiteSpline.interpolate([g.p0, g.p1], {
    method: 'catmull-rom',
    ends: [
      [w * g.r0[0], w * g.r0[1]],
      [w * g.r1[0], w * g.r1[1]],
    ],
  });
  const expected = new HermiteSpline({
    points: [g.p0, g.p1],
    tangents: [
      [w * g.r0[0], w * g.r0[1]],
      [w * g.r1[0], w * g.r1[1]],
    ],
  }).toSVGPath();
  // Both routes agree with the segment's own Bézier points.
  expect(Array.from(fromSegment.segmentBezier(0))).toEqual(Array.from(b));
  return expected;
}

const near = (a: V, b: V, tol = 1e-9) => {
  expect(Math.abs(a[0] - b[0])).toBeLessThan(tol * Math.max(1, Math.abs(b[0])));
  expect(Math.abs(a[1] - b[1])).toBeLessThan(tol * Math.max(1, Math.abs(b[1])));
};

test('dragging P0 and dragging R1 change the path as the library predicts', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-segment');
  await expect.poll(() => page.getAttribute('#editor', 'data-mode')).toBe('segment');
  const g0 = await segment(page);
  expect(await drawnPath(page)).toBe(predicted(g0));
  const before = await canvasHash(page, '#scene');

  // P0: press on it, drag 80 px right and 50 px down.
  const a = await toClient(page, ...g0.p0);
  const b = { x: a.x + 80, y: a.y + 50 };
  const wa = await toWorld(page, a.x, a.y);
  const wb = await toWorld(page, b.x, b.y);
  await drag(page, a, b);
  const g1 = await segment(page);
  near(g1.p0, [g0.p0[0] + wb.x - wa.x, g0.p0[1] + wb.y - wa.y]);
  expect(g1.r0).toEqual(g0.r0);
  expect(g1.r1).toEqual(g0.r1);
  expect(g1.p1).toEqual(g0.p1);
  expect(await drawnPath(page)).toBe(predicted(g1));
  expect(await canvasHash(page, '#scene')).not.toBe(before);
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('p0');

  // R1: its arrow tip is P1 + scale·R1; dragging it by d changes R1 by d/scale.
  const tip = await toClient(page, g1.p1[0] + g1.scale * g1.r1[0], g1.p1[1] + g1.scale * g1.r1[1]);
  const to = { x: tip.x - 120, y: tip.y + 40 };
  const wt = await toWorld(page, tip.x, tip.y);
  const wto = await toWorld(page, to.x, to.y);
  await drag(page, tip, to);
  const g2 = await segment(page);
  near(g2.r1, [g1.r1[0] + (wto.x - wt.x) / g1.scale, g1.r1[1] + (wto.y - wt.y) / g1.scale], 1e-8);
  expect(g2.p0).toEqual(g1.p0);
  expect(g2.r0).toEqual(g1.r0);
  expect(await drawnPath(page)).toBe(predicted(g2));
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('r1');
  await expect.poll(() => page.textContent('#status')).toMatch(/^R1 = /);

  // Each drag was one undo step.
  await page.keyboard.press('Control+z');
  expect(await segment(page)).toEqual(g1);
  await page.keyboard.press('Control+z');
  expect(await segment(page)).toEqual(g0);
  await page.keyboard.press('Control+Shift+z');
  await page.keyboard.press('Control+Shift+z');
  expect(await segment(page)).toEqual(g2);
  await shot(page, 'e2e-segment-drag');
  expectNoProblems(ep);
  await ep.close();
});

test('the weight slider changes the curve as the library predicts, in one undo step', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-segment');
  const g0 = await segment(page);
  expect(g0.weight).toBe(1);
  // A keyboard gesture on the slider: 30 steps of 0.05.
  await page.focus('#weight');
  for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await segment(page)).weight).toBe(2.5);
  const g1 = await segment(page);
  expect(await page.inputValue('#weight')).toBe('2.5');
  expect(await page.textContent('#weight-value')).toBe('2.50');
  expect(await drawnPath(page)).toBe(predicted(g1));
  // The same as the TechNote's formula at a few t: P(t) = b1·P0 + b2·P1 + w·(b3·R0 + b4·R1).
  const seg = new HermiteSegment({ p0: g1.p0, p1: g1.p1, r0: g1.r0, r1: g1.r1, weight: g1.weight });
  const drawn = HermiteSpline.fromJSON({
    format: 'hermite-spline',
    version: 1,
    dimension: 2,
    points: [g1.p0, g1.p1],
    tangents: [
      [2.5 * g1.r0[0], 2.5 * g1.r0[1]],
      [2.5 * g1.r1[0], 2.5 * g1.r1[1]],
    ],
  });
  for (const t of [0.1, 0.5, 0.9]) {
    const b = blend(HERMITE, t);
    const x = b[0]! * g1.p0[0] + b[1]! * g1.p1[0] + 2.5 * (b[2]! * g1.r0[0] + b[3]! * g1.r1[0]);
    expect(seg.point(t)[0]).toBeCloseTo(x, 9);
    expect(drawn.point(t)[0]).toBeCloseTo(x, 9);
  }
  await shot(page, 'e2e-segment-weight');
  // Mouse drag on the slider is one step too.
  const box = (await page.locator('#weight').boundingBox())!;
  await drag(
    page,
    { x: box.x + box.width * 0.74, y: box.y + box.height / 2 },
    { x: box.x + 4, y: box.y + box.height / 2 },
  );
  expect((await segment(page)).weight).toBe(1);
  await page.keyboard.press('Escape');
  await page.locator('#view').focus();
  await page.keyboard.press('Control+z');
  expect((await segment(page)).weight).toBe(2.5);
  expectNoProblems(ep);
  await ep.close();
});

test('the blending plot follows the pointer’s nearest point on the curve', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-segment');
  const g = await segment(page);
  const curve = new HermiteSpline({ points: [g.p0, g.p1], tangents: [g.r0, g.r1] });
  const hashes: number[] = [];
  for (const t of [0.2, 0.75]) {
    const p = curve.point(t);
    const c = await toClient(page, p[0]! + 6, p[1]! - 20);
    await page.mouse.move(c.x, c.y);
    const w = await toWorld(page, c.x, c.y);
    const expected = curve.nearest([w.x, w.y]).u;
    await expect.poll(async () => Number(await page.getAttribute('#plot', 'data-t'))).toBeCloseTo(expected, 6);
    const shown = (await page.getAttribute('#plot', 'data-blend'))!.split(',').map(Number);
    const b = blend(HERMITE, expected);
    shown.forEach((v, j) => {
      expect(v).toBeCloseTo(b[j]!, 6);
    });
    expect(await page.textContent('#plot-point')).toContain(`t = ${expected.toFixed(3)}`);
    hashes.push(await canvasHash(page, '#plot'));
    if (t === 0.2) await shot(page, 'e2e-segment-plot');
  }
  expect(hashes[0]).not.toBe(hashes[1]);
  // The legend lists b1…b4 with their values at the cursor; with w ≠ 1 the weighted ones appear.
  expect(await page.locator('#plot-legend li').count()).toBe(4);
  await page.fill('#weight', '2');
  await page.locator('#weight').dispatchEvent('input');
  await expect.poll(() => page.locator('#plot-legend li').count()).toBe(6);
  expect(await page.locator('#plot-legend').textContent()).toContain('w·b3');
  expectNoProblems(ep);
  await ep.close();
});

test('the Hermite ⇄ Bézier switch shows the equivalent control points, the matrix and G, and B1 drags R0', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-segment');
  expect(await page.textContent('#matrix caption')).toBe('M = HERMITE');
  const cells = async () =>
    (await page.locator('#matrix td').allTextContents()).map((t) => Number(t.replace('−', '-')));
  expect(await cells()).toEqual(Array.from(HERMITE));
  const g = await segment(page);
  expect(await page.inputValue('#seg-r0-y')).toBe(String(g.r0[1]));

  await page.click('#basis button[data-basis="bezier"]');
  await expect.poll(() => page.textContent('#matrix caption')).toBe('M = BEZIER');
  expect(await cells()).toEqual(Array.from(BEZIER));
  // With w = 2 the Bézier points part from the arrow tips (at w = 1 and scale ⅓ they coincide).
  await page.fill('#weight', '2');
  await page.locator('#weight').dispatchEvent('input');
  await expect.poll(async () => (await segment(page)).weight).toBe(2);
  const b = new HermiteSegment({ p0: g.p0, p1: g.p1, r0: g.r0, r1: g.r1, weight: 2 }).toBezier();
  const rows = await page
    .locator('#geometry input')
    .evaluateAll((inputs) => inputs.map((i) => Number((i as HTMLInputElement).value)));
  rows.forEach((v, j) => {
    expect(v).toBeCloseTo(b[j]!, 3);
  });
  await shot(page, 'e2e-segment-bezier');

  // Frame everything (F), then drag B1 by (30, 30) px: R0 = 3·(B1 − P0)/w.
  await page.locator('#view').focus();
  await page.keyboard.press('f');
  const from = await toClient(page, b[2]!, b[3]!);
  const to = { x: from.x + 30, y: from.y + 30 };
  const w0 = await toWorld(page, from.x, from.y);
  const w1 = await toWorld(page, to.x, to.y);
  await drag(page, from, to);
  const g1 = await segment(page);
  near(g1.r0, [(3 * (b[2]! + w1.x - w0.x - g.p0[0])) / 2, (3 * (b[3]! + w1.y - w0.y - g.p0[1])) / 2], 1e-8);
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('b1');
  expect(await drawnPath(page)).toBe(predicted(g1));
  // Numeric entry of R1 (Enter commits, one undo step).
  await page.click('#basis button[data-basis="hermite"]');
  await page.fill('#seg-r1-x', '100');
  await page.press('#seg-r1-x', 'Enter');
  await expect.poll(async () => (await segment(page)).r1[0]).toBe(100);
  expectNoProblems(ep);
  await ep.close();
});
