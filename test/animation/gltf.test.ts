import { describe, expect, test } from 'vitest';
import { Clip } from '../../src/animation/clip.ts';
import { exportGLTF, type GLTFDocument } from '../../src/animation/gltf-export.ts';
import { importGLTF } from '../../src/animation/gltf-import.ts';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import { HermiteJSONRangeError, HermiteJSONSyntaxError, HermiteJSONTypeError } from '../../src/io/json-read.ts';
import { gltfCubicSpline, randomTimes } from '../support/animation.ts';
import { assertClose } from '../support/assert.ts';
import { expectJSONError } from '../support/expect-json-error.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

// biome-ignore lint/suspicious/noExplicitAny: the tests read and edit arbitrary glTF JSON.
type Json = Record<string, any>;

/** A hand-written glTF with one CUBICSPLINE translation sampler; the buffer is built here with Node's Buffer. */
function handMadeGLTF(times: number[], triplets: number[][]): Json {
  const input = Float32Array.from(times);
  const output = Float32Array.from(triplets.flat());
  const bytes = Buffer.concat([Buffer.from(input.buffer), Buffer.from(output.buffer)]);
  return {
    asset: { version: '2.0' },
    nodes: [{ name: 'box' }],
    animations: [
      {
        channels: [{ sampler: 0, target: { node: 0, path: 'translation' } }],
        samplers: [{ input: 0, output: 1, interpolation: 'CUBICSPLINE' }],
      },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count: times.length, type: 'SCALAR', min: [times[0]], max: [times.at(-1)] },
      { bufferView: 1, componentType: 5126, count: triplets.length, type: 'VEC3' },
    ],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: input.byteLength },
      { buffer: 0, byteOffset: input.byteLength, byteLength: output.byteLength },
    ],
    buffers: [{ byteLength: bytes.length, uri: `data:application/octet-stream;base64,${bytes.toString('base64')}` }],
  };
}

/** Reads float32 accessor `i` of an exported .gltf JSON with Node's Buffer (independent of the library's reader). */
function floats(doc: Json, i: number): number[] {
  const bytes = Buffer.from(doc.buffers[0].uri.split(',')[1], 'base64');
  const a = doc.accessors[i];
  const v = doc.bufferViews[a.bufferView];
  const n = a.count * { SCALAR: 1, VEC3: 3, VEC4: 4 }[a.type as 'SCALAR']!;
  return Array.from(
    new Float32Array(bytes.buffer.slice(bytes.byteOffset + v.byteOffset, bytes.byteOffset + v.byteOffset + 4 * n)),
  );
}

function sampleClip(seed: number): Clip {
  const r = rng(seed);
  const n = 6;
  const times = randomTimes(r, n, 0.1, 1, 0);
  const quats = times.map(() => {
    const q = [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)];
    return q.map((x) => x / Math.hypot(...q));
  });
  return new Clip({
    name: 'walk',
    duration: 7.5,
    tracks: {
      'hip/translation': new KeyframeTrack({
        times,
        values: r.points(n, 3, -2, 2),
        wrap: { before: 'clamp', after: 'cycle-offset' },
      }),
      'hip/rotation': new KeyframeTrack({ kind: 'rotation', times, values: quats, wrap: 'loop' }),
      'arm/scale': new KeyframeTrack({
        times: times.slice(0, 4),
        values: r.points(4, 3, 0.5, 2),
        interpolation: 'linear',
      }),
      'face/weights': new KeyframeTrack({ times, values: r.points(n, 2, 0, 1), interpolation: 'step' }),
      'arm/rotation': new KeyframeTrack({ kind: 'rotation', times, values: quats, interpolation: 'linear' }),
      'mixed/translation': new KeyframeTrack({
        times,
        values: r.points(n, 3),
        interpolation: ['hermite', 'linear', 'linear', 'hermite', 'hermite', 'hermite'],
        tangentMode: 'smooth',
      }),
    },
  });
}

