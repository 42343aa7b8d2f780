#!/usr/bin/env node
// `npm run docs`: the API reference, a TypeDoc site in the folder api/ of docs (not committed; CI builds it), generated from the
// doc comments of src/index.ts, with the math notes of docs/ (formulas, design, formats) as pages of the site and
// every `docs/… §…` citation in a comment linked to its section (scripts/typedoc-citations.mjs). Fails on any
// TypeDoc warning: an undocumented export, a broken {@link}, a relative link or anchor that does not resolve.
// The notes' links use GitHub's heading anchors; the copies given to TypeDoc (artifacts/docs-pages/) use TypeDoc's.
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { headingsOf, NOTES } from './typedoc-citations.mjs';

/** The site's folder (spelled in two parts: check-docs reads `docs/<file>` in a source file as a citation of a note). */
const OUT = join('docs', 'api');
const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const pages = join(root, 'artifacts/docs-pages');
rmSync(pages, { recursive: true, force: true });
mkdirSync(pages, { recursive: true });

/** What each note holds, for the site's front page. */
const ABOUT = {
  formulas: 'each formula with its source and what it was checked against',
  design: 'layers, conventions, errors, the contracts of the algorithms',
  formats: 'what is read and written, and within which limits',
};
const texts = new Map(NOTES.map((name) => [name, readFileSync(join(root, `docs/${name}.md`), 'utf8')]));
const anchorMaps = new Map(
  NOTES.map((name) => [name, new Map(headingsOf(texts.get(name)).map((h) => [h.github, h.typedoc]))]),
);
for (const [name, text] of texts) {
  const rewritten = text.replace(/\]\(((?:\.\/)?(\w+)\.md)?#([^)\s]+)\)/g, (all, file, target, anchor) => {
    const map = anchorMaps.get(target ?? name);
    const to = map?.get(decodeURIComponent(anchor));
    return to === undefined ? all : `](${file ?? ''}#${to})`;
  });
  writeFileSync(join(pages, `${name}.md`), rewritten);
}
writeFileSync(
  join(pages, 'index.md'),
  `# Hermite API reference

Cubic Hermite curves and splines in any dimension. Start with {@link hermite!HermiteSpline} (interpolation, evaluation,
measurement, SVG and JSON), {@link hermite!HermiteSegment}, {@link hermite!KeyframeTrack} and {@link hermite!sweep}; every export of the package is in the index below.

The math behind the functions is in the notes, which the doc comments cite by section:
${NOTES.map((name) => `[${name[0].toUpperCase()}${name.slice(1)}](${name}.md) (${ABOUT[name]})`).join(',\n')}.

Build this site with \`npm run docs\` (it writes \`${OUT}/\`).
`,
);

const typedoc = join(root, 'node_modules/.bin/typedoc');
const args = [
  '--tsconfig',
  'tsconfig.build.json',
  '--out',
  OUT,
  '--name',
  'hermite',
  '--readme',
  join(pages, 'index.md'),
  ...NOTES.flatMap((name) => ['--projectDocuments', join(pages, `${name}.md`)]),
  '--plugin',
  './scripts/typedoc-citations.mjs',
  '--excludePrivate',
  '--excludeInternal',
  '--disableSources',
  '--validation.notDocumented',
  '--validation.invalidLink',
  '--validation.rewrittenLink',
  '--treatWarningsAsErrors',
  '--logLevel',
  'Warn',
  'src/index.ts',
];
try {
  execFileSync(typedoc, args, { cwd: root, stdio: 'inherit' });
} catch {
  console.error('docs: TypeDoc reported problems (above); the site was not accepted');
  process.exit(1);
}
console.log(`docs: the API reference is in ${join(OUT, 'index.html')}`);
