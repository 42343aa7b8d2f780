/**
 * The Edit menu of the top bar: copy, cut, paste, duplicate, select all, join, split, reverse, make straight and
 * delete, the same actions as their keys.
 * @module
 */
import type { Actions } from '../interact/actions.ts';
import { $, bindMenu } from './dom.ts';

export class EditMenu {
  constructor(actions: Actions) {
    const button = $('#edit-button', HTMLButtonElement);
    const menu = $('#edit-menu', HTMLElement);
    const close = bindMenu(button, menu);
    const run: Record<string, () => void> = {
      copy: () => void actions.copy(),
      cut: () => void actions.copy(true),
      paste: () => void actions.paste(),
      duplicate: () => actions.duplicate(),
      'select-all': () => actions.selectAll(),
      join: () => actions.join(),
      split: () => actions.split(),
      'split-intersections': () => actions.splitAtIntersections(),
      reverse: () => actions.reverse(),
      straighten: () => actions.straighten(),
      delete: () => actions.deleteSelection(false),
    };
    for (const item of menu.querySelectorAll<HTMLButtonElement>('button[data-edit]')) {
      item.addEventListener('click', () => {
        close();
        run[item.dataset.edit!]?.();
      });
    }
  }
}
