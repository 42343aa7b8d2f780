import { describe, expect, test } from 'vitest';
import { HermiteSpline } from '../../src/index.ts';
import { extrude } from '../../src/sweep/extrude.ts';
import { parseGLB, toGLB } from '../../src/sweep/glb-mesh.ts';
import type { Mesh } from '../../src/sweep/mesh.ts';
import { formatFloat32, parseOBJ, toOBJ } from '../../src/sweep/obj.ts';
import { sweep } from '../../src/sweep/sweep.ts';
import { naturalCircle } from '../support/oracles.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

const circle = naturalCircle(0.3);
const path = HermiteSpline.interpolate([
  [0, 0, 0],
  [0, 0, 2],
  [1, 1, 4],
]);
const tube: Mesh = sweep(circle, path, { samples: 12, profileSamples: 10, caps: true });

const triangle: Mesh = {
  positions: Float32Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0),
  normals: Float32Array.of(0, 0, 1, 0, 0, 1, 0, 0, 1),
  uvs: Float32Array.of(0, 0, 1, 0, 0, 1),
  indices: Uint32Array.of(0, 1, 2),
};

function expectSameMesh(a: Mesh, b: Mesh): void {
  for (const key of ['positions', 'normals', 'uvs', 'indices'] as const) {
    expect(Array.from(a[key]), key).toEqual(Array.from(b[key]));
  }
}

