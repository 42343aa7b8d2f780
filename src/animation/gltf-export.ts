/**
 * glTF 2.0 export of keyframe animation: a minimal valid scene whose one animation holds a sampler and a channel per
 * track (specification §3.11 Animations and Appendix C).
 *
 * - Track names follow `'<node>/<path>'` (`clip.ts`); one node per distinct node name, in order of appearance, all
 *   in scene 0. A node animated by `weights` gets a mesh: one triangle with as many morph targets (zero
 *   displacements) as the track has coordinates, so the file validates. A single track exports as node `'node'`
 *   with path `rotation` (rotation tracks), `translation` (3-D) or `weights` (other dimensions).
 * - Samplers: `CUBICSPLINE` for Hermite tracks, storing per key the triplet (a_k, v_k, b_k) = (in-tangent, value,
 *   out-tangent) in value units per second, which the viewer multiplies by t_d = t_{k+1} − t_k (F15, exactly our F1).
 *   a_0 and b_{n−1} are written as 0, as the specification recommends (they are unused). `LINEAR` and `STEP` for
 *   tracks of one interpolation. A vector track mixing `'hermite'` and `'linear'` exports as CUBICSPLINE with the
 *   chord slope as the tangents of the linear segments (a cubic Hermite with chord tangents is that line exactly).
 *   Tracks that glTF cannot represent exactly are rejected: `'step'` mixed with another interpolation, weighted
 *   segments whose weights are not ⅓, rotation tracks mixing slerp and Hermite segments, negative times, and times
 *   or values that float32 cannot hold distinctly (glTF stores float32).
 * - Data: float32 accessors (one buffer view each), the input accessor with `min`/`max`. The `.glb` stores the
 *   buffer in the BIN chunk; the `.gltf` form embeds it as a `data:application/octet-stream;base64,` URI.
 * - What glTF has no field for is kept in `extras.hermite`: the wrap modes of a sampler (when not clamp) and the
 *   clip's duration. Other viewers ignore them; `importGLTF` reads them back.
 * @module
 */
import { encodeBase64 } from '../io/base64.ts';
import { writeGLB } from '../io/glb.ts';
import { GLTF_GENERATOR, GLTFBuffer } from '../io/gltf-write.ts';
import { Clip, parseTrackName, type TrackTarget } from './clip.ts';
import { KeyframeTrack, trackData } from './keyframe-track.ts';
import { DEFAULT_WEIGHT } from './track-options.ts';

/** Options of {@link exportGLTF}. */
export interface ExportGLTFOptions {
  /** `'glb'` (default): a binary `.glb` as bytes; `'gltf'`: a `.gltf` JSON object with an embedded buffer. */
  readonly format?: 'glb' | 'gltf';
}

/** The glTF `asset` object. */
export interface GLTFAsset {
  /** The glTF version, `'2.0'` when written here. */
  version: string;
  /** The tool that wrote the file. */
  generator?: string;
  /** The lowest version a reader must support. */
  minVersion?: string;
}

/** A glTF 2.0 JSON document (only `asset` is typed; the rest follows the specification's schema). */
export interface GLTFDocument {
  /** `{ version: '2.0', generator }`. */
  asset: GLTFAsset;
  /** Any other top-level glTF property. */
  [property: string]: unknown;
}

export { GLTF_GENERATOR } from '../io/gltf-write.ts';

interface Sampler {
  input: number;
  output: number;
  interpolation: 'LINEAR' | 'STEP' | 'CUBICSPLINE';
  extras?: unknown;
}

function float32(x: number, what: string): number {
  const f = Math.fround(x);
  if (!Number.isFinite(f)) throw new RangeError(`${what} = ${x} does not fit in float32, which glTF stores`);
  return f;
}

function defaultName(track: KeyframeTrack): string {
  if (track.kind === 'rotation') return 'node/rotation';
  return track.dimension === 3 ? 'node/translation' : 'node/weights';
}

