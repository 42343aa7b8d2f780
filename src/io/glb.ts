/**
 * The binary glTF container (GLB, glTF 2.0 specification §4.4), the one writer and reader of `.glb` files for the
 * animation exporter and importer (`exportGLTF`, `importGLTF`) and the mesh exporter and reader (`toGLB`,
 * `parseGLB`): a 12-byte header (magic `glTF` = 0x46546C67, version 2, total length), then chunks of (length, type,
 * data): first JSON (0x4E4F534A, UTF-8, padded with spaces to a multiple of 4 bytes), then optionally BIN
 * (0x004E4942, padded with zeros). All integers are little-endian uint32; every chunk starts and ends 4-byte aligned.
 * @module
 */
import { parseJSONText } from './json-read.ts';
import { decodeUTF8, encodeUTF8 } from './utf8.ts';

/** GLB magic: the ASCII bytes `glTF` read as a little-endian uint32. */
export const GLB_MAGIC = 0x46546c67;
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

/**
 * The size limit of binary and text glTF, in bytes (for `.gltf` JSON text, characters): 2³⁰ = 1 GiB. `parseGLB` and
 * `importGLTF` refuse larger input before reading it (a size limit on untrusted input, docs/design.md §5), and `toGLB`
 * and `exportGLTF` refuse to write a larger `.glb`, so whatever is written can be read back. The mesh and animation
 * readers had two limits before, 1 GiB for meshes and 256 MiB for animation; the one limit is the larger, so that
 * no file either reader took is refused (a mesh of many million vertices needs the room; animation data is small).
 * @example
 * ```ts
 * if (file.size > MAX_GLB_BYTES) console.warn('too large to open');
 * ```
 */
export const MAX_GLB_BYTES = 2 ** 30;

/** The same limit as {@link MAX_GLB_BYTES} (one limit for every glTF reader), under the name of `importGLTF`'s docs. */
export const MAX_GLTF_BYTES = MAX_GLB_BYTES;

/**
 * Throws if `length` bytes (or characters) are beyond {@link MAX_GLB_BYTES}; `what` names the input.
 * @throws RangeError, e.g. `GLB length 2000000000 exceeds MAX_GLB_BYTES = 1073741824`.
 */
export function checkGLBSize(length: number, what: string): void {
  if (length > MAX_GLB_BYTES) throw new RangeError(`${what} ${length} exceeds MAX_GLB_BYTES = ${MAX_GLB_BYTES}`);
}

function pad4(n: number): number {
  return (n + 3) & ~3;
}

/**
 * Writes a GLB from the glTF JSON object and the binary buffer (no BIN chunk when `bin` is empty).
 * @returns the file bytes; its length is a multiple of 4.
 * @throws RangeError if the file would be larger than {@link MAX_GLB_BYTES}.
 * @example
 * ```ts
 * const glb = writeGLB({ asset: { version: '2.0' } }, new Uint8Array(0)); // 48 bytes
 * readGLB(glb).json; // { asset: { version: '2.0' } }
 * ```
 */
export function writeGLB(json: object, bin: Uint8Array): Uint8Array {
  const text = encodeUTF8(JSON.stringify(json));
  const jsonLength = pad4(text.length);
  const binLength = pad4(bin.length);
  const total = 12 + 8 + jsonLength + (bin.length > 0 ? 8 + binLength : 0);
  checkGLBSize(total, 'GLB length');
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, GLB_MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, CHUNK_JSON, true);
  out.set(text, 20);
  out.fill(0x20, 20 + text.length, 20 + jsonLength);
  if (bin.length > 0) {
    const at = 20 + jsonLength;
    view.setUint32(at, binLength, true);
    view.setUint32(at + 4, CHUNK_BIN, true);
    out.set(bin, at + 8);
  }
  return out;
}

/** Whether `bytes` start with the GLB magic `glTF`. */
export function isGLB(bytes: Uint8Array): boolean {
  return bytes.length >= 4 && new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) === GLB_MAGIC;
}

/**
 * Reads a GLB: checks the size limit, the header, the chunk lengths, alignment and order, and returns the parsed
 * JSON and the BIN chunk (`null` when there is none). Chunks of unknown types after the first two are ignored, as
 * the specification requires.
 * @throws RangeError for input beyond {@link MAX_GLB_BYTES}, a truncated file, a wrong magic, version or length, a
 *   chunk that runs past the end or is not 4-byte aligned, a first chunk that is not JSON, a repeated chunk;
 *   TypeError for a JSON chunk that is not UTF-8; HermiteJSONSyntaxError (with the position) for one that is not JSON.
 * @example
 * ```ts
 * const { json, bin } = readGLB(exportGLTF(clip));
 * ```
 */
export function readGLB(bytes: Uint8Array): { json: unknown; bin: Uint8Array | null } {
  checkGLBSize(bytes.length, 'GLB length');
  if (bytes.length < 12) {
    throw new RangeError(`GLB is truncated: ${bytes.length} bytes, too short for the 12-byte header`);
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const magic = view.getUint32(0, true);
  if (magic !== GLB_MAGIC) {
    throw new RangeError(`GLB magic is 0x${magic.toString(16).padStart(8, '0')}, expected 0x46546c67 ('glTF')`);
  }
  const version = view.getUint32(4, true);
  if (version !== 2) throw new RangeError(`GLB version ${version} is not supported; expected 2`);
  const length = view.getUint32(8, true);
  if (length !== bytes.length) {
    const why = length > bytes.length ? ' (the file is truncated)' : '';
    throw new RangeError(`GLB header length is ${length} bytes but ${bytes.length} bytes were given${why}`);
  }
  let offset = 12;
  let json: unknown;
  let bin: Uint8Array | null = null;
  for (let index = 0; offset < length; index++) {
    if (offset + 8 > length) throw new RangeError(`GLB chunk ${index} header at byte ${offset} is truncated`);
    const chunkLength = view.getUint32(offset, true);
    const type = view.getUint32(offset + 4, true);
    const start = offset + 8;
    if (chunkLength > length - start) {
      throw new RangeError(
        `GLB chunk ${index} at byte ${offset} has length ${chunkLength}, past the end of the file at byte ${length}`,
      );
    }
    if (chunkLength % 4 !== 0) {
      throw new RangeError(`GLB chunk ${index} at byte ${offset} has length ${chunkLength}, not a multiple of 4`);
    }
    const data = bytes.subarray(start, start + chunkLength);
    if (index === 0) {
      if (type !== CHUNK_JSON) {
        throw new RangeError(`GLB chunk 0 must be JSON (0x4e4f534a), got type 0x${type.toString(16).padStart(8, '0')}`);
      }
      const where = 'GLB chunk 0 (JSON)';
      json = parseJSONText(decodeUTF8(data, where), where, MAX_GLB_BYTES, 'MAX_GLB_BYTES');
    } else if (index === 1 && type === CHUNK_BIN) {
      bin = data;
    } else if (type === CHUNK_JSON || type === CHUNK_BIN) {
      throw new RangeError(`GLB chunk ${index} at byte ${offset} repeats a JSON or BIN chunk`);
    }
    offset = start + chunkLength;
  }
  if (json === undefined) throw new RangeError('GLB has no JSON chunk');
  return { json, bin };
}
