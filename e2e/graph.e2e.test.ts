/**
 * Graph mode in Chromium: drag a key (one undo step) and check the curve the library predicts; box select and
 * Shift-click; tangent modes from the keyboard and the menu; handle dragging (free, broken, weighted); zoom about
 * the pointer and pan; the keyboard (Tab, arrows, Delete) without swallowing the global shortcuts; the three
 * channels driving the preview; reload; the glTF and CSS exports; screenshots.
 */
import { type HermiteDocumentJSON, importGLTF } from 'hermite';
import type { Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { readAnimationJSON } from '../editor/model/animation-meta.ts';
import { buildTrack, easingTrack, keyHandles } from '../editor/model/track.ts';
import type { Animation, Channel } from '../editor/model/types.ts';
import { drag, expectNoProblems, openEditor, shot, snapshot, useHarness, waitSaved } from './editor.ts';

const h = useHarness();

/** The animation of a snapshot (the document extension `editor.animation`). */
function animationOf(doc: HermiteDocumentJSON): Animation {
  return readAnimationJSON(doc.extensions?.['editor.animation'], 'extensions["editor.animation"]');
}

async function anim(page: Page): Promise<Animation> {
  return animationOf(await snapshot(page));
}

async function attr(page: Page, name: string): Promise<string> {
  return (await page.getAttribute('#editor', `data-${name}`)) ?? '';
}

/** Client coordinates of the graph point (t, v), from the window the page reports. */
async function graphPoint(page: Page, t: number, v: number): Promise<{ x: number; y: number }> {
  const box = (await page.locator('#graph').boundingBox())!;
  const [t0, t1, v0, v1] = (await attr(page, 'graph-window')).split(',').map(Number) as [
    number,
    number,
    number,
    number,
  ];
  return { x: box.x + ((t - t0) / (t1 - t0)) * box.width, y: box.y + box.height - ((v - v0) / (v1 - v0)) * box.height };
}

async function keyPoint(page: Page, channel: Channel, i: number) {
  const k = (await anim(page))[channel][i]!;
  return graphPoint(page, k.t, k.v);
}

const depth = async (page: Page) => Number(await attr(page, 'undo-depth'));

test('Graph mode: drag a key, undo it, set a mode, play, export glTF, screenshot', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-graph');
  expect(await attr(page, 'mode')).toBe('graph');
  expect(await page.isVisible('#graph')).toBe(true);
  expect(await page.isVisible('#preview')).toBe(true);
  expect(await page.isVisible('#overlays-group')).toBe(false);
  const before = (await anim(page)).progress;
  expect(before.length).toBe(5);
  const i = 2;
  const k = before[i]!;
  const d0 = await depth(page);
  await drag(page, await graphPoint(page, k.t, k.v), await graphPoint(page, k.t + 0.1, k.v + 0.3));
  const after = (await anim(page)).progress;
  // One pixel of the ~930 px graph is ≈ 0.0026 s and ≈ 0.0019 in value: 2 decimals is within a pixel.
  expect(after[i]!.t).toBeCloseTo(k.t + 0.1, 2);
  expect(after[i]!.v).toBeCloseTo(k.v + 0.3, 2);
  expect(await depth(page)).toBe(d0 + 1);
  expect(await attr(page, 'key-selection')).toBe(String(i));
  // The curve changed as the library predicts: the snapshot's keys build the track that is drawn.
  expect(buildTrack(after)!.value(k.t)[0]).not.toBeCloseTo(buildTrack(before)!.value(k.t)[0]!, 3);
  expect(buildTrack(after)!.value(after[i]!.t)[0]).toBeCloseTo(after[i]!.v, 12);
  expect(await page.inputValue('#key-v')).toBe(String(Number(after[i]!.v.toFixed(4))));
  await page.click('#undo');
  expect((await anim(page)).progress).toEqual(before);
  // The tangent mode from the menu.
  const p = await keyPoint(page, 'progress', i);
  await page.mouse.click(p.x, p.y);
  await page.selectOption('#key-mode', 'linear');
  expect((await anim(page)).progress[i]!.mode).toBe('linear');
  // Play: the play head moves, and the preview follows the channels at the play head's time.
  expect(await attr(page, 'play-time')).toBe('0.0000');
  await page.click('#graph-play');
  await expect.poll(async () => Number(await attr(page, 'play-time'))).toBeGreaterThan(0.3);
  await page.click('#graph-play');
  expect(await attr(page, 'playing')).toBe('false');
  const time = Number(await attr(page, 'play-time'));
  const a = await anim(page);
  const progress = Math.max(0, Math.min(1, buildTrack(a.progress)!.valueScalar(time)));
  // The page reports 4 decimals of time and 6 of the pose: 1e-3 covers the rounding of time times the slopes (< 2).
  expect(Math.abs(Number(await attr(page, 'preview-value')) - progress)).toBeLessThan(1e-3);
  expect(Math.abs(Number(await attr(page, 'preview-scale')) - buildTrack(a.scale)!.valueScalar(time))).toBeLessThan(
    1e-3,
  );
  await shot(page, 'e2e-graph');
  // Export the preview as a glTF animation: translation, rotation and scale of the node "preview".
  await page.click('#export-button');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-track-glb')]);
  expect(download.suggestedFilename()).toMatch(/\.animation\.glb$/);
  const chunks: Buffer[] = [];
  for await (const c of await download.createReadStream()) chunks.push(c as Buffer);
  const clip = importGLTF(new Uint8Array(Buffer.concat(chunks)));
  expect([...clip.tracks.keys()].sort()).toEqual(['preview/rotation', 'preview/scale', 'preview/translation']);
  expectNoProblems(ep);
  await ep.close();
});

