/**
 * The editor's state, as plain immutable data. World coordinates throughout (SVG user units, y down); nothing here
 * knows about the screen. The undoable part is {@link Content}: the document and the selection.
 * @module
 */
import {
  INTERPOLATIONS,
  type Interpolation,
  TANGENT_MODES,
  type TangentMethod,
  type TangentMode,
  type TrackWrap,
} from 'hermite';

/** A 2D vector or point in world units. */
export type Vec = readonly [number, number];

/**
 * How a knot gets its tangents:
 * - `auto`: from the spline's rule ({@link SplineModel.rule});
 * - `G0`: broken, the in and out handles move independently;
 * - `G1`: aligned, independent lengths (moving one handle turns the other);
 * - `C1`: equal tangents dP/du, in = out (mirrored handles when the knot spacing is even).
 */
export type KnotMode = 'auto' | 'G0' | 'G1' | 'C1';

export const KNOT_MODES: readonly KnotMode[] = ['auto', 'G0', 'G1', 'C1'];

/**
 * One knot of the spline. The stored tangents of a manual knot are segment-local Hermite tangents (TechNote eq. [4]):
 * `inR` is R1 of the incoming segment, `outR` is R0 of the outgoing one, so the handles sit at P − inR/3 and
 * P + outR/3 (the Bézier control points) whatever the knot spacing. The tangents dP/du are R/h.
 * Auto knots ignore `inR` and `outR`.
 */
export interface Knot {
  readonly x: number;
  readonly y: number;
  readonly mode: KnotMode;
  readonly inR: Vec;
  readonly outR: Vec;
  /** Kochanek–Bartels tension, continuity and bias of this knot, each in [−1, 1]. */
  readonly tension: number;
  readonly continuity: number;
  readonly bias: number;
  /** Height of the knot above the drawing plane, world units (the 3D sweep's z); 0 for a flat curve. */
  readonly z: number;
}

/** The piecewise spline of Spline mode. */
export interface SplineModel {
  readonly knots: readonly Knot[];
  readonly closed: boolean;
  /** The tangent rule of the auto knots. */
  readonly rule: TangentMethod;
  /** Knot spacing u_{i+1} − u_i = |P_{i+1} − P_i|^α: 0 uniform, ½ centripetal, 1 chordal. */
  readonly alpha: number;
  /** Cardinal tension τ: 0 is Catmull–Rom, 1 gives zero tangents. */
  readonly tension: number;
}

/** Which set of control points Segment mode shows beside the curve. */
export type SegmentBasis = 'hermite' | 'bezier';

/** The single Hermite segment of Segment mode, the TechNote demo: P(t) = b1·P0 + b2·P1 + w·(b3·R0 + b4·R1). */
export interface SegmentModel {
  readonly p0: Vec;
  readonly p1: Vec;
  readonly r0: Vec;
  readonly r1: Vec;
  /** Tangent weight w, 1 to 3. */
  readonly weight: number;
  /** Display scale of the tangent arrows: R0 is drawn from P0 to P0 + scale·R0. */
  readonly handleScale: number;
  /** Show the equivalent Bézier control points (and use the Bézier basis in the readout). */
  readonly basis: SegmentBasis;
}

/**
 * The tangent mode of a key of Graph mode: the library's `TangentMode`. The automatic ones (`auto`, `auto-clamped`,
 * `smooth`, `linear`, `flat`) compute the slopes; `free` keeps the key's `inS = outS`, `broken` keeps both, and
 * `weighted` keeps both slopes and the handle weights `inW`, `outW`.
 */
export type KeyMode = TangentMode;

export const KEY_MODES: readonly KeyMode[] = TANGENT_MODES;

/** The modes whose slopes the key stores (the others compute them). */
export const MANUAL_KEY_MODES: readonly KeyMode[] = ['free', 'broken', 'weighted'];

/** How the segment that starts at a key goes to the next key. */
export type KeyInterp = Interpolation;

export const KEY_INTERPS: readonly KeyInterp[] = INTERPOLATIONS;

/**
 * One key of an animation channel: time t (seconds) and value v (channel units), the tangent mode, the interpolation
 * of the segment that starts here, the stored slopes dv/dt (used by `free`, `broken` and `weighted`) and the Bézier
 * time weights of the handles (used by `weighted`, in [0, 1]; ⅓ is plain Hermite).
 */
export interface TrackKey {
  readonly t: number;
  readonly v: number;
  readonly mode: KeyMode;
  readonly interp: KeyInterp;
  readonly inS: number;
  readonly outS: number;
  readonly inW: number;
  readonly outW: number;
}

/**
 * The animated attributes of the preview object: `progress` along the spline (0…1 of its arc length), `rotation`
 * (degrees, clockwise on screen, added to the path direction when `Animation.align` is on) and uniform `scale`.
 */
export type Channel = 'progress' | 'rotation' | 'scale';

export const CHANNELS: readonly Channel[] = ['progress', 'rotation', 'scale'];

