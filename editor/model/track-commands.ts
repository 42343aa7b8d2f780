/**
 * The commands on the keys of Graph mode's animation: pure functions from one {@link Content} to the next (an
 * {@link Edit}, or null when nothing changes), as in `commands.ts`. Keys stay in strictly increasing time: moved
 * keys are kept between their unselected neighbours, {@link KEY_GAP} apart.
 * @module
 */
import type { TrackWrap, WrapMode } from 'hermite';
import type { Edit } from './commands.ts';
import { KEY_GAP, keySelection, makeKey, resolvedSlopes } from './track.ts';
import {
  type Channel,
  type Content,
  type KeyInterp,
  type KeyMode,
  MANUAL_KEY_MODES,
  type Selection,
  type TrackKey,
} from './types.ts';

export const keyName = (channel: Channel, i: number) => `${channel} key ${i}`;

function keysLabel(channel: Channel, indices: readonly number[]): string {
  return indices.length === 1 ? keyName(channel, indices[0]!) : `${indices.length} ${channel} keys`;
}

function withKeys(
  c: Content,
  channel: Channel,
  keys: readonly TrackKey[],
  label: string,
  selection: Selection = c.selection,
): Edit {
  const animation = { ...c.doc.animation, [channel]: keys };
  return { content: { doc: { ...c.doc, animation }, selection }, label };
}

/**
 * The range [lo, hi] of time offsets that keeps the moved keys strictly between their unmoved neighbours
 * (KEY_GAP apart); moved keys keep their own order because they all shift by the same offset.
 */
export function timeShiftRange(keys: readonly TrackKey[], indices: readonly number[]): [number, number] {
  const moved = new Set(indices);
  let lo = Number.NEGATIVE_INFINITY;
  let hi = Number.POSITIVE_INFINITY;
  for (const i of moved) {
    const k = keys[i];
    if (!k) continue;
    const left = keys[i - 1];
    const right = keys[i + 1];
    if (left && !moved.has(i - 1)) lo = Math.max(lo, left.t + KEY_GAP - k.t);
    if (right && !moved.has(i + 1)) hi = Math.min(hi, right.t - KEY_GAP - k.t);
  }
  return [lo, hi];
}

/**
 * Moves keys of `base` (the channel's keys when the gesture started) by (dt, dv); dt is clamped to
 * {@link timeShiftRange}. Returns null when nothing would change.
 */
export function moveKeys(
  c: Content,
  channel: Channel,
  base: readonly TrackKey[],
  indices: readonly number[],
  dt: number,
  dv: number,
): Edit | null {
  if (!indices.length || !Number.isFinite(dt) || !Number.isFinite(dv)) return null;
  const [lo, hi] = timeShiftRange(base, indices);
  const shift = Math.max(lo, Math.min(hi, dt));
  const moved = new Set(indices);
  const next = base.map((k, i) => (moved.has(i) ? { ...k, t: k.t + shift, v: k.v + dv } : k));
  const current = c.doc.animation[channel];
  if (next.length === current.length && next.every((k, i) => k.t === current[i]!.t && k.v === current[i]!.v)) {
    return null;
  }
  return withKeys(c, channel, next, `Moved ${keysLabel(channel, indices)}`);
}

/** Sets key i's time and value exactly (a numeric field); t is kept between the neighbours. */
export function setKeyAt(c: Content, channel: Channel, i: number, t: number, v: number): Edit | null {
  const keys = c.doc.animation[channel];
  const k = keys[i];
  if (!k) return null;
  return moveKeys(c, channel, keys, [i], t - k.t, v - k.v);
}

/** Sets the value of several keys (a numeric field with a multiple selection). */
export function setKeysValue(c: Content, channel: Channel, indices: readonly number[], v: number): Edit | null {
  if (!Number.isFinite(v)) return null;
  const keys = c.doc.animation[channel];
  const set = new Set(indices);
  if (indices.every((i) => keys[i]?.v === v)) return null;
  const next = keys.map((k, i) => (set.has(i) ? { ...k, v } : k));
  return withKeys(c, channel, next, `${keysLabel(channel, indices)} set to ${v}`);
}

/**
 * Sets the tangent mode of keys. A key entering a manual mode (free, broken, weighted) starts from the slopes it had,
 * so the curve does not jump (free takes the out slope for both sides).
 */
export function setKeysMode(c: Content, channel: Channel, indices: readonly number[], mode: KeyMode): Edit | null {
  const keys = c.doc.animation[channel];
  const todo = indices.filter((i) => keys[i] && keys[i]!.mode !== mode);
  if (!todo.length) return null;
  const next = keys.slice();
  for (const i of todo) {
    const k = keys[i]!;
    let { inS, outS } = k;
    if (MANUAL_KEY_MODES.includes(mode)) {
      [inS, outS] = resolvedSlopes(keys, i, c.doc.animation.wrap[channel]);
      if (mode === 'free') inS = outS;
    }
    next[i] = { ...k, mode, inS, outS };
  }
  return withKeys(c, channel, next, `${keysLabel(channel, indices)}: ${mode}`);
}

