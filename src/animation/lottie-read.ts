/**
 * The strict reader of Lottie (Bodymovin) JSON: the animation's frame rate, in and out points and size; each layer's
 * transform as keyframe tracks; shape layers' paths. What the library cannot represent is listed in `skipped`.
 *
 * The reader walks the schema it knows with own-property reads (io/json-read.ts), never the input's own shape, and
 * never copies an input key onto an object, so `__proto__` keys are inert. Size limits ({@link LOTTIE_LIMITS}) are
 * checked before the arrays they bound are read. Errors name the JSON path. Keys are converted by
 * `lottie-keys.ts` (exact) or `lottie-spatial.ts` (sampled spatial paths); shapes by `lottie-shapes.ts`.
 * @module
 */
import { indexPath, type JSONObject, JSONReader, keyPath, parseJSONText } from '../io/json-read.ts';
import { Clip } from './clip.ts';
import { KeyframeTrack } from './keyframe-track.ts';
import { isAnimated, LOTTIE_LIMITS, type LottieContext, type LottieSkipped, numbers, readKeys } from './lottie-json.ts';
import { type LottieKey, lottieKeysToTrack } from './lottie-keys.ts';
import { type LottieShapeData, readShapes } from './lottie-shapes.ts';
import { sampleSpatial } from './lottie-spatial.ts';

/** The default tolerance of sampled spatial position tracks, in pixels (the composition's units). */
export const LOTTIE_SPATIAL_TOLERANCE = 1e-3;

/**
 * The transform properties read from a layer (`ks`): `'anchor'` and `'position'` (px), `'scale'` (percent),
 * `'rotation'` (degrees, clockwise on screen), `'opacity'` (0–100).
 */
export type LottieProperty = 'anchor' | 'position' | 'scale' | 'rotation' | 'opacity';

/** What a track of the clip means. */
export interface LottieTrackInfo {
  /** The track's name in the clip: `'<layer>/<property>'`, or `'<layer>/<property>.<x|y|z>'` for one dimension. */
  readonly name: string;
  /** Index into `layers`. */
  readonly layer: number;
  /** The transform property, or `'path'` for an animated shape path's vertices. */
  readonly property: LottieProperty | 'path';
  /** The value dimensions this track holds (indices into the Lottie value; x = 0, y = 1, z = 2). */
  readonly dimensions: readonly number[];
  /** px for anchor and position, percent for scale, degrees (clockwise on screen) for rotation, 0–100 opacity. */
  readonly unit: 'px' | '%' | 'deg' | 'vertices';
  /** True when the track is Lottie's motion exactly (up to rounding); false when sampled (spatial paths). */
  readonly exact: boolean;
  /** For a sampled track, the worst distance from the exact motion found at the check points (px). */
  readonly worstError: number;
}

/** A layer. Its transform is `translate(position)·rotate(rotation)·scale(scale/100)·translate(−anchor)`. */
export interface LottieLayerInfo {
  /** The layer's `nm` (made unique with ` #<ind>` when repeated); its tracks are named `'<name>/…'`. */
  readonly name: string;
  /** Lottie's `ind`. */
  readonly index: number;
  /** The parent's `ind`, if any (its transform applies after this one's). */
  readonly parent: number | null;
  /** `'shape'`, `'null'`, `'solid'`, `'precomp'`, `'image'`, `'text'` or `'other'`. */
  readonly type: string;
  /** In point, seconds. */
  readonly inPoint: number;
  /** Out point, seconds. */
  readonly outPoint: number;
}

/** The result of {@link readLottie}; the facade turns `shapes` into `HermitePath`s. */
export interface LottieReadResult {
  readonly version: string;
  readonly frameRate: number;
  /** Seconds. */
  readonly inPoint: number;
  readonly outPoint: number;
  readonly width: number;
  readonly height: number;
  readonly clip: Clip;
  readonly tracks: readonly LottieTrackInfo[];
  readonly layers: readonly LottieLayerInfo[];
  readonly shapes: readonly LottieShapeData[];
  readonly skipped: readonly LottieSkipped[];
}

