/**
 * Spline mode in Chromium: the pen tool, dragging, double-click insertion, a continuity switch, TCB sliders,
 * undo and redo, a keyboard-only edit, and touch and pen drags through the DevTools protocol.
 */
import type { HermiteSpline } from 'hermite';
import { expect, test } from 'vitest';
import { SHORTCUTS } from '../editor/interact/keyboard.ts';
import { GRAPH_SHORTCUTS } from '../editor/panels/graph-keys.ts';
import {
  drag,
  drawnPath,
  expectNoProblems,
  knotClient,
  knotStateOf,
  openEditor,
  POINTER,
  shot,
  snapshot,
  splineOf,
  toClient,
  toWorld,
  useHarness,
} from './editor.ts';

const h = useHarness();

const knotPoints = (s: HermiteSpline) => Array.from({ length: s.pointCount }, (_, i) => Array.from(s.knotPoint(i)));
const segments = (s: HermiteSpline) => Array.from({ length: s.segmentCount }, (_, i) => Array.from(s.segmentBezier(i)));

test('the pen tool: click adds knots, drag pulls out tangents, Shift snaps to 15°, Backspace and Enter', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#new');
  await expect.poll(() => page.getAttribute('#editor', 'data-tool')).toBe('pen');
  expect(await page.getAttribute('#editor', 'data-knots')).toBe('0');
  const box = (await page.locator('#view').boundingBox())!;
  const at = (fx: number, fy: number) => ({ x: box.x + fx * box.width, y: box.y + fy * box.height });
  const clicks = [at(0.15, 0.7), at(0.35, 0.3), at(0.55, 0.65)];
  for (const c of clicks) await page.mouse.click(c.x, c.y);
  expect(await page.getAttribute('#editor', 'data-knots')).toBe('3');
  // A fourth knot by click-drag: its out handle follows the pointer, the in handle mirrors it (C1).
  const d0 = at(0.75, 0.35);
  const d1 = { x: d0.x + 90, y: d0.y - 40 };
  await drag(page, d0, d1);
  expect(await page.getAttribute('#editor', 'data-knots')).toBe('4');
  // Backspace removes the last knot while drawing; draw it again, with Shift: the angle snaps to 15° steps.
  await page.keyboard.press('Backspace');
  expect(await page.getAttribute('#editor', 'data-knots')).toBe('3');
  await page.mouse.move(d0.x, d0.y);
  await page.mouse.down();
  await page.keyboard.down('Shift'); // after the press: Shift then constrains the tangent, not the knot
  await page.mouse.move(d1.x, d1.y, { steps: 8 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await page.keyboard.press('Enter');
  expect(await page.getAttribute('#editor', 'data-tool')).toBe('select');

  const doc = await snapshot(page);
  const s = splineOf(doc);
  expect(s.pointCount).toBe(4);
  const expected = await Promise.all([...clicks, d0].map((c) => toWorld(page, c.x, c.y)));
  knotPoints(s).forEach((p, i) => {
    expect(p[0]).toBeCloseTo(expected[i]!.x, POINTER);
    expect(p[1]).toBeCloseTo(expected[i]!.y, POINTER);
  });
  expect(knotStateOf(doc).modes).toBe('aaac');
  // The last knot's tangent: R = 3·(tip − P) along the drag, turned to the nearest 15° (atan2(−40, 90) ≈ −24° → −30°).
  const u = s.knots;
  const r = Array.from(s.inTangent(3), (t) => t * (u[3]! - u[2]!));
  const angle = (Math.atan2(r[1]!, r[0]!) * 180) / Math.PI;
  expect(angle).toBeCloseTo(-30, 9);
  const w0 = expected[3]!;
  const w1 = await toWorld(page, d1.x, d1.y);
  expect(Math.hypot(r[0]!, r[1]!)).toBeCloseTo(3 * Math.hypot(w1.x - w0.x, w1.y - w0.y), 6);
  // Undo takes back the whole last knot (add + pull) in one step.
  await page.keyboard.press('Control+z');
  expect(await page.getAttribute('#editor', 'data-knots')).toBe('3');
  await page.keyboard.press('Control+y');
  expect(await page.getAttribute('#editor', 'data-knots')).toBe('4');
  await shot(page, 'e2e-pen');
  expectNoProblems(ep);
  await ep.close();
});

test('a continuity switch from G0 to C1 is the library’s withContinuity, and Delete removes a knot', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const before = splineOf(await snapshot(page));
  const corner = 6;
  expect(before.continuityAt(corner)).toBe('G0');
  const c = await knotClient(page, corner);
  await page.mouse.click(c.x, c.y);
  expect(await page.getAttribute('#editor', 'data-selection')).toBe(`knot:${corner}`);
  expect(await page.textContent('#knot-class')).toBe('library: G0');
  expect(await page.getAttribute('#knot-mode button[data-mode="G0"]', 'aria-pressed')).toBe('true');
  await page.click('#knot-mode button[data-mode="C1"]');
  await expect.poll(() => page.textContent('#knot-class')).toMatch(/library: C[12]/);
  const after = splineOf(await snapshot(page));
  expect(after.toSVGPath()).toBe(before.withContinuity(corner, 'C1').toSVGPath());
  expect(Array.from(after.inTangent(corner))).toEqual(Array.from(after.outTangent(corner)));
  expect(await drawnPath(page)).toBe(after.toSVGPath());
  await shot(page, 'e2e-continuity');
  // Delete removes the selected knot; undo restores it.
  await page.locator('#view').focus();
  await page.keyboard.press('Delete');
  expect(splineOf(await snapshot(page)).pointCount).toBe(before.pointCount - 1);
  await page.keyboard.press('Control+z');
  expect(splineOf(await snapshot(page)).toSVGPath()).toBe(after.toSVGPath());
  expectNoProblems(ep);
  await ep.close();
});

