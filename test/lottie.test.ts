import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { Clip } from '../src/animation/clip.ts';
import { KeyframeTrack } from '../src/animation/keyframe-track.ts';
import { HermitePath } from '../src/hermite-path.ts';
import { fromLottie, LOTTIE_LIMITS, lottieLayerTransform, toLottie } from '../src/lottie.ts';
import { cssCubicBezier, randomTimes } from './support/animation.ts';
import { rng, SEED, withSeed } from './support/rng.ts';

// biome-ignore lint/suspicious/noExplicitAny: the tests build and edit arbitrary Lottie JSON.
type Json = any;

/** A one-layer Lottie document whose layer has the transform `ks`. */
function doc(ks: Json, extra: Json = {}): Json {
  return {
    v: '5.7.0',
    fr: 30,
    ip: 0,
    op: 60,
    w: 200,
    h: 100,
    layers: [{ ty: 4, nm: 'box', ind: 1, ip: 0, op: 60, st: 0, sr: 1, ks, shapes: [], ...extra }],
  };
}

const key = (t: number, s: number[], o?: [number, number], i?: [number, number]) => ({
  t,
  s,
  ...(o ? { o: { x: [o[0]], y: [o[1]] } } : {}),
  ...(i ? { i: { x: [i[0]], y: [i[1]] } } : {}),
});

describe('fromLottie: temporal easing is a weighted segment, exactly', () => {
  test('an eased 1-D key pair plays s₀ + Δv·cubic-bezier(o.x, o.y, i.x, i.y)(x), against an independent solver', () =>
    withSeed(SEED, () => {
      const r = rng(SEED);
      for (let run = 0; run < 40; run++) {
        const o: [number, number] = [r.uniform(0.01, 1), r.uniform(-1, 2)];
        const i: [number, number] = [r.uniform(0, 0.99), r.uniform(-1, 2)];
        const s0 = r.uniform(-100, 100);
        const s1 = r.uniform(-100, 100);
        const t1 = r.int(1, 90);
        const lottie = fromLottie(doc({ r: { a: 1, k: [key(0, [s0], o, i), key(t1, [s1])] } }));
        const track = lottie.clip.tracks.get('box/rotation')!;
        for (let c = 0; c <= 20; c++) {
          const x = c / 20;
          const want = s0 + (s1 - s0) * cssCubicBezier(o[0], o[1], i[0], i[1], x);
          // Both solve X(u) = x to about 2⁻⁵² in u; |Y′| ≤ 3·max|handle| ≤ 6, so the value agrees to ~1e-14·|Δv|.
          expect(Math.abs(track.valueScalar((x * t1) / 30) - want)).toBeLessThanOrEqual(
            1e-12 * (1 + Math.abs(s1 - s0)),
          );
        }
      }
    }));

  test('hold keys are step segments; equal keys are constant; the frame rate converts frames to seconds', () => {
    const lottie = fromLottie(
      doc({
        o: {
          a: 1,
          k: [
            { t: 0, s: [20], h: 1 },
            key(15, [80], [0.3, 0], [0.7, 1]),
            key(30, [80], [0.1, 0.9], [0.2, 0.1]),
            key(45, [0]),
          ],
        },
      }),
    );
    const track = lottie.clip.tracks.get('box/opacity')!;
    expect(track.valueScalar(0.25)).toBe(20);
    expect(track.valueScalar(0.5 - 1e-9)).toBe(20);
    expect(track.valueScalar(0.5)).toBe(80);
    // Δv = 0 between frames 15 and 30: constant whatever the handles, as lottie-web plays it.
    for (const t of [0.55, 0.75, 0.99]) expect(track.valueScalar(t)).toBe(80);
    expect(track.valueScalar(1.5)).toBe(0);
    expect(track.domain).toEqual([0, 1.5]);
  });

  test('dimensions with different time handles get one track each; equal ones share one', () => {
    const shared = fromLottie(
      doc({
        s: {
          a: 1,
          k: [
            { t: 0, s: [100, 50, 100], o: { x: [0.2, 0.2, 0.2], y: [0, 0.5, 0] }, i: { x: [0.8], y: [1] } },
            key(30, [200, 100, 100]),
          ],
        },
      }),
    );
    expect(shared.tracks.map((t) => t.name)).toEqual(['box/scale']);
    const split = fromLottie(
      doc({
        s: {
          a: 1,
          k: [
            { t: 0, s: [100, 50, 100], o: { x: [0.2, 0.6, 0.2], y: [0, 0.5, 0] }, i: { x: [0.8], y: [1] } },
            key(30, [200, 100, 100]),
          ],
        },
      }),
    );
    expect(split.tracks.map((t) => t.name)).toEqual(['box/scale.x', 'box/scale.y', 'box/scale.z']);
    const y = split.clip.tracks.get('box/scale.y')!;
    expect(Math.abs(y.valueScalar(0.5) - (50 + 50 * cssCubicBezier(0.6, 0.5, 0.8, 1, 0.5)))).toBeLessThan(1e-12);
  });

  test('separated position dimensions are position.x and position.y', () => {
    const lottie = fromLottie(
      doc({ p: { s: true, x: { a: 1, k: [key(0, [10], [0.5, 0], [0.5, 1]), key(30, [110])] }, y: { a: 0, k: 40 } } }),
    );
    expect(lottie.clip.tracks.get('box/position.x')!.valueScalar(0.5)).toBeCloseTo(60, 12);
    expect(lottie.clip.tracks.get('box/position.y')!.valueScalar(0.5)).toBe(40);
    expect(lottieLayerTransform(lottie, 0, 1)).toEqual([1, 0, 0, 1, 110, 40]);
  });
});

