/**
 * Selecting knots anywhere in the document: the knot under the pointer in any visible subpath, the knots in a box,
 * and the selection changes themselves (which may move the active subpath to the knot chosen, without an undo
 * step).
 * @module
 */
import { allRefs, knotAt, sameRef, selectedRefs, selectRefs } from '../model/paths.ts';
import type { KnotRef, Session } from '../model/types.ts';
import { type ScreenPoint, type Viewport, worldXYToScreen } from '../view/viewport.ts';
import type { EditorContext } from './context.ts';

/** The nearest knot of a visible subpath within `radius` CSS pixels of `p` (the active subpath's on a tie). */
export function hitKnotRef(session: Session, view: Viewport, p: ScreenPoint, radius: number): KnotRef | null {
  const { doc } = session.content;
  let best: KnotRef | null = null;
  let bestD = radius;
  for (const r of allRefs(doc)) {
    const k = knotAt(doc, r)!;
    const s = worldXYToScreen(view, k.x, k.y);
    const onActive = r.path === doc.active.path && r.sub === doc.active.sub;
    const d = Math.hypot(s.x - p.x, s.y - p.y) - (onActive ? 1 : 0);
    if (d <= bestD) {
      bestD = d;
      best = r;
    }
  }
  return best;
}

/** The knots of visible subpaths inside the world box with corners a and b. */
export function refsInBox(session: Session, a: readonly [number, number], b: readonly [number, number]): KnotRef[] {
  const { doc } = session.content;
  const [x0, x1] = [Math.min(a[0], b[0]), Math.max(a[0], b[0])];
  const [y0, y1] = [Math.min(a[1], b[1]), Math.max(a[1], b[1])];
  return allRefs(doc).filter((r) => {
    const k = knotAt(doc, r)!;
    return k.x >= x0 && k.x <= x1 && k.y >= y0 && k.y <= y1;
  });
}

/** The knots selected now (one knot of the active subpath, or many). */
export function currentRefs(ctx: EditorContext): KnotRef[] {
  const c = ctx.store.content;
  return selectedRefs(c.doc, c.selection);
}

/** Selects exactly these knots (none clears the selection), without an undo step. */
export function selectKnots(ctx: EditorContext, refs: readonly KnotRef[]): void {
  const c = ctx.store.content;
  if (refs.length === 0) {
    ctx.store.select(null);
    return;
  }
  ctx.store.reselect(selectRefs(c.doc, refs));
}

/** Adds the knot to the selection, or removes it when it is selected (Shift-click). */
export function toggleKnot(ctx: EditorContext, ref: KnotRef): void {
  const refs = currentRefs(ctx);
  const has = refs.some((r) => sameRef(r, ref));
  selectKnots(ctx, has ? refs.filter((r) => !sameRef(r, ref)) : [...refs, ref]);
}

export function isSelected(ctx: EditorContext, ref: KnotRef): boolean {
  return currentRefs(ctx).some((r) => sameRef(r, ref));
}
