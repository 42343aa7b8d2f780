/**
 * Graph mode: one animation channel as value against time, on a canvas of its own over the curve canvas, with a
 * preview of the object the channels animate. The key selection is the document selection (undoable and saved
 * like a knot's); the window is saved with the session. Gestures are in `graph-pointer.ts` and `graph-gestures/`,
 * keys in `graph-keys.ts`, drawing in `graph-draw.ts` and `graph-preview.ts`.
 * @module
 */
import { WRAP_MODES, type WrapMode } from 'hermite';
import { built } from '../model/build.ts';
import { previewPose } from '../model/preview.ts';
import type { Store } from '../model/store.ts';
import {
  animationRange,
  CHANNEL_REST,
  CHANNEL_UNITS,
  keySelection,
  resolvedSlopes,
  selectedKeys,
} from '../model/track.ts';
import {
  moveKeys,
  removeKeys,
  setAlign,
  setKeyAt,
  setKeysInterp,
  setKeysMode,
  setKeysValue,
  setKeyWeights,
  setWrap,
} from '../model/track-commands.ts';
import {
  CHANNELS,
  type Channel,
  type GraphWindow,
  KEY_INTERPS,
  KEY_MODES,
  type KeyInterp,
  type KeyMode,
  type TrackKey,
} from '../model/types.ts';
import { readPalette } from '../view/palette.ts';
import { $, restoreBlank, setText } from './dom.ts';
import { drawGraph } from './graph-draw.ts';
import { EasingPanel } from './graph-easing.ts';
import { FPS } from './graph-gesture.ts';
import { installGraphKeys } from './graph-keys.ts';
import { GraphPointer } from './graph-pointer.ts';
import { drawPreview } from './graph-preview.ts';
import { frameKeys, type Size, zoomAbout } from './graph-window.ts';

const fmt = (x: number) => String(Number(x.toFixed(4)));

