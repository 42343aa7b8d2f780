/**
 * Lottie shape layers → subpath data: every path (`sh`), ellipse (`el`) and square-cornered rectangle (`rc`) of a
 * group, with the group's static transforms applied exactly and its fill rule (`fl.r`: 1 nonzero, 2 evenodd).
 *
 * A Lottie path is vertices v_k with in and out handles i_k, o_k relative to them; its segment k is the Bézier
 * (v_k, v_k + o_k, v_{k+1} + i_{k+1}, v_{k+1}). As a Hermite spline on the knots 0, 1, 2, … that is
 * out_k = 3·o_k and in_{k+1} = −3·i_{k+1} (docs/formulas.md F2), exact up to rounding. An animated path (`ks.a = 1`)
 * is a vector track of the flat (v, i, o) coordinates of its vertices, with the keys' easing (lottie-web
 * interpolates every coordinate with the first dimension's easing), so it is exact as well. Ellipses are lottie-web's
 * own four cubics (handle factor 0.5519), so they match what it draws.
 * @module
 */
import { indexPath, type JSONObject, keyPath } from '../io/json-read.ts';
import { KeyframeTrack } from './keyframe-track.ts';
import { isAnimated, type LottieContext, numbers, readKeys } from './lottie-json.ts';
import { type LottieKey, lottieKeysToTrack } from './lottie-keys.ts';

/** lottie-web's handle factor for ellipses (its `roundCorner`). */
export const LOTTIE_ELLIPSE_HANDLE = 0.5519;

/** One subpath in Hermite form on the knots 0, 1, …, n − 1 (closed: n). */
export interface LottieSubpath {
  readonly points: number[][];
  readonly inTangents: number[][];
  readonly outTangents: number[][];
  readonly closed: boolean;
}

/** The flat (v, i, o) vertex data of one Lottie path: 6 numbers per vertex. */
export interface LottieVertices {
  readonly flat: number[];
  readonly closed: boolean;
}

/** One group of a shape layer. */
export interface LottieShapeData {
  /** `'<layer>/<group name>'`. */
  readonly name: string;
  /** Index into the result's layers. */
  readonly layer: number;
  readonly fillRule: 'nonzero' | 'evenodd';
  /** The group's static transform [a, b, c, d, e, f] (SVG order), already applied to `subpaths`. */
  readonly transform: readonly number[];
  /** The subpaths (animated ones at their first key). */
  readonly subpaths: readonly LottieSubpath[];
  /** Per subpath, the clip track of its animated vertices, or null. */
  readonly tracks: readonly (string | null)[];
  readonly closed: readonly boolean[];
}

const IDENTITY = [1, 0, 0, 1, 0, 0];

function multiply(m: readonly number[], n: readonly number[]): number[] {
  return [
    m[0]! * n[0]! + m[2]! * n[1]!,
    m[1]! * n[0]! + m[3]! * n[1]!,
    m[0]! * n[2]! + m[2]! * n[3]!,
    m[1]! * n[2]! + m[3]! * n[3]!,
    m[0]! * n[4]! + m[2]! * n[5]! + m[4]!,
    m[1]! * n[4]! + m[3]! * n[5]! + m[5]!,
  ];
}

/**
 * The matrix of a Lottie transform: translate(p)·rotate(r degrees, clockwise on screen)·scale(s/100)·translate(−a),
 * as lottie-web composes it (2-D).
 */
export function lottieTransformMatrix(a: ArrayLike<number>, p: ArrayLike<number>, s: ArrayLike<number>, r: number) {
  const rad = (r * Math.PI) / 180;
  const cos = Math.cos(rad);
  const sin = Math.sin(rad);
  const sx = (s[0] ?? 100) / 100;
  const sy = (s[1] ?? 100) / 100;
  const m = [cos * sx, sin * sx, -sin * sy, cos * sy, 0, 0];
  const ax = a[0] ?? 0;
  const ay = a[1] ?? 0;
  m[4] = (p[0] ?? 0) - (m[0]! * ax + m[2]! * ay);
  m[5] = (p[1] ?? 0) - (m[1]! * ax + m[3]! * ay);
  return m;
}

/** The Hermite subpath of flat (v, i, o) vertex data under the affine map m (points by m, tangents by its linear part). */
export function subpathOf(flat: ArrayLike<number>, closed: boolean, m: readonly number[] = IDENTITY): LottieSubpath {
  const n = flat.length / 6;
  const map = (x: number, y: number, w: number) => [
    m[0]! * x + m[2]! * y + w * m[4]!,
    m[1]! * x + m[3]! * y + w * m[5]!,
  ];
  const points: number[][] = [];
  const inTangents: number[][] = [];
  const outTangents: number[][] = [];
  for (let k = 0; k < n; k++) {
    const b = 6 * k;
    points.push(map(flat[b]!, flat[b + 1]!, 1));
    inTangents.push(map(-3 * flat[b + 2]!, -3 * flat[b + 3]!, 0));
    outTangents.push(map(3 * flat[b + 4]!, 3 * flat[b + 5]!, 0));
  }
  return { points, inTangents, outTangents, closed };
}

