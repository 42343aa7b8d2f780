/**
 * Spline mode's panel: the rule, α, cardinal tension and closure of the spline, and the selected knot's continuity
 * mode, the class the library measures there, numeric position, height z (the 3D sweep) and tangents, and its T, C and B sliders.
 * @module
 */
import { TANGENT_METHODS, type TangentMethod } from 'hermite';
import type { Actions } from '../interact/actions.ts';
import type { EditorContext } from '../interact/context.ts';
import { built, isJoin, RULE_NAMES, spacing } from '../model/build.ts';
import {
  moveKnot,
  setAlpha,
  setCardinalTension,
  setClosed,
  setKnotTCB,
  setKnotZ,
  setRule,
  setTangent,
  type TCBKey,
} from '../model/commands.ts';
import type { KnotMode, SplineModel } from '../model/types.ts';
import { formatLength } from '../view/overlays.ts';
import { $, bindNumber, bindRadio, bindSlider, setNumber, setRadio, setSlider, setText } from './dom.ts';

const RULE_HINTS: Readonly<Record<TangentMethod, string>> = {
  'catmull-rom': 'Local, C1: each tangent from the two neighbours, weighted by the knot spacing.',
  cardinal: 'Catmull–Rom tangents scaled by 1 − tension (0: Catmull–Rom, 1: zero tangents).',
  'kochanek-bartels': 'Local; each knot has its own tension, continuity and bias (sliders below).',
  natural: 'Global C2: one tridiagonal solve; moving one knot moves every segment a little.',
  monotone: 'PCHIP per coordinate: no overshoot in x or y between neighbouring knots.',
  akima: 'Akima 1970: slopes weighted to resist wiggles near outliers.',
  makima: 'Modified Akima: also avoids overshoot on flat runs.',
  'finite-difference': 'The mean of the two chord velocities at each knot.',
};

/** The summary's arc length is measured this long after the last edit, milliseconds. */
const LENGTH_DELAY = 120;
/** Accuracy of the summary's arc length, world units: finer than the one decimal shown. */
const LENGTH_ACCURACY = 1e-3;

