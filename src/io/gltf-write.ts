/**
 * Writing glTF 2.0 buffers: the binary buffer of an exporter, laid out as one buffer view per accessor, tightly
 * packed and 4-byte aligned (specification §3.6), for the animation exporter (`exportGLTF`) and the mesh exporter
 * (`toGLB`). The `.glb` container is `glb.ts`.
 * @module
 */

/** The `generator` string written to `asset` by every exporter. */
export const GLTF_GENERATOR = 'hermite';

/** One buffer view of buffer 0. */
export interface GLTFBufferView {
  /** Always 0: every exporter writes one buffer. */
  readonly buffer: 0;
  /** Byte offset in the buffer, a multiple of 4. */
  readonly byteOffset: number;
  /** Byte length, a multiple of 4. */
  readonly byteLength: number;
  /** `ARRAY_BUFFER` (34962) or `ELEMENT_ARRAY_BUFFER` (34963), when given. */
  readonly target?: number;
}

/** Options of {@link GLTFBuffer.add}. */
export interface AccessorOptions {
  /** Write the accessor's `min` and `max` per component (required for POSITION and animation inputs). */
  readonly minmax?: boolean;
  /** The buffer view's `target`. */
  readonly target?: number;
}

/**
 * The binary buffer of an export, built one accessor at a time: each `add` appends the data as a new buffer view and
 * an accessor that reads it. Float32 data is FLOAT (5126), Uint32 data UNSIGNED_INT (5125); both are 4-byte
 * elements, so every view starts 4-byte aligned.
 * @example
 * ```ts
 * const buffer = new GLTFBuffer();
 * buffer.add(Float32Array.of(0, 1, 2), 'SCALAR', 3, { minmax: true }); // accessor 0, min [0], max [2]
 * writeGLB({ asset: { version: '2.0' }, accessors: buffer.accessors, bufferViews: buffer.views,
 *   buffers: [{ byteLength: buffer.length }] }, buffer.bytes());
 * ```
 */
export class GLTFBuffer {
  /** The buffer views, one per accessor. */
  readonly views: GLTFBufferView[] = [];
  /** The accessors, in the order added. */
  readonly accessors: Record<string, unknown>[] = [];
  /** The buffer's length in bytes. */
  length = 0;
  readonly #parts: (Float32Array | Uint32Array)[] = [];

  /**
   * Appends `data` as a buffer view and an accessor of `count` elements of `type` (`'SCALAR'`, `'VEC3'`, …).
   * @returns the accessor's index.
   */
  add(data: Float32Array | Uint32Array, type: string, count: number, options: AccessorOptions = {}): number {
    const view: GLTFBufferView = { buffer: 0, byteOffset: this.length, byteLength: data.byteLength };
    this.views.push(options.target === undefined ? view : { ...view, target: options.target });
    const componentType = data instanceof Float32Array ? 5126 : 5125;
    const accessor: Record<string, unknown> = { bufferView: this.views.length - 1, componentType, count, type };
    if (options.minmax) {
      const per = data.length / count;
      const min = Array.from(data.subarray(0, per));
      const max = min.slice();
      for (let i = 0; i < data.length; i++) {
        min[i % per] = Math.min(min[i % per]!, data[i]!);
        max[i % per] = Math.max(max[i % per]!, data[i]!);
      }
      accessor.min = min;
      accessor.max = max;
    }
    this.accessors.push(accessor);
    this.#parts.push(data);
    this.length += data.byteLength;
    return this.accessors.length - 1;
  }

  /** The buffer's bytes: the views' data end to end. */
  bytes(): Uint8Array {
    const out = new Uint8Array(this.length);
    let at = 0;
    for (const p of this.#parts) {
      out.set(new Uint8Array(p.buffer, p.byteOffset, p.byteLength), at);
      at += p.byteLength;
    }
    return out;
  }
}
