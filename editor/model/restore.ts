/**
 * Opening the autosave at start-up, losing nothing: the newest record of the two stores that opens is the session;
 * every newer record that cannot be read (cut off, not JSON) or opened (a newer editor's, a document the editor
 * cannot edit) is first kept untouched under a backup key (damaged ones are then taken out of the slot), so the
 * editor falls back to the other store's copy (or the example) and tells the user, with the backup at hand. The saved undo
 * history is put back when it belongs to the record that opened.
 * @module
 */
import { JSON_VERSION } from 'hermite';
import { APP_VERSION, sessionFromJSON } from './document.ts';
import type { Step } from './history.ts';
import {
  keepBackup,
  loadHistory,
  readSlots,
  recordId,
  removeAutosave,
  type SavedHistory,
  type SavedRecord,
} from './storage.ts';
import type { Content, Session } from './types.ts';

/** A saved document that did not open, kept as a backup. */
export interface SetAside {
  /** A sentence for people. */
  readonly message: string;
  /** The reader's own message, for "Details". */
  readonly detail: string;
  /** The backup key, or null when no store would take the backup (then nothing may be written). */
  readonly backup: string | null;
  readonly text: string;
}

export interface Restored {
  readonly session: Session;
  /** The record that opened, or null (the example). */
  readonly record: SavedRecord | null;
  /** The newest record of the stores, opened or set aside: the record this tab's first save may replace. */
  readonly head: SavedRecord | null;
  readonly setAside: readonly SetAside[];
  /** Undo steps to put back below the present. */
  readonly undo: { readonly past: Step<Content>[]; readonly presentLabel: string } | null;
}

/** Why `text` does not open, in a sentence for people. */
function explain(text: string | null): string {
  if (text === null) return 'The autosave in this browser is damaged (cut off, or not a saved document).';
  let v: { version?: unknown; meta?: { appVersion?: unknown } } | null = null;
  try {
    v = JSON.parse(text);
  } catch {
    return 'The autosave in this browser is damaged (cut off, or not a saved document).';
  }
  const newer = (x: unknown, mine: number) => typeof x === 'number' && x > mine;
  if (v && (newer(v.version, JSON_VERSION) || newer(v.meta?.appVersion, APP_VERSION)))
    return 'The autosave was made by a newer version of the editor, which this one cannot open.';
  return 'The autosave in this browser could not be opened.';
}

/** Reads the autosave (module header); `example` makes the session when nothing opens. */
export async function restoreSession(example: () => Session): Promise<Restored> {
  const fallback = example();
  const setAside: SetAside[] = [];
  const slots = await readSlots();
  const head = slots.find((s) => s.kind === 'record')?.record ?? null;
  for (const slot of slots) {
    const text = slot.kind === 'record' ? slot.record.text : null;
    let detail: string;
    if (slot.kind === 'record') {
      try {
        const session = sessionFromJSON(slot.record.text, fallback);
        return { session, record: slot.record, head, setAside, undo: await restoreUndo(slot.record, session) };
      } catch (e) {
        detail = e instanceof Error ? e.message : String(e);
      }
    } else {
      detail = `The ${slot.from === 'indexeddb' ? 'IndexedDB' : 'localStorage'} record is not a saved document.`;
    }
    const raw = slot.kind === 'record' ? slot.record.text : slot.raw;
    const backup = await keepBackup(raw, explain(text), slot.kind === 'record' ? slot.record.savedAt : Date.now());
    // Damaged records, and any in localStorage (which the next save to IndexedDB would not replace), leave the slot;
    // a readable IndexedDB record stays in place (for the newer editor that wrote it) until this tab saves over it.
    if (backup && (slot.kind === 'unreadable' || slot.from === 'localstorage')) await removeAutosave(slot.from);
    setAside.push({ message: explain(text), detail, backup, text: raw });
  }
  return { session: fallback, record: null, head, setAside, undo: null };
}

/** The saved undo steps of `record`, decoded; steps that no longer open are dropped with everything older. */
async function restoreUndo(record: SavedRecord, session: Session): Promise<Restored['undo']> {
  const h: SavedHistory | null = await loadHistory();
  if (!h) return null;
  const same = h.recordId === recordId(record);
  if (!same && !(record.tab && h.tab === record.tab)) return null;
  const texts = same || !h.presentText ? h.past : [...h.past, { text: h.presentText, label: h.presentLabel }];
  const past: Step<Content>[] = [];
  for (let i = texts.length - 1; i >= 0; i--) {
    try {
      past.unshift({ state: sessionFromJSON(texts[i]!.text, session).content, label: texts[i]!.label });
    } catch {
      break;
    }
  }
  return { past, presentLabel: same ? h.presentLabel : 'Last change' };
}