describe('fromLottie: spatial paths are sampled to the tolerance', () => {
  test('a curved spatial segment is within the tolerance of B(s⁻¹(e(x)·L)) computed by an independent polyline', () => {
    const s0 = [0, 0, 0];
    const s1 = [300, 0, 0];
    const to = [100, 150, 0];
    const ti = [-100, 150, 0];
    const lottie = fromLottie(doc({ p: { a: 1, k: [{ ...key(0, s0, [0.4, 0], [0.6, 1]), to, ti }, key(60, s1)] } }), {
      tolerance: 1e-3,
    });
    const info = lottie.tracks.find((t) => t.name === 'box/position')!;
    expect(info.exact).toBe(false);
    expect(info.worstError).toBeLessThanOrEqual(1e-3);
    // Independent truth: the Bézier flattened to 200,000 chords (chord error ≤ L·κ·Δ²/8 ≈ 1e-7 px here), walked by length.
    const bez = (u: number) => {
      const a = (1 - u) ** 3;
      const b = 3 * (1 - u) ** 2 * u;
      const c = 3 * (1 - u) * u * u;
      const d = u ** 3;
      return [0, 1].map((j) => a * s0[j]! + b * (s0[j]! + to[j]!) + c * (s1[j]! + ti[j]!) + d * s1[j]!);
    };
    const n = 200_000;
    const pts = Array.from({ length: n + 1 }, (_, k) => bez(k / n));
    const cum = [0];
    for (let k = 1; k <= n; k++)
      cum.push(cum[k - 1]! + Math.hypot(pts[k]![0]! - pts[k - 1]![0]!, pts[k]![1]! - pts[k - 1]![1]!));
    const L = cum[n]!;
    const track = lottie.clip.tracks.get('box/position')!;
    let k = 0;
    for (let c = 1; c < 50; c++) {
      const x = c / 50;
      const target = cssCubicBezier(0.4, 0, 0.6, 1, x) * L;
      while (cum[k + 1]! < target) k++;
      const f = (target - cum[k]!) / (cum[k + 1]! - cum[k]!);
      const want = [0, 1].map((j) => pts[k]![j]! + f * (pts[k + 1]![j]! - pts[k]![j]!));
      const got = track.value(x * 2);
      // 1e-3 sampling tolerance + the polyline truth's 1e-7 + the check-point gap (between checks; 2× margin).
      expect(Math.hypot(got[0]! - want[0]!, got[1]! - want[1]!)).toBeLessThanOrEqual(2e-3);
    }
  });

  test('zero spatial handles are not spatial: the eased straight motion is exact', () => {
    const lottie = fromLottie(
      doc({
        p: {
          a: 1,
          k: [{ ...key(0, [0, 0, 0], [0.3, 0], [0.7, 1]), to: [0, 0, 0], ti: [0, 0, 0] }, key(30, [90, 30, 0])],
        },
      }),
    );
    expect(lottie.tracks[0]!.exact).toBe(true);
    const p = lottie.clip.tracks.get('box/position')!.value(0.5);
    const e = cssCubicBezier(0.3, 0, 0.7, 1, 0.5);
    expect(Math.abs(p[0]! - 90 * e)).toBeLessThan(1e-12);
    expect(Math.abs(p[1]! - 30 * e)).toBeLessThan(1e-12);
  });
});

