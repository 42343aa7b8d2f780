/**
 * glTF 2.0 import of one animation into a `Clip` (specification §3.11 and Appendix C).
 *
 * Each channel becomes a track named `'<node>/<path>'` (`clip.ts`), where `<node>` is the node's name, `node<i>` for
 * an unnamed node, and `<name>#<i>` when several nodes share a name. Samplers map back exactly: `CUBICSPLINE` to
 * `'hermite'` with in-tangents a_k and out-tangents b_k (per second, F15) and tangent modes `'free'`/`'broken'`;
 * `LINEAR` to `'linear'` (slerp for rotations); `STEP` to `'step'`. Rotation channels give rotation tracks.
 * `extras.hermite` (written by `exportGLTF`) restores wrap modes and the clip duration; without it the wrap is clamp
 * and the duration is the latest key time.
 *
 * Strict checks, each naming the JSON path (the errors of the strict JSON reader, `io/json-read.ts`): the asset
 * version (2.x), GLB structure (`io/glb.ts`), buffer/view/accessor bounds (`io/gltf-read.ts`), sampler
 * interpolation, accessor types and counts (input: float SCALAR, strictly increasing; output count = keys × (3 for
 * CUBICSPLINE) × (morph targets for weights)), repeated targets, sizes above `MAX_GLTF_BYTES` (= `MAX_GLB_BYTES`),
 * accessors beyond their buffer view or above `MAX_GLTF_ACCESSOR_VALUES` (checked before allocating).
 * Channels without a target node are skipped, as the specification says.
 * @module
 */

import { describe } from '../base/validate.ts';
import { checkGLBSize, isGLB, MAX_GLTF_BYTES, readGLB } from '../io/glb.ts';
import { GLTFReader, type ResolveURI } from '../io/gltf-read.ts';
import { type JSONObject, parseJSONText } from '../io/json-read.ts';
import { decodeUTF8 } from '../io/utf8.ts';
import { Clip, TARGET_PATHS, type TargetPath } from './clip.ts';
import { KeyframeTrack } from './keyframe-track.ts';
import { type Interpolation, readWrap, type TrackWrap } from './track-options.ts';

/** Options of {@link importGLTF}. */
export interface ImportGLTFOptions {
  /** Which animation to read: its index or its name. Default 0. */
  readonly animation?: number | string;
  /**
   * Hands over the bytes of each external buffer (a `.gltf` with a separate `.bin`): called with the buffer's `uri`
   * as written in the JSON, it returns a `Uint8Array`. Without it an external buffer is an error naming the URI; the
   * importer never fetches anything itself.
   */
  readonly resolveURI?: ResolveURI;
}

/** The three sampler interpolations of glTF 2.0. */
const INTERPOLATION: Readonly<Record<string, Interpolation>> = {
  LINEAR: 'linear',
  STEP: 'step',
  CUBICSPLINE: 'hermite',
};

/** The glTF JSON (still unchecked) and the BIN chunk of the input. */
function decode(input: unknown): { json: unknown; bin: Uint8Array | null } {
  if (typeof input === 'string') {
    return { json: parseJSONText(input, 'glTF text', MAX_GLTF_BYTES, 'MAX_GLTF_BYTES'), bin: null };
  }
  let bytes: Uint8Array | null = null;
  if (input instanceof ArrayBuffer) bytes = new Uint8Array(input);
  else if (input instanceof Uint8Array) bytes = input;
  if (bytes) {
    checkGLBSize(bytes.length, 'glTF input length');
    const first = bytes.findIndex(
      (b) => b !== 0x20 && b !== 0x0a && b !== 0x0d && b !== 0x09 && b !== 0xef && b !== 0xbb && b !== 0xbf,
    );
    if (!isGLB(bytes) && first >= 0 && bytes[first] === 0x7b) {
      const text = decodeUTF8(bytes, 'glTF JSON');
      return { json: parseJSONText(text, 'glTF JSON', MAX_GLTF_BYTES, 'MAX_GLTF_BYTES'), bin: null };
    }
    return readGLB(bytes);
  }
  if (typeof input === 'object' && input !== null && !ArrayBuffer.isView(input)) return { json: input, bin: null };
  throw new TypeError('importGLTF needs a .glb as a Uint8Array or ArrayBuffer, or .gltf JSON as text or an object');
}

function checkAsset(r: GLTFReader): void {
  const asset = r.object(r.json.asset, 'asset');
  const version = asset.version;
  if (typeof version !== 'string') throw r.typeError('asset.version', 'a string', version);
  if (!/^2\.\d+$/.test(version)) throw r.rangeError('asset.version', `must be "2.x", got ${describe(version)}`);
  if (asset.minVersion !== undefined && asset.minVersion !== '2.0') {
    throw r.rangeError(
      'asset.minVersion',
      `${describe(asset.minVersion)} is newer than 2.0, which this reader supports`,
    );
  }
}

