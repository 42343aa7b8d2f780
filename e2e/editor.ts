/**
 * Helpers for the editor's browser tests: one built app and one browser per test file, a fresh context (so fresh
 * storage) per page, the read-only hook, pointer input at world coordinates, and screenshots under artifacts/.
 * @module
 */
import { mkdir } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import type { HermiteDocumentJSON } from 'hermite';
import { HermiteSpline } from 'hermite';
import type { Browser, BrowserContext, BrowserContextOptions, Page } from 'playwright-core';
import { afterAll, beforeAll, expect } from 'vitest';
import { type App, launchChromium, startApp } from './chromium.ts';

/** Screenshots go to the repository's artifacts/ folder, whatever the working directory. */
export const ARTIFACTS = fileURLToPath(new URL('../artifacts/', import.meta.url));

export interface Harness {
  readonly app: App;
  readonly browser: Browser;
  /** A context shared by the tests that need no special options (a fresh context costs about a second). */
  readonly shared: BrowserContext;
  close(): Promise<void>;
}

const CONTEXT: BrowserContextOptions = { viewport: { width: 1280, height: 800 }, acceptDownloads: true };

export async function startHarness(): Promise<Harness> {
  await mkdir(ARTIFACTS, { recursive: true });
  const app = await startApp();
  const browser = await launchChromium();
  const shared = await browser.newContext(CONTEXT);
  // An empty page on the app's origin, to clear its storage before each test.
  await shared.route(`${app.url}__reset`, (route) =>
    route.fulfill({ contentType: 'text/html', body: '<!doctype html><title>reset</title>' }),
  );
  return {
    app,
    browser,
    shared,
    async close() {
      await browser.close();
      await app.close();
    },
  };
}

/**
 * The harness of one test file: started before its tests (`beforeAll`) and closed after them (`afterAll`). The
 * returned object stands for the harness once it has started.
 */
export function useHarness(): Harness {
  let current: Harness | undefined;
  beforeAll(async () => {
    current = await startHarness();
  });
  afterAll(async () => {
    await current?.close();
  });
  const started = (): Harness => {
    if (!current) throw new Error('the harness starts in beforeAll: use it inside a test');
    return current;
  };
  return {
    get app() {
      return started().app;
    },
    get browser() {
      return started().browser;
    },
    get shared() {
      return started().shared;
    },
    close: () => started().close(),
  };
}

/** An opened editor page and what it reported. */
export interface EditorPage {
  readonly context: BrowserContext;
  readonly page: Page;
  /** Console errors and warnings, page errors, failed requests. */
  readonly problems: string[];
  /** Closes the page (and its own context). */
  close(): Promise<void>;
}

/**
 * A page of the editor on fresh storage: in the shared context (its storage cleared first) or, with options, in a
 * context of its own. `close()` closes what was opened.
 */
export async function openEditor(h: Harness, options?: BrowserContextOptions): Promise<EditorPage> {
  const own = options ? await h.browser.newContext({ ...CONTEXT, ...options }) : null;
  const context = own ?? h.shared;
  // A test that failed before its close() leaves its page open, holding the editor's IndexedDB: the storage reset
  // below would then be blocked and the next editor would wait for the database forever. Close such leftovers, so
  // that one failure never cascades into the tests after it.
  if (!own) for (const leftover of context.pages()) await leftover.close();
  const page = await context.newPage();
  if (!own) {
    await page.goto(`${h.app.url}__reset`);
    await page.evaluate(async () => {
      localStorage.clear();
      await new Promise((resolve) => {
        const r = indexedDB.deleteDatabase('hermite-editor');
        r.onsuccess = r.onerror = r.onblocked = resolve;
      });
    });
  }
  const problems: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`console.${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`requestfailed: ${r.url()}`));
  await page.goto(h.app.url);
  await waitReady(page);
  return { context, page, problems, close: () => (own ? own.close() : page.close()) };
}

export async function waitReady(page: Page): Promise<void> {
  await page.waitForSelector('#editor[data-ready="true"]');
  // Two frames, so the canvas has its size and the first scene is drawn.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

export function snapshot(page: Page): Promise<HermiteDocumentJSON> {
  return page.evaluate(() => window.__hermite!.snapshot());
}

export function drawnPath(page: Page): Promise<string> {
  return page.evaluate(() => window.__hermite!.path());
}

/** The spline entry of a snapshot, rebuilt by the library. */
export function splineOf(doc: HermiteDocumentJSON, name = 'spline'): HermiteSpline {
  const entry = doc.splines.find((e) => e.name === name);
  if (!entry) throw new Error(`no ${name} entry`);
  return HermiteSpline.fromJSON(entry.spline);
}

export function metaOf(doc: HermiteDocumentJSON, name: string) {
  return doc.splines.find((e) => e.name === name)?.meta ?? {};
}

/** The knot state the editor keeps in the spline entry's `editor.knots` extension. */
export function knotStateOf(doc: HermiteDocumentJSON): { modes: string; handles: object; z?: number[]; tcb?: object } {
  const state = doc.splines.find((e) => e.name === 'spline')?.extensions?.['editor.knots'];
  return (state ?? { modes: '', handles: {} }) as { modes: string; handles: object; z?: number[]; tcb?: object };
}

export function toClient(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  return page.evaluate(([x, y]) => window.__hermite!.worldToClient(x!, y!), [x, y]);
}

export function toWorld(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  return page.evaluate(([x, y]) => window.__hermite!.clientToWorld(x!, y!), [x, y]);
}

/**
 * Digits to which a world position from a real pointer event can be checked: Chromium carries pointer coordinates as
 * 32-bit floats, about 3e-5 CSS pixels at these sizes.
 */
export const POINTER = 3;

/** The client position of knot i of the snapshot's spline. */
export async function knotClient(page: Page, i: number): Promise<{ x: number; y: number }> {
  const p = splineOf(await snapshot(page)).knotPoint(i);
  return toClient(page, p[0]!, p[1]!);
}

/** A mouse drag from one client point to another, in steps. */
export async function drag(
  page: Page,
  from: { x: number; y: number },
  to: { x: number; y: number },
  steps = 8,
): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps });
  await page.mouse.up();
}

export async function shot(page: Page, name: string): Promise<void> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
  await page.screenshot({ path: `${ARTIFACTS}${name}.png` });
}

/** Waits until the autosave has written the latest revision. */
export async function waitSaved(page: Page): Promise<void> {
  await expect
    .poll(() =>
      page.evaluate(() => {
        const s = window.__hermite!.stats();
        return s.savedRevision === s.revision;
      }),
    )
    .toBe(true);
}

/** A hash of the pixels of a canvas (read from a copy, never from the app's own context). */
export function canvasHash(page: Page, selector: string): Promise<number> {
  return page.evaluate((sel) => {
    const canvas = document.querySelector(sel) as HTMLCanvasElement;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const c = copy.getContext('2d', { willReadFrequently: true })!;
    c.drawImage(canvas, 0, 0);
    const data = c.getImageData(0, 0, copy.width, copy.height).data;
    let h = 2166136261;
    for (let i = 0; i < data.length; i += 4)
      h = Math.imul(h ^ (data[i]! + 3 * data[i + 1]! + 7 * data[i + 2]!), 16777619);
    return h >>> 0;
  }, selector);
}

export function expectNoProblems(ep: EditorPage): void {
  expect(ep.problems).toEqual([]);
}