test('box select, Shift-click, tangent modes by key, group drag, and undo restores the selection', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-graph');
  const keys = (await anim(page)).progress;
  // A box around keys 1–3 (from above-left of key 1 to below-right of key 3).
  const k1 = await graphPoint(page, keys[1]!.t - 0.05, 1.05);
  const k3 = await graphPoint(page, keys[3]!.t + 0.05, -0.05);
  await drag(page, k1, k3);
  expect(await attr(page, 'key-selection')).toBe('1,2,3');
  expect(await page.textContent('#key-summary')).toBe('3 keys selected');
  const k4 = await keyPoint(page, 'progress', 4);
  await page.keyboard.down('Shift');
  await page.mouse.click(k4.x, k4.y);
  await page.keyboard.up('Shift');
  expect(await attr(page, 'key-selection')).toBe('1,2,3,4');
  // 5 = flat (the menu lists the shortcut digits).
  await page.keyboard.press('5');
  expect((await anim(page)).progress.map((k) => k.mode)).toEqual(['auto-clamped', 'flat', 'flat', 'flat', 'flat']);
  // Drag the group by key 2: every selected key moves by the same offset, key 0 stays.
  const before = (await anim(page)).progress;
  const d0 = await depth(page);
  const from = await keyPoint(page, 'progress', 2);
  await drag(page, from, { x: from.x + 30, y: from.y + 40 });
  const moved = (await anim(page)).progress;
  expect(await depth(page)).toBe(d0 + 1);
  expect(moved[0]).toEqual(before[0]);
  const dt = moved[1]!.t - before[1]!.t;
  const dv = moved[1]!.v - before[1]!.v;
  expect(dt).toBeGreaterThan(0);
  expect(dv).toBeLessThan(0);
  for (const j of [2, 3, 4]) {
    expect(moved[j]!.t - before[j]!.t).toBeCloseTo(dt, 12);
    expect(moved[j]!.v - before[j]!.v).toBeCloseTo(dv, 12);
  }
  expect(await attr(page, 'key-selection')).toBe('1,2,3,4');
  // Clear the selection (Esc), then undo the drag: keys and the selection of that step come back.
  await page.keyboard.press('Escape');
  expect(await attr(page, 'key-selection')).toBe('');
  await page.keyboard.press('Control+z');
  expect((await anim(page)).progress).toEqual(before);
  expect(await attr(page, 'key-selection')).toBe('1,2,3,4');
  // A click on empty graph clears; Ctrl+A selects all.
  const empty = await graphPoint(page, 0.25, 0.9);
  await page.mouse.click(empty.x, empty.y);
  expect(await attr(page, 'key-selection')).toBe('');
  await page.keyboard.press('Control+a');
  expect(await attr(page, 'key-selection')).toBe('0,1,2,3,4');
  await shot(page, 'e2e-graph-select');
  expectNoProblems(ep);
  await ep.close();
});

