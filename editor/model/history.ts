/**
 * Undo and redo over immutable states. Steps that share a merge key (one drag, one slider gesture) collapse into a
 * single step until {@link History.seal} is called; at most {@link HISTORY_LIMIT} steps are kept.
 * @module
 */

/** The number of undo steps kept; older ones are dropped. */
export const HISTORY_LIMIT = 1000;

/** One undo step: the state it returns to, and what it did. */
export interface Step<T> {
  readonly state: T;
  /** What the step did, for "Undo …". */
  readonly label: string;
}

export class History<T> {
  #past: Step<T>[] = [];
  #future: Step<T>[] = [];
  #present: T;
  #presentLabel = '';
  #mergeKey: string | null = null;
  readonly #limit: number;

  constructor(initial: T, limit = HISTORY_LIMIT) {
    this.#present = initial;
    this.#limit = limit;
  }

  get present(): T {
    return this.#present;
  }

  get canUndo(): boolean {
    return this.#past.length > 0;
  }

  get canRedo(): boolean {
    return this.#future.length > 0;
  }

  /** The number of steps that can be undone. */
  get depth(): number {
    return this.#past.length;
  }

  /** The label of the step that undo would revert, or null. */
  get undoLabel(): string | null {
    return this.#past.length ? this.#presentLabel : null;
  }

  /** The label of the step that redo would replay, or null. */
  get redoLabel(): string | null {
    return this.#future.at(-1)?.label ?? null;
  }

  /**
   * Makes `state` the present as a new step. With the `mergeKey` of the previous, unsealed step it replaces that
   * step instead, so the whole gesture undoes at once. Clears the redo list.
   */
  push(state: T, label: string, mergeKey: string | null = null): void {
    if (mergeKey === null || mergeKey !== this.#mergeKey) {
      this.#past.push({ state: this.#present, label: this.#presentLabel });
      if (this.#past.length > this.#limit) this.#past.shift();
    }
    this.#present = state;
    this.#presentLabel = label;
    this.#future = [];
    this.#mergeKey = mergeKey;
  }

  /** Replaces the present without a step (a selection change), keeping the undo and redo lists. */
  replace(state: T): void {
    this.#present = state;
  }

  /** Ends the current gesture: the next push makes a new step even with the same merge key. */
  seal(): void {
    this.#mergeKey = null;
  }

  /** Forgets every step (a document opened from storage starts a fresh history). */
  reset(state: T): void {
    this.#past = [];
    this.#future = [];
    this.#present = state;
    this.#presentLabel = '';
    this.#mergeKey = null;
  }

  /** The steps that undo returns to, oldest first, and the label of the present (for saving the history). */
  get steps(): { readonly past: readonly Step<T>[]; readonly presentLabel: string } {
    return { past: this.#past, presentLabel: this.#presentLabel };
  }

  /**
   * Puts back saved undo steps below the present (a reload): the newest {@link HISTORY_LIMIT} of `past` are kept, the
   * redo list is cleared, and the next push makes a new step.
   */
  restore(past: readonly Step<T>[], presentLabel: string): void {
    this.#past = past.slice(-this.#limit);
    this.#future = [];
    this.#presentLabel = presentLabel;
    this.#mergeKey = null;
  }

  /** Steps back; returns the label of the undone step, or null when there is nothing to undo. */
  undo(): string | null {
    const step = this.#past.pop();
    if (!step) return null;
    this.#mergeKey = null;
    const label = this.#presentLabel;
    this.#future.push({ state: this.#present, label });
    this.#present = step.state;
    this.#presentLabel = step.label;
    return label;
  }

  /** Steps forward; returns the label of the redone step, or null when there is nothing to redo. */
  redo(): string | null {
    const step = this.#future.pop();
    if (!step) return null;
    this.#mergeKey = null;
    this.#past.push({ state: this.#present, label: this.#presentLabel });
    this.#present = step.state;
    this.#presentLabel = step.label;
    return step.label;
  }
}