function checkTarget(name: string, track: KeyframeTrack): TrackTarget {
  const where = `tracks["${name}"]`;
  const target = parseTrackName(name);
  if (!target) {
    throw new RangeError(
      `${where}: glTF track names must be '<node>/<path>' with path translation, rotation, scale or weights`,
    );
  }
  if (target.path === 'rotation' && track.kind !== 'rotation') {
    throw new RangeError(`${where} animates a rotation but is a '${track.kind}' track; use kind: 'rotation'`);
  }
  if (target.path !== 'rotation' && track.kind === 'rotation') {
    throw new RangeError(`${where} is a rotation track but its path is '${target.path}'`);
  }
  if ((target.path === 'translation' || target.path === 'scale') && track.dimension !== 3) {
    throw new RangeError(`${where} animates ${target.path}, which needs 3-D values, got ${track.dimension}-D`);
  }
  return target;
}

/** Writes one track's sampler data into `bin`. */
function sampler(name: string, track: KeyframeTrack, bin: GLTFBuffer): Sampler {
  const where = `tracks["${name}"]`;
  const data = trackData(track);
  const { count: n, dimension: d, times, values, interpolation: interp } = data;
  const seen = new Set<number>();
  for (let s = 0; s < Math.max(n - 1, 1); s++) seen.add(interp[s]!);
  for (let s = 0; s < n - 1; s++) {
    if (data.segmentKind[s] !== 1) continue;
    if (data.outWeights[s] !== DEFAULT_WEIGHT || data.inWeights[s + 1] !== DEFAULT_WEIGHT) {
      throw new RangeError(
        `${where}: segment ${s} is weighted with weights ${data.outWeights[s]}, ${data.inWeights[s + 1]}; glTF CUBICSPLINE stores only weight 1/3 (Hermite)`,
      );
    }
  }
  if (seen.has(2) && seen.size > 1) {
    throw new RangeError(`${where} mixes 'step' with other interpolations; a glTF sampler has one interpolation`);
  }
  if (track.kind === 'rotation' && seen.size > 1) {
    throw new RangeError(`${where} mixes slerp ('linear') and Hermite rotation segments; a glTF sampler has one`);
  }
  const input = new Float32Array(n);
  for (let i = 0; i < n; i++) {
    input[i] = float32(times[i]!, `${where} times[${i}]`);
    if (input[i]! < 0) throw new RangeError(`${where} times[${i}] = ${times[i]} is negative; glTF times start at ≥ 0`);
    if (i > 0 && !(input[i]! > input[i - 1]!)) {
      throw new RangeError(
        `${where} times[${i - 1}] and times[${i}] are equal in float32 (${input[i]}); glTF needs them increasing`,
      );
    }
  }
  const cubic = seen.has(0);
  const per = cubic ? 3 : 1;
  const output = new Float32Array(n * d * per);
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < d; k++) {
      const j = i * d + k;
      const v = float32(values[j]!, `${where} values[${i}][${k}]`);
      if (!cubic) {
        output[j] = v;
        continue;
      }
      const chord = (s: number) => (values[(s + 1) * d + k]! - values[s * d + k]!) / (times[s + 1]! - times[s]!);
      const a = i === 0 ? 0 : interp[i - 1] === 1 ? chord(i - 1) : data.inTangents[j]!;
      const b = i === n - 1 ? 0 : interp[i] === 1 ? chord(i) : data.outTangents[j]!;
      output[3 * i * d + k] = float32(a, `${where} inTangent[${i}][${k}]`);
      output[(3 * i + 1) * d + k] = v;
      output[(3 * i + 2) * d + k] = float32(b, `${where} outTangent[${i}][${k}]`);
    }
  }
  const weights = track.kind !== 'rotation' && d !== 3;
  const type = track.kind === 'rotation' ? 'VEC4' : weights ? 'SCALAR' : 'VEC3';
  const result: Sampler = {
    input: bin.add(input, 'SCALAR', n, { minmax: true }),
    output: bin.add(output, type, type === 'SCALAR' ? n * d * per : n * per),
    interpolation: cubic ? 'CUBICSPLINE' : seen.has(1) ? 'LINEAR' : 'STEP',
  };
  const wrap = track.wrap;
  if (wrap.before !== 'clamp' || wrap.after !== 'clamp') result.extras = { hermite: { wrap } };
  return result;
}

