import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { Clip } from '../src/animation/clip.ts';
import { KeyframeTrack } from '../src/animation/keyframe-track.ts';
import { lottieTransformMatrix } from '../src/animation/lottie-shapes.ts';
import { HermitePath } from '../src/hermite-path.ts';
import { fromLottie, lottieLayerTransform, toLottie } from '../src/lottie.ts';
import { cssCubicBezier } from '../test/support/animation.ts';
import { launchChromium } from './chromium.ts';

// The real client: lottie-web's SVG player (a devDependency), in Chromium, playing our files frame by frame.
const PLAYER = fileURLToPath(new URL('../node_modules/lottie-web/build/player/lottie_svg.min.js', import.meta.url));

let browser: Browser;
let page: Page;

beforeAll(async () => {
  browser = await launchChromium();
  page = await browser.newPage();
  await page.setContent('<div id="stage" style="width:400px;height:400px"></div>');
  await page.addScriptTag({ path: PLAYER });
});
afterAll(async () => {
  await browser?.close();
});

interface Rendered {
  /** Per main-composition layer: [a, b, c, d, e, f] of its group's `transform`, or null when not rendered. */
  matrices: (number[] | null)[];
  opacity: (number | null)[];
  /** Per layer, the numbers of each shape path's `d`, mapped into the layer's coordinates. */
  paths: number[][][];
}

/** Loads `animation` into lottie-web and reads what it renders at each frame. */
async function play(animation: object, frames: number[]): Promise<Rendered[]> {
  return page.evaluate(
    ({ data, frames }) => {
      const stage = document.getElementById('stage')!;
      stage.innerHTML = '';
      // biome-ignore lint/suspicious/noExplicitAny: lottie-web's global, loaded by the script tag.
      const lottie = (window as any).lottie;
      const anim = lottie.loadAnimation({
        container: stage,
        renderer: 'svg',
        autoplay: false,
        loop: false,
        animationData: data,
      });
      const out = frames.map((frame) => {
        anim.goToAndStop(frame, true);
        // biome-ignore lint/suspicious/noExplicitAny: lottie-web's renderer internals (its element list).
        const elements: any[] = anim.renderer.elements;
        const matrices = elements.map((e) => {
          const t = e?.layerElement?.getAttribute('transform');
          const m = t && /matrix\(([^)]*)\)/.exec(t);
          return m ? m[1]!.split(',').map(Number) : null;
        });
        const opacity = elements.map((e) => {
          const o = e?.layerElement?.getAttribute('opacity');
          return o === null || o === undefined ? null : Number(o);
        });
        // Each path's points in the layer's coordinates: lottie-web puts group transforms either into the path data
        // or on <g> elements between the layer and the path, so apply the path's matrix relative to the layer.
        const paths = elements.map((e) => {
          const layer = e?.layerElement as SVGGraphicsElement | undefined;
          if (!layer) return [];
          const base = layer.getCTM()!.inverse();
          return Array.from(layer.querySelectorAll('path'), (p: SVGPathElement) => {
            const m = base.multiply(p.getCTM()!);
            const nums = (p.getAttribute('d') ?? '').match(/-?\d*\.?\d+(?:e[-+]?\d+)?/gi) ?? [];
            const out: number[] = [];
            for (let k = 0; k + 1 < nums.length; k += 2) {
              const x = Number(nums[k]);
              const y = Number(nums[k + 1]);
              out.push(m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f);
            }
            return out;
          });
        });
        return { matrices, opacity, paths };
      });
      anim.destroy();
      return out;
    },
    { data: animation, frames },
  );
}

