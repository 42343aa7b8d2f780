#!/usr/bin/env node
// Checks that the documentation resolves, then that every export of src/index.ts is documented.
//
// 1. Citations (comments and text of src/, editor/, test/, e2e/, bench/, scripts/, docs/ and README.md):
//    a. every `docs/<file>` reference names a file that exists, and the section labels that follow a `docs/<file>.md`
//       (`F12`, `§4`, `§7.3`, lists such as `F5, F8` and ranges such as `F5–F14`) exist as heading labels there
//       (`## F12 — …`, `## §4 …`, `### §7.3 …`); a label defined twice is an error too;
//    b. no bare `formulas.md`, `DESIGN.md`, `STYLE.md` or `toolchain.md` citation and no `../shared` path is left:
//       those files are not in the repository, so such a citation does not resolve;
//    c. a bare formula label (`F16`) in src/, test/, scripts/ or docs/ exists in docs/formulas.md;
//    d. relative markdown links `[text](path#anchor)` in the .md files scanned point to a file that exists and, for a
//       markdown target, to a heading that exists.
//    It prints what it checked. Before the real run it runs a self-test on a temporary folder seeded with one bad
//    citation of each kind and fails unless every one is caught (`--self-test` runs only that).
// 2. Placeholder text ("docs pending", "TODO: implement", "[description]") in src/ or editor/.
// 3. typedoc's validator on the public entry point: every export has a doc comment (kurbo's `missing_docs`,
//    enforced) and every `{@link …}` resolves. `--citations-only` skips this slow step.
import { execFileSync } from 'node:child_process';
import {
  existsSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  rmSync,
  statSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const TREES = ['src', 'editor', 'test', 'e2e', 'bench', 'scripts', 'docs'];
const TOP_FILES = ['README.md'];
const EXTENSIONS = /\.(ts|mts|cts|tsx|js|mjs|cjs|html|css|md|py)$/;
const SKIP_DIRS = new Set(['node_modules', 'dist', '.git', 'fixtures', 'api']); // api: docs/api, the generated reference
/** Trees whose bare `F<n>` tokens are formula labels (the editor and the browser tests also name keys like F2). */
const FORMULA_LABEL_TREES = new Set(['src', 'test', 'scripts', 'docs']);
/** This file quotes bad citations in its self-test. */
const SELF = 'scripts/check-docs.mjs';

const LABEL = String.raw`(?:F\d+|§\d+(?:\.\d+)*)`;
const CITATION = /(?<![\w/.:-])docs\/([\w./-]*[\w-])/g;
const FIRST_LABEL = new RegExp(String.raw`^\s+(${LABEL})(?![\w.]*\w)`);
const NEXT_LABEL = new RegExp(String.raw`^(\s*(?:,|/|\band\b|\bor\b)\s*)(${LABEL})(?![\w.]*\w)`);
const RANGE_END = /^\s*[–-]\s*(F?\d+|§?\d+(?:\.\d+)*)(?![\w.]*\w)/;
const SIBLING = /(?<![\w/.:-])([\w-]+\.md)(?![\w/-])/g;
const BARE_FILE = /(?<![\w/.-])(formulas|DESIGN|STYLE|toolchain)\.md\b|\bDESIGN\b(?!\.md)/g;
const SHARED = /(?:\.\.\/|\/work\/)shared\b/g;
const BARE_FORMULA = /(?<![\w.§/-])F(\d{1,2})\b(?![.\d])/g;
const HEADING = /^(#{1,6})\s+(.*?)\s*#*\s*$/gm;
const MD_LINK = /!?\[[^\]\n]*\]\(([^)\s]+)(?:\s+"[^"]*")?\)/g;

/** GitHub's heading anchor: lower case, punctuation and symbols dropped, spaces to hyphens. */
export const slug = (heading) =>
  heading
    .replace(/`/g, '')
    .toLowerCase()
    .replace(/[^\p{L}\p{M}\p{N}\s_-]/gu, '')
    .replace(/ /g, '-');

/** The files to scan under `root`, as paths relative to it. */
function listFiles(root) {
  const files = [];
  const walk = (dir) => {
    if (!existsSync(dir)) return;
    for (const name of readdirSync(dir)) {
      const path = join(dir, name);
      if (statSync(path).isDirectory()) {
        if (!SKIP_DIRS.has(name)) walk(path);
      } else if (EXTENSIONS.test(name)) {
        const rel = relative(root, path).split('\\').join('/');
        if (rel !== SELF) files.push(rel);
      }
    }
  };
  for (const tree of TREES) walk(join(root, tree));
  for (const name of TOP_FILES) if (existsSync(join(root, name))) files.push(name);
  return files;
}

/** Line number (1-based) of offset `i` in `text`. */
const lineOf = (text, i) => text.slice(0, i).split('\n').length;

/**
 * Checks the citations and links of the checkout at `root`. Returns the problems (`file:line: message`) and counts
 * of what was checked.
 */
export function checkCitations(root) {
  const files = listFiles(root);
  const problems = [];
  const counts = { files: files.length, citations: new Map(), labels: 0, bareLabels: 0, links: 0, anchors: 0 };
  /** Heading labels and anchors of a markdown file, read once. */
  const docCache = new Map();
  const docInfo = (rel) => {
    if (!docCache.has(rel)) {
      const text = readFileSync(join(root, rel), 'utf8');
      const labels = new Set();
      const anchors = new Set();
      const seen = new Map();
      for (const m of text.matchAll(HEADING)) {
        const label = m[2].match(new RegExp(`^(${LABEL})(?=[\\s—:.-]|$)`))?.[1];
        if (label) {
          if (labels.has(label)) problems.push(`${rel}:${lineOf(text, m.index)}: the label ${label} is defined twice`);
          labels.add(label);
        }
        const base = slug(m[2]);
        const n = seen.get(base) ?? 0;
        seen.set(base, n + 1);
        anchors.add(n ? `${base}-${n}` : base);
      }
      docCache.set(rel, { labels, anchors });
    }
    return docCache.get(rel);
  };
  const formulas = existsSync(join(root, 'docs/formulas.md')) ? 'docs/formulas.md' : null;

  for (const rel of files) {
    const text = readFileSync(join(root, rel), 'utf8');
    const where = (i) => `${rel}:${lineOf(text, i)}`;
    const covered = []; // [start, end) spans of checked citations, so their labels are not counted again as bare

    // a. docs/<file> references and their labels (inside docs/, also bare sibling names such as `formulas.md F8`).
    const references = [...text.matchAll(CITATION)].map((m) => ({ index: m.index, length: m[0].length, to: m[1] }));
    if (rel.startsWith('docs/')) {
      for (const m of text.matchAll(SIBLING)) references.push({ index: m.index, length: m[0].length, to: m[1] });
    }
    for (const ref of references) {
      const target = `docs/${ref.to}`;
      if (!existsSync(join(root, target)) || !statSync(join(root, target)).isFile()) {
        problems.push(`${where(ref.index)}: ${target} does not exist`);
        continue;
      }
      counts.citations.set(target, (counts.citations.get(target) ?? 0) + 1);
      if (!target.endsWith('.md')) continue;
      const labels = [];
      let rest = text.slice(ref.index + ref.length);
      let used = 0;
      const first = rest.match(FIRST_LABEL);
      if (first) {
        labels.push(first[1]);
        rest = rest.slice(first[0].length);
        used += first[0].length;
        for (;;) {
          const range = rest.match(RANGE_END);
          const next = range ? null : rest.match(NEXT_LABEL);
          if (range) {
            const prefix = labels[labels.length - 1].startsWith('F') ? 'F' : '§';
            labels.push(/^[F§]/.test(range[1]) ? range[1] : prefix + range[1]);
          } else if (next) labels.push(next[2]);
          else break;
          const length = (range ?? next)[0].length;
          rest = rest.slice(length);
          used += length;
        }
      }
      covered.push([ref.index, ref.index + ref.length + used]);
      const known = docInfo(target).labels;
      for (const label of labels) {
        counts.labels++;
        if (!known.has(label)) problems.push(`${where(ref.index)}: ${target} has no section ${label}`);
      }
    }

    // b. bare citations of files that are not in the repository.
    for (const m of rel.startsWith('docs/') ? [] : text.matchAll(BARE_FILE)) {
      problems.push(`${where(m.index)}: '${m[0]}' does not resolve; cite docs/formulas.md or docs/design.md`);
    }
    for (const m of text.matchAll(SHARED)) {
      problems.push(`${where(m.index)}: '${m[0]}' is the team's private folder; cite the repository's docs/`);
    }

    // c. bare formula labels.
    if (formulas && FORMULA_LABEL_TREES.has(rel.split('/')[0])) {
      const known = docInfo(formulas).labels;
      for (const m of text.matchAll(BARE_FORMULA)) {
        if (covered.some(([a, b]) => m.index >= a && m.index < b)) continue;
        counts.bareLabels++;
        if (!known.has(m[0])) problems.push(`${where(m.index)}: ${m[0]} is not a section of docs/formulas.md`);
      }
    }

    // d. relative markdown links.
    if (rel.endsWith('.md')) {
      for (const m of text.matchAll(MD_LINK)) {
        const href = m[1];
        if (/^[a-z][a-z+.-]*:/i.test(href) || href.startsWith('//')) continue;
        const [path, anchor] = href.split('#');
        const target = path
          ? relative(root, resolve(join(root, dirname(rel)), path))
              .split('\\')
              .join('/')
          : rel;
        counts.links++;
        if (!existsSync(join(root, target))) {
          problems.push(`${where(m.index)}: the link ${href} points to ${target}, which does not exist`);
          continue;
        }
        if (anchor && target.endsWith('.md')) {
          counts.anchors++;
          if (!docInfo(target).anchors.has(anchor)) {
            problems.push(`${where(m.index)}: the link ${href}: ${target} has no heading #${anchor}`);
          }
        }
      }
    }
  }
  return { problems, counts };
}

