/**
 * Reading glTF 2.0 buffers, buffer views and accessors, with bounds checks that name the object and the offending
 * numbers (specification §3.6: buffers, buffer views, accessors; §5 for the property schemas).
 * Supported: float accessors, and normalized byte/short accessors (allowed for rotation and weights outputs).
 * Not supported (a clear error): sparse accessors and external (non-`data:`) buffer URIs.
 * @module
 */
import { decodeBase64 } from '../io/base64.ts';
import { MAX_GLTF_BYTES } from '../io/glb.ts';

/** A glTF JSON object; only the properties read here are typed. */
export type JSONObject = Record<string, unknown>;

/** Float32 component type (5126) and the normalized integer types glTF allows for rotations and weights. */
export const COMPONENT_SIZES: Readonly<Record<number, number>> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5126: 4 };
/** Components per accessor type used by animations. */
export const TYPE_COMPONENTS: Readonly<Record<string, number>> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };

function show(value: unknown): string {
  if (typeof value === 'string') return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
  if (value === undefined || value === null || typeof value === 'number' || typeof value === 'boolean') {
    return String(value);
  }
  return Array.isArray(value) ? 'an array' : 'an object';
}

/** The object at `path`. @throws TypeError if it is not a JSON object. */
export function objectAt(value: unknown, path: string): JSONObject {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new TypeError(`${path} must be a JSON object, got ${show(value)}`);
  }
  return value as JSONObject;
}

/** The array at `path` (undefined → `[]` when optional). @throws TypeError if it is not an array. */
export function arrayAt(value: unknown, path: string, optional = false): unknown[] {
  if (value === undefined && optional) return [];
  if (!Array.isArray(value)) throw new TypeError(`${path} must be an array, got ${show(value)}`);
  return value;
}

/** An integer in [min, max] at `path`. @throws TypeError for a non-number, RangeError otherwise. */
export function integerAt(value: unknown, path: string, min: number, max: number): number {
  if (typeof value !== 'number') throw new TypeError(`${path} must be an integer, got ${show(value)}`);
  if (!Number.isInteger(value) || value < min || value > max) {
    throw new RangeError(`${path} must be an integer in [${min}, ${max}], got ${show(value)}`);
  }
  return value;
}

/** An index into `list` (named `listName`) at `path`. */
export function indexAt(value: unknown, path: string, list: unknown[], listName: string): number {
  if (typeof value !== 'number') throw new TypeError(`${path} must be an index into ${listName}, got ${show(value)}`);
  if (!Number.isInteger(value) || value < 0 || value >= list.length) {
    throw new RangeError(`${path} = ${show(value)} is not an index into ${listName} (length ${list.length})`);
  }
  return value;
}

/** A decoded accessor: `count` elements of `components` numbers each, as doubles. */
export interface AccessorData {
  readonly count: number;
  readonly components: number;
  readonly type: string;
  readonly componentType: number;
  readonly data: Float64Array;
}

/** Resolves buffers, buffer views and accessors of one glTF document lazily, caching each. */
export class GLTFReader {
  readonly #json: JSONObject;
  readonly #bin: Uint8Array | null;
  readonly #buffers = new Map<number, Uint8Array>();
  readonly #accessors = new Map<number, AccessorData>();

  constructor(json: JSONObject, bin: Uint8Array | null) {
    this.#json = json;
    this.#bin = bin;
  }

