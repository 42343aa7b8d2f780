/**
 * Wavefront OBJ output of a {@link Mesh}, and a strict reader of the same subset for round trips.
 * @see Wavefront Technologies, "Object Files (.obj)", Advanced Visualizer manual, Appendix B1 (the `v`, `vt`, `vn`
 *   and `f` statements; indices are 1-based, negative ones count back from the end).
 * @module
 */
import { describe, finiteNumber } from '../base/validate.ts';
import { checkMesh, type Mesh } from './mesh.ts';

/** The longest OBJ text {@link parseOBJ} accepts, 2²⁸ characters (256 MiB); longer input throws a RangeError. */
export const MAX_OBJ_LENGTH = 2 ** 28;

/**
 * The shortest decimal that reads back as the same float32 value (≤ 9 significant digits), e.g. 0.1 for
 * Math.fround(0.1), so that OBJ text round-trips `Float32Array`s exactly.
 */
export function formatFloat32(x: number): string {
  finiteNumber(x, 'x');
  if (x === 0) return '0';
  for (let digits = 1; digits <= 9; digits++) {
    const s = x.toPrecision(digits);
    if (Math.fround(Number(s)) === x) return String(Number(s));
  }
  return String(x);
}

/**
 * Writes a mesh as Wavefront OBJ text: a comment, then `v x y z` per vertex, `vt u v` per vertex, `vn x y z` per
 * vertex, and `f a/a/a b/b/b c/c/c` per triangle with 1-based indices (vertex i of the mesh is position, texture
 * coordinate and normal i). Numbers are the shortest decimals that read back as the same float32 (`formatFloat32`),
 * so {@link parseOBJ} returns the mesh exactly. OBJ's texture origin is the lower left, as in {@link Mesh}; faces are
 * counter-clockwise about the normals, as OBJ viewers expect.
 * @throws TypeError / RangeError if `mesh` is not a valid mesh (see `checkMesh`).
 * @example
 * ```ts
 * const circle = HermiteSpline.interpolate([[1, 0], [0, 1], [-1, 0], [0, -1]], { method: 'natural', closed: true });
 * const line = HermiteSpline.interpolate([[0, 0, 0], [0, 0, 3]]);
 * const text = toOBJ(sweep(circle, line, { samples: 2, profileSamples: 8 }));
 * // "# hermite mesh: 18 vertices, 16 triangles\nv 1 0 0\n…"
 * ```
 */
export function toOBJ(mesh: Mesh): string {
  const { positions, normals, uvs, indices } = checkMesh(mesh);
  const count = positions.length / 3;
  const lines: string[] = [`# hermite mesh: ${count} vertices, ${indices.length / 3} triangles`];
  const f = formatFloat32;
  for (let i = 0; i < count; i++)
    lines.push(`v ${f(positions[3 * i]!)} ${f(positions[3 * i + 1]!)} ${f(positions[3 * i + 2]!)}`);
  for (let i = 0; i < count; i++) lines.push(`vt ${f(uvs[2 * i]!)} ${f(uvs[2 * i + 1]!)}`);
  for (let i = 0; i < count; i++)
    lines.push(`vn ${f(normals[3 * i]!)} ${f(normals[3 * i + 1]!)} ${f(normals[3 * i + 2]!)}`);
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t]! + 1;
    const b = indices[t + 1]! + 1;
    const c = indices[t + 2]! + 1;
    lines.push(`f ${a}/${a}/${a} ${b}/${b}/${b} ${c}/${c}/${c}`);
  }
  return `${lines.join('\n')}\n`;
}

/** Statements that {@link parseOBJ} accepts and ignores (grouping and materials). */
const IGNORED = new Set(['o', 'g', 's', 'mtllib', 'usemtl']);

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/**
 * Reads OBJ text of triangles with positions, texture coordinates and normals (what {@link toOBJ} writes, and what
 * most tools export with "triangulate, normals, uvs") into a {@link Mesh}.
 *
 * Accepted: `v x y z` (an optional fourth w must be 1), `vt u v` (an optional third w is ignored), `vn x y z`,
 * `f a/at/an b/bt/bn c/ct/cn` (1-based or negative relative indices), comments, blank lines, and `o`, `g`, `s`,
 * `mtllib`, `usemtl` (ignored). Each distinct (v, vt, vn) triple becomes one vertex, in order of first use; when
 * every face uses equal triples i/i/i, vertex i is the i-th `v` line, so `parseOBJ(toOBJ(mesh))` equals `mesh`
 * exactly, unused vertices included.
 * @throws RangeError naming the line (1-based) and the statement: unknown statements, wrong numbers of values,
 *   non-numeric or non-finite values, values beyond float32 (which `Mesh` stores, so `toOBJ` could not write them), faces that are not triangles or lack a `vt` or `vn` index, indices out of
 *   range, and text longer than {@link MAX_OBJ_LENGTH}; TypeError if `text` is not a string.
 * @example
 * ```ts
 * const mesh = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n');
 * mesh.indices; // Uint32Array [0, 1, 2]
 * ```
 */
