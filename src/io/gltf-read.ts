/**
 * Reading glTF 2.0 buffers, buffer views and accessors, with bounds checks that name the object and the offending
 * numbers (specification §3.6: buffers, buffer views, accessors; §5 for the property schemas), for the animation
 * importer (`importGLTF`) and the mesh reader (`parseGLB`). The reader is the strict JSON reader of `json-read.ts`,
 * whose errors carry the JSON path, with glTF's buffers on top.
 * Supported: float accessors, normalized byte/short accessors (allowed for rotation and weights outputs) and unsigned
 * integer accessors read as integers (mesh indices); buffers in the GLB BIN chunk, in base64 `data:` URIs, or in
 * external files that the caller's {@link ResolveURI} hands over (the reader itself never fetches anything). Not
 * supported (a clear error): sparse accessors.
 * Sizes are checked before anything is allocated: every accessor's count against its buffer view's bytes, and its
 * count × components against {@link MAX_GLTF_ACCESSOR_VALUES}; the errors name the accessor.
 * @module
 */
import { describe } from '../base/validate.ts';
import { decodeBase64 } from './base64.ts';
import { MAX_GLB_BYTES } from './glb.ts';
import { HermiteJSONRangeError, type JSONObject, JSONReader } from './json-read.ts';

/** Component sizes in bytes by glTF component type: 5120/5121 (u)int8, 5122/5123 (u)int16, 5125 uint32, 5126 float. */
export const COMPONENT_SIZES: Readonly<Record<number, number>> = {
  5120: 1,
  5121: 1,
  5122: 2,
  5123: 2,
  5125: 4,
  5126: 4,
};
/** Components per accessor type read here. */
export const TYPE_COMPONENTS: Readonly<Record<string, number>> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };

/** A decoded accessor: `count` elements of `components` numbers each, as doubles. */
export interface AccessorData {
  /** Elements. */
  readonly count: number;
  /** Numbers per element (1 for SCALAR … 4 for VEC4). */
  readonly components: number;
  /** The accessor type, e.g. `'VEC3'`. */
  readonly type: string;
  /** The glTF component type, e.g. 5126 (float). */
  readonly componentType: number;
  /** `count · components` numbers, element-major. */
  readonly data: Float64Array;
}

/**
 * How integer components are read: `'normalized'` (animation outputs: they must be normalized and map to [−1, 1] or
 * [0, 1], §3.11) or `'integer'` (mesh indices: unsigned integers as they are, never normalized).
 */
export type IntegerReading = 'normalized' | 'integer';

/**
 * The most numbers (count × components) one accessor may hold: 2²⁵ = 33 554 432, a 256 MB `Float64Array` once
 * decoded. Checked before allocating, so a small file that claims a huge count (an accessor without a buffer view is
 * all zeros, of any count) is rejected instead of allocating gigabytes.
 */
export const MAX_GLTF_ACCESSOR_VALUES = 2 ** 25;

/**
 * Hands over the bytes of an external buffer: called with `buffers[i].uri` exactly as the glTF JSON writes it (a
 * relative path, possibly percent-encoded; resolve it against the `.gltf` file's location), once per buffer. Must
 * return the file's bytes as a `Uint8Array` (synchronously: read the files before calling the importer).
 * @example
 * ```ts
 * const resolveURI = (uri: string) => readFileSync(new URL(uri, gltfFileURL));
 * ```
 */
export type ResolveURI = (uri: string) => Uint8Array;

/** Where an accessor's elements are: a view of its buffer view's bytes, the accessor's offset in it, the stride. */
interface Layout {
  readonly dv: DataView;
  readonly offset: number;
  readonly stride: number;
}

/** The path of a message's subject: `accessors[2]`, or `bufferViews[0]`. */
const at = (list: string, i: number) => `${list}[${i}]`;

/**
 * Resolves buffers, buffer views and accessors of one glTF document lazily, caching each; a {@link JSONReader}
 * rooted at `glTF`, so the importers check the rest of the document with the same methods and errors.
 */
export class GLTFReader extends JSONReader {
  /** The glTF JSON document (checked to be an object). */
  readonly json: JSONObject;
  readonly #bin: Uint8Array | null;
  readonly #resolveURI: ResolveURI | undefined;
  readonly #buffers = new Map<number, Uint8Array>();
  readonly #accessors = new Map<string, AccessorData>();

