/**
 * Graph mode's Easing section, as cubic-bezier.com users expect it: the shown segment as CSS `cubic-bezier()` (copy
 * button), presets (the CSS keywords, exact; back and elastic approximations with their computed error) applied to
 * the channel as one undoable edit, a comparison with a second easing (a preset or the channel itself), drawn in the
 * unit square, and an animated preview: boxes moving with each easing beside a linear one (requestAnimationFrame,
 * stopped while the panel or the tab is hidden, or when paused).
 * @module
 */
import { toCSSCubicBezier } from 'hermite';
import {
  applyPreset,
  channelEasing,
  type EasingFn,
  easingPreset,
  easingPresets,
  segmentEasing,
} from '../model/easing.ts';
import type { Store } from '../model/store.ts';
import type { Channel, TrackKey } from '../model/types.ts';
import { type Palette, readPalette } from '../view/palette.ts';
import { $, setText } from './dom.ts';

/** One preview pass: 1.6 s of motion, then 0.6 s at the end. */
const MOVE_MS = 1600;
const HOLD_MS = 600;

export interface EasingHost {
  readonly store: Store;
  readonly announce: (msg: string) => void;
  readonly channel: () => Channel;
  readonly selected: () => readonly number[];
}

export class EasingPanel {
  readonly #host: EasingHost;
  readonly #root = $('#editor', HTMLElement);
  readonly #section = $('#easing-section', HTMLElement);
  readonly #el = {
    plot: $('#easing-plot', HTMLCanvasElement),
    css: $('#easing-css', HTMLInputElement),
    copy: $('#easing-copy', HTMLButtonElement),
    cssHint: $('#easing-css-hint', HTMLElement),
    preset: $('#easing-preset', HTMLSelectElement),
    apply: $('#easing-apply', HTMLButtonElement),
    presetHint: $('#easing-preset-hint', HTMLElement),
    compare: $('#easing-compare', HTMLSelectElement),
    laneA: $('#easing-lane-a', HTMLElement),
    laneB: $('#easing-lane-b', HTMLElement),
    rowB: $('#easing-lane-b-row', HTMLElement),
    boxA: $('#easing-box-a', HTMLElement),
    boxB: $('#easing-box-b', HTMLElement),
    boxLinear: $('#easing-box-linear', HTMLElement),
    play: $('#easing-preview-play', HTMLButtonElement),
  };
  #a: EasingFn | null = null;
  #b: EasingFn | null = null;
  #playing = !matchMedia('(prefers-reduced-motion: reduce)').matches;
  #frame = 0;
  #start = 0;
  #palette: Palette | null = null;
  /** What the last full update showed (keys, wrap, segment, preset, comparison, mode): skip it when unchanged. */
  #memo: unknown[] | null = null;

  constructor(host: EasingHost) {
    this.#host = host;
    const el = this.#el;
    for (const p of easingPresets()) el.preset.add(new Option(p.label, p.id));
    el.compare.add(new Option('nothing', ''));
    el.compare.add(new Option('this channel (whole)', 'channel'));
    for (const p of easingPresets()) el.compare.add(new Option(p.label, p.id));
    el.preset.value = 'ease';
    el.compare.value = 'linear';
    el.preset.addEventListener('change', () => this.update());
    el.compare.addEventListener('change', () => this.update());
    el.apply.addEventListener('click', () => this.#apply());
    el.copy.addEventListener('click', () => void this.#copy());
    el.play.addEventListener('click', () => {
      this.#playing = !this.#playing;
      this.#host.announce(this.#playing ? 'Easing preview playing' : 'Easing preview paused');
      this.update();
    });
    document.addEventListener('visibilitychange', () => this.#schedule());
  }

  #keys(): readonly TrackKey[] {
    const { store, channel } = this.#host;
    return store.content.doc.animation[channel()];
  }

  #apply(): void {
    const p = easingPreset(this.#el.preset.value);
    if (!p) return;
    const { store, channel, announce } = this.#host;
    if (store.apply(applyPreset(store.content, channel(), p))) store.seal();
    announce(`The ${channel()} channel now eases with ${p.label} (${p.track.keyCount} keys)`);
  }

  async #copy(): Promise<void> {
    const text = this.#el.css.value;
    if (!text.startsWith('cubic-bezier(')) return;
    try {
      await navigator.clipboard.writeText(text);
      this.#host.announce(`Copied ${text}`);
    } catch {
      this.#el.css.select();
      this.#host.announce('The clipboard is not available here: the text is selected, copy it with Ctrl+C');
    }
  }

  /** The segment shown: the one that starts at the selected key, else the only one of a two-key channel. */
  #segment(): number | null {
    const sel = this.#host.selected();
    const n = this.#keys().length;
    if (sel.length === 1 && sel[0]! < n - 1) return sel[0]!;
    return n === 2 ? 0 : null;
  }

  /** Refreshes the CSS, the hints, the plot and the preview (called by the Graph view on every change). */
  update(): void {
    const el = this.#el;
    const { store, channel } = this.#host;
    const ch = channel();
    const keys = this.#keys();
    const wrap = store.content.doc.animation.wrap[ch];
    const i = this.#segment();
    const memo = [keys, wrap, i, el.preset.value, el.compare.value, store.mode];
    if (this.#memo && memo.every((m, k) => m === this.#memo![k])) {
      this.#schedule();
      return;
    }
    this.#memo = memo;
    const seg = i === null ? null : segmentEasing(keys, i, wrap);
    const css = seg?.css ?? null;
    if (el.css.value !== (css ?? '')) el.css.value = css ?? '';
    el.copy.disabled = css === null;
    setText(
      el.cssHint,
      css
        ? `Segment from key ${i} to key ${i! + 1}, time and value scaled to 0…1: exact.`
        : i === null
          ? 'Select a key to see the segment that starts at it as cubic-bezier() (Export has the whole channel as CSS linear()).'
          : seg
            ? 'A step segment has no cubic-bezier().'
            : 'This segment does not change its value: it has no easing.',
    );
    const p = easingPreset(el.preset.value);
    setText(
      el.presetHint,
      !p
        ? ''
        : p.exact
          ? `${p.maxError < 1e-9 ? 'Equals' : 'Approximates'} the ${p.label.split(' ')[0]} formula with ${p.track.keyCount === 2 ? 'one cubic-bezier()' : `${p.track.keyCount} Hermite keys`}: max error ${p.maxError.toPrecision(2)} of the full range${p.maxError < 1e-9 ? ' (rounding)' : ''}.`
          : `The CSS keyword${p.id === 'linear' ? '' : ', exact'}: ${cubicOf(p.id)}.`,
    );
    // Easing A: the segment when one is shown, else the whole channel; B: the comparison.
    this.#a = seg ? (x) => seg.track.valueScalar(x) : channelEasing(keys, wrap);
    setText(el.laneA, seg ? `Segment ${i}` : 'This channel');
    const cmp = el.compare.value;
    const q = easingPreset(cmp);
    this.#b = cmp === 'channel' ? channelEasing(keys, wrap) : q ? (x) => q.track.valueScalar(x) : null;
    el.rowB.hidden = this.#b === null;
    setText(el.laneB, cmp === 'channel' ? 'Whole channel' : (q?.label ?? ''));
    this.#root.dataset.easingCss = css ?? '';
    this.#palette = null;
    this.#draw();
    this.#place(this.#playing ? this.#phase(performance.now()) : 1);
    this.#schedule();
  }

  #visible(): boolean {
    return !document.hidden && this.#host.store.mode === 'graph' && this.#section.offsetParent !== null;
  }

  /** Starts the rAF loop when it should run, stops it otherwise. */
  #schedule(): void {
    const run = this.#playing && this.#visible();
    const el = this.#el;
    el.play.textContent = this.#playing ? 'Pause preview' : 'Play preview';
    el.play.setAttribute('aria-pressed', String(this.#playing));
    this.#root.dataset.easingPreview = run ? 'running' : 'stopped';
    if (run && !this.#frame) {
      this.#start = performance.now();
      this.#frame = requestAnimationFrame((t) => this.#tick(t));
    } else if (!run && this.#frame) {
      cancelAnimationFrame(this.#frame);
      this.#frame = 0;
    }
  }

  #phase(now: number): number {
    const t = (now - this.#start) % (MOVE_MS + HOLD_MS);
    return Math.min(1, t / MOVE_MS);
  }

  #tick(now: number): void {
    this.#frame = 0;
    if (!this.#playing || !this.#visible()) {
      this.#schedule();
      return;
    }
    this.#place(this.#phase(now));
    this.#frame = requestAnimationFrame((t) => this.#tick(t));
  }

  /** Puts the boxes at preview time x ∈ [0, 1]. */
  #place(x: number): void {
    const el = this.#el;
    // 0…1 spans 1/1.4 of the lane, with 0.2 of room on each side for the back and elastic overshoots.
    const travel = Math.max(0, (el.boxLinear.parentElement?.clientWidth ?? 0) - el.boxLinear.offsetWidth) / 1.4;
    const at = (box: HTMLElement, f: EasingFn | null) => {
      const y = f ? f(x) : 0;
      const px = (Math.max(-0.2, Math.min(1.2, y)) + 0.2) * travel;
      box.style.transform = `translateX(${px.toFixed(2)}px)`;
      return y;
    };
    const a = at(el.boxA, this.#a);
    at(el.boxB, this.#b);
    at(el.boxLinear, (v) => v);
    const d = this.#root.dataset;
    d.easingX = x.toFixed(4);
    d.easingA = a.toFixed(6);
  }

  #draw(): void {
    const c = this.#el.plot;
    const r = c.getBoundingClientRect();
    if (r.width <= 0 || r.height <= 0) return;
    const ratio = window.devicePixelRatio || 1;
    const w = r.width;
    const h = r.height;
    if (c.width !== Math.round(w * ratio)) c.width = Math.round(w * ratio);
    if (c.height !== Math.round(h * ratio)) c.height = Math.round(h * ratio);
    const g = c.getContext('2d')!;
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    if (!this.#palette) this.#palette = readPalette(c);
    const pal = this.#palette;
    g.fillStyle = pal.background;
    g.fillRect(0, 0, w, h);
    // The unit square with room above and below for overshoot: y from −0.5 to 1.5.
    const pad = 10;
    const sx = (x: number) => pad + x * (w - 2 * pad);
    const sy = (y: number) => h - pad - ((y + 0.5) / 2) * (h - 2 * pad);
    g.strokeStyle = pal.gridMajor;
    g.lineWidth = 1;
    g.strokeRect(sx(0), sy(1), sx(1) - sx(0), sy(0) - sy(1));
    const curve = (f: EasingFn, color: string, dash: number[], width: number) => {
      g.strokeStyle = color;
      g.lineWidth = width;
      g.setLineDash(dash);
      g.beginPath();
      for (let k = 0; k <= 200; k++) {
        const x = k / 200;
        const y = Math.max(-0.5, Math.min(1.5, f(x)));
        if (k === 0) g.moveTo(sx(x), sy(y));
        else g.lineTo(sx(x), sy(y));
      }
      g.stroke();
      g.setLineDash([]);
    };
    curve((x) => x, pal.curveGhost, [2, 3], 1);
    if (this.#b) curve(this.#b, '#b45309', [6, 4], 2);
    if (this.#a) curve(this.#a, pal.curve, [], 2);
  }
}

/** The spec's control points of a CSS keyword preset (for the hint). */
function cubicOf(id: string): string {
  const p = easingPreset(id);
  return (p && toCSSCubicBezier(p.track)) ?? id;
}
