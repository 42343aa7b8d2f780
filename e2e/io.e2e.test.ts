/**
 * Saving, opening and exporting in Chromium: autosave to IndexedDB (and the localStorage fallback) restores the
 * document, view and selection on reload; imports by file picker, drag and drop and paste; a bad import shows the
 * library's error and changes nothing; SVG export equals toSVGPath; JSON, PNG and TypeScript exports. An autosave
 * of the previous document form opens, and one that cannot be opened is kept aside, not overwritten.
 */
import { readFile } from 'node:fs/promises';
import { fromSVGPath, HermiteSpline, parseDocument, parseSVG } from 'hermite';
import type { BrowserContext, Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { sessionFromJSON, toJSONDocument } from '../editor/model/document.ts';
import { exampleSession } from '../editor/model/example.ts';
import {
  drag,
  drawnPath,
  expectNoProblems,
  openEditor,
  shot,
  snapshot,
  splineOf,
  toClient,
  useHarness,
  waitReady,
  waitSaved,
} from './editor.ts';

const h = useHarness();

function libraryMessage(f: () => unknown): string {
  try {
    f();
  } catch (e) {
    return (e as Error).message;
  }
  throw new Error('expected an error');
}

async function openFile(page: Page, name: string, text: string, mimeType = 'application/octet-stream'): Promise<void> {
  await page.setInputFiles('#file', { name, mimeType, buffer: Buffer.from(text) });
}

async function download(page: Page, menuItem: string): Promise<{ name: string; data: Buffer }> {
  const waiting = page.waitForEvent('download');
  await page.click('#export-button');
  await page.click(menuItem);
  const d = await waiting;
  const path = await d.path();
  return { name: d.suggestedFilename(), data: await readFile(path) };
}

/** A fresh browser context whose autosave (localStorage) holds `text` when the editor first starts, and its page. */
async function withSaved(text: string): Promise<{ context: BrowserContext; page: Page }> {
  const context = await h.browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript((saved) => {
    if (sessionStorage.getItem('seeded')) return; // the script runs again on reload
    sessionStorage.setItem('seeded', '1');
    localStorage.setItem('hermite-editor:autosave', JSON.stringify({ savedAt: Date.now(), text: saved }));
  }, text);
  const page = await context.newPage();
  await page.goto(h.app.url);
  await waitReady(page);
  return { context, page };
}

/** The text of the editor's IndexedDB record `key` (`autosave`, `unopened`), or null. */
function storedText(page: Page, key: string): Promise<string | null> {
  return page.evaluate(
    (key) =>
      new Promise<string | null>((resolve, reject) => {
        const open = indexedDB.open('hermite-editor', 1);
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const get = open.result.transaction('documents').objectStore('documents').get(key);
          get.onsuccess = () => resolve(get.result?.text ?? null);
          get.onerror = () => reject(get.error);
        };
      }),
    key,
  );
}

/** Edits the document, the view and the selection, so a reload has something to restore. */
async function edit(page: Page): Promise<void> {
  await page.selectOption('#rule', 'cardinal');
  await page.fill('#tension', '0.3');
  await page.locator('#tension').dispatchEvent('input');
  const s = splineOf(await snapshot(page));
  const p = s.knotPoint(4);
  const c = await toClient(page, p[0]!, p[1]!);
  await drag(page, c, { x: c.x + 40, y: c.y + 70 });
  await page.mouse.wheel(0, -200);
  await page.check('input[data-overlay="comb"]');
  const q = s.knotPoint(2);
  const d = await toClient(page, q[0]!, q[1]!);
  await page.mouse.click(d.x, d.y);
}

