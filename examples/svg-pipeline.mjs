// An SVG pipeline: read an icon, turn its path into splines, measure them, move a dot along the outline at equal
// arc-length steps, flatten it into a polyline within a tolerance, and write a new SVG with the exact curve.
// Run: npm run build:lib && node examples/svg-pipeline.mjs [icon.svg] [out.svg]
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { fromSVGPath } from 'hermite';

const file = process.argv[2] ?? new URL('../test/fixtures/icons/heart.svg', import.meta.url);
const text = readFileSync(file, 'utf8');
const d = /<path\b[^>]*\sd="([^"]+)"/.exec(text)?.[1];
assert.ok(d, 'the icon has a <path d="…">');
const splines = fromSVGPath(d, { tolerance: 1e-4 }); // arcs become cubics within 1e-4 units

let vertices = 0;
const dots = [];
for (const s of splines) {
  const { min, max } = s.bounds();
  console.log(
    `subpath: ${s.segmentCount} segments, ${s.closed ? 'closed' : 'open'}, length ${s.length().toFixed(6)}, ` +
      `bounds (${Array.from(min, (x) => +x.toFixed(4))}) to (${Array.from(max, (x) => +x.toFixed(4))})`,
  );
  const even = s.sampleByLength(12);
  for (let j = 0; j < even.length; j += 2)
    dots.push(`<circle cx="${even[j].toFixed(3)}" cy="${even[j + 1].toFixed(3)}" r="0.4"/>`);
  vertices += s.flatten(0.01, { moveTo() {}, lineTo() {}, closePath() {} }); // a polyline within 0.01 units
}
const out = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24">
<path d="${splines.map((s) => s.toSVGPath({ digits: 4 })).join(' ')}" fill="none" stroke="black" stroke-width="0.5"/>
<g fill="crimson">${dots.join('')}</g>
</svg>
`;
if (process.argv[3]) writeFileSync(process.argv[3], out);
console.log(`flattened within 0.01 into ${vertices} vertices; ${dots.length} dots at equal arc length`);