test('TCB sliders change only the two segments that meet at the knot', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.selectOption('#rule', 'kochanek-bartels');
  await expect.poll(async () => (await snapshot(page)).splines[0]!.interpolation?.method).toBe('kochanek-bartels');
  const c = await knotClient(page, 3);
  await page.mouse.click(c.x, c.y);
  expect(await page.isDisabled('#knot-tension')).toBe(false);
  let prev = segments(splineOf(await snapshot(page)));
  for (const [id, value] of [
    ['#knot-tension', '0.6'],
    ['#knot-continuity', '-0.5'],
    ['#knot-bias', '0.4'],
  ] as const) {
    await page.fill(id, value);
    await page.locator(id).dispatchEvent('input');
    await page.locator(id).dispatchEvent('change');
    const next = segments(splineOf(await snapshot(page)));
    const changed = next.map((seg, i) => seg.some((v, k) => v !== prev[i]![k]));
    expect(changed, id).toEqual(next.map((_, i) => i === 2 || i === 3));
    prev = next;
  }
  const doc = await snapshot(page);
  const rec = doc.splines[0]!.interpolation!;
  expect((rec.tension as number[])[3]).toBe(0.6);
  expect((rec.continuity as number[])[3]).toBe(-0.5);
  expect((rec.bias as number[])[3]).toBe(0.4);
  // With continuity ≠ 0 the library measures a corner (in ≠ out).
  expect(splineOf(doc).continuityAt(3)).toBe('G0');
  await shot(page, 'e2e-tcb');
  expectNoProblems(ep);
  await ep.close();
});

