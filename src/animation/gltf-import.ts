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
 * Strict checks, each naming the JSON path: the asset version (2.x), GLB structure (`glb.ts`), buffer/view/accessor
 * bounds (`gltf-read.ts`), sampler interpolation, accessor types and counts (input: float SCALAR, strictly
 * increasing; output count = keys × (3 for CUBICSPLINE) × (morph targets for weights)), repeated targets, sizes
 * above `MAX_GLTF_BYTES`. Channels without a target node are skipped, as the specification says.
 * @module
 */

import { GLB_MAGIC, MAX_GLTF_BYTES, parseJSONText, readGLB } from '../io/glb.ts';
import { decodeUTF8 } from '../io/utf8.ts';
import { Clip, TARGET_PATHS, type TargetPath } from './clip.ts';
import { arrayAt, GLTFReader, indexAt, type JSONObject, objectAt } from './gltf-read.ts';
import { KeyframeTrack } from './keyframe-track.ts';
import { type Interpolation, readWrap, type TrackWrap } from './track-options.ts';

/** Options of {@link importGLTF}. */
export interface ImportGLTFOptions {
  /** Which animation to read: its index or its name. Default 0. */
  readonly animation?: number | string;
}

/** The three sampler interpolations of glTF 2.0. */
const INTERPOLATION: Readonly<Record<string, Interpolation>> = {
  LINEAR: 'linear',
  STEP: 'step',
  CUBICSPLINE: 'hermite',
};

function decode(input: unknown): { json: JSONObject; bin: Uint8Array | null } {
  if (typeof input === 'string') {
    if (input.length > MAX_GLTF_BYTES) throw new RangeError(`glTF text exceeds MAX_GLTF_BYTES = ${MAX_GLTF_BYTES}`);
    return { json: objectAt(parseJSONText(input, 'glTF text'), 'glTF'), bin: null };
  }
  let bytes: Uint8Array | null = null;
  if (input instanceof ArrayBuffer) bytes = new Uint8Array(input);
  else if (input instanceof Uint8Array) bytes = input;
  if (bytes) {
    if (bytes.length > MAX_GLTF_BYTES) throw new RangeError(`glTF input exceeds MAX_GLTF_BYTES = ${MAX_GLTF_BYTES}`);
    const magic = bytes.length >= 4 ? new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) : 0;
    const first = bytes.findIndex(
      (b) => b !== 0x20 && b !== 0x0a && b !== 0x0d && b !== 0x09 && b !== 0xef && b !== 0xbb && b !== 0xbf,
    );
    if (magic !== GLB_MAGIC && first >= 0 && bytes[first] === 0x7b) {
      return { json: objectAt(parseJSONText(decodeUTF8(bytes, 'glTF JSON'), 'glTF JSON'), 'glTF'), bin: null };
    }
    const { json, bin } = readGLB(bytes);
    return { json: objectAt(json, 'GLB JSON chunk'), bin };
  }
  if (typeof input === 'object' && input !== null && !ArrayBuffer.isView(input)) {
    return { json: objectAt(input, 'glTF'), bin: null };
  }
  throw new TypeError('importGLTF needs a .glb as a Uint8Array or ArrayBuffer, or .gltf JSON as text or an object');
}

function checkAsset(json: JSONObject): void {
  const asset = objectAt(json.asset, 'asset');
  const version = asset.version;
  if (typeof version !== 'string') throw new TypeError(`asset.version must be a string, got ${typeof version}`);
  if (!/^2\.\d+$/.test(version)) throw new RangeError(`asset.version must be "2.x", got ${JSON.stringify(version)}`);
  if (asset.minVersion !== undefined && asset.minVersion !== '2.0') {
    throw new RangeError(
      `asset.minVersion ${JSON.stringify(asset.minVersion)} is newer than 2.0, which this reader supports`,
    );
  }
}