/** Runs the checker on a temporary checkout with one bad citation of each kind; throws unless each is caught. */
function selfTest() {
  const root = mkdtempSync(join(tmpdir(), 'check-docs-'));
  try {
    const write = (rel, text) => {
      mkdirSync(dirname(join(root, rel)), { recursive: true });
      writeFileSync(join(root, rel), text);
    };
    write('docs/formulas.md', '# Formulas\n\n## F1 — One\n\n## F2 — Two\n');
    write('docs/design.md', '# Design\n\n## §5 Errors\n\n### §7.1 Sinks\n');
    const good = [
      '// docs/formulas.md F1, docs/formulas.md F1–F2, docs/design.md §5 and §7.1, docs/formulas.md F2.',
      '/** A bare label F2, a [link](../docs/design.md#5-errors), docs/design.md without a label. */',
    ];
    write('src/good.ts', `${good.join('\n')}\n`);
    write('README.md', 'See [the design](docs/design.md#71-sinks).\n');
    const clean = checkCitations(root);
    if (clean.problems.length) throw new Error(`good citations were rejected:\n  ${clean.problems.join('\n  ')}`);
    const bad = {
      'missing section': '// docs/formulas.md F3',
      'missing range end': '// docs/formulas.md F1–F9',
      'missing subsection': '// docs/design.md §7.2',
      'missing file': '// docs/architecture.md §2',
      'bare formulas.md': '// formulas.md F1',
      'bare DESIGN.md': '// DESIGN.md §5',
      'bare STYLE.md': '// STYLE.md item 19',
      'shared folder': '// ../shared/DESIGN.md',
      'bare label': '// as F7 says',
    };
    const missed = [];
    for (const [kind, line] of Object.entries(bad)) {
      write('src/bad.ts', `${line}\n`);
      if (checkCitations(root).problems.length !== 1) missed.push(`${kind} (${line})`);
    }
    rmSync(join(root, 'src/bad.ts'));
    write('docs/notes.md', '[gone](gone.md) [no anchor](design.md#6-editor) design.md §6\n');
    if (checkCitations(root).problems.length !== 4) missed.push('broken markdown link, anchor or sibling citation');
    if (missed.length) throw new Error(`the checker missed: ${missed.join('; ')}`);
    return Object.keys(bad).length + 4;
  } finally {
    rmSync(root, { recursive: true, force: true });
  }
}

