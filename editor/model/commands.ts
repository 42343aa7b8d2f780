/**
 * Commands: pure functions from one {@link Content} to the next, each with a label for the status line and the undo
 * menu. A command that changes nothing returns null, so it never makes an empty undo step.
 * @module
 */
import type { HermiteSpline, TangentMethod } from 'hermite';
import { built, currentR, isJoin, knotR, spacing } from './build.ts';
import { tangentOfHandle } from './handle-tips.ts';
import { putSpline } from './paths.ts';
import type { Content, Knot, KnotMode, SegmentBasis, SegmentModel, Selection, SplineModel, Vec } from './types.ts';

/** The result of a command. */
export interface Edit {
  readonly content: Content;
  readonly label: string;
}

const same = (a: Vec, b: Vec) => a[0] === b[0] && a[1] === b[1];
const scale = (v: Vec, s: number): Vec => [v[0] * s, v[1] * s];
const norm = (v: Vec) => Math.hypot(v[0], v[1]);

/** The active subpath replaced (`paths.ts` keeps the document's paths in step). */
function withSpline(c: Content, spline: SplineModel, label: string, selection: Selection = c.selection): Edit {
  return { content: { doc: putSpline(c.doc, spline), selection }, label };
}

function withSegment(c: Content, segment: SegmentModel, label: string): Edit {
  return { content: { ...c, doc: { ...c.doc, segment } }, label };
}

function replaceKnot(model: SplineModel, i: number, knot: Knot): SplineModel {
  const knots = model.knots.slice();
  knots[i] = knot;
  return { ...model, knots };
}

export const knotName = (i: number) => `P${i}`;

/** A new auto knot. */
export function newKnot(x: number, y: number, z = 0): Knot {
  return { x, y, mode: 'auto', inR: [0, 0], outR: [0, 0], tension: 0, continuity: 0, bias: 0, z };
}

// ---- Knots ------------------------------------------------------------------------------------------------------

export function moveKnot(c: Content, i: number, p: Vec): Edit | null {
  const k = c.doc.spline.knots[i];
  if (!k || (k.x === p[0] && k.y === p[1])) return null;
  return withSpline(c, replaceKnot(c.doc.spline, i, { ...k, x: p[0], y: p[1] }), `Moved ${knotName(i)}`);
}

/** Knot i as a manual knot of `mode`, with the tangents it has now; G1 and C1 are enforced with `withContinuity`. */
function toManual(model: SplineModel, i: number, mode: Exclude<KnotMode, 'auto'>): Knot {
  const k = model.knots[i]!;
  const b = built(model);
  const n = model.knots.length;
  if (mode === 'G0' || !isJoin(b, i, n)) return { ...k, mode, ...currentR(model, i) };
  const enforced: HermiteSpline = b.spline!.withContinuity(i, mode);
  return { ...k, mode, ...knotR(enforced, b.knots, n, b.closed, i) };
}

/**
 * Sets one handle of knot i to the segment-local tangent `r` (the handle tip is P + r/3 for `out`, P − r/3 for `in`).
 * An auto knot becomes C1 (mirrored); with `breaks` (Alt) the knot becomes G0 and only this handle moves. A G1 knot
 * turns its other handle to stay aligned; a C1 knot keeps in = out in dP/du.
 */
export function setHandle(c: Content, i: number, side: 'in' | 'out', r: Vec, breaks: boolean): Edit | null {
  const model = c.doc.spline;
  const k0 = model.knots[i];
  if (!k0) return null;
  const mode: Exclude<KnotMode, 'auto'> = breaks ? 'G0' : k0.mode === 'auto' ? 'C1' : k0.mode;
  const k = k0.mode === 'auto' ? { ...k0, ...currentR(model, i), mode } : { ...k0, mode };
  const b = built(model);
  const [hIn, hOut] = spacing(b.knots, model.knots.length, b.closed, i);
  const hSide = side === 'in' ? hIn : hOut;
  const hOther = side === 'in' ? hOut : hIn;
  const other = side === 'in' ? k.outR : k.inR;
  let otherR = other;
  if (mode === 'G1') {
    const len = norm(r);
    if (len > 0 && norm(other) > 0) otherR = scale(r, norm(other) / len);
  } else if (mode === 'C1') {
    otherR = hSide !== null && hOther !== null ? scale(r, hOther / hSide) : r;
  }
  const next: Knot = side === 'in' ? { ...k, inR: r, outR: otherR } : { ...k, inR: otherR, outR: r };
  if (next.mode === k0.mode && same(next.inR, k0.inR) && same(next.outR, k0.outR)) return null;
  const selection: Selection = { kind: side, index: i };
  return withSpline(c, replaceKnot(model, i, next), `Moved the ${side} handle of ${knotName(i)}`, selection);
}

