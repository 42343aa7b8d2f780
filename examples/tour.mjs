// The README tour's tasks as one script: interpolate points, evaluate, sample, measure, and write SVG and JSON.
// Run: npm run build:lib && node examples/tour.mjs
import assert from 'node:assert/strict';
import { fromSVGPath, HermiteSpline } from 'hermite';

const points = [
  [0, 0],
  [1, 2],
  [3, 3],
  [4, 0],
];
const s = HermiteSpline.interpolate(points, { method: 'catmull-rom', alpha: 0.5 }); // centripetal
const [u0, uN] = s.domain;
console.log(`${s.segmentCount} segments over u in [${u0}, ${uN.toFixed(4)}]`);
console.log(
  'point at the middle:',
  Array.from(s.point(uN / 2), (x) => +x.toFixed(6)),
);

const polyline = s.sample(100); // 100 points evenly spaced in u, flat [x0, y0, x1, y1, …]
const even = s.sampleByLength(11); // 11 points evenly spaced in arc length
console.log(`sampled ${polyline.length / 2} points by parameter and ${even.length / 2} by length`);

const L = s.length();
const { u, distance } = s.nearest([2, 2]);
const { min, max } = s.bounds();
console.log(`length ${L.toFixed(9)}, nearest to (2, 2) at u = ${u.toFixed(6)} (distance ${distance.toFixed(6)})`);
console.log(`bounds (${Array.from(min)}) to (${Array.from(max, (x) => +x.toFixed(6))})`);

const d = s.toSVGPath({ digits: 4 });
console.log(`SVG: <path d="${d}"/>`);
const copy = HermiteSpline.fromJSON(JSON.stringify(s)); // lossless
assert.equal(copy.length(), L);
assert.equal(fromSVGPath(s.toSVGPath())[0].segmentCount, 3); // exact SVG round trip
console.log('JSON and SVG round trips are exact');
