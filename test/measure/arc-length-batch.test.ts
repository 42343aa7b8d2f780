import { describe, expect, it } from 'vitest';
import type { SplineData } from '../../src/core/spline-data.ts';
import { HermiteSpline } from '../../src/index.ts';
import { arcLengthTable, lengthAt, parameterAtLength, splineLength } from '../../src/measure/arc-length.ts';
import { parametersAtLengths } from '../../src/measure/arc-length-batch.ts';
import { dataOf } from '../../src/spline.ts';
import { assertClose } from '../support/assert.ts';
import { knotCusp, repeatedPoint, SEMICUBICAL, splineOf } from '../support/oracles.ts';
import { degenerateSpline } from '../support/random-splines.ts';
import { type Rng, rng, SEED, withSeed } from '../support/rng.ts';

/** The reference s(u): `lengthAt` at 1e-14 (itself checked against an independent quadrature in arc-length.test.ts). */
const REF = 1e-14;

/** Random points and tangents; some points repeated with zero tangents (zero-length segments), some tangents zero. */
const randomSpline = (r: Rng, dimension: number, closed: boolean, degenerate: boolean): SplineData =>
  degenerateSpline(r, dimension, closed, {
    count: [2, 12],
    zeroTangent: degenerate ? 0.25 : 0,
    repeat: degenerate ? 0.2 : 0,
    spacing: [0.3, 2],
  });

function randomTargets(r: Rng, data: SplineData, accuracy: number): number[] {
  const L = splineLength(data, accuracy);
  const { cumulative } = arcLengthTable(data, 0.5 * accuracy);
  const targets: number[] = [];
  for (let j = 0; j < 40; j++) targets.push(r.uniform(-0.1, 1.1) * L);
  for (let j = 0; j < cumulative.length; j++) targets.push(cumulative[j]!); // exactly the knots' table entries
  targets.push(0, L, 2 * L + 1, -1);
  const sorted = targets.sort((a, b) => a - b);
  for (let j = 0; j < 6; j++) {
    const k = r.int(0, sorted.length - 1);
    sorted.splice(k, 0, sorted[k]!); // repeated targets
  }
  return sorted;
}

function checkAgainstSingle(data: SplineData, targets: readonly number[], accuracy: number, what: string): void {
  const us = parametersAtLengths(data, targets, undefined, accuracy);
  const L = splineLength(data, accuracy);
  const [u0, uN] = [data.knots[0]!, data.knots[data.knots.length - 1]!];
  for (let j = 0; j < targets.length; j++) {
    const s = Math.min(Math.max(targets[j]!, 0), L);
    const u = us[j]!;
    expect(u >= u0 && u <= uN, `${what}: u_${j} = ${u} in the domain`).toBe(true);
    // The contract: |s(u_j) − s_j| ≤ accuracy (plus the reference's own error).
    assertClose(lengthAt(data, u, REF), s, { abs: accuracy + 2 * REF }, `${what}: s(u_${j}) at s_${j} = ${s}`);
    // And so within the accuracy of parameterAtLength's answer, in arc length.
    const single = parameterAtLength(data, targets[j]!, accuracy);
    assertClose(
      lengthAt(data, u, REF),
      lengthAt(data, single, REF),
      { abs: 2 * accuracy + 4 * REF },
      `${what}: j ${j}`,
    );
    // Clamped ends and the knots' own table entries give the same u exactly.
    if (!(targets[j]! > 0) || targets[j]! >= L) expect(u, `${what}: clamped s_${j}`).toBe(single);
  }
  const { cumulative } = arcLengthTable(data, 0.5 * accuracy);
  const atKnots = parametersAtLengths(data, cumulative, undefined, accuracy);
  for (let k = 0; k < cumulative.length; k++) {
    expect(atKnots[k], `${what}: at the table entry of knot ${k}`).toBe(
      parameterAtLength(data, cumulative[k]!, accuracy),
    );
  }
}

