/**
 * Data safety end to end (issue 16): two tabs of one browser context never overwrite each other silently; an idle
 * tab never writes; a damaged or newer-version autosave is kept as a backup and the other store's copy opens; a
 * failed save is retried and the pagehide save does not skip it; the undo history survives a reload.
 */
import { readFile } from 'node:fs/promises';
import type { HermiteDocumentJSON } from 'hermite';
import type { BrowserContext, Page } from 'playwright-core';
import { expect, test } from 'vitest';
import { serialize } from '../editor/model/document.ts';
import { exampleSession } from '../editor/model/example.ts';
import { drag, knotClient, shot, snapshot, splineOf, useHarness, waitReady, waitSaved } from './editor.ts';

const h = useHarness();

/** A fresh context with a blank page on the app's origin (for seeding and reading storage), and its URL. */
async function freshContext(init?: () => void): Promise<BrowserContext> {
  const context = await h.browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  await context.route(`${h.app.url}__blank`, (route) =>
    route.fulfill({ contentType: 'text/html', body: '<!doctype html><title>blank</title>' }),
  );
  if (init) await context.addInitScript(init);
  return context;
}

async function openIn(context: BrowserContext): Promise<Page> {
  const page = await context.newPage();
  await page.goto(h.app.url);
  await waitReady(page);
  return page;
}

/** Reads the IndexedDB value `key` of the editor's store (`autosave`, `history`, `backup:…`), or null. */
function idbValue(page: Page, key: string): Promise<{ text?: string; savedAt?: number; past?: unknown[] } | null> {
  return page.evaluate(
    (key) =>
      new Promise((resolve, reject) => {
        const open = indexedDB.open('hermite-editor', 1);
        open.onupgradeneeded = () => open.result.createObjectStore('documents');
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const get = open.result.transaction('documents').objectStore('documents').get(key);
          get.onsuccess = () => {
            open.result.close();
            resolve(get.result ?? null);
          };
          get.onerror = () => reject(get.error);
        };
      }),
    key,
  );
}

/** The texts of every backup (IndexedDB `backup:*` keys and localStorage `hermite-editor:backup:*`). */
function backups(page: Page): Promise<string[]> {
  return page.evaluate(
    () =>
      new Promise<string[]>((resolve, reject) => {
        const out: string[] = [];
        for (let i = 0; i < localStorage.length; i++) {
          const k = localStorage.key(i)!;
          if (k.startsWith('hermite-editor:backup:')) out.push(JSON.parse(localStorage.getItem(k)!).text);
        }
        const open = indexedDB.open('hermite-editor', 1);
        open.onupgradeneeded = () => open.result.createObjectStore('documents');
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const range = IDBKeyRange.bound('backup:', 'backup:\uffff');
          const get = open.result.transaction('documents').objectStore('documents').getAll(range);
          get.onsuccess = () => {
            open.result.close();
            resolve([...out, ...get.result.map((r: { text: string }) => r.text)]);
          };
          get.onerror = () => reject(get.error);
        };
      }),
  );
}

/** Seeds the autosave of `context` (on the blank page) before the editor first starts. */
async function seed(context: BrowserContext, opts: { idb?: object; local?: string }): Promise<void> {
  const page = await context.newPage();
  await page.goto(`${h.app.url}__blank`);
  await page.evaluate(
    ({ idb, local }) =>
      new Promise<void>((resolve, reject) => {
        if (local !== undefined) localStorage.setItem('hermite-editor:autosave', local);
        if (!idb) return resolve();
        const open = indexedDB.open('hermite-editor', 1);
        open.onupgradeneeded = () => open.result.createObjectStore('documents');
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const tx = open.result.transaction('documents', 'readwrite');
          tx.objectStore('documents').put(idb, 'autosave');
          tx.oncomplete = () => {
            open.result.close();
            resolve();
          };
          tx.onerror = () => reject(tx.error);
        };
      }),
    opts,
  );
  await page.close();
}

/** Drags knot `i` by (dx, dy) CSS pixels: one undo step. */
async function moveKnot(page: Page, i: number, dx: number, dy: number): Promise<void> {
  const c = await knotClient(page, i);
  await drag(page, c, { x: c.x + dx, y: c.y + dy });
}

const knots = (doc: HermiteDocumentJSON) => splineOf(doc).toJSON();

