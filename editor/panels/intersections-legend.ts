/**
 * Mirrors the intersections overlay into the page: the count beside its checkbox, a tooltip that says when a huge
 * document was searched only in part, and `data-intersections` (and `data-intersections-capped`) on `#editor` for
 * tests. Reads the overlay's memoized results, so a frame costs nothing more than the overlay already did.
 * @module
 */
import type { Store } from '../model/store.ts';
import { viewIntersections } from '../view/intersections-overlay.ts';
import type { Renderer } from '../view/renderer.ts';

const TITLE = 'Every crossing, touch and overlap end of the visible paths, found to ¼ pixel';

export function mirrorIntersections(root: HTMLElement, store: Store, renderer: Renderer): void {
  const count = document.getElementById('intersections-count');
  const check = document.getElementById('intersections-check');
  if (!store.overlays.intersections || store.mode !== 'spline' || renderer.top.width <= 0) {
    delete root.dataset.intersections;
    delete root.dataset.intersectionsCapped;
    if (count) count.textContent = '';
    if (check) check.title = TITLE;
    return;
  }
  const found = viewIntersections(store.session.content.doc, renderer.viewport);
  const n = String(found.items.length);
  if (root.dataset.intersections !== n) root.dataset.intersections = n;
  root.dataset.intersectionsCapped = String(found.capped);
  const text = found.capped ? `${n}, capped` : n;
  if (count && count.textContent !== text) count.textContent = text;
  if (check) {
    check.title = found.capped
      ? `${TITLE}. This document is large: only its first ${found.searched} of ${found.total} segments are searched.`
      : TITLE;
  }
}
