/**
 * Graph mode's model in Node (no browser): the key commands, the handles, the animation meta round trip and its
 * errors, the easing track, the preview pose and the graph window math. Seeded property tests print their seed.
 */
import { HermiteSpline, KeyframeTrack, toCSSLinear, WRAP_MODES } from 'hermite';
import { describe, expect, test } from 'vitest';
import { animationToText, graphWindowToText, readAnimation, readGraphWindow } from '../editor/model/animation-meta.ts';
import { serialize, sessionFromJSON } from '../editor/model/document.ts';
import { exampleSession } from '../editor/model/example.ts';
import { previewPose } from '../editor/model/preview.ts';
import {
  buildTrack,
  DEFAULT_ANIMATION,
  easingTrack,
  KEY_GAP,
  keyHandles,
  keySelection,
  makeKey,
  resolvedSlopes,
  trackValue,
} from '../editor/model/track.ts';
import { addKey, moveKeys, removeKeys, setKeyHandle, setKeysMode, setWrap } from '../editor/model/track-commands.ts';
import { type Animation, type Content, KEY_INTERPS, KEY_MODES, type TrackKey } from '../editor/model/types.ts';
import { frameKeys, pan, toScreen, toWorld, zoomAbout } from '../editor/panels/graph-window.ts';
import { type Rng, rng, SEED } from '../test/support/rng.ts';

const content = (progress: readonly TrackKey[]): Content => ({
  doc: { ...exampleSession().content.doc, animation: { ...DEFAULT_ANIMATION, progress } },
  selection: null,
});

function randomKeys(r: Rng, n: number): TrackKey[] {
  let t = r.uniform(-1, 1);
  return Array.from({ length: n }, () => {
    t += r.uniform(0.05, 1);
    const mode = KEY_MODES[r.int(0, KEY_MODES.length - 1)]!;
    return {
      ...makeKey(t, r.uniform(-2, 2), mode, KEY_INTERPS[r.int(0, 2)]!),
      inS: r.uniform(-3, 3),
      outS: r.uniform(-3, 3),
      inW: r.uniform(0.05, 1),
      outW: r.uniform(0.05, 1),
    };
  });
}

/** Sample times over the keys and a little beyond. */
const times = (keys: readonly TrackKey[], n = 97) =>
  Array.from({ length: n }, (_, i) => keys[0]!.t - 0.1 + ((keys.at(-1)!.t - keys[0]!.t + 0.2) * i) / (n - 1));