/** Sets a tangent dP/du of knot i (the numeric fields): the handle for R = h·tangent. */
export function setTangent(c: Content, i: number, side: 'in' | 'out', t: Vec): Edit | null {
  const model = c.doc.spline;
  const b = built(model);
  if (!b.spline) return null;
  const [hIn, hOut] = spacing(b.knots, model.knots.length, b.closed, i);
  const h = (side === 'in' ? hIn : hOut) ?? (side === 'in' ? hOut : hIn)!;
  return setHandle(c, i, side, scale(t, h), false);
}

/** Appends a knot (the pen tool) and selects it. */
export function addKnot(c: Content, p: Vec): Edit {
  const model = c.doc.spline;
  const knots = [...model.knots, newKnot(p[0], p[1])];
  const i = knots.length - 1;
  return withSpline(c, { ...model, knots }, `Added ${knotName(i)}`, { kind: 'knot', index: i });
}

export function removeKnot(c: Content, i: number): Edit | null {
  const model = c.doc.spline;
  if (!model.knots[i]) return null;
  const knots = model.knots.filter((_, j) => j !== i);
  const selection: Selection = knots.length ? { kind: 'knot', index: Math.max(0, i - 1) } : null;
  return withSpline(c, { ...model, knots }, `Deleted ${knotName(i)}`, selection);
}

/** The segment-local tangents of every knot of a built spline: [inR, outR], R = h·tangent. */
function allR(model: SplineModel): { inR: Vec; outR: Vec }[] {
  return model.knots.map((_, i) => currentR(model, i));
}

const sameR = (a: Vec, b: Vec) => {
  const scale = Math.max(Math.abs(a[0]), Math.abs(a[1]), Math.abs(b[0]), Math.abs(b[1]), 1e-300);
  return Math.abs(a[0] - b[0]) <= 1e-12 * scale && Math.abs(a[1] - b[1]) <= 1e-12 * scale;
};

/**
 * Inserts a knot at spline parameter u with `insertKnot`, keeping the shape exactly: the new knot and its two
 * neighbours keep the tangents `insertKnot` gives them, as manual knots (G1, or G0 where a neighbour was broken).
 * With a local rule, any other auto knot whose tangents the new point would change (an end knot, whose natural end
 * condition reads its neighbour's rule tangent, or Akima's second neighbours) keeps its tangents as a manual knot
 * too. The natural rule is global: its auto knots stay auto and follow the new point. The label names every knot
 * that stopped being auto, and its new mode.
 */
export function insertKnotAt(c: Content, u: number): Edit | null {
  const model = c.doc.spline;
  const b = built(model);
  if (!b.spline) return null;
  const [u0, uN] = b.spline.domain;
  if (!(u > u0 && u < uN)) return null;
  const seg = b.spline.locate(u).segment;
  if (b.knots[seg] === u || b.knots[seg + 1] === u) return null;
  const s2 = b.spline.insertKnot(u);
  const n2 = model.knots.length + 1;
  const j = seg + 1;
  const p = s2.knotPoint(j);
  // The height is interpolated linearly between the two neighbours, by the parameter fraction.
  const n = model.knots.length;
  const uA = b.knots[seg]!;
  const uB = b.knots[seg + 1]!;
  const zA = model.knots[seg]!.z;
  const zB = model.knots[(seg + 1) % n]!.z;
  const z = zA + ((u - uA) / (uB - uA)) * (zB - zA);
  const knots: Knot[] = [...model.knots.slice(0, j), newKnot(p[0]!, p[1]!, z), ...model.knots.slice(j)];
  const near = new Set([j - 1, j, (j + 1) % n2]);
  const knots2 = s2.knots;
  for (const idx of near) {
    const k = knots[idx]!;
    knots[idx] = { ...k, mode: k.mode === 'G0' ? 'G0' : 'G1', ...knotR(s2, knots2, n2, b.closed, idx) };
  }
  let next: SplineModel = { ...model, knots };
  if (model.rule !== 'natural') {
    const before = allR(model);
    const after = allR(next);
    const frozen = knots.slice();
    let changed = false;
    for (let idx = 0; idx < n2; idx++) {
      if (near.has(idx) || knots[idx]!.mode !== 'auto') continue;
      const old = before[idx < j ? idx : idx - 1]!;
      if (sameR(old.inR, after[idx]!.inR) && sameR(old.outR, after[idx]!.outR)) continue;
      const equal = sameR(old.inR, old.outR);
      frozen[idx] = { ...knots[idx]!, mode: equal ? 'C1' : 'G1', inR: old.inR, outR: old.outR };
      changed = true;
    }
    if (changed) next = { ...model, knots: frozen };
  }
  // Say which knots stopped being auto (the shape is kept by freezing their tangents): nothing changes silently.
  const frozen = next.knots
    .map((k, idx) => ({ k, idx, was: idx === j ? 'auto' : model.knots[idx < j ? idx : idx - 1]!.mode }))
    .filter(({ k, was }) => was === 'auto' && k.mode !== 'auto')
    .map(({ k, idx }) => `${knotName(idx)} ${k.mode}`);
  const note = frozen.length ? `; to keep the shape, ${frozen.join(', ')} (were auto)` : '';
  return withSpline(c, next, `Inserted ${knotName(j)} on the curve${note}`, { kind: 'knot', index: j });
}

