/**
 * Lottie (Bodymovin JSON) in and out of the editor, with the library's `fromLottie` and `toLottie` (docs/lottie.md).
 *
 * Import: every shape group becomes a path, placed where the composition shows it at its in point (its layer's
 * transform, with the parents', applied exactly: `lottieLayerTransform`). Graph mode's channels are progress, rotation
 * and scale, so of the animated transform tracks the first rotation (the first whose value changes, if any) becomes the rotation channel (degrees clockwise
 * on screen, as in Lottie) and the first scale's x dimension the scale channel (percent / 100); every key keeps its
 * time, value, slopes, weights, interpolation and tangent mode, so the channel is the track exactly. The other
 * animated tracks (positions, anchors, opacity, the other layers' rotations and scales) are named in the status.
 *
 * Export: the visible paths as static shapes of one layer whose anchor is their centre (so rotation and scale turn
 * about it), framed with a margin; the rotation channel as the layer's rotation and the scale channel as its uniform
 * scale (× 100 %), exactly (the writer's report says per track). The progress channel moves the preview object along
 * the path, which no Lottie layer property is, so it is not written.
 * @module
 */
import {
  Clip,
  fromLottie,
  HermitePath,
  type HermiteSpline,
  KeyframeTrack,
  type LottieImport,
  type LottieTrackInfo,
  lottieLayerTransform,
  toLottie,
} from 'hermite';
import { built } from './build.ts';
import { modelFromSpline } from './document.ts';
import { newPath, withPaths } from './paths.ts';
import { animationRange, buildTrack } from './track.ts';
import type { Animation, Doc, PathModel, Session, TrackKey } from './types.ts';

/** Frames per second of the exported file. */
export const LOTTIE_EXPORT_FPS = 60;

/** The layer the export writes. */
export const LOTTIE_LAYER = 'hermite';

/** True for a parsed JSON value that looks like a Lottie file: an object with `layers` and `v` or `fr`. */
export function isLottie(value: unknown): boolean {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) return false;
  const has = (k: string) => Object.hasOwn(value, k);
  return has('layers') && (has('v') || has('fr'));
}

/** Dimension `d` of a library track as channel keys, values and slopes times `factor`. */
export function channelKeys(track: KeyframeTrack, d: number, factor = 1): TrackKey[] {
  const modes = track.tangentModes;
  const interp = track.interpolation;
  return Array.from(track.times, (t, i) => {
    const [inW, outW] = track.weights(i);
    return {
      t,
      v: track.keyValue(i)[d]! * factor,
      mode: modes[i]!,
      interp: interp[i]!,
      inS: track.inTangent(i)[d]! * factor,
      outS: track.outTangent(i)[d]! * factor,
      inW,
      outW,
    };
  });
}

const plural = (n: number, one: string) => `${n} ${one}${n === 1 ? '' : 's'}`;

/** The paths of a read animation as editor paths, each shape under its layer's transform at the in point. */
function shapePaths(anim: LottieImport): PathModel[] {
  return anim.shapes
    .map((s) => {
      const path = s.path.transform(lottieLayerTransform(anim, s.layer, anim.inPoint));
      const subs = path.subpaths.map((sub) => modelFromSpline(sub, undefined));
      return { ...newPath(s.name, subs), fillRule: path.fillRule };
    })
    .filter((p) => p.subpaths.length > 0);
}

/** An opened import (as `io.ts` opens it): the new session and a line for the status. */
export interface LottieImported {
  readonly session: Session;
  readonly label: string;
}

/**
 * Opens a Lottie file over `current`: its shapes as the document's paths and its first animated rotation and scale
 * as Graph mode's rotation and scale channels (module header); one undo step. The label says what was imported,
 * what is not in Graph, what was sampled and what was skipped.
 * @throws the library's error (with the JSON path), or a RangeError when the file has no shape to edit.
 */