test('an idle tab never writes, and learns of the other tab’s save instead of reverting it on pagehide', async () => {
  const context = await freshContext();
  const a = await openIn(context);
  const b = await openIn(context);
  // Neither tab has edited: hiding and closing one writes nothing.
  await b.close({ runBeforeUnload: true });
  expect(await idbValue(a, 'autosave')).toBeNull();
  expect(await a.evaluate(() => localStorage.getItem('hermite-editor:autosave'))).toBeNull();
  expect(await a.textContent('#saved')).toBe('');
  // A second idle tab; the first edits and saves; the idle one shows the new version and says so.
  const c = await openIn(context);
  await moveKnot(a, 3, 50, 40);
  await waitSaved(a);
  const edited = await snapshot(a);
  await expect.poll(async () => knots(await snapshot(c))).toEqual(knots(edited));
  expect(await c.textContent('#notices')).toContain('changed in another tab');
  await shot(c, 'e2e-data-other-tab');
  // Hiding and closing the idle tab does not revert the edit.
  await c.evaluate(() => document.dispatchEvent(new Event('visibilitychange')));
  await c.close({ runBeforeUnload: true });
  const d = await openIn(context);
  expect(knots(await snapshot(d))).toEqual(knots(edited));
  await context.close();
});

test('two tabs that both edit: the later one stops saving and offers “Open the other version” or “Keep mine”', async () => {
  const context = await freshContext();
  const a = await openIn(context);
  const b = await openIn(context);
  // B is in the middle of a drag (an edit of its own) when A saves its own edit.
  const from = await knotClient(b, 2);
  await b.mouse.move(from.x, from.y);
  await b.mouse.down();
  await b.mouse.move(from.x + 30, from.y - 60, { steps: 4 });
  await moveKnot(a, 4, -40, 30);
  await waitSaved(a);
  const theirs = await snapshot(a);
  await b.mouse.up();
  await expect.poll(() => b.getAttribute('#editor', 'data-conflict')).toBe('true');
  expect(await b.textContent('#saved')).toContain('Not saved');
  expect(await b.textContent('#notices')).toContain('changed in another tab');
  await shot(b, 'e2e-data-conflict');
  const mine = await snapshot(b);
  expect(knots(mine)).not.toEqual(knots(theirs));
  // B keeps its own: it is saved, A's version is kept as a backup, and A (idle since its save) shows B's.
  await b.click('button:text("Keep mine")');
  await waitSaved(b);
  expect(await b.getAttribute('#editor', 'data-conflict')).toBe('false');
  const kept = await backups(b);
  expect(kept.map((t) => knots(JSON.parse(t)))).toContainEqual(knots(theirs));
  await expect.poll(async () => knots(await snapshot(a))).toEqual(knots(mine));
  // Now the other way: A edits mid-drag of B again, B opens A's version; B's own is kept, and Undo brings it back.
  const f2 = await knotClient(b, 1);
  await b.mouse.move(f2.x, f2.y);
  await b.mouse.down();
  await b.mouse.move(f2.x - 30, f2.y + 50, { steps: 4 });
  await moveKnot(a, 5, 20, 20);
  await waitSaved(a);
  const theirs2 = await snapshot(a);
  await b.mouse.up();
  await expect.poll(() => b.getAttribute('#editor', 'data-conflict')).toBe('true');
  const mine2 = await snapshot(b);
  await b.click('button:text("Open the other version")');
  await expect.poll(async () => knots(await snapshot(b))).toEqual(knots(theirs2));
  expect((await backups(b)).map((t) => knots(JSON.parse(t)))).toContainEqual(knots(mine2));
  await b.keyboard.press('Control+z');
  expect(knots(await snapshot(b))).toEqual(knots(mine2));
  await context.close();
});

test('a truncated localStorage record opens the older IndexedDB copy, is kept as a backup, and nothing is overwritten', async () => {
  const context = await freshContext();
  const older = serialize(exampleSession());
  const doc = JSON.parse(older) as HermiteDocumentJSON;
  (doc.meta as Record<string, unknown>).title = 'Older copy';
  const olderText = JSON.stringify(doc);
  const truncated = JSON.stringify({ savedAt: Date.now(), text: olderText }).slice(0, 200);
  await seed(context, { idb: { savedAt: Date.now() - 60_000, text: olderText }, local: truncated });
  const page = await openIn(context);
  expect((await snapshot(page)).meta?.title).toBe('Older copy');
  const notice = await page.textContent('#notices');
  expect(notice).toContain('damaged');
  expect(notice).toContain('older copy');
  expect(await backups(page)).toEqual([truncated]);
  // The export gives the backup back byte for byte.
  const waiting = page.waitForEvent('download');
  await page.click('#notices button:text("Export the backup")');
  const file = await waiting;
  expect(await readFile(await file.path(), 'utf8')).toBe(truncated);
  await shot(page, 'e2e-data-damaged');
  // Two and a half seconds later, without an edit, the IndexedDB copy is still the older one, not rewritten.
  await page.waitForTimeout(2500);
  expect(await idbValue(page, 'autosave')).toMatchObject({ text: olderText });
  // The notice stays until dismissed.
  expect(await page.isVisible('#notices .notice')).toBe(true);
  await page.click('#notices .banner-close');
  expect(await page.isVisible('#notices .notice')).toBe(false);
  await context.close();
});

