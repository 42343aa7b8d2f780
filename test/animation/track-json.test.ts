import { describe, expect, test } from 'vitest';
import { Clip } from '../../src/animation/clip.ts';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import { MAX_TRACK_KEYS } from '../../src/animation/track-json.ts';
import { TANGENT_MODES, type TangentMode, WRAP_MODES } from '../../src/animation/track-options.ts';
import { HermiteJSONRangeError, HermiteJSONTypeError } from '../../src/io/json-read.ts';
import { randomTimes } from '../support/animation.ts';
import { expectJSONError } from '../support/expect-json-error.ts';
import { rng, SEED, withSeed } from '../support/rng.ts';

const viaJSON = (t: KeyframeTrack) => KeyframeTrack.fromJSON(JSON.parse(JSON.stringify(t.toJSON())));

function randomTrack(r: ReturnType<typeof rng>): KeyframeTrack {
  const n = r.int(1, 9);
  const d = r.int(1, 3);
  const times = randomTimes(r, n);
  const values = r.points(n, d, -100, 100);
  const modes = times.map(() => TANGENT_MODES[r.int(0, TANGENT_MODES.length - 1)]!) as TangentMode[];
  const inTangents = r.points(n, d, -9, 9);
  const outTangents = modes.map((m, i) => (m === 'broken' ? r.points(1, d, -9, 9)[0]! : inTangents[i]!));
  return new KeyframeTrack({
    times,
    values: d === 1 ? values.map((v) => v[0]!) : values,
    inTangents: d === 1 ? inTangents.map((v) => v[0]!) : inTangents,
    outTangents: d === 1 ? outTangents.map((v) => v[0]!) : outTangents,
    tangentMode: modes,
    interpolation: times.map(() => (['hermite', 'linear', 'step'] as const)[r.int(0, 2)]!),
    inWeights: times.map(() => r.next()),
    outWeights: times.map(() => r.next()),
    wrap: { before: WRAP_MODES[r.int(0, 4)]!, after: WRAP_MODES[r.int(0, 4)]! },
  });
}

describe('KeyframeTrack JSON', () => {
  test('fromJSON(toJSON()) through JSON text evaluates bit for bit like the original', () =>
    withSeed(SEED, () => {
      const r = rng(SEED);
      for (let run = 0; run < 100; run++) {
        const t =
          run % 10 === 9
            ? new KeyframeTrack({
                kind: 'rotation',
                times: [0, 1, 2.5],
                values: r.points(3, 4).map((q) => q.map((x) => x / Math.hypot(...q))),
                wrap: 'loop',
              })
            : randomTrack(r);
        const copy = viaJSON(t);
        expect(copy.toJSON()).toEqual(t.toJSON());
        const [t0, t1] = t.domain;
        for (let s = 0; s <= 100; s++) {
          const x = t0 - 2 + ((t1 - t0 + 4) * s) / 100;
          expect(Array.from(copy.value(x))).toEqual(Array.from(t.value(x)));
          expect(Array.from(copy.velocity(x))).toEqual(Array.from(t.velocity(x)));
          expect(Array.from(copy.acceleration(x))).toEqual(Array.from(t.acceleration(x)));
        }
      }
    }));

  test('the JSON form is compact: one mode or interpolation is written once, 1-D values as numbers', () => {
    const json = new KeyframeTrack({ times: [0, 1], values: [2, 3], tangentMode: 'flat' }).toJSON();
    expect(json).toEqual({
      format: 'hermite-keyframe-track',
      version: 1,
      kind: 'vector',
      times: [0, 1],
      values: [2, 3],
      inTangents: [0, 0],
      outTangents: [0, 0],
      interpolation: 'hermite',
      tangentMode: 'flat',
      wrap: { before: 'clamp', after: 'clamp' },
    });
  });

  const base = () =>
    JSON.parse(
      JSON.stringify(
        new KeyframeTrack({
          times: [0, 1, 2],
          values: [
            [0, 1],
            [1, 0],
            [2, 2],
          ],
        }).toJSON(),
      ),
    );
  // biome-ignore lint/suspicious/noExplicitAny: the cases edit arbitrary JSON.
  const cases: [string, (j: any) => unknown, ErrorConstructor, RegExp][] = [
    ['not an object', () => 'x', TypeError, /track must be a keyframe-track JSON object, got "x"/],
    ['unknown key', (j) => ({ ...j, extra: 1 }), RangeError, /track.extra is not a known option/],
    [
      'other format',
      (j) => ({ ...j, format: 'hermite-spline' }),
      RangeError,
      /track.format must be "hermite-keyframe-track"/,
    ],
    ['newer version', (j) => ({ ...j, version: 2 }), RangeError, /track.version must be an integer in \[1, 1\], got 2/],
    [
      'bad value',
      (j) => ({
        ...j,
        values: [
          [0, 1],
          [1, null],
          [2, 2],
        ],
      }),
      TypeError,
      /track.values\[1\]\[1\] must be a finite number, got null/,
    ],
    [
      'bad time',
      (j) => ({ ...j, times: [0, 2, 1] }),
      RangeError,
      /track.times\[2\] = 1 must be greater than times\[1\] = 2/,
    ],
    [
      'bad wrap',
      (j) => ({ ...j, wrap: { before: 'clamp', after: 'bounce' } }),
      RangeError,
      /track.wrap.after must be one of/,
    ],
    ['too many keys', (j) => ({ ...j, times: { length: MAX_TRACK_KEYS + 1 } }), RangeError, /more than MAX_TRACK_KEYS/],
  ];
  test.each(cases)('fromJSON rejects %s with the JSON path', (_, edit, type, message) => {
    const json = edit(base());
    expect(() => KeyframeTrack.fromJSON(json)).toThrow(type);
    expect(() => KeyframeTrack.fromJSON(json)).toThrow(message);
  });

  test('envelope errors are the strict JSON reader’s, with the path from the form’s name', () => {
    expectJSONError(() => KeyframeTrack.fromJSON({ ...base(), version: 2 }), HermiteJSONRangeError, 'track.version');
    expectJSONError(
      () => KeyframeTrack.fromJSON(JSON.parse('{"__proto__": 1}')),
      HermiteJSONRangeError,
      'track.__proto__',
    );
    const clip = { format: 'hermite-clip', version: 1, name: '', duration: 1, tracks: [{ name: 'x', track: [] }] };
    expectJSONError(() => Clip.fromJSON(clip), HermiteJSONTypeError, 'clip.tracks[0].track');
    expectJSONError(
      () => Clip.fromJSON({ ...clip, tracks: [{ name: 3 }] }),
      HermiteJSONTypeError,
      'clip.tracks[0].name',
    );
    expectJSONError(() => Clip.fromJSON({ ...clip, version: 2 }), HermiteJSONRangeError, 'clip.version');
  });
});