describe('key commands', () => {
  test(`moving any subset of keys by any offset keeps times strictly increasing (seed ${SEED})`, () => {
    const r = rng(SEED);
    for (let trial = 0; trial < 300; trial++) {
      const keys = randomKeys(r, r.int(2, 9));
      const indices = keys.map((_, i) => i).filter(() => r.next() < 0.5);
      if (!indices.length) continue;
      const dt = r.uniform(-3, 3);
      const edit = moveKeys(content(keys), 'progress', keys, indices, dt, r.uniform(-1, 1));
      if (!edit) continue;
      const next = edit.content.doc.animation.progress;
      const where = `seed ${SEED}, trial ${trial}`;
      for (let i = 1; i < next.length; i++) {
        expect(next[i]!.t - next[i - 1]!.t, where).toBeGreaterThanOrEqual(KEY_GAP * (1 - 1e-9));
      }
      // The moved keys all shifted by one offset, no further than asked; the others did not move.
      const shifts = indices.map((i) => next[i]!.t - keys[i]!.t);
      for (const s of shifts) expect(s, where).toBeCloseTo(shifts[0]!, 12);
      expect(Math.abs(shifts[0]!), where).toBeLessThanOrEqual(Math.abs(dt) + 1e-12);
      keys.forEach((k, i) => {
        if (!indices.includes(i)) expect(next[i], where).toEqual(k);
      });
    }
  });

  test(`entering free, broken or weighted keeps the curve (seed ${SEED})`, () => {
    const r = rng(SEED ^ 0x51);
    for (let trial = 0; trial < 60; trial++) {
      const keys = randomKeys(r, r.int(3, 7)).map((k) => ({
        ...k,
        mode: KEY_MODES[r.int(0, 4)]!,
        inW: 1 / 3,
        outW: 1 / 3,
      }));
      const before = buildTrack(keys)!;
      for (const mode of ['broken', 'weighted'] as const) {
        const all = keys.map((_, i) => i);
        const after = buildTrack(setKeysMode(content(keys), 'progress', all, mode)!.content.doc.animation.progress)!;
        // Same slopes and ⅓ weights: the same cubic, to rounding of values ≤ ~10 (1e-12 absolute).
        for (const t of times(keys)) {
          expect(
            Math.abs(after.valueScalar(t) - before.valueScalar(t)),
            `seed ${SEED} trial ${trial} ${mode} t=${t}`,
          ).toBeLessThan(1e-12);
        }
      }
    }
  });

  test('a handle drag makes an automatic key free (Alt: broken); broken and weighted move one side', () => {
    const c = content(DEFAULT_ANIMATION.progress);
    const free = setKeyHandle(c, 'progress', 2, 'out', 0.7, 0.5, false)!.content.doc.animation.progress[2]!;
    expect([free.mode, free.inS, free.outS, free.outW]).toEqual(['free', 0.7, 0.7, 1 / 3]);
    const broken = setKeyHandle(c, 'progress', 2, 'in', -0.4, 0.5, true)!.content.doc.animation.progress[2]!;
    const [, outNow] = [
      buildTrack(c.doc.animation.progress)!.inTangent(2)[0],
      buildTrack(c.doc.animation.progress)!.outTangent(2)[0],
    ];
    expect([broken.mode, broken.inS, broken.outS]).toEqual(['broken', -0.4, outNow]);
    const w = setKeysMode(c, 'progress', [2], 'weighted')!.content;
    const weighted = setKeyHandle(w, 'progress', 2, 'out', 0.9, 0.6, false)!.content.doc.animation.progress[2]!;
    expect([weighted.mode, weighted.outS, weighted.outW, weighted.inW]).toEqual(['weighted', 0.9, 0.6, 1 / 3]);
    expect(setKeyHandle(w, 'progress', 2, 'out', 0.9, 7, false)!.content.doc.animation.progress[2]!.outW).toBe(1);
    expect(setKeyHandle(c, 'progress', 2, 'out', Number.NaN, 0.5, false)).toBeNull();
  });

  test(`handles are the Bézier control points of the segments the library evaluates (seed ${SEED})`, () => {
    const r = rng(SEED ^ 0xb3);
    for (let trial = 0; trial < 100; trial++) {
      const keys = randomKeys(r, r.int(2, 6)).map((k) => ({ ...k, interp: 'hermite' as const }));
      const track = buildTrack(keys)!;
      for (let i = 0; i + 1 < keys.length; i++) {
        const a = keys[i]!;
        const b = keys[i + 1]!;
        const p1 = keyHandles(keys, i).out!;
        const p2 = keyHandles(keys, i + 1).in!;
        // Not weighted: the Bézier in value of the Hermite segment, times at ⅓ and ⅔, evaluated at s = ½.
        if (a.mode === 'weighted' || b.mode === 'weighted') continue;
        expect(p1[0]).toBeCloseTo(a.t + (b.t - a.t) / 3, 12);
        expect(p2[0]).toBeCloseTo(b.t - (b.t - a.t) / 3, 12);
        const mid = (a.v + 3 * p1[1] + 3 * p2[1] + b.v) / 8;
        expect(track.valueScalar((a.t + b.t) / 2), `seed ${SEED} trial ${trial}`).toBeCloseTo(mid, 10);
      }
    }
  });

  test('add selects the new key; remove clears the selection; step and linear sides have no handle', () => {
    const c = content(DEFAULT_ANIMATION.progress);
    const added = addKey(c, 'progress', 0.75, 0.2)!.content;
    expect(added.selection).toEqual(keySelection('progress', [2]));
    expect(added.doc.animation.progress.map((k) => k.t)).toEqual([0, 0.5, 0.75, 1, 1.5, 2]);
    expect(addKey(c, 'progress', 0.5 + KEY_GAP / 2, 0)).toBeNull();
    const removed = removeKeys({ ...added, selection: keySelection('progress', [1, 2]) }, 'progress', [1, 2])!.content;
    expect(removed.selection).toBeNull();
    expect(removed.doc.animation.progress.length).toBe(4);
    const keys = DEFAULT_ANIMATION.progress.map((k, i) => (i === 1 ? { ...k, interp: 'step' as const } : k));
    expect(keyHandles(keys, 1).out).toBeNull();
    expect(keyHandles(keys, 2).in).toBeNull();
    expect(keyHandles(keys, 0).in).toBeNull();
    expect(keyHandles(keys, 4).out).toBeNull();
  });
});