test('a reload restores the document, the view and the selection from IndexedDB', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await edit(page);
  await waitSaved(page);
  expect(await page.getAttribute('#editor', 'data-storage')).toBe('indexeddb');
  expect(await page.textContent('#saved')).toBe('Saved');
  const before = await snapshot(page);
  expect(before.meta?.selection).toBe('knot:2');
  expect(before.meta?.overlays).toContain('comb');
  expect(typeof before.meta?.splineViewScale).toBe('number');
  await page.reload();
  await waitReady(page);
  expect(await snapshot(page)).toEqual(before);
  expect(await drawnPath(page)).toBe(splineOf(before).toSVGPath());
  expect(await page.getAttribute('#editor', 'data-selection')).toBe('knot:2');
  expect(await page.isChecked('input[data-overlay="comb"]')).toBe(true);
  expect(await page.inputValue('#rule')).toBe('cardinal');
  await expect.poll(() => page.textContent('#status')).toBe('Restored your last session.');
  await shot(page, 'e2e-reload');
  // Segment mode and its view come back too.
  await page.click('#mode-segment');
  await page.fill('#weight', '1.75');
  await page.locator('#weight').dispatchEvent('input');
  await waitSaved(page);
  const seg = await snapshot(page);
  await page.reload();
  await waitReady(page);
  expect(await snapshot(page)).toEqual(seg);
  expect(await page.getAttribute('#editor', 'data-mode')).toBe('segment');
  expectNoProblems(ep);
  await ep.close();
});

test('without IndexedDB the autosave falls back to localStorage and still restores', async () => {
  const context = await h.browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(() => {
    Object.defineProperty(window, 'indexedDB', { value: undefined, configurable: true });
  });
  const page = await context.newPage();
  await page.goto(h.app.url);
  await waitReady(page);
  await edit(page);
  await waitSaved(page);
  expect(await page.getAttribute('#editor', 'data-storage')).toBe('localstorage');
  const before = await snapshot(page);
  await page.reload();
  await waitReady(page);
  expect(await snapshot(page)).toEqual(before);
  await context.close();
});

test('an autosave of the previous format (app version 1, chunked meta strings) is restored, then saved as version 2', async () => {
  const fixture = (name: string) => readFile(new URL(`../test/fixtures/editor/${name}`, import.meta.url), 'utf8');
  const v1 = await fixture('editor-v1.hermite.json');
  const expected = toJSONDocument(sessionFromJSON(v1, exampleSession()));
  // The editor of version 1 left this in its autosave.
  const { context, page } = await withSaved(v1);
  await expect.poll(() => page.textContent('#status')).toBe('Restored your last session.');
  expect(await snapshot(page)).toEqual(expected);
  expect(await page.getAttribute('#editor', 'data-mode')).toBe('graph');
  // An edit is saved in the new form, and a reload restores it.
  await page.click('#mode-segment');
  await page.fill('#weight', '1.75');
  await page.locator('#weight').dispatchEvent('input');
  await waitSaved(page);
  const edited = await snapshot(page);
  expect(edited.meta?.appVersion).toBe(2);
  expect(edited.meta?.mode).toBe('segment');
  expect(edited.extensions).toEqual(expected.extensions);
  await page.reload();
  await waitReady(page);
  expect(await snapshot(page)).toEqual(edited);
  // The newest copy (IndexedDB; the older localStorage copy is not read any more) is in the new form.
  expect(JSON.parse((await storedText(page, 'autosave'))!).meta.appVersion).toBe(2);
  await context.close();
});

test('a saved document that cannot be opened is kept aside before the next autosave replaces it', async () => {
  const bad = '{"format":"hermite","version":9,"splines":[]}';
  const { context, page } = await withSaved(bad);
  await expect.poll(() => page.textContent('#notices')).toContain('kept, untouched, as a backup');
  await edit(page);
  await waitSaved(page);
  expect(JSON.parse((await storedText(page, 'autosave'))!).meta.app).toBe('hermite-editor');
  const keys = await page.evaluate(
    () =>
      new Promise<string[]>((resolve) => {
        const open = indexedDB.open('hermite-editor', 1);
        open.onsuccess = () => {
          const r = open.result.transaction('documents').objectStore('documents').getAllKeys();
          r.onsuccess = () => resolve(r.result.map(String));
        };
      }),
  );
  const backup = keys.find((k) => k.startsWith('backup:'));
  expect(backup).toBeDefined();
  expect(await storedText(page, backup!)).toBe(bad);
  await context.close();
});

