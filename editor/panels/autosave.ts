/**
 * The autosave, safe across tabs: a tab writes only after a change of its own, and only over the record it loaded
 * or last wrote. Every write is announced on a BroadcastChannel (and seen through `storage` events), and checked
 * against the stored record just before it happens; when another tab saved since, a tab without edits of its own
 * takes that version, and a tab with edits stops saving and offers to open the other version or keep its own, the
 * losing version kept as a backup either way. A failed save is retried, and `pagehide` saves what is unsaved. The
 * undo history is written beside the document, bounded, so a reload keeps it.
 * @module
 */

import { serialize, sessionFromJSON } from '../model/document.ts';
import type { Step } from '../model/history.ts';
import type { Restored } from '../model/restore.ts';
import {
  type BackupRecord,
  keepBackup,
  listBackups,
  newRecord,
  readHead,
  readLocalHead,
  recordId,
  type SavedRecord,
  type SaveTarget,
  save,
  saveHistory,
  saveNow,
} from '../model/storage.ts';
import type { Store } from '../model/store.ts';
import type { Content } from '../model/types.ts';
import { download, setText } from './dom.ts';
import { showNotice } from './notices.ts';

/** Autosave this long after the last change, milliseconds. */
const AUTOSAVE_DELAY = 300;
/** The first retry of a failed save, milliseconds; each further retry waits twice as long, up to {@link RETRY_MAX}. */
const RETRY_DELAY = 1000;
const RETRY_MAX = 30_000;
/** The undo history kept across reloads: at most this many steps, and at most this many characters in all. */
export const SAVED_UNDO_STEPS = 100;
export const SAVED_UNDO_CHARS = 8_000_000;
const CHANNEL = 'hermite-editor';

export interface AutosaveDeps {
  readonly store: Store;
  readonly root: HTMLElement;
  readonly badge: HTMLElement;
  /** A gesture is under way (serializing a long spline costs milliseconds: save after it). */
  busy(): boolean;
  announce(message: string): void;
}

export class Autosave {
  readonly #d: AutosaveDeps;
  readonly #tab = Math.random().toString(36).slice(2, 10);
  #baseId: string | null;
  #baseAt: number;
  #savedRevision: number;
  /** The revision of the last change of the document itself (not view or selection). */
  #editedRevision = -1;
  #baseRevision = 0;
  #target: SaveTarget = 'none';
  #timer = 0;
  #retry = RETRY_DELAY;
  #quiet = 0;
  /** Writing stopped: another tab saved over this tab's edits, or a backup could not be kept. */
  #hold = false;
  /** The last save failed (a retry is scheduled). */
  #failed = false;
  /** What this tab shows is in storage (it opened a record, or wrote one). */
  #stored: boolean;
  readonly #channel: BroadcastChannel | null;
  readonly #texts = new WeakMap<Content, string>();

  constructor(deps: AutosaveDeps, restored: Restored) {
    this.#d = deps;
    this.#baseId = restored.head ? recordId(restored.head) : null;
    this.#baseAt = restored.head?.savedAt ?? 0;
    this.#stored = restored.record !== null;
    const { store } = deps;
    if (restored.undo?.past.length)
      this.quietly(() => store.restoreUndo(restored.undo!.past, restored.undo!.presentLabel));
    this.#savedRevision = store.revision;
    this.#baseRevision = store.revision;
    if (restored.record) this.#texts.set(store.content, restored.record.text);
    store.subscribe((change, label) => {
      if (this.#quiet) return;
      if (change === 'content' || change === 'load') this.#editedRevision = store.revision;
      if (change !== 'mode' || label !== null) this.schedule();
    });
    this.#channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(CHANNEL) : null;
    this.#channel?.addEventListener('message', (e: MessageEvent<{ tab?: string }>) => {
      if (e.data?.tab !== this.#tab) void this.#check();
    });
    window.addEventListener('storage', (e) => {
      if (e.key === 'hermite-editor:autosave') void this.#check();
    });
    window.addEventListener('pagehide', () => this.saveSync());
    document.addEventListener('visibilitychange', () => {
      if (document.visibilityState === 'hidden') this.saveSync();
    });
    for (const s of restored.setAside) this.#noticeSetAside(s, restored.record !== null);
    if (restored.setAside.some((s) => s.backup === null)) this.#setHold(true);
    this.#mirror();
  }

  get savedRevision(): number {
    return this.#savedRevision;
  }

  /** The last save failed (a retry is scheduled). */
  get failed(): boolean {
    return this.#failed;
  }

