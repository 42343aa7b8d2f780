/**
 * The renderer-free indexed triangle mesh that sweeps, extrusions, lathes and surfaces produce, and the writers and
 * readers take: `Float32Array` positions, normals and uvs plus `Uint32Array` indices (docs/design.md §7.6).
 * @module
 */
import { describe } from '../base/validate.ts';

/**
 * An indexed triangle mesh. Vertex i has position `positions[3i..3i+3)`, unit normal `normals[3i..3i+3)` and texture
 * coordinates `uvs[2i..2i+2)` (OBJ convention: origin at the lower left, v up); triangle f has vertices
 * `indices[3f..3f+3)`, counter-clockwise seen from the side its vertex normals point to (the right-hand rule:
 * (b − a) × (c − a) agrees with the normals).
 */
export interface Mesh {
  /** 3 coordinates per vertex. */
  readonly positions: Float32Array;
  /** 3 coordinates per vertex, unit length. */
  readonly normals: Float32Array;
  /** 2 coordinates per vertex (u, v). */
  readonly uvs: Float32Array;
  /** 3 vertex indices per triangle, each < vertex count. */
  readonly indices: Uint32Array;
}

/** The most vertices a mesh may have here, 2³²−1 (indices are `Uint32`); builders throw a RangeError beyond it. */
export const MAX_MESH_VERTICES = 0xffffffff;

/**
 * Checks a {@link Mesh}: the typed array kinds, the lengths (3, 3 and 2 per vertex, 3 per triangle), finite values and
 * indices in range.
 * @throws TypeError / RangeError naming the field, the index and the value.
 */
export function checkMesh(mesh: unknown, name = 'mesh'): Mesh {
  if (mesh === null || typeof mesh !== 'object')
    throw new TypeError(`${name} must be an object, got ${describe(mesh)}`);
  const m = mesh as Record<string, unknown>;
  const kinds = [
    ['positions', Float32Array],
    ['normals', Float32Array],
    ['uvs', Float32Array],
    ['indices', Uint32Array],
  ] as const;
  for (const [key, kind] of kinds) {
    if (!(m[key] instanceof kind))
      throw new TypeError(`${name}.${key} must be a ${kind.name}, got ${describe(m[key])}`);
  }
  const { positions, normals, uvs, indices } = mesh as Mesh;
  if (positions.length % 3 !== 0) {
    throw new RangeError(`${name}.positions must hold 3 numbers per vertex, got length ${positions.length}`);
  }
  const count = positions.length / 3;
  if (normals.length !== 3 * count) {
    throw new RangeError(`${name}.normals must hold ${3 * count} numbers (3 per vertex), got ${normals.length}`);
  }
  if (uvs.length !== 2 * count) {
    throw new RangeError(`${name}.uvs must hold ${2 * count} numbers (2 per vertex), got ${uvs.length}`);
  }
  if (indices.length % 3 !== 0) {
    throw new RangeError(`${name}.indices must hold 3 indices per triangle, got length ${indices.length}`);
  }
  for (const [key, array] of [
    ['positions', positions],
    ['normals', normals],
    ['uvs', uvs],
  ] as const) {
    for (let i = 0; i < array.length; i++) {
      if (!Number.isFinite(array[i]!)) throw new RangeError(`${name}.${key}[${i}] must be finite, got ${array[i]}`);
    }
  }
  for (let i = 0; i < indices.length; i++) {
    if (indices[i]! >= count) {
      throw new RangeError(`${name}.indices[${i}] = ${indices[i]} is out of range: the mesh has ${count} vertices`);
    }
  }
  return mesh as Mesh;
}

/** Accumulates vertices (in double precision) and triangles, then packs them into a {@link Mesh}. */
export class MeshBuilder {
  #positions: Float64Array;
  #normals: Float64Array;
  #uvs: Float64Array;
  #indices: Uint32Array;
  #vertexCount = 0;
  #indexCount = 0;

  constructor(vertices = 16, triangles = 16) {
    this.#positions = new Float64Array(3 * Math.max(1, vertices));
    this.#normals = new Float64Array(3 * Math.max(1, vertices));
    this.#uvs = new Float64Array(2 * Math.max(1, vertices));
    this.#indices = new Uint32Array(3 * Math.max(1, triangles));
  }

  /** The number of vertices so far. */
  get vertexCount(): number {
    return this.#vertexCount;
  }

  /** The positions so far (3 per vertex), for reading back (e.g. to test coincidence). */
  get positions(): Float64Array {
    return this.#positions;
  }

  /** The normals so far (3 per vertex), writable: builders adjust them before packing. */
  get normals(): Float64Array {
    return this.#normals;
  }

  /** Appends a vertex and returns its index. */
  vertex(p: ArrayLike<number>, po: number, n: ArrayLike<number>, no: number, u: number, v: number): number {
    const i = this.#vertexCount;
    if (i >= MAX_MESH_VERTICES) throw new RangeError(`a mesh may have at most ${MAX_MESH_VERTICES} vertices`);
    if (3 * i + 3 > this.#positions.length) {
      const grow = (a: Float64Array, per: number) => {
        const b = new Float64Array(Math.max(2 * a.length, per * (i + 1)));
        b.set(a);
        return b;
      };
      this.#positions = grow(this.#positions, 3);
      this.#normals = grow(this.#normals, 3);
      this.#uvs = grow(this.#uvs, 2);
    }
    for (let k = 0; k < 3; k++) {
      this.#positions[3 * i + k] = p[po + k]!;
      this.#normals[3 * i + k] = n[no + k]!;
    }
    this.#uvs[2 * i] = u;
    this.#uvs[2 * i + 1] = v;
    this.#vertexCount++;
    return i;
  }

  /** Whether two vertices have exactly the same position. */
  coincident(a: number, b: number): boolean {
    const p = this.#positions;
    return p[3 * a] === p[3 * b] && p[3 * a + 1] === p[3 * b + 1] && p[3 * a + 2] === p[3 * b + 2];
  }

  /**
   * Appends the triangle (a, b, c), counter-clockwise about its normals, unless two of its vertices coincide (a
   * collapsed ring or a point on a lathe's axis: such a triangle has no area and no orientation).
   */
  triangle(a: number, b: number, c: number): void {
    if (this.coincident(a, b) || this.coincident(b, c) || this.coincident(c, a)) return;
    if (this.#indexCount + 3 > this.#indices.length) {
      const grown = new Uint32Array(2 * this.#indices.length);
      grown.set(this.#indices);
      this.#indices = grown;
    }
    this.#indices[this.#indexCount++] = a;
    this.#indices[this.#indexCount++] = b;
    this.#indices[this.#indexCount++] = c;
  }

  /** Packs the mesh into `Float32Array`s (rounded to nearest) and a `Uint32Array`. */
  build(): Mesh {
    const n = this.#vertexCount;
    return {
      positions: Float32Array.from(this.#positions.subarray(0, 3 * n)),
      normals: Float32Array.from(this.#normals.subarray(0, 3 * n)),
      uvs: Float32Array.from(this.#uvs.subarray(0, 2 * n)),
      indices: this.#indices.slice(0, this.#indexCount),
    };
  }
}

/** Reads the optional `weld` flag. */
export function readWeld(value: unknown, name: string): boolean {
  if (value === undefined) return false;
  if (typeof value !== 'boolean') throw new TypeError(`${name} must be a boolean, got ${describe(value)}`);
  return value;
}

/** Reads an integer option ≥ `min`. */
export function readCount(value: unknown, name: string, min: number): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < min) {
    throw new RangeError(`${name} must be an integer ≥ ${min}, got ${describe(value)}`);
  }
  return value;
}