describe('toLottie: lottie-web plays what the library evaluates', () => {
  test('transform tracks of every kind and a shape, at 31 frames', async () => {
    const position = new KeyframeTrack({
      times: [0, 0.4, 1],
      values: [
        [50, 60],
        [250, 120],
        [120, 300],
      ],
      tangentMode: 'auto',
    });
    const rotation = new KeyframeTrack({
      times: [0, 0.5, 1],
      values: [0, 90, 45],
      tangentMode: 'weighted',
      inTangents: [0, 200, -50],
      outTangents: [300, -100, 0],
      inWeights: [1 / 3, 0.6, 0.2],
      outWeights: [0.5, 0.1, 1 / 3],
    });
    const scale = new KeyframeTrack({
      times: [0, 1],
      values: [
        [100, 100],
        [150, 60],
      ],
      interpolation: 'linear',
    });
    const opacity = new KeyframeTrack({
      times: [0, 0.3, 0.7, 1],
      values: [100, 40, 40, 90],
      interpolation: ['hermite', 'step', 'hermite', 'hermite'],
    });
    const anchor = new KeyframeTrack({ times: [0], values: [[20, 10]] });
    const clip = new Clip({
      tracks: {
        'ship/position': position,
        'ship/rotation': rotation,
        'ship/scale': scale,
        'ship/opacity': opacity,
        'ship/anchor': anchor,
      },
    });
    const path = HermitePath.fromSVGPath('M0 0 C20 -30 60 -30 80 0 L40 50 Z');
    const animation = toLottie({ clip, paths: [{ layer: 'ship', path }] }, { frameRate: 30, width: 400, height: 400 });
    const frames = Array.from({ length: 31 }, (_, k) => k * 0.97);
    const rendered = await play(JSON.parse(JSON.stringify(animation)), frames);
    for (const [k, frame] of frames.entries()) {
      const t = frame / 30;
      const want = lottieTransformMatrix(anchor.value(t), position.value(t), scale.value(t), rotation.valueScalar(t));
      const got = rendered[k]!.matrices[0]!;
      // lottie-web eases with a sampled table and 4 Newton steps (progress within ~1e-6) and keeps scale in float32
      // (relative 6e-8): the linear part agrees to 1e-5, the translation (≤ 400 px, slopes ≤ 600 px/s) to 2e-3 px.
      for (let j = 0; j < 4; j++)
        expect(Math.abs(got[j]! - want[j]!), `frame ${frame} entry ${j}`).toBeLessThanOrEqual(1e-5);
      for (let j = 4; j < 6; j++)
        expect(Math.abs(got[j]! - want[j]!), `frame ${frame} entry ${j}`).toBeLessThanOrEqual(2e-3);
      const o = rendered[k]!.opacity[0];
      if (o !== null && o !== undefined) expect(Math.abs(o - opacity.valueScalar(t) / 100)).toBeLessThanOrEqual(1e-5);
      // The shape's path data: our Bézier control points (lottie-web keeps vertices as given, in float32).
      const want2 = path.subpaths[0]!;
      const points: number[] = [want2.point(0)[0]!, want2.point(0)[1]!];
      for (let s = 0; s < want2.segmentCount; s++) points.push(...Array.from(want2.segmentBezier(s)).slice(2));
      const d = rendered[k]!.paths[0]![0]!;
      expect(d.length).toBe(points.length);
      for (let j = 0; j < d.length; j++) expect(Math.abs(d[j]! - points[j]!)).toBeLessThanOrEqual(1e-4);
    }
  });
});

