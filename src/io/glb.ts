/**
 * The binary glTF container (GLB, glTF 2.0 specification §4.4): a 12-byte header (magic `glTF` = 0x46546C67,
 * version 2, total length), then chunks of (length, type, data): first JSON (0x4E4F534A, padded with spaces to a
 * multiple of 4 bytes), then optionally BIN (0x004E4942, padded with zeros). All integers are little-endian uint32.
 * @module
 */
import { decodeUTF8, encodeUTF8 } from './utf8.ts';

/** GLB magic: the ASCII bytes `glTF` read as a little-endian uint32. */
export const GLB_MAGIC = 0x46546c67;
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

/**
 * The largest glTF input `importGLTF` reads, in bytes (256 MiB; for `.gltf` JSON, characters): a size limit on
 * untrusted input (docs/design.md §5). Animation data is small; a file this large is almost certainly not a clip.
 */
export const MAX_GLTF_BYTES = 1 << 28;

function pad4(n: number): number {
  return (n + 3) & ~3;
}

/**
 * Writes a GLB from the glTF JSON object and the binary buffer.
 * @returns the file bytes; its length is a multiple of 4.
 */
export function writeGLB(json: object, bin: Uint8Array): Uint8Array {
  const text = encodeUTF8(JSON.stringify(json));
  const jsonLength = pad4(text.length);
  const binLength = pad4(bin.length);
  const total = 12 + 8 + jsonLength + (bin.length > 0 ? 8 + binLength : 0);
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

/** Parses JSON text, turning a `SyntaxError` into a `TypeError` that says where. */
export function parseJSONText(text: string, where: string): unknown {
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new TypeError(`${where} is not valid JSON: ${(error as Error).message}`);
  }
}

/**
 * Reads a GLB: checks the header, the chunk lengths and order, and returns the parsed JSON and the BIN chunk.
 * Chunks of unknown types after the first two are ignored, as the specification requires.
 * @throws RangeError for a truncated file, a wrong magic, version or length, a chunk that runs past the end or is not
 *   4-byte aligned, a first chunk that is not JSON; TypeError for JSON that does not parse or is not UTF-8.
 */
export function readGLB(bytes: Uint8Array): { json: unknown; bin: Uint8Array | null } {
  if (bytes.length < 12) throw new RangeError(`GLB is truncated: ${bytes.length} bytes, the header alone needs 12`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const magic = view.getUint32(0, true);
  if (magic !== GLB_MAGIC) {
    throw new RangeError(`GLB magic is 0x${magic.toString(16).padStart(8, '0')}, expected 0x46546c67 ('glTF')`);
  }
  const version = view.getUint32(4, true);
  if (version !== 2) throw new RangeError(`GLB version ${version} is not supported; expected 2`);
  const length = view.getUint32(8, true);
  if (length > MAX_GLTF_BYTES) throw new RangeError(`GLB length ${length} exceeds MAX_GLTF_BYTES = ${MAX_GLTF_BYTES}`);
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
      json = parseJSONText(decodeUTF8(data, 'GLB chunk 0 (JSON)'), 'GLB chunk 0 (JSON)');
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