describe('glTF CUBICSPLINE (Appendix C)', () => {
  test('an imported CUBICSPLINE sampler evaluates as the spec formula, at sample times', () =>
    withSeed(SEED, () => {
      const r = rng(SEED);
      const n = 7;
      const times = randomTimes(r, n, 0.05, 1.5, 0).map(Math.fround);
      const triplets = Array.from({ length: 3 * n }, () =>
        [r.uniform(-5, 5), r.uniform(-5, 5), r.uniform(-5, 5)].map(Math.fround),
      );
      const clip = importGLTF(handMadeGLTF(times, triplets));
      const track = clip.tracks.get('box/translation')!;
      const a = triplets.filter((_, i) => i % 3 === 0);
      const v = triplets.filter((_, i) => i % 3 === 1);
      const b = triplets.filter((_, i) => i % 3 === 2);
      for (let s = 0; s <= 400; s++) {
        const tc = -0.5 + ((times[n - 1]! + 1) * s) / 400;
        const expected = gltfCubicSpline(tc, times, v, a, b);
        // Same cubic, two evaluation orders (power form vs Hermite basis): a few ulps of the |t_d·b| ≤ 10 terms.
        for (let j = 0; j < 3; j++) assertClose(track.value(tc)[j]!, expected[j]!, { abs: 1e-13 }, `t = ${tc}`);
      }
    }));

  test('exportGLTF stores (in-tangent, value, out-tangent) per second; the spec formula on the file reproduces the track', () => {
    const r = rng(SEED + 1);
    const times = randomTimes(r, 8, 0.1, 1, 0.25);
    const track = new KeyframeTrack({ times, values: r.points(8, 3, -3, 3), tangentMode: 'smooth' });
    const doc = exportGLTF(track, { format: 'gltf' }) as Json;
    const sampler = doc.animations[0].samplers[0];
    expect(sampler.interpolation).toBe('CUBICSPLINE');
    expect(doc.animations[0].channels[0].target.path).toBe('translation');
    const input = floats(doc, sampler.input);
    const out = floats(doc, sampler.output);
    expect(doc.accessors[sampler.input]).toMatchObject({ count: 8, type: 'SCALAR', min: [input[0]], max: [input[7]] });
    expect(doc.accessors[sampler.output]).toMatchObject({ count: 24, type: 'VEC3', componentType: 5126 });
    const key = (e: number) => out.slice(3 * e, 3 * e + 3);
    const a = times.map((_, i) => key(3 * i));
    const v = times.map((_, i) => key(3 * i + 1));
    const b = times.map((_, i) => key(3 * i + 2));
    expect(a[0]).toEqual([0, 0, 0]);
    expect(b[7]).toEqual([0, 0, 0]);
    for (let i = 1; i < 8; i++) expect(a[i]).toEqual(Array.from(track.inTangent(i), Math.fround));
    for (let i = 0; i < 7; i++) expect(b[i]).toEqual(Array.from(track.outTangent(i), Math.fround));
    for (let s = 0; s <= 300; s++) {
      const tc = times[0]! + ((times[7]! - times[0]!) * s) / 300;
      const expected = gltfCubicSpline(tc, input, v, a, b);
      // float32 storage: relative 6e-8 on values (≤ 3), tangents (≤ ~20) and times; the cubic amplifies the time
      // error by |velocity| ≤ 20: ≤ 3·6e-8·(3 + 20) + 20·6e-8·1 ≈ 5e-6.
      for (let j = 0; j < 3; j++) assertClose(track.value(tc)[j]!, expected[j]!, { abs: 5e-6 }, `t = ${tc}`);
    }
  });
  test('CUBICSPLINE rotations from other exporters follow the spec (no hemisphere flip), and export writes them back', () => {
    // The issue 15 repro as a file: keys (0, 0, 0, 1) and (0, 0, −√½, −√½), zero tangents. The spec gives
    // normalize(½v0 + ½v1) = (0, 0, −0.9239, 0.3827) at t = ½ (a 225° turn), not the flipped 45°.
    const h = Math.fround(Math.SQRT1_2);
    const triplets = [
      [0, 0, 0, 0],
      [0, 0, 0, 1],
      [0, 0, 0, 0],
      [0, 0, 0, 0],
      [0, 0, -h, -h],
      [0, 0, 0, 0],
    ];
    const doc = handMadeGLTF([0, 1], triplets);
    doc.animations[0].channels[0].target.path = 'rotation';
    doc.accessors[1].type = 'VEC4';
    const output = Float32Array.from(triplets.flat());
    const input = Float32Array.of(0, 1);
    const bytes = Buffer.concat([Buffer.from(input.buffer), Buffer.from(output.buffer)]);
    doc.bufferViews[1].byteLength = output.byteLength;
    doc.buffers[0] = {
      byteLength: bytes.length,
      uri: `data:application/octet-stream;base64,${bytes.toString('base64')}`,
    };
    const track = importGLTF(doc).tracks.get('box/rotation')!;
    const mid = [0, 0, -h / 2, 1 / 2 - h / 2];
    const r = Math.hypot(...mid);
    // One normalization of exact halves: a few ulps; 1e-15.
    for (let j = 0; j < 4; j++) assertClose(track.value(0.5)[j]!, mid[j]! / r, { abs: 1e-15 }, `value(0.5)[${j}]`);
    // Export writes what was given: the same float32 triplets, bit for bit.
    const back = exportGLTF(importGLTF(doc), { format: 'gltf' }) as Json;
    expect(floats(back, back.animations[0].samplers[0].output)).toEqual(Array.from(output));
    // And the round trip of unflipped data evaluates identically.
    const again = importGLTF(back).tracks.get('box/rotation')!;
    for (let s = 0; s <= 20; s++) expect(Array.from(again.value(s / 20))).toEqual(Array.from(track.value(s / 20)));
  });
});

