// The Gauss–Legendre rules of the independent arc-length reference (test/support/reference-length.ts), which are
// computed there in fixed-point BigInt arithmetic rather than taken from src/math: closed forms, and exactness.
import { describe, expect, test } from 'vitest';
import { assertClose } from './assert.ts';
import { legendreRule } from './reference-length.ts';

const EPS = Number.EPSILON;

describe('legendreRule', () => {
  test('n = 1, 2, 3: the closed forms (0, 2), (±1/√3, 1) and (0, ±√(3/5); 8/9, 5/9)', () => {
    expect(Array.from(legendreRule(1).nodes)).toEqual([0]);
    expect(Array.from(legendreRule(1).weights)).toEqual([2]);
    const two = legendreRule(2);
    // Math.sqrt(1/3) rounds twice, so it is within an ulp (2⁻⁵³·2 relative) of 1/√3; the rule is correctly rounded.
    assertClose(two.nodes[1]!, Math.sqrt(1 / 3), { rel: EPS }, 'n = 2 node');
    expect(two.nodes[0]).toBe(-two.nodes[1]!);
    expect(Array.from(two.weights)).toEqual([1, 1]);
    const three = legendreRule(3);
    expect(three.nodes[1]).toBe(0);
    assertClose(three.nodes[2]!, Math.sqrt(3 / 5), { rel: EPS }, 'n = 3 node');
    expect(three.nodes[0]).toBe(-three.nodes[2]!);
    // Correctly rounded weights equal the correctly rounded quotients.
    expect(Array.from(three.weights)).toEqual([5 / 9, 8 / 9, 5 / 9]);
  });

  test('n = 4, 5: the closed forms (A&S 25.4.29 table), to a few ulps of their double evaluation', () => {
    // Each closed form below, evaluated in doubles, rounds a few times (≤ 4 ulps), the rule itself ≤ ½ ulp.
    const tol = { rel: 4 * EPS };
    const four = legendreRule(4);
    const s = 2 * Math.sqrt(6 / 5);
    assertClose(four.nodes[2]!, Math.sqrt((3 - s) / 7), tol, 'n = 4 inner node');
    assertClose(four.nodes[3]!, Math.sqrt((3 + s) / 7), tol, 'n = 4 outer node');
    assertClose(four.weights[2]!, (18 + Math.sqrt(30)) / 36, tol, 'n = 4 inner weight');
    assertClose(four.weights[3]!, (18 - Math.sqrt(30)) / 36, tol, 'n = 4 outer weight');
    const five = legendreRule(5);
    const t = 2 * Math.sqrt(10 / 7);
    expect(five.nodes[2]).toBe(0);
    assertClose(five.nodes[3]!, Math.sqrt(5 - t) / 3, tol, 'n = 5 inner node');
    assertClose(five.nodes[4]!, Math.sqrt(5 + t) / 3, tol, 'n = 5 outer node');
    expect(five.weights[2]).toBe(128 / 225);
    assertClose(five.weights[3]!, (322 + 13 * Math.sqrt(70)) / 900, tol, 'n = 5 inner weight');
    assertClose(five.weights[4]!, (322 - 13 * Math.sqrt(70)) / 900, tol, 'n = 5 outer weight');
  });

  test('n = 1 … 64: increasing nodes in (−1, 1), exactly symmetric, positive weights summing to 2', () => {
    for (let n = 1; n <= 64; n++) {
      const { nodes, weights } = legendreRule(n);
      let sum = 0;
      for (let i = 0; i < n; i++) {
        if (i > 0) expect(nodes[i]!, `n = ${n}, node ${i}`).toBeGreaterThan(nodes[i - 1]!);
        expect(nodes[n - 1 - i]! + nodes[i]!, `n = ${n}, symmetry of node ${i}`).toBe(0);
        expect(weights[n - 1 - i], `n = ${n}, symmetry of weight ${i}`).toBe(weights[i]!);
        expect(weights[i]!, `n = ${n}, weight ${i}`).toBeGreaterThan(0);
        sum += weights[i]!;
      }
      expect(Math.abs(nodes[n - 1]!)).toBeLessThan(1);
      // n positive terms of total 2: the sum rounds by ≤ n/2 ulps of 2.
      assertClose(sum, 2, { abs: n * EPS }, `n = ${n}, Σ w`);
    }
  });

  test('the n-point rule integrates xᵏ exactly for k ≤ 2n − 1, and x²ⁿ with the known error Eₙ (n = 1 … 30)', () => {
    // Σ wᵢ·xᵢᵏ against ∫₋₁¹ xᵏ dx = 2/(k + 1) (k even) or 0 (k odd). The nodes are correctly rounded (δx ≤ ½ ulp), so
    // xᵢᵏ carries ≤ k/2 ulps from the node, ≤ k more from the powers, and the sum ≤ n more: the bound is
    // (1.5k + n + 2)·ε·Σ|wᵢ·xᵢᵏ|. For k = 2n the rule's error is Eₙ = 2^{2n+1}(n!)⁴/((2n + 1)((2n)!)²) (A&S 25.4.29
    // with f^{(2n)} = (2n)!), which a rule with a node or weight off by more than rounding would not reproduce.
    const factorial = (m: number) => {
      let f = 1;
      for (let j = 2; j <= m; j++) f *= j;
      return f;
    };
    for (let n = 1; n <= 30; n++) {
      const { nodes, weights } = legendreRule(n);
      for (let k = 0; k <= 2 * n; k++) {
        let sum = 0;
        let size = 0;
        for (let i = 0; i < n; i++) {
          sum += weights[i]! * nodes[i]! ** k;
          size += Math.abs(weights[i]! * nodes[i]! ** k);
        }
        const exact = k % 2 === 0 ? 2 / (k + 1) : 0;
        const error = k === 2 * n ? (2 ** (2 * n + 1) * factorial(n) ** 4) / ((2 * n + 1) * factorial(2 * n) ** 2) : 0;
        assertClose(sum, exact - error, { abs: (1.5 * k + n + 2) * EPS * size }, `n = ${n}, ∫ x^${k}`);
      }
    }
  });

  test('bad n is a RangeError naming n', () => {
    for (const n of [0, 65, 2.5, Number.NaN])
      expect(() => legendreRule(n)).toThrow(/^n must be an integer in \[1, 64\], got/);
  });
});