export function setKnotMode(c: Content, i: number, mode: KnotMode): Edit | null {
  const model = c.doc.spline;
  const k = model.knots[i];
  if (!k || k.mode === mode) return null;
  const next = mode === 'auto' ? { ...k, mode } : toManual(model, i, mode);
  const label = mode === 'auto' ? `${knotName(i)} takes its tangents from the rule` : `${knotName(i)} is ${mode}`;
  return withSpline(c, replaceKnot(model, i, next), label);
}

export type TCBKey = 'tension' | 'continuity' | 'bias';

export function setKnotTCB(c: Content, i: number, key: TCBKey, value: number): Edit | null {
  const model = c.doc.spline;
  const k = model.knots[i];
  const v = Math.max(-1, Math.min(1, value));
  if (!k || k[key] === v || !Number.isFinite(v)) return null;
  return withSpline(c, replaceKnot(model, i, { ...k, [key]: v }), `${knotName(i)} ${key} ${v.toFixed(2)}`);
}

/** Sets the height z of knot i (the 3D sweep's third coordinate). */
export function setKnotZ(c: Content, i: number, z: number): Edit | null {
  const model = c.doc.spline;
  const k = model.knots[i];
  if (!k || k.z === z || !Number.isFinite(z)) return null;
  return withSpline(c, replaceKnot(model, i, { ...k, z }), `${knotName(i)} height ${z}`);
}

// ---- The whole spline -------------------------------------------------------------------------------------------

export function setRule(c: Content, rule: TangentMethod): Edit | null {
  const model = c.doc.spline;
  if (model.rule === rule) return null;
  return withSpline(c, { ...model, rule }, `Rule: ${rule}`);
}

export function setAlpha(c: Content, alpha: number): Edit | null {
  const model = c.doc.spline;
  const a = Math.max(0, Math.min(1, alpha));
  if (model.alpha === a || !Number.isFinite(a)) return null;
  return withSpline(c, { ...model, alpha: a }, `Knot spacing α ${a.toFixed(2)}`);
}

export function setCardinalTension(c: Content, tension: number): Edit | null {
  const model = c.doc.spline;
  if (model.tension === tension || !Number.isFinite(tension)) return null;
  return withSpline(c, { ...model, tension }, `Cardinal tension ${tension.toFixed(2)}`);
}

export function setClosed(c: Content, closed: boolean): Edit | null {
  const model = c.doc.spline;
  if (model.closed === closed) return null;
  return withSpline(c, { ...model, closed }, closed ? 'Closed the spline' : 'Opened the spline');
}

// ---- Segment mode -----------------------------------------------------------------------------------------------

export function setSegmentVector(c: Content, key: 'p0' | 'p1' | 'r0' | 'r1', v: Vec): Edit | null {
  const s = c.doc.segment;
  if (same(s[key], v) || !Number.isFinite(v[0]) || !Number.isFinite(v[1])) return null;
  const label = key.startsWith('p') ? `Moved ${key.toUpperCase()}` : `Changed ${key.toUpperCase()}`;
  return withSegment(c, { ...s, [key]: v }, label);
}

/** Drags a Bézier control point: B1 = P0 + w·R0/3, B2 = P1 − w·R1/3 (TechNote eq. [6] with the weight). */
export function setSegmentBezier(c: Content, key: 'b1' | 'b2', b: Vec): Edit | null {
  const s = c.doc.segment;
  if (key === 'b1') return setSegmentVector(c, 'r0', tangentOfHandle(s.p0, b, 'out', s.weight));
  return setSegmentVector(c, 'r1', tangentOfHandle(s.p1, b, 'in', s.weight));
}

export function setWeight(c: Content, weight: number): Edit | null {
  const s = c.doc.segment;
  const w = Math.max(1, Math.min(3, weight));
  if (s.weight === w || !Number.isFinite(w)) return null;
  return withSegment(c, { ...s, weight: w }, `Tangent weight ${w.toFixed(2)}`);
}

export function setHandleScale(c: Content, handleScale: number): Edit | null {
  const s = c.doc.segment;
  if (s.handleScale === handleScale || !(handleScale > 0)) return null;
  return withSegment(c, { ...s, handleScale }, `Handle display scale ${handleScale.toFixed(2)}`);
}

export function setBasis(c: Content, basis: SegmentBasis): Edit | null {
  const s = c.doc.segment;
  if (s.basis === basis) return null;
  return withSegment(c, { ...s, basis }, basis === 'bezier' ? 'Showing Bézier control points' : 'Showing Hermite');
}