function readVertices(
  c: LottieContext,
  value: unknown,
  path: string,
  limit: number,
  closedDefault = false,
): LottieVertices {
  const shape = c.reader.object(Array.isArray(value) ? value[0] : value, path, 'a path object {v, i, o, c}');
  const read = (key: string) => {
    const list = c.reader.array(
      c.reader.required(shape, path, key, 'vertex data'),
      keyPath(path, key),
      limit,
      'vertices',
      'LOTTIE_LIMITS.maxVertices',
    );
    return list.map((p, i) => {
      const xy = numbers(c, p, indexPath(keyPath(path, key), i));
      if (xy.length < 2) throw c.reader.rangeError(indexPath(keyPath(path, key), i), 'must be a point [x, y]');
      return xy;
    });
  };
  const v = read('v');
  const i = read('i');
  const o = read('o');
  if (i.length !== v.length || o.length !== v.length) {
    throw c.reader.rangeError(path, `has ${v.length} vertices, ${i.length} in and ${o.length} out handles`);
  }
  const flat: number[] = [];
  for (let k = 0; k < v.length; k++) flat.push(v[k]![0]!, v[k]![1]!, i[k]![0]!, i[k]![1]!, o[k]![0]!, o[k]![1]!);
  // Bodymovin 4 writes the closedness on the `sh` item (`closed`), 5 on the path (`c`).
  const closed = c.reader.get(shape, 'c');
  return { flat, closed: closed === undefined ? closedDefault : closed === true };
}

function staticValue(c: LottieContext, tr: JSONObject, key: string, path: string, fallback: number[]): number[] {
  const v = c.reader.get(tr, key);
  if (v === undefined) return fallback;
  const o = c.reader.object(v, keyPath(path, key));
  if (isAnimated(c, o)) {
    c.skipped.push({ path: keyPath(path, key), what: 'animated group transform', reason: 'the first key is used' });
    const first = c.reader.object((c.reader.get(o, 'k') as unknown[])[0], keyPath(keyPath(path, key), 'k'));
    return numbers(c, c.reader.get(first, 's'), keyPath(path, key));
  }
  return numbers(c, c.reader.get(o, 'k'), keyPath(keyPath(path, key), 'k'));
}