  get target(): SaveTarget {
    return this.#target;
  }

  /** Runs `f` (an automatic change: the first fitted view, restored undo steps) without counting it as an edit. */
  quietly(f: () => void): void {
    const clean = this.#d.store.revision === this.#savedRevision;
    this.#quiet++;
    try {
      f();
    } finally {
      this.#quiet--;
    }
    if (clean) this.#savedRevision = this.#d.store.revision;
    if (clean) this.#baseRevision = this.#d.store.revision;
  }

  schedule(delay = AUTOSAVE_DELAY): void {
    if (!this.#hold) setText(this.#d.badge, 'Saving…');
    if (this.#timer) clearTimeout(this.#timer);
    this.#timer = window.setTimeout(() => void this.flush(), delay);
  }

  /** Saves now (unless nothing changed, a gesture is under way, or another tab's save is unresolved). */
  async flush(): Promise<void> {
    this.#timer = 0;
    const { store } = this.#d;
    if (this.#hold) return;
    if (this.#d.busy()) return this.schedule();
    if (store.revision === this.#savedRevision) return this.#mirror();
    const revision = store.revision;
    const head = await readHead();
    if (this.#fromElsewhere(head)) return this.#otherSaved(head!);
    const text = serialize(store.session);
    this.#texts.set(store.content, text);
    const record = newRecord(text, this.#tab);
    const target = await save(record);
    this.#target = target;
    if (target === 'none') {
      this.schedule(this.#retry);
      this.#retry = Math.min(RETRY_MAX, this.#retry * 2);
      this.#failed = true;
      this.#mirror();
      return;
    }
    this.#retry = RETRY_DELAY;
    this.#failed = false;
    this.#wrote(record, revision);
    if (target === 'indexeddb') await saveHistory(this.#history(record));
  }

  /** The synchronous save of `pagehide`: localStorage, only when something is unsaved and nobody saved over it. */
  saveSync(): void {
    const { store } = this.#d;
    if (this.#hold || store.revision === this.#savedRevision) return;
    const head = readLocalHead();
    if (head && head.savedAt > this.#baseAt && this.#fromElsewhere(head)) return;
    const record = newRecord(serialize(store.session), this.#tab);
    if (saveNow(record)) {
      this.#target = 'localstorage';
      this.#failed = false;
      this.#wrote(record, store.revision);
    }
  }

  #wrote(record: SavedRecord, revision: number): void {
    this.#stored = true;
    this.#baseId = recordId(record);
    this.#baseAt = record.savedAt;
    this.#savedRevision = revision;
    this.#baseRevision = revision;
    this.#channel?.postMessage({ type: 'saved', id: this.#baseId, tab: this.#tab });
    this.#mirror();
  }

  #fromElsewhere(head: SavedRecord | null): boolean {
    return head !== null && head.tab !== this.#tab && recordId(head) !== this.#baseId;
  }

  async #check(): Promise<void> {
    if (this.#hold) return;
    const head = await readHead();
    if (this.#fromElsewhere(head)) await this.#otherSaved(head!);
  }

  /** Another tab saved `head` over the record this tab started from. */
  async #otherSaved(head: SavedRecord): Promise<void> {
    const { store } = this.#d;
    if (this.#editedRevision <= this.#baseRevision) {
      // Nothing of this tab's own would be lost: show the other tab's version.
      try {
        const session = sessionFromJSON(head.text, store.session);
        this.quietly(() => {
          if (store.history.canUndo) store.open(session, 'Opened the version saved in another tab');
          else store.load(session);
        });
        this.#baseId = recordId(head);
        this.#baseAt = head.savedAt;
        this.#savedRevision = store.revision;
        this.#baseRevision = store.revision;
        this.#stored = true;
        showNotice({ id: 'other-tab', message: 'The document was changed in another tab; this tab now shows it.' });
        this.#mirror();
        return;
      } catch {
        /* a version this editor cannot open: ask, as for a conflict */
      }
    }
    this.#setHold(true);
    showNotice({
      id: 'other-tab',
      message:
        'The document was changed in another tab, and this tab has changes of its own. Nothing is saved until you choose.',
      actions: [
        { label: 'Open the other version', run: () => this.#resolve('theirs') },
        { label: 'Keep mine', run: () => this.#resolve('mine') },
      ],
    });
  }

  async #resolve(which: 'theirs' | 'mine'): Promise<void> {
    const { store } = this.#d;
    const head = await readHead();
    if (!head) return this.#setHold(false);
    if (which === 'theirs') {
      let session: ReturnType<typeof sessionFromJSON>;
      try {
        session = sessionFromJSON(head.text, store.session);
      } catch (e) {
        showNotice({
          id: 'other-tab',
          message: 'The other tab’s version cannot be opened here (it may be from a newer editor). Keep yours instead?',
          detail: e instanceof Error ? e.message : String(e),
          actions: [{ label: 'Keep mine', run: () => this.#resolve('mine') }],
        });
        return;
      }
      const key = await keepBackup(serialize(store.session), 'Your version in a tab, replaced by another tab’s');
      this.quietly(() => store.open(session, 'Opened the version saved in another tab'));
      this.#baseId = recordId(head);
      this.#baseAt = head.savedAt;
      this.#savedRevision = store.revision;
      this.#baseRevision = store.revision;
      this.#setHold(false);
      this.#noticeBackup(key, 'This tab now shows the other tab’s version (Undo goes back to yours).');
    } else {
      const key = await keepBackup(head.text, 'Another tab’s version, replaced by yours', head.savedAt);
      this.#baseId = recordId(head);
      this.#baseAt = head.savedAt;
      this.#setHold(false);
      this.#savedRevision = -1; // write now, even without a further change
      await this.flush();
      this.#noticeBackup(key, 'Your version is saved.');
    }
  }

  #noticeBackup(key: string | null, first: string): void {
    showNotice({
      id: 'backup',
      message: key
        ? `${first} The other version is kept as a backup.`
        : `${first} The other version could not be kept.`,
      actions: key ? [{ label: 'Export the backup', run: () => exportBackup(key), keep: true }] : [],
    });
  }

  #noticeSetAside(s: Restored['setAside'][number], older: boolean): void {
    const shows = older ? 'The editor opened the older copy it found instead.' : 'The editor opened the example.';
    const kept = s.backup
      ? 'It is kept, untouched, as a backup you can export.'
      : 'It could not be kept aside, so autosave is off in this tab.';
    showNotice({
      id: `set-aside-${s.backup ?? 'none'}`,
      message: `${s.message} ${kept} ${shows}`,
      detail: s.detail,
      actions: s.backup ? [{ label: 'Export the backup', run: () => exportBackup(s.backup!), keep: true }] : [],
    });
  }

  #setHold(on: boolean): void {
    this.#hold = on;
    if (on && this.#timer) clearTimeout(this.#timer);
    this.#mirror();
  }

  #mirror(): void {
    const d = this.#d.root.dataset;
    d.saved = String(this.#savedRevision);
    d.storage = this.#target;
    d.conflict = String(this.#hold);
    const clean = this.#d.store.revision === this.#savedRevision;
    const text = this.#hold
      ? 'Not saved (see the notice)'
      : clean
        ? this.#stored
          ? 'Saved'
          : ''
        : this.#failed
          ? 'Not saved'
          : 'Saving…';
    setText(this.#d.badge, text);
    this.#d.badge.title = this.#failed ? 'Saving failed in this browser; retrying' : 'Autosaved in this browser';
  }

  /** The document text of `content` (cached: the states of the history are immutable). */
  #text(content: Content, store: Store): string {
    let t = this.#texts.get(content);
    if (t === undefined) {
      t = serialize({ ...store.session, content });
      this.#texts.set(content, t);
    }
    return t;
  }

  /** The undo history to save with `record`: the newest steps within the bounds. */
  #history(record: SavedRecord) {
    const { store } = this.#d;
    const { past, presentLabel } = store.undoSteps;
    const out: { text: string; label: string }[] = [];
    let chars = record.text.length;
    for (let i = past.length - 1; i >= 0 && out.length < SAVED_UNDO_STEPS; i--) {
      const step = past[i] as Step<Content>;
      const text = this.#text(step.state, store);
      chars += text.length;
      if (chars > SAVED_UNDO_CHARS) break;
      out.unshift({ text, label: step.label });
    }
    return { recordId: recordId(record), tab: this.#tab, past: out, presentLabel, presentText: record.text };
  }
}

/** Downloads the backup `key` as a document file. */
export async function exportBackup(key: string): Promise<void> {
  const b: BackupRecord | undefined = (await listBackups()).find((r) => r.key === key);
  if (!b) return;
  const stamp = new Date(b.savedAt).toISOString().slice(0, 16).replace(/[:T]/g, '-');
  download(`hermite-backup-${stamp}.json`, new Blob([b.text], { type: 'application/json' }));
}