function main() {
  const args = process.argv.slice(2);
  let caught;
  try {
    caught = selfTest();
  } catch (e) {
    console.error(`check-docs: self-test failed: ${e.message}`);
    process.exit(1);
  }
  console.log(`check-docs: self-test caught all ${caught} planted bad citations and links`);
  if (args.includes('--self-test')) return;

  const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
  const { problems, counts } = checkCitations(root);
  const cited = [...counts.citations].map(([file, n]) => `${file} ×${n}`).join(', ');
  console.log(
    `check-docs: scanned ${counts.files} files: ${[...counts.citations.values()].reduce((a, b) => a + b, 0)} docs/ ` +
      `citations (${cited || 'none'}) with ${counts.labels} section labels, ${counts.bareLabels} bare formula ` +
      `labels, ${counts.links} markdown links (${counts.anchors} with anchors)`,
  );
  if (problems.length) {
    console.error(`check-docs: ${problems.length} citation(s) do not resolve\n  ${problems.join('\n  ')}`);
    process.exit(1);
  }

  const placeholders = /\b(docs pending|TODO: implement|not implemented)\b|\[description\]/i;
  const offenders = listFiles(root).filter(
    (f) =>
      /^(src|editor)\//.test(f) && /\.(ts|html|css)$/.test(f) && placeholders.test(readFileSync(join(root, f), 'utf8')),
  );
  if (offenders.length) {
    console.error(`check-docs: placeholder text in ${offenders.join(', ')}`);
    process.exit(1);
  }
  if (args.includes('--citations-only')) return;
  try {
    execFileSync(
      'npx',
      [
        'typedoc',
        '--tsconfig',
        'tsconfig.build.json',
        '--emit',
        'none',
        '--validation.notDocumented',
        '--validation.invalidLink',
        '--treatWarningsAsErrors',
        '--disableSources',
        '--excludePrivate',
        '--excludeInternal',
        '--logLevel',
        'Warn',
        'src/index.ts',
      ],
      { stdio: 'inherit' },
    );
  } catch {
    console.error('check-docs: every export of src/index.ts needs a doc comment (see the warnings above)');
    process.exit(1);
  }
  console.log('check-docs: every citation resolves and every export is documented');
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) main();
