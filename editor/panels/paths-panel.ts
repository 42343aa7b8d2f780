/**
 * The paths panel and the document title: the document's paths, top of the drawing first, each with its visibility,
 * name, size, order buttons and delete; a click on a row makes the path active and selects its knots. The fill rule
 * of the active path, and a new empty path. Every change is an undoable command.
 * @module
 */
import type { EditorContext } from '../interact/context.ts';
import { selectKnots } from '../interact/selection.ts';
import type { Edit } from '../model/commands.ts';
import { subpathData } from '../model/io.ts';
import {
  addPath,
  deletePath,
  movePath,
  renamePath,
  setFillRule,
  setPathVisible,
  setTitle,
} from '../model/path-commands.ts';
import { selectedRefs } from '../model/paths.ts';
import type { Content, Doc, FillRule } from '../model/types.ts';
import { $ } from './dom.ts';

const plural = (n: number, what: string) => `${n} ${what}${n === 1 ? '' : 's'}`;

export class PathsPanel {
  readonly #ctx: EditorContext;
  readonly #el = {
    list: $('#paths-list', HTMLOListElement),
    add: $('#path-add', HTMLButtonElement),
    fillRule: $('#path-fill-rule', HTMLSelectElement),
    title: $('#doc-title', HTMLInputElement),
  };
  /** What the list shows (names, visibility, sizes, order, the active path): rebuilt only when it changes. */
  #shown = '';

  constructor(ctx: EditorContext) {
    this.#ctx = ctx;
    const el = this.#el;
    el.add.addEventListener('click', () => {
      this.#apply(addPath(ctx.store.content));
      ctx.setTool('pen');
    });
    el.fillRule.addEventListener('change', () => {
      const c = ctx.store.content;
      this.#apply(setFillRule(c, c.doc.active.path, el.fillRule.value as FillRule));
    });
    const commitTitle = () => {
      if (!this.#apply(setTitle(ctx.store.content, el.title.value))) el.title.value = ctx.store.content.doc.title;
    };
    el.title.addEventListener('change', commitTitle);
    el.title.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        commitTitle();
        el.title.blur();
      }
    });
  }

  #apply(edit: Edit | null): boolean {
    const ok = this.#ctx.store.apply(edit);
    if (ok) this.#ctx.announce(edit!.label);
    return ok;
  }

  /** Makes path i active and selects all its knots. */
  #selectPath(i: number): void {
    const p = this.#ctx.store.content.doc.paths[i];
    if (!p) return;
    const refs = p.subpaths.flatMap((s, sub) => s.knots.map((_, index) => ({ path: i, sub, index })));
    if (refs.length) selectKnots(this.#ctx, refs);
    this.#ctx.announce(`Selected ${p.name}: ${plural(refs.length, 'knot')}`);
  }

  #row(doc: Doc, i: number): HTMLLIElement {
    const ctx = this.#ctx;
    const p = doc.paths[i]!;
    const li = document.createElement('li');
    li.dataset.path = String(i);
    li.dataset.active = String(i === doc.active.path);
    const visible = document.createElement('input');
    visible.type = 'checkbox';
    visible.checked = p.visible;
    visible.setAttribute('aria-label', `Show ${p.name}`);
    visible.addEventListener('change', () => this.#apply(setPathVisible(ctx.store.content, i, visible.checked)));
    const name = document.createElement('input');
    name.type = 'text';
    name.value = p.name;
    name.setAttribute('aria-label', `Name of path ${i + 1}`);
    name.addEventListener('change', () => {
      if (!this.#apply(renamePath(ctx.store.content, i, name.value))) name.value = p.name;
    });
    name.addEventListener('focus', () => this.#selectPath(i));
    const knots = p.subpaths.reduce((n, s) => n + s.knots.length, 0);
    const count = document.createElement('span');
    count.className = 'count';
    count.textContent = `${p.subpaths.length}·${knots}`;
    count.title = `${plural(p.subpaths.length, 'subpath')}, ${plural(knots, 'knot')}, ${p.fillRule}`;
    const button = (text: string, label: string, run: () => void, disabled = false) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = text;
      b.title = label;
      b.setAttribute('aria-label', label);
      b.disabled = disabled;
      b.addEventListener('click', run);
      return b;
    };
    const n = doc.paths.length;
    li.append(
      visible,
      name,
      count,
      button('↑', `Raise ${p.name}`, () => this.#apply(movePath(ctx.store.content, i, i + 1)), i === n - 1),
      button('↓', `Lower ${p.name}`, () => this.#apply(movePath(ctx.store.content, i, i - 1)), i === 0),
      button('×', `Delete ${p.name}`, () => this.#apply(deletePath(ctx.store.content, i))),
    );
    li.addEventListener('click', (e) => {
      if (e.target === li || e.target === count) this.#selectPath(i);
    });
    return li;
  }

  update(): void {
    const { doc } = this.#ctx.store.content;
    const el = this.#el;
    if (document.activeElement !== el.title && el.title.value !== doc.title) el.title.value = doc.title;
    const active = doc.paths[doc.active.path];
    el.fillRule.disabled = !active;
    if (active && el.fillRule.value !== active.fillRule) el.fillRule.value = active.fillRule;
    const shown = JSON.stringify([
      doc.active.path,
      doc.paths.map((p) => [p.name, p.visible, p.fillRule, p.subpaths.length, p.subpaths.map((s) => s.knots.length)]),
    ]);
    if (shown === this.#shown) return;
    this.#shown = shown;
    // Top of the drawing first.
    const rows = doc.paths.map((_, i) => this.#row(doc, i)).reverse();
    el.list.replaceChildren(...rows);
  }
}

/** The document's paths as plain data, for the test hook (`window.__hermite.paths()`). */
export function pathsOf(
  doc: Doc,
): { name: string; visible: boolean; fillRule: string; subpaths: string[]; knots: number }[] {
  return doc.paths.map((p) => ({
    name: p.name,
    visible: p.visible,
    fillRule: p.fillRule,
    subpaths: p.subpaths.map((s) => subpathData([s])).filter((d) => d !== ''),
    knots: p.subpaths.reduce((n, s) => n + s.knots.length, 0),
  }));
}

/** The `data-*` mirrors of the paths: counts, the active subpath and the title. */
export function mirrorPaths(d: DOMStringMap, content: Content): void {
  const { doc } = content;
  d.paths = String(doc.paths.length);
  d.subpaths = String(doc.paths.reduce((n, p) => n + p.subpaths.length, 0));
  d.totalKnots = String(doc.paths.reduce((n, p) => n + p.subpaths.reduce((m, s) => m + s.knots.length, 0), 0));
  d.active = `${doc.active.path}.${doc.active.sub}`;
  d.selected = String(selectedRefs(doc, content.selection).length);
  d.title = doc.title;
}
