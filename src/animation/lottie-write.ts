/**
 * The Lottie writer: a clip's transform tracks and static shape paths as a minimal Lottie (Bodymovin 5) document that
 * lottie-web plays.
 *
 * Tracks are named `'<layer>/<property>'` as `fromLottie` names them: `anchor`, `position` (or `position.x`, `.y`,
 * `.z`), `scale` (percent), `rotation` (degrees), `opacity` (0–100). Each Hermite, linear or weighted segment is one
 * Lottie key with a cubic Bézier easing per value dimension (`lottie-keys.ts`, exact up to rounding: weights
 * w⁺ = o.x, w⁻ = 1 − i.x, o.y = h·s⁺·w⁺/Δv, i.y = 1 − h·s⁻·w⁻/Δv). Positions are written as separated dimensions, so
 * that each keeps its own easing without a spatial path. Step segments are hold keys. A dimension with Δv = 0 and
 * non-zero slopes cannot be eased (Lottie's handles are fractions of Δv); such a segment is split at 0.4142 of its
 * interval into pieces that can, with the track's value and velocity at the split: exact for a Hermite segment (a
 * cubic restricted to a sub-interval is the Hermite cubic of its end values and slopes), and for a weighted one
 * refined until within `tolerance` at the check points (then reported as sampled, with the worst error).
 * Quaternion tracks, other wrap modes than clamp, and names outside this convention are reported, not written.
 * @module
 */
import type { Clip } from './clip.ts';
import type { KeyframeTrack } from './keyframe-track.ts';
import type { LottieSubpath } from './lottie-shapes.ts';

/** What happened to one track. */
export interface LottieTrackReport {
  /** The clip track's name. */
  readonly name: string;
  /** `'exact'` (up to rounding), `'split'` (exact, with added keys), `'sampled'` or `'skipped'`. */
  readonly written: 'exact' | 'split' | 'sampled' | 'skipped';
  /** Lottie keys written. */
  readonly keys: number;
  /** Sampled tracks: the worst difference found at the check points (the track's units). */
  readonly worstError: number;
  /** Why a track was skipped, or what was not written (wrap modes). */
  readonly reason?: string;
}

/** A static shape for the writer: subpaths in Hermite form on uniform knots (`lottie-shapes.ts`), and a fill rule. */
export interface LottieShapeInput {
  readonly layer: string;
  readonly fillRule: 'nonzero' | 'evenodd';
  /** Per subpath, its Bézier segments flat: for segment k, 8 numbers B0, B1, B2, B3 (x, y each). */
  readonly beziers: readonly { readonly flat: ArrayLike<number>; readonly closed: boolean }[];
}

/** Options of the writer. */
export interface LottieWriteOptions {
  readonly frameRate: number;
  readonly width: number;
  readonly height: number;
  readonly tolerance: number;
  readonly name: string;
}

const SPLIT_AT = 0.4142;
const MAX_SPLIT_DEPTH = 12;
const CHECKS = 8;
const PROPERTIES = new Set([
  'anchor',
  'position',
  'position.x',
  'position.y',
  'position.z',
  'scale',
  'rotation',
  'opacity',
]);

interface Piece {
  t0: number;
  t1: number;
  v0: Float64Array;
  v1: Float64Array;
  m0: Float64Array;
  m1: Float64Array;
  w0: number;
  w1: number;
  hold: boolean;
}

const round = (x: number) => x + 0;

