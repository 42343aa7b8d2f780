/**
 * Binary glTF 2.0 (`.glb`) output of a {@link Mesh} as one mesh with one triangle primitive, and a strict reader of
 * such files for round trips.
 *
 * Layout (glTF 2.0 §4.4): a 12-byte header (magic `glTF`, version 2, total length), a JSON chunk (padded with spaces
 * to 4 bytes) and a BIN chunk (padded with zeros) holding, tightly packed and 4-byte aligned, the positions (VEC3
 * FLOAT, with min/max as the specification requires), normals (VEC3 FLOAT), texture coordinates (VEC2 FLOAT) and
 * indices (SCALAR UNSIGNED_INT).
 * @see Khronos, glTF 2.0 Specification, https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html (§3.6 buffers and
 *   accessors, §3.7.2.1 mesh attributes, §4.4 GLB file format).
 * @module
 */
import { describe } from '../base/validate.ts';
import { checkMesh, type Mesh } from './mesh.ts';

/** The largest `.glb` {@link parseGLB} accepts, 2³⁰ bytes (1 GiB); larger input throws a RangeError. */
export const MAX_GLB_BYTES = 2 ** 30;

/**
 * The WHATWG text codecs (every browser, Node ≥ 11). They are looked up on `globalThis` because the library builds
 * against plain ES2022 (no DOM or Node types).
 */
interface TextCodecs {
  readonly TextEncoder: new () => { encode(text: string): Uint8Array };
  readonly TextDecoder: new (label: string, options: { fatal: boolean }) => { decode(bytes: Uint8Array): string };
}
const codecs = globalThis as unknown as TextCodecs;

const MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a; // 'JSON'
const CHUNK_BIN = 0x004e4942; // 'BIN\0'
const FLOAT = 5126;
const UNSIGNED_BYTE = 5121;
const UNSIGNED_SHORT = 5123;
const UNSIGNED_INT = 5125;
const ARRAY_BUFFER = 34962;
const ELEMENT_ARRAY_BUFFER = 34963;
const TRIANGLES = 4;

/**
 * Writes a mesh as a binary glTF 2.0 file: one scene, one node, one mesh with one TRIANGLES primitive whose
 * attributes are POSITION (with min/max), NORMAL and TEXCOORD_0 and whose indices are UNSIGNED_INT. glTF's texture
 * origin is the upper left, so v is written as 1 − v (and read back by {@link parseGLB}); positions, normals and
 * indices are stored exactly. The winding (counter-clockwise front faces) is glTF's default.
 * Normals are written as given: glTF validators expect them unit length, which every builder here produces except
 * for a surface that degenerates to a curve or a point (zero normals, see `HermitePatch.normal`).
 * @throws TypeError / RangeError if `mesh` is not a valid mesh (see `checkMesh`) or has no vertex or no triangle.
 * @example
 * ```ts
 * const triangle = HermiteSpline.interpolate([[0, 0], [1, 0], [0, 1]], { closed: true, method: 'natural' });
 * const bytes = toGLB(extrude(triangle, 1)); // Uint8Array, starts with "glTF"
 * ```
 */
