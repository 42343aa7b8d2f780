/**
 * The 3-D sweep panel in its standalone harness (editor/sweep3d.html, served by Vite's dev server): it renders the
 * sample S-curve with WebGL (or whatever this Chromium offers) and with the forced Canvas 2D fallback, draws pixels,
 * toggles RMF/Frenet (the picture changes), orbits, changes the radius, and exports OBJ and GLB that the library's own
 * readers parse back — all without a console error.
 */
import { mkdir, readFile } from 'node:fs/promises';
import type { AddressInfo } from 'node:net';
import { parseGLB, parseOBJ } from 'hermite';
import type { Browser, Page } from 'playwright-core';
import { createServer, type ViteDevServer } from 'vite';
import { afterAll, beforeAll, expect, test } from 'vitest';
import { CONFIG_FILE, launchChromium } from './chromium.ts';
import { ARTIFACTS } from './editor.ts';

/** SwiftShader's performance notes (e.g. "GPU stall due to ReadPixels") come from the driver, not from the page. */
const DRIVER_NOTE = /GL Driver Message/;

let server: ViteDevServer | undefined;
let browser: Browser | undefined;
let base = '';

beforeAll(async () => {
  await mkdir(ARTIFACTS, { recursive: true });
  server = await createServer({
    configFile: CONFIG_FILE,
    logLevel: 'warn',
    server: { port: 0, host: '127.0.0.1', strictPort: true, open: false },
  });
  await server.listen();
  const address = server.httpServer?.address() as AddressInfo | null | undefined;
  if (!address) throw new Error('the dev server has no address');
  base = `http://127.0.0.1:${address.port}/`;
  browser = await launchChromium();
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

/** Collects console errors and warnings (except driver notes), page errors, failed requests and HTTP errors. */
function watch(page: Page): string[] {
  const problems: string[] = [];
  page.on('console', (m) => {
    if ((m.type() === 'error' || m.type() === 'warning') && !DRIVER_NOTE.test(m.text())) {
      problems.push(`console.${m.type()}: ${m.text()}`);
    }
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`requestfailed: ${r.url()} ${r.failure()?.errorText ?? ''}`));
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`);
  });
  return problems;
}

async function open(query: string): Promise<{ page: Page; problems: string[] }> {
  if (!browser) throw new Error('no browser');
  const page = await browser.newPage({ viewport: { width: 960, height: 640 }, deviceScaleFactor: 1 });
  const problems = watch(page);
  await page.goto(`${base}sweep3d.html${query}`);
  await page.locator('.sweep3d').waitFor();
  if (!query.includes('empty')) {
    await expect.poll(() => page.locator('.sweep3d').getAttribute('data-vertices')).toMatch(/^[1-9]\d*$/);
  }
  await settle(page);
  return { page, problems };
}

/** Waits two animation frames, so that a requested render has happened. */
function settle(page: Page): Promise<void> {
  return page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
}

const shoot = async (page: Page) => (await page.locator('.sweep3d-viewport').screenshot()).toString('base64');

/** Pixel statistics of PNG screenshots, decoded in the page: per-image colour counts and the pixels that differ. */
function pixels(page: Page, a: string, b?: string) {
  return page.evaluate(
    async ([a, b]) => {
      const decode = async (b64: string) => {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width;
        c.height = img.height;
        const ctx = c.getContext('2d', { willReadFrequently: true })!;
        ctx.drawImage(img, 0, 0);
        return ctx.getImageData(0, 0, c.width, c.height).data;
      };
      const p = await decode(a);
      const q = b ? await decode(b) : undefined;
      let orange = 0;
      let teal = 0;
      let navy = 0;
      let different = 0;
      for (let i = 0; i < p.length; i += 4) {
        const [r, g, bl] = [p[i]!, p[i + 1]!, p[i + 2]!];
        if (r > 170 && g < 130 && bl < 110) orange++; // N ticks, #e4572e
        if (r < 90 && g > 100 && bl > 90 && g - r > 50) teal++; // B ticks, #1e8a7e
        if (r < 70 && g < 80 && bl < 110 && bl - r > 15) navy++; // the stripe, #1f2a44
        if (q) {
          const d = Math.max(Math.abs(r - q[i]!), Math.abs(g - q[i + 1]!), Math.abs(bl - q[i + 2]!));
          if (d > 40) different++;
        }
      }
      return { total: p.length / 4, orange, teal, navy, different };
    },
    [a, b] as const,
  );
}

async function state(page: Page) {
  return page.locator('.sweep3d').evaluate((el: HTMLElement) => ({ ...el.dataset }));
}

for (const renderer of ['auto', 'canvas2d'] as const) {
  test(`${renderer}: the S-curve renders; Frenet changes frames and picture; orbit and radius redraw`, async () => {
    const query = renderer === 'auto' ? '' : `?renderer=${renderer}`;
    const empty = await open(`${query}${query ? '&' : '?'}empty=1`);
    const blank = await shoot(empty.page);
    expect(await state(empty.page)).toMatchObject({ frames: 'rmf' });
    expect(empty.problems).toEqual([]);
    await empty.page.close();

    const { page, problems } = await open(query);
    const s = await state(page);
    console.log(`sweep3d ${renderer}: data-renderer=${s.renderer}, ${s.vertices} vertices, ${s.triangles} triangles`);
    if (renderer === 'canvas2d') expect(s.renderer).toBe('canvas2d');
    else expect(['webgl', 'canvas2d']).toContain(s.renderer);
    expect(s.frames).toBe('rmf');
    expect(Number(s.vertices)).toBeGreaterThan(0);
    expect(Number(s.triangles)).toBeGreaterThan(0);
    const triangles = `${Number(s.triangles).toLocaleString('en-US')} triangles`;
    await expect.poll(() => page.locator('.sweep3d-status').textContent()).toContain(triangles);
    expect(await page.getByRole('button', { name: 'RMF' }).getAttribute('aria-pressed')).toBe('true');

    // Pixels drawn: compared with the empty panel, and the tick and stripe colours are on screen.
    const rmf = await shoot(page);
    const drawn = await pixels(page, rmf, blank);
    expect(drawn.different / drawn.total).toBeGreaterThan(0.04);
    expect(drawn.orange).toBeGreaterThan(150);
    expect(drawn.teal).toBeGreaterThan(150);
    expect(drawn.navy).toBeGreaterThan(150);
    await page.screenshot({ path: `${ARTIFACTS}${renderer === 'auto' ? 'sweep3d' : 'sweep3d-canvas2d'}.png` });

    // Frenet: the state and the picture change, the mesh's size does not.
    await page.getByRole('button', { name: 'Frenet' }).click();
    await settle(page);
    const f = await state(page);
    expect(f.frames).toBe('frenet');
    expect(f.vertices).toBe(s.vertices);
    expect(await page.getByRole('button', { name: 'Frenet' }).getAttribute('aria-pressed')).toBe('true');
    expect(await page.getByRole('button', { name: 'RMF' }).getAttribute('aria-pressed')).toBe('false');
    const frenet = await shoot(page);
    const twist = await pixels(page, frenet, rmf);
    console.log(
      `sweep3d ${renderer}: ${((100 * drawn.different) / drawn.total).toFixed(1)}% of the viewport drawn; ` +
        `ticks ${drawn.orange} N / ${drawn.teal} B px, stripe ${drawn.navy} px; Frenet changes ${twist.different} px`,
    );
    expect(twist.different).toBeGreaterThan(800);
    if (renderer === 'auto') await page.screenshot({ path: `${ARTIFACTS}sweep3d-frenet.png` });

    // Orbit by dragging, then zoom with the wheel: each redraws differently.
    const box = (await page.locator('.sweep3d-viewport').boundingBox())!;
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 120, cy + 30, { steps: 6 });
    await page.mouse.up();
    await settle(page);
    const orbited = await shoot(page);
    expect((await pixels(page, orbited, frenet)).different).toBeGreaterThan(2000);
    await page.mouse.wheel(0, 400);
    await settle(page);
    expect((await pixels(page, await shoot(page), orbited)).different).toBeGreaterThan(2000);

    // The radius slider rebuilds the tube: same topology, another picture.
    await page.getByRole('button', { name: 'Fit' }).click();
    await settle(page);
    const fitted = await shoot(page);
    await page.getByRole('slider', { name: 'Radius' }).evaluate((el: HTMLInputElement) => {
      el.value = String(Number(el.value) * 1.6);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await expect.poll(async () => Number((await state(page)).radius)).toBeCloseTo(0.672, 6);
    await settle(page);
    await settle(page);
    expect((await state(page)).vertices).toBe(s.vertices);
    expect((await pixels(page, await shoot(page), fitted)).different).toBeGreaterThan(1500);

    // Keyboard orbit on the focused viewport.
    await page.locator('.sweep3d-viewport').focus();
    const before = await shoot(page);
    await page.keyboard.press('Shift+ArrowLeft');
    await settle(page);
    expect((await pixels(page, await shoot(page), before)).different).toBeGreaterThan(1000);

    await page.evaluate(() => window.__sweep?.dispose());
    expect(await page.locator('.sweep3d').count()).toBe(0);
    expect(problems).toEqual([]);
    await page.close();
  });
}

test('exports OBJ and GLB that the library reads back, from the API and the buttons', async () => {
  const { page, problems } = await open('');
  const s = await state(page);
  const obj = await page.evaluate(() => window.__sweep!.exportOBJ());
  const lines = obj.split('\n');
  expect(lines[0]).toMatch(/^# hermite mesh: \d+ vertices, \d+ triangles$/);
  const body = lines.filter((l) => l !== '' && !l.startsWith('#'));
  expect(body[0]).toMatch(/^v -?\d/);
  expect(body.slice(0, Number(s.vertices)).every((l) => l.startsWith('v '))).toBe(true);
  const mesh = parseOBJ(obj);
  expect(mesh.positions.length / 3).toBe(Number(s.vertices));
  expect(mesh.indices.length / 3).toBe(Number(s.triangles));
  // The tube follows the S-curve: x spans the plan's 0 … 10.4 (± the radius), z the heights (± the radius).
  let [xMin, xMax, zMin, zMax] = [Infinity, -Infinity, Infinity, -Infinity];
  for (let i = 0; i < mesh.positions.length; i += 3) {
    xMin = Math.min(xMin, mesh.positions[i]!);
    xMax = Math.max(xMax, mesh.positions[i]!);
    zMin = Math.min(zMin, mesh.positions[i + 2]!);
    zMax = Math.max(zMax, mesh.positions[i + 2]!);
  }
  // (The caps are square to the tangent, which is oblique at the ends, so they reach less than r further out in x.)
  expect(xMin).toBeGreaterThanOrEqual(-0.42);
  expect(xMin).toBeLessThan(-0.2);
  expect(xMax).toBeGreaterThan(10.6);
  expect(xMax).toBeLessThanOrEqual(10.4 + 0.42);
  expect(zMin).toBeLessThan(0.6);
  expect(zMax).toBeGreaterThan(2.8);

  const glb = Uint8Array.from(await page.evaluate(() => Array.from(window.__sweep!.exportGLB())));
  expect(new TextDecoder().decode(glb.subarray(0, 4))).toBe('glTF');
  const fromGLB = parseGLB(glb);
  expect(Array.from(fromGLB.indices)).toEqual(Array.from(mesh.indices));
  expect(Array.from(fromGLB.positions)).toEqual(Array.from(mesh.positions));

  // The buttons download the same files.
  const [objDownload] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Export OBJ' }).click(),
  ]);
  expect(objDownload.suggestedFilename()).toBe('sweep.obj');
  expect(await readFile((await objDownload.path())!, 'utf8')).toBe(obj);
  const [glbDownload] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Export GLB' }).click(),
  ]);
  expect(glbDownload.suggestedFilename()).toBe('sweep.glb');
  expect(new Uint8Array(await readFile((await glbDownload.path())!))).toEqual(glb);

  expect(problems).toEqual([]);
  await page.close();
});

test('a closed loop sweeps without caps and closes', async () => {
  const { page, problems } = await open('?shape=loop');
  const s = await state(page);
  expect(s.error).toBeUndefined();
  expect(await page.locator('.sweep3d-status').textContent()).toContain('closed path');
  const mesh = parseOBJ(await page.evaluate(() => window.__sweep!.exportOBJ()));
  expect(mesh.indices.length / 3).toBe(Number(s.triangles));
  await page.getByRole('button', { name: 'Frenet' }).click();
  expect((await state(page)).frames).toBe('frenet');
  await settle(page);
  await page.screenshot({ path: `${ARTIFACTS}sweep3d-loop-frenet.png` });
  expect(problems).toEqual([]);
  await page.close();
});