describe('fromLottie: the library evaluates what lottie-web plays, on real files', () => {
  for (const file of ['starfish', 'lights', 'adrock']) {
    test(`${file}.json: every rendered layer's transform, at 24 frames`, async () => {
      const text = readFileSync(`test/fixtures/lottie/${file}.json`, 'utf8');
      const json = JSON.parse(text);
      const ours = fromLottie(json);
      // Layers whose transform lottie-web computes from what the library does not read (expressions, 3-D, skew),
      // or whose parents do, are left out; every other rendered layer is compared.
      const unread = new Set(
        ours.skipped.filter((s) => /^layers\[\d+\]\.ks/.test(s.path)).map((s) => Number(/\d+/.exec(s.path)![0])),
      );
      const tainted = (i: number): boolean => {
        if (unread.has(i)) return true;
        const p = ours.layers[i]!.parent;
        const j = p === null ? -1 : ours.layers.findIndex((l) => l.index === p);
        return j >= 0 && tainted(j);
      };
      const frames = Array.from({ length: 24 }, (_, k) => json.ip + ((json.op - json.ip - 1) * k) / 23);
      const rendered = await play(json, frames);
      let compared = 0;
      let worst = 0;
      for (const [k, frame] of frames.entries()) {
        for (const [i, got] of rendered[k]!.matrices.entries()) {
          const layer = ours.layers[i]!;
          if (!got || tainted(i) || frame < layer.inPoint * json.fr || frame >= layer.outPoint * json.fr) continue;
          const want = lottieLayerTransform(ours, i, frame / json.fr);
          // Sampled (spatial) positions: our sampling tolerance (1e-3 px) plus lottie-web's own polyline walk of the
          // path (its buildBezierData: 6.7e-3 px on the curve of the spatial test below), with margin; exact tracks:
          // float32 and easing, 2e-3.
          const sampled = ours.tracks.some((t) => t.layer === i && !t.exact);
          const scale = Math.max(1, Math.hypot(want[0]!, want[1]!));
          for (let j = 0; j < 6; j++) {
            const diff = Math.abs(got[j]! - want[j]!);
            const bound = j < 4 ? 1e-5 * scale : sampled ? 0.02 : 2e-3 * scale;
            if (j >= 4) worst = Math.max(worst, diff);
            expect(diff, `${file} layer ${i} (${layer.name}) frame ${frame} entry ${j}`).toBeLessThanOrEqual(bound);
          }
          compared++;
        }
      }
      expect(compared).toBeGreaterThan(20);
      console.log(
        `${file}: ${compared} layer transforms compared, worst translation difference ${worst.toExponential(2)} px`,
      );
    });
  }
});

describe('fromLottie: shape paths against lottie-web, on a real file', () => {
  test('adrock.json: every path of every shape layer whose shapes are all read, at 12 frames', async () => {
    const json = JSON.parse(readFileSync('test/fixtures/lottie/adrock.json', 'utf8'));
    const ours = fromLottie(json);
    // Layers with shape items the library does not read (merges, trims, …) draw something else: left out.
    const partial = new Set(
      ours.skipped.filter((x) => /\.shapes/.test(x.path)).map((x) => Number(/\d+/.exec(x.path)![0])),
    );
    const frames = Array.from({ length: 12 }, (_, k) => json.ip + ((json.op - json.ip - 1) * k) / 11);
    const rendered = await play(json, frames);
    let compared = 0;
    let worst = 0;
    for (const [k, frame] of frames.entries()) {
      for (const [i, paths] of rendered[k]!.paths.entries()) {
        const layer = ours.layers[i]!;
        if (partial.has(i) || frame < layer.inPoint * json.fr || frame >= layer.outPoint * json.fr) continue;
        const drawn = paths.filter((n) => n.length > 0);
        // Ours: each subpath's M point and its segments' control points, with the group transforms applied.
        const mine = ours.shapes
          .filter((x) => x.layer === i)
          .flatMap((x) => x.at(frame / json.fr).subpaths)
          .map((sp) => {
            const n = [sp.point(sp.domain[0])[0]!, sp.point(sp.domain[0])[1]!];
            for (let s = 0; s < sp.segmentCount; s++) n.push(...Array.from(sp.segmentBezier(s)).slice(2));
            return n;
          });
        // A rendered <path> may hold several subpaths (one per `sh` of a group): match it to a run of ours.
        const pool = [...mine];
        for (const d of drawn) {
          let rest = d;
          while (rest.length > 0) {
            const j = pool.findIndex(
              (n) => n.length <= rest.length && n.every((v, q) => Math.abs(v - rest[q]!) <= 0.011),
            );
            expect(
              j,
              `adrock layer ${i} (${layer.name}) frame ${frame}: a drawn subpath with no match`,
            ).toBeGreaterThanOrEqual(0);
            const n = pool.splice(j, 1)[0]!;
            for (const [q, v] of n.entries()) worst = Math.max(worst, Math.abs(v - rest[q]!));
            rest = rest.slice(n.length);
            compared++;
          }
        }
      }
    }
    // lottie-web prints points under a group transform rounded to 0.01 px (applyToPointStringified), so 0.005 px
    // plus float32 vertex storage and the <g> matrices' float32 CTM (≤ 1e-4 px at these coordinates).
    console.log(`adrock: ${compared} drawn subpaths matched, worst coordinate difference ${worst.toExponential(2)} px`);
    expect(compared).toBeGreaterThan(50);
    expect(worst).toBeLessThanOrEqual(0.0051);
  });
});

