import { describe, expect, test } from 'vitest';
import { KeyframeTrack } from '../../src/animation/keyframe-track.ts';
import { TANGENT_MODES } from '../../src/animation/track-options.ts';
import { randomTimes } from '../support/animation.ts';
import { assertClose, assertVectorClose } from '../support/assert.ts';
import { rng, withSeed } from '../support/rng.ts';

const seed = 0x7a11;

/** A 2-D track from (0, 0) to (1, 1): valueScalar is for 1-D tracks only. */
const planarTrack = () =>
  new KeyframeTrack({
    times: [0, 1],
    values: [
      [0, 0],
      [1, 1],
    ],
  });

describe('KeyframeTrack basics', () => {
  test('every key reads back its own value exactly, for every interpolation and tangent mode', () =>
    withSeed(seed, () => {
      const r = rng(seed);
      for (const mode of TANGENT_MODES.filter((m) => m !== 'free' && m !== 'broken')) {
        for (const interpolation of ['hermite', 'linear', 'step'] as const) {
          const n = r.int(1, 8);
          const times = randomTimes(r, n);
          const values = r.points(n, 2, -5, 5);
          const t = new KeyframeTrack({ times, values, tangentMode: mode, interpolation });
          for (const [i, time] of times.entries()) expect(Array.from(t.value(time))).toEqual(values[i]);
        }
      }
    }));

  test('linear interpolation is the lerp and step holds the key until the next', () => {
    const t = new KeyframeTrack({
      times: [0, 2, 3],
      values: [
        [0, 10],
        [4, 0],
        [5, 5],
      ],
      interpolation: ['linear', 'step', 'hermite'],
    });
    assertVectorClose(t.value(0.5), [1, 7.5], { abs: 1e-15 });
    assertVectorClose(t.velocity(0.5), [2, -5], { abs: 1e-15 });
    assertVectorClose(t.acceleration(0.5), [0, 0], { abs: 0 });
    expect(Array.from(t.value(2.999))).toEqual([4, 0]);
    expect(Array.from(t.velocity(2.5))).toEqual([0, 0]);
    expect(Array.from(t.value(3))).toEqual([5, 5]);
  });

  test('velocity and acceleration equal central differences of value()', () =>
    withSeed(seed + 1, () => {
      // Spacings ≥ 0.3 and |x| ≤ 5 bound x‴ by ~1e4; a central difference with step e = 1e-4 errs by
      // e²·|x‴|/6 + ε·|x|/e ≈ 2e-5 (velocity) and e²·|x⁗|/12 + 4ε|x|/e² ≈ 1e-4 (acceleration, x⁗ = 0 on a cubic, so the
      // rounding term dominates); tolerances 1e-4 and 1e-3 relative to the scale, while a wrong formula is off by O(1).
      const r = rng(seed + 1);
      for (let run = 0; run < 30; run++) {
        const n = r.int(2, 7);
        const times = randomTimes(r, n, 0.3, 2);
        const mode = (['auto', 'auto-clamped', 'smooth', 'linear', 'flat', 'weighted'] as const)[run % 6]!;
        const t = new KeyframeTrack({
          times,
          values: r.points(n, 1, -5, 5).map((p) => p[0]!),
          tangentMode: mode,
          inWeights: Array.from({ length: n }, () => r.uniform(0.1, 0.9)),
          outWeights: Array.from({ length: n }, () => r.uniform(0.1, 0.9)),
        });
        for (let s = 0; s < 20; s++) {
          const k = r.int(0, n - 2);
          const x = times[k]! + (times[k + 1]! - times[k]!) * r.uniform(0.05, 0.95);
          const e = 1e-4;
          const f = (y: number) => t.value(y)[0]!;
          const v = (f(x + e) - f(x - e)) / (2 * e);
          const a = (f(x + e) - 2 * f(x) + f(x - e)) / (e * e);
          assertClose(t.velocity(x)[0]!, v, { abs: 1e-4, rel: 1e-4 }, `${mode} velocity at ${x}`);
          const av = t.velocity(x + e)[0]! - t.velocity(x - e)[0]!;
          assertClose(t.acceleration(x)[0]!, av / (2 * e), { abs: 1e-3, rel: 1e-3 }, `${mode} acceleration at ${x}`);
          if (mode !== 'weighted')
            assertClose(t.acceleration(x)[0]!, a, { abs: 2e-2, rel: 1e-3 }, `${mode} acc (2nd diff)`);
        }
      }
    }));

  test('sequential playback through the cursor equals random access, bit for bit', () =>
    withSeed(seed + 2, () => {
      const r = rng(seed + 2);
      const n = 300;
      const options = { times: randomTimes(r, n, 0.01, 0.2), values: r.points(n, 3), wrap: 'ping-pong' as const };
      const player = new KeyframeTrack(options);
      const [t0, t1] = player.domain;
      const frames = 5000;
      const sequential: number[][] = [];
      for (let f = 0; f <= frames; f++)
        sequential.push(Array.from(player.value(t0 - 3 + ((t1 - t0 + 6) * f) / frames)));
      // A fresh track per query starts from segment 0, and shuffled queries defeat the hint.
      const order = Array.from({ length: frames + 1 }, (_, i) => i).sort(() => r.next() - 0.5);
      const random = new KeyframeTrack(options);
      for (const f of order) {
        const time = t0 - 3 + ((t1 - t0 + 6) * f) / frames;
        expect(Array.from(random.value(time))).toEqual(sequential[f]);
        if (f % 97 === 0) expect(Array.from(new KeyframeTrack(options).value(time))).toEqual(sequential[f]);
      }
    }));

  test('the 1-D playback path (value, valueScalar, velocity) equals the general n-D path, bit for bit', () =>
    withSeed(seed + 3, () => {
      const r = rng(seed + 3);
      const n = 60;
      const times = randomTimes(r, n, 0.01, 0.2);
      const x = Array.from({ length: n }, () => r.uniform(-2, 2));
      const modes = ['auto', 'auto-clamped', 'smooth', 'linear', 'flat', 'weighted'] as const;
      const interps = ['hermite', 'hermite', 'linear', 'step'] as const;
      const shared = {
        times,
        tangentMode: Array.from({ length: n }, () => modes[r.int(0, modes.length - 1)]!),
        interpolation: Array.from({ length: n }, () => interps[r.int(0, interps.length - 1)]!),
        inWeights: Array.from({ length: n }, () => r.uniform(0.1, 0.9)),
        outWeights: Array.from({ length: n }, () => r.uniform(0.1, 0.9)),
      };
      for (const wrap of ['clamp', 'loop', 'ping-pong', 'linear', 'cycle-offset'] as const) {
        // A 2-D track with both coordinates equal to the 1-D one takes the general path with the same arithmetic.
        const one = new KeyframeTrack({ ...shared, values: x, wrap });
        const two = new KeyframeTrack({ ...shared, values: x.map((v) => [v, v]), wrap });
        const [t0, t1] = one.domain;
        const out = new Float64Array(1);
        const frames = 3000;
        for (let f = 0; f <= frames; f++) {
          const time = f === frames / 2 ? times[n - 1]! : t0 - 1 + ((t1 - t0 + 2) * f) / frames;
          const v = two.value(time)[0]!;
          expect(one.value(time, out)[0]).toBe(v);
          expect(one.valueScalar(time)).toBe(v);
          expect(one.velocity(time, out)[0]).toBe(two.velocity(time)[0]);
          if (f % 7 === 0) expect(one.acceleration(time)[0]).toBe(two.acceleration(time)[0]);
        }
        for (const k of [0, 1, n - 2, n - 1]) expect(one.value(times[k]!, out)[0]).toBe(x[k]);
      }
      // Inside the cached segment, the fast path validates like the general one.
      const one = new KeyframeTrack({ times: [0, 1], values: [0, 1] });
      expect(one.value(0.5, new Float64Array(1))[0]).toBe(0.5);
      expect(() => one.value(0.5, new Float64Array(0))).toThrow(TypeError);
      expect(() => one.velocity(0.5, new Float64Array(0))).toThrow(TypeError);
      expect(() => one.value(0.5, [0] as unknown as Float64Array)).toThrow(TypeError);
      expect(() => one.value('0.5' as unknown as number, new Float64Array(1))).toThrow(TypeError);
      expect(() => one.valueScalar('0.5' as unknown as number)).toThrow(TypeError);
      expect(() => planarTrack().valueScalar(0.5)).toThrow(RangeError);
    }));

  test('sample() equals value() bit for bit and includes both ends; valueScalar equals value()[0]', () => {
    const t = new KeyframeTrack({ times: [0, 1, 2.5], values: [0, 3, -1], tangentMode: 'auto', wrap: 'cycle-offset' });
    const s = t.sample(-1, 4, 11);
    expect(s.length).toBe(11);
    for (let j = 0; j < 11; j++) expect(s[j]).toBe(t.value(-1 + (j * 5) / 10)[0]);
    expect(s[10]).toBe(t.value(4)[0]);
    for (let x = -3; x < 6; x += 0.0137) expect(t.valueScalar(x)).toBe(t.value(x)[0]);
    expect(Array.from(t.sample(0.5, 2, 1))).toEqual([t.value(0.5)[0]]);
  });

  test('locate() returns the segment that starts at a key and the last one at the end', () => {
    const t = new KeyframeTrack({ times: [0, 1, 2, 3], values: [0, 1, 0, 1] });
    expect([-1, 0, 0.5, 1, 2.9999, 3, 9].map((x) => t.locate(x))).toEqual([0, 0, 0, 1, 2, 2, 2]);
  });

  test('a one-key track is constant with zero derivatives in every wrap mode', () => {
    for (const wrap of ['clamp', 'loop', 'ping-pong', 'linear', 'cycle-offset'] as const) {
      const t = new KeyframeTrack({ times: [2], values: [[1, -2]], wrap });
      for (const x of [-5, 2, 7]) {
        expect(Array.from(t.value(x))).toEqual([1, -2]);
        expect(Array.from(t.velocity(x))).toEqual([0, 0]);
      }
    }
  });
});