test('a bad import shows the library’s error and leaves the document untouched', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  await page.evaluate(() => {
    (window as unknown as { pwned: number }).pwned = 0;
  });
  const before = await snapshot(page);
  const revision = await page.getAttribute('#editor', 'data-revision');
  const cases: [string, string, string][] = [
    [
      'v2.json',
      '{"format":"hermite","version":2,"splines":[]}',
      libraryMessage(() => parseDocument('{"format":"hermite","version":2,"splines":[]}')),
    ],
    [
      'broken.json',
      '{"format": "hermite", "splines": [',
      libraryMessage(() => parseDocument('{"format": "hermite", "splines": [')),
    ],
    [
      'nan.json',
      '{"format":"hermite","version":1,"splines":[{"name":"a","spline":{"format":"hermite-spline","version":1,"dimension":2,"points":[[0,0],[1,"x"]],"tangents":[[1,0],[1,0]]}}]}',
      libraryMessage(() =>
        parseDocument(
          '{"format":"hermite","version":1,"splines":[{"name":"a","spline":{"format":"hermite-spline","version":1,"dimension":2,"points":[[0,0],[1,"x"]],"tangents":[[1,0],[1,0]]}}]}',
        ),
      ),
    ],
    [
      'evil.svg',
      '<svg xmlns="http://www.w3.org/2000/svg" onload="window.pwned=1"><path d="M 0 0 L 10 <img src=x onerror=window.pwned=2>"/></svg>',
      libraryMessage(() =>
        parseSVG(
          '<svg xmlns="http://www.w3.org/2000/svg" onload="window.pwned=1"><path d="M 0 0 L 10 <img src=x onerror=window.pwned=2>"/></svg>',
        ),
      ),
    ],
  ];
  for (const [name, text, message] of cases) {
    await openFile(page, name, text);
    await expect.poll(() => page.textContent('#error-text')).toBe(`${name}: ${message}`);
    expect(await page.isVisible('#error')).toBe(true);
    expect(await snapshot(page)).toEqual(before);
    expect(await page.getAttribute('#editor', 'data-revision')).toBe(revision);
    if (name === 'evil.svg') await shot(page, 'e2e-bad-import');
  }
  // The markup in the message stayed text: no element was made from it and nothing ran.
  expect(await page.locator('#error img').count()).toBe(0);
  expect(await page.evaluate(() => (window as unknown as { pwned: number }).pwned)).toBe(0);
  expect(await page.textContent('#status')).toContain('Could not import evil.svg');
  // Pasting bad path data shows the SVG parser's message.
  await page.evaluate(() => {
    const data = new DataTransfer();
    data.setData('text/plain', 'M 0 0 C 1 2 3');
    document.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true }));
  });
  await expect
    .poll(() => page.textContent('#error-text'))
    .toBe(`pasted text: ${libraryMessage(() => fromSVGPath('M 0 0 C 1 2 3'))}`);
  expect(await snapshot(page)).toEqual(before);
  await page.click('#error-close');
  expect(await page.isVisible('#error')).toBe(false);
  expect(ep.problems).toEqual([]);
  await ep.close();
});