function nodeNames(json: JSONObject): string[] {
  const nodes = arrayAt(json.nodes, 'nodes', true);
  const raw = nodes.map((n, i) => {
    const name = objectAt(n, `nodes[${i}]`).name;
    return typeof name === 'string' && name !== '' ? name : `node${i}`;
  });
  const uses = new Map<string, number>();
  for (const name of raw) uses.set(name, (uses.get(name) ?? 0) + 1);
  return raw.map((name, i) => (uses.get(name)! > 1 ? `${name}#${i}` : name));
}

function hermiteExtras(extras: unknown, path: string): JSONObject | null {
  if (extras === undefined || typeof extras !== 'object' || extras === null) return null;
  const h = (extras as JSONObject).hermite;
  return h === undefined ? null : objectAt(h, `${path}.extras.hermite`);
}

/**
 * Reads a glTF 2.0 animation into a {@link Clip} (module header): `.glb` bytes (Uint8Array or ArrayBuffer), `.gltf`
 * JSON text (a string, or UTF-8 bytes that start with `{`), or the parsed JSON object. Buffers must be the GLB BIN
 * chunk or base64 `data:` URIs. The round trip `importGLTF(exportGLTF(clip))` is exact up to float32: the times,
 * values and used tangents are those of the clip rounded to float32, so every track evaluates as glTF plays it.
 * @throws TypeError / RangeError naming what went wrong and where (a JSON path or a byte offset).
 * @example
 * ```ts
 * const clip = importGLTF(exportGLTF(original));
 * clip.tracks.get('node/translation')?.value(0.5);
 * ```
 */
export function importGLTF(input: Uint8Array | ArrayBuffer | string | object, options: ImportGLTFOptions = {}): Clip {
  const { json, bin } = decode(input);
  checkAsset(json);
  const animations = arrayAt(json.animations, 'animations', true);
  if (animations.length === 0) throw new RangeError('glTF has no animations');
  let index = 0;
  if (typeof options.animation === 'string') {
    index = animations.findIndex((a) => (a as JSONObject | null)?.name === options.animation);
    if (index < 0) throw new RangeError(`glTF has no animation named ${JSON.stringify(options.animation)}`);
  } else if (options.animation !== undefined) {
    index = indexAt(options.animation, 'options.animation', animations, 'animations');
  }
  const apath = `animations[${index}]`;
  const animation = objectAt(animations[index], apath);
  const reader = new GLTFReader(json, bin);
  const names = nodeNames(json);
  const nodes = arrayAt(json.nodes, 'nodes', true);
  const samplers = arrayAt(animation.samplers, `${apath}.samplers`);
  const tracks: [string, KeyframeTrack][] = [];
  const used = new Set<string>();
  let latest = 0;
  arrayAt(animation.channels, `${apath}.channels`).forEach((c, ci) => {
    const cpath = `${apath}.channels[${ci}]`;
    const channel = objectAt(c, cpath);
    const target = objectAt(channel.target, `${cpath}.target`);
    if (target.node === undefined) return;
    const node = indexAt(target.node, `${cpath}.target.node`, nodes, 'nodes');
    const path = target.path;
    if (typeof path !== 'string' || !(TARGET_PATHS as readonly string[]).includes(path)) {
      throw new RangeError(
        `${cpath}.target.path must be one of ${TARGET_PATHS.join(', ')}, got ${JSON.stringify(path)}`,
      );
    }
    const key = `${node}/${path}`;
    if (used.has(key))
      throw new RangeError(`${cpath} targets node ${node} ${path} again; each target may be animated once`);
    used.add(key);
    const si = indexAt(channel.sampler, `${cpath}.sampler`, samplers, `${apath}.samplers`);
    const track = readSampler(
      reader,
      json,
      objectAt(samplers[si], `${apath}.samplers[${si}]`),
      `${apath}.samplers[${si}]`,
      path as TargetPath,
      node,
    );
    latest = Math.max(latest, track.domain[1]);
    tracks.push([`${names[node]}/${path}`, track]);
  });
  const extras = hermiteExtras(animation.extras, apath);
  let duration = latest;
  if (extras?.duration !== undefined) {
    const d = extras.duration;
    if (typeof d !== 'number' || !Number.isFinite(d) || d < 0) {
      throw new RangeError(`${apath}.extras.hermite.duration must be a finite number ≥ 0, got ${String(d)}`);
    }
    duration = d;
  }
  const name = typeof animation.name === 'string' ? animation.name : '';
  return new Clip({ name, duration, tracks });
}

