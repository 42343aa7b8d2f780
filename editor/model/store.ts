/**
 * The one place the session changes. Document edits go through {@link Store.apply} as commands and are undoable;
 * selection, mode, view and overlay changes are saved but not undoable. Listeners learn what kind of thing changed.
 * @module
 */
import type { Edit } from './commands.ts';
import { History, type Step } from './history.ts';
import type { Content, GraphWindow, Mode, Overlays, Selection, Session, Sweep3dSettings, ViewModel } from './types.ts';

/** What a change touched, so listeners redraw only what depends on it. */
export type Change = 'content' | 'selection' | 'mode' | 'view' | 'overlays' | 'load';

export type Listener = (change: Change, label: string | null) => void;

export class Store {
  readonly #history: History<Content>;
  #mode: Mode;
  #views: Session['views'];
  #overlays: Overlays;
  #graph: GraphWindow | null;
  #dock3d: boolean;
  #sweep3d: Sweep3dSettings | null;
  #revision = 0;
  readonly #listeners = new Set<Listener>();

  constructor(session: Session) {
    this.#history = new History(session.content);
    this.#mode = session.mode;
    this.#views = session.views;
    this.#overlays = session.overlays;
    this.#graph = session.graph ?? null;
    this.#dock3d = session.dock3d ?? false;
    this.#sweep3d = session.sweep3d ?? null;
  }

  get session(): Session {
    return {
      content: this.#history.present,
      mode: this.#mode,
      views: this.#views,
      overlays: this.#overlays,
      graph: this.#graph,
      dock3d: this.#dock3d,
      sweep3d: this.#sweep3d,
    };
  }

  /** The 3D dock's frames and radius (saved with the session; null until the user picks them). */
  get sweep3d(): Sweep3dSettings | null {
    return this.#sweep3d;
  }

  setSweep3d(settings: Sweep3dSettings): void {
    const s = this.#sweep3d;
    if (s && s.frames === settings.frames && s.radius === settings.radius) return;
    this.#sweep3d = settings;
    this.#emit('view');
  }

  /** Whether the 3D dock is open (saved, so a reload reopens it). */
  get dock3d(): boolean {
    return this.#dock3d;
  }

  setDock3d(open: boolean): void {
    if (open === this.#dock3d) return;
    this.#dock3d = open;
    this.#emit('view');
  }

  /** Graph mode's window (null until it is first framed). */
  get graph(): GraphWindow | null {
    return this.#graph;
  }

  setGraph(window: GraphWindow): void {
    const g = this.#graph;
    if (g && (Object.keys(window) as (keyof GraphWindow)[]).every((k) => g[k] === window[k])) return;
    this.#graph = window;
    this.#emit('view');
  }

  get content(): Content {
    return this.#history.present;
  }

  get mode(): Mode {
    return this.#mode;
  }

  get overlays(): Overlays {
    return this.#overlays;
  }

  get view(): ViewModel | null {
    return this.#views[this.#mode] ?? null;
  }

  /** Increases with every saved change; the autosave compares it with the last revision written. */
  get revision(): number {
    return this.#revision;
  }

  get history(): Pick<History<Content>, 'canUndo' | 'canRedo' | 'undoLabel' | 'redoLabel' | 'depth'> {
    return this.#history;
  }

  /** The undo steps below the present, oldest first, and the present's label (for saving the history). */
  get undoSteps(): { readonly past: readonly Step<Content>[]; readonly presentLabel: string } {
    return this.#history.steps;
  }

  /** Puts back undo steps saved by an earlier page (a reload); not a change of the document. */
  restoreUndo(past: readonly Step<Content>[], presentLabel: string): void {
    this.#history.restore(past, presentLabel);
    this.#emit('selection');
  }

  subscribe(listener: Listener): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  #emit(change: Change, label: string | null = null): void {
    this.#revision++;
    for (const l of this.#listeners) l(change, label);
  }

  /** Applies a command's result as an undo step (merged with the previous one of the same `mergeKey`). */
  apply(edit: Edit | null, mergeKey: string | null = null): boolean {
    if (!edit) return false;
    this.#history.push(edit.content, edit.label, mergeKey);
    this.#emit('content', edit.label);
    return true;
  }

  /** Ends a gesture: the next command makes a new undo step. */
  seal(): void {
    this.#history.seal();
  }

  undo(): string | null {
    const label = this.#history.undo();
    if (label !== null) this.#emit('content', `Undid: ${label}`);
    return label;
  }

  redo(): string | null {
    const label = this.#history.redo();
    if (label !== null) this.#emit('content', `Redid: ${label}`);
    return label;
  }

  select(selection: Selection): void {
    const c = this.#history.present;
    if (JSON.stringify(c.selection) === JSON.stringify(selection)) return;
    this.#history.replace({ ...c, selection });
    this.#emit('selection');
  }

  /**
   * Changes the selection and the active subpath without an undo step (a click on a knot of another subpath):
   * `content` must differ from the present only in `selection`, `doc.active` and the `doc.spline` that follows it.
   */
  reselect(content: Content): void {
    const c = this.#history.present;
    if (c.doc === content.doc && JSON.stringify(c.selection) === JSON.stringify(content.selection)) return;
    this.#history.replace(content);
    this.#emit('selection');
  }

  setMode(mode: Mode): void {
    if (mode === this.#mode) return;
    this.#mode = mode;
    this.#history.seal();
    const c = this.#history.present;
    if (c.selection) this.#history.replace({ ...c, selection: null });
    this.#emit('mode');
  }

  setView(view: ViewModel): void {
    const v = this.#views[this.#mode];
    if (v && v.cx === view.cx && v.cy === view.cy && v.scale === view.scale) return;
    this.#views = { ...this.#views, [this.#mode]: view };
    this.#emit('view');
  }

  setOverlay(key: keyof Overlays, on: boolean): void {
    if (this.#overlays[key] === on) return;
    this.#overlays = { ...this.#overlays, [key]: on };
    this.#emit('overlays');
  }

  /** Replaces the whole session (opened from storage): a fresh history. */
  load(session: Session): void {
    this.#history.reset(session.content);
    this.#mode = session.mode;
    this.#views = session.views;
    this.#overlays = session.overlays;
    this.#graph = session.graph ?? null;
    this.#dock3d = session.dock3d ?? false;
    this.#emit('load');
  }

  /** Opens an imported session as one undoable step; mode, view and overlays follow it. */
  open(session: Session, label: string): void {
    this.#history.seal();
    this.#history.push(session.content, label);
    this.#history.seal();
    this.#mode = session.mode;
    this.#views = session.views;
    this.#overlays = session.overlays;
    this.#graph = session.graph ?? this.#graph;
    this.#emit('load', label);
  }
}
