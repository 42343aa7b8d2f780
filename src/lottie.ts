/**
 * Lottie (Bodymovin JSON) interchange, the facade: `fromLottie` reads an animation into a `Clip` of keyframe tracks
 * and `HermitePath` shapes; `toLottie` writes a clip and paths as a Lottie document that lottie-web plays.
 * The mapping (docs/lottie.md): a Lottie temporal easing is a weighted Bézier segment exactly; spatial position
 * paths are sampled to a tolerance; shape vertices with in/out handles are Hermite splines on uniform knots.
 * @module
 */
import type { Clip } from './animation/clip.ts';
import {
  LOTTIE_SPATIAL_TOLERANCE,
  type LottieLayerInfo,
  type LottieProperty,
  type LottieReadResult,
  type LottieTrackInfo,
  readLottie,
} from './animation/lottie-read.ts';
import {
  type LottieShapeData,
  type LottieSubpath,
  lottieTransformMatrix,
  subpathOf,
} from './animation/lottie-shapes.ts';
import { type LottieShapeInput, type LottieTrackReport, writeLottie } from './animation/lottie-write.ts';
import { describe, finiteNumber } from './base/validate.ts';
import { HermitePath } from './hermite-path.ts';
import { HermiteSpline } from './spline.ts';

export type { LottieSkipped } from './animation/lottie-json.ts';
export { LOTTIE_LIMITS } from './animation/lottie-json.ts';
export type { LottieLayerInfo, LottieProperty, LottieTrackInfo, LottieTrackReport };
export { LOTTIE_SPATIAL_TOLERANCE };

/** One shape group of a shape layer. */
export interface LottieShape {
  /** `'<layer>/<group>'`. */
  readonly name: string;
  /** Index into `layers`. */
  readonly layer: number;
  /** The shape at its first key (static shapes: always), with the group's static transform applied. */
  readonly path: HermitePath;
  /** Per subpath, the clip track of its animated vertices (6 numbers per vertex: v, i, o), or null. */
  readonly tracks: readonly (string | null)[];
  /** The shape at `time` seconds (animated subpaths evaluated from their tracks). */
  at(time: number): HermitePath;
}

/** What {@link fromLottie} returns. */
export interface LottieImport {
  /** The file's Bodymovin version (`v`), 4.x or 5.x. */
  readonly version: string;
  /** Frames per second (`fr`). */
  readonly frameRate: number;
  /** The in point (`ip`), seconds. */
  readonly inPoint: number;
  /** The out point (`op`), seconds. */
  readonly outPoint: number;
  /** The composition's width (`w`), px. */
  readonly width: number;
  /** The composition's height (`h`), px. */
  readonly height: number;
  /** Every transform property (and animated path) of every layer as a track, in Lottie's units; see `tracks`. */
  readonly clip: Clip;
  /** What each clip track means: layer, property, dimensions, unit, and whether it is exact or sampled. */
  readonly tracks: readonly LottieTrackInfo[];
  /** Every layer of the main composition, in file order. */
  readonly layers: readonly LottieLayerInfo[];
  /** The shapes as paths (at the first key), one per shape group; `shapes` has the details. */
  readonly paths: readonly HermitePath[];
  /** The shape groups: name, layer, path, animated-path tracks and the path at any time. */
  readonly shapes: readonly LottieShape[];
  /** Everything not read (expressions, effects, masks, text, images, precomps, …), with its JSON path. */
  readonly skipped: readonly import('./animation/lottie-json.ts').LottieSkipped[];
}

function pathOf(subpaths: readonly LottieSubpath[], fillRule: 'nonzero' | 'evenodd'): HermitePath {
  const splines = subpaths.map((s) => {
    const n = s.points.length;
    const knots = Array.from({ length: s.closed ? n + 1 : n }, (_, k) => k);
    return new HermiteSpline({
      points: s.points,
      inTangents: s.inTangents,
      outTangents: s.outTangents,
      knots,
      closed: s.closed,
    });
  });
  return new HermitePath(splines, { fillRule });
}

