/**
 * How the status line names things: numbers to one decimal (whole above 1000, never "-0.0"), and targets.
 * @module
 */
import type { Target } from '../view/targets.ts';

export const fmt = (x: number) => (Math.abs(x) >= 1000 ? x.toFixed(0) : x.toFixed(1)).replace(/^-(0\.0|0)$/, '$1');

export function describeTarget(t: NonNullable<Target>): string {
  if (t.kind === 'curve') return `the curve at u = ${t.u.toFixed(3)}`;
  if (t.kind === 'knots') return `${t.items.length} knots`;
  if ('index' in t) return t.kind === 'knot' ? `knot P${t.index}` : `the ${t.kind} handle of P${t.index}`;
  return t.kind.toUpperCase();
}