function readSampler(
  reader: GLTFReader,
  json: JSONObject,
  s: JSONObject,
  spath: string,
  path: TargetPath,
  node: number,
): KeyframeTrack {
  const mode = s.interpolation === undefined ? 'LINEAR' : s.interpolation;
  if (typeof mode !== 'string' || INTERPOLATION[mode] === undefined) {
    throw new RangeError(`${spath}.interpolation must be LINEAR, STEP or CUBICSPLINE, got ${JSON.stringify(mode)}`);
  }
  const accessors = arrayAt(json.accessors, 'accessors');
  const ii = indexAt(s.input, `${spath}.input`, accessors, 'accessors');
  const oi = indexAt(s.output, `${spath}.output`, accessors, 'accessors');
  const input = reader.accessor(ii);
  const ipath = `accessors[${ii}] (input of ${spath})`;
  if (input.type !== 'SCALAR' || input.componentType !== 5126) {
    throw new RangeError(
      `${ipath} must be a float SCALAR accessor, got ${input.type} of componentType ${input.componentType}`,
    );
  }
  const n = input.count;
  for (let i = 1; i < n; i++) {
    if (!(input.data[i]! > input.data[i - 1]!)) {
      throw new RangeError(
        `${ipath}: time ${i} = ${input.data[i]} is not greater than time ${i - 1} = ${input.data[i - 1]}`,
      );
    }
  }
  const output = reader.accessor(oi);
  const opath = `accessors[${oi}] (output of ${spath})`;
  const wantType = path === 'rotation' ? 'VEC4' : path === 'weights' ? 'SCALAR' : 'VEC3';
  if (output.type !== wantType) throw new RangeError(`${opath} must be ${wantType} for ${path}, got ${output.type}`);
  if ((path === 'translation' || path === 'scale') && output.componentType !== 5126) {
    throw new RangeError(`${opath} must be float for ${path}, got componentType ${output.componentType}`);
  }
  const per = mode === 'CUBICSPLINE' ? 3 : 1;
  let d = output.components;
  if (path === 'weights') {
    d = output.count / (per * n);
    if (!Number.isInteger(d) || d < 1) {
      throw new RangeError(
        `${opath} has count ${output.count}, not a multiple of ${per} × ${n} keys (${mode} weights)`,
      );
    }
    const mesh = objectAt(arrayAt(json.nodes, 'nodes')[node], `nodes[${node}]`).mesh;
    const targets = morphTargetCount(json, mesh);
    if (targets !== null && targets !== d) {
      throw new RangeError(`${opath} animates ${d} weights, but nodes[${node}]'s mesh has ${targets} morph targets`);
    }
  } else if (output.count !== per * n) {
    throw new RangeError(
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
  const extras = hermiteExtras(s.extras, spath);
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

function morphTargetCount(json: JSONObject, mesh: unknown): number | null {
  if (mesh === undefined) return null;
  const meshes = arrayAt(json.meshes, 'meshes');
  const mi = indexAt(mesh, 'node.mesh', meshes, 'meshes');
  const primitives = arrayAt(objectAt(meshes[mi], `meshes[${mi}]`).primitives, `meshes[${mi}].primitives`);
  if (primitives.length === 0) return null;
  const targets = objectAt(primitives[0], `meshes[${mi}].primitives[0]`).targets;
  return targets === undefined ? 0 : arrayAt(targets, `meshes[${mi}].primitives[0].targets`).length;
}