describe('OBJ', () => {
  test('toOBJ writes v, vt, vn and 1-based v/vt/vn triangles', () => {
    const text = toOBJ(triangle);
    expect(text).toBe(
      '# hermite mesh: 3 vertices, 1 triangles\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n' +
        'vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1/1/1 2/2/2 3/3/3\n',
    );
  });

  test('parseOBJ(toOBJ(mesh)) returns the mesh exactly (shortest float32 decimals)', () => {
    expectSameMesh(parseOBJ(toOBJ(tube)), tube);
    expectSameMesh(parseOBJ(toOBJ(triangle)), triangle);
  });

  test('formatFloat32 round-trips every float32 (random bit patterns)', () => {
    const r = rng(SEED);
    withSeed(SEED, () => {
      const bits = new Uint32Array(1);
      const f = new Float32Array(bits.buffer);
      for (let k = 0; k < 20000; k++) {
        bits[0] = Math.floor(r.next() * 2 ** 32);
        if (!Number.isFinite(f[0]!)) continue;
        const x = f[0]!;
        expect(Math.fround(Number(formatFloat32(x)))).toBe(x);
      }
      expect(formatFloat32(Math.fround(0.1))).toBe('0.1');
    });
  });

  test('parseOBJ reads independent v/vt/vn indices (one vertex per distinct triple) and negative indices', () => {
    const text = [
      '# a quad as two triangles, shared uv and normal',
      'o quad',
      'v 0 0 0',
      'v 1 0 0',
      'v 1 1 0 1',
      'v 0 1 0',
      'vt 0.5 0.5',
      'vn 0 0 1',
      's off',
      'f 1/1/1 2/1/1 3/1/1',
      'f -4/-1/-1 -2/1/1 -1/1/1',
    ].join('\r\n');
    const mesh = parseOBJ(text);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 2, 3]);
    expect(Array.from(mesh.positions)).toEqual([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
    expect(Array.from(mesh.uvs)).toEqual([0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]);
  });

  test('parseOBJ is strict: errors name the line and the statement', () => {
    const base = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n';
    expect(() => parseOBJ(`${base}f 1/1/1 2/1/1 3/1/1 1/1/1\n`)).toThrow(/line 6: a face must have 3 vertices/);
    expect(() => parseOBJ(`${base}f 1//1 2//1 3//1\n`)).toThrow(/line 6: face vertex '1\/\/1' must be v\/vt\/vn/);
    expect(() => parseOBJ(`${base}f 1/1/1 2/1/1 4/1/1\n`)).toThrow(/line 6: v index 4 is out of range \(3 defined/);
    expect(() => parseOBJ(`${base}f 1/2/1 2/1/1 3/1/1\n`)).toThrow(/line 6: vt index 2 is out of range/);
    expect(() => parseOBJ('v 0 0 zero\n')).toThrow(/line 1: 'zero' is not a finite number/);
    expect(() => parseOBJ('v 0 0 1e999\n')).toThrow(/line 1: '1e999' is not a finite number/);
    expect(() => parseOBJ('v 0 0\n')).toThrow(/line 1: 'v' needs 3 to 4 numbers, got 2/);
    expect(() => parseOBJ('v 0 0 0 2\n')).toThrow(/vertex weight w must be 1/);
    expect(() => parseOBJ('curv 0 1 1 2\n')).toThrow(/line 1: unknown statement 'curv'/);
    expect(() => parseOBJ(1 as unknown as string)).toThrow(TypeError);
    expect(() => toOBJ({ ...triangle, indices: Uint32Array.of(0, 1, 3) })).toThrow(
      /mesh.indices\[2\] = 3 is out of range/,
    );
    expect(() => toOBJ({ ...triangle, uvs: new Float32Array(4) })).toThrow(/mesh.uvs must hold 6 numbers/);
  });
});

describe('GLB', () => {
  test('parseGLB(toGLB(mesh)): positions, normals and indices exact; uvs within 2⁻²³ (the v flip)', () => {
    const back = parseGLB(toGLB(tube));
    expect(Array.from(back.positions)).toEqual(Array.from(tube.positions));
    expect(Array.from(back.normals)).toEqual(Array.from(tube.normals));
    expect(Array.from(back.indices)).toEqual(Array.from(tube.indices));
    // v is stored as fround(1 − v) and read as fround(1 − w): two roundings of values in [0, 1], ≤ 2⁻²⁴ each.
    for (let i = 0; i < tube.uvs.length; i++)
      expect(Math.abs(back.uvs[i]! - tube.uvs[i]!)).toBeLessThanOrEqual(2 ** -23);
    const cube = extrude(
      new HermiteSpline({
        points: [
          [0, 0],
          [1, 0],
          [0, 1],
        ],
        tangents: [
          [0, 0],
          [0, 0],
          [0, 0],
        ],
        closed: true,
      }),
      1,
    );
    expect(Array.from(parseGLB(toGLB(cube).buffer as ArrayBuffer).positions)).toEqual(Array.from(cube.positions));
  });

  test('the file follows glTF 2.0: header, aligned chunks, one primitive with POSITION min/max, UNSIGNED_INT indices', () => {
    const bytes = toGLB(tube);
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    expect(new TextDecoder().decode(bytes.subarray(0, 4))).toBe('glTF');
    expect(view.getUint32(4, true)).toBe(2);
    expect(view.getUint32(8, true)).toBe(bytes.length);
    const jsonLength = view.getUint32(12, true);
    expect(jsonLength % 4).toBe(0);
    expect(new TextDecoder().decode(bytes.subarray(16, 20))).toBe('JSON');
    const gltf = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
    const binHeader = 20 + jsonLength;
    expect(view.getUint32(binHeader + 4, true)).toBe(0x004e4942);
    expect((binHeader + 8) % 4).toBe(0);
    expect(gltf.asset.version).toBe('2.0');
    const primitive = gltf.meshes[0].primitives[0];
    expect(primitive.mode).toBe(4);
    const position = gltf.accessors[primitive.attributes.POSITION];
    expect(position).toMatchObject({ componentType: 5126, type: 'VEC3', count: tube.positions.length / 3 });
    const min = [0, 1, 2].map((k) => Math.min(...tube.positions.filter((_, i) => i % 3 === k)));
    const max = [0, 1, 2].map((k) => Math.max(...tube.positions.filter((_, i) => i % 3 === k)));
    expect(position.min).toEqual(min);
    expect(position.max).toEqual(max);
    expect(gltf.accessors[primitive.attributes.NORMAL]).toMatchObject({ componentType: 5126, type: 'VEC3' });
    expect(gltf.accessors[primitive.attributes.TEXCOORD_0]).toMatchObject({ componentType: 5126, type: 'VEC2' });
    expect(gltf.accessors[primitive.indices]).toMatchObject({ componentType: 5125, type: 'SCALAR' });
    for (const bv of gltf.bufferViews) expect(bv.byteOffset % 4).toBe(0);
    expect(gltf.bufferViews[3].target).toBe(34963);
  });

  test('parseGLB is strict: errors name the byte or the JSON path', () => {
    const good = toGLB(triangle);
    const corrupt = (f: (b: Uint8Array, v: DataView) => void) => {
      const b = good.slice();
      f(b, new DataView(b.buffer));
      return b;
    };
    expect(() => parseGLB(corrupt((b) => b.set([0x67, 0x6c, 0x54, 0x47], 0)))).toThrow(
      /GLB magic is 0x47546c67, expected 0x46546c67/,
    );
    expect(() => parseGLB(corrupt((_, v) => v.setUint32(4, 1, true)))).toThrow(
      /GLB version 1 is not supported; expected 2/,
    );
    expect(() => parseGLB(good.subarray(0, good.length - 4))).toThrow(
      /GLB header length is \d+ bytes but \d+ bytes were given \(the file is truncated\)/,
    );
    expect(() => parseGLB(new Uint8Array(8))).toThrow(/too short/);
    // Rewrite the JSON (same length, padded) to break one field at a time.
    const jsonLength = new DataView(good.buffer).getUint32(12, true);
    const json = JSON.parse(new TextDecoder().decode(good.subarray(20, 20 + jsonLength)));
    const bin = good.subarray(20 + jsonLength);
    const withJson = (edit: (g: Record<string, unknown>) => void) => {
      const g = structuredClone(json);
      edit(g);
      const text = new TextEncoder().encode(JSON.stringify(g));
      const padded = Math.ceil(text.length / 4) * 4;
      const b = new Uint8Array(20 + padded + bin.length);
      const v = new DataView(b.buffer);
      b.set(good.subarray(0, 20));
      v.setUint32(8, b.length, true);
      v.setUint32(12, padded, true);
      b.fill(0x20, 20, 20 + padded);
      b.set(text, 20);
      b.set(bin, 20 + padded);
      return b;
    };
    expect(() => parseGLB(withJson(() => {}))).not.toThrow();
    expect(() => parseGLB(withJson((g) => ((g.accessors as { count: number }[])[0]!.count = 99)))).toThrow(
      /^accessors\[0\]: count 99 × stride 12 from byteOffset 0 needs 1188 bytes, but bufferViews\[0\]\.byteLength is 36$/,
    );
    expect(() => parseGLB(withJson((g) => ((g.accessors as { type: string }[])[1]!.type = 'VEC4')))).toThrow(
      /^accessors\[1\]\.type must be "VEC3" for meshes\[0\]\.primitives\[0\]\.attributes\.NORMAL, got "VEC4"$/,
    );
    expect(() => parseGLB(withJson((g) => ((g.buffers as { uri?: string }[])[0]!.uri = 'x.bin')))).toThrow(/external/);
    expect(() => parseGLB(withJson((g) => ((g.asset as { version: string }).version = '1.0')))).toThrow(
      /asset.version/,
    );
    expect(() => parseGLB(withJson((g) => (g.meshes = [])))).toThrow(/^meshes must hold exactly 1 mesh, got 0$/);
    // An index out of range, in the BIN chunk.
    const bad = corrupt((b, v) => {
      const bin = 20 + jsonLength + 8;
      const indexOffset = bin + 3 * 12 + 3 * 12 + 3 * 8;
      v.setUint32(indexOffset + 8, 7, true);
      expect(b.length).toBeGreaterThan(indexOffset);
    });
    expect(() => parseGLB(bad)).toThrow(
      /^meshes\[0\]\.primitives\[0\]\.indices entry 2 = 7 is out of range \(3 vertices\)$/,
    );
    expect(() => parseGLB('glTF' as unknown as Uint8Array)).toThrow(TypeError);
  });
});