describe('glTF round trips', () => {
  test('importGLTF(exportGLTF(clip)) restores names, kinds, interpolation, wrap and duration, with float32 data', () => {
    for (const format of ['glb', 'gltf'] as const) {
      const clip = sampleClip(SEED + 2);
      const back = importGLTF(exportGLTF(clip, { format }));
      expect(back.name).toBe('walk');
      expect(back.duration).toBe(7.5);
      expect([...back.tracks.keys()].sort()).toEqual([...clip.tracks.keys()].sort());
      for (const [name, original] of clip.tracks) {
        const copy = back.tracks.get(name)!;
        expect(copy.kind).toBe(original.kind);
        expect(copy.wrap).toEqual(original.wrap);
        expect(Array.from(copy.times)).toEqual(Array.from(original.times, Math.fround));
        for (let i = 0; i < original.keyCount; i++) {
          expect(Array.from(copy.keyValue(i))).toEqual(Array.from(original.keyValue(i), Math.fround));
        }
        const interp = original.interpolation.slice(0, -1);
        const mixed = new Set(interp).size > 1;
        expect(copy.interpolation.slice(0, -1)).toEqual(mixed ? interp.map(() => 'hermite') : interp);
        if (!mixed && interp[0] === 'hermite') {
          // The used tangents: out-tangents of keys 0 … n−2 and in-tangents of keys 1 … n−1.
          for (let i = 0; i < original.keyCount - 1; i++) {
            expect(Array.from(copy.outTangent(i))).toEqual(Array.from(original.outTangent(i), Math.fround));
            expect(Array.from(copy.inTangent(i + 1))).toEqual(Array.from(original.inTangent(i + 1), Math.fround));
          }
        }
        // Evaluation agrees to float32 accuracy everywhere, including the wrapped ranges.
        const [t0, t1] = original.domain;
        for (let s = 0; s <= 300; s++) {
          const x = t0 - 1 + ((t1 - t0 + 3) * s) / 300;
          const p = original.value(x);
          const q = copy.value(x);
          for (let j = 0; j < p.length; j++) {
            // float32 rounds times by ≤ 6e-8·|t| ≤ 4e-7 s, which moves a value by |velocity| × that, plus 6e-8 relative
            // on values and tangents (·h ≤ 1 s): bound 4e-7·|v′| + 1e-7·(1 + |x| + |m|). A wrong tangent scaling would be
            // off by O(0.1). Keys are stored as given on both sides (never flipped), so rotations compare componentwise.
            const v = Math.abs(original.velocity(x)[j]!);
            assertClose(
              q[j]!,
              p[j]!,
              { abs: 4e-7 * v + 1e-7 * (1 + Math.abs(p[j]!) + v) + 1e-7 },
              `${format} ${name} at ${x}`,
            );
          }
        }
      }
    }
  });

  test('the second export is identical to the first (float32 data is a fixed point): bytes for .glb, JSON for .gltf', () => {
    const glb = exportGLTF(sampleClip(SEED + 3));
    expect(exportGLTF(importGLTF(glb))).toEqual(glb);
    const gltf = exportGLTF(sampleClip(SEED + 3), { format: 'gltf' });
    expect(exportGLTF(importGLTF(gltf), { format: 'gltf' })).toEqual(gltf);
    expect(exportGLTF(importGLTF(JSON.stringify(gltf)), { format: 'gltf' })).toEqual(gltf);
    expect(exportGLTF(importGLTF(new TextEncoder().encode(JSON.stringify(gltf))), { format: 'gltf' })).toEqual(gltf);
    expect(exportGLTF(importGLTF(glb.slice().buffer))).toEqual(glb);
  });

  test('the .glb is a valid container and the scene is minimal and consistent', () => {
    const glb = exportGLTF(sampleClip(SEED + 4));
    const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
    expect(view.getUint32(0, true)).toBe(0x46546c67);
    expect(view.getUint32(4, true)).toBe(2);
    expect(view.getUint32(8, true)).toBe(glb.length);
    const jsonLength = view.getUint32(12, true);
    expect(jsonLength % 4).toBe(0);
    expect(view.getUint32(16, true)).toBe(0x4e4f534a);
    const doc = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + jsonLength))) as GLTFDocument & Json;
    expect(doc.asset.version).toBe('2.0');
    expect(view.getUint32(20 + jsonLength + 4, true)).toBe(0x004e4942);
    const binLength = view.getUint32(20 + jsonLength, true);
    expect(doc.buffers).toEqual([{ byteLength: binLength }]);
    expect(doc.scenes[0].nodes).toEqual(doc.nodes.map((_: unknown, i: number) => i));
    for (const v of doc.bufferViews) expect(v.byteOffset + v.byteLength).toBeLessThanOrEqual(binLength);
    const face = doc.nodes.findIndex((n: Json) => n.name === 'face');
    expect(doc.meshes[doc.nodes[face].mesh].primitives[0].targets).toHaveLength(2);
    const s = doc.animations[0].samplers;
    expect(s.map((x: Json) => x.interpolation)).toEqual([
      'CUBICSPLINE',
      'CUBICSPLINE',
      'LINEAR',
      'STEP',
      'LINEAR',
      'CUBICSPLINE',
    ]);
    expect(doc.accessors[s[3].output].count).toBe(6 * 2);
  });
});

