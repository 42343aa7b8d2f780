/**
 * Autosave storage: the document text in IndexedDB, with localStorage as the fallback when IndexedDB is missing or
 * fails. Each record carries the time it was written, a random id and the id of the tab that wrote it; loading
 * takes the newest readable record of the two stores, so the synchronous localStorage copy written when the page is
 * hidden wins over an IndexedDB write that had no time to finish, and a record that cannot be read falls back to the
 * other store's copy. A record that cannot be read or opened is kept untouched under a backup key of its own
 * ({@link keepBackup}, once per text) before anything overwrites it; backups are listed by {@link listBackups} for export.
 * The undo history is kept in IndexedDB beside the document ({@link saveHistory}).
 * @module
 */

const DB_NAME = 'hermite-editor';
const STORE = 'documents';
const KEY = 'autosave';
const HISTORY_KEY = 'history';
const BACKUP_PREFIX = 'backup:';
const local = (key: string) => `${DB_NAME}:${key}`;

/** One saved document. */
export interface SavedRecord {
  /** `Date.now()` when it was written. */
  readonly savedAt: number;
  readonly text: string;
  /** A random id of this write (absent in records of older editors). */
  readonly id?: string;
  /** The id of the tab that wrote it. */
  readonly tab?: string;
}

/** A record kept aside: why, and where it came from. */
export interface BackupRecord extends SavedRecord {
  readonly key: string;
  readonly reason: string;
}

/** What a store holds under the autosave key: a record, nothing, or text that is not a record. */
export type Slot =
  | { readonly kind: 'record'; readonly from: 'indexeddb' | 'localstorage'; readonly record: SavedRecord }
  | { readonly kind: 'unreadable'; readonly from: 'indexeddb' | 'localstorage'; readonly raw: string };