  /**
   * A reader of the glTF JSON `json` whose buffer 0 may be the GLB's BIN chunk `bin`, and whose external buffers
   * come from `resolveURI` (without it they are an error naming the URI).
   * @throws HermiteJSONTypeError if `json` is not an object.
   */
  constructor(json: unknown, bin: Uint8Array | null, resolveURI?: ResolveURI) {
    super('glTF');
    this.json = this.object(json, '');
    this.#bin = bin;
    this.#resolveURI = resolveURI;
  }

  /** An error at `path` whose message is `message` as given (it should start with the path). */
  error(path: string, message: string): HermiteJSONRangeError {
    return new HermiteJSONRangeError(path, message);
  }

  /** The top-level array `key` of the document (`[]` when absent and `optional`). */
  list(key: string, optional = false): readonly unknown[] {
    const value = this.json[key];
    return value === undefined && optional ? [] : this.array(value, key);
  }

  /** The bytes of `buffers[i]`, exactly `byteLength` long. */
  buffer(i: number): Uint8Array {
    const cached = this.#buffers.get(i);
    if (cached) return cached;
    const path = at('buffers', i);
    const b = this.object(this.list('buffers')[i], path);
    const byteLength = this.integer(b.byteLength, `${path}.byteLength`, 0, MAX_GLB_BYTES);
    let bytes: Uint8Array;
    if (b.uri === undefined) {
      if (i !== 0 || !this.#bin) {
        throw this.rangeError(path, 'has no uri, and only buffers[0] of a GLB with a BIN chunk may omit it');
      }
      bytes = this.#bin;
    } else {
      const uri = b.uri;
      if (typeof uri !== 'string') throw this.typeError(`${path}.uri`, 'a string', uri);
      const m = /^data:[^,;]*(;[^,;]*)*;base64,/.exec(uri);
      if (m) {
        bytes = decodeBase64(uri.slice(m[0].length), `${path}.uri`);
      } else if (this.#resolveURI === undefined || uri.startsWith('data:')) {
        throw this.rangeError(
          `${path}.uri`,
          uri.startsWith('data:')
            ? `${describe(uri.slice(0, 40))} is a data: URI that is not base64`
            : `${describe(uri)} is an external file: pass options.resolveURI to hand over its bytes (the importer never fetches anything), or embed the buffer or use .glb`,
        );
      } else {
        const got: unknown = this.#resolveURI(uri);
        if (!(got instanceof Uint8Array)) {
          throw new TypeError(`resolveURI(${describe(uri)}) must return a Uint8Array, got ${describe(got)}`);
        }
        bytes = got;
      }
    }
    if (bytes.length < byteLength) {
      throw this.rangeError(`${path}.byteLength`, `is ${byteLength} but its data holds only ${bytes.length} bytes`);
    }
    const out = bytes.subarray(0, byteLength);
    this.#buffers.set(i, out);
    return out;
  }

  /**
   * Decodes `accessors[i]` to doubles: floats as they are, integers as `integers` says (normalized integers mapped to
   * [−1, 1] or [0, 1] as in §3.11, or unsigned integers as they are).
   * @throws HermiteJSONRangeError for out-of-bounds views or accessors, misalignment, non-finite floats, component
   *   types that `integers` does not allow; HermiteJSONTypeError for wrong property types. Messages name the accessor
   *   and the buffer view.
   */
  accessor(i: number, integers: IntegerReading = 'normalized'): AccessorData {
    const key = `${i} ${integers}`;
    const cached = this.#accessors.get(key);
    if (cached) return cached;
    const path = at('accessors', i);
    const a = this.object(this.list('accessors')[i], path);
    if (a.sparse !== undefined) throw this.rangeError(path, 'is sparse; sparse accessors are not supported');
    const componentType = this.integer(a.componentType, `${path}.componentType`, 0, 0xffff);
    const size = COMPONENT_SIZES[componentType];
    if (size === undefined) {
      throw this.rangeError(
        `${path}.componentType`,
        `${componentType} is not one of 5126 (float), 5120, 5121, 5122, 5123, 5125`,
      );
    }
    const type = a.type;
    if (typeof type !== 'string' || TYPE_COMPONENTS[type] === undefined) {
      throw this.rangeError(`${path}.type`, `must be one of SCALAR, VEC2, VEC3, VEC4, got ${JSON.stringify(type)}`);
    }
    const components = TYPE_COMPONENTS[type]!;
    const count = this.integer(a.count, `${path}.count`, 1, MAX_GLB_BYTES);
    if (count * components > MAX_GLTF_ACCESSOR_VALUES) {
      throw this.error(
        path,
        `${path}: count ${count} × ${components} components exceeds MAX_GLTF_ACCESSOR_VALUES = ${MAX_GLTF_ACCESSOR_VALUES}`,
      );
    }
    const normalized = a.normalized === true;
    if (componentType !== 5126) {
      if (integers === 'normalized' && (!normalized || componentType === 5125)) {
        throw this.rangeError(path, `has integer componentType ${componentType} without normalized: true`);
      }
      if (integers === 'integer' && (normalized || componentType === 5120 || componentType === 5122)) {
        throw this.rangeError(path, `must hold unsigned integers (5121, 5123, 5125) that are not normalized`);
      }
    }
    // The view's bounds are checked first (#layout), then the data is allocated.
    const layout = a.bufferView === undefined ? null : this.#layout(a, path, count, components, size);
    const data = new Float64Array(count * components);
    if (layout) this.#read(layout, path, data, count, components, componentType, size, normalized);
    const out = { count, components, type, componentType, data };
    this.#accessors.set(key, out);
    return out;
  }