describe('KeyframeTrack input errors (docs/design.md §5)', () => {
  const ok = { times: [0, 1, 2], values: [0, 1, 0] };
  const cases: [string, unknown, ErrorConstructor, RegExp][] = [
    ['non-object', 5, TypeError, /options must be an object, got 5/],
    ['unknown option', { ...ok, tangentmode: 'flat' }, RangeError, /tangentmode is not a known option/],
    ['NaN value', { ...ok, values: [0, Number.NaN, 0] }, RangeError, /values\[1\] must be a finite number, got NaN/],
    [
      'string coordinate',
      { ...ok, values: [[0], ['1'], [0]] },
      TypeError,
      /values\[1\]\[0\] must be a finite number, got "1"/,
    ],
    [
      'mixed dimensions',
      { ...ok, values: [[0, 1], [1], [0, 0]] },
      RangeError,
      /values\[1\] has 1 coordinates, expected 2/,
    ],
    [
      'times not increasing',
      { ...ok, times: [0, 1, 1] },
      RangeError,
      /times\[2\] = 1 must be greater than times\[1\] = 1/,
    ],
    ['wrong time count', { ...ok, times: [0, 1] }, RangeError, /times must hold 3 values, got 2/],
    ['no keys', { times: [], values: [] }, RangeError, /values must hold at least 1 key/],
    ['tangent count', { ...ok, inTangents: [0, 0] }, RangeError, /inTangents must hold one entry per key \(3\), got 2/],
    [
      'tangent dimension',
      {
        ...ok,
        outTangents: [
          [0, 0],
          [0, 0],
          [0, 0],
        ],
      },
      RangeError,
      /outTangents\[0\] has 2 coordinates, expected 1/,
    ],
    ['unknown mode', { ...ok, tangentMode: 'bezier' }, RangeError, /tangentMode must be one of 'auto'.*got "bezier"/],
    [
      'mode per key count',
      { ...ok, tangentMode: ['auto', 'flat'] },
      RangeError,
      /tangentMode must be one value or 3 values, got 2/,
    ],
    [
      'bad interpolation',
      { ...ok, interpolation: ['linear', 'cubic', 'step'] },
      RangeError,
      /interpolation\[1\] must be one of/,
    ],
    [
      'free without tangents',
      { ...ok, tangentMode: 'free' },
      RangeError,
      /tangentMode\[0\] = 'free' needs inTangents or outTangents/,
    ],
    [
      'free with unequal tangents',
      { ...ok, inTangents: [0, 1, 0], outTangents: [0, 2, 0], tangentMode: 'free' },
      RangeError,
      /tangentMode\[1\] = 'free' needs inTangents\[1\] = outTangents\[1\]; use 'broken'/,
    ],
    [
      'broken with one side',
      { ...ok, inTangents: [0, 1, 0], tangentMode: 'broken' },
      RangeError,
      /'broken' needs both inTangents and outTangents/,
    ],
    [
      'weight out of range',
      { ...ok, tangentMode: 'weighted', outWeights: [0.2, 1.5, 0.2] },
      RangeError,
      /outWeights\[1\] must be in \[0, 1\], got 1.5/,
    ],
    ['bad wrap', { ...ok, wrap: { after: 'repeat' } }, RangeError, /wrap.after must be one of 'clamp'/],
    ['wrap typo', { ...ok, wrap: { afer: 'loop' } }, RangeError, /wrap.afer is not a known option/],
    [
      'rotation of 3-D',
      {
        ...ok,
        values: [
          [0, 0, 1],
          [0, 1, 0],
          [1, 0, 0],
        ],
        kind: 'rotation',
      },
      RangeError,
      /rotation track must be quaternions/,
    ],
    [
      'zero quaternion',
      {
        times: [0, 1],
        values: [
          [0, 0, 0, 1],
          [0, 0, 0, 0],
        ],
        kind: 'rotation',
      },
      RangeError,
      /values\[1\] is a quaternion of norm 0/,
    ],
    [
      'clamped rotation',
      {
        times: [0, 1],
        values: [
          [0, 0, 0, 1],
          [0, 0, 0, 1],
        ],
        kind: 'rotation',
        tangentMode: 'smooth',
      },
      RangeError,
      /'smooth' is not available on a rotation track/,
    ],
    ['bad kind', { ...ok, kind: 'color' }, RangeError, /kind must be one of 'vector', 'rotation'/],
  ];
  test.each(cases)('%s', (_, options, type, message) => {
    expect(() => new KeyframeTrack(options as never)).toThrow(type);
    expect(() => new KeyframeTrack(options as never)).toThrow(message);
  });

  test('evaluation rejects non-finite times and bad out vectors', () => {
    const t = new KeyframeTrack(ok);
    expect(() => t.value(Number.NaN)).toThrow(/time must be a finite number, got NaN/);
    expect(() => t.value('1' as never)).toThrow(TypeError);
    expect(() => t.valueScalar('1' as never)).toThrow(TypeError);
    expect(() => t.valueScalar(Number.POSITIVE_INFINITY)).toThrow(RangeError);
    expect(() => t.value(0, new Float32Array(1) as never)).toThrow(/out must be a Float64Array/);
    expect(() => t.sample(0, 1, 0)).toThrow(/count must be an integer ≥ 1, got 0/);
    expect(() => t.keyValue(3)).toThrow(/i must be an integer key index in \[0, 2\], got 3/);
    expect(() => planarTrack().valueScalar(0)).toThrow(/1-D track/);
  });
});