describe('fromLottie: shapes', () => {
  const shapeLayer = (shapes: Json) => doc({}, { shapes });
  test('a path is the Hermite spline of its Bézier segments, with the group transform and the fill rule', () => {
    const sh = {
      ty: 'sh',
      ks: {
        a: 0,
        k: {
          c: true,
          v: [
            [0, 0],
            [100, 0],
            [50, 80],
          ],
          i: [
            [0, -10],
            [-20, 0],
            [10, 10],
          ],
          o: [
            [20, 0],
            [0, 30],
            [-10, -10],
          ],
        },
      },
    };
    const lottie = fromLottie(
      shapeLayer([
        {
          ty: 'gr',
          nm: 'tri',
          it: [
            sh,
            { ty: 'fl', r: 2 },
            {
              ty: 'tr',
              p: { a: 0, k: [10, 20] },
              a: { a: 0, k: [0, 0] },
              s: { a: 0, k: [100, 100] },
              r: { a: 0, k: 0 },
            },
          ],
        },
      ]),
    );
    const path = lottie.paths[0]!;
    expect(path.fillRule).toBe('evenodd');
    expect(lottie.shapes[0]!.name).toBe('box/tri');
    const spline = path.subpaths[0]!;
    expect(spline.closed).toBe(true);
    // Segment 0: (v0, v0 + o0, v1 + i1, v1) translated by (10, 20); 3·o/3 rounds by at most 1 ulp.
    expect(Array.from(spline.segmentBezier(0))).toEqual(
      [10, 20, 30, 20, 90, 20, 110, 20].map((x) => expect.closeTo(x, 12)),
    );
    expect(Array.from(spline.segmentBezier(2))).toEqual(
      [60, 100, 50, 90, 10, 10, 10, 20].map((x) => expect.closeTo(x, 12)),
    );
  });

  test('an animated path interpolates every vertex with the first dimension’s easing', () => {
    const a = {
      c: false,
      v: [
        [0, 0],
        [10, 0],
      ],
      i: [
        [0, 0],
        [0, 0],
      ],
      o: [
        [0, 0],
        [0, 0],
      ],
    };
    const b = {
      c: false,
      v: [
        [0, 10],
        [20, 0],
      ],
      i: [
        [0, 0],
        [-5, 5],
      ],
      o: [
        [5, 5],
        [0, 0],
      ],
    };
    const lottie = fromLottie(
      shapeLayer([
        {
          ty: 'sh',
          ks: {
            a: 1,
            k: [
              { t: 0, s: [a], o: { x: [0.2], y: [0] }, i: { x: [0.8], y: [1] } },
              { t: 30, s: [b] },
            ],
          },
        },
      ]),
    );
    const shape = lottie.shapes[0]!;
    const e = cssCubicBezier(0.2, 0, 0.8, 1, 0.5);
    const mid = shape.at(0.5).subpaths[0]!;
    expect(mid.point(0)[1]).toBeCloseTo(10 * e, 12);
    expect(mid.point(1)[0]).toBeCloseTo(10 + 10 * e, 12);
    expect(shape.at(1).subpaths[0]!.segmentBezier(0)[2]).toBeCloseTo(5, 12);
  });

  test('an ellipse is lottie-web’s four cubics (handle 0.5519)', () => {
    const lottie = fromLottie(shapeLayer([{ ty: 'el', p: { a: 0, k: [50, 50] }, s: { a: 0, k: [40, 20] } }]));
    const s = lottie.paths[0]!.subpaths[0]!;
    expect(s.segmentCount).toBe(4);
    expect(Array.from(s.segmentBezier(0))).toEqual(
      [50, 40, 50 + 20 * 0.5519, 40, 70, 50 - 10 * 0.5519, 70, 50].map((x) => expect.closeTo(x, 12)),
    );
  });
});

describe('fromLottie: real files and what is skipped', () => {
  for (const file of ['starfish', 'lights', 'ripple', 'adrock']) {
    test(`${file}.json (lottie-web's test animations) reads, with every unread part listed`, () => {
      const lottie = fromLottie(readFileSync(`test/fixtures/lottie/${file}.json`, 'utf8'));
      expect(lottie.clip.tracks.size).toBeGreaterThan(0);
      expect(lottie.layers.length).toBeGreaterThan(0);
      for (const t of lottie.tracks) expect(Number.isFinite(t.worstError)).toBe(true);
      for (const s of lottie.skipped) expect(s.path).toMatch(/^(layers|assets|markers|fonts|chars)/);
      if (file === 'lights' || file === 'starfish')
        expect(lottie.skipped.some((s) => s.what === 'expression')).toBe(true);
    });
  }
});