  /** The accessor's bytes in its buffer view, checked: offsets, stride, alignment and count within the view. */
  #layout(a: JSONObject, path: string, count: number, components: number, size: number): Layout {
    const views = this.list('bufferViews');
    const vi = this.index(a.bufferView, `${path}.bufferView`, views.length, 'bufferViews');
    const vpath = at('bufferViews', vi);
    const v = this.object(views[vi], vpath);
    const bi = this.index(v.buffer, `${vpath}.buffer`, this.list('buffers').length, 'buffers');
    const bytes = this.buffer(bi);
    const viewOffset =
      v.byteOffset === undefined ? 0 : this.integer(v.byteOffset, `${vpath}.byteOffset`, 0, MAX_GLB_BYTES);
    const viewLength = this.integer(v.byteLength, `${vpath}.byteLength`, 1, MAX_GLB_BYTES);
    if (viewOffset + viewLength > bytes.length) {
      throw this.error(
        vpath,
        `${vpath}: byteOffset ${viewOffset} + byteLength ${viewLength} = ${viewOffset + viewLength} exceeds buffers[${bi}].byteLength ${bytes.length}`,
      );
    }
    const element = components * size;
    const stride = v.byteStride === undefined ? element : this.integer(v.byteStride, `${vpath}.byteStride`, 4, 252);
    if (stride < element) {
      throw this.rangeError(`${vpath}.byteStride`, `${stride} is smaller than the ${element}-byte elements of ${path}`);
    }
    const offset = a.byteOffset === undefined ? 0 : this.integer(a.byteOffset, `${path}.byteOffset`, 0, MAX_GLB_BYTES);
    if ((viewOffset + offset) % size !== 0 || stride % size !== 0) {
      throw this.error(
        path,
        `${path}: byte offset ${viewOffset + offset} and stride ${stride} must be multiples of its component size ${size}`,
      );
    }
    const needed = offset + (count - 1) * stride + element;
    if (needed > viewLength) {
      throw this.error(
        path,
        `${path}: count ${count} × stride ${stride} from byteOffset ${offset} needs ${needed} bytes, but ${vpath}.byteLength is ${viewLength}`,
      );
    }
    return { dv: new DataView(bytes.buffer, bytes.byteOffset + viewOffset, viewLength), offset, stride };
  }

  #read(
    layout: Layout,
    path: string,
    data: Float64Array,
    count: number,
    components: number,
    componentType: number,
    size: number,
    normalized: boolean,
  ): void {
    const { dv, offset, stride } = layout;
    for (let e = 0; e < count; e++) {
      for (let c = 0; c < components; c++) {
        const p = offset + e * stride + c * size;
        let x: number;
        if (componentType === 5126) x = dv.getFloat32(p, true);
        else if (componentType === 5125) x = dv.getUint32(p, true);
        else if (!normalized) x = size === 1 ? dv.getUint8(p) : dv.getUint16(p, true);
        else if (componentType === 5120) x = Math.max(dv.getInt8(p) / 127, -1);
        else if (componentType === 5121) x = dv.getUint8(p) / 255;
        else if (componentType === 5122) x = Math.max(dv.getInt16(p, true) / 32767, -1);
        else x = dv.getUint16(p, true) / 65535;
        if (!Number.isFinite(x)) throw this.error(path, `${path} element ${e} component ${c} is ${x}`);
        data[e * components + c] = x;
      }
    }
  }
}
