/**
 * The clipboard of copied knots and paths: SVG path data on the system clipboard, and the same in memory with the
 * exact models that made it, for where the Clipboard API is refused (headless browsers, pages without permission)
 * and so that a paste of the editor's own copy keeps every knot's mode and rule exactly.
 * @module
 */
import type { SplineModel } from '../model/types.ts';

let memory: { text: string; subpaths: readonly SplineModel[] } | null = null;

/** Keeps `text` (and the models it was made from); writes it to the system clipboard where allowed. */
export async function writeClipboard(text: string, subpaths: readonly SplineModel[]): Promise<'system' | 'memory'> {
  memory = { text, subpaths };
  try {
    await navigator.clipboard.writeText(text);
    return 'system';
  } catch {
    return 'memory';
  }
}

/** The system clipboard's text where it can be read, else the last copy's. */
export async function readClipboard(): Promise<string> {
  try {
    const text = await navigator.clipboard.readText();
    if (text) return text;
  } catch {
    // Refused: the copy in memory.
  }
  return memory?.text ?? '';
}

/** The models of the last copy when `text` is what it wrote (a paste of the editor's own copy), else null. */
export function copiedModels(text: string): readonly SplineModel[] | null {
  return memory && memory.text.trim() === text.trim() ? memory.subpaths : null;
}

/** The text of the last copy, or ''. */
export function lastCopy(): string {
  return memory?.text ?? '';
}