test('handles: dragging an auto key makes it free, Alt breaks it, a weighted handle sets its weight', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-graph');
  const i = 3;
  const kp = await keyPoint(page, 'progress', i);
  await page.mouse.click(kp.x, kp.y);
  let a = await anim(page);
  const out = keyHandles(a.progress, i).out!;
  const k = a.progress[i]!;
  // Drag the out handle up: the key becomes free, both slopes equal the handle's direction.
  const target = { t: out[0], v: out[1] + 0.15 };
  await drag(page, await graphPoint(page, out[0], out[1]), await graphPoint(page, target.t, target.v));
  a = await anim(page);
  let key = a.progress[i]!;
  expect(key.mode).toBe('free');
  const slope = (target.v - k.v) / (target.t - k.t);
  // Within a pixel: the handle is ≈ 60 px from the key, so a pixel is ≈ 2 % of the slope.
  expect(Math.abs(key.outS - slope) / Math.abs(slope)).toBeLessThan(0.05);
  expect(key.inS).toBe(key.outS);
  // The library's curve leaves the key with that slope.
  expect(buildTrack(a.progress)!.velocity(k.t + 1e-9)[0]).toBeCloseTo(key.outS, 5);
  // Alt-drag the in handle: broken, the out slope stays.
  const inH = keyHandles(a.progress, i).in!;
  await page.keyboard.down('Alt');
  await drag(page, await graphPoint(page, inH[0], inH[1]), await graphPoint(page, inH[0], inH[1] - 0.1));
  await page.keyboard.up('Alt');
  a = await anim(page);
  const broken = a.progress[i]!;
  expect(broken.mode).toBe('broken');
  expect(broken.outS).toBe(key.outS);
  expect(broken.inS).not.toBeCloseTo(key.outS, 2);
  // 8 = weighted; dragging the out handle further in time lengthens its weight.
  await page.keyboard.press('8');
  a = await anim(page);
  key = a.progress[i]!;
  expect(key.mode).toBe('weighted');
  expect(key.outW).toBeCloseTo(1 / 3, 12);
  const h0 = keyHandles(a.progress, i).out!;
  const span = a.progress[i + 1]!.t - key.t;
  const slopeBefore = key.outS;
  await drag(
    page,
    await graphPoint(page, h0[0], h0[1]),
    await graphPoint(page, key.t + 0.6 * span, key.v + 0.6 * span * slopeBefore),
  );
  a = await anim(page);
  expect(a.progress[i]!.outW).toBeGreaterThan(0.55);
  expect(a.progress[i]!.outW).toBeLessThan(0.65);
  expect(Number(await page.inputValue('#key-out-w'))).toBeCloseTo(a.progress[i]!.outW, 3);
  await shot(page, 'e2e-graph-handles');
  expectNoProblems(ep);
  await ep.close();
});