function nodeNames(r: GLTFReader): string[] {
  const raw = r.list('nodes', true).map((n, i) => {
    const name = r.object(n, `nodes[${i}]`).name;
    return typeof name === 'string' && name !== '' ? name : `node${i}`;
  });
  const uses = new Map<string, number>();
  for (const name of raw) uses.set(name, (uses.get(name) ?? 0) + 1);
  return raw.map((name, i) => (uses.get(name)! > 1 ? `${name}#${i}` : name));
}

function hermiteExtras(r: GLTFReader, extras: unknown, path: string): JSONObject | null {
  if (extras === undefined || typeof extras !== 'object' || extras === null) return null;
  const h = (extras as JSONObject).hermite;
  return h === undefined ? null : r.object(h, `${path}.extras.hermite`);
}

/**
 * Reads a glTF 2.0 animation into a {@link Clip} (module header): `.glb` bytes (Uint8Array or ArrayBuffer), `.gltf`
 * JSON text (a string, or UTF-8 bytes that start with `{`), or the parsed JSON object. Buffers are the GLB BIN
 * chunk, base64 `data:` URIs, or external files handed over by `options.resolveURI`. The round trip `importGLTF(exportGLTF(clip))` is exact up to float32: the times,
 * values and used tangents are those of the clip rounded to float32, so every track evaluates as glTF plays it.
 * @throws HermiteJSONTypeError / HermiteJSONRangeError with the JSON `path` of a bad value; RangeError naming the
 *   byte offset of a bad GLB container, or a size beyond `MAX_GLTF_BYTES`; TypeError for bytes that are not UTF-8 or
 *   an input of the wrong kind; HermiteJSONSyntaxError (with the `position`) for text that is not JSON; the
 *   `KeyframeTrack` constructor's errors prefixed with the sampler's path.
 * @example
 * ```ts
 * const clip = importGLTF(exportGLTF(original));
 * clip.tracks.get('node/translation')?.value(0.5);
 * ```
 */
export function importGLTF(input: Uint8Array | ArrayBuffer | string | object, options: ImportGLTFOptions = {}): Clip {
  if (options.resolveURI !== undefined && typeof options.resolveURI !== 'function') {
    throw new TypeError(
      `options.resolveURI must be a function (uri) => Uint8Array, got ${describe(options.resolveURI)}`,
    );
  }
  const { json, bin } = decode(input);
  const r = new GLTFReader(json, bin, options.resolveURI);
  checkAsset(r);
  const animations = r.list('animations', true);
  if (animations.length === 0) throw r.error('animations', 'glTF has no animations');
  const index = pick(animations, options.animation);
  const apath = `animations[${index}]`;
  const animation = r.object(animations[index], apath);
  const names = nodeNames(r);
  const nodes = r.list('nodes', true);
  const samplers = r.array(animation.samplers, `${apath}.samplers`);
  const tracks: [string, KeyframeTrack][] = [];
  const used = new Set<string>();
  let latest = 0;
  r.array(animation.channels, `${apath}.channels`).forEach((c, ci) => {
    const cpath = `${apath}.channels[${ci}]`;
    const channel = r.object(c, cpath);
    const target = r.object(channel.target, `${cpath}.target`);
    if (target.node === undefined) return;
    const node = r.index(target.node, `${cpath}.target.node`, nodes.length, 'nodes');
    const path = target.path;
    if (typeof path !== 'string' || !(TARGET_PATHS as readonly string[]).includes(path)) {
      throw r.rangeError(`${cpath}.target.path`, `must be one of ${TARGET_PATHS.join(', ')}, got ${describe(path)}`);
    }
    const key = `${node}/${path}`;
    if (used.has(key))
      throw r.rangeError(cpath, `targets node ${node} ${path} again; each target may be animated once`);
    used.add(key);
    const si = r.index(channel.sampler, `${cpath}.sampler`, samplers.length, `${apath}.samplers`);
    const spath = `${apath}.samplers[${si}]`;
    const track = readSampler(r, r.object(samplers[si], spath), spath, path as TargetPath, node);
    latest = Math.max(latest, track.domain[1]);
    tracks.push([`${names[node]}/${path}`, track]);
  });
  const extras = hermiteExtras(r, animation.extras, apath);
  let duration = latest;
  if (extras?.duration !== undefined) {
    const d = extras.duration;
    const dpath = `${apath}.extras.hermite.duration`;
    if (r.number(d, dpath) < 0) throw r.rangeError(dpath, `must be a finite number ≥ 0, got ${describe(d)}`);
    duration = d as number;
  }
  const name = typeof animation.name === 'string' ? animation.name : '';
  return new Clip({ name, duration, tracks });
}

/** The index of the animation `choice` names (default 0). Errors name `options.animation`, not a JSON path. */
function pick(animations: readonly unknown[], choice: number | string | undefined): number {
  if (choice === undefined) return 0;
  if (typeof choice === 'string') {
    const index = animations.findIndex((a) => (a as JSONObject | null)?.name === choice);
    if (index < 0) throw new RangeError(`glTF has no animation named ${JSON.stringify(choice)}`);
    return index;
  }
  if (typeof choice !== 'number')
    throw new TypeError(`options.animation must be an index into animations or a name, got ${describe(choice)}`);
  if (!Number.isInteger(choice) || choice < 0 || choice >= animations.length) {
    throw new RangeError(
      `options.animation = ${describe(choice)} is not an index into animations (length ${animations.length})`,
    );
  }
  return choice;
}

