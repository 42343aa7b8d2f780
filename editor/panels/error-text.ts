/**
 * Error text for people: one sentence saying what went wrong and what to do, chosen from the library's message
 * (which stays one click away, under "Details" in the banner). The library's messages name the argument, the
 * offset and the limit (docs/design.md §5); these sentences name none of that.
 * @module
 */

/** Patterns of library and browser messages, most specific first, and the sentence each gets. */
const SENTENCES: readonly (readonly [RegExp, string])[] = [
  [
    /MAX_[A-Z_]+|too (long|large|many)|exceeds|at most/i,
    'The file is larger than the editor opens: try a smaller one.',
  ],
  [
    /moveto|path data|command/i,
    'The SVG path data is not valid: it must start with a move (M) and have all its numbers.',
  ],
  [
    /JSON|Unexpected token|Unexpected end/i,
    'The text is not a readable JSON document: it may be cut short or not JSON.',
  ],
  [/version/i, 'The file was written by a newer version: update the editor to open it.'],
  [/svg/i, 'The SVG file could not be read: it has no path the editor can open.'],
];

/** The sentence for a failed import (or, with `importing` false, another action) with the library's `detail`. */
export function peopleText(detail: string, importing = true): string {
  if (!importing) return 'The editor could not do this with the current document: the details say why.';
  for (const [pattern, sentence] of SENTENCES) if (pattern.test(detail)) return sentence;
  return 'The file is not a document the editor can open.';
}