/** The Lottie keys of dimensions `dims` of a vector track (module header), and whether they were exact/split/sampled. */
function keysOf(track: KeyframeTrack, dims: readonly number[], frameRate: number, tolerance: number) {
  const n = track.keyCount;
  const times = track.times;
  const interp = track.interpolation;
  let how: 'exact' | 'split' | 'sampled' = 'exact';
  let worst = 0;
  const pieces: Piece[] = [];
  /** Key k's value and its outgoing or incoming tangent (a segment's ends are keys; splits evaluate the track). */
  const at = (k: number, side: 'out' | 'in') => ({
    v: track.keyValue(k),
    m: side === 'out' ? track.outTangent(k) : track.inTangent(k),
  });
  /** The worst difference between a Hermite piece and the (weighted) track, at the check points. */
  const measure = (p: Piece) => {
    const h = p.t1 - p.t0;
    let error = 0;
    for (let c = 1; c <= CHECKS; c++) {
      const f = c / (CHECKS + 1);
      const v = track.value(p.t0 + f * h);
      const f2 = f * f;
      const f3 = f2 * f;
      for (const j of dims) {
        const hv =
          (2 * f3 - 3 * f2 + 1) * p.v0[j]! +
          (f3 - 2 * f2 + f) * h * p.m0[j]! +
          (-2 * f3 + 3 * f2) * p.v1[j]! +
          (f3 - f2) * h * p.m1[j]!;
        error = Math.max(error, Math.abs(hv - v[j]!));
      }
    }
    return error;
  };
  const split = (p: Piece, weighted: boolean, depth: number) => {
    const representable = dims.every((j) => p.v1[j] !== p.v0[j] || (p.m0[j] === 0 && p.m1[j] === 0));
    // A weighted segment's pieces are Hermite (⅓ weights): kept once within the tolerance of the track.
    const error = weighted && depth > 0 ? measure(p) : 0;
    if ((representable && error <= tolerance) || depth >= MAX_SPLIT_DEPTH) {
      worst = Math.max(worst, error);
      pieces.push(p);
      return;
    }
    how = weighted ? 'sampled' : how === 'exact' ? 'split' : how;
    const tm = p.t0 + SPLIT_AT * (p.t1 - p.t0);
    const mid = { v: track.value(tm), m: track.velocity(tm) };
    split({ ...p, t1: tm, v1: mid.v, m1: mid.m, w0: weighted ? 1 / 3 : p.w0, w1: 1 / 3 }, weighted, depth + 1);
    split({ ...p, t0: tm, v0: mid.v, m0: mid.m, w0: 1 / 3, w1: weighted ? 1 / 3 : p.w1 }, weighted, depth + 1);
  };
  for (let k = 0; k + 1 < n; k++) {
    const a = at(k, 'out');
    const b = at(k + 1, 'in');
    const w0 = track.weights(k)[1];
    const w1 = track.weights(k + 1)[0];
    const hold = interp[k] === 'step';
    const linear = interp[k] === 'linear';
    const weighted = !linear && (track.tangentModes[k] === 'weighted' || track.tangentModes[k + 1] === 'weighted');
    const p: Piece = { t0: times[k]!, t1: times[k + 1]!, v0: a.v, v1: b.v, m0: a.m, m1: b.m, w0, w1, hold };
    if (linear) {
      // A linear segment is the Hermite cubic with both slopes equal to the chord's, and ⅓ weights.
      const h = p.t1 - p.t0;
      p.m0 = p.v0.map((v, j) => (p.v1[j]! - v) / h);
      p.m1 = p.m0;
      p.w0 = 1 / 3;
      p.w1 = 1 / 3;
    }
    if (hold || linear) pieces.push(p);
    else split(p, weighted && !(w0 === 1 / 3 && w1 === 1 / 3), 0);
  }
  const value = (v: Float64Array) => dims.map((j) => round(v[j]!));
  const keys: object[] = pieces.map((p) => {
    if (p.hold) return { t: round(p.t0 * frameRate), s: value(p.v0), h: 1 };
    const h = p.t1 - p.t0;
    const oy = dims.map((j) => {
      const dv = p.v1[j]! - p.v0[j]!;
      return dv === 0 ? p.w0 : round((h * p.m0[j]! * p.w0) / dv);
    });
    const iy = dims.map((j) => {
      const dv = p.v1[j]! - p.v0[j]!;
      return dv === 0 ? 1 - p.w1 : round(1 - (h * p.m1[j]! * p.w1) / dv);
    });
    return {
      t: round(p.t0 * frameRate),
      s: value(p.v0),
      o: { x: dims.map(() => round(p.w0)), y: oy },
      i: { x: dims.map(() => round(1 - p.w1)), y: iy },
    };
  });
  keys.push({ t: round(times[n - 1]! * frameRate), s: value(track.keyValue(n - 1)) });
  return { keys, how, worst };
}

/** A Lottie property `{ a, k }` of dimensions `dims` of a track; `scalar` writes 1-D values as numbers. */
function propertyOf(track: KeyframeTrack, dims: readonly number[], o: LottieWriteOptions, scalar: boolean) {
  if (track.keyCount === 1) {
    const v = track.keyValue(0);
    const values = dims.map((j) => round(v[j]!));
    return { prop: { a: 0, k: scalar ? values[0] : values }, how: 'exact' as const, worst: 0, keys: 1 };
  }
  const { keys, how, worst } = keysOf(track, dims, o.frameRate, o.tolerance);
  if (scalar) for (const key of keys as { s: number[] | number }[]) key.s = key.s as number[];
  return { prop: { a: 1, k: keys }, how, worst, keys: keys.length };
}