test('the SVG export is a standalone file whose path is exactly toSVGPath, and it opens again', async () => {
  const ep = await openEditor(h);
  const { page } = ep;
  const spline = splineOf(await snapshot(page));
  const { name, data } = await download(page, '#export-svg');
  expect(name).toBe('cursive-stroke.svg');
  const svg = data.toString('utf8');
  expect(svg.startsWith('<?xml')).toBe(true);
  expect(svg).toContain('xmlns="http://www.w3.org/2000/svg"');
  const d = /<path d="([^"]*)"/.exec(svg)![1]!;
  expect(d).toBe(spline.toSVGPath());
  expect(d).toBe(await drawnPath(page));
  // Segment mode exports the weighted segment.
  await page.click('#mode-segment');
  const seg = await download(page, '#export-svg');
  expect(/<path d="([^"]*)"/.exec(seg.data.toString('utf8'))![1]).toBe(await drawnPath(page));
  // The file opens again as the same curve (every knot manual, exact).
  await page.click('#mode-spline');
  await openFile(page, name, svg, 'image/svg+xml');
  await expect.poll(async () => splineOf(await snapshot(page)).toSVGPath()).toBe(fromSVGPath(d)[0]!.toSVGPath());
  expect(await page.textContent('#status')).toBe(`Imported ${name}: ${spline.pointCount} knots`);
  await shot(page, 'e2e-svg-export');
  expectNoProblems(ep);
  await ep.close();
});

test('JSON export reopens as the same document; drop and paste import; PNG and TypeScript exports', async () => {
  const ep = await openEditor(h, { permissions: ['clipboard-read', 'clipboard-write'] });
  const { page } = ep;
  await page.selectOption('#rule', 'kochanek-bartels');
  const original = await snapshot(page);
  const json = await download(page, '#export-json');
  expect(json.name).toBe('cursive-stroke.hermite.json');
  expect(JSON.parse(json.data.toString('utf8'))).toEqual(original);

  // Drop an SVG file on the canvas: it replaces the spline (one undo step).
  const path = 'M 100 100 C 150 20 250 20 300 100 S 450 180 500 100';
  await page.evaluate((d) => {
    const data = new DataTransfer();
    data.items.add(
      new File([`<svg xmlns="http://www.w3.org/2000/svg"><path d="${d}"/></svg>`], 'wave.svg', {
        type: 'image/svg+xml',
      }),
    );
    document
      .querySelector('#view')!
      .dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  }, path);
  await expect.poll(async () => splineOf(await snapshot(page)).toSVGPath()).toBe(fromSVGPath(path)[0]!.toSVGPath());
  // Paste path data with Ctrl+V (the real clipboard).
  await page.evaluate(() => navigator.clipboard.writeText('M 0 0 L 100 0 L 100 100 Z'));
  await page.locator('#view').focus();
  await page.keyboard.press('Control+v');
  await expect.poll(async () => splineOf(await snapshot(page)).closed).toBe(true);
  expect(splineOf(await snapshot(page)).pointCount).toBe(3);
  // Open the exported JSON: everything is back, and undo steps back through the imports.
  await page.setInputFiles('#file', { name: json.name, mimeType: 'application/json', buffer: json.data });
  await expect.poll(async () => snapshot(page)).toEqual(original);
  await page.keyboard.press('Control+z');
  expect(splineOf(await snapshot(page)).pointCount).toBe(3);

  await page.keyboard.press('Control+y');
  const png = await download(page, '#export-png');
  expect(png.data.subarray(0, 8)).toEqual(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
  const cssWidth = await page.$eval('#view', (c) => c.clientWidth);
  expect(png.data.readUInt32BE(16)).toBe(Math.round(cssWidth * 2));

  // Copy TypeScript: the snippet rebuilds the same curve with the library.
  await page.click('#export-button');
  await page.click('#copy-ts');
  await expect.poll(() => page.textContent('#status')).toContain('Copied a TypeScript snippet');
  const code = await page.evaluate(() => navigator.clipboard.readText());
  expect(code).toContain("import { HermiteSpline } from 'hermite';");
  const rebuilt = new Function('HermiteSpline', `${code.replace(/^import .*$/m, '')}\nreturn spline;`)(
    HermiteSpline,
  ) as HermiteSpline;
  expect(rebuilt.toSVGPath()).toBe(splineOf(original).toSVGPath());
  await shot(page, 'e2e-json-roundtrip');
  expectNoProblems(ep);
  await ep.close();
});