export class GraphView {
  readonly #store: Store;
  readonly #announce: (msg: string) => void;
  readonly #root = $('#editor', HTMLElement);
  readonly #canvas = $('#graph', HTMLCanvasElement);
  readonly #previewCanvas = $('#preview', HTMLCanvasElement);
  readonly #panel = $('#graph-panel', HTMLElement);
  readonly #el = {
    channel: $('#graph-channel', HTMLSelectElement),
    channelHint: $('#channel-hint', HTMLElement),
    align: $('#graph-align', HTMLInputElement),
    before: $('#wrap-before', HTMLSelectElement),
    after: $('#wrap-after', HTMLSelectElement),
    summary: $('#key-summary', HTMLElement),
    t: $('#key-t', HTMLInputElement),
    v: $('#key-v', HTMLInputElement),
    mode: $('#key-mode', HTMLSelectElement),
    interp: $('#key-interp', HTMLSelectElement),
    inW: $('#key-in-w', HTMLInputElement),
    outW: $('#key-out-w', HTMLInputElement),
    slopes: $('#key-slopes', HTMLOutputElement),
    del: $('#key-delete', HTMLButtonElement),
    play: $('#graph-play', HTMLButtonElement),
    rewind: $('#graph-rewind', HTMLButtonElement),
    loop: $('#graph-loop', HTMLInputElement),
    time: $('#graph-time', HTMLOutputElement),
  };
  readonly #pointer: GraphPointer;
  readonly #easing: EasingPanel;
  #fallback: GraphWindow | null = null;
  #box: { x0: number; y0: number; x1: number; y1: number } | null = null;
  #time = 0;
  #playing = false;
  #lastFrame = 0;

  constructor(store: Store, announce: (msg: string) => void, curveCanvas: HTMLCanvasElement) {
    this.#store = store;
    this.#announce = announce;
    const el = this.#el;
    for (const c of CHANNELS) el.channel.add(new Option(c, c));
    KEY_MODES.forEach((m, i) => {
      el.mode.add(new Option(`${m} (${i + 1})`, m));
    });
    for (const m of KEY_INTERPS) el.interp.add(new Option(m, m));
    for (const m of WRAP_MODES) {
      el.before.add(new Option(m, m));
      el.after.add(new Option(m, m));
    }
    this.#easing = new EasingPanel({
      store,
      announce,
      channel: () => this.channel,
      selected: () => this.#selected(),
    });
    this.#pointer = new GraphPointer({
      store,
      canvas: this.#canvas,
      channel: () => this.channel,
      win: () => this.#win(),
      size: () => this.#size(),
      setWindow: (w) => store.setGraph(w),
      setTime: (t) => this.setTime(t),
      setBox: (b) => {
        this.#box = b && { ...b };
        this.draw();
      },
      announce,
    });
    installGraphKeys(() => store.mode === 'graph', this.#canvas, curveCanvas, {
      setMode: (i) => this.#applyModes(KEY_MODES[i]!),
      cycleInterp: () => {
        const first = this.#keys()[this.#selected()[0] ?? -1];
        if (!first) return;
        this.#applyInterp(KEY_INTERPS[(KEY_INTERPS.indexOf(first.interp) + 1) % KEY_INTERPS.length]!);
      },
      deleteKeys: () => this.#edit(removeKeys(store.content, this.channel, this.#selected())),
      selectAll: () => this.#select(this.#keys().map((_, i) => i)),
      selectNone: () => this.#select([]),
      nudge: (frames, steps, repeat) => {
        const win = this.#win();
        const c = store.content;
        const edit = moveKeys(
          c,
          this.channel,
          this.#keys(),
          this.#selected(),
          frames / FPS,
          (steps * (win.v1 - win.v0)) / 100,
        );
        if (!repeat) store.seal();
        store.apply(edit, 'graph-nudge'); // sealed on key-up by the global keyboard
      },
      frameAll: () => this.frameAll(),
      zoom: (f) => {
        const s = this.#size();
        store.setGraph(zoomAbout(this.#win(), s, s.w / 2, s.h / 2, f, f));
      },
      togglePlay: () => this.togglePlay(),
      rewind: () => this.setTime(animationRange(store.content.doc.animation)[0]),
      cycle: (back) => this.#cycle(back),
    });
    el.channel.addEventListener('change', () => this.showChannel(el.channel.value as Channel));
    el.align.addEventListener('change', () => this.#edit(setAlign(store.content, el.align.checked)));
    for (const side of ['before', 'after'] as const) {
      el[side].addEventListener('change', () =>
        this.#edit(setWrap(store.content, this.channel, side, el[side].value as WrapMode)),
      );
    }
    el.t.addEventListener('change', () => restoreBlank(el.t) || this.#field('t'));
    el.v.addEventListener('change', () => restoreBlank(el.v) || this.#field('v'));
    el.mode.addEventListener('change', () => this.#applyModes(el.mode.value as KeyMode));
    el.interp.addEventListener('change', () => this.#applyInterp(el.interp.value as KeyInterp));
    const weights = () => {
      const i = this.#selected()[0];
      if (i === undefined || restoreBlank(el.inW) || restoreBlank(el.outW)) return;
      this.#edit(setKeyWeights(store.content, this.channel, i, Number(el.inW.value), Number(el.outW.value)));
    };
    el.inW.addEventListener('change', weights);
    el.outW.addEventListener('change', weights);
    el.del.addEventListener('click', () => this.#edit(removeKeys(store.content, this.channel, this.#selected())));
    el.play.addEventListener('click', () => this.togglePlay());
    el.rewind.addEventListener('click', () => this.setTime(animationRange(store.content.doc.animation)[0]));
    $('#graph-frame', HTMLButtonElement).addEventListener('click', () => this.frameAll());
    new ResizeObserver(() => this.draw()).observe(this.#canvas);
  }

  get channel(): Channel {
    return this.#store.graph?.channel ?? 'progress';
  }

  get time(): number {
    return this.#time;
  }

  get dragging(): boolean {
    return this.#pointer.dragging;
  }

  #keys(): readonly TrackKey[] {
    return this.#store.content.doc.animation[this.channel];
  }

  #selected(): readonly number[] {
    return selectedKeys(this.#store.content.selection, this.channel);
  }

  #select(indices: Iterable<number>): void {
    this.#store.select(keySelection(this.channel, indices));
  }

  #edit(edit: ReturnType<typeof setAlign>): void {
    if (this.#store.apply(edit)) this.#store.seal();
  }

  #applyModes(mode: KeyMode): void {
    const sel = this.#selected();
    if (!sel.length) {
      this.#announce('Select keys first, then choose a tangent mode');
      return;
    }
    this.#edit(setKeysMode(this.#store.content, this.channel, sel, mode));
  }

  #applyInterp(interp: KeyInterp): void {
    const sel = this.#selected();
    if (!sel.length) return;
    this.#edit(setKeysInterp(this.#store.content, this.channel, sel, interp));
  }

  #field(which: 't' | 'v'): void {
    const sel = this.#selected();
    const x = Number((which === 't' ? this.#el.t : this.#el.v).value);
    const c = this.#store.content;
    if (sel.length === 1) {
      const k = this.#keys()[sel[0]!]!;
      this.#edit(setKeyAt(c, this.channel, sel[0]!, which === 't' ? x : k.t, which === 'v' ? x : k.v));
    } else if (which === 'v') this.#edit(setKeysValue(c, this.channel, sel, x));
  }

  /** Tab on the graph: the next (previous) key alone; false past the ends, so focus leaves the canvas. */
  #cycle(back: boolean): boolean {
    const n = this.#keys().length;
    const sel = this.#selected();
    const cur = sel.length ? sel[back ? 0 : sel.length - 1]! : back ? n : -1;
    const next = cur + (back ? -1 : 1);
    if (next < 0 || next >= n) return false;
    this.#select([next]);
    const k = this.#keys()[next]!;
    this.#announce(`Selected ${this.channel} key ${next} at ${fmt(k.t)} s, ${fmt(k.v)}, ${k.mode}`);
    return true;
  }

  #win(): GraphWindow {
    const w = this.#store.graph;
    if (w) return w;
    const a = this.#store.content.doc.animation;
    this.#fallback ??= frameKeys('progress', a.progress, CHANNEL_REST.progress, a.wrap.progress);
    return this.#fallback;
  }

  #size(): Size {
    const r = this.#canvas.getBoundingClientRect();
    return { w: r.width - 2 * this.#canvas.clientLeft, h: r.height - 2 * this.#canvas.clientTop };
  }

  /** Shows a channel, framed, and clears the key selection (it belongs to the channel shown before). */
  showChannel(channel: Channel): void {
    if (channel === this.channel && this.#store.graph) return;
    if (this.#store.content.selection?.kind === 'keys') this.#store.select(null);
    const a = this.#store.content.doc.animation;
    this.#store.setGraph(frameKeys(channel, a[channel], CHANNEL_REST[channel], a.wrap[channel]));
    this.#announce(`Graph shows ${channel} (${CHANNEL_UNITS[channel]})`);
  }

  frameAll(): void {
    const ch = this.channel;
    this.#store.setGraph(frameKeys(ch, this.#keys(), CHANNEL_REST[ch], this.#store.content.doc.animation.wrap[ch]));
    this.#announce('Framed all keys');
  }

  setTime(t: number): void {
    this.#time = Number.isFinite(t) ? t : 0;
    this.update();
  }

  togglePlay(): void {
    this.#playing = !this.#playing;
    this.#lastFrame = performance.now();
    const [t0, t1] = animationRange(this.#store.content.doc.animation);
    if (this.#playing && this.#time >= t1 && !this.#el.loop.checked) this.#time = t0;
    this.#announce(this.#playing ? 'Playing' : 'Paused');
    if (this.#playing) requestAnimationFrame((now) => this.#tick(now));
    this.update();
  }

  #tick(now: number): void {
    if (!this.#playing) return;
    const [start, end] = animationRange(this.#store.content.doc.animation);
    this.#time += (now - this.#lastFrame) / 1000;
    this.#lastFrame = now;
    if (this.#time > end || this.#time < start) {
      if (this.#el.loop.checked && end > start)
        this.#time = start + ((((this.#time - start) % (end - start)) + (end - start)) % (end - start));
      else {
        this.#time = end;
        this.#playing = false;
      }
    }
    this.update();
    if (this.#playing) requestAnimationFrame((n) => this.#tick(n));
  }

  /** Shows or hides the graph and refreshes the panel, the mirrors and the drawing. */
  update(): void {
    const on = this.#store.mode === 'graph';
    const selection = this.#store.content.selection;
    if (on && selection?.kind === 'keys' && selection.channel !== this.channel) {
      // An undo or a reload brought back keys of another channel: show that channel (this re-enters update).
      const a = this.#store.content.doc.animation;
      const c = selection.channel;
      this.#store.setGraph(frameKeys(c, a[c], CHANNEL_REST[c], a.wrap[c]));
      return;
    }
    this.#canvas.hidden = !on;
    this.#previewCanvas.hidden = !on;
    this.#panel.hidden = !on;
    if (!on && this.#playing) this.#playing = false;
    const el = this.#el;
    const anim = this.#store.content.doc.animation;
    const keys = this.#keys();
    const sel = this.#selected();
    const one = sel.length === 1 ? keys[sel[0]!] : undefined;
    const first = keys[sel[0] ?? -1];
    el.channel.value = this.channel;
    setText(el.channelHint, `Values: ${CHANNEL_UNITS[this.channel]}. ${keys.length} keys.`);
    el.align.checked = anim.align;
    el.before.value = anim.wrap[this.channel].before;
    el.after.value = anim.wrap[this.channel].after;
    setText(
      el.summary,
      sel.length === 0
        ? 'No key selected: click one, or drag a box.'
        : one
          ? `Key ${sel[0]} of ${keys.length}`
          : `${sel.length} keys selected`,
    );
    el.t.disabled = !one;
    el.v.disabled = !first;
    el.mode.disabled = el.interp.disabled = el.del.disabled = !first;
    const weighted = one?.mode === 'weighted';
    el.inW.disabled = el.outW.disabled = !weighted;
    // data-value: what a field cleared and entered goes back to (restoreBlank).
    el.t.dataset.value = one ? fmt(one.t) : '';
    el.v.dataset.value = first && sel.every((i) => keys[i]?.v === first.v) ? fmt(first.v) : '';
    el.inW.dataset.value = one ? fmt(one.inW) : '';
    el.outW.dataset.value = one ? fmt(one.outW) : '';
    if (one && document.activeElement !== el.t) el.t.value = fmt(one.t);
    if (!one) el.t.value = '';
    if (!first) el.v.value = '';
    if (first && document.activeElement !== el.v) el.v.value = el.v.dataset.value;
    el.mode.value = first && sel.every((i) => keys[i]?.mode === first.mode) ? first.mode : '';
    el.interp.value = first && sel.every((i) => keys[i]?.interp === first.interp) ? first.interp : '';
    if (one) {
      if (document.activeElement !== el.inW) el.inW.value = fmt(one.inW);
      if (document.activeElement !== el.outW) el.outW.value = fmt(one.outW);
    } else {
      el.inW.value = el.outW.value = ''; // no key: no weight to show
    }
    if (one) {
      const [inS, outS] = resolvedSlopes(keys, sel[0]!, anim.wrap[this.channel]);
      setText(el.slopes, `slope in ${fmt(inS)} · out ${fmt(outS)} per s`);
    } else setText(el.slopes, '');
    el.play.textContent = this.#playing ? 'Pause' : 'Play';
    el.play.setAttribute('aria-pressed', String(this.#playing));
    setText(el.time, `${this.#time.toFixed(2)} s`);
    const d = this.#root.dataset;
    d.playTime = this.#time.toFixed(4);
    d.playing = String(this.#playing);
    d.graphChannel = this.channel;
    d.keySelection = sel.join(',');
    d.trackKeys = String(keys.length);
    const w = this.#win();
    d.graphWindow = [w.t0, w.t1, w.v0, w.v1].join(',');
    if (on) this.draw();
    this.#easing.update();
  }

  draw(): void {
    const c = this.#canvas;
    if (c.hidden) return;
    const size = this.#size();
    const ratio = window.devicePixelRatio || 1;
    if (c.width !== Math.round(size.w * ratio) || c.height !== Math.round(size.h * ratio)) {
      c.width = Math.round(size.w * ratio);
      c.height = Math.round(size.h * ratio);
    }
    const g = c.getContext('2d')!;
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    const anim = this.#store.content.doc.animation;
    const palette = readPalette(c);
    drawGraph(g, {
      win: this.#win(),
      size,
      keys: this.#keys(),
      selected: new Set(this.#selected()),
      range: animationRange(anim),
      time: this.#time,
      box: this.#box,
      unit: `${this.channel} · ${CHANNEL_UNITS[this.channel]}`,
      rest: CHANNEL_REST[this.channel],
      wrap: anim.wrap[this.channel],
      palette,
    });
    const spline = built(this.#store.content.doc.spline).spline;
    const pose = previewPose(spline, anim, this.#time);
    drawPreview(this.#previewCanvas, spline, pose, this.#time, palette);
    const d = this.#root.dataset;
    d.previewValue = pose.progress.toFixed(6);
    d.previewAngle = pose.angle.toFixed(6);
    d.previewScale = pose.scale.toFixed(6);
  }
}