describe('fromLottie: spatial position paths against lottie-web', () => {
  test('a curved and a cusped spatial segment, at 40 frames: our sampling error plus lottie-web’s polyline walk', async () => {
    const key = (t: number, s: number[], to?: number[], ti?: number[]) => ({
      t,
      s,
      ...(to ? { to, ti, o: { x: [0.4], y: [0] }, i: { x: [0.6], y: [1] } } : {}),
    });
    const json = {
      v: '5.7.0',
      fr: 30,
      ip: 0,
      op: 61,
      w: 400,
      h: 400,
      layers: [
        {
          ty: 4,
          nm: 'dot',
          ind: 1,
          ip: 0,
          op: 61,
          st: 0,
          sr: 1,
          shapes: [],
          ks: {
            p: {
              a: 1,
              k: [
                key(0, [50, 300, 0], [100, -250, 0], [-100, -250, 0]),
                // Collinear handles that overshoot the end: the motion turns back (a cusp inside the segment).
                key(30, [350, 300, 0], [0, -40, 0], [0, -60, 0]),
                key(60, [350, 200, 0]),
              ],
            },
          },
        },
      ],
    };
    const ours = fromLottie(json);
    const info = ours.tracks.find((t) => t.name === 'dot/position')!;
    expect(info.exact).toBe(false);
    const frames = Array.from({ length: 40 }, (_, k) => (60 * k) / 39);
    const rendered = await play(json, frames);
    // Segment 1 (frames 0–30, a curve): lottie-web walks a polyline of the Bézier (its buildBezierData, ~150
    // points), within a few thousandths of a px of the exact arc length here; ours is within info.worstError.
    // Segment 2 (30–60): its handles are collinear with the chord, and lottie-web then walks the two chords
    // B(0)–B(½)–B(1) (its pointOnLine shortcut), so it never shows the overshoot that the Bézier has (the motion
    // turns back at y = 155); After Effects and the exact curve do. Players disagree here: the library keeps the
    // curve, and this test pins lottie-web's rule so that the difference is known, not accidental.
    const bez = (u: number) => [
      350,
      300 * (1 - u) ** 3 + 3 * 260 * (1 - u) ** 2 * u + 3 * 140 * (1 - u) * u * u + 200 * u ** 3,
    ];
    const ease = (x: number) => cssCubicBezier(0.4, 0, 0.6, 1, x);
    let worstCurve = 0;
    let worstChords = 0;
    for (const [k, frame] of frames.entries()) {
      const got = rendered[k]!.matrices[0]!;
      if (frame <= 30) {
        const want = ours.clip.tracks.get('dot/position')!.value(frame / 30);
        worstCurve = Math.max(worstCurve, Math.hypot(got[4]! - want[0]!, got[5]! - want[1]!));
      } else {
        const mid = bez(0.5)[1]!;
        const l1 = 300 - mid;
        const total = l1 + Math.abs(mid - 200);
        const s = ease((frame - 30) / 30) * total;
        const y = s <= l1 ? 300 - s : mid - Math.sign(mid - 200) * (s - l1);
        worstChords = Math.max(worstChords, Math.abs(got[5]! - y), Math.abs(got[4]! - 350));
      }
    }
    console.log(
      `spatial: our sampling error ${info.worstError.toExponential(2)} px; lottie-web vs ours on the curve ${worstCurve.toExponential(2)} px; lottie-web vs its chord rule ${worstChords.toExponential(2)} px`,
    );
    expect(info.worstError).toBeLessThanOrEqual(1e-3);
    expect(worstCurve).toBeLessThanOrEqual(0.02);
    // lottie-web eases in float32 and with its table-and-Newton BezierEasing: 1e-3 px on a 100 px move.
    expect(worstChords).toBeLessThanOrEqual(1e-3);
  });
});