/** Reads the shapes of a shape layer (module header) into groups and the tracks of their animated paths. */
export function readShapes(
  c: LottieContext,
  value: unknown,
  path: string,
  layer: number,
  layerName: string,
  limits: { readonly maxVertices: number; readonly maxGroupDepth: number; readonly maxKeys: number },
) {
  const shapes: LottieShapeData[] = [];
  const tracks = new Map<string, KeyframeTrack>();
  let counter = 0;
  const walk = (
    items: unknown,
    at: string,
    outer: readonly number[],
    inherited: 'nonzero' | 'evenodd',
    depth: number,
    name: string,
  ) => {
    if (depth > limits.maxGroupDepth)
      throw c.reader.rangeError(at, 'nests shape groups deeper than LOTTIE_LIMITS.maxGroupDepth');
    const list = c.reader.array(items ?? [], at, 100_000, 'shape items', '100000');
    const objects = list.map((x, i) => c.reader.object(x, indexPath(at, i)));
    let matrix = outer;
    let fillRule = inherited;
    objects.forEach((o, i) => {
      const p = indexPath(at, i);
      const ty = c.reader.get(o, 'ty');
      if (ty === 'tr') {
        const a = staticValue(c, o, 'a', p, [0, 0]);
        const pos = staticValue(c, o, 'p', p, [0, 0]);
        const s = staticValue(c, o, 's', p, [100, 100]);
        const r = staticValue(c, o, 'r', p, [0])[0]!;
        matrix = multiply(outer, lottieTransformMatrix(a, pos, s, r));
      } else if (ty === 'fl' || ty === 'gf') {
        fillRule = c.reader.get(o, 'r') === 2 ? 'evenodd' : 'nonzero';
      }
    });
    const subpaths: LottieSubpath[] = [];
    const trackNames: (string | null)[] = [];
    const closed: boolean[] = [];
    objects.forEach((o, i) => {
      const p = indexPath(at, i);
      const ty = c.reader.get(o, 'ty');
      const hidden = c.reader.get(o, 'hd') === true;
      if (hidden) return;
      if (ty === 'gr') {
        const nm = c.reader.get(o, 'nm');
        walk(
          c.reader.get(o, 'it'),
          keyPath(p, 'it'),
          matrix,
          fillRule,
          depth + 1,
          typeof nm === 'string' ? nm : `group ${i}`,
        );
      } else if (ty === 'sh') {
        const ks = c.reader.object(c.reader.required(o, p, 'ks', 'the path'), keyPath(p, 'ks'));
        if (isAnimated(c, ks)) {
          const { keys } = readKeys(c, c.reader.get(ks, 'k'), keyPath(keyPath(p, 'ks'), 'k'), (v, q) =>
            readVertices(c, v, q, limits.maxVertices, c.reader.get(o, 'closed') === true),
          );
          const first = keys[0]!.s;
          keys.forEach((key, k) => {
            if (key.s.flat.length !== first.flat.length) {
              throw c.reader.rangeError(
                indexPath(keyPath(keyPath(p, 'ks'), 'k'), k),
                `has ${key.s.flat.length / 6} vertices, key 0 has ${first.flat.length / 6}`,
              );
            }
          });
          const flatKeys: LottieKey[] = keys.map((key) => ({ ...key, s: key.s.flat }));
          const trackName = `${layerName}/path ${counter++}`;
          const dims = first.flat.map((_, j) => j);
          // lottie-web eases every vertex coordinate with the first dimension's handles.
          const firstOnly = flatKeys.map((key) =>
            key.o && key.i
              ? { ...key, o: { x: [key.o.x[0]!], y: [key.o.y[0]!] }, i: { x: [key.i.x[0]!], y: [key.i.y[0]!] } }
              : key,
          );
          tracks.set(trackName, new KeyframeTrack(lottieKeysToTrack(firstOnly, dims, c.frameRate)));
          subpaths.push(subpathOf(first.flat, first.closed, matrix));
          trackNames.push(trackName);
          closed.push(first.closed);
        } else {
          const v = readVertices(
            c,
            c.reader.get(ks, 'k'),
            keyPath(keyPath(p, 'ks'), 'k'),
            limits.maxVertices,
            c.reader.get(o, 'closed') === true,
          );
          subpaths.push(subpathOf(v.flat, v.closed, matrix));
          trackNames.push(null);
          closed.push(v.closed);
        }
      } else if (ty === 'el' || ty === 'rc') {
        const pos = c.reader.object(c.reader.required(o, p, 'p', 'the centre'), keyPath(p, 'p'));
        const size = c.reader.object(c.reader.required(o, p, 's', 'the size'), keyPath(p, 's'));
        const round = ty === 'rc' ? c.reader.get(o, 'r') : undefined;
        const rounded = round !== undefined && c.reader.get(c.reader.object(round, keyPath(p, 'r')), 'k') !== 0;
        if (isAnimated(c, pos) || isAnimated(c, size) || rounded) {
          c.skipped.push({
            path: p,
            what: `${ty === 'el' ? 'ellipse' : 'rectangle'}`,
            reason: 'animated or rounded primitive shapes are not read',
          });
          return;
        }
        const [x, y] = numbers(c, c.reader.get(pos, 'k'), keyPath(keyPath(p, 'p'), 'k'));
        const [w, h] = numbers(c, c.reader.get(size, 'k'), keyPath(keyPath(p, 's'), 'k'));
        const reversed = c.reader.get(o, 'd') === 3;
        const flat =
          ty === 'el' ? ellipseFlat(x!, y!, w! / 2, h! / 2, reversed) : rectFlat(x!, y!, w! / 2, h! / 2, reversed);
        subpaths.push(subpathOf(flat, true, matrix));
        trackNames.push(null);
        closed.push(true);
      } else if (ty !== 'tr' && ty !== 'fl' && ty !== 'gf' && ty !== 'st' && ty !== 'gs') {
        c.skipped.push({ path: p, what: `shape item "${String(ty)}"`, reason: 'this shape item is not read' });
      }
    });
    if (subpaths.length > 0) {
      shapes.push({
        name: `${layerName}/${name}`,
        layer,
        fillRule,
        transform: matrix,
        subpaths,
        tracks: trackNames,
        closed,
      });
    }
  };
  walk(value, path, IDENTITY, 'nonzero', 0, 'shapes');
  return { shapes, tracks };
}

/** lottie-web's ellipse: four vertices from the top, clockwise on screen unless reversed (`d: 3`), flat (v, i, o). */
function ellipseFlat(x: number, y: number, rx: number, ry: number, reversed: boolean): number[] {
  const k = LOTTIE_ELLIPSE_HANDLE;
  const sx = reversed ? -1 : 1;
  const v = [
    [x, y - ry, -sx * rx * k, 0, sx * rx * k, 0],
    [x + sx * rx, y, 0, -ry * k, 0, ry * k],
    [x, y + ry, sx * rx * k, 0, -sx * rx * k, 0],
    [x - sx * rx, y, 0, ry * k, 0, -ry * k],
  ];
  return v.flat();
}

/** A square-cornered rectangle from the top-right corner, clockwise on screen unless reversed. */
function rectFlat(x: number, y: number, hw: number, hh: number, reversed: boolean): number[] {
  const corners = [
    [x + hw, y - hh],
    [x + hw, y + hh],
    [x - hw, y + hh],
    [x - hw, y - hh],
  ];
  const order = reversed ? [0, 3, 2, 1] : [0, 1, 2, 3];
  return order.flatMap((k) => [corners[k]![0]!, corners[k]![1]!, 0, 0, 0, 0]);
}