export function importLottie(value: unknown, name: string, current: Session): LottieImported {
  const anim = fromLottie(value);
  const paths = shapePaths(anim);
  if (paths.length === 0) throw new RangeError(`${name} has no shape path to edit (no sh, el or rc in a shape layer).`);
  const animated = anim.tracks.filter((t) => t.property !== 'path' && anim.clip.tracks.get(t.name)!.keyCount > 1);
  // The first track that changes its value, else the first animated one.
  const varies = (name: string) => {
    const track = anim.clip.tracks.get(name)!;
    const v0 = track.keyValue(0)[0];
    return Array.from({ length: track.keyCount }, (_, i) => track.keyValue(i)[0]).some((v) => v !== v0);
  };
  const pick = (ok: (t: LottieTrackInfo) => boolean) =>
    animated.find((t) => ok(t) && varies(t.name)) ?? animated.find(ok);
  const rotation = pick((t) => t.property === 'rotation');
  const scale = pick((t) => t.property === 'scale' && t.dimensions[0] === 0);
  const old = current.content.doc.animation;
  const animation: Animation = {
    ...old,
    rotation: rotation ? channelKeys(anim.clip.tracks.get(rotation.name)!, 0) : [],
    scale: scale ? channelKeys(anim.clip.tracks.get(scale.name)!, 0, 1 / 100) : [],
    align: false,
    wrap: { ...old.wrap, rotation: { before: 'clamp', after: 'clamp' }, scale: { before: 'clamp', after: 'clamp' } },
  };
  const doc: Doc = { ...withPaths(current.content.doc, paths, { path: 0, sub: 0 }), animation };
  const subs = paths.reduce((n, p) => n + p.subpaths.length, 0);
  const inGraph = [
    rotation ? `rotation ← ${rotation.name}` : '',
    scale ? `scale ← ${scale.name}${scale.dimensions.length > 1 ? ' (x)' : ''} ÷ 100` : '',
  ].filter((x) => x !== '');
  const others = animated.filter((t) => t !== rotation && t !== scale);
  const sampled = anim.tracks.filter((t) => !t.exact);
  const worst = sampled.reduce((m, t) => Math.max(m, t.worstError), 0);
  const parts = [
    `Imported ${name} (Lottie ${anim.version}): ${plural(paths.length, 'path')}, ${plural(subs, 'subpath')}`,
    inGraph.length ? `Graph: ${inGraph.join(', ')}` : 'Graph: no animated rotation or scale',
    others.length
      ? `not in Graph: ${others.length} animated track${others.length === 1 ? '' : 's'} (${others
          .slice(0, 3)
          .map((t) => t.name)
          .join(', ')}${others.length > 3 ? ', …' : ''})`
      : '',
    sampled.length ? `sampled: ${plural(sampled.length, 'track')} (worst ${worst.toPrecision(2)} px)` : '',
    anim.skipped.length
      ? `skipped: ${anim.skipped.length} (${[...new Set(anim.skipped.map((s) => s.what))].slice(0, 4).join(', ')})`
      : '',
  ];
  return {
    session: {
      ...current,
      content: { doc, selection: null },
      mode: 'spline',
      views: { ...current.views, spline: null, graph: null },
      graph: null,
    },
    label: parts.filter((p) => p !== '').join('; '),
  };
}

/** The visible paths of a document as library paths (subpaths with a segment); hidden and empty ones left out. */
function visiblePaths(paths: readonly PathModel[]): HermitePath[] {
  const out: HermitePath[] = [];
  for (const p of paths) {
    if (!p.visible) continue;
    const splines = p.subpaths.map((s) => built(s).spline).filter((s): s is HermiteSpline => s !== null);
    if (splines.length) out.push(new HermitePath(splines, { fillRule: p.fillRule }));
  }
  return out;
}

/** A constant track (one key). */
const constant = (v: readonly number[]) => new KeyframeTrack({ times: [0], values: [v] });

/** The keys as a track of `dims` equal dimensions, values and slopes times `factor`, with the channel's wrap. */
function channelTrack(keys: readonly TrackKey[], dims: number, factor: number): KeyframeTrack | null {
  if (keys.length === 0) return null;
  const track = buildTrack(keys);
  if (!track) return constant(Array(dims).fill(keys[0]!.v * factor));
  const rep = (x: number) => Array(dims).fill(x * factor);
  return new KeyframeTrack({
    times: keys.map((k) => k.t),
    values: keys.map((k) => rep(k.v)),
    inTangents: keys.map((_, i) => rep(track.inTangent(i)[0]!)),
    outTangents: keys.map((_, i) => rep(track.outTangent(i)[0]!)),
    inWeights: keys.map((_, i) => track.weights(i)[0]),
    outWeights: keys.map((_, i) => track.weights(i)[1]),
    interpolation: keys.map((k) => k.interp),
    tangentMode: keys.map((k) => (k.mode === 'weighted' ? 'weighted' : 'broken')),
  });
}

/** The parts of the written Lottie JSON that the export reads or styles. */
interface StyledLottie {
  meta?: { hermite?: { tracks?: { written: string }[] } };
  layers?: { shapes?: { it?: { ty?: string; o?: { k: number } }[] }[] }[];
}

/** The editor's colours, as Lottie's RGBA in 0…1 (#1f2a44). */
const INK = [0x1f / 255, 0x2a / 255, 0x44 / 255, 1];

/**
 * Styles the written groups as the SVG export draws paths: a 3 px round stroke, and a light fill (12 %) only for a
 * path with a closed subpath (the writer fills every group opaque black). The fill item stays, with its fill rule.
 */