function shapeOf(result: LottieReadResult, data: LottieShapeData): LottieShape {
  const path = pathOf(data.subpaths, data.fillRule);
  return {
    name: data.name,
    layer: data.layer,
    path,
    tracks: data.tracks,
    at(time: number): HermitePath {
      const t = finiteNumber(time, 'time');
      if (data.tracks.every((x) => x === null)) return path;
      const subpaths = data.subpaths.map((s, k) => {
        const name = data.tracks[k];
        if (!name) return s;
        return subpathOf(result.clip.tracks.get(name)!.value(t), data.closed[k]!, data.transform);
      });
      return pathOf(subpaths, data.fillRule);
    },
  };
}

/**
 * Reads a Lottie (Bodymovin 4.x or 5.x) animation: its frame rate, in and out points and size; every layer's
 * transform (anchor, position, scale, rotation, opacity) as keyframe tracks in seconds, named
 * `'<layer>/<property>'` (`'<layer>/position.x'` for separated or differently eased dimensions); shape layers' paths
 * (`sh`, static `el` and square `rc`) as `HermitePath`s, animated path keys as tracks.
 *
 * Accuracy: temporal easing is exact up to rounding (a Lottie easing is a weighted Bézier segment, docs/lottie.md
 * §1); hold keys are step segments; equal-value keys stay constant with their time handles kept as weights. Spatial
 * position paths (`to`/`ti`) are sampled until within `tolerance` px at the check points (`tracks[i].worstError`
 * says what was reached; a zero-length handle makes the motion's curvature singular at that key, so the error there
 * falls only like the piece width^1.5). Expressions, effects, masks, text, images, precomp contents, time remapping,
 * skew and 3-D rotations are listed in `skipped` with their JSON path, never dropped silently.
 * @param json the parsed object or the JSON text.
 * @throws HermiteJSONSyntaxError, TypeError or RangeError with the JSON path (module `io/json-read.ts`): not JSON,
 *   another major version, a missing frame rate, bad keys, sizes over `LOTTIE_LIMITS`.
 * @example
 * ```ts
 * const text = JSON.stringify({ v: '5.7.0', fr: 30, ip: 0, op: 30, w: 100, h: 100, layers: [{ ty: 4, nm: 'ball',
 *   ks: { p: { a: 1, k: [{ t: 0, s: [0, 0, 0], o: { x: [0.3], y: [0] }, i: { x: [0.7], y: [1] } }, { t: 30, s: [100, 0, 0] }] } },
 *   shapes: [] }] });
 * const { clip, layers, paths } = fromLottie(text);
 * clip.evaluate(0.5).get('ball/position'); // Float64Array [50, 0, 0] at 0.5 s (an ease-in-out, symmetric)
 * ```
 */
export function fromLottie(json: unknown, options: { readonly tolerance?: number } = {}): LottieImport {
  if (typeof options !== 'object' || options === null)
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  const tolerance =
    options.tolerance === undefined ? LOTTIE_SPATIAL_TOLERANCE : finiteNumber(options.tolerance, 'tolerance');
  if (!(tolerance > 0)) throw new RangeError(`tolerance must be > 0, got ${tolerance}`);
  const result = readLottie(json, tolerance);
  const shapes = result.shapes.map((s) => shapeOf(result, s));
  return { ...result, shapes, paths: shapes.map((s) => s.path) };
}

