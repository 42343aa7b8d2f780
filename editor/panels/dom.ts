/**
 * DOM helpers for the panels. Text from documents and files only ever reaches the page through `textContent` and
 * form values, never as markup.
 * @module
 */

export function $<T extends Element>(selector: string, type: abstract new () => T, root: ParentNode = document): T {
  const el = root.querySelector(selector);
  if (!(el instanceof type)) throw new Error(`The page lacks ${selector}`);
  return el;
}

export function setText(el: Element, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

/** Sets a number input unless the user is typing in it. */
export function setNumber(input: HTMLInputElement, value: number | null, digits = 3): void {
  const text = value === null || !Number.isFinite(value) ? '' : String(Number(value.toFixed(digits)));
  input.dataset.value = text; // what a cleared field goes back to (restoreBlank)
  if (document.activeElement === input) return;
  if (input.value !== text) input.value = text;
}

/**
 * A number field left empty (or unreadable) gets back the value the model last gave it (`data-value`, kept by
 * {@link setNumber}); true when it did, so the caller applies nothing.
 */
export function restoreBlank(input: HTMLInputElement): boolean {
  if (input.value.trim() !== '' && Number.isFinite(input.valueAsNumber)) return false;
  input.value = input.dataset.value ?? '';
  return true;
}

/** Sets a range input and its output. */
export function setSlider(input: HTMLInputElement, output: HTMLOutputElement, value: number, digits = 2): void {
  const text = String(value);
  if (input.value !== text && document.activeElement !== input) input.value = text;
  const shown = value.toFixed(digits);
  if (output.value !== shown) output.value = shown;
  input.setAttribute('aria-valuetext', shown);
}

/**
 * Binds a slider to a command: every `input` event applies it, merged into one undo step until `change` (the end of
 * the drag or of the key press) seals the step.
 */
export function bindSlider(
  input: HTMLInputElement,
  apply: (value: number, mergeKey: string) => void,
  seal: () => void,
): void {
  let key = '';
  let n = 0;
  const fresh = () => {
    key = `slider:${input.id}:${++n}`;
  };
  fresh();
  input.addEventListener('input', () => apply(input.valueAsNumber, key));
  input.addEventListener('change', () => {
    seal();
    fresh();
  });
}

/** Binds a number field: Enter or leaving the field commits it. */
export function bindNumber(input: HTMLInputElement, apply: (value: number) => void): void {
  input.addEventListener('change', () => {
    if (!restoreBlank(input)) apply(input.valueAsNumber);
  });
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') input.dispatchEvent(new Event('change'));
  });
}

/**
 * A segmented control: a group of toggle buttons (`aria-pressed`) of which one is on. Marks the button whose
 * `data-*` value is `value`; only that one is in the Tab order, the arrow keys move within the group.
 */
export function setRadio(group: HTMLElement, attr: string, value: string | null): void {
  for (const b of group.querySelectorAll<HTMLButtonElement>('button')) {
    const on = b.dataset[attr] === value;
    b.setAttribute('aria-pressed', String(on));
    b.tabIndex = on || (value === null && b === group.firstElementChild) ? 0 : -1;
  }
}

/** Segmented-control behaviour: click picks, arrow keys move between the buttons and pick. */
export function bindRadio(group: HTMLElement, attr: string, pick: (value: string) => void): void {
  const buttons = () => [...group.querySelectorAll<HTMLButtonElement>('button')];
  group.addEventListener('click', (e) => {
    const b = (e.target as Element).closest('button');
    if (b instanceof HTMLButtonElement && b.dataset[attr]) pick(b.dataset[attr]);
  });
  group.addEventListener('keydown', (e) => {
    if (!['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown'].includes(e.key)) return;
    const list = buttons();
    const at = list.indexOf(document.activeElement as HTMLButtonElement);
    if (at < 0) return;
    const next = list[(at + (e.key === 'ArrowLeft' || e.key === 'ArrowUp' ? list.length - 1 : 1)) % list.length]!;
    next.focus();
    if (next.dataset[attr]) pick(next.dataset[attr]);
    e.preventDefault();
    e.stopPropagation();
  });
}

/** Saves `blob` as a file named `name` (a temporary link; the object URL is revoked after the download starts). */
export function download(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.rel = 'noopener';
  a.style.display = 'none';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/**
 * A drop-down menu of the top bar: the button opens and closes it (focusing its first item), Esc closes it back to
 * the button, a press outside any menu closes it. Returns the function that closes it.
 */
export function bindMenu(button: HTMLButtonElement, menu: HTMLElement): () => void {
  const close = () => {
    menu.hidden = true;
    button.setAttribute('aria-expanded', 'false');
  };
  // The ARIA menu pattern: arrows move between the items (wrapping), Home and End go to the first and last, Tab and
  // Escape close the menu; only the focused item is in the Tab order.
  const items = () => [...menu.querySelectorAll<HTMLButtonElement>('[role="menuitem"]')];
  for (const b of items()) b.tabIndex = -1;
  const focusItem = (i: number) => {
    const list = items();
    list[((i % list.length) + list.length) % list.length]?.focus();
  };
  button.addEventListener('click', () => {
    const open = menu.hidden;
    menu.hidden = !open;
    button.setAttribute('aria-expanded', String(open));
    if (open) focusItem(0);
  });
  menu.addEventListener('keydown', (e) => {
    const list = items();
    const at = list.indexOf(document.activeElement as HTMLButtonElement);
    const moves: Record<string, () => void> = {
      ArrowDown: () => focusItem(at + 1),
      ArrowUp: () => focusItem(at - 1),
      Home: () => focusItem(0),
      End: () => focusItem(list.length - 1),
    };
    if (e.key === 'Escape') {
      close();
      button.focus();
      e.stopPropagation();
    } else if (e.key === 'Tab') close();
    else if (moves[e.key]) {
      moves[e.key]!();
      e.preventDefault();
      e.stopPropagation();
    }
  });
  button.addEventListener('keydown', (e) => {
    if (e.key !== 'ArrowDown' && e.key !== 'ArrowUp') return;
    e.preventDefault();
    menu.hidden = false;
    button.setAttribute('aria-expanded', 'true');
    focusItem(e.key === 'ArrowDown' ? 0 : -1);
  });
  document.addEventListener('pointerdown', (e) => {
    if (!(e.target as Element).closest('.menu')) close();
  });
  return close;
}
