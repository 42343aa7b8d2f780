/**
 * The Lottie preview: a dialog that plays the exported file in lottie-web's light SVG player (no expressions, so no eval), with play/pause and a frame
 * slider. lottie-web is loaded on first use, in its own chunk (as the 3D dock loads three.js).
 * @module
 */
import { $ } from './dom.ts';

type LottiePlayer = typeof import('lottie-web/build/player/lottie_light').default;
type LottieAnimation = ReturnType<LottiePlayer['loadAnimation']>;

export class LottiePreview {
  readonly #el = {
    dialog: $('#lottie-dialog', HTMLDialogElement),
    stage: $('#lottie-stage', HTMLElement),
    note: $('#lottie-note', HTMLElement),
    play: $('#lottie-play', HTMLButtonElement),
    frame: $('#lottie-frame', HTMLInputElement),
    out: $('#lottie-frame-out', HTMLOutputElement),
  };
  #player: Promise<LottiePlayer> | null = null;
  #anim: LottieAnimation | null = null;

  constructor() {
    const el = this.#el;
    el.play.addEventListener('click', () => {
      const anim = this.#anim;
      if (!anim) return;
      if (anim.isPaused) anim.play();
      else anim.pause();
      this.#sync();
    });
    el.frame.addEventListener('input', () => {
      const anim = this.#anim;
      if (!anim) return;
      anim.goToAndStop(Number(el.frame.value), true);
      this.#sync();
    });
    el.dialog.addEventListener('close', () => this.#destroy());
  }

  /** lottie-web's light SVG player (no expressions, so no eval), loaded once. */
  #load(): Promise<LottiePlayer> {
    this.#player ??= import('lottie-web/build/player/lottie_light').then((m) => m.default);
    return this.#player;
  }

  /** Shows the dialog and plays `json` (a Lottie document) in it; `note` says what the file holds. */
  async open(json: object, note: string): Promise<void> {
    const el = this.#el;
    this.#destroy();
    el.note.textContent = note;
    if (!el.dialog.open) el.dialog.showModal();
    el.dialog.dataset.loaded = 'false';
    let player: LottiePlayer;
    try {
      player = await this.#load();
    } catch (e) {
      el.note.textContent = `Could not load lottie-web: ${e instanceof Error ? e.message : String(e)}`;
      return;
    }
    if (!el.dialog.open) return;
    // lottie-web keeps and changes the data it is given: give it a copy.
    const anim = player.loadAnimation({
      container: el.stage,
      renderer: 'svg',
      loop: true,
      autoplay: true,
      animationData: structuredClone(json),
    });
    this.#anim = anim;
    el.frame.max = String(Math.max(0, Math.floor(anim.totalFrames) - 1));
    anim.addEventListener('enterFrame', () => this.#sync());
    el.dialog.dataset.loaded = 'true';
    this.#sync();
  }

  #sync(): void {
    const anim = this.#anim;
    const el = this.#el;
    if (!anim) return;
    const frame = Math.floor(anim.currentFrame);
    el.frame.value = String(frame);
    el.out.textContent = `${frame} / ${Math.max(0, Math.floor(anim.totalFrames) - 1)}`;
    el.play.textContent = anim.isPaused ? 'Play' : 'Pause';
    el.play.setAttribute('aria-pressed', String(!anim.isPaused));
  }

  #destroy(): void {
    this.#anim?.destroy();
    this.#anim = null;
    this.#el.stage.replaceChildren();
  }
}