test('zoom about the pointer, pan, keyboard nudge and Delete, and global shortcuts still work', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-graph');
  const win = async () => (await attr(page, 'graph-window')).split(',').map(Number);
  const box = (await page.locator('#graph').boundingBox())!;
  // Whole pixels: a wheel event's clientX/clientY are integers.
  const px = Math.round(box.x + box.width * 0.3);
  const py = Math.round(box.y + box.height * 0.4);
  const fx = (px - box.x) / box.width;
  const fy = (py - box.y) / box.height;
  const [t0, t1, v0, v1] = (await win()) as [number, number, number, number];
  const under = [t0 + fx * (t1 - t0), v1 - fy * (v1 - v0)];
  await page.mouse.move(px, py);
  await page.mouse.wheel(0, -300);
  await expect.poll(async () => (await win())[1]! - (await win())[0]!).toBeLessThan(t1 - t0);
  const w = (await win()) as [number, number, number, number];
  // The world point under the pointer stays under it (to rounding).
  expect(w[0] + fx * (w[1] - w[0])).toBeCloseTo(under[0]!, 9);
  expect(w[3] - fy * (w[3] - w[2])).toBeCloseTo(under[1]!, 9);
  // Shift + wheel zooms time only.
  await page.keyboard.down('Shift');
  await page.mouse.wheel(0, 300);
  await page.keyboard.up('Shift');
  await expect.poll(async () => (await win())[1]! - (await win())[0]!).toBeGreaterThan(w[1] - w[0]);
  expect((await win())[3]! - (await win())[2]!).toBeCloseTo(w[3] - w[2], 9);
  // Middle-drag pans by the pointer's motion.
  const before = (await win()) as [number, number, number, number];
  await page.mouse.move(px, py);
  await page.mouse.down({ button: 'middle' });
  await page.mouse.move(px - 100, py, { steps: 4 });
  await page.mouse.up({ button: 'middle' });
  const after = (await win()) as [number, number, number, number];
  expect(after[0] - before[0]).toBeCloseTo((100 / box.width) * (before[1] - before[0]), 6);
  // F frames all; Tab selects key 0; arrows nudge a frame (1/30 s); Delete removes; Ctrl+Z restores.
  await page.focus('#graph');
  await page.keyboard.press('f');
  await page.keyboard.press('Tab');
  expect(await attr(page, 'key-selection')).toBe('0');
  await page.keyboard.press('Tab');
  expect(await attr(page, 'key-selection')).toBe('1');
  const k = (await anim(page)).progress[1]!;
  await page.keyboard.press('ArrowRight');
  expect((await anim(page)).progress[1]!.t).toBeCloseTo(k.t + 1 / 30, 12);
  await page.keyboard.press('Delete');
  expect((await anim(page)).progress.length).toBe(4);
  await page.keyboard.press('Control+z');
  expect((await anim(page)).progress.length).toBe(5);
  // Global shortcuts reach the editor from the graph: ? opens the help.
  await page.focus('#graph');
  await page.keyboard.press('?');
  expect(await page.isVisible('#help-dialog')).toBe(true);
  expectNoProblems(ep);
  await ep.close();
});

test('rotation and scale channels drive the preview; reload restores the animation, channel and selection', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-graph');
  await page.selectOption('#graph-channel', 'rotation');
  expect(await attr(page, 'graph-channel')).toBe('rotation');
  expect(await attr(page, 'track-keys')).toBe('3');
  // Select rotation key 1 and set it to 90°; turn off the path alignment: the heading is the channel alone.
  const kp = await keyPoint(page, 'rotation', 1);
  await page.mouse.click(kp.x, kp.y);
  await page.fill('#key-v', '90');
  await page.press('#key-v', 'Enter');
  await page.uncheck('#graph-align');
  const a = await anim(page);
  expect(a.rotation[1]!.v).toBe(90);
  expect(a.align).toBe(false);
  // Scrub the play head to key 1's time in the ruler.
  const box = (await page.locator('#graph').boundingBox())!;
  const at = await graphPoint(page, a.rotation[1]!.t, 0);
  await page.mouse.click(at.x, box.y + box.height - 8);
  const time = Number(await attr(page, 'play-time'));
  const angle = (buildTrack(a.rotation)!.valueScalar(time) * Math.PI) / 180;
  expect(Math.abs(Number(await attr(page, 'preview-angle')) - angle)).toBeLessThan(1e-3);
  await page.selectOption('#graph-channel', 'scale');
  expect(await attr(page, 'key-selection')).toBe('');
  // Undo of the alignment edit brings back the rotation key's selection, and the graph shows rotation again.
  await page.click('#undo');
  expect(await attr(page, 'graph-channel')).toBe('rotation');
  expect(await attr(page, 'key-selection')).toBe('1');
  await page.click('#redo');
  expect((await anim(page)).align).toBe(false);
  await page.selectOption('#graph-channel', 'scale');
  const sp = await keyPoint(page, 'scale', 2);
  await page.mouse.click(sp.x, sp.y);
  await waitSaved(page);
  await page.reload();
  await page.waitForSelector('#editor[data-ready="true"]');
  expect(await attr(page, 'mode')).toBe('graph');
  expect(await attr(page, 'graph-channel')).toBe('scale');
  expect(await attr(page, 'key-selection')).toBe('2');
  expect(await anim(page)).toEqual(a);
  await shot(page, 'e2e-graph-channels');
  expectNoProblems(ep);
  await ep.close();
});