describe('document meta', () => {
  test(`the animation round-trips bit for bit through a saved document (seed ${SEED})`, () => {
    const r = rng(SEED ^ 0x77);
    const s = exampleSession();
    for (let trial = 0; trial < 30; trial++) {
      const animation: Animation = {
        progress: randomKeys(r, r.int(0, 6)),
        rotation: randomKeys(r, r.int(1, 4)).map((k) => ({ ...k, v: k.v * 1e3 })),
        scale: randomKeys(r, r.int(2, 5)),
        align: r.next() < 0.5,
        wrap: {
          progress: { before: WRAP_MODES[r.int(0, 4)]!, after: WRAP_MODES[r.int(0, 4)]! },
          rotation: DEFAULT_ANIMATION.wrap.rotation,
          scale: { before: 'clamp', after: 'cycle-offset' },
        },
      };
      const session = {
        ...s,
        mode: 'graph' as const,
        content: { doc: { ...s.content.doc, animation }, selection: keySelection('scale', [1, 0]) },
        graph: { channel: 'scale' as const, t0: -1, t1: 3.25, v0: 0.1, v1: 1.7 },
      };
      const back = sessionFromJSON(serialize(session), s);
      expect(back.content.doc.animation, `seed ${SEED} trial ${trial}`).toEqual(animation);
      expect(back.content.selection).toEqual({ kind: 'keys', channel: 'scale', indices: [0, 1] });
      expect(back.graph).toEqual(session.graph);
    }
  });

  test('an older document (progress keys in meta.track) opens; bad meta names the key', () => {
    const legacy = JSON.stringify([
      [0, 0, 'auto'],
      [1, 1, 'flat'],
    ]);
    const a = readAnimation(undefined, legacy);
    expect(a.progress).toEqual([makeKey(0, 0, 'auto'), makeKey(1, 1, 'flat')]);
    expect(a.rotation).toBe(DEFAULT_ANIMATION.rotation);
    expect(readAnimation(undefined, undefined)).toBe(DEFAULT_ANIMATION);
    const good = JSON.parse(animationToText(DEFAULT_ANIMATION));
    const bad = (patch: (o: Record<string, unknown[][]>) => void) => {
      const o = structuredClone(good);
      patch(o);
      return () => readAnimation(JSON.stringify(o), undefined);
    };
    expect(bad((o) => (o.scale![1]![0] = -5))).toThrow(
      'meta.anim.scale[1] must have finite t and v, in increasing time (t = -5)',
    );
    expect(bad((o) => (o.rotation![0]![2] = 'bouncy'))).toThrow('meta.anim.rotation[0] has an unknown mode "bouncy"');
    expect(bad((o) => (o.progress![2]![3] = 'cubic'))).toThrow(
      'meta.anim.progress[2] has an unknown interpolation "cubic"',
    );
    expect(bad((o) => (o.progress![2]![7] = 2))).toThrow('meta.anim.progress[2] must have weights in [0, 1]');
    expect(bad((o) => o.progress![0]!.pop())).toThrow(TypeError);
    expect(() => readAnimation('{', undefined)).toThrow(SyntaxError);
    // A bad document is refused as a whole: the caller keeps its current session.
    const text = JSON.parse(serialize(exampleSession()));
    text.extensions['editor.animation'] = [];
    expect(() => sessionFromJSON(text, exampleSession())).toThrow('extensions["editor.animation"] must be an object');
  });

  test('wrap modes: per channel, undoable, saved; they shape the curve outside the keys and the end tangents', () => {
    const c = content(DEFAULT_ANIMATION.progress);
    const edit = setWrap(c, 'rotation', 'after', 'ping-pong')!;
    expect(setWrap(edit.content, 'rotation', 'after', 'ping-pong')).toBeNull();
    const a = edit.content.doc.animation;
    expect(a.wrap).toEqual({ ...DEFAULT_ANIMATION.wrap, rotation: { before: 'clamp', after: 'ping-pong' } });
    // Ping-pong: 0.5 s after the last key (t = 2) is 0.5 s before it.
    const keys = a.rotation;
    expect(trackValue(keys, 2.5, 0, a.wrap.rotation)).toBeCloseTo(trackValue(keys, 1.5, 0, a.wrap.rotation), 12);
    expect(trackValue(keys, 2.5, 0, DEFAULT_ANIMATION.wrap.rotation)).toBe(keys[2]!.v);
    // A loop makes the automatic end tangents periodic: the end slopes differ from the clamped ones.
    const loop = { before: 'loop', after: 'loop' } as const;
    const up = [makeKey(0, 0, 'auto'), makeKey(1, 1, 'auto'), makeKey(2, 0.2, 'auto')];
    expect(resolvedSlopes(up, 0, loop)).not.toEqual(resolvedSlopes(up, 0));
    const text = animationToText(a);
    expect(JSON.parse(text).wrap).toEqual({ rotation: ['clamp', 'ping-pong'] });
    expect(readAnimation(text, undefined)).toEqual(a);
    const bad = (wrap: unknown) => () => readAnimation(JSON.stringify({ ...JSON.parse(text), wrap }), undefined);
    expect(bad({ rotation: ['clamp', 'bounce'] })).toThrow(
      'meta.anim.wrap.rotation must be [before, after], each one of clamp, loop, ping-pong, linear, cycle-offset',
    );
    expect(bad({ spin: ['clamp', 'loop'] })).toThrow('meta.anim.wrap has an unknown channel "spin"');
    expect(bad([])).toThrow('meta.anim.wrap must be an object');
  });

  test('the graph window meta: a bad one is ignored, not an error', () => {
    const w = { channel: 'rotation' as const, t0: 0, t1: 2, v0: -10, v1: 40 };
    expect(readGraphWindow(graphWindowToText(w))).toEqual(w);
    for (const bad of ['rotation,0,2,1', 'spin,0,2,0,1', 'scale,2,0,0,1', 'scale,0,2,NaN,1', 7]) {
      expect(readGraphWindow(bad)).toBeNull();
    }
  });
});