export function toGLB(mesh: Mesh): Uint8Array {
  const { positions, normals, uvs, indices } = checkMesh(mesh);
  const count = positions.length / 3;
  if (count === 0 || indices.length === 0) {
    throw new RangeError('toGLB needs at least one vertex and one triangle (glTF buffer views cannot be empty)');
  }
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < count; i++) {
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k]!, positions[3 * i + k]!);
      max[k] = Math.max(max[k]!, positions[3 * i + k]!);
    }
  }
  const flipped = new Float32Array(uvs.length);
  for (let i = 0; i < uvs.length; i += 2) {
    flipped[i] = uvs[i]!;
    flipped[i + 1] = 1 - uvs[i + 1]!;
  }
  const views = [positions, normals, flipped, indices];
  const offsets: number[] = [];
  let binLength = 0;
  for (const view of views) {
    offsets.push(binLength);
    binLength += view.byteLength; // every view is a multiple of 4 bytes
  }
  const gltf = {
    asset: { version: '2.0', generator: 'hermite' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1, TEXCOORD_0: 2 }, indices: 3, mode: TRIANGLES }] }],
    buffers: [{ byteLength: binLength }],
    bufferViews: views.map((view, i) => ({
      buffer: 0,
      byteOffset: offsets[i],
      byteLength: view.byteLength,
      target: i === 3 ? ELEMENT_ARRAY_BUFFER : ARRAY_BUFFER,
    })),
    accessors: [
      { bufferView: 0, componentType: FLOAT, count, type: 'VEC3', ...(count > 0 ? { min, max } : {}) },
      { bufferView: 1, componentType: FLOAT, count, type: 'VEC3' },
      { bufferView: 2, componentType: FLOAT, count, type: 'VEC2' },
      { bufferView: 3, componentType: UNSIGNED_INT, count: indices.length, type: 'SCALAR' },
    ],
  };
  const json = new codecs.TextEncoder().encode(JSON.stringify(gltf));
  const jsonLength = Math.ceil(json.length / 4) * 4;
  const total = 12 + 8 + jsonLength + 8 + binLength;
  const bytes = new Uint8Array(total);
  const view = new DataView(bytes.buffer);
  view.setUint32(0, MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, CHUNK_JSON, true);
  bytes.set(json, 20);
  bytes.fill(0x20, 20 + json.length, 20 + jsonLength);
  const bin = 20 + jsonLength;
  view.setUint32(bin, binLength, true);
  view.setUint32(bin + 4, CHUNK_BIN, true);
  views.forEach((v, i) => {
    bytes.set(new Uint8Array(v.buffer, v.byteOffset, v.byteLength), bin + 8 + offsets[i]!);
  });
  return bytes;
}

type Json = Record<string, unknown>;

function fail(path: string, message: string): never {
  throw new RangeError(`GLB ${path}: ${message}`);
}

function object(value: unknown, path: string): Json {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) fail(path, 'must be an object');
  return value as Json;
}

function list(value: unknown, path: string): unknown[] {
  if (!Array.isArray(value)) fail(path, 'must be an array');
  return value;
}

function integer(value: unknown, path: string, min = 0): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < min)
    fail(path, `must be an integer ≥ ${min}, got ${describe(value)}`);
  return value;
}

/**
 * Reads a binary glTF 2.0 file with one mesh of one TRIANGLES primitive carrying POSITION, NORMAL and TEXCOORD_0
 * (FLOAT, tightly packed or strided) and indices (UNSIGNED_BYTE, _SHORT or _INT) in the GLB's own BIN chunk, into a
 * {@link Mesh}; v is flipped back (1 − v). `parseGLB(toGLB(mesh))` returns the mesh's positions, normals and indices
 * exactly and its uvs to within one float32 rounding of 1 − v (≤ 2⁻²⁴ at v ≈ 1, ≤ 2⁻²³ in all).
 * Strict: the JSON is parsed as data (`JSON.parse`), never evaluated; external or data-URI buffers, sparse accessors,
 * other primitive modes and several meshes or primitives are rejected.
 * @throws RangeError naming the byte offset or the JSON path (e.g. `accessors[2].count`) and what is wrong: a bad
 *   magic number, version or length, chunk types or sizes, missing attributes, wrong component types, accessors that
 *   run past their buffer view or the buffer, indices out of range, input larger than {@link MAX_GLB_BYTES};
 *   TypeError if `bytes` is not a Uint8Array or ArrayBuffer.
 * @example
 * ```ts
 * const mesh = parseGLB(await fs.promises.readFile('part.glb')); // a Node Buffer is a Uint8Array
 * mesh.indices.length / 3; // triangles
 * ```
 */
