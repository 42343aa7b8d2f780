/**
 * Segment mode's panel, the TechNote demo: the tangent weight (1 to 3), the arrows' display scale, the Hermite ⇄
 * Bézier switch, the live blending-function plot with its t cursor and values, the basis matrix M and the numeric
 * geometry vector G (P0, P1, R0, R1 editable; B0…B3 read from `toBezier`).
 * @module
 */
import { BEZIER, blend, HERMITE } from 'hermite';
import type { EditorContext } from '../interact/context.ts';
import { builtSegment } from '../model/build.ts';
import { setBasis, setHandleScale, setSegmentVector, setWeight } from '../model/commands.ts';
import type { SegmentBasis } from '../model/types.ts';
import { Layer, observeSize } from '../view/layer.ts';
import { drawPlot, plotCurves } from '../view/plot.ts';
import { $, bindNumber, bindRadio, bindSlider, setNumber, setRadio, setSlider, setText } from './dom.ts';

type Key = 'p0' | 'p1' | 'r0' | 'r1';
const KEYS: readonly Key[] = ['p0', 'p1', 'r0', 'r1'];

export class SegmentPanel {
  readonly #ctx: EditorContext;
  readonly #plot: Layer;
  readonly #el = {
    weight: $('#weight', HTMLInputElement),
    weightValue: $('#weight-value', HTMLOutputElement),
    scale: $('#handle-scale', HTMLInputElement),
    scaleValue: $('#handle-scale-value', HTMLOutputElement),
    basis: $('#basis', HTMLElement),
    plot: $('#plot', HTMLCanvasElement),
    legend: $('#plot-legend', HTMLUListElement),
    point: $('#plot-point', HTMLElement),
    matrix: $('#matrix', HTMLTableElement),
    geometry: $('#geometry', HTMLTableSectionElement),
    hint: $('#geometry-hint', HTMLElement),
  };
  readonly #inputs = new Map<string, HTMLInputElement>();
  #drawn = '';
  #built = '';

  constructor(ctx: EditorContext) {
    this.#ctx = ctx;
    const { store } = ctx;
    const el = this.#el;
    const seal = () => store.seal();
    bindSlider(el.weight, (v, key) => store.apply(setWeight(store.content, v), key), seal);
    bindSlider(el.scale, (v, key) => store.apply(setHandleScale(store.content, v), key), seal);
    bindRadio(el.basis, 'basis', (b) => {
      if (store.apply(setBasis(store.content, b as SegmentBasis)))
        ctx.announce(b === 'bezier' ? 'Showing the Bézier control points' : 'Hermite only');
    });
    this.#plot = new Layer(el.plot, true);
    observeSize(el.plot, (w, h, device) => {
      this.#plot.resize(w, h, device);
      this.#drawn = '';
      this.update();
    });
  }

  /** Rebuilds the geometry rows when the basis changes. */
  #buildRows(basis: SegmentBasis): void {
    const el = this.#el;
    el.geometry.replaceChildren();
    this.#inputs.clear();
    const names = basis === 'bezier' ? ['B0', 'B1', 'B2', 'B3'] : ['P0', 'P1', 'R0', 'R1'];
    names.forEach((name, j) => {
      const tr = document.createElement('tr');
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = name;
      tr.append(th);
      for (const axis of [0, 1] as const) {
        const td = document.createElement('td');
        const input = document.createElement('input');
        input.type = 'number';
        input.step = '1';
        input.setAttribute('aria-label', `${name} ${axis === 0 ? 'x' : 'y'}`);
        if (basis === 'bezier') input.readOnly = true;
        else {
          const key = KEYS[j]!;
          input.id = `seg-${key}-${axis === 0 ? 'x' : 'y'}`;
          bindNumber(input, (v) => {
            const { store } = this.#ctx;
            const cur = store.content.doc.segment[key];
            const next: [number, number] = axis === 0 ? [v, cur[1]] : [cur[0], v];
            if (store.apply(setSegmentVector(store.content, key, next)))
              this.#ctx.announce(`${name} = (${next[0]}, ${next[1]})`);
          });
        }
        this.#inputs.set(`${j}:${axis}`, input);
        td.append(input);
        tr.append(td);
      }
      el.geometry.append(tr);
    });
    el.matrix.replaceChildren();
    const M = basis === 'bezier' ? BEZIER : HERMITE;
    const caption = document.createElement('caption');
    caption.textContent = basis === 'bezier' ? 'M = BEZIER' : 'M = HERMITE';
    el.matrix.append(caption);
    for (let r = 0; r < 4; r++) {
      const tr = document.createElement('tr');
      for (let c = 0; c < 4; c++) {
        const td = document.createElement('td');
        td.textContent = String(M[4 * r + c]).replace('-', '−');
        tr.append(td);
      }
      el.matrix.append(tr);
    }
  }

  update(): void {
    const { store, transient } = this.#ctx;
    const el = this.#el;
    const s = store.content.doc.segment;
    setSlider(el.weight, el.weightValue, s.weight);
    setSlider(el.scale, el.scaleValue, s.handleScale);
    setRadio(el.basis, 'basis', s.basis);
    if (this.#built !== s.basis) {
      this.#buildRows(s.basis);
      this.#built = s.basis;
    }
    const segment = builtSegment(s);
    const values =
      s.basis === 'bezier'
        ? Array.from(segment.toBezier())
        : [s.p0[0], s.p0[1], s.p1[0], s.p1[1], s.r0[0], s.r0[1], s.r1[0], s.r1[1]];
    for (let j = 0; j < 4; j++)
      for (const a of [0, 1] as const) setNumber(this.#inputs.get(`${j}:${a}`)!, values[2 * j + a]!);
    setText(
      el.hint,
      s.basis === 'bezier'
        ? `B1 = P0 + w·R0/3, B2 = P1 − w·R1/3 (w = ${s.weight.toFixed(2)}): the same cubic in the Bézier basis.`
        : s.weight === 1
          ? 'Edit P0, P1, R0 and R1 here or drag them on the canvas.'
          : `The curve uses w·R0 and w·R1 with w = ${s.weight.toFixed(2)} (dashed arrows).`,
    );
    const t = store.mode === 'segment' && transient.probe ? transient.probe.t : null;
    const key = `${s.basis}|${s.weight}|${t}|${this.#plot.width}x${this.#plot.height}`;
    if (key === this.#drawn) return;
    this.#drawn = key;
    const pal = this.#ctx.renderer.palette;
    drawPlot(this.#plot, pal, s.basis, s.weight, t);
    el.plot.dataset.t = t === null ? '' : String(t);
    const curves = plotCurves(s.basis, s.weight, pal);
    const items = curves.map((c) => {
      const li = document.createElement('li');
      const sw = document.createElement('span');
      sw.className = c.dashed ? 'swatch dashed' : 'swatch';
      sw.style.borderColor = c.color;
      const name = document.createElement('span');
      name.textContent = c.name;
      const value = document.createElement('span');
      value.className = 'value';
      value.textContent = t === null ? '—' : c.at(t).toFixed(3);
      li.append(sw, name, value);
      return li;
    });
    el.legend.replaceChildren(...items);
    if (t === null)
      setText(el.point, 'Move the pointer over the canvas: the cursor follows the nearest point of the curve.');
    else {
      const p = segment.point(t);
      const b = blend(HERMITE, t);
      el.plot.dataset.blend = Array.from(b, (v) => v.toFixed(6)).join(',');
      setText(el.point, `t = ${t.toFixed(3)} → P(t) = (${p[0]!.toFixed(1)}, ${p[1]!.toFixed(1)})`);
    }
  }
}