describe('toLottie writes what fromLottie reads back', () => {
  test('random Hermite, linear, step and weighted tracks round-trip within rounding', () =>
    withSeed(SEED + 1, () => {
      const r = rng(SEED + 1);
      for (let run = 0; run < 30; run++) {
        const n = r.int(2, 6);
        const times = randomTimes(r, n, 0.1, 1, 0);
        const d = [1, 2, 3][run % 3]!;
        const property = d === 1 ? 'rotation' : d === 2 ? 'position' : 'scale';
        const weighted = run % 4 === 3;
        const track = new KeyframeTrack({
          times,
          values: r.points(n, d, -50, 50),
          interpolation: Array.from(
            { length: n },
            () => (['hermite', 'hermite', 'linear', 'step'] as const)[r.int(0, 3)]!,
          ),
          ...(weighted
            ? {
                tangentMode: 'weighted',
                inTangents: r.points(n, d, -40, 40),
                outTangents: r.points(n, d, -40, 40),
                inWeights: Array.from({ length: n }, () => r.uniform(0.05, 0.9)),
                outWeights: Array.from({ length: n }, () => r.uniform(0.05, 0.9)),
              }
            : { tangentMode: 'auto' }),
        });
        const clip = new Clip({ tracks: { [`layer/${property}`]: track } });
        const lottie = toLottie(clip, { frameRate: 30, width: 100, height: 100 });
        const back = fromLottie(JSON.parse(JSON.stringify(lottie)));
        const names = property === 'position' ? ['layer/position.x', 'layer/position.y'] : [`layer/${property}`];
        for (let c = 0; c <= 60; c++) {
          const t = times[0]! + ((times[n - 1]! - times[0]!) * c) / 60;
          const want = track.value(t);
          const got =
            names.length === 1
              ? Array.from(back.clip.tracks.get(names[0]!)!.value(t))
              : names.map((m) => back.clip.tracks.get(m)!.valueScalar(t));
          // Exact up to rounding: the handle conversions and the weighted time solve (2⁻⁵² in u) on values ≤ ~100.
          for (let j = 0; j < d; j++) expect(Math.abs(got[j]! - want[j]!)).toBeLessThanOrEqual(1e-9);
        }
        const report = lottie.meta.hermite.tracks[0]!;
        expect(['exact', 'split']).toContain(report.written);
      }
    }));

  test('a bump between equal values is split into easable pieces, exactly', () => {
    const track = new KeyframeTrack({ times: [0, 1], values: [5, 5], inTangents: [-20, -20], outTangents: [20, 20] });
    const lottie = toLottie(new Clip({ tracks: { 'a/opacity': track } }), { frameRate: 24, width: 10, height: 10 });
    expect(lottie.meta.hermite.tracks[0]!.written).toBe('split');
    const back = fromLottie(lottie).clip.tracks.get('a/opacity')!;
    for (let c = 0; c <= 40; c++)
      expect(Math.abs(back.valueScalar(c / 40) - track.valueScalar(c / 40))).toBeLessThan(1e-12);
  });

  test('a weighted bump between equal values is sampled to the tolerance, and says so', () => {
    const track = new KeyframeTrack({
      times: [0, 1],
      values: [5, 5],
      inTangents: [-20, -20],
      outTangents: [20, 20],
      tangentMode: 'weighted',
      inWeights: 0.7,
      outWeights: 0.1,
    });
    const lottie = toLottie(new Clip({ tracks: { 'a/opacity': track } }), {
      frameRate: 24,
      width: 10,
      height: 10,
      tolerance: 1e-4,
    });
    const report = lottie.meta.hermite.tracks[0]!;
    expect(report.written).toBe('sampled');
    expect(report.worstError).toBeLessThanOrEqual(1e-4);
    const back = fromLottie(lottie).clip.tracks.get('a/opacity')!;
    // Between check points the Hermite pieces may stray a little further: 4× the tolerance, measured at 400 times.
    for (let c = 0; c <= 400; c++)
      expect(Math.abs(back.valueScalar(c / 400) - track.valueScalar(c / 400))).toBeLessThan(4e-4);
  });

  test('paths are written as shape layers and read back with the same Béziers and fill rule', () => {
    const path = HermitePath.fromSVGPath('M0 0 C10 20 30 20 40 0 L40 40 Z M10 10 L20 10 L20 20 Z', {
      fillRule: 'evenodd',
    });
    const lottie = toLottie({ paths: [{ layer: 'icon', path }] }, { frameRate: 30, width: 50, height: 50 });
    const back = fromLottie(lottie).paths[0]!;
    expect(back.fillRule).toBe('evenodd');
    expect(back.subpaths.length).toBe(2);
    for (const [k, s] of path.subpaths.entries()) {
      for (let i = 0; i < s.segmentCount; i++) {
        const want = Array.from(s.segmentBezier(i));
        expect(Array.from(back.subpaths[k]!.segmentBezier(i))).toEqual(want.map((x) => expect.closeTo(x, 12)));
      }
    }
  });

  test('quaternion tracks and unknown names are reported as skipped, not dropped silently', () => {
    const q = new KeyframeTrack({
      kind: 'rotation',
      times: [0, 1],
      values: [
        [0, 0, 0, 1],
        [0, 0, 1, 0],
      ],
    });
    const v = new KeyframeTrack({ times: [0, 1], values: [0, 1] });
    const lottie = toLottie(new Clip({ tracks: { 'a/rotation': q, 'a/weights': v } }), {
      frameRate: 30,
      width: 1,
      height: 1,
    });
    expect(lottie.meta.hermite.tracks.map((t: Json) => t.written)).toEqual(['skipped', 'skipped']);
  });
});