export class SplinePanel {
  readonly #ctx: EditorContext;
  readonly #el = {
    rule: $('#rule', HTMLSelectElement),
    ruleHint: $('#rule-hint', HTMLElement),
    alpha: $('#alpha', HTMLInputElement),
    alphaValue: $('#alpha-value', HTMLOutputElement),
    tension: $('#tension', HTMLInputElement),
    tensionValue: $('#tension-value', HTMLOutputElement),
    closed: $('#closed', HTMLInputElement),
    info: $('#spline-info', HTMLElement),
    empty: $('#knot-empty', HTMLElement),
    fields: $('#knot-fields', HTMLFieldSetElement),
    name: $('#knot-name', HTMLElement),
    cls: $('#knot-class', HTMLElement),
    mode: $('#knot-mode', HTMLElement),
    x: $('#knot-x', HTMLInputElement),
    y: $('#knot-y', HTMLInputElement),
    z: $('#knot-z', HTMLInputElement),
    inX: $('#knot-in-x', HTMLInputElement),
    inY: $('#knot-in-y', HTMLInputElement),
    outX: $('#knot-out-x', HTMLInputElement),
    outY: $('#knot-out-y', HTMLInputElement),
    tcbHint: $('#tcb-hint', HTMLElement),
    tcbBox: $('#tcb', HTMLElement),
    tcbOff: $('#tcb-off', HTMLElement),
    tensionRow: $('#tension-row', HTMLElement),
    remove: $('#knot-delete', HTMLButtonElement),
  };
  readonly #tcb: Record<TCBKey, [HTMLInputElement, HTMLOutputElement]> = {
    tension: [$('#knot-tension', HTMLInputElement), $('#knot-tension-value', HTMLOutputElement)],
    continuity: [$('#knot-continuity', HTMLInputElement), $('#knot-continuity-value', HTMLOutputElement)],
    bias: [$('#knot-bias', HTMLInputElement), $('#knot-bias-value', HTMLOutputElement)],
  };

  constructor(ctx: EditorContext, actions: Actions) {
    this.#ctx = ctx;
    const { store } = ctx;
    const el = this.#el;
    for (const m of TANGENT_METHODS) {
      const o = document.createElement('option');
      o.value = m;
      o.textContent = RULE_NAMES[m];
      el.rule.append(o);
    }
    const announce = (ok: boolean, label: () => string) => {
      if (ok) ctx.announce(label());
    };
    el.rule.addEventListener('change', () => {
      const edit = setRule(store.content, el.rule.value as TangentMethod);
      announce(store.apply(edit), () => `Rule: ${RULE_NAMES[el.rule.value as TangentMethod]}`);
    });
    const seal = () => store.seal();
    bindSlider(el.alpha, (v, key) => store.apply(setAlpha(store.content, v), key), seal);
    bindSlider(el.tension, (v, key) => store.apply(setCardinalTension(store.content, v), key), seal);
    el.closed.addEventListener('change', () => {
      announce(store.apply(setClosed(store.content, el.closed.checked)), () =>
        el.closed.checked ? 'Closed' : 'Opened',
      );
    });
    bindRadio(el.mode, 'mode', (mode) => actions.setKnotMode(mode as KnotMode));
    const index = () => {
      const s = store.content.selection;
      return s && 'index' in s ? s.index : -1;
    };
    const knot = () => store.content.doc.spline.knots[index()];
    bindNumber(el.x, (v) => store.apply(moveKnot(store.content, index(), [v, knot()!.y])));
    bindNumber(el.y, (v) => store.apply(moveKnot(store.content, index(), [knot()!.x, v])));
    bindNumber(el.z, (v) =>
      announce(store.apply(setKnotZ(store.content, index(), v)), () => `Set the height of P${index()} to ${v}`),
    );
    const tangentField = (side: 'in' | 'out', axis: 0 | 1) => (v: number) => {
      const spline = built(store.content.doc.spline).spline;
      if (!spline) return;
      const t = Array.from(side === 'in' ? spline.inTangent(index()) : spline.outTangent(index()));
      t[axis] = v;
      announce(
        store.apply(setTangent(store.content, index(), side, [t[0]!, t[1]!])),
        () => `Set the ${side} tangent of P${index()}`,
      );
    };
    bindNumber(el.inX, tangentField('in', 0));
    bindNumber(el.inY, tangentField('in', 1));
    bindNumber(el.outX, tangentField('out', 0));
    bindNumber(el.outY, tangentField('out', 1));
    for (const key of ['tension', 'continuity', 'bias'] as const) {
      const [input] = this.#tcb[key];
      bindSlider(input, (v, mk) => store.apply(setKnotTCB(store.content, index(), key, v), mk), seal);
    }
    el.remove.addEventListener('click', () => actions.deleteSelection(false));
  }

  #lengthTimer = 0;

  /** The summary line; its arc length waits for edits to settle (measuring a long spline costs milliseconds). */
  #info(model: SplineModel): void {
    const b = built(model);
    const warn = b.warning ? ` — ${b.warning}` : '';
    const head = `${model.knots.length} knots · ${b.spline?.segmentCount ?? 0} segments`;
    setText(this.#el.info, `${head}${warn}`);
    clearTimeout(this.#lengthTimer);
    if (!b.spline) return;
    const spline = b.spline;
    const measure = () => {
      if (built(this.#ctx.store.content.doc.spline).spline !== spline) return;
      if (this.#ctx.dragging) {
        this.#lengthTimer = window.setTimeout(measure, LENGTH_DELAY);
        return;
      }
      setText(this.#el.info, `${head} · length ${formatLength(spline.length(LENGTH_ACCURACY))}${warn}`);
    };
    this.#lengthTimer = window.setTimeout(measure, LENGTH_DELAY);
  }

  update(): void {
    const { store } = this.#ctx;
    const el = this.#el;
    const model = store.content.doc.spline;
    const b = built(model);
    if (el.rule.value !== model.rule) el.rule.value = model.rule;
    setText(el.ruleHint, RULE_HINTS[model.rule]);
    setSlider(el.alpha, el.alphaValue, model.alpha);
    setSlider(el.tension, el.tensionValue, model.tension);
    el.tensionRow.hidden = model.rule !== 'cardinal';
    el.closed.checked = model.closed;
    el.closed.disabled = model.knots.length < 3 && !model.closed;
    this.#info(model);

    const sel = store.content.selection;
    const i = sel && 'index' in sel ? sel.index : -1;
    const k = model.knots[i];
    el.fields.disabled = !k;
    el.empty.hidden = !!k;
    el.fields.hidden = !k;
    if (!k) return;
    setText(el.name, `P${i}${sel?.kind === 'knot' ? '' : ` · ${sel?.kind} handle`}`);
    const n = model.knots.length;
    const cls = isJoin(b, i, n) ? b.spline!.continuityAt(i) : null;
    setText(el.cls, cls ? `library: ${cls}` : 'end knot');
    el.cls.className = `chip ${cls ? cls.toLowerCase() : ''}`;
    setRadio(el.mode, 'mode', k.mode);
    setNumber(el.x, k.x);
    setNumber(el.y, k.y);
    setNumber(el.z, k.z);
    const spline = b.spline;
    const [hIn, hOut] = spline ? spacing(b.knots, n, b.closed, i) : [null, null];
    const tin = spline && hIn !== null ? spline.inTangent(i) : null;
    const tout = spline && hOut !== null ? spline.outTangent(i) : null;
    setNumber(el.inX, tin?.[0] ?? null);
    setNumber(el.inY, tin?.[1] ?? null);
    setNumber(el.outX, tout?.[0] ?? null);
    setNumber(el.outY, tout?.[1] ?? null);
    el.inX.disabled = el.inY.disabled = tin === null;
    el.outX.disabled = el.outY.disabled = tout === null;
    const kb = model.rule === 'kochanek-bartels';
    el.tcbBox.hidden = !kb;
    el.tcbOff.hidden = kb;
    for (const key of ['tension', 'continuity', 'bias'] as const) {
      const [input, output] = this.#tcb[key];
      setSlider(input, output, k[key]);
      input.disabled = !kb || k.mode !== 'auto';
    }
    setText(
      el.tcbHint,
      !kb
        ? 'T, C and B apply with the Kochanek–Bartels rule.'
        : k.mode !== 'auto'
          ? 'This knot is manual: choose Auto to use T, C and B.'
          : 'They change only the two segments that meet here.',
    );
  }
}
