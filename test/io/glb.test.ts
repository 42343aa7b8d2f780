import { describe, expect, test } from 'vitest';
import { exportGLTF } from '../../src/animation/gltf-export.ts';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import { checkGLBSize, MAX_GLB_BYTES, MAX_GLTF_BYTES, readGLB, writeGLB } from '../../src/io/glb.ts';
import { HermiteJSONSyntaxError } from '../../src/io/json-read.ts';
import { HermiteSpline } from '../../src/spline.ts';
import { extrude } from '../../src/sweep/extrude.ts';
import { toGLB } from '../../src/sweep/glb-mesh.ts';
import { rng, SEED } from '../support/rng.ts';

describe('the one GLB container', () => {
  test('one size limit: MAX_GLTF_BYTES is MAX_GLB_BYTES = 2³⁰', () => {
    expect(MAX_GLTF_BYTES).toBe(MAX_GLB_BYTES);
    expect(MAX_GLB_BYTES).toBe(2 ** 30);
    expect(() => checkGLBSize(MAX_GLB_BYTES, 'GLB length')).not.toThrow();
    expect(() => checkGLBSize(MAX_GLB_BYTES + 1, 'GLB length')).toThrow(
      /^GLB length 1073741825 exceeds MAX_GLB_BYTES = 1073741824$/,
    );
  });

  test(`writeGLB pads and aligns both chunks; readGLB gives back the JSON and the BIN bytes (seed ${SEED})`, () => {
    const r = rng(SEED);
    for (let run = 0; run < 50; run++) {
      const json = { asset: { version: '2.0' }, name: 'é'.repeat(r.int(0, 9)), n: r.int(0, 1000) };
      const bin = Uint8Array.from({ length: r.int(0, 40) }, () => r.int(0, 255));
      const glb = writeGLB(json, bin);
      const view = new DataView(glb.buffer);
      expect(glb.length % 4).toBe(0);
      expect(view.getUint32(8, true)).toBe(glb.length);
      const jsonLength = view.getUint32(12, true);
      expect(jsonLength % 4).toBe(0);
      const text = new TextEncoder().encode(JSON.stringify(json));
      // The JSON chunk is padded with spaces, the BIN chunk with zeros.
      expect(Array.from(glb.subarray(20 + text.length, 20 + jsonLength)).every((b) => b === 0x20)).toBe(true);
      const back = readGLB(glb);
      expect(back.json).toEqual(json);
      if (bin.length === 0) {
        expect(glb.length).toBe(20 + jsonLength);
        expect(back.bin).toBeNull();
      } else {
        expect(back.bin!.length % 4).toBe(0);
        expect(back.bin!.subarray(0, bin.length)).toEqual(bin);
        expect(Array.from(back.bin!.subarray(bin.length)).every((b) => b === 0)).toBe(true);
      }
    }
  });

  test('the mesh and the animation exporters write the same container', () => {
    const triangle = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 0],
        [0, 1],
      ],
      { closed: true, method: 'natural' },
    );
    const track = new KeyframeTrack({ times: [0, 1], values: [0.5, 1] });
    for (const glb of [toGLB(extrude(triangle, 1)), exportGLTF(track) as Uint8Array]) {
      const { json, bin } = readGLB(glb);
      expect((json as { asset: { generator: string } }).asset.generator).toBe('hermite');
      expect(bin!.length).toBe((json as { buffers: { byteLength: number }[] }).buffers[0]!.byteLength);
    }
  });

  test('a JSON chunk that is not JSON is a HermiteJSONSyntaxError', () => {
    const glb = writeGLB({ a: 1 }, new Uint8Array(0));
    glb[20] = 0x5d; // ']'
    expect(() => readGLB(glb)).toThrow(HermiteJSONSyntaxError);
    expect(() => readGLB(glb)).toThrow(/^GLB chunk 0 \(JSON\): the input is not valid JSON/);
  });
});
