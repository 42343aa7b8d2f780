/** Shared oracles for the sweep tests: frame checks and mesh topology (the helix is in oracles.ts). */
import { expect } from 'vitest';
import type { Frames } from '../../src/sweep/frames.ts';
import type { Mesh } from '../../src/sweep/mesh.ts';

/** n parameters evenly spaced over [lo, hi], both included. */
export function linspace(lo: number, hi: number, n: number): number[] {
  return Array.from({ length: n }, (_, j) => (j === n - 1 ? hi : lo + ((hi - lo) * j) / (n - 1)));
}

export const dot = (a: ArrayLike<number>, i: number, b: ArrayLike<number>, j: number) =>
  a[i]! * b[j]! + a[i + 1]! * b[j + 1]! + a[i + 2]! * b[j + 2]!;

export const cross = (a: ArrayLike<number>, i: number, b: ArrayLike<number>, j: number): [number, number, number] => [
  a[i + 1]! * b[j + 2]! - a[i + 2]! * b[j + 1]!,
  a[i + 2]! * b[j]! - a[i]! * b[j + 2]!,
  a[i]! * b[j + 1]! - a[i + 1]! * b[j]!,
];

/** The largest deviation from orthonormal, right-handed frames: ||X| − 1|, |X·Y| and |B − T × N| over all frames. */
export function orthonormalityError(frames: Frames): number {
  const { tangents: T, normals: N, binormals: B } = frames;
  let worst = 0;
  for (let o = 0; o < T.length; o += 3) {
    for (const [x, y] of [
      [T, T],
      [N, N],
      [B, B],
    ] as const) {
      worst = Math.max(worst, Math.abs(dot(x, o, y, o) - 1));
    }
    worst = Math.max(worst, Math.abs(dot(T, o, N, o)), Math.abs(dot(T, o, B, o)), Math.abs(dot(N, o, B, o)));
    const tn = cross(T, o, N, o);
    for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(tn[k]! - B[o + k]!));
    for (const x of [T, N, B]) for (let k = 0; k < 3; k++) if (!Number.isFinite(x[o + k]!)) return Number.NaN;
  }
  return worst;
}

/**
 * The rotation vector ω (axis·angle) of the rotation R = F₁·F₀ᵀ taking frame j to frame j + 1, F = [T N B]:
 * ω = θ/(2 sin θ)·(R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂), θ = acos((tr R − 1)/2).
 */
export function rotationVector(frames: Frames, j: number): [number, number, number] {
  const { tangents: T, normals: N, binormals: B } = frames;
  const i0 = 3 * j;
  const i1 = 3 * j + 3;
  const R = (a: number, b: number) => T[i1 + a]! * T[i0 + b]! + N[i1 + a]! * N[i0 + b]! + B[i1 + a]! * B[i0 + b]!;
  const trace = R(0, 0) + R(1, 1) + R(2, 2);
  const theta = Math.acos(Math.min(1, Math.max(-1, (trace - 1) / 2)));
  const f = theta < 1e-8 ? 0.5 : theta / (2 * Math.sin(theta));
  return [f * (R(2, 1) - R(1, 2)), f * (R(0, 2) - R(2, 0)), f * (R(1, 0) - R(0, 1))];
}

/** Index remapping that merges vertices with bit-identical positions (the seams and corners that are split). */
export function weldByPosition(mesh: Mesh): Uint32Array {
  const ids = new Map<string, number>();
  const map = new Uint32Array(mesh.positions.length / 3);
  for (let i = 0; i < map.length; i++) {
    const key = `${mesh.positions[3 * i]},${mesh.positions[3 * i + 1]},${mesh.positions[3 * i + 2]}`;
    let id = ids.get(key);
    if (id === undefined) {
      id = ids.size;
      ids.set(key, id);
    }
    map[i] = id;
  }
  return map;
}

/** Topology of a triangle mesh (optionally through an index map): V, E, F and the edge defects. */
export interface Topology {
  readonly vertices: number;
  readonly edges: number;
  readonly faces: number;
  /** V − E + F. */
  readonly euler: number;
  /** Undirected edges used by a number of faces other than 2. */
  readonly badEdges: number;
  /** Edges whose two faces traverse them in the same direction (inconsistent orientation). */
  readonly misoriented: number;
}

export function topology(mesh: Mesh, map?: Uint32Array): Topology {
  const id = (i: number) => (map ? map[i]! : i);
  const directed = new Map<string, number>();
  const used = new Set<number>();
  const faces = mesh.indices.length / 3;
  for (let f = 0; f < faces; f++) {
    for (let k = 0; k < 3; k++) {
      const a = id(mesh.indices[3 * f + k]!);
      const b = id(mesh.indices[3 * f + ((k + 1) % 3)]!);
      used.add(a);
      directed.set(`${a}>${b}`, (directed.get(`${a}>${b}`) ?? 0) + 1);
    }
  }
  const undirected = new Map<string, [number, number]>();
  for (const [key, count] of directed) {
    const [a, b] = key.split('>').map(Number) as [number, number];
    const k = a < b ? `${a}-${b}` : `${b}-${a}`;
    const entry = undirected.get(k) ?? [0, 0];
    entry[a < b ? 0 : 1] += count;
    undirected.set(k, entry);
  }
  let badEdges = 0;
  let misoriented = 0;
  for (const [forward, backward] of undirected.values()) {
    if (forward + backward !== 2) badEdges++;
    else if (forward !== 1) misoriented++;
  }
  const vertices = used.size;
  const edges = undirected.size;
  return { vertices, edges, faces, euler: vertices - edges + faces, badEdges, misoriented };
}

/**
 * The smallest cosine between a triangle's geometric normal (b − a) × (c − a) and the vertex normals of its corners,
 * over all triangles of non-negligible area; and the largest deviation of a vertex normal from unit length.
 */
export function normalAgreement(mesh: Mesh): { minCosine: number; unitError: number } {
  const { positions: p, normals: n, indices } = mesh;
  let minCosine = 1;
  let unitError = 0;
  for (let i = 0; i < n.length; i += 3)
    unitError = Math.max(unitError, Math.abs(Math.hypot(n[i]!, n[i + 1]!, n[i + 2]!) - 1));
  const e1 = new Float64Array(3);
  const e2 = new Float64Array(3);
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t]!, indices[t + 1]!, indices[t + 2]!];
    for (let k = 0; k < 3; k++) {
      e1[k] = p[3 * b + k]! - p[3 * a + k]!;
      e2[k] = p[3 * c + k]! - p[3 * a + k]!;
    }
    const f = cross(e1, 0, e2, 0);
    const area = Math.hypot(...f);
    const scale = Math.hypot(...e1) * Math.hypot(...e2);
    if (!(area > 1e-6 * scale)) continue; // sliver: float32 rounding decides its orientation
    for (const v of [a, b, c]) minCosine = Math.min(minCosine, dot(f, 0, n, 3 * v) / area);
  }
  return { minCosine, unitError };
}

/** Whether every value of the mesh is finite. */
export function allFinite(mesh: Mesh): boolean {
  return [mesh.positions, mesh.normals, mesh.uvs].every((a) => a.every(Number.isFinite));
}

/** Asserts a closed, consistently oriented surface: every edge in two faces, in opposite directions, and V − E + F. */
export function expectClosedOriented(mesh: Mesh, map: Uint32Array | undefined, euler: number): void {
  const t = topology(mesh, map);
  expect(t.badEdges, 'edges not in exactly two faces').toBe(0);
  expect(t.misoriented, 'edges traversed twice in the same direction').toBe(0);
  expect(t.euler, 'Euler characteristic V − E + F').toBe(euler);
}