const LAYER_TYPES: Record<number, string> = { 0: 'precomp', 1: 'solid', 2: 'image', 3: 'null', 4: 'shape', 5: 'text' };
const UNITS = { anchor: 'px', position: 'px', scale: '%', rotation: 'deg', opacity: '%' } as const;
const AXES = ['x', 'y', 'z'];

function noteExpression(c: LottieContext, prop: JSONObject, path: string) {
  if (c.reader.get(prop, 'x') !== undefined) {
    c.skipped.push({
      path: keyPath(path, 'x'),
      what: 'expression',
      reason: 'expressions are not evaluated; the keys are',
    });
  }
}

/** Reads one transform property into tracks (added to `tracks`/`info`). */
function readProperty(
  c: LottieContext,
  value: unknown,
  path: string,
  layer: number,
  layerName: string,
  property: LottieProperty,
  tracks: Map<string, KeyframeTrack>,
  info: LottieTrackInfo[],
) {
  const prop = c.reader.object(value, path);
  noteExpression(c, prop, path);
  const base = `${layerName}/${property}`;
  const add = (name: string, track: KeyframeTrack, dims: number[], exact: boolean, worstError: number) => {
    tracks.set(name, track);
    info.push({ name, layer, property, dimensions: dims, unit: UNITS[property], exact, worstError });
  };
  const k = c.reader.required(prop, path, 'k', 'the value or keyframes');
  if (!isAnimated(c, prop)) {
    const v = numbers(c, k, keyPath(path, 'k'));
    add(
      base,
      new KeyframeTrack({ times: [0], values: [v] }),
      v.map((_, j) => j),
      true,
      0,
    );
    return;
  }
  const { keys, raw } = readKeys(c, k, keyPath(path, 'k'), (v, p) => numbers(c, v, p));
  const d = keys[0]!.s.length;
  keys.forEach((key, i) => {
    if (key.s.length !== d) {
      throw c.reader.rangeError(
        keyPath(indexPath(keyPath(path, 'k'), i), 's'),
        `has ${key.s.length} values, key 0 has ${d}`,
      );
    }
  });
  const lottieKeys = keys as LottieKey[];
  // Spatial handles (position): a segment whose `to`/`ti` are non-zero moves along a Bézier path: sampled.
  const spatial = raw.map((o, i) => {
    const to = c.reader.get(o, 'to');
    const ti = c.reader.get(o, 'ti');
    if (to === undefined || ti === undefined) return null;
    const p = indexPath(keyPath(path, 'k'), i);
    const a = numbers(c, to, keyPath(p, 'to'));
    const b = numbers(c, ti, keyPath(p, 'ti'));
    return a.some((x) => x !== 0) || b.some((x) => x !== 0) ? { to: a, ti: b } : null;
  });
  if (spatial.some((s) => s !== null)) {
    const samples = sampleSpatial(lottieKeys, spatial, c.frameRate, c.tolerance);
    const track = new KeyframeTrack({
      times: samples.times,
      values: samples.values,
      inTangents: samples.inTangents,
      outTangents: samples.outTangents,
      interpolation: samples.interpolation,
      tangentMode: 'broken',
    });
    add(
      base,
      track,
      keys[0]!.s.map((_, j) => j),
      false,
      samples.worstError,
    );
    return;
  }
  // Dimensions whose time handles agree at every key share one track (one set of weights); others get their own.
  const sameTime = (j: number) =>
    lottieKeys.every(
      (key) => !key.o || ((key.o.x[j] ?? key.o.x[0]) === key.o.x[0] && (key.i!.x[j] ?? key.i!.x[0]) === key.i!.x[0]),
    );
  const dims = keys[0]!.s.map((_, j) => j);
  const groups = dims.every(sameTime) ? [dims] : dims.map((j) => [j]);
  for (const group of groups) {
    const name = groups.length === 1 ? base : `${base}.${AXES[group[0]!] ?? group[0]}`;
    add(name, new KeyframeTrack(lottieKeysToTrack(lottieKeys, group, c.frameRate)), group, true, 0);
  }
}