/**
 * Exports a clip (or one track) as glTF 2.0 (module header): a `.glb` file's bytes by default, or with
 * `{ format: 'gltf' }` a `.gltf` JSON object with an embedded base64 buffer.
 * @throws TypeError when `source` is neither a `Clip` nor a `KeyframeTrack`; RangeError for a clip without tracks, a
 *   track name that does not follow `'<node>/<path>'`, a dimension that does not suit its path, or a track glTF cannot store exactly
 *   (module header). Messages name the track.
 * @example
 * ```ts
 * const glb = exportGLTF(clip);                          // Uint8Array, starts with 'glTF'
 * const gltf = exportGLTF(clip, { format: 'gltf' });     // { asset: { version: '2.0' }, … }
 * ```
 */
export function exportGLTF(source: Clip | KeyframeTrack, options?: { format?: 'glb' }): Uint8Array;
export function exportGLTF(source: Clip | KeyframeTrack, options: { format: 'gltf' }): GLTFDocument;
export function exportGLTF(source: Clip | KeyframeTrack, options?: ExportGLTFOptions): Uint8Array | GLTFDocument;
export function exportGLTF(source: Clip | KeyframeTrack, options: ExportGLTFOptions = {}): Uint8Array | GLTFDocument {
  const format = options.format ?? 'glb';
  if (format !== 'glb' && format !== 'gltf') {
    throw new RangeError(`options.format must be 'glb' or 'gltf', got ${JSON.stringify(format)}`);
  }
  let entries: [string, KeyframeTrack][];
  let clip: Clip | null = null;
  if (source instanceof Clip) {
    clip = source;
    entries = [...source.tracks];
  } else if (source instanceof KeyframeTrack) {
    entries = [[defaultName(source), source]];
  } else {
    throw new TypeError('exportGLTF needs a Clip or a KeyframeTrack');
  }
  if (entries.length === 0) throw new RangeError('the clip has no tracks; a glTF animation needs at least one channel');
  const bin = new GLTFBuffer();
  const nodes: Record<string, unknown>[] = [];
  const nodeIndex = new Map<string, number>();
  const meshes: Record<string, unknown>[] = [];
  const samplers: Sampler[] = [];
  const channels: unknown[] = [];
  for (const [name, track] of entries) {
    const target = checkTarget(name, track);
    let node = nodeIndex.get(target.node);
    if (node === undefined) {
      node = nodes.length;
      nodeIndex.set(target.node, node);
      nodes.push({ name: target.node });
    }
    if (target.path === 'weights') addMorphMesh(nodes[node]!, meshes, bin, track.dimension);
    channels.push({ sampler: samplers.length, target: { node, path: target.path } });
    samplers.push(sampler(name, track, bin));
  }
  const animation: Record<string, unknown> = { channels, samplers };
  if (clip?.name) animation.name = clip.name;
  if (clip) animation.extras = { hermite: { duration: clip.duration } };
  const bytes = bin.bytes();
  const doc: GLTFDocument = {
    asset: { version: '2.0', generator: GLTF_GENERATOR },
    scene: 0,
    scenes: [{ nodes: nodes.map((_, i) => i) }],
    nodes,
    animations: [animation],
    accessors: bin.accessors,
    bufferViews: bin.views,
    buffers: [format === 'glb' ? { byteLength: bytes.length } : { byteLength: bytes.length, uri: '' }],
  };
  if (meshes.length > 0) doc.meshes = meshes;
  if (format === 'glb') return writeGLB(doc, bytes);
  (doc.buffers as { uri: string }[])[0]!.uri = `data:application/octet-stream;base64,${encodeBase64(bytes)}`;
  return doc;
}

/** Gives `node` a one-triangle mesh with `targets` zero morph targets, so a `weights` channel is valid. */
function addMorphMesh(
  node: Record<string, unknown>,
  meshes: Record<string, unknown>[],
  bin: GLTFBuffer,
  targets: number,
) {
  if (node.mesh !== undefined) throw new RangeError(`node "${String(node.name)}" has two weights tracks`);
  const position = bin.add(Float32Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0), 'VEC3', 3, { minmax: true });
  const zero = bin.add(new Float32Array(9), 'VEC3', 3, { minmax: true });
  node.mesh = meshes.length;
  meshes.push({
    primitives: [
      { attributes: { POSITION: position }, targets: Array.from({ length: targets }, () => ({ POSITION: zero })) },
    ],
    weights: new Array(targets).fill(0),
  });
}