/**
 * The 2-D transform [a, b, c, d, e, f] (SVG matrix order) of layer `layer` at `time` seconds, as lottie-web applies
 * it: the layer's translate(position)·rotate(rotation)·scale(scale/100)·translate(−anchor), then its parents'.
 * @example
 * ```ts
 * const ball = { v: '5.7.0', fr: 30, ip: 0, op: 30, w: 100, h: 100,
 *   layers: [{ ty: 4, nm: 'ball', ks: { p: { a: 0, k: [40, 20, 0] }, r: { a: 0, k: 90 } }, shapes: [] }] };
 * lottieLayerTransform(fromLottie(ball), 0, 0.5); // ≈ [0, 1, -1, 0, 40, 20]: rotated 90°, moved to (40, 20)
 * ```
 */
export function lottieLayerTransform(animation: LottieImport, layer: number, time: number): number[] {
  // A property is one track, or one track per dimension ('<layer>/<property>.x', …) when its easing differs.
  const value = (name: string, fallback: number[]) => {
    const track = animation.clip.tracks.get(name);
    if (track) return Array.from(track.value(time));
    return fallback.map((f, j) => {
      const part = animation.clip.tracks.get(`${name}.${'xyz'[j]}`);
      return part ? part.valueScalar(time) : f;
    });
  };
  let m = [1, 0, 0, 1, 0, 0];
  const seen = new Set<number>();
  for (let i: number | undefined = layer; i !== undefined && !seen.has(i); ) {
    seen.add(i);
    const info: LottieLayerInfo = animation.layers[i]!;
    const name = info.name;
    const position = value(`${name}/position`, [0, 0]);
    const own = lottieTransformMatrix(
      value(`${name}/anchor`, [0, 0]),
      position,
      value(`${name}/scale`, [100, 100]),
      value(`${name}/rotation`, [0])[0]!,
    );
    m = [
      own[0]! * m[0]! + own[2]! * m[1]!,
      own[1]! * m[0]! + own[3]! * m[1]!,
      own[0]! * m[2]! + own[2]! * m[3]!,
      own[1]! * m[2]! + own[3]! * m[3]!,
      own[0]! * m[4]! + own[2]! * m[5]! + own[4]!,
      own[1]! * m[4]! + own[3]! * m[5]! + own[5]!,
    ];
    const parent: number | null = info.parent;
    i = parent === null ? undefined : animation.layers.findIndex((l) => l.index === parent);
    if (i === -1) i = undefined;
  }
  return m;
}

/** A clip and paths to write with {@link toLottie}. */
export interface LottieDocumentInput {
  /** Transform tracks named `'<layer>/<property>'`. */
  readonly clip?: Clip;
  /** Static shapes; each goes into the layer named `layer` (default `'path <i>'`). */
  readonly paths?: readonly (HermitePath | HermiteSpline | LottiePathInput)[];
  /** The composition's name (`nm`); default the clip's name. */
  readonly name?: string;
}

/** A static shape for {@link toLottie}, placed in a named layer. */
export interface LottiePathInput {
  /** The layer's name: the layer that the clip's `'<layer>/…'` tracks animate. */
  readonly layer: string;
  /** The shape (2-D). */
  readonly path: HermitePath | HermiteSpline;
}

/** The Lottie (Bodymovin 5.7) document that {@link toLottie} writes: the fields lottie-web reads, and the report. */
export interface LottieJSON {
  /** The Bodymovin version written, `'5.7.0'`. */
  readonly v: string;
  /** Frames per second. */
  readonly fr: number;
  /** In point, frames (0). */
  readonly ip: number;
  /** Out point, frames: the clip's duration in frames, rounded up. */
  readonly op: number;
  /** Width, px. */
  readonly w: number;
  /** Height, px. */
  readonly h: number;
  /** The composition's name. */
  readonly nm: string;
  /** 0: a 2-D composition. */
  readonly ddd: number;
  /** Always empty: no images or precomps are written. */
  readonly assets: readonly unknown[];
  /** One shape layer per layer name (Bodymovin layer objects). */
  readonly layers: readonly object[];
  /** The generator and the per-track report. */
  readonly meta: {
    /** The generator, `'hermite'`. */
    readonly g: string;
    /** What happened to each track. */
    readonly hermite: {
      /** Per track: exact, split, sampled (with the worst error) or skipped (with the reason). */
      readonly tracks: readonly LottieTrackReport[];
    };
  };
}