describe('exports and the preview', () => {
  test(`the easing track is the same curve on [0, 1] (seed ${SEED})`, () => {
    const r = rng(SEED ^ 0xe5);
    for (let trial = 0; trial < 60; trial++) {
      const keys = randomKeys(r, r.int(2, 7));
      const track = buildTrack(keys)!;
      const ease = easingTrack(keys)!;
      const t0 = keys[0]!.t;
      const span = keys.at(-1)!.t - t0;
      for (let i = 0; i <= 200; i++) {
        const x = i / 200;
        // Values ≤ ~10, slopes scaled by the span: agreement to 1e-10 absolute (rounding of the time map).
        expect(
          Math.abs(ease.valueScalar(x) - track.valueScalar(t0 + x * span)),
          `seed ${SEED} trial ${trial} x=${x}`,
        ).toBeLessThan(1e-10);
      }
    }
    // It exports as CSS linear() (the stops are checked against the curve in graph.e2e.test.ts).
    const css = toCSSLinear(easingTrack(DEFAULT_ANIMATION.progress)!, { tolerance: 1e-3 });
    expect(css.startsWith('linear(0, ')).toBe(true);
  });

  test('the pose: position by arc length, heading along the path plus the rotation channel, the scale', () => {
    const spline = HermiteSpline.interpolate(
      [
        [0, 0],
        [10, 0],
      ],
      { method: 'natural' },
    );
    const a: Animation = {
      progress: [makeKey(0, 0), makeKey(1, 1.5)],
      rotation: [makeKey(0, 90)],
      scale: [],
      align: true,
      wrap: DEFAULT_ANIMATION.wrap,
    };
    // A straight line: arc length is x; the progress clamps at 1.
    const p = previewPose(spline, a, 0.5);
    expect(p.x).toBeCloseTo(10 * buildTrack(a.progress)!.valueScalar(0.5), 9);
    expect(previewPose(spline, a, 1).x).toBe(10);
    expect(p.angle).toBeCloseTo(Math.PI / 2, 12);
    expect(p.scale).toBe(1);
    expect(previewPose(spline, { ...a, align: false, rotation: [] }, 0.5).angle).toBe(0);
    expect(previewPose(null, a, 0.5)).toMatchObject({ x: 0, y: 0 });
    const down = HermiteSpline.interpolate(
      [
        [0, 0],
        [0, 5],
      ],
      { method: 'natural' },
    );
    expect(previewPose(down, { ...a, rotation: [] }, 0.2).angle).toBeCloseTo(Math.PI / 2, 12);
  });

  test('window math: zoom keeps the point under the pointer, pan follows it, frame shows every key', () => {
    const size = { w: 800, h: 300 };
    const win = frameKeys('progress', DEFAULT_ANIMATION.progress, 0);
    for (const k of DEFAULT_ANIMATION.progress) {
      const [x, y] = toScreen(win, size, k.t, k.v);
      expect(x > 0 && x < size.w && y > 0 && y < size.h).toBe(true);
    }
    const before = toWorld(win, size, 123, 45);
    const z = zoomAbout(win, size, 123, 45, 2.5, 0.5);
    const after = toWorld(z, size, 123, 45);
    expect(after[0]).toBeCloseTo(before[0], 12);
    expect(after[1]).toBeCloseTo(before[1], 12);
    expect((z.t1 - z.t0) * 2.5).toBeCloseTo(win.t1 - win.t0, 12);
    const moved = pan(win, size, 80, -30);
    const [x, y] = toScreen(moved, size, before[0], before[1]);
    expect(x).toBeCloseTo(123 + 80, 9);
    expect(y).toBeCloseTo(45 - 30, 9);
    // A flat channel still gets a window with a non-zero span.
    const flat = frameKeys('scale', [makeKey(0, 1), makeKey(1, 1)], 1);
    expect(flat.v1 - flat.v0).toBeGreaterThan(0.5);
    expect(new KeyframeTrack({ times: [0, 1], values: [1, 1] }).valueScalar(0.5)).toBe(1);
  });
});
