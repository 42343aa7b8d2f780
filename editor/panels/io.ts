/**
 * Import (file picker, drag and drop, paste) and export (SVG, JSON, PNG, TypeScript to the clipboard). An import
 * that fails shows the library's message in a banner — as text, never markup — and leaves the document untouched.
 * @module
 */

import { exportGLTF, toCSSLinear } from 'hermite';
import { lastCopy } from '../interact/clipboard.ts';
import type { EditorContext } from '../interact/context.ts';
import { built } from '../model/build.ts';
import { previewClip } from '../model/clip-export.ts';
import { toJSONDocument } from '../model/document.ts';
import { currentCurve, documentSVG, importText, svgFile, typeScriptSnippet } from '../model/io.ts';
import { exportLottie, type LottieExport } from '../model/lottie.ts';
import { animationRange, easingTrack, shiftAnimation } from '../model/track.ts';
import { $, download } from './dom.ts';
import { peopleText } from './error-text.ts';
import { LottiePreview } from './lottie-preview.ts';

/** A file name from a document title. */
export function slug(title: string): string {
  return (
    title
      .toLowerCase()
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-|-$/g, '') || 'hermite'
  );
}

export class ImportExport {
  readonly #ctx: EditorContext;
  readonly #el = {
    file: $('#file', HTMLInputElement),
    banner: $('#error', HTMLElement),
    text: $('#error-text', HTMLElement),
    close: $('#error-close', HTMLButtonElement),
    drop: $('#drop-hint', HTMLElement),
    wrap: $('#canvas-wrap', HTMLElement),
    snippetDialog: $('#snippet-dialog', HTMLDialogElement),
    snippetText: $('#snippet-text', HTMLTextAreaElement),
    snippetNote: $('#snippet-note', HTMLElement),
  };
  /** Called after a successful import (the editor frames the new content). */
  onOpened: (() => void) | null = null;
  /** Pastes SVG path data into the document (throws the parser's error); absent: path data opens as a document. */
  onPastePath: ((text: string) => void) | null = null;

  constructor(ctx: EditorContext) {
    this.#ctx = ctx;
    const el = this.#el;
    el.file.addEventListener('change', async () => {
      const file = el.file.files?.[0];
      el.file.value = '';
      if (file) this.open(await file.text(), file.name);
    });
    el.close.addEventListener('click', () => this.#hideError());
    let depth = 0;
    const hasFiles = (e: DragEvent) =>
      [...(e.dataTransfer?.types ?? [])].some((t) => t === 'Files' || t === 'text/plain');
    window.addEventListener('dragenter', (e) => {
      if (!hasFiles(e)) return;
      depth++;
      el.drop.hidden = false;
    });
    window.addEventListener('dragleave', () => {
      depth = Math.max(0, depth - 1);
      if (depth === 0) el.drop.hidden = true;
    });
    window.addEventListener('dragover', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
    });
    window.addEventListener('drop', async (e) => {
      e.preventDefault();
      depth = 0;
      el.drop.hidden = true;
      const file = e.dataTransfer?.files?.[0];
      if (file) this.open(await file.text(), file.name);
      else {
        const text = e.dataTransfer?.getData('text/plain');
        if (text) this.open(text, 'dropped text');
      }
    });
    document.addEventListener('paste', (e) => {
      const active = document.activeElement;
      if (active instanceof HTMLInputElement || active instanceof HTMLTextAreaElement) return;
      const text = e.clipboardData?.getData('text/plain') || (this.onPastePath ? lastCopy() : '');
      if (!text) return;
      e.preventDefault();
      const first = text.trim()[0];
      if (this.onPastePath && first !== '{' && first !== '[' && first !== '<') {
        // Path data: a new path in this document (an undo step), not a new document.
        try {
          this.onPastePath(text);
          this.#hideError();
        } catch (error) {
          const message = error instanceof Error ? error.message : String(error);
          this.showError(`pasted text: ${message}`);
        }
        return;
      }
      this.open(text, 'pasted text');
    });
  }

  pickFile(): void {
    this.#el.file.click();
  }

  /** Opens text as a document or SVG; on failure shows the error and changes nothing. Returns success. */
  open(text: string, name: string): boolean {
    const ctx = this.#ctx;
    try {
      const { session, label } = importText(text, name, ctx.store.session);
      this.#hideError();
      ctx.setTool('select');
      ctx.store.open(session, label);
      this.onOpened?.();
      ctx.announce(label);
      return true;
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      this.showError(`${name}: ${message}`);
      ctx.announce(`Could not import ${name}: ${message}`);
      return false;
    }
  }

  showError(message: string, title = 'Could not import.'): void {
    const el = this.#el;
    $('#error-title', HTMLElement).textContent = title;
    el.text.textContent = message; // the library's detail, under "Details"
    $('#error-summary', HTMLElement).textContent = peopleText(message, title.startsWith('Could not import'));
    el.banner.hidden = false;
    document.getElementById('editor')!.dataset.error = message;
  }

  #hideError(): void {
    this.#el.banner.hidden = true;
    this.#el.text.textContent = '';
    delete document.getElementById('editor')!.dataset.error;
  }

  /** The base name of exported files. */
  fileTitle(): string {
    return this.#title();
  }

  #title(): string {
    const { store } = this.#ctx;
    return `${slug(store.content.doc.title)}${store.mode === 'segment' ? '-segment' : ''}`;
  }

  exportSVG(): void {
    const { store } = this.#ctx;
    if (store.mode !== 'segment') {
      const { paths, title } = store.content.doc;
      const text = documentSVG(paths, title);
      if (!text) {
        this.#ctx.announce('Nothing to export: no path has two knots');
        return;
      }
      download(`${this.#title()}.svg`, new Blob([text], { type: 'image/svg+xml' }));
      const n = paths.length;
      this.#ctx.announce(`Exported the SVG file: ${n} path${n === 1 ? '' : 's'}, each exactly toSVGPath`);
      return;
    }
    const curve = currentCurve(store.session);
    if (!curve) {
      this.#ctx.announce('Nothing to export: the spline needs two knots');
      return;
    }
    download(`${this.#title()}.svg`, new Blob([svgFile(curve, store.content.doc.title)], { type: 'image/svg+xml' }));
    this.#ctx.announce('Exported the SVG file (its path is exactly toSVGPath)');
  }

  exportJSON(): void {
    const text = `${JSON.stringify(toJSONDocument(this.#ctx.store.session), null, 2)}\n`;
    download(`${slug(this.#ctx.store.content.doc.title)}.hermite.json`, new Blob([text], { type: 'application/json' }));
    this.#ctx.announce('Exported the JSON document');
  }

  exportPNG(): void {
    const canvas = document.createElement('canvas');
    this.#ctx.renderer.drawInto(canvas, 2);
    canvas.toBlob((blob) => {
      if (blob) download(`${this.#title()}.png`, blob);
    }, 'image/png');
    this.#ctx.announce('Exported a PNG of this view');
  }

  async copySnippet(): Promise<void> {
    await this.#copy(typeScriptSnippet(this.#ctx.store.session), 'Copied a TypeScript snippet that rebuilds the curve');
  }

  /** Copies `text` to the clipboard and announces `done`; where the clipboard is refused, shows it to copy by hand. */
  async #copy(text: string, done: string): Promise<void> {
    try {
      await navigator.clipboard.writeText(text);
      this.#ctx.announce(done);
    } catch {
      const el = this.#el;
      el.snippetNote.textContent = 'The clipboard is not available here: select the text and copy it.';
      el.snippetText.value = text;
      el.snippetDialog.showModal();
      el.snippetText.select();
    }
  }

  /** The preview object's animation (translation, rotation, scale) as a glTF animation (.glb), with `exportGLTF`. */
  exportTrackGLB(): void {
    const { doc } = this.#ctx.store.content;
    // glTF times must be ≥ 0: an animation that starts earlier is exported shifted to start at 0.
    const start = Math.min(0, animationRange(doc.animation)[0]);
    try {
      const clip = previewClip(built(doc.spline).spline, shiftAnimation(doc.animation, -start));
      const bytes = exportGLTF(clip, { format: 'glb' });
      download(`${this.#title()}.animation.glb`, new Blob([bytes as BlobPart], { type: 'model/gltf-binary' }));
      const note = start < 0 ? ` (shifted by ${-start} s: glTF times start at 0)` : '';
      this.#ctx.announce(`Exported the preview animation as glTF (.glb)${note}`);
    } catch (e) {
      this.showError(e instanceof Error ? e.message : String(e), 'Could not export the glTF animation.');
    }
  }

  #lottiePreview: LottiePreview | null = null;

  /** The document as a Lottie file (`model/lottie.ts`), or null (announced or shown) when there is nothing to write. */
  #lottie(): LottieExport | null {
    try {
      const out = exportLottie(this.#ctx.store.content.doc);
      if (!out) this.#ctx.announce('Nothing to export: no visible path has two knots');
      return out;
    } catch (e) {
      this.showError(e instanceof Error ? e.message : String(e), 'Could not export the Lottie file.');
      return null;
    }
  }

  /** The visible paths and the rotation and scale channels as a Lottie file, `<title>.lottie.json`. */
  exportLottie(): void {
    const out = this.#lottie();
    if (!out) return;
    const text = `${JSON.stringify(out.json)}\n`;
    download(`${slug(this.#ctx.store.content.doc.title)}.lottie.json`, new Blob([text], { type: 'application/json' }));
    this.#ctx.announce(out.label);
  }

  /** Plays the Lottie export in a dialog with lottie-web (loaded on first use). */
  async previewLottie(): Promise<void> {
    const out = this.#lottie();
    if (!out) return;
    this.#lottiePreview ??= new LottiePreview();
    await this.#lottiePreview.open(out.json, out.label);
  }

  /** The progress channel as a CSS `linear()` easing (its time scaled to 0…1), copied (or shown to copy). */
  async copyCSSEasing(): Promise<void> {
    const { animation } = this.#ctx.store.content.doc;
    const track = easingTrack(animation.progress, animation.wrap.progress);
    if (!track) {
      this.#ctx.announce('The progress channel needs at least two keys to export');
      return;
    }
    await this.#copy(toCSSLinear(track, { tolerance: 1e-3 }), 'Copied the progress channel as a CSS linear() easing');
  }
}