describe('glTF errors', () => {
  const good = () => exportGLTF(sampleClip(SEED + 5));
  const goodJSON = () => exportGLTF(sampleClip(SEED + 5), { format: 'gltf' }) as Json;
  const patch = (edit: (d: DataView, b: Uint8Array) => void) => {
    const b = good().slice();
    edit(new DataView(b.buffer), b);
    return b;
  };
  const withJSON = (edit: (doc: Json) => void) => {
    const doc = structuredClone(goodJSON());
    edit(doc);
    return doc;
  };
  const cases: [string, () => unknown, ErrorConstructor, RegExp][] = [
    ['truncated GLB header', () => good().subarray(0, 10), RangeError, /GLB is truncated: 10 bytes/],
    [
      'truncated GLB body',
      () => good().subarray(0, 200),
      RangeError,
      /header length is \d+ bytes but 200 bytes were given \(the file is truncated\)/,
    ],
    ['wrong magic', () => patch((d) => d.setUint32(0, 0x12345678, true)), RangeError, /GLB magic is 0x12345678/],
    ['wrong version', () => patch((d) => d.setUint32(4, 1, true)), RangeError, /GLB version 1 is not supported/],
    [
      'chunk past the end',
      () => patch((d) => d.setUint32(12, 1 << 20, true)),
      RangeError,
      /chunk 0 at byte 12 has length 1048576, past the end/,
    ],
    [
      'unaligned chunk',
      () => patch((d) => d.setUint32(12, d.getUint32(12, true) - 1, true)),
      RangeError,
      /not a multiple of 4/,
    ],
    ['first chunk not JSON', () => patch((d) => d.setUint32(16, 0x004e4942, true)), RangeError, /chunk 0 must be JSON/],
    [
      'JSON chunk not UTF-8',
      () =>
        patch((_, b) => {
          b[21] = 0xff;
        }),
      TypeError,
      /GLB chunk 0 \(JSON\) is not valid UTF-8 at byte 1/,
    ],
    ['broken JSON text', () => '{"asset": ', SyntaxError, /^glTF text: the input is not valid JSON/],
    [
      'version 1.0',
      () =>
        withJSON((d) => {
          d.asset.version = '1.0';
        }),
      RangeError,
      /asset.version must be "2.x", got "1.0"/,
    ],
    [
      'no animations',
      () =>
        withJSON((d) => {
          d.animations = [];
        }),
      RangeError,
      /glTF has no animations/,
    ],
    [
      'unknown interpolation',
      () =>
        withJSON((d) => {
          d.animations[0].samplers[1].interpolation = 'SMOOTH';
        }),
      RangeError,
      /animations\[0\].samplers\[1\].interpolation must be LINEAR, STEP or CUBICSPLINE, got "SMOOTH"/,
    ],
    [
      'wrong output count',
      () =>
        withJSON((d) => {
          d.accessors[d.animations[0].samplers[0].output].count -= 1;
        }),
      RangeError,
      /\(output of animations\[0\].samplers\[0\]\) has count 17; CUBICSPLINE with 6 keys needs 3 × 6 = 18/,
    ],
    [
      'wrong input count',
      () =>
        withJSON((d) => {
          d.accessors[d.animations[0].samplers[2].input].count = 5;
        }),
      RangeError,
      /count 5 × stride 4 from byteOffset 0 needs 20 bytes, but bufferViews\[\d+\].byteLength is 16/,
    ],
    [
      'view out of bounds',
      () =>
        withJSON((d) => {
          d.bufferViews[1].byteOffset = d.buffers[0].byteLength;
        }),
      RangeError,
      /bufferViews\[1\]: byteOffset \d+ \+ byteLength \d+ = \d+ exceeds buffers\[0\].byteLength/,
    ],
    [
      'bad sampler index',
      () =>
        withJSON((d) => {
          d.animations[0].channels[0].sampler = 99;
        }),
      RangeError,
      /channels\[0\].sampler = 99 is not an index into animations\[0\].samplers/,
    ],
    [
      'bad path',
      () =>
        withJSON((d) => {
          d.animations[0].channels[0].target.path = 'color';
        }),
      RangeError,
      /target.path must be one of translation, rotation, scale, weights, got "color"/,
    ],
    [
      'repeated target',
      () =>
        withJSON((d) => {
          d.animations[0].channels[1].target = d.animations[0].channels[0].target;
        }),
      RangeError,
      /targets node 0 translation again/,
    ],
    [
      'external buffer',
      () =>
        withJSON((d) => {
          d.buffers[0].uri = 'anim.bin';
        }),
      RangeError,
      /buffers\[0\].uri "anim.bin" is an external file: pass options.resolveURI/,
    ],
    [
      'sparse accessor',
      () =>
        withJSON((d) => {
          d.accessors[1].sparse = { count: 1 };
        }),
      RangeError,
      /accessors\[1\] is sparse/,
    ],
    [
      'weights vs morph targets',
      () =>
        withJSON((d) => {
          const m = d.meshes[0].primitives[0];
          m.targets.push(m.targets[0]);
        }),
      RangeError,
      /animates 2 weights, but nodes\[\d\]'s mesh has 3 morph targets/,
    ],
    ['not a glTF', () => 42, TypeError, /importGLTF needs a .glb/],
    [
      'bad base64',
      () =>
        withJSON((d) => {
          d.buffers[0].uri = 'data:application/octet-stream;base64,AB$D';
        }),
      RangeError,
      /non-base64 character "\$" at offset 2/,
    ],
  ];
  test.each(cases)('%s', (_, input, type, message) => {
    const value = input();
    expect(() => importGLTF(value as never)).toThrow(type);
    expect(() => importGLTF(value as never)).toThrow(message);
  });

  test('errors in the JSON are the strict reader’s: the class says which kind and `path` names the value', () => {
    const bad = (edit: (doc: Json) => void) => () => importGLTF(withJSON(edit));
    const sampler = (d: Json) => {
      d.animations[0].channels[0].sampler = 99;
    };
    expectJSONError(bad(sampler), HermiteJSONRangeError, 'animations[0].channels[0].sampler');
    const target = (d: Json) => {
      d.animations[0].channels[0].target = 'node';
    };
    expectJSONError(
      bad(target),
      HermiteJSONTypeError,
      'animations[0].channels[0].target',
      /^animations\[0\]\.channels\[0\]\.target must be an object, got "node"$/,
    );
    const syntax = expectJSONError(() => importGLTF('{"asset": {}, ]'), HermiteJSONSyntaxError, '');
    expect((syntax as HermiteJSONSyntaxError).position).toBe(14);
  });

  test('non-increasing input times are reported with the accessor and the key', () => {
    const times = [0, 1, 1, 2];
    const doc = handMadeGLTF(
      times,
      Array.from({ length: 12 }, () => [0, 0, 0]),
    );
    expect(() => importGLTF(doc)).toThrow(
      /accessors\[0\] \(input of animations\[0\].samplers\[0\]\): time 2 = 1 is not greater than time 1 = 1/,
    );
  });

  test('export rejects what glTF cannot store exactly, naming the track', () => {
    const t = (o: object) =>
      new KeyframeTrack({
        times: [0, 1, 2],
        values: [
          [0, 0, 0],
          [1, 1, 1],
          [0, 2, 0],
        ],
        ...o,
      });
    const clip = (tracks: Record<string, KeyframeTrack>) => new Clip({ tracks });
    expect(() => exportGLTF(clip({ box: t({}) }))).toThrow(
      /tracks\["box"\]: glTF track names must be '<node>\/<path>'/,
    );
    expect(() => exportGLTF(clip({ 'box/rotation': t({}) }))).toThrow(/animates a rotation but is a 'vector' track/);
    expect(() => exportGLTF(clip({ 'box/scale': new KeyframeTrack({ times: [0], values: [1] }) }))).toThrow(
      /needs 3-D values, got 1-D/,
    );
    expect(() => exportGLTF(clip({ 'box/translation': t({ interpolation: ['step', 'hermite', 'step'] }) }))).toThrow(
      /mixes 'step'/,
    );
    expect(() => exportGLTF(clip({ 'box/translation': t({ tangentMode: 'weighted', outWeights: 0.5 }) }))).toThrow(
      /weighted with weights 0.5/,
    );
    expect(() => exportGLTF(clip({ 'box/translation': t({ times: [-1, 0, 1] }) }))).toThrow(
      /times\[0\] = -1 is negative/,
    );
    expect(() => exportGLTF(clip({ 'box/translation': t({ times: [0, 1, 1 + 1e-12] }) }))).toThrow(
      /are equal in float32/,
    );
    expect(() =>
      exportGLTF(
        clip({
          'box/translation': t({
            values: [
              [0, 0, 0],
              [1e39, 0, 0],
              [0, 0, 0],
            ],
          }),
        }),
      ),
    ).toThrow(/does not fit in float32/);
    expect(() => exportGLTF({} as never)).toThrow(TypeError);
    expect(() => exportGLTF(new Clip({ tracks: {} }))).toThrow(/the clip has no tracks/);
    expect(() => exportGLTF(t({}), { format: 'obj' as never })).toThrow(/options.format must be 'glb' or 'gltf'/);
  });
});