test('a newer editor’s record (version 99) is left in place and kept as a backup; the example opens', async () => {
  const context = await freshContext();
  const v99 = JSON.stringify({ format: 'hermite', version: 99, splines: [], meta: { appVersion: 99 } });
  await seed(context, { idb: { savedAt: Date.now(), text: v99 } });
  const page = await openIn(context);
  const notice = await page.textContent('#notices');
  expect(notice).toContain('newer version');
  await page.click('#notices summary');
  expect(await page.textContent('#notices details code')).toMatch(/version/);
  expect(await backups(page)).toEqual([v99]);
  await page.waitForTimeout(2500);
  expect(await idbValue(page, 'autosave')).toMatchObject({ text: v99 });
  // A reload reports it again but keeps a single backup; an edit then saves over the slot, the backup stays.
  await page.reload();
  await waitReady(page);
  expect(await page.textContent('#notices')).toContain('newer version');
  await moveKnot(page, 2, 20, 20);
  await waitSaved(page);
  expect(await page.getAttribute('#editor', 'data-conflict')).toBe('false');
  expect(JSON.parse((await idbValue(page, 'autosave'))!.text!).meta.appVersion).toBe(2);
  expect(await backups(page)).toEqual([v99]);
  await context.close();
});

interface Fail {
  __fail: { idb: boolean; local: boolean };
}

/** Makes IndexedDB writes and localStorage writes fail while `window.__fail` lists them. */
function failingStores(): void {
  const w = window as unknown as Fail;
  w.__fail = { idb: false, local: false };
  const put = IDBObjectStore.prototype.put;
  IDBObjectStore.prototype.put = function (this: IDBObjectStore, ...args: Parameters<IDBObjectStore['put']>) {
    if (w.__fail.idb) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    return put.apply(this, args);
  };
  const set = Storage.prototype.setItem;
  Storage.prototype.setItem = function (this: Storage, k: string, v: string) {
    if (w.__fail.local && k.startsWith('hermite-editor:')) throw new DOMException('quota', 'QuotaExceededError');
    set.call(this, k, v);
  };
}

test('a failed save says “Not saved”, is retried without a further edit, and pagehide does not skip it', async () => {
  const context = await freshContext(failingStores);
  const page = await openIn(context);
  const setFail = (idb: boolean, local: boolean) =>
    page.evaluate(([idb, local]) => Object.assign((window as unknown as Fail).__fail, { idb, local }), [idb, local]);
  await setFail(true, true);
  await moveKnot(page, 3, 30, 30);
  await expect.poll(() => page.textContent('#saved')).toBe('Not saved');
  const edited = await snapshot(page);
  await setFail(false, false);
  await waitSaved(page); // the retry, with no further edit
  expect(await page.textContent('#saved')).toBe('Saved');
  expect(JSON.parse((await idbValue(page, 'autosave'))!.text!)).toEqual(edited);
  // Failing again; only localStorage comes back, and the page is left at once: pagehide writes the edit.
  await setFail(true, true);
  await moveKnot(page, 5, -30, 30);
  await expect.poll(() => page.textContent('#saved')).toBe('Not saved');
  const edited2 = await snapshot(page);
  await page.evaluate(() => {
    (window as unknown as Fail).__fail.local = false;
    location.href = '/__blank';
  });
  await page.waitForURL(/__blank/);
  const stored = await page.evaluate(() => JSON.parse(localStorage.getItem('hermite-editor:autosave')!).text);
  expect(JSON.parse(stored)).toEqual(edited2);
  const again = await openIn(context);
  expect(await snapshot(again)).toEqual(edited2);
  await context.close();
});

test('the undo history survives a reload (kept in IndexedDB, bounded)', async () => {
  const context = await freshContext();
  const page = await openIn(context);
  const start = await snapshot(page);
  const states = [start];
  for (const [i, dx, dy] of [
    [2, 30, 10],
    [4, -20, 40],
    [6, 25, -25],
  ] as const) {
    await moveKnot(page, i, dx, dy);
    states.push(await snapshot(page));
  }
  await waitSaved(page);
  await expect.poll(async () => (await idbValue(page, 'history'))?.past?.length).toBe(3);
  await page.reload();
  await waitReady(page);
  expect(knots(await snapshot(page))).toEqual(knots(states[3]!));
  expect(await page.getAttribute('#editor', 'data-can-undo')).toBe('true');
  for (let k = 2; k >= 0; k--) {
    await page.keyboard.press('Control+z');
    expect(knots(await snapshot(page))).toEqual(knots(states[k]!));
  }
  expect(await page.getAttribute('#editor', 'data-can-undo')).toBe('false');
  // Undoing is an edit like any other: it is saved, and the reload after it opens the original.
  await waitSaved(page);
  await page.reload();
  await waitReady(page);
  expect(knots(await snapshot(page))).toEqual(knots(start));
  await context.close();
});
