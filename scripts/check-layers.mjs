#!/usr/bin/env node
// Enforces the layering of docs/design.md §2: folders are layers with ranks, a file imports only
// from its own folder and from folders of lower rank, and there is no import cycle — between files, and between
// folders (two folders of one rank may not import each other). Type-only imports count: they are dependencies too.
// The library imports nothing outside src/; the editor imports the library only as 'hermite', and its own folders
// have ranks as well. Prints the ranks and the folder graph that holds.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, normalize, relative } from 'node:path';

/** Folder → rank. A file imports only from folders of its own rank or lower, and the folder graph is acyclic. */
const RANKS = {
  src: {
    base: 0,
    math: 1,
    core: 2,
    tangents: 3,
    measure: 4,
    approximate: 5,
    path: 6,
    io: 7,
    animation: 8,
    sweep: 8,
    '(facades)': 9,
    '(index)': 10,
    entry: 10,
  },
  editor: { model: 0, view: 1, interact: 2, panels: 3, '(main)': 4 },
};
/** The only files allowed at the root of src/: the facade classes and the public entry point. */
const SRC_ROOT_FILES = new Set([
  'spline.ts',
  'hermite-segment.ts',
  'hermite-document.ts',
  'hermite-path.ts',
  'approximations.ts',
  'lottie.ts',
  'index.ts',
]);

const files = [];
const walk = (dir) => {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) walk(path);
    else if (/\.ts$/.test(name)) files.push(normalize(path));
  }
};
['src', 'editor'].forEach(walk);

const problems = [];
/** The layer of a file: `{ tree, folder }`, where folder is its first folder below the tree (or a root pseudo-folder). */
const layerOf = (file) => {
  const [tree, ...rest] = file.split('/');
  if (rest.length > 1) return { tree, folder: rest[0] };
  if (tree === 'src') return { tree, folder: rest[0] === 'index.ts' ? '(index)' : '(facades)' };
  return { tree, folder: '(main)' };
};

for (const file of files) {
  const { tree, folder } = layerOf(file);
  if (!(folder in RANKS[tree])) problems.push(`${file}: folder '${folder}' has no rank in scripts/check-layers.mjs`);
  if (tree === 'src' && !file.slice(4).includes('/') && !SRC_ROOT_FILES.has(file.slice(4))) {
    problems.push(`${file}: only the facade classes and index.ts live at the root of src/`);
  }
}

const importRe =
  /(?:^|[\s;])(?:import|export)\s+(?:type\s+)?(?:[^'";]*?\sfrom\s*)?['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g;
const fileGraph = new Map();
const folderGraph = new Map();
for (const file of files) {
  const text = readFileSync(file, 'utf8').replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, '');
  const from = layerOf(file);
  const deps = [];
  for (const m of text.matchAll(importRe)) {
    const spec = m[1] ?? m[2];
    if (!spec.startsWith('.')) {
      if (from.tree === 'src') problems.push(`${file}: the zero-dependency library imports '${spec}'`);
      if (from.tree === 'editor' && spec.startsWith('hermite/'))
        problems.push(`${file}: the editor imports '${spec}', not the public 'hermite'`);
      continue;
    }
    const target = normalize(join(dirname(file), spec));
    const to = layerOf(target);
    if (to.tree !== from.tree) {
      problems.push(
        from.tree === 'editor'
          ? `${file}: the editor must import the library as 'hermite', not ${relative('.', target)}`
          : `${file}: ${from.tree}/ imports ${target}, outside its tree`,
      );
      continue;
    }
    deps.push(target);
    const ranks = RANKS[from.tree];
    if (ranks[to.folder] > ranks[from.folder]) {
      problems.push(
        `${file}: ${from.folder} (rank ${ranks[from.folder]}) imports up into ${to.folder} (rank ${ranks[to.folder]}): ${target}`,
      );
    }
    if (to.folder !== from.folder) {
      const key = `${from.tree}/${from.folder}`;
      if (!folderGraph.has(key)) folderGraph.set(key, new Map());
      const edges = folderGraph.get(key);
      const toKey = `${to.tree}/${to.folder}`;
      if (!edges.has(toKey)) edges.set(toKey, `${file} → ${target}`);
    }
  }
  fileGraph.set(file, deps);
}

// The command-line tool (cli/) is a user of the package: it imports only 'hermite' (the public API, resolved through
// the package's exports to dist/), Node's built-ins and its own files.
const cliFiles = readdirSync('cli').filter((n) => /\.m?js$/.test(n));
for (const name of cliFiles) {
  const file = join('cli', name);
  const text = readFileSync(file, 'utf8').replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, '');
  for (const m of text.matchAll(importRe)) {
    const spec = m[1] ?? m[2];
    const ok = spec === 'hermite' || spec.startsWith('node:') || (spec.startsWith('./') && !spec.includes('/', 2));
    if (!ok)
      problems.push(`${file}: the CLI imports '${spec}'; it may use only 'hermite', node: built-ins and ./ files`);
  }
}

/** Reports every cycle found by a depth-first walk of `graph` (node → iterable of nodes). */
const findCycles = (graph, label) => {
  const state = new Map();
  const stack = [];
  const visit = (node) => {
    state.set(node, 'open');
    stack.push(node);
    for (const dep of graph.get(node)?.keys?.() ?? graph.get(node) ?? []) {
      if (state.get(dep) === 'open') {
        const cycle = [...stack.slice(stack.indexOf(dep)), dep];
        const detail =
          label === 'folder'
            ? ` (${cycle
                .slice(0, -1)
                .map((n, i) => graph.get(n).get(cycle[i + 1]))
                .join('; ')})`
            : '';
        problems.push(`${label} import cycle: ${cycle.join(' → ')}${detail}`);
      } else if (!state.has(dep)) visit(dep);
    }
    stack.pop();
    state.set(node, 'done');
  };
  for (const node of graph.keys()) if (!state.has(node)) visit(node);
};
findCycles(fileGraph, 'file');
findCycles(folderGraph, 'folder');

if (problems.length) {
  console.error(`check-layers: ${problems.length} problem(s)\n  ${problems.join('\n  ')}`);
  process.exit(1);
}
for (const [tree, ranks] of Object.entries(RANKS)) {
  const rows = Object.entries(ranks).map(([folder, rank]) => {
    const uses = [...(folderGraph.get(`${tree}/${folder}`)?.keys() ?? [])].map((k) => k.split('/')[1]).sort();
    const count = files.filter((f) => f.startsWith(`${tree}/`) && layerOf(f).folder === folder).length;
    return `  ${String(rank).padStart(2)}  ${tree}/${folder.padEnd(12)} ${String(count).padStart(3)} files  uses: ${uses.join(', ') || '—'}`;
  });
  console.log(
    `check-layers: ${tree}/ ranks (a folder uses only its own rank or lower, with no cycle)\n${rows.join('\n')}`,
  );
}
console.log(`check-layers: cli/ (${cliFiles.length} files) imports only 'hermite', node: built-ins and its own files`);
console.log(`check-layers: ${files.length} files, the ranks hold and there is no file or folder cycle`);