test('double-click inserts a knot at the exact nearest point; undo and redo; one drag is one step', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const s0 = splineOf(await snapshot(page));
  // Double-click near the middle of segment 1.
  const p = s0.point((s0.knots[1]! + s0.knots[2]!) / 2);
  const c = await toClient(page, p[0]! + 2, p[1]! + 2);
  const w = await toWorld(page, c.x, c.y);
  const nearest = s0.nearest([w.x, w.y]);
  await page.mouse.dblclick(c.x, c.y);
  await expect.poll(() => page.getAttribute('#editor', 'data-knots')).toBe(String(s0.pointCount + 1));
  const s1 = splineOf(await snapshot(page));
  const k = s1.knotPoint(2);
  expect(k[0]).toBeCloseTo(nearest.point[0]!, POINTER);
  expect(k[1]).toBeCloseTo(nearest.point[1]!, POINTER);
  // The shape is kept: every point of each curve lies on the other.
  for (let j = 0; j <= 200; j++) {
    expect(s0.distance(s1.point((j / 200) * s1.domain[1]))).toBeLessThan(1e-6);
    expect(s1.distance(s0.point((j / 200) * s0.domain[1]))).toBeLessThan(1e-6);
  }
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('knot:2');
  const inserted = await snapshot(page);

  // One drag, many moves, one undo step.
  const depth = Number(await page.getAttribute('#editor', 'data-undo-depth'));
  const from = await knotClient(page, 4);
  await drag(page, from, { x: from.x - 60, y: from.y + 90 }, 12);
  expect(Number(await page.getAttribute('#editor', 'data-undo-depth'))).toBe(depth + 1);
  const dragged = await snapshot(page);
  expect(splineOf(dragged).toSVGPath()).not.toBe(splineOf(inserted).toSVGPath());
  await page.keyboard.press('Control+z');
  expect(splineOf(await snapshot(page)).toSVGPath()).toBe(splineOf(inserted).toSVGPath());
  await page.keyboard.press('Control+Shift+z');
  expect((await snapshot(page)).splines).toEqual(dragged.splines);
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  expect(splineOf(await snapshot(page)).toSVGPath()).toBe(s0.toSVGPath());
  await page.keyboard.press('Control+y');
  await page.keyboard.press('Control+y');
  expect((await snapshot(page)).splines).toEqual(dragged.splines);
  // The toolbar buttons say what they would undo.
  expect(await page.getAttribute('#undo', 'title')).toBe('Undo: Moved P4 (Ctrl+Z)');
  await page.click('#undo');
  expect(splineOf(await snapshot(page)).toSVGPath()).toBe(splineOf(inserted).toSVGPath());
  await shot(page, 'e2e-insert-undo');
  expectNoProblems(ep);
  await ep.close();
});

test('a keyboard-only edit: Tab to a knot, arrows nudge by 1 and 10, B breaks it, a field sets x', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  // Tab from the page start until the canvas has focus.
  for (let i = 0; i < 40 && !(await page.evaluate(() => document.activeElement?.id === 'view')); i++)
    await page.keyboard.press('Tab');
  expect(await page.evaluate(() => document.activeElement?.id)).toBe('view');
  const s0 = splineOf(await snapshot(page));
  // P0 (no in handle), P0's out handle, then P1.
  await page.keyboard.press('Tab');
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('knot:0');
  await page.keyboard.press('Tab');
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('out:0');
  await page.keyboard.press('Tab');
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('knot:1');
  await page.keyboard.press('Shift+Tab');
  await page.keyboard.press('Tab');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowDown');
  await page.keyboard.press('Shift+ArrowDown');
  const s1 = splineOf(await snapshot(page));
  expect(Array.from(s1.knotPoint(1))).toEqual([s0.knotPoint(1)[0]! + 1, s0.knotPoint(1)[1]! + 20]);
  await expect.poll(() => page.textContent('#status')).toContain('Moved P1');
  // B makes it a broken (G0) knot; Tab to its out handle and nudge it: only that handle moves.
  await page.keyboard.press('b');
  await page.keyboard.press('Tab'); // in:1
  await page.keyboard.press('Tab'); // out:1
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('out:1');
  const inBefore = Array.from(splineOf(await snapshot(page)).inTangent(1));
  await page.keyboard.press('Shift+ArrowUp');
  const s2 = splineOf(await snapshot(page));
  expect(Array.from(s2.inTangent(1))).toEqual(inBefore);
  expect(s2.continuityAt(1)).toBe('G0');
  // A numeric field, by keyboard: type a value and press Enter.
  await page.focus('#knot-x');
  await page.keyboard.press('Control+a');
  await page.keyboard.type('300');
  await page.keyboard.press('Enter');
  await expect.poll(async () => splineOf(await snapshot(page)).knotPoint(1)[0]).toBe(300);
  await shot(page, 'e2e-keyboard');
  // Escape leaves the field; Ctrl+Z undoes the typed value; the status line is aria-live.
  await page.keyboard.press('Escape');
  await page.keyboard.press('Control+z');
  expect(splineOf(await snapshot(page)).knotPoint(1)[0]).toBe(s0.knotPoint(1)[0]! + 1);
  expect(await page.getAttribute('#status', 'aria-live')).toBe('polite');
  // ? lists the shortcuts; Esc closes the dialog (the editor's own keys stay out of its way).
  await page.keyboard.press('?');
  expect(await page.isVisible('#help-dialog')).toBe(true);
  expect(await page.locator('#shortcuts tr').count()).toBe(SHORTCUTS.length + GRAPH_SHORTCUTS.length);
  await page.keyboard.press('Escape');
  expect(await page.isVisible('#help-dialog')).toBe(false);
  expectNoProblems(ep);
  await ep.close();
});