export function parseOBJ(text: string): Mesh {
  if (typeof text !== 'string') throw new TypeError(`text must be a string, got ${describe(text)}`);
  if (text.length > MAX_OBJ_LENGTH) {
    throw new RangeError(`OBJ text must be at most ${MAX_OBJ_LENGTH} characters, got ${text.length}`);
  }
  const v: number[] = [];
  const vt: number[] = [];
  const vn: number[] = [];
  const faces: number[] = []; // triples of (v, vt, vn) 0-based, 3 per corner
  const lines = text.split(/\r?\n/);
  for (let l = 0; l < lines.length; l++) {
    const line = lines[l]!.trim();
    if (line === '' || line.startsWith('#')) continue;
    const where = `line ${l + 1}`;
    const parts = line.split(/\s+/);
    const keyword = parts[0]!;
    const values = parts.slice(1);
    const numbers = (min: number, max: number): number[] => {
      if (values.length < min || values.length > max) {
        const want = min === max ? `${min}` : `${min} to ${max}`;
        throw new RangeError(`${where}: '${keyword}' needs ${want} numbers, got ${values.length}`);
      }
      return values.map((s) => {
        const x = Number(s);
        if (!NUMBER.test(s) || !Number.isFinite(x)) throw new RangeError(`${where}: '${s}' is not a finite number`);
        if (!Number.isFinite(Math.fround(x))) {
          throw new RangeError(`${where}: '${s}' is beyond the float32 range (±3.4028235e38) that meshes store`);
        }
        return x;
      });
    };
    if (keyword === 'v') {
      const xs = numbers(3, 4);
      if (xs.length === 4 && xs[3] !== 1) throw new RangeError(`${where}: a vertex weight w must be 1, got ${xs[3]}`);
      v.push(xs[0]!, xs[1]!, xs[2]!);
    } else if (keyword === 'vt') {
      const xs = numbers(2, 3);
      vt.push(xs[0]!, xs[1]!);
    } else if (keyword === 'vn') {
      vn.push(...numbers(3, 3));
    } else if (keyword === 'f') {
      if (values.length !== 3) {
        throw new RangeError(`${where}: a face must have 3 vertices (parseOBJ reads triangles), got ${values.length}`);
      }
      for (const corner of values) {
        const fields = corner.split('/');
        if (fields.length !== 3 || fields[1] === '' || fields[2] === '') {
          throw new RangeError(`${where}: face vertex '${corner}' must be v/vt/vn (positions, uvs and normals)`);
        }
        const lists = [v.length / 3, vt.length / 2, vn.length / 3];
        fields.forEach((field, k) => {
          if (!/^[+-]?\d+$/.test(field)) throw new RangeError(`${where}: '${field}' in '${corner}' is not an index`);
          const n = Number(field);
          const count = lists[k]!;
          const index = n > 0 ? n - 1 : count + n;
          if (n === 0 || index < 0 || index >= count) {
            const kind = ['v', 'vt', 'vn'][k];
            throw new RangeError(`${where}: ${kind} index ${n} is out of range (${count} defined so far)`);
          }
          faces.push(index);
        });
      }
    } else if (!IGNORED.has(keyword)) {
      throw new RangeError(`${where}: unknown statement '${keyword}'`);
    }
  }
  return assemble(v, vt, vn, faces);
}

function assemble(v: number[], vt: number[], vn: number[], faces: number[]): Mesh {
  const corners = faces.length / 3;
  let aligned = vt.length / 2 === v.length / 3 && vn.length / 3 === v.length / 3;
  for (let c = 0; aligned && c < corners; c++) {
    aligned = faces[3 * c] === faces[3 * c + 1] && faces[3 * c] === faces[3 * c + 2];
  }
  if (aligned) {
    return {
      positions: Float32Array.from(v),
      normals: Float32Array.from(vn),
      uvs: Float32Array.from(vt),
      indices: Uint32Array.from({ length: corners }, (_, c) => faces[3 * c]!),
    };
  }
  const ids = new Map<string, number>();
  const positions: number[] = [];
  const normals: number[] = [];
  const uvs: number[] = [];
  const indices = new Uint32Array(corners);
  for (let c = 0; c < corners; c++) {
    const [a, b, n] = [faces[3 * c]!, faces[3 * c + 1]!, faces[3 * c + 2]!];
    const key = `${a}/${b}/${n}`;
    let id = ids.get(key);
    if (id === undefined) {
      id = ids.size;
      ids.set(key, id);
      positions.push(v[3 * a]!, v[3 * a + 1]!, v[3 * a + 2]!);
      uvs.push(vt[2 * b]!, vt[2 * b + 1]!);
      normals.push(vn[3 * n]!, vn[3 * n + 1]!, vn[3 * n + 2]!);
    }
    indices[c] = id;
  }
  return {
    positions: Float32Array.from(positions),
    normals: Float32Array.from(normals),
    uvs: Float32Array.from(uvs),
    indices,
  };
}
