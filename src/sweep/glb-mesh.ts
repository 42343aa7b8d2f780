/**
 * Binary glTF 2.0 (`.glb`) output of a {@link Mesh} as one mesh with one triangle primitive, and a strict reader of
 * such files for round trips.
 *
 * Layout (glTF 2.0 §4.4, written and read by the one GLB container `io/glb.ts`): a 12-byte header (magic `glTF`,
 * version 2, total length), a JSON chunk (padded with spaces to 4 bytes) and a BIN chunk (padded with zeros)
 * holding, tightly packed and 4-byte aligned (`io/gltf-write.ts`), the positions (VEC3 FLOAT, with min/max as the
 * specification requires), normals (VEC3 FLOAT), texture coordinates (VEC2 FLOAT) and indices (SCALAR
 * UNSIGNED_INT). The accessors are read back by the glTF reader of `io/gltf-read.ts`, as `importGLTF` reads them.
 * @see Khronos, glTF 2.0 Specification, https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html (§3.6 buffers and
 *   accessors, §3.7.2.1 mesh attributes, §4.4 GLB file format).
 * @module
 */
import { describe } from '../base/validate.ts';
import { readGLB, writeGLB } from '../io/glb.ts';
import { GLTFReader } from '../io/gltf-read.ts';
import { GLTF_GENERATOR, GLTFBuffer } from '../io/gltf-write.ts';
import { checkMesh, type Mesh } from './mesh.ts';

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
  const flipped = new Float32Array(uvs.length);
  for (let i = 0; i < uvs.length; i += 2) {
    flipped[i] = uvs[i]!;
    flipped[i + 1] = 1 - uvs[i + 1]!;
  }
  const buffer = new GLTFBuffer();
  buffer.add(positions, 'VEC3', count, { minmax: true, target: ARRAY_BUFFER });
  buffer.add(normals, 'VEC3', count, { target: ARRAY_BUFFER });
  buffer.add(flipped, 'VEC2', count, { target: ARRAY_BUFFER });
  buffer.add(indices, 'SCALAR', indices.length, { target: ELEMENT_ARRAY_BUFFER });
  const gltf = {
    asset: { version: '2.0', generator: GLTF_GENERATOR },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1, TEXCOORD_0: 2 }, indices: 3, mode: TRIANGLES }] }],
    buffers: [{ byteLength: buffer.length }],
    bufferViews: buffer.views,
    accessors: buffer.accessors,
  };
  return writeGLB(gltf, buffer.bytes());
}

/**
 * Reads a binary glTF 2.0 file with one mesh of one TRIANGLES primitive carrying POSITION, NORMAL and TEXCOORD_0
 * (FLOAT, tightly packed or strided) and indices (UNSIGNED_BYTE, _SHORT or _INT) in the GLB's own BIN chunk, into a
 * {@link Mesh}; v is flipped back (1 − v). `parseGLB(toGLB(mesh))` returns the mesh's positions, normals and indices
 * exactly and its uvs to within one float32 rounding of 1 − v (≤ 2⁻²⁴ at v ≈ 1, ≤ 2⁻²³ in all).
 * Strict: the JSON is parsed as data (`JSON.parse`), never evaluated; external or data-URI buffers, sparse accessors,
 * other primitive modes and several meshes or primitives are rejected. The container is read by `readGLB` and the
 * accessors by the glTF reader that `importGLTF` uses, so both report the same errors.
 * @throws RangeError naming the byte offset for a bad container: a bad magic number, version or length, chunk types
 *   or sizes, input larger than `MAX_GLB_BYTES`; HermiteJSONRangeError / HermiteJSONTypeError with the JSON
 *   `path` (e.g. `accessors[2].count`) for missing attributes, wrong types or component types, accessors that run
 *   past their buffer view or the buffer, indices out of range; TypeError if the JSON chunk is not UTF-8 or `bytes`
 *   is not a Uint8Array or ArrayBuffer; HermiteJSONSyntaxError if it is not JSON.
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
  const { json, bin } = readGLB(data);
  const gltf = new GLTFReader(json, bin);
  const asset = gltf.object(gltf.json.asset, 'asset');
  if (asset.version !== '2.0') throw gltf.rangeError('asset.version', `must be "2.0", got ${describe(asset.version)}`);
  const meshes = gltf.list('meshes');
  if (meshes.length !== 1) throw gltf.rangeError('meshes', `must hold exactly 1 mesh, got ${meshes.length}`);
  const base = 'meshes[0].primitives[0]';
  const primitives = gltf.array(gltf.object(meshes[0], 'meshes[0]').primitives, 'meshes[0].primitives');
  if (primitives.length !== 1) {
    throw gltf.rangeError('meshes[0].primitives', `must hold exactly 1 primitive, got ${primitives.length}`);
  }
  const primitive = gltf.object(primitives[0], base);
  if (primitive.mode !== undefined && primitive.mode !== TRIANGLES) {
    throw gltf.rangeError(`${base}.mode`, `must be 4 (TRIANGLES), got ${describe(primitive.mode)}`);
  }
  const buffers = gltf.list('buffers');
  if (buffers.length !== 1) {
    throw gltf.rangeError('buffers', `must hold exactly 1 buffer (the BIN chunk), got ${buffers.length}`);
  }
  if (gltf.object(buffers[0], 'buffers[0]').uri !== undefined) {
    throw gltf.rangeError('buffers[0].uri', 'is given: external and data-URI buffers are not read');
  }
  const attributes = gltf.object(primitive.attributes, `${base}.attributes`);
  const read = (index: unknown, path: string, type: string, types: readonly number[]) => {
    const accessors = gltf.list('accessors');
    const i = gltf.index(index, path, accessors.length, 'accessors');
    const at = `accessors[${i}]`;
    const json = gltf.object(accessors[i], at);
    if (json.type !== type)
      throw gltf.rangeError(`${at}.type`, `must be "${type}" for ${path}, got ${describe(json.type)}`);
    if (!types.includes(json.componentType as number)) {
      throw gltf.rangeError(
        `${at}.componentType`,
        `must be one of ${types.join(', ')}, got ${describe(json.componentType)}`,
      );
    }
    return gltf.accessor(i, types.includes(FLOAT) ? 'normalized' : 'integer').data;
  };
  const positions = read(attributes.POSITION, `${base}.attributes.POSITION`, 'VEC3', [FLOAT]);
  const normals = read(attributes.NORMAL, `${base}.attributes.NORMAL`, 'VEC3', [FLOAT]);
  const uvs = read(attributes.TEXCOORD_0, `${base}.attributes.TEXCOORD_0`, 'VEC2', [FLOAT]);
  const count = positions.length / 3;
  if (normals.length !== 3 * count || uvs.length !== 2 * count) {
    throw gltf.rangeError(`${base}.attributes`, 'must have equal counts');
  }
  const indices = read(primitive.indices, `${base}.indices`, 'SCALAR', [UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT]);
  if (indices.length % 3 !== 0)
    throw gltf.rangeError(`${base}.indices`, `must hold 3 per triangle, got ${indices.length}`);
  for (let i = 0; i < indices.length; i++) {
    if (indices[i]! >= count) {
      throw gltf.rangeError(`${base}.indices`, `entry ${i} = ${indices[i]} is out of range (${count} vertices)`);
    }
  }
  return checkMesh({
    positions: Float32Array.from(positions),
    normals: Float32Array.from(normals),
    uvs: Float32Array.from(uvs, (v, i) => (i % 2 === 1 ? 1 - v : v)), // v flipped back, in double, then rounded
    indices: Uint32Array.from(indices),
  });
}