test('touch and pen drags through the DevTools protocol move knots, one undo step each', async () => {
  const ep = await openEditor(h, { hasTouch: true });
  const { page } = ep;
  expect(await page.$eval('#view', (c) => getComputedStyle(c).touchAction)).toBe('none');
  await page.evaluate(() => {
    const seen: string[] = [];
    (window as unknown as { seen: string[] }).seen = seen;
    document.querySelector('#view')!.addEventListener('pointerdown', (e) => seen.push((e as PointerEvent).pointerType));
  });
  const cdp = await page.context().newCDPSession(page);
  const s0 = splineOf(await snapshot(page));

  // Touch: drag P2 by (−50, 60).
  const a = await knotClient(page, 2);
  const wa = await toWorld(page, a.x, a.y);
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
  await touch('touchStart', a.x, a.y);
  for (let j = 1; j <= 8; j++) await touch('touchMove', a.x - (50 * j) / 8, a.y + (60 * j) / 8);
  await touch('touchEnd', 0, 0);
  const wb = await toWorld(page, a.x - 50, a.y + 60);
  const s1 = splineOf(await snapshot(page));
  expect(s1.knotPoint(2)[0]).toBeCloseTo(s0.knotPoint(2)[0]! + wb.x - wa.x, POINTER);
  expect(s1.knotPoint(2)[1]).toBeCloseTo(s0.knotPoint(2)[1]! + wb.y - wa.y, POINTER);

  // Pen: drag P5 by (70, −40).
  const b = await knotClient(page, 5);
  const wc = await toWorld(page, b.x, b.y);
  const pen = (type: 'mouseMoved' | 'mousePressed' | 'mouseReleased', x: number, y: number, buttons: number) =>
    cdp.send('Input.dispatchMouseEvent', { type, x, y, button: 'left', buttons, clickCount: 1, pointerType: 'pen' });
  await pen('mouseMoved', b.x, b.y, 0);
  await pen('mousePressed', b.x, b.y, 1);
  for (let j = 1; j <= 8; j++) await pen('mouseMoved', b.x + (70 * j) / 8, b.y - (40 * j) / 8, 1);
  await pen('mouseReleased', b.x + 70, b.y - 40, 0);
  const wd = await toWorld(page, b.x + 70, b.y - 40);
  const s2 = splineOf(await snapshot(page));
  expect(s2.knotPoint(5)[0]).toBeCloseTo(s0.knotPoint(5)[0]! + wd.x - wc.x, POINTER);
  expect(s2.knotPoint(5)[1]).toBeCloseTo(s0.knotPoint(5)[1]! + wd.y - wc.y, POINTER);
  expect(await page.evaluate(() => (window as unknown as { seen: string[] }).seen)).toEqual(['touch', 'pen']);
  await shot(page, 'e2e-touch-pen');
  await page.keyboard.press('Control+z');
  expect(knotPoints(splineOf(await snapshot(page)))).toEqual(knotPoints(s1));
  await page.keyboard.press('Control+z');
  expect(knotPoints(splineOf(await snapshot(page)))).toEqual(knotPoints(s0));
  expectNoProblems(ep);
  await ep.close();
});
