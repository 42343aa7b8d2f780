// A TypeDoc plugin (`--plugin ./scripts/typedoc-citations.mjs`, used by scripts/build-docs.mjs): the doc comments
// cite the math notes as plain text, `docs/formulas.md F9` or `docs/design.md §5`; on every generated page each such
// citation becomes a link to the note's page in the site, at the cited section.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { slug as githubSlug } from './check-docs.mjs';

/** The notes of docs/ that the site holds, as TypeDoc project documents (documents/<name>.html). */
export const NOTES = ['formulas', 'design', 'formats'];

/** TypeDoc's heading anchor (its default theme's Slugger, lower case): symbols dropped, spaces to hyphens. */
export function typedocSlug(heading) {
  const s = heading
    .trim()
    .replace(/[\u2000-\u206F\u2E00-\u2E7F\\'!"#$%&()*+,./:;<=>?@[\]^`{|}~]/g, '')
    .replace(/\s/g, '-')
    .replace(/--+/, '-');
  return (s || '_').toLocaleLowerCase();
}

/**
 * The headings of a markdown note: `{ github, typedoc, label }` per heading, with each renderer's numbering of
 * repeated anchors, and the heading's section label (`F9`, `§5`, `§7.3`) when it starts with one.
 */
export function headingsOf(text) {
  const list = [];
  const seen = { github: new Map(), typedoc: new Map() };
  const unique = (kind, base) => {
    const n = seen[kind].get(base) ?? 0;
    seen[kind].set(base, n + 1);
    return n ? `${base}-${n}` : base;
  };
  const plain = text.replace(/^```[\s\S]*?^```/gm, '');
  for (const m of plain.matchAll(/^#{1,6}\s+(.*?)\s*#*\s*$/gm)) {
    const title = m[1];
    list.push({
      github: unique('github', githubSlug(title)),
      typedoc: unique('typedoc', typedocSlug(title.replace(/`/g, ''))),
      label: /^(F\d+|§\d+(?:\.\d+)*)(?=[\s—:.-]|$)/.exec(title)?.[1],
    });
  }
  return list;
}

/** @param {import('typedoc').Application} app */
export function load(app) {
  const root = process.cwd();
  const anchors = new Map(
    NOTES.map((name) => {
      const labels = new Map();
      for (const h of headingsOf(readFileSync(join(root, `docs/${name}.md`), 'utf8'))) {
        if (h.label) labels.set(h.label, h.typedoc);
      }
      return [name, labels];
    }),
  );
  const citation = /docs\/(formulas|design|formats)\.md(\s+(F\d+|§\d+(?:\.\d+)*))?/g;
  app.renderer.on('endPage', (page) => {
    if (!page.contents) return;
    const up = '../'.repeat(page.url.split('/').length - 1);
    let inLink = 0;
    page.contents = page.contents
      .split(/(<[^>]*>)/)
      .map((part) => {
        if (part.startsWith('<')) {
          if (/^<a[\s>]/i.test(part)) inLink++;
          else if (/^<\/a>/i.test(part)) inLink = Math.max(0, inLink - 1);
          return part;
        }
        if (inLink) return part;
        return part.replace(citation, (all, name, _, label) => {
          const anchor = label ? anchors.get(name)?.get(label) : undefined;
          return `<a href="${up}documents/${name}.html${anchor ? `#${encodeURIComponent(anchor)}` : ''}">${all}</a>`;
        });
      })
      .join('');
  });
}
