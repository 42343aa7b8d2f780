// The box hierarchy behind nearest (src/math/bbox.ts): box distances, and the Morton-ordered box tree's partition,
// enclosure and depth.
import { describe, expect, test } from 'vitest';
import { boxDistanceSq, buildBoxTree } from '../../src/math/bbox.ts';
import { rng, withSeed } from '../support/rng.ts';

describe('the box hierarchy behind nearest', () => {
  test('boxDistanceSq: 0 inside, the squared gap outside, per axis', () => {
    const box = Float64Array.of(0, 0, 1, 1);
    expect(boxDistanceSq(box, 0, Float64Array.of(0.5, 0.5), 2)).toBe(0);
    expect(boxDistanceSq(box, 0, Float64Array.of(2, 3), 2)).toBe(5);
    expect(boxDistanceSq(box, 0, Float64Array.of(-1, 0.5), 2)).toBe(1);
  });

  test('buildBoxTree: leaves partition the items, every node box encloses its items, the depth is bounded', () => {
    const r = rng();
    withSeed(r.seed, () => {
      for (const [count, d] of [
        [1, 2],
        [5, 1],
        [1000, 2],
        [777, 3],
      ] as const) {
        const boxes = new Float64Array(2 * d * count);
        for (let i = 0; i < count; i++) {
          for (let k = 0; k < d; k++) {
            const lo = r.uniform(-1, 1);
            boxes[2 * d * i + k] = lo;
            boxes[2 * d * i + d + k] = lo + r.uniform(0, 0.1);
          }
        }
        const tree = buildBoxTree(boxes, count, d, 4);
        expect(Array.from(tree.order).sort((a, b) => a - b)).toEqual(Array.from({ length: count }, (_, i) => i));
        const seen = new Set<number>();
        const escapes: string[] = [];
        for (let node = 0; node < tree.nodeCount; node++) {
          for (let i = tree.nodeStart[node]!; i < tree.nodeEnd[node]!; i++) {
            const item = tree.order[i]!;
            for (let k = 0; k < d; k++) {
              const inside =
                tree.nodeBox[2 * d * node + k]! <= boxes[2 * d * item + k]! &&
                tree.nodeBox[2 * d * node + d + k]! >= boxes[2 * d * item + d + k]!;
              if (!inside) escapes.push(`item ${item} leaves node ${node} on axis ${k}`);
            }
            if (tree.nodeLeft[node] === -1) {
              if (seen.has(item)) escapes.push(`item ${item} in two leaves`);
              seen.add(item);
            }
          }
        }
        expect(escapes).toEqual([]);
        expect(seen.size).toBe(count);
        // Splits at Morton-code bits: at most 30 code bits plus the middle splits of equal codes.
        expect(tree.depth).toBeLessThanOrEqual(30 + Math.max(0, Math.ceil(Math.log2(count / 4))));
        expect(tree.nodeCount).toBeLessThanOrEqual(2 * count - 1);
      }
    });
  });
});

describe('buildBoxTree (Morton order)', () => {
  test('equal boxes split at the middle: a balanced tree that still covers every item once', () => {
    const count = 100;
    const boxes = new Float64Array(4 * count);
    for (let i = 0; i < count; i++) boxes.set([1, 2, 3, 4], 4 * i);
    const tree = buildBoxTree(boxes, count, 2, 4);
    expect(tree.depth).toBe(Math.ceil(Math.log2(count / 4)));
    expect(Array.from(tree.nodeBox.subarray(0, 4))).toEqual([1, 2, 3, 4]);
    let covered = 0;
    for (let node = 0; node < tree.nodeCount; node++) {
      if (tree.nodeLeft[node] === -1) covered += tree.nodeEnd[node]! - tree.nodeStart[node]!;
    }
    expect(covered).toBe(count);
  });

  test('items in two far clusters: the root splits them apart', () => {
    const boxes = Float64Array.of(0, 0, 1, 1, 100, 100, 101, 101, 0.5, 0.5, 1.5, 1.5, 100.5, 100, 101, 101.5);
    const tree = buildBoxTree(boxes, 4, 2, 1);
    const left = tree.nodeLeft[0]!;
    const right = tree.nodeRight[0]!;
    expect(Array.from(tree.nodeBox.subarray(4 * left, 4 * left + 4))).toEqual([0, 0, 1.5, 1.5]);
    expect(Array.from(tree.nodeBox.subarray(4 * right, 4 * right + 4))).toEqual([100, 100, 101, 101.5]);
  });
});