/** Sets the interpolation of the segments that start at the keys. */
export function setKeysInterp(
  c: Content,
  channel: Channel,
  indices: readonly number[],
  interp: KeyInterp,
): Edit | null {
  const keys = c.doc.animation[channel];
  const todo = indices.filter((i) => keys[i] && keys[i]!.interp !== interp);
  if (!todo.length) return null;
  const next = keys.slice();
  for (const i of todo) next[i] = { ...keys[i]!, interp };
  return withKeys(c, channel, next, `${keysLabel(channel, indices)}: ${interp} interpolation`);
}

/**
 * Drags a handle of key i: `slope` is dv/dt of the handle direction, `weight` its time length over the interval
 * (used by weighted keys, clamped to [0, 1]). An automatic key becomes `free` (or `broken` with `breakTangents`,
 * the other side keeping its slope); a free key moves both sides unless `breakTangents`; broken and weighted keys
 * move the dragged side only.
 */
export function setKeyHandle(
  c: Content,
  channel: Channel,
  i: number,
  side: 'in' | 'out',
  slope: number,
  weight: number,
  breakTangents: boolean,
): Edit | null {
  const keys = c.doc.animation[channel];
  const k = keys[i];
  if (!k || !Number.isFinite(slope) || !Number.isFinite(weight)) return null;
  const [inNow, outNow] = resolvedSlopes(keys, i, c.doc.animation.wrap[channel]);
  let mode = k.mode;
  if (!MANUAL_KEY_MODES.includes(mode)) mode = breakTangents ? 'broken' : 'free';
  else if (mode === 'free' && breakTangents) mode = 'broken';
  let [inS, outS] = [inNow, outNow];
  if (mode === 'free') inS = outS = slope;
  else if (side === 'in') inS = slope;
  else outS = slope;
  const w = Math.max(0.01, Math.min(1, weight));
  const inW = mode === 'weighted' && side === 'in' ? w : k.inW;
  const outW = mode === 'weighted' && side === 'out' ? w : k.outW;
  if (mode === k.mode && inS === k.inS && outS === k.outS && inW === k.inW && outW === k.outW) return null;
  const next = keys.slice();
  next[i] = { ...k, mode, inS, outS, inW, outW };
  return withKeys(c, channel, next, `${keyName(channel, i)}: ${side} handle`);
}

/** Adds a key at (t, v) in time order and selects it; its mode is its left neighbour's. Null when a key is that close. */
export function addKey(c: Content, channel: Channel, t: number, v: number): Edit | null {
  const keys = c.doc.animation[channel];
  if (!Number.isFinite(t) || !Number.isFinite(v) || keys.some((k) => Math.abs(k.t - t) < KEY_GAP)) return null;
  const i = keys.findIndex((k) => k.t > t);
  const j = i < 0 ? keys.length : i;
  const left = keys[Math.max(0, j - 1)];
  const mode = left && !MANUAL_KEY_MODES.includes(left.mode) ? left.mode : 'auto-clamped';
  const next = [...keys.slice(0, j), makeKey(t, v, mode, left?.interp ?? 'hermite'), ...keys.slice(j)];
  return withKeys(c, channel, next, `Added ${keyName(channel, j)}`, keySelection(channel, [j]));
}

/** Deletes keys and clears the key selection. */
export function removeKeys(c: Content, channel: Channel, indices: readonly number[]): Edit | null {
  const keys = c.doc.animation[channel];
  const gone = new Set(indices.filter((i) => keys[i]));
  if (!gone.size) return null;
  const next = keys.filter((_, j) => !gone.has(j));
  return withKeys(c, channel, next, `Deleted ${keysLabel(channel, [...gone])}`, null);
}

/** Turns the preview object along the path direction, or not. */
export function setAlign(c: Content, align: boolean): Edit | null {
  if (c.doc.animation.align === align) return null;
  const animation = { ...c.doc.animation, align };
  return {
    content: { ...c, doc: { ...c.doc, animation } },
    label: align ? 'The preview follows the path' : 'The preview keeps its rotation',
  };
}

/** Sets the handle weights of a weighted key, each clamped to [0.01, 1]. */
export function setKeyWeights(c: Content, channel: Channel, i: number, inW: number, outW: number): Edit | null {
  const keys = c.doc.animation[channel];
  const k = keys[i];
  if (k?.mode !== 'weighted' || !Number.isFinite(inW) || !Number.isFinite(outW)) return null;
  const clamp = (w: number) => Math.max(0.01, Math.min(1, w));
  if (clamp(inW) === k.inW && clamp(outW) === k.outW) return null;
  const next = keys.slice();
  next[i] = { ...k, inW: clamp(inW), outW: clamp(outW) };
  return withKeys(c, channel, next, `${keyName(channel, i)}: handle weights`);
}

/** Sets what a channel does before its first key or after its last. */
export function setWrap(c: Content, channel: Channel, side: keyof TrackWrap, mode: WrapMode): Edit | null {
  const now = c.doc.animation.wrap[channel];
  if (now[side] === mode) return null;
  const wrap = { ...c.doc.animation.wrap, [channel]: { ...now, [side]: mode } };
  return {
    content: { ...c, doc: { ...c.doc, animation: { ...c.doc.animation, wrap } } },
    label: `${channel} ${side === 'before' ? 'before its first key' : 'after its last key'}: ${mode}`,
  };
}