test('the CSS easing export is the progress channel on [0, 1] within its tolerance', async () => {
  const ep = await openEditor(h, { permissions: ['clipboard-read', 'clipboard-write'] });
  const { page } = ep;
  await page.click('#mode-graph');
  await page.click('#export-button');
  await page.click('#copy-css');
  await expect.poll(() => page.textContent('#status')).toBe('Copied the progress channel as a CSS linear() easing');
  const css = await page.evaluate(() => navigator.clipboard.readText());
  const stops = /^linear\((.*)\)$/
    .exec(css)![1]!
    .split(', ')
    .map((s) => s.split(' ').map(parseFloat));
  const track = easingTrack((await anim(page)).progress)!;
  // Each stop is on the curve: 1e-3 is the export's tolerance (the stops are exact points, rounded to it).
  for (const [j, [y, pct]] of stops.entries()) {
    const x = pct === undefined ? (j === 0 ? 0 : 1) : pct / 100;
    expect(Math.abs(track.valueScalar(x) - y!)).toBeLessThan(1e-3);
  }
  expect(stops.length).toBeGreaterThan(3);
  expectNoProblems(ep);
  await ep.close();
});

test('an animation that starts before 0 s exports as glTF shifted to start at 0', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-graph');
  const k = await keyPoint(page, 'progress', 0);
  await page.mouse.click(k.x, k.y);
  await page.fill('#key-t', '-0.5');
  await page.press('#key-t', 'Enter');
  expect((await anim(page)).progress[0]!.t).toBe(-0.5);
  await page.click('#export-button');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-track-glb')]);
  const chunks: Buffer[] = [];
  for await (const c of await download.createReadStream()) chunks.push(c as Buffer);
  const clip = importGLTF(new Uint8Array(Buffer.concat(chunks)));
  const times = clip.track('preview/translation')!.times;
  expect(times[0]).toBe(0);
  expect(times.at(-1)).toBeCloseTo(2.5, 6);
  expect(await page.textContent('#status')).toContain('shifted by 0.5 s');
  expectNoProblems(ep);
  await ep.close();
});

test('a wrap mode repeats a channel after its keys: the graph and the preview follow it', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.click('#mode-graph');
  await page.selectOption('#graph-channel', 'rotation');
  await page.uncheck('#graph-align');
  // Keep rotation keys 0 and 1 (0° at 0 s, 30° at 1 s), then ping-pong after them.
  const k2 = await keyPoint(page, 'rotation', 2);
  await page.mouse.click(k2.x, k2.y);
  await page.keyboard.press('Delete');
  const d0 = await depth(page);
  await page.selectOption('#wrap-after', 'ping-pong');
  expect(await depth(page)).toBe(d0 + 1);
  const a = await anim(page);
  expect(a.wrap.rotation).toEqual({ before: 'clamp', after: 'ping-pong' });
  const box = (await page.locator('#graph').boundingBox())!;
  const at = await graphPoint(page, 1.5, 0);
  await page.mouse.click(Math.round(at.x), box.y + box.height - 8);
  const time = Number(await attr(page, 'play-time'));
  expect(time).toBeGreaterThan(1.4);
  // Ping-pong mirrors the keys: the angle at time t > 1 s is the angle at 2 − t.
  const mirrored = (buildTrack(a.rotation)!.valueScalar(2 - time) * Math.PI) / 180;
  expect(Math.abs(Number(await attr(page, 'preview-angle')) - mirrored)).toBeLessThan(1e-3);
  await shot(page, 'e2e-graph-wrap');
  await page.keyboard.press('Control+z');
  expect((await anim(page)).wrap.rotation.after).toBe('clamp');
  expect(await page.inputValue('#wrap-after')).toBe('clamp');
  expectNoProblems(ep);
  await ep.close();
});