/** The identity of a record, for "is the stored document still the one I loaded?". */
export function recordId(r: SavedRecord): string {
  return r.id ?? `t${r.savedAt}`;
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
      if (typeof indexedDB === 'undefined' || !indexedDB) {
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

async function getIDB(key: string): Promise<unknown> {
  const db = await openDB();
  return request(db.transaction(STORE, 'readonly').objectStore(STORE).get(key));
}

async function putIDB(value: unknown, key: string): Promise<void> {
  const db = await openDB();
  const tx = db.transaction(STORE, 'readwrite');
  tx.objectStore(STORE).put(value, key);
  await new Promise<void>((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onerror = () => reject(tx.error ?? new Error('IndexedDB write failed'));
    tx.onabort = () => reject(tx.error ?? new Error('IndexedDB write aborted'));
  });
}

function writeLocal(value: unknown, key: string): boolean {
  try {
    localStorage.setItem(local(key), JSON.stringify(value));
    return true;
  } catch {
    return false;
  }
}

function rawLocal(key: string): string | null {
  try {
    return localStorage.getItem(local(key));
  } catch {
    return null;
  }
}

/** What the two stores hold under the autosave key, each store at most once, newest record first. */
export async function readSlots(): Promise<Slot[]> {
  const slots: Slot[] = [];
  try {
    const v = await getIDB(KEY);
    if (isRecord(v)) slots.push({ kind: 'record', from: 'indexeddb', record: v });
    else if (v !== undefined && v !== null) slots.push({ kind: 'unreadable', from: 'indexeddb', raw: stringify(v) });
  } catch {
    /* no IndexedDB: localStorage only */
  }
  const raw = rawLocal(KEY);
  if (raw !== null) {
    let v: unknown;
    try {
      v = JSON.parse(raw);
    } catch {
      v = undefined;
    }
    slots.push(
      isRecord(v)
        ? { kind: 'record', from: 'localstorage', record: v }
        : { kind: 'unreadable', from: 'localstorage', raw },
    );
  }
  const at = (s: Slot) => (s.kind === 'record' ? s.record.savedAt : Number.POSITIVE_INFINITY);
  return slots.sort((a, b) => at(b) - at(a));
}

function stringify(v: unknown): string {
  try {
    return typeof v === 'string' ? v : JSON.stringify(v);
  } catch {
    return String(v);
  }
}

/** The newest record of the two stores (readable ones only), or null. */
export async function readHead(): Promise<SavedRecord | null> {
  for (const s of await readSlots()) if (s.kind === 'record') return s.record;
  return null;
}

/** The newest record in localStorage, read synchronously (for `pagehide`). */
export function readLocalHead(): SavedRecord | null {
  const raw = rawLocal(KEY);
  if (raw === null) return null;
  try {
    const v: unknown = JSON.parse(raw);
    return isRecord(v) ? v : null;
  } catch {
    return null;
  }
}

/** Where the last save went. */
export type SaveTarget = 'indexeddb' | 'localstorage' | 'none';

/** A new record of `text` written by tab `tab`. */
export function newRecord(text: string, tab: string): SavedRecord {
  return { savedAt: Date.now(), text, id: Math.random().toString(36).slice(2, 12), tab };
}

/** Saves to IndexedDB, or to localStorage when IndexedDB fails. */
export async function save(record: SavedRecord): Promise<SaveTarget> {
  try {
    await putIDB(record, KEY);
    return 'indexeddb';
  } catch {
    return writeLocal(record, KEY) ? 'localstorage' : 'none';
  }
}

/** A synchronous save for `pagehide`, when an asynchronous write may not finish. */
export function saveNow(record: SavedRecord): boolean {
  return writeLocal(record, KEY);
}

/**
 * Keeps `text` untouched under a backup key of its own (IndexedDB, or localStorage), so no later autosave can
 * replace it; returns the key, or null when neither store takes it.
 */
export async function keepBackup(text: string, reason: string, savedAt = Date.now()): Promise<string | null> {
  const same = (await listBackups()).find((b) => b.text === text);
  if (same) return same.key; // kept already (a record that failed again on reload)
  const key = `${BACKUP_PREFIX}${Date.now()}-${Math.random().toString(36).slice(2, 8)}`;
  const value = { savedAt, text, reason };
  try {
    await putIDB(value, key);
    return key;
  } catch {
    return writeLocal(value, key) ? key : null;
  }
}

/** Every backup of both stores, newest first. */
export async function listBackups(): Promise<BackupRecord[]> {
  const out: BackupRecord[] = [];
  const add = (key: string, v: unknown) => {
    if (isRecord(v)) out.push({ ...v, key, reason: String((v as { reason?: unknown }).reason ?? '') });
  };
  try {
    const db = await openDB();
    const range = IDBKeyRange.bound(BACKUP_PREFIX, `${BACKUP_PREFIX}\uffff`);
    const store = db.transaction(STORE, 'readonly').objectStore(STORE);
    const [keys, values] = await Promise.all([request(store.getAllKeys(range)), request(store.getAll(range))]);
    keys.forEach((k, i) => {
      add(String(k), values[i]);
    });
  } catch {
    /* no IndexedDB */
  }
  try {
    for (let i = 0; i < localStorage.length; i++) {
      const k = localStorage.key(i);
      if (!k?.startsWith(local(BACKUP_PREFIX))) continue;
      try {
        add(k.slice(local('').length), JSON.parse(localStorage.getItem(k) ?? ''));
      } catch {
        /* a broken backup entry is skipped, not removed */
      }
    }
  } catch {
    /* storage disabled */
  }
  return out.sort((a, b) => b.key.localeCompare(a.key));
}

/** The undo history as saved: each step's document text and label, for the document record `recordId`. */
export interface SavedHistory {
  readonly recordId: string;
  readonly tab: string;
  readonly past: readonly { readonly text: string; readonly label: string }[];
  readonly presentLabel: string;
  /** The text of the present when the history was written (a later pagehide save may be newer). */
  readonly presentText?: string;
}

/** Writes the undo history to IndexedDB (never to localStorage: it may be megabytes). */
export async function saveHistory(history: SavedHistory): Promise<boolean> {
  try {
    await putIDB(history, HISTORY_KEY);
    return true;
  } catch {
    return false;
  }
}

/** The saved undo history, or null. */
export async function loadHistory(): Promise<SavedHistory | null> {
  try {
    const v = (await getIDB(HISTORY_KEY)) as SavedHistory | undefined;
    return v && typeof v.recordId === 'string' && Array.isArray(v.past) ? v : null;
  } catch {
    return null;
  }
}

/** Takes the autosave record out of one store (after it was kept as a backup). */
export async function removeAutosave(from: 'indexeddb' | 'localstorage'): Promise<void> {
  if (from === 'localstorage') {
    try {
      localStorage.removeItem(local(KEY));
    } catch {
      /* storage disabled */
    }
    return;
  }
  try {
    const db = await openDB();
    await request(db.transaction(STORE, 'readwrite').objectStore(STORE).delete(KEY));
  } catch {
    /* nothing to remove */
  }
}

/** Forgets the autosave and the history of both stores (backups stay; for tests and "Reset"). */
export async function clearSaved(): Promise<void> {
  try {
    localStorage.removeItem(local(KEY));
  } catch {
    /* storage may be disabled */
  }
  try {
    const db = await openDB();
    const store = db.transaction(STORE, 'readwrite').objectStore(STORE);
    await Promise.all([request(store.delete(KEY)), request(store.delete(HISTORY_KEY))]);
  } catch {
    /* nothing to clear */
  }
}