/** Options of {@link toLottie}. */
export interface ToLottieOptions {
  /** Frames per second, > 0. */
  readonly frameRate: number;
  /** Composition width in px, > 0. */
  readonly width: number;
  /** Composition height in px, > 0. */
  readonly height: number;
  /** The tolerance of sampled segments (the tracks' units). Default 1e-6. */
  readonly tolerance?: number;
}

/**
 * Writes a clip (tracks named `'<layer>/<anchor|position|scale|rotation|opacity>'`) and static 2-D paths as a minimal
 * Lottie 5 document that lottie-web plays. Each Hermite, linear or weighted segment becomes one key whose cubic
 * Bézier easing is the segment exactly (up to rounding, docs/lottie.md); positions are written as separated
 * dimensions; a segment between equal values with non-zero slopes is split into easable pieces (exact for Hermite).
 * The document's `meta.hermite.tracks` says, per track, whether it was written exactly, split, sampled (with the worst
 * error) or skipped (quaternion tracks, unknown names; wrap modes other than clamp are noted).
 * @throws TypeError / RangeError naming the option: a frame rate, width or height that is not a positive number, an
 *   input that is neither a `Clip` nor `{ clip?, paths? }`, a path that is not 2-D.
 * @example
 * ```ts
 * const lottie = toLottie(clip, { frameRate: 30, width: 512, height: 512 });
 * JSON.stringify(lottie); // play it with lottie-web's loadAnimation({ animationData: lottie })
 * ```
 */
export function toLottie(input: Clip | LottieDocumentInput, options: ToLottieOptions): LottieJSON {
  if (typeof options !== 'object' || options === null)
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  const positive = (v: unknown, name: string) => {
    const x = finiteNumber(v, name);
    if (!(x > 0)) throw new RangeError(`${name} must be > 0, got ${x}`);
    return x;
  };
  const frameRate = positive(options.frameRate, 'frameRate');
  const width = positive(options.width, 'width');
  const height = positive(options.height, 'height');
  const tolerance = options.tolerance === undefined ? 1e-6 : positive(options.tolerance, 'tolerance');
  if (typeof input !== 'object' || input === null)
    throw new TypeError(`input must be a Clip or { clip, paths }, got ${describe(input)}`);
  const isClip = 'tracks' in input && input.tracks instanceof Map;
  const doc: LottieDocumentInput = isClip ? { clip: input as Clip } : (input as LottieDocumentInput);
  const shapes: LottieShapeInput[] = (doc.paths ?? []).map((entry, i) => {
    const named = entry instanceof HermitePath || entry instanceof HermiteSpline ? null : (entry as LottiePathInput);
    const path = named ? named.path : (entry as HermitePath | HermiteSpline);
    const splines = path instanceof HermitePath ? path.subpaths : path instanceof HermiteSpline ? [path] : null;
    if (!splines) throw new TypeError(`paths[${i}] must be a HermitePath or HermiteSpline, got ${describe(path)}`);
    return {
      layer: named?.layer ?? `path ${i}`,
      fillRule: path instanceof HermitePath ? path.fillRule : 'nonzero',
      beziers: splines.map((s, k) => {
        if (s.dimension !== 2) throw new RangeError(`paths[${i}] subpath ${k} must be 2-D, got ${s.dimension}-D`);
        const flat = new Float64Array(8 * s.segmentCount);
        for (let j = 0; j < s.segmentCount; j++) flat.set(s.segmentBezier(j), 8 * j);
        return { flat, closed: s.closed };
      }),
    };
  });
  const name = doc.name ?? doc.clip?.name ?? '';
  return writeLottie(doc.clip ?? null, shapes, { frameRate, width, height, tolerance, name }).lottie;
}