/** Reads a layer's transform `ks` (module header). Skew, orientation and x/y rotations are reported, not read. */
function readTransform(
  c: LottieContext,
  ks: JSONObject,
  path: string,
  layer: number,
  name: string,
  tracks: Map<string, KeyframeTrack>,
  info: LottieTrackInfo[],
) {
  const get = (key: string) => c.reader.get(ks, key);
  if (get('a') !== undefined) readProperty(c, get('a'), keyPath(path, 'a'), layer, name, 'anchor', tracks, info);
  const p = get('p');
  if (p !== undefined) {
    const po = c.reader.object(p, keyPath(path, 'p'));
    if (c.reader.get(po, 's') === true) {
      for (const [j, axis] of AXES.entries()) {
        const sub = c.reader.get(po, axis);
        if (sub === undefined) continue;
        const before = info.length;
        readProperty(c, sub, keyPath(keyPath(path, 'p'), axis), layer, name, 'position', tracks, info);
        // A separated dimension is one track named position.<axis>.
        const added = info.splice(before);
        for (const t of added) {
          const track = tracks.get(t.name)!;
          tracks.delete(t.name);
          const renamed = `${name}/position.${axis}`;
          tracks.set(renamed, track);
          info.push({ ...t, name: renamed, dimensions: [j] });
        }
      }
    } else readProperty(c, p, keyPath(path, 'p'), layer, name, 'position', tracks, info);
  }
  if (get('s') !== undefined) readProperty(c, get('s'), keyPath(path, 's'), layer, name, 'scale', tracks, info);
  const r = get('r') ?? get('rz');
  if (r !== undefined) {
    readProperty(c, r, keyPath(path, get('r') !== undefined ? 'r' : 'rz'), layer, name, 'rotation', tracks, info);
  }
  if (get('o') !== undefined) readProperty(c, get('o'), keyPath(path, 'o'), layer, name, 'opacity', tracks, info);
  for (const key of ['sk', 'sa', 'rx', 'ry', 'or']) {
    const v = get(key);
    if (v === undefined) continue;
    const o = c.reader.object(v, keyPath(path, key));
    const k = c.reader.get(o, 'k');
    const zero = typeof k === 'number' ? k === 0 : Array.isArray(k) && k.every((x) => x === 0);
    if (!zero || isAnimated(c, o)) {
      c.skipped.push({
        path: keyPath(path, key),
        what: `transform.${key}`,
        reason: 'skew and 3-D rotations are not read',
      });
    }
  }
}

/**
 * Reads a Lottie document (module header). `json` is the parsed object or its text.
 * @throws HermiteJSONSyntaxError / TypeError / RangeError with the JSON path: not JSON, an unknown major version
 *   (below 4 or above 5), a missing or non-positive frame rate, bad keyframes, over-limit sizes.
 */