describe('parametersAtLengths', () => {
  it('seeded random splines (open/closed, 1-D/2-D/3-D, cusps, zero-length segments): within accuracy of parameterAtLength', () => {
    const r = rng(SEED);
    withSeed(SEED, () => {
      for (let trial = 0; trial < 48; trial++) {
        const dimension = 1 + (trial % 3);
        const closed = trial % 2 === 1;
        const degenerate = trial % 4 >= 2;
        const data = randomSpline(r, dimension, closed, degenerate);
        for (const a of [1e-3, 1e-6, 1e-9, 1e-12]) {
          const what = `trial ${trial} (${dimension}-D, ${closed ? 'closed' : 'open'}${degenerate ? ', degenerate' : ''}), accuracy ${a}`;
          checkAgainstSingle(data, randomTargets(r, data, a), a, what);
        }
      }
    });
  });

  it('Catmull–Rom splines through random points, dense targets (the warm start in every segment)', () => {
    const r = rng(SEED ^ 0x9e3779b9);
    withSeed(SEED, () => {
      for (const [dimension, closed] of [
        [2, false],
        [3, true],
        [1, false],
      ] as const) {
        const spline = HermiteSpline.interpolate(r.points(30, dimension, 0, 1), { method: 'catmull-rom', closed });
        const data = dataOf(spline);
        const L = splineLength(data);
        const targets = Array.from({ length: 500 }, (_, j) => (j * L) / 499);
        checkAgainstSingle(data, targets, 1e-9, `catmull-rom ${dimension}-D ${closed ? 'closed' : 'open'}`);
      }
    });
  });

  it('the cusp at a knot and the semicubical cusp inside a segment', () => {
    // ((t − ½)², (t − ½)³) on [0, 1]: zero speed at t = ½.
    for (const data of [dataOf(knotCusp()), dataOf(splineOf(SEMICUBICAL))]) {
      const L = splineLength(data, 1e-12);
      const targets = [0, 0.25, 0.5 - 1e-7, 0.5, 0.5, 0.5 + 1e-7, 0.75, 1].map((f) => f * L);
      for (const a of [1e-6, 1e-9, 1e-12]) checkAgainstSingle(data, targets, a, `cusp, accuracy ${a}`);
    }
  });

  it('a straight line at constant speed 5: u(s) = s/5 exactly, so every u_j is within accuracy/5 of s_j/5', () => {
    const n = 50;
    const points = Array.from({ length: n + 1 }, (_, i) => [3 * i, 4 * i]);
    const tangents = points.map(() => [3, 4]);
    const spline = new HermiteSpline({ points, tangents });
    const L = 5 * n;
    expect(spline.length(1e-12)).toBeCloseTo(L, 11);
    const targets = Array.from({ length: 1001 }, (_, j) => (j * L) / 1000 - 1);
    for (const a of [1e-3, 1e-9, 1e-12]) {
      const us = spline.parametersAtLengths(targets, undefined, a);
      for (let j = 0; j < targets.length; j++) {
        const s = Math.min(Math.max(targets[j]!, 0), L);
        assertClose(5 * us[j]!, s, { abs: a + 1e-12 }, `5·u_${j} at accuracy ${a}`);
      }
    }
  });

  it('a zero-length spline: s ≤ 0 gives u_0 (checked first, as parameterAtLength), s > 0 = L gives u_N', () => {
    const data = dataOf(repeatedPoint());
    const lengths = [-1, 0, 0, 5];
    expect(Array.from(parametersAtLengths(data, lengths))).toEqual([0, 0, 0, 2]);
    expect(Array.from(parametersAtLengths(data, lengths))).toEqual(lengths.map((s) => parameterAtLength(data, s)));
  });

  it('writes into `out` and returns it; the facade agrees with the function; an empty list is fine', () => {
    const spline = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 2],
        [3, 1],
        [4, 4],
      ],
      { method: 'catmull-rom' },
    );
    const L = spline.length();
    const lengths = [0, 0.1 * L, 0.5 * L, 0.5 * L, L];
    const out = new Float64Array(8).fill(-7);
    expect(spline.parametersAtLengths(lengths, out)).toBe(out);
    expect(Array.from(out.subarray(5))).toEqual([-7, -7, -7]);
    expect(Array.from(out.subarray(0, 5))).toEqual(Array.from(parametersAtLengths(dataOf(spline), lengths)));
    expect(spline.parametersAtLengths(new Float64Array(0)).length).toBe(0);
    expect(spline.parametersAtLengths([]).length).toBe(0);
  });

  it('rejects bad input naming the argument, the index and the value, before writing anything', () => {
    const spline = HermiteSpline.interpolate(
      [
        [0, 0],
        [1, 2],
        [3, 1],
      ],
      { method: 'catmull-rom' },
    );
    const out = new Float64Array(4).fill(9);
    expect(() => spline.parametersAtLengths([0, 1, 0.5], out)).toThrow(RangeError);
    expect(() => spline.parametersAtLengths([0, 1, 0.5], out)).toThrow(/lengths\[2\] = 0\.5 .*lengths\[1\] = 1/);
    expect(() => spline.parametersAtLengths([0, Number.NaN], out)).toThrow(/lengths\[1\].*NaN/);
    expect(() => spline.parametersAtLengths([0, Number.POSITIVE_INFINITY])).toThrow(RangeError);
    expect(() => spline.parametersAtLengths([0, '1' as unknown as number])).toThrow(TypeError);
    expect(() => spline.parametersAtLengths(5 as unknown as number[])).toThrow(/lengths/);
    expect(() => spline.parametersAtLengths([0, 1], new Float64Array(1))).toThrow(TypeError);
    expect(() => spline.parametersAtLengths([0, 1], [0, 0] as unknown as Float64Array)).toThrow(/out/);
    expect(() => spline.parametersAtLengths([0, 1], undefined, 0)).toThrow(/accuracy/);
    expect(() => spline.parametersAtLengths([0, 1], undefined, Number.NaN)).toThrow(RangeError);
    expect(Array.from(out)).toEqual([9, 9, 9, 9]);
  });
});