describe('bad input: a clear error, nothing changed', () => {
  const good = doc({ o: { a: 0, k: 100 } });
  const cases: [string, Json, RegExp][] = [
    ['truncated JSON', JSON.stringify(good).slice(0, 40), /not valid JSON/],
    ['an unknown version', { ...good, v: '6.0.0' }, /^v is version "6.0.0"/],
    ['Bodymovin 3', { ...good, v: '3.1.6' }, /knows Bodymovin 4.x and 5.x/],
    ['no frame rate', { ...good, fr: undefined }, /fr is required/],
    ['a zero frame rate', { ...good, fr: 0 }, /fr must be a positive frame rate/],
    [
      'keys out of order',
      doc({ r: { a: 1, k: [key(10, [0], [0.5, 0], [0.5, 1]), key(5, [1])] } }),
      /layers\[0\]\.ks\.r\.k\[1\]\.t must be after/,
    ],
    [
      'a time handle outside [0, 1]',
      doc({ r: { a: 1, k: [key(0, [0], [1.5, 0], [0.5, 1]), key(5, [1])] } }),
      /k\[0\]\.o\.x\[0\] must be a time fraction/,
    ],
    ['a string value', doc({ r: { a: 0, k: '45' } }), /layers\[0\]\.ks\.r\.k/],
  ];
  for (const [what, input, message] of cases) {
    test(what, () => {
      const before = JSON.stringify(input);
      expect(() => fromLottie(input)).toThrow(message);
      expect(JSON.stringify(input)).toBe(before);
    });
  }

  test('a huge key count is refused before its keys are read', () => {
    const k = new Array(LOTTIE_LIMITS.maxKeys + 1);
    expect(() => fromLottie(doc({ r: { a: 1, k } }))).toThrow(/LOTTIE_LIMITS\.maxKeys/);
  });

  test('__proto__ keys pollute nothing', () => {
    const text =
      '{"v":"5.7.0","fr":30,"ip":0,"op":30,"w":1,"h":1,"__proto__":{"polluted":1},"layers":[{"ty":3,"nm":"__proto__","ks":{"__proto__":{"x":1},"o":{"a":0,"k":50}}}]}';
    const lottie = fromLottie(text);
    expect(({} as Json).polluted).toBeUndefined();
    expect(lottie.clip.tracks.get('__proto__/opacity')!.valueScalar(0)).toBe(50);
  });

  test('toLottie names the bad option', () => {
    const clip = new Clip({ tracks: {} });
    expect(() => toLottie(clip, { frameRate: 0, width: 1, height: 1 })).toThrow(/frameRate must be > 0/);
    expect(() => toLottie(clip, { frameRate: 30, width: Number.NaN, height: 1 })).toThrow(/width/);
    expect(() => toLottie(null as Json, { frameRate: 30, width: 1, height: 1 })).toThrow(/input must be a Clip/);
  });
});