/** The animation of Graph mode: one key list per channel, keys in strictly increasing time. */
export interface Animation {
  readonly progress: readonly TrackKey[];
  readonly rotation: readonly TrackKey[];
  readonly scale: readonly TrackKey[];
  /** Turn the preview object along the path direction (the rotation channel is then an offset). */
  readonly align: boolean;
  /** What each channel does before its first key and after its last (the library's wrap modes). */
  readonly wrap: Readonly<Record<Channel, TrackWrap>>;
}

/** How a path's interior is decided: SVG's `fill-rule`. */
export type FillRule = 'nonzero' | 'evenodd';

/**
 * One path of the document: ordered subpaths, each an open or closed spline with its own knots, and how it fills.
 * Its subpaths are drawn as one compound shape (holes by the fill rule).
 */
export interface PathModel {
  readonly name: string;
  readonly visible: boolean;
  readonly fillRule: FillRule;
  readonly subpaths: readonly SplineModel[];
}

/** Which subpath Spline mode edits: its handles, the inspector, the pen and the 3D sweep are of this one. */
export interface ActiveRef {
  readonly path: number;
  readonly sub: number;
}

/** One knot anywhere in the document: path, subpath and knot indices. */
export interface KnotRef {
  readonly path: number;
  readonly sub: number;
  readonly index: number;
}

/** The document: what is saved, exported and undone. */
export interface Doc {
  readonly title: string;
  /**
   * The active subpath, `paths[active.path].subpaths[active.sub]` (the same object; an empty spline when there is no
   * path). Every edit keeps the two in step (`paths.ts`).
   */
  readonly spline: SplineModel;
  /** Every path, in drawing order (the last on top). */
  readonly paths: readonly PathModel[];
  readonly active: ActiveRef;
  readonly segment: SegmentModel;
  /** The animation of Graph mode. */
  readonly animation: Animation;
}

/**
 * A selectable item. Spline mode: a knot or one of its handles of the active subpath, or several knots of any
 * subpaths (`knots`, in document order, never fewer than two); Segment mode: a control of the segment; Graph mode:
 * keys of one channel (indices increasing).
 */
export type Selection =
  | { readonly kind: 'knot' | 'in' | 'out'; readonly index: number }
  | { readonly kind: 'knots'; readonly items: readonly KnotRef[] }
  | { readonly kind: 'p0' | 'p1' | 'r0' | 'r1' | 'b1' | 'b2' }
  | { readonly kind: 'keys'; readonly channel: Channel; readonly indices: readonly number[] }
  | null;

/** The undoable state: one history entry. */
export interface Content {
  readonly doc: Doc;
  readonly selection: Selection;
}

export type Mode = 'spline' | 'segment' | 'graph';
export type Tool = 'select' | 'pen' | 'pencil';

/** A view: the world point at the canvas centre and the zoom, CSS pixels per world unit. */
export interface ViewModel {
  readonly cx: number;
  readonly cy: number;
  readonly scale: number;
}

/** The canvas overlays, each toggled. */
export interface Overlays {
  /** Control polygon and Bézier handles of every knot. */
  readonly polygon: boolean;
  readonly comb: boolean;
  readonly ticks: boolean;
  /** A dot at constant speed (pointAtLength) beside one at parametric speed. */
  readonly dots: boolean;
  readonly continuity: boolean;
  readonly grid: boolean;
  /** A mark at every intersection and self-intersection of the visible paths, by kind (`intersections.ts`). */
  readonly intersections: boolean;
}

export const OVERLAY_KEYS: readonly (keyof Overlays)[] = [
  'polygon',
  'comb',
  'ticks',
  'dots',
  'continuity',
  'grid',
  'intersections',
];

/** The window of Graph mode: the channel shown, and the time range t0…t1 (s) and value range v0…v1 it shows. */
export interface GraphWindow {
  readonly channel: Channel;
  readonly t0: number;
  readonly t1: number;
  readonly v0: number;
  readonly v1: number;
}

/** Everything that is saved and restored, undoable or not. */
export interface Session {
  readonly content: Content;
  readonly mode: Mode;
  readonly views: {
    readonly spline: ViewModel | null;
    readonly segment: ViewModel | null;
    readonly graph?: ViewModel | null;
  };
  readonly overlays: Overlays;
  /** Graph mode's window; absent: framed on first show. */
  readonly graph?: GraphWindow | null;
  /** Spline mode's 3D dock is open. */
  readonly dock3d?: boolean;
  /** The 3D dock's frames and tube radius (world units; null: the dock's default for the path), once chosen. */
  readonly sweep3d?: Sweep3dSettings | null;
}

/** The 3D dock's choices that are saved: the sweep's frames and the profile radius. */
export interface Sweep3dSettings {
  readonly frames: 'rmf' | 'frenet';
  readonly radius: number | null;
}

export const DEFAULT_OVERLAYS: Overlays = {
  polygon: true,
  comb: false,
  ticks: false,
  dots: false,
  continuity: true,
  grid: true,
  intersections: false,
};

export function vec(x: number, y: number): Vec {
  return [x, y];
}