export function readLottie(json: unknown, tolerance = LOTTIE_SPATIAL_TOLERANCE): LottieReadResult {
  const value =
    typeof json === 'string' ? parseJSONText(json, 'lottie', LOTTIE_LIMITS.maxLength, 'LOTTIE_LIMITS.maxLength') : json;
  const reader = new JSONReader('lottie');
  const root = reader.object(value, '', 'a Lottie JSON object');
  const version = reader.string(reader.required(root, '', 'v', 'the Bodymovin version string'), 'v', 1, 100, '100');
  const major = Number(/^(\d+)\./.exec(version)?.[1]);
  if (!(major >= 4 && major <= 5)) {
    throw reader.rangeError('v', `is version "${version}"; this reader knows Bodymovin 4.x and 5.x`);
  }
  const frameRate = reader.number(reader.required(root, '', 'fr', 'the frame rate'), 'fr');
  if (!(frameRate > 0)) throw reader.rangeError('fr', `must be a positive frame rate, got ${frameRate}`);
  const ip = reader.number(reader.required(root, '', 'ip', 'the in point'), 'ip');
  const op = reader.number(reader.required(root, '', 'op', 'the out point'), 'op');
  const width = reader.number(reader.get(root, 'w') ?? 0, 'w');
  const height = reader.number(reader.get(root, 'h') ?? 0, 'h');
  const c: LottieContext = { reader, frameRate, tolerance, skipped: [], keys: 0 };
  const list = reader.array(
    reader.required(root, '', 'layers', 'the layers'),
    'layers',
    LOTTIE_LIMITS.maxLayers,
    'layers',
    'LOTTIE_LIMITS.maxLayers',
  );
  const tracks = new Map<string, KeyframeTrack>();
  const info: LottieTrackInfo[] = [];
  const layers: LottieLayerInfo[] = [];
  const shapes: LottieShapeData[] = [];
  const used = new Set<string>();
  for (const [i, item] of list.entries()) {
    const path = indexPath('layers', i);
    const o = reader.object(item, path);
    const ty = reader.integer(reader.required(o, path, 'ty', 'the layer type'), keyPath(path, 'ty'), 0, 1000);
    const type = LAYER_TYPES[ty] ?? 'other';
    const index = reader.number(reader.get(o, 'ind') ?? i, keyPath(path, 'ind'));
    let name =
      reader.string(reader.get(o, 'nm') ?? `layer ${index}`, keyPath(path, 'nm'), 0, 1000, '1000') || `layer ${index}`;
    if (used.has(name)) name = `${name} #${index}`;
    used.add(name);
    const parent = reader.get(o, 'parent');
    layers.push({
      name,
      index,
      parent: parent === undefined ? null : reader.number(parent, keyPath(path, 'parent')),
      type,
      inPoint: reader.number(reader.get(o, 'ip') ?? ip, keyPath(path, 'ip')) / frameRate,
      outPoint: reader.number(reader.get(o, 'op') ?? op, keyPath(path, 'op')) / frameRate,
    });
    const ks = reader.get(o, 'ks');
    if (ks !== undefined)
      readTransform(c, reader.object(ks, keyPath(path, 'ks')), keyPath(path, 'ks'), i, name, tracks, info);
    if (reader.get(o, 'sr') !== undefined && reader.get(o, 'sr') !== 1) {
      c.skipped.push({ path: keyPath(path, 'sr'), what: 'time stretch', reason: 'layer time stretch is not applied' });
    }
    if (reader.get(o, 'tm') !== undefined) {
      c.skipped.push({ path: keyPath(path, 'tm'), what: 'time remap', reason: 'time remapping is not applied' });
    }
    for (const [key, what] of [
      ['ef', 'effects'],
      ['masksProperties', 'masks'],
      ['t', 'text'],
    ] as const) {
      if (reader.get(o, key) !== undefined)
        c.skipped.push({ path: keyPath(path, key), what, reason: `${what} are not read` });
    }
    if (type === 'shape') {
      const found = readShapes(c, reader.get(o, 'shapes'), keyPath(path, 'shapes'), i, name, LOTTIE_LIMITS);
      shapes.push(...found.shapes);
      for (const [n, t] of found.tracks) {
        tracks.set(n, t);
        info.push({
          name: n,
          layer: i,
          property: 'path',
          dimensions: [],
          unit: 'vertices',
          exact: true,
          worstError: 0,
        });
      }
    } else if (type !== 'null') {
      c.skipped.push({
        path,
        what: `${type} layer`,
        reason: `the contents of ${type} layers are not read; the transform is`,
      });
    }
  }
  for (const key of ['assets', 'markers', 'fonts', 'chars']) {
    const v = reader.get(root, key);
    if (Array.isArray(v) && v.length > 0) c.skipped.push({ path: key, what: key, reason: `${key} are not read` });
  }
  return {
    version,
    frameRate,
    inPoint: ip / frameRate,
    outPoint: op / frameRate,
    width,
    height,
    clip: new Clip({
      name: reader.string(reader.get(root, 'nm') ?? '', 'nm', 0, 1000, '1000'),
      tracks,
      duration: Math.max(op / frameRate, 0),
    }),
    tracks: info,
    layers,
    shapes,
    skipped: c.skipped,
  };
}
