/**
 * The editor's Lottie model in Node (no browser): an imported track becomes a Graph channel that evaluates as the
 * library's track, and random rotation and scale channels come back from the exported file as they were.
 */
import { readFileSync } from 'node:fs';
import { fromLottie } from 'hermite';
import { describe, expect, test } from 'vitest';
import { exampleSession } from '../editor/model/example.ts';
import { exportLottie, importLottie, isLottie, LOTTIE_LAYER } from '../editor/model/lottie.ts';
import { makeKey, trackValue } from '../editor/model/track.ts';
import { KEY_INTERPS, KEY_MODES, type TrackKey } from '../editor/model/types.ts';
import { type Rng, rng, SEED } from '../test/support/rng.ts';

const STARFISH = readFileSync('test/fixtures/lottie/starfish.json', 'utf8');

/** Sample times over [t0, t1]. */
const times = (t0: number, t1: number, n = 97) => Array.from({ length: n }, (_, i) => t0 + ((t1 - t0) * i) / (n - 1));

/**
 * Midpoints of n equal pieces of (t0, t1): never a key time. Lottie key times are frames (t·fps, read back as
 * frame / fps), which can move a key by an ulp, and at a step segment's end key an ulp decides between two values.
 */
const inside = (t0: number, t1: number, n = 97) =>
  Array.from({ length: n }, (_, i) => t0 + ((t1 - t0) * (i + 0.5)) / n);

function randomKeys(r: Rng, n: number, lo: number, hi: number): TrackKey[] {
  let t = r.uniform(0, 0.5);
  return Array.from({ length: n }, () => {
    t += r.uniform(0.1, 1);
    return {
      ...makeKey(t, r.uniform(lo, hi), KEY_MODES[r.int(0, KEY_MODES.length - 1)]!, KEY_INTERPS[r.int(0, 2)]!),
      inS: r.uniform(-3, 3),
      outS: r.uniform(-3, 3),
      inW: r.uniform(0.05, 0.95),
      outW: r.uniform(0.05, 0.95),
    };
  });
}

describe('Lottie in the editor model', () => {
  test('detection: layers with v or fr', () => {
    expect(isLottie(JSON.parse(STARFISH))).toBe(true);
    expect(isLottie({ layers: [], fr: 30 })).toBe(true);
    expect(isLottie({ layers: [] })).toBe(false);
    expect(isLottie({ format: 'hermite-document', v: 1 })).toBe(false);
    expect(isLottie([{ layers: [], v: '5' }])).toBe(false);
  });

  test('an imported scale track is the Graph scale channel exactly (percent / 100)', () => {
    const { session } = importLottie(STARFISH, 'starfish.json', exampleSession());
    const track = fromLottie(STARFISH).clip.tracks.get('Shape Layer 4/scale')!;
    const keys = session.content.doc.animation.scale;
    const [t0, t1] = track.domain;
    // The channel holds the track's own keys, slopes, weights and modes, so the two evaluate the same cubics: only
    // the division by 100 rounds (1e-15 relative on values near 1.5).
    for (const t of times(t0 - 0.1, t1 + 0.1)) expect(trackValue(keys, t)).toBeCloseTo(track.value(t)[0]! / 100, 12);
  });

  test(`random rotation and scale channels come back from the exported file (seed ${SEED})`, () => {
    const r = rng(SEED);
    const base = exampleSession().content.doc;
    for (let trial = 0; trial < 40; trial++) {
      const where = `seed ${SEED}, trial ${trial}`;
      const rotation = randomKeys(r, r.int(2, 6), -90, 90);
      const scale = randomKeys(r, r.int(2, 6), 0.2, 2);
      const doc = { ...base, animation: { ...base.animation, rotation, scale } };
      const back = fromLottie(exportLottie(doc)!.json);
      const rot = back.clip.tracks.get(`${LOTTIE_LAYER}/rotation`)!;
      const sc = back.clip.tracks.get(`${LOTTIE_LAYER}/scale`)!;
      // Hermite, linear and step segments are written exactly, up to the rounding of the Lottie handles (1e-9
      // here); a weighted bump between equal values is split into sampled pieces at the writer's 1e-6 tolerance.
      // Random keys are never equal, so 1e-6 (degrees, percent) is generous for both.
      for (const t of inside(rotation[0]!.t, rotation.at(-1)!.t)) {
        expect(Math.abs(rot.valueScalar(t) - trackValue(rotation, t)), where).toBeLessThan(1e-6);
      }
      for (const t of inside(scale[0]!.t, scale.at(-1)!.t)) {
        expect(Math.abs(sc.value(t)[0]! - 100 * trackValue(scale, t)), where).toBeLessThan(1e-6);
        expect(sc.value(t)[1], where).toBe(sc.value(t)[0]);
      }
    }
  });
});