  /** The bytes of `buffers[i]`, exactly `byteLength` long. */
  buffer(i: number): Uint8Array {
    const cached = this.#buffers.get(i);
    if (cached) return cached;
    const path = `buffers[${i}]`;
    const b = objectAt(arrayAt(this.#json.buffers, 'buffers')[i], path);
    const byteLength = integerAt(b.byteLength, `${path}.byteLength`, 0, MAX_GLTF_BYTES);
    let bytes: Uint8Array;
    if (b.uri === undefined) {
      if (i !== 0 || !this.#bin) {
        throw new RangeError(`${path} has no uri, and only buffers[0] of a GLB with a BIN chunk may omit it`);
      }
      bytes = this.#bin;
    } else {
      if (typeof b.uri !== 'string') throw new TypeError(`${path}.uri must be a string, got ${show(b.uri)}`);
      const m = /^data:[^,;]*(;[^,;]*)*;base64,/.exec(b.uri);
      if (!m) {
        throw new RangeError(
          `${path}.uri ${show(b.uri)} is not a base64 data: URI; external files are not read (embed the buffer or use .glb)`,
        );
      }
      bytes = decodeBase64(b.uri.slice(m[0].length), `${path}.uri`);
    }
    if (bytes.length < byteLength) {
      throw new RangeError(`${path}.byteLength is ${byteLength} but its data holds only ${bytes.length} bytes`);
    }
    const out = bytes.subarray(0, byteLength);
    this.#buffers.set(i, out);
    return out;
  }

  /**
   * Decodes `accessors[i]` to doubles (normalized integers mapped to [−1, 1] or [0, 1] as in §3.11).
   * @throws RangeError for out-of-bounds views or accessors, misalignment, non-finite floats; TypeError for wrong
   *   property types. Messages name the accessor and the buffer view.
   */
  accessor(i: number): AccessorData {
    const cached = this.#accessors.get(i);
    if (cached) return cached;
    const path = `accessors[${i}]`;
    const accessors = arrayAt(this.#json.accessors, 'accessors');
    const a = objectAt(accessors[i], path);
    if (a.sparse !== undefined) throw new RangeError(`${path} is sparse; sparse accessors are not supported`);
    const componentType = integerAt(a.componentType, `${path}.componentType`, 0, 0xffff);
    const size = COMPONENT_SIZES[componentType];
    if (size === undefined) {
      throw new RangeError(`${path}.componentType ${componentType} is not one of 5126 (float), 5120, 5121, 5122, 5123`);
    }
    if (typeof a.type !== 'string' || TYPE_COMPONENTS[a.type] === undefined) {
      throw new RangeError(`${path}.type must be one of SCALAR, VEC2, VEC3, VEC4, got ${show(a.type)}`);
    }
    const components = TYPE_COMPONENTS[a.type]!;
    const count = integerAt(a.count, `${path}.count`, 1, MAX_GLTF_BYTES);
    const normalized = a.normalized === true;
    if (componentType !== 5126 && !normalized) {
      throw new RangeError(`${path} has integer componentType ${componentType} without normalized: true`);
    }
    const data = new Float64Array(count * components);
    if (a.bufferView !== undefined) this.#read(a, path, data, count, components, componentType, size);
    const out = { count, components, type: a.type, componentType, data };
    this.#accessors.set(i, out);
    return out;
  }

  #read(
    a: JSONObject,
    path: string,
    data: Float64Array,
    count: number,
    components: number,
    componentType: number,
    size: number,
  ): void {
    const views = arrayAt(this.#json.bufferViews, 'bufferViews');
    const vi = indexAt(a.bufferView, `${path}.bufferView`, views, 'bufferViews');
    const vpath = `bufferViews[${vi}]`;
    const v = objectAt(views[vi], vpath);
    const buffers = arrayAt(this.#json.buffers, 'buffers');
    const bi = indexAt(v.buffer, `${vpath}.buffer`, buffers, 'buffers');
    const bytes = this.buffer(bi);
    const viewOffset =
      v.byteOffset === undefined ? 0 : integerAt(v.byteOffset, `${vpath}.byteOffset`, 0, MAX_GLTF_BYTES);
    const viewLength = integerAt(v.byteLength, `${vpath}.byteLength`, 1, MAX_GLTF_BYTES);
    if (viewOffset + viewLength > bytes.length) {
      throw new RangeError(
        `${vpath}: byteOffset ${viewOffset} + byteLength ${viewLength} = ${viewOffset + viewLength} exceeds buffers[${bi}].byteLength ${bytes.length}`,
      );
    }
    const element = components * size;
    const stride = v.byteStride === undefined ? element : integerAt(v.byteStride, `${vpath}.byteStride`, 4, 252);
    if (stride < element)
      throw new RangeError(`${vpath}.byteStride ${stride} is smaller than the ${element}-byte elements of ${path}`);
    const offset = a.byteOffset === undefined ? 0 : integerAt(a.byteOffset, `${path}.byteOffset`, 0, MAX_GLTF_BYTES);
    if ((viewOffset + offset) % size !== 0) {
      throw new RangeError(
        `${path}: byte offset ${viewOffset + offset} is not a multiple of its component size ${size}`,
      );
    }
    const needed = offset + (count - 1) * stride + element;
    if (needed > viewLength) {
      throw new RangeError(
        `${path}: count ${count} × stride ${stride} from byteOffset ${offset} needs ${needed} bytes, but ${vpath}.byteLength is ${viewLength}`,
      );
    }
    const dv = new DataView(bytes.buffer, bytes.byteOffset + viewOffset, viewLength);
    for (let e = 0; e < count; e++) {
      for (let c = 0; c < components; c++) {
        const at = offset + e * stride + c * size;
        let x: number;
        if (componentType === 5126) x = dv.getFloat32(at, true);
        else if (componentType === 5120) x = Math.max(dv.getInt8(at) / 127, -1);
        else if (componentType === 5121) x = dv.getUint8(at) / 255;
        else if (componentType === 5122) x = Math.max(dv.getInt16(at, true) / 32767, -1);
        else x = dv.getUint16(at, true) / 65535;
        if (!Number.isFinite(x)) throw new RangeError(`${path} element ${e} component ${c} is ${x}`);
        data[e * components + c] = x;
      }
    }
  }
}
