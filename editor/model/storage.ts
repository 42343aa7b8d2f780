/**
 * Autosave: the document text in IndexedDB, with localStorage as the fallback when IndexedDB is missing or fails.
 * Each record carries the time it was written; loading takes the newest of the two stores, so the synchronous
 * localStorage copy written when the page is hidden wins over an IndexedDB write that had no time to finish.
 * A saved document that cannot be opened is kept aside (`keepUnopened`) before anything overwrites it, so no
 * document is lost to a reader that refuses it.
 * @module
 */

const DB_NAME = 'hermite-editor';
const STORE = 'documents';
const KEY = 'autosave';
const LOCAL_KEY = `${DB_NAME}:${KEY}`;
/** Where a saved document that could not be opened is kept (the same store and prefix). */
const UNOPENED = 'unopened';

interface SavedRecord {
  readonly savedAt: number;
  readonly text: string;
}

function isRecord(v: unknown): v is SavedRecord {
  return (
    typeof v === 'object' &&
    v !== null &&
    typeof (v as SavedRecord).savedAt === 'number' &&
    typeof (v as SavedRecord).text === 'string'
  );
}

function request<T>(r: IDBRequest<T>): Promise<T> {
  return new Promise((resolve, reject) => {
    r.onsuccess = () => resolve(r.result);
    r.onerror = () => reject(r.error ?? new Error('IndexedDB request failed'));
  });
}

let dbPromise: Promise<IDBDatabase> | null = null;

function openDB(): Promise<IDBDatabase> {
  if (!dbPromise) {
    dbPromise = new Promise((resolve, reject) => {
      if (typeof indexedDB === 'undefined') {
        reject(new Error('IndexedDB is not available'));
        return;
      }
      const r = indexedDB.open(DB_NAME, 1);
      r.onupgradeneeded = () => r.result.createObjectStore(STORE);
      r.onsuccess = () => resolve(r.result);
      r.onerror = () => reject(r.error ?? new Error('IndexedDB cannot be opened'));
      r.onblocked = () => reject(new Error('IndexedDB is blocked'));
    });
    dbPromise.catch(() => {
      dbPromise = null;
    });
  }
  return dbPromise;
}

async function readIDB(key = KEY): Promise<SavedRecord | null> {
  const db = await openDB();
  const value = await request(db.transaction(STORE, 'readonly').objectStore(STORE).get(key));
  return isRecord(value) ? value : null;
}

async function writeIDB(record: SavedRecord, key = KEY): Promise<void> {
  const db = await openDB();
  const tx = db.transaction(STORE, 'readwrite');
  tx.objectStore(STORE).put(record, key);
  await new Promise<void>((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onerror = () => reject(tx.error ?? new Error('IndexedDB write failed'));
    tx.onabort = () => reject(tx.error ?? new Error('IndexedDB write aborted'));
  });
}

function readLocal(key = LOCAL_KEY): SavedRecord | null {
  try {
    const text = localStorage.getItem(key);
    if (text === null) return null;
    const v: unknown = JSON.parse(text);
    return isRecord(v) ? v : null;
  } catch {
    return null;
  }
}

function writeLocal(record: SavedRecord, key = LOCAL_KEY): boolean {
  try {
    localStorage.setItem(key, JSON.stringify(record));
    return true;
  } catch {
    return false;
  }
}

/** Where the last save went. */
export type SaveTarget = 'indexeddb' | 'localstorage' | 'none';

/** The newest text of the two stores under `key`, or null. */
async function load(key: string): Promise<string | null> {
  let idb: SavedRecord | null = null;
  try {
    idb = await readIDB(key);
  } catch {
    idb = null;
  }
  const local = readLocal(`${DB_NAME}:${key}`);
  const best = !idb ? local : !local ? idb : local.savedAt > idb.savedAt ? local : idb;
  return best?.text ?? null;
}

/** Writes `text` under `key` to IndexedDB, or to localStorage when IndexedDB fails. */
async function store(text: string, key: string): Promise<SaveTarget> {
  const record = { savedAt: Date.now(), text };
  try {
    await writeIDB(record, key);
    return 'indexeddb';
  } catch {
    return writeLocal(record, `${DB_NAME}:${key}`) ? 'localstorage' : 'none';
  }
}

/** The newest saved document text, or null when nothing was saved. */
export function loadSaved(): Promise<string | null> {
  return load(KEY);
}

/** Saves to IndexedDB, or to localStorage when IndexedDB fails. */
export function save(text: string): Promise<SaveTarget> {
  return store(text, KEY);
}

/** A synchronous save for `pagehide`, when an asynchronous write may not finish. */
export function saveNow(text: string): boolean {
  return writeLocal({ savedAt: Date.now(), text });
}

/**
 * Keeps the text of a saved document that could not be opened under a key of its own, so the next autosave, which
 * replaces the saved document, does not lose it; {@link loadUnopened} reads it back.
 */
export function keepUnopened(text: string): Promise<SaveTarget> {
  return store(text, UNOPENED);
}

/** The newest text kept by {@link keepUnopened}, or null. */
export function loadUnopened(): Promise<string | null> {
  return load(UNOPENED);
}

/** Forgets both copies (the New command does not call this; it is for tests and "Reset"). */
export async function clearSaved(): Promise<void> {
  try {
    localStorage.removeItem(LOCAL_KEY);
  } catch {
    /* storage may be disabled */
  }
  try {
    const db = await openDB();
    await request(db.transaction(STORE, 'readwrite').objectStore(STORE).delete(KEY));
  } catch {
    /* nothing to clear */
  }
}