describe('Clip', () => {
  test('JSON round trip keeps names, order, duration and every track exactly', () => {
    const r = rng(SEED + 1);
    const clip = new Clip({
      name: 'idle',
      tracks: [
        ['b/translation', randomTrack(r)],
        ['a/weights', randomTrack(r)],
      ],
      duration: 3,
    });
    const copy = Clip.fromJSON(JSON.parse(JSON.stringify(clip)));
    expect([...copy.tracks.keys()]).toEqual(['b/translation', 'a/weights']);
    expect(copy.toJSON()).toEqual(clip.toJSON());
    expect(copy.duration).toBe(3);
  });

  test('evaluate() gives every track at a time and reuses the output vectors', () => {
    const a = new KeyframeTrack({
      times: [0, 1],
      values: [
        [0, 0, 0],
        [1, 2, 3],
      ],
      interpolation: 'linear',
    });
    const clip = new Clip({ tracks: new Map([['n/translation', a]]) });
    expect(clip.duration).toBe(1);
    const frame = clip.evaluate(0.5);
    const v = frame.get('n/translation')!;
    expect(Array.from(v)).toEqual([0.5, 1, 1.5]);
    clip.evaluate(1, frame);
    expect(frame.get('n/translation')).toBe(v);
    expect(Array.from(v)).toEqual([1, 2, 3]);
  });

  test('rejects bad tracks and durations, naming them', () => {
    const t = new KeyframeTrack({ times: [0], values: [0] });
    expect(() => new Clip({ tracks: { a: {} as never } })).toThrow(/tracks\["a"\] must be a KeyframeTrack/);
    expect(
      () =>
        new Clip({
          tracks: [
            ['a', t],
            ['a', t],
          ],
        }),
    ).toThrow(/tracks\["a"\] is given twice/);
    expect(() => new Clip({ tracks: { '': t } })).toThrow(/must not be empty/);
    expect(() => new Clip({ tracks: {}, duration: -1 })).toThrow(/duration must be ≥ 0, got -1/);
    expect(() =>
      Clip.fromJSON({
        format: 'hermite-clip',
        version: 1,
        name: '',
        duration: 1,
        tracks: [{ name: 'x', track: { format: 'nope' } }],
      }),
    ).toThrow(/clip.tracks\[0\].track.format must be "hermite-keyframe-track"/);
  });
});