function stylePaths(json: StyledLottie, paths: readonly HermitePath[]): void {
  const groups = (json.layers ?? []).flatMap((l) => l.shapes ?? []);
  groups.forEach((g, i) => {
    const items = g.it;
    const fill = items?.find((x) => x.ty === 'fl') as { c?: { k: number[] }; o?: { k: number } } | undefined;
    if (!items || !fill) return;
    const closed = paths[i]?.subpaths.some((s) => s.closed) ?? false;
    fill.c = { ...fill.c, k: INK } as { k: number[] };
    fill.o = { ...fill.o, k: closed ? 12 : 0 } as { k: number };
    const stroke = { ty: 'st', c: { a: 0, k: INK }, o: { a: 0, k: 100 }, w: { a: 0, k: 3 }, lc: 2, lj: 2, ml: 4 };
    items.splice(items.indexOf(fill as (typeof items)[number]) + 1, 0, stroke as (typeof items)[number]);
  });
}

/** What {@link exportLottie} returns: the Lottie JSON and a line for the status. */
export interface LottieExport {
  readonly json: object;
  readonly label: string;
}

/**
 * The document as a Lottie file (module header): visible paths as static shapes, rotation and scale channels as
 * the layer's rotation and scale; keys before 0 s are shifted to start at 0 (Lottie frames start at 0). Null when
 * no visible path has a segment.
 * @throws the library's error when the animation cannot be written.
 */
export function exportLottie(doc: Doc): LottieExport | null {
  const paths = visiblePaths(doc.paths);
  if (paths.length === 0) return null;
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = Number.NEGATIVE_INFINITY;
  for (const p of paths) {
    const { min, max } = p.bounds();
    x0 = Math.min(x0, min[0]!);
    y0 = Math.min(y0, min[1]!);
    x1 = Math.max(x1, max[0]!);
    y1 = Math.max(y1, max[1]!);
  }
  const a = doc.animation;
  // Room for the paths turned and scaled about their centre: the half-diagonal times the largest scale key.
  const grow = Math.max(1, ...a.scale.map((k) => Math.abs(k.v)));
  const turns = a.rotation.some((k) => k.v !== 0);
  const half = [(x1 - x0) / 2, (y1 - y0) / 2];
  const reach = turns ? [Math.hypot(half[0]!, half[1]!), Math.hypot(half[0]!, half[1]!)] : half;
  const margin = Math.max(16, 0.1 * Math.max(x1 - x0, y1 - y0));
  const width = Math.ceil(2 * grow * reach[0]! + 2 * margin);
  const height = Math.ceil(2 * grow * reach[1]! + 2 * margin);
  const centre = [(x0 + x1) / 2, (y0 + y1) / 2];
  const start = Math.min(0, animationRange(a)[0]);
  const shift = (keys: readonly TrackKey[]) => (start === 0 ? keys : keys.map((k) => ({ ...k, t: k.t - start })));
  const tracks = new Map<string, KeyframeTrack>([
    [`${LOTTIE_LAYER}/anchor`, constant(centre)],
    [`${LOTTIE_LAYER}/position`, constant([width / 2, height / 2])],
  ]);
  const rotation = channelTrack(shift(a.rotation), 1, 1);
  const scale = channelTrack(shift(a.scale), 2, 100);
  if (rotation) tracks.set(`${LOTTIE_LAYER}/rotation`, rotation);
  if (scale) tracks.set(`${LOTTIE_LAYER}/scale`, scale);
  const name = doc.title || 'Hermite';
  const clip = new Clip({ name, tracks });
  const json = toLottie(
    { clip, name, paths: paths.map((path) => ({ layer: LOTTIE_LAYER, path })) },
    { frameRate: LOTTIE_EXPORT_FPS, width, height },
  ) as unknown as StyledLottie;
  stylePaths(json, paths);
  const report = json.meta?.hermite?.tracks ?? [];
  const notExact = report.filter((r) => r.written !== 'exact' && r.written !== 'split').length;
  const channels = [rotation ? 'rotation' : '', scale ? 'scale' : ''].filter((x) => x !== '');
  const label = [
    `Exported the Lottie file: ${plural(paths.length, 'path')}`,
    channels.length ? `animated ${channels.join(' and ')}` : 'no animated channel',
    notExact ? `${plural(notExact, 'track')} sampled or skipped (meta.hermite.tracks)` : '',
    a.progress.length > 1 ? 'the progress channel is not a layer property and was not written' : '',
    start < 0 ? `shifted by ${-start} s (Lottie frames start at 0)` : '',
  ];
  return { json, label: label.filter((x) => x !== '').join('; ') };
}
