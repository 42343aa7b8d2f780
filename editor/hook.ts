/**
 * The read-only test hook, `window.__hermite`. Everything it returns is plain data, so `page.evaluate` can return it.
 * @module
 */
import type { HermiteDocumentJSON } from 'hermite';

/** The shape of `window.__hermite`. */
export interface HermiteHook {
  /** The current document, exactly as saved and exported (`documentToJSON`). */
  snapshot(): HermiteDocumentJSON;
  /** `toSVGPath()` of the curve of the current mode (the spline, or the weighted segment), or '' without one. */
  path(): string;
  /**
   * Every path of the document in drawing order: its name, visibility, fill rule, and the exact `toSVGPath()` of each
   * subpath of two or more knots; `active` marks the active subpath ([path, subpath]).
   */
  paths(): { name: string; visible: boolean; fillRule: string; subpaths: string[]; knots: number }[];
  /** Where a world point is, in page (client) CSS pixels: what to give `page.mouse`. */
  worldToClient(x: number, y: number): { x: number; y: number };
  /** The world point under a client position. */
  clientToWorld(x: number, y: number): { x: number; y: number };
  /** Milliseconds spent drawing each recent scene, and the number of undo steps. */
  stats(): {
    sceneTimes: number[];
    undoDepth: number;
    revision: number;
    savedRevision: number;
    /** Frames drawn over the static layer of a drag (editor/view/scene-cache.ts). */
    cachedFrames: number;
  };
}

declare global {
  interface Window {
    /** Read-only view of the editor's state, for tests. */
    readonly __hermite?: HermiteHook;
  }
}