/** The writer (module header): returns the Lottie object and the per-track report. */
export function writeLottie(clip: Clip | null, shapes: readonly LottieShapeInput[], o: LottieWriteOptions) {
  const report: LottieTrackReport[] = [];
  const layers = new Map<string, Map<string, KeyframeTrack>>();
  for (const [name, track] of clip?.tracks ?? []) {
    const cut = name.lastIndexOf('/');
    const property = name.slice(cut + 1);
    const skip = (reason: string) => report.push({ name, written: 'skipped', keys: 0, worstError: 0, reason });
    if (cut <= 0 || !PROPERTIES.has(property)) {
      skip('not a <layer>/<anchor|position|scale|rotation|opacity> track');
      continue;
    }
    if (track.kind === 'rotation') {
      skip('quaternion tracks are not written; give the rotation as a 1-D track in degrees');
      continue;
    }
    const layer = name.slice(0, cut);
    if (!layers.has(layer)) layers.set(layer, new Map());
    layers.get(layer)!.set(property, track);
  }
  for (const s of shapes) if (!layers.has(s.layer)) layers.set(s.layer, new Map());
  const duration = Math.max(clip?.duration ?? 0, 1 / o.frameRate);
  const op = Math.max(1, Math.ceil(duration * o.frameRate - 1e-9));
  const out: object[] = [];
  let index = 1;
  for (const [layer, props] of layers) {
    const ks: Record<string, object> = {
      a: { a: 0, k: [0, 0, 0] },
      p: { a: 0, k: [0, 0, 0] },
      s: { a: 0, k: [100, 100, 100] },
      r: { a: 0, k: 0 },
      o: { a: 0, k: 100 },
    };
    const write = (
      property: string,
      key: string,
      dims: number[],
      scalar: boolean,
      into: Record<string, object> = ks,
    ) => {
      const track = props.get(property)!;
      const r = propertyOf(track, dims, o, scalar);
      into[key] = r.prop;
      const name = `${layer}/${property}`;
      const wrap = track.wrap;
      const reason =
        wrap.before !== 'clamp' || wrap.after !== 'clamp' ? 'wrap modes are not written (Lottie clamps)' : undefined;
      if (!report.some((x) => x.name === name)) {
        report.push({ name, written: r.how, keys: r.keys, worstError: r.worst, ...(reason ? { reason } : {}) });
      }
    };
    const dimsOf = (property: string) => Array.from({ length: props.get(property)!.dimension }, (_, j) => j);
    for (const [property, key] of [
      ['anchor', 'a'],
      ['scale', 's'],
    ] as const)
      if (props.has(property)) write(property, key, dimsOf(property), false);
    for (const [property, key] of [
      ['rotation', 'r'],
      ['opacity', 'o'],
    ] as const)
      if (props.has(property)) write(property, key, [0], true);
    const separated: Record<string, object> = { s: true as unknown as object };
    let hasPosition = false;
    if (props.has('position')) {
      const d = props.get('position')!.dimension;
      for (let j = 0; j < Math.min(d, 3); j++) write('position', 'xyz'[j]!, [j], true, separated);
      hasPosition = true;
    }
    for (const axis of ['x', 'y', 'z']) {
      if (props.has(`position.${axis}`)) {
        write(`position.${axis}`, axis, [0], true, separated);
        hasPosition = true;
      }
    }
    if (hasPosition) {
      separated.x ??= { a: 0, k: 0 };
      separated.y ??= { a: 0, k: 0 };
      ks.p = separated;
    }
    const items: object[] = [];
    for (const s of shapes.filter((x) => x.layer === layer)) {
      const it: object[] = s.beziers.map((b) => ({ ty: 'sh', ks: { a: 0, k: bezierShape(b.flat, b.closed) } }));
      it.push({ ty: 'fl', c: { a: 0, k: [0, 0, 0, 1] }, o: { a: 0, k: 100 }, r: s.fillRule === 'evenodd' ? 2 : 1 });
      it.push({
        ty: 'tr',
        p: { a: 0, k: [0, 0] },
        a: { a: 0, k: [0, 0] },
        s: { a: 0, k: [100, 100] },
        r: { a: 0, k: 0 },
        o: { a: 0, k: 100 },
      });
      items.push({ ty: 'gr', nm: s.layer, it });
    }
    out.push({ ddd: 0, ind: index++, ty: 4, nm: layer, sr: 1, ks, ao: 0, shapes: items, ip: 0, op, st: 0, bm: 0 });
  }
  const lottie = {
    v: '5.7.0',
    fr: o.frameRate,
    ip: 0,
    op,
    w: o.width,
    h: o.height,
    nm: o.name,
    ddd: 0,
    assets: [],
    layers: out,
    meta: { g: 'hermite', hermite: { tracks: report } },
  };
  return { lottie, report };
}

/** A Lottie path `{ v, i, o, c }` from flat Bézier segments (8 numbers each; closed: the last ends at the first). */
function bezierShape(flat: ArrayLike<number>, closed: boolean) {
  const segments = flat.length / 8;
  const count = closed ? segments : segments + 1;
  const v: number[][] = [];
  const i: number[][] = [];
  const o: number[][] = [];
  for (let k = 0; k < count; k++) {
    const b = 8 * Math.min(k, segments - 1);
    const atEnd = !closed && k === segments;
    const px = atEnd ? flat[b + 6]! : flat[b]!;
    const py = atEnd ? flat[b + 7]! : flat[b + 1]!;
    v.push([round(px), round(py)]);
    o.push(atEnd ? [0, 0] : [round(flat[b + 2]! - px), round(flat[b + 3]! - py)]);
    const prev = k === 0 ? (closed ? segments - 1 : -1) : k - 1;
    i.push(prev < 0 ? [0, 0] : [round(flat[8 * prev + 4]! - px), round(flat[8 * prev + 5]! - py)]);
  }
  return { c: closed, v, i, o };
}

/** Re-exported for the facade: a subpath's type. */
export type { LottieSubpath };