export function parseGLB(bytes: Uint8Array | ArrayBuffer): Mesh {
  const data = bytes instanceof ArrayBuffer ? new Uint8Array(bytes) : bytes;
  if (!(data instanceof Uint8Array))
    throw new TypeError(`bytes must be a Uint8Array or ArrayBuffer, got ${describe(bytes)}`);
  if (data.length > MAX_GLB_BYTES)
    throw new RangeError(`GLB must be at most ${MAX_GLB_BYTES} bytes, got ${data.length}`);
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  if (data.length < 20) fail('byte 0', `too short for a GLB header and a chunk (${data.length} bytes)`);
  if (view.getUint32(0, true) !== MAGIC) fail('byte 0', "magic must be 'glTF'");
  if (view.getUint32(4, true) !== 2) fail('byte 4', `version must be 2, got ${view.getUint32(4, true)}`);
  if (view.getUint32(8, true) !== data.length) {
    fail('byte 8', `length says ${view.getUint32(8, true)} bytes, the input has ${data.length}`);
  }
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== CHUNK_JSON) fail('byte 16', 'the first chunk must be JSON');
  if (jsonLength % 4 !== 0 || 20 + jsonLength > data.length) fail('byte 12', `bad JSON chunk length ${jsonLength}`);
  let gltf: Json;
  try {
    gltf = object(
      JSON.parse(new codecs.TextDecoder('utf-8', { fatal: true }).decode(data.subarray(20, 20 + jsonLength))),
      'JSON',
    );
  } catch (error) {
    if (error instanceof RangeError && error.message.startsWith('GLB')) throw error;
    fail('JSON chunk', `is not valid UTF-8 JSON (${(error as Error).message})`);
  }
  let bin: Uint8Array = new Uint8Array(0);
  const binStart = 20 + jsonLength;
  if (binStart < data.length) {
    if (binStart + 8 > data.length) fail(`byte ${binStart}`, 'truncated chunk header');
    const length = view.getUint32(binStart, true);
    if (view.getUint32(binStart + 4, true) !== CHUNK_BIN) fail(`byte ${binStart + 4}`, 'the second chunk must be BIN');
    if (binStart + 8 + length > data.length) fail(`byte ${binStart}`, `BIN chunk length ${length} runs past the end`);
    bin = data.subarray(binStart + 8, binStart + 8 + length);
  }
  const asset = object(gltf.asset, 'asset');
  if (asset.version !== '2.0') fail('asset.version', `must be "2.0", got ${describe(asset.version)}`);
  const meshes = list(gltf.meshes, 'meshes');
  if (meshes.length !== 1) fail('meshes', `must hold exactly 1 mesh, got ${meshes.length}`);
  const primitives = list(object(meshes[0], 'meshes[0]').primitives, 'meshes[0].primitives');
  if (primitives.length !== 1) fail('meshes[0].primitives', `must hold exactly 1 primitive, got ${primitives.length}`);
  const primitive = object(primitives[0], 'meshes[0].primitives[0]');
  const base = 'meshes[0].primitives[0]';
  if (primitive.mode !== undefined && primitive.mode !== TRIANGLES)
    fail(`${base}.mode`, `must be 4 (TRIANGLES), got ${describe(primitive.mode)}`);
  const buffers = list(gltf.buffers, 'buffers');
  if (buffers.length !== 1) fail('buffers', `must hold exactly 1 buffer (the BIN chunk), got ${buffers.length}`);
  const buffer = object(buffers[0], 'buffers[0]');
  if (buffer.uri !== undefined) fail('buffers[0].uri', 'external and data-URI buffers are not read');
  const byteLength = integer(buffer.byteLength, 'buffers[0].byteLength', 0);
  if (byteLength > bin.length)
    fail('buffers[0].byteLength', `${byteLength} exceeds the BIN chunk (${bin.length} bytes)`);
  const accessors = list(gltf.accessors, 'accessors');
  const bufferViews = list(gltf.bufferViews, 'bufferViews');
  const attributes = object(primitive.attributes, `${base}.attributes`);
  const read = (index: unknown, path: string, type: string, types: readonly number[]) => {
    const i = integer(index, path);
    if (i >= accessors.length) fail(path, `accessor ${i} does not exist`);
    const at = `accessors[${i}]`;
    const accessor = object(accessors[i], at);
    if (accessor.sparse !== undefined) fail(`${at}.sparse`, 'sparse accessors are not read');
    if (accessor.type !== type) fail(`${at}.type`, `must be "${type}", got ${describe(accessor.type)}`);
    const componentType = accessor.componentType as number;
    if (!types.includes(componentType))
      fail(`${at}.componentType`, `must be one of ${types.join(', ')}, got ${describe(componentType)}`);
    const count = integer(accessor.count, `${at}.count`, 0);
    const v = integer(accessor.bufferView, `${at}.bufferView`);
    if (v >= bufferViews.length) fail(`${at}.bufferView`, `buffer view ${v} does not exist`);
    const bv = object(bufferViews[v], `bufferViews[${v}]`);
    if (integer(bv.buffer, `bufferViews[${v}].buffer`) !== 0) fail(`bufferViews[${v}].buffer`, 'must be 0');
    const viewOffset = integer(bv.byteOffset ?? 0, `bufferViews[${v}].byteOffset`);
    const viewLength = integer(bv.byteLength, `bufferViews[${v}].byteLength`, 1);
    if (viewOffset + viewLength > byteLength) fail(`bufferViews[${v}]`, 'runs past the end of the buffer');
    const offset = integer(accessor.byteOffset ?? 0, `${at}.byteOffset`);
    const size =
      componentType === FLOAT || componentType === UNSIGNED_INT ? 4 : componentType === UNSIGNED_SHORT ? 2 : 1;
    const components = type === 'SCALAR' ? 1 : type === 'VEC2' ? 2 : 3;
    const stride =
      bv.byteStride === undefined ? size * components : integer(bv.byteStride, `bufferViews[${v}].byteStride`, 4);
    if ((viewOffset + offset) % size !== 0 || stride % size !== 0) fail(at, 'is not aligned to its component size');
    if (count > 0 && offset + stride * (count - 1) + size * components > viewLength)
      fail(at, `runs past the end of bufferViews[${v}]`);
    const out = new Float64Array(count * components);
    if (count === 0) return out;
    const dv = new DataView(bin.buffer, bin.byteOffset + viewOffset + offset);
    for (let e = 0; e < count; e++) {
      for (let c = 0; c < components; c++) {
        const p = e * stride + c * size;
        out[e * components + c] =
          componentType === FLOAT
            ? dv.getFloat32(p, true)
            : size === 4
              ? dv.getUint32(p, true)
              : size === 2
                ? dv.getUint16(p, true)
                : dv.getUint8(p);
      }
    }
    return out;
  };
  const positions = read(attributes.POSITION, `${base}.attributes.POSITION`, 'VEC3', [FLOAT]);
  const normals = read(attributes.NORMAL, `${base}.attributes.NORMAL`, 'VEC3', [FLOAT]);
  const uvs = read(attributes.TEXCOORD_0, `${base}.attributes.TEXCOORD_0`, 'VEC2', [FLOAT]);
  const count = positions.length / 3;
  if (normals.length !== 3 * count || uvs.length !== 2 * count)
    fail(`${base}.attributes`, 'the attributes must have equal counts');
  const indices = read(primitive.indices, `${base}.indices`, 'SCALAR', [UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT]);
  if (indices.length % 3 !== 0) fail(`${base}.indices`, `must hold 3 per triangle, got ${indices.length}`);
  for (let i = 0; i < indices.length; i++) {
    if (indices[i]! >= count) fail(`${base}.indices`, `entry ${i} = ${indices[i]} is out of range (${count} vertices)`);
  }
  for (let i = 1; i < uvs.length; i += 2) uvs[i] = 1 - uvs[i]!;
  return checkMesh({
    positions: Float32Array.from(positions),
    normals: Float32Array.from(normals),
    uvs: Float32Array.from(uvs),
    indices: Uint32Array.from(indices),
  });
}