describe('glTF external buffers and size checks (issue 15 items 2 and 3)', () => {
  const times = [0, 0.5, 1];
  const triplets = Array.from({ length: 9 }, (_, i) => [i, -i, 0.5 * i]);
  test('a .gltf with a separate .bin reads through resolveURI, and evaluates as the embedded one', () => {
    const embedded = handMadeGLTF(times, triplets);
    const bytes = Buffer.from(embedded.buffers[0].uri.split(',')[1], 'base64');
    const external = structuredClone(embedded);
    external.buffers[0].uri = 'anim%20data.bin';
    const asked: string[] = [];
    const clip = importGLTF(external, {
      resolveURI: (uri) => {
        asked.push(uri);
        return new Uint8Array(bytes);
      },
    });
    expect(asked).toEqual(['anim%20data.bin']); // the uri as written, once
    const a = clip.tracks.get('box/translation')!;
    const b = importGLTF(embedded).tracks.get('box/translation')!;
    for (const x of [0, 0.3, 0.5, 0.9, 1]) expect(Array.from(a.value(x))).toEqual(Array.from(b.value(x)));
    // Without resolveURI the error names the URI (the importer never fetches anything).
    expect(() => importGLTF(external)).toThrow(/buffers\[0\]\.uri "anim%20data\.bin" .*resolveURI/);
    // A resolver that returns something else, or too few bytes: errors naming the URI.
    expect(() => importGLTF(external, { resolveURI: () => 'bytes' as never })).toThrow(
      /resolveURI\("anim%20data\.bin"\) must return a Uint8Array, got "bytes"/,
    );
    expect(() => importGLTF(external, { resolveURI: () => new Uint8Array(3) })).toThrow(
      /buffers\[0\]\.byteLength is \d+ but its data holds only 3 bytes/,
    );
    expect(() => importGLTF(external, { resolveURI: 5 as never })).toThrow(/options\.resolveURI must be a function/);
  });

  test('an accessor whose count exceeds its bufferView, or the documented limit, is rejected before allocation', () => {
    // The issue's file: 734 bytes of .gltf whose output accessor claims count 2^28 without a bufferView (6.4 GB of
    // doubles if allocated).
    const doc = handMadeGLTF(times, triplets);
    doc.accessors[1].count = 2 ** 28;
    delete doc.accessors[1].bufferView;
    expect(() => importGLTF(doc)).toThrow(
      /accessors\[1\]: count 268435456 × 3 components exceeds MAX_GLTF_ACCESSOR_VALUES = 33554432/,
    );
    const viewed = handMadeGLTF(times, triplets);
    viewed.accessors[1].count = 2 ** 22;
    expect(() => importGLTF(viewed)).toThrow(
      /accessors\[1\]: count 4194304 × stride 12 from byteOffset 0 needs 50331648 bytes, but bufferViews\[1\]\.byteLength is 108/,
    );
  });
});
