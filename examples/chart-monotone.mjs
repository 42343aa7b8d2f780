// A d3-style line chart: data points through a monotone cubic (PCHIP: no overshoot between data points), scaled
// into a 480 × 240 chart and written as an SVG document with the line, the dots and a baseline.
// Run: npm run build:lib && node examples/chart-monotone.mjs [out.svg]
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { HermiteSpline } from 'hermite';

const data = [
  { month: 0, value: 12 },
  { month: 1, value: 18 },
  { month: 2, value: 18 },
  { month: 3, value: 31 },
  { month: 4, value: 25 },
  { month: 5, value: 40 },
  { month: 6, value: 38 },
];
const width = 480;
const height = 240;
const margin = 24;
const x = (m) => margin + (m / 6) * (width - 2 * margin); // like d3.scaleLinear().domain([0, 6]).range([…])
const y = (v) => height - margin - (v / 45) * (height - 2 * margin);

// Interpolate in data space as a function graph (1-D values at the months), then map to the screen: the monotone
// rule keeps every segment between its two data values, so the chart never invents a peak.
const curve = HermiteSpline.interpolate(
  data.map((d) => [d.value]),
  { method: 'monotone', knots: data.map((d) => d.month) },
);
const flat = curve.sample(121);
const months = Array.from({ length: 121 }, (_, j) => (6 * j) / 120);
for (let j = 0; j < 120; j++) {
  const k = Math.min(5, Math.floor(months[j])); // the data interval of sample j
  const lo = Math.min(data[k].value, data[k + 1].value);
  const hi = Math.max(data[k].value, data[k + 1].value);
  assert.ok(flat[j] >= lo - 1e-9 && flat[j] <= hi + 1e-9, `overshoot at month ${months[j]}`);
}
// The same curve drawn exactly, with cubic Béziers: a 2-D spline whose x is the month (a linear coordinate).
const line = HermiteSpline.interpolate(
  data.map((d) => [x(d.month), y(d.value)]),
  { method: 'monotone', knots: data.map((d) => d.month) },
);
const dots = data.map((d) => `<circle cx="${x(d.month)}" cy="${y(d.value).toFixed(2)}" r="3"/>`).join('');
const svg = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${width} ${height}">
<line x1="${margin}" y1="${height - margin}" x2="${width - margin}" y2="${height - margin}" stroke="#999"/>
<path d="${line.toSVGPath({ digits: 2 })}" fill="none" stroke="steelblue" stroke-width="2"/>
<g fill="steelblue">${dots}</g>
</svg>
`;
if (process.argv[2]) writeFileSync(process.argv[2], svg);
console.log(`chart: ${data.length} points, ${line.segmentCount} Bézier segments, no overshoot in 121 samples`);
console.log(svg.split('\n')[2].slice(0, 100));
