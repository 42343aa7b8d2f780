/**
 * The built-in example the editor opens with: a cursive stroke with a loop and one corner for Spline mode, and an
 * arch for Segment mode. World units are SVG user units, y down.
 * @module
 */

import { newKnot } from './commands.ts';
import { singlePathDoc } from './paths.ts';
import { DEFAULT_ANIMATION } from './track.ts';
import { DEFAULT_OVERLAYS, type Doc, type Knot, type Session } from './types.ts';

const POINTS: readonly (readonly [number, number])[] = [
  [80, 392],
  [272, 344],
  [560, 216],
  [456, 88],
  [344, 192],
  [480, 330],
  [680, 318],
  [850, 160],
];

/** Index of the example's broken (G0) knot. */
export const EXAMPLE_CORNER = 6;

function exampleKnots(): Knot[] {
  const knots = POINTS.map(([x, y]) => newKnot(x, y));
  const corner = knots[EXAMPLE_CORNER]!;
  knots[EXAMPLE_CORNER] = { ...corner, mode: 'G0', inR: [240, 300], outR: [90, -420] };
  return knots;
}

export function exampleDoc(): Doc {
  return singlePathDoc({
    title: 'Cursive stroke',
    spline: { knots: exampleKnots(), closed: false, rule: 'catmull-rom', alpha: 0.5, tension: 0 },
    animation: DEFAULT_ANIMATION,
    segment: {
      p0: [140, 380],
      p1: [560, 380],
      r0: [270, -540],
      r1: [450, 390],
      weight: 1,
      handleScale: 1 / 3,
      basis: 'hermite',
    },
  });
}

export function exampleSession(): Session {
  return {
    content: { doc: exampleDoc(), selection: null },
    mode: 'spline',
    views: { spline: null, segment: null },
    overlays: DEFAULT_OVERLAYS,
  };
}