function readSampler(r: GLTFReader, s: JSONObject, spath: string, path: TargetPath, node: number): KeyframeTrack {
  const mode = s.interpolation === undefined ? 'LINEAR' : s.interpolation;
  if (typeof mode !== 'string' || INTERPOLATION[mode] === undefined) {
    throw r.rangeError(`${spath}.interpolation`, `must be LINEAR, STEP or CUBICSPLINE, got ${describe(mode)}`);
  }
  const accessors = r.list('accessors').length;
  const ii = r.index(s.input, `${spath}.input`, accessors, 'accessors');
  const oi = r.index(s.output, `${spath}.output`, accessors, 'accessors');
  const input = r.accessor(ii);
  const ipath = `accessors[${ii}] (input of ${spath})`;
  if (input.type !== 'SCALAR' || input.componentType !== 5126) {
    throw r.error(
      `accessors[${ii}]`,
      `${ipath} must be a float SCALAR accessor, got ${input.type} of componentType ${input.componentType}`,
    );
  }
  const n = input.count;
  for (let i = 1; i < n; i++) {
    if (!(input.data[i]! > input.data[i - 1]!)) {
      throw r.error(
        `accessors[${ii}]`,
        `${ipath}: time ${i} = ${input.data[i]} is not greater than time ${i - 1} = ${input.data[i - 1]}`,
      );
    }
  }
  const output = r.accessor(oi);
  const opath = `accessors[${oi}] (output of ${spath})`;
  const wantType = path === 'rotation' ? 'VEC4' : path === 'weights' ? 'SCALAR' : 'VEC3';
  if (output.type !== wantType) {
    throw r.error(`accessors[${oi}]`, `${opath} must be ${wantType} for ${path}, got ${output.type}`);
  }
  if ((path === 'translation' || path === 'scale') && output.componentType !== 5126) {
    throw r.error(`accessors[${oi}]`, `${opath} must be float for ${path}, got componentType ${output.componentType}`);
  }
  const per = mode === 'CUBICSPLINE' ? 3 : 1;
  let d = output.components;
  if (path === 'weights') {
    d = output.count / (per * n);
    if (!Number.isInteger(d) || d < 1) {
      throw r.error(
        `accessors[${oi}]`,
        `${opath} has count ${output.count}, not a multiple of ${per} × ${n} keys (${mode} weights)`,
      );
    }
    const targets = morphTargetCount(r, r.object(r.list('nodes')[node], `nodes[${node}]`).mesh, node);
    if (targets !== null && targets !== d) {
      throw r.error(
        `accessors[${oi}]`,
        `${opath} animates ${d} weights, but nodes[${node}]'s mesh has ${targets} morph targets`,
      );
    }
  } else if (output.count !== per * n) {
    throw r.error(
      `accessors[${oi}]`,
      `${opath} has count ${output.count}; ${mode} with ${n} keys needs ${per === 3 ? `3 × ${n} = ` : ''}${per * n}`,
    );
  }
  const values: Float64Array[] = [];
  const inTangents: Float64Array[] = [];
  const outTangents: Float64Array[] = [];
  const at = (e: number) => output.data.slice(e * d, (e + 1) * d);
  for (let i = 0; i < n; i++) {
    if (per === 3) {
      inTangents.push(at(3 * i));
      values.push(at(3 * i + 1));
      outTangents.push(at(3 * i + 2));
    } else {
      values.push(at(i));
    }
  }
  const extras = hermiteExtras(r, s.extras, spath);
  const wrap: TrackWrap =
    extras?.wrap === undefined ? readWrap(undefined) : readWrap(extras.wrap, `${spath}.extras.hermite.wrap`);
  try {
    return new KeyframeTrack({
      times: input.data,
      values,
      interpolation: INTERPOLATION[mode],
      kind: path === 'rotation' ? 'rotation' : 'vector',
      wrap,
      ...(per === 3 ? { inTangents, outTangents } : {}),
    });
  } catch (error) {
    if (error instanceof Error) error.message = `${spath}: ${error.message}`;
    throw error;
  }
}

function morphTargetCount(r: GLTFReader, mesh: unknown, node: number): number | null {
  if (mesh === undefined) return null;
  const mi = r.index(mesh, `nodes[${node}].mesh`, r.list('meshes').length, 'meshes');
  const mpath = `meshes[${mi}]`;
  const primitives = r.array(r.object(r.list('meshes')[mi], mpath).primitives, `${mpath}.primitives`);
  if (primitives.length === 0) return null;
  const targets = r.object(primitives[0], `${mpath}.primitives[0]`).targets;
  return targets === undefined ? 0 : r.array(targets, `${mpath}.primitives[0].targets`).length;
}
