// The file formats of the `hermite` command: readers turn bytes into splines, writers turn splines into bytes.
// Only the public API of the package is used ('hermite' resolves to the built dist/ through the package's exports).
import {
  Clip,
  createDocument,
  documentToJSON,
  exportGLTF,
  fromSVGPath,
  HermiteSpline,
  importGLTF,
  KeyframeTrack,
  parseDocument,
  sweep,
  toGLB,
  toOBJ,
} from 'hermite';

/** Input formats, and the extensions that select them. */
export const INPUT_FORMATS = ['svg', 'json', 'csv', 'gltf', 'glb'];
/** Output formats: `glb` is a glTF animation; `glb-mesh` and `obj` are a tube swept along each curve. */
export const OUTPUT_FORMATS = ['svg', 'json', 'csv', 'gltf', 'glb', 'glb-mesh', 'obj'];
const EXTENSIONS = { svg: 'svg', json: 'json', csv: 'csv', txt: 'csv', gltf: 'gltf', glb: 'glb', obj: 'obj' };

/** An error in what the user asked for (exit code 2), as opposed to a bad input file (exit code 1). */
export class UsageError extends Error {}

/** The format of `file` from `explicit` (an option), else its extension, else `fallback`. */
export function formatOf(file, explicit, allowed, fallback) {
  if (explicit !== undefined) {
    if (!allowed.includes(explicit)) {
      throw new UsageError(`unknown format '${explicit}'; use one of ${allowed.join(', ')}`);
    }
    return explicit;
  }
  const ext = file === '-' ? undefined : /\.([^./\\]+)$/.exec(file)?.[1]?.toLowerCase();
  const format = ext === undefined ? undefined : EXTENSIONS[ext];
  if (format !== undefined && allowed.includes(format)) return format;
  if (fallback !== undefined) return fallback;
  throw new UsageError(`cannot tell the format of '${file}' from its extension; give it with --from or --to`);
}

/** The format of input bytes read from stdin, by their first character: glTF magic, `<`, `{`, or else CSV. */
export function sniffFormat(bytes) {
  if (bytes.length >= 4 && bytes.toString('latin1', 0, 4) === 'glTF') return 'glb';
  const head = bytes.toString('utf8', 0, Math.min(bytes.length, 512)).trimStart();
  if (head.startsWith('<') || /^[Mm]/.test(head)) return 'svg';
  if (head.startsWith('{')) return head.includes('"asset"') ? 'gltf' : 'json';
  return 'csv';
}

/**
 * Points from CSV text: one point per line, coordinates separated by commas, semicolons, tabs or spaces. Blank lines
 * and lines starting with `#` are skipped; a first line that is not numeric is a header.
 * @throws RangeError naming the line and the field that is not a finite number, or a line of the wrong dimension.
 */
export function parseCSVPoints(text) {
  const points = [];
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i].trim();
    if (line === '' || line.startsWith('#')) continue;
    const fields = line.split(/\s*[,;\t ]\s*/);
    const values = fields.map(Number);
    const bad = fields.findIndex((f, k) => f === '' || !Number.isFinite(values[k]));
    if (bad >= 0) {
      if (points.length === 0 && fields.every((f) => !Number.isFinite(Number(f)))) continue; // a header
      throw new RangeError(`line ${i + 1}, field ${bad + 1}: ${JSON.stringify(fields[bad])} is not a finite number`);
    }
    if (points.length > 0 && values.length !== points[0].length) {
      throw new RangeError(`line ${i + 1} has ${values.length} coordinates, the first point has ${points[0].length}`);
    }
    points.push(values);
  }
  if (points.length < 2) throw new RangeError(`a CSV curve needs at least 2 points, got ${points.length}`);
  return points;
}

/** The `d` attributes of the `<path>` elements of an SVG document, or the text itself when it is path data. */
function svgPathData(text) {
  const trimmed = text.trimStart();
  if (!trimmed.startsWith('<')) return [text];
  const body = text.replace(/<!--[\s\S]*?-->/g, '');
  const list = [];
  for (const m of body.matchAll(/<path\b([^>]*)>/gi)) {
    const d = /(?:^|\s)d\s*=\s*(?:"([^"]*)"|'([^']*)')/.exec(m[1]);
    if (d) list.push(d[1] ?? d[2]);
  }
  if (list.length === 0) throw new RangeError('the SVG document has no <path> element with a d attribute');
  return list;
}

/** The interpolation options of the CLI's `--method`, `--alpha`, `--tension` and `--closed` options. */
export function interpolateOptions(values) {
  const aliases = { centripetal: 0.5, chordal: 1, uniform: 0 };
  const method = values.method ?? 'catmull-rom';
  const options = {};
  if (method in aliases) {
    options.method = 'catmull-rom';
    options.alpha = aliases[method];
  } else options.method = method;
  if (values.alpha !== undefined) options.alpha = numberOption(values.alpha, 'alpha');
  if (values.tension !== undefined) options.tension = numberOption(values.tension, 'tension');
  if (values.closed) options.closed = true;
  return options;
}

/** A numeric option's value. @throws UsageError naming the option. */
export function numberOption(text, name) {
  const x = Number(text);
  if (text === '' || !Number.isFinite(x)) throw new UsageError(`--${name} must be a number, got '${text}'`);
  return x;
}

/** The splines of a spline, document or glTF animation track: `[{ name, spline }]`. */
export function readCurves(bytes, format, values = {}) {
  const text = () => bytes.toString('utf8');
  switch (format) {
    case 'csv':
      return [{ name: 'curve', spline: HermiteSpline.interpolate(parseCSVPoints(text()), interpolateOptions(values)) }];
    case 'svg': {
      const tolerance = values.tolerance === undefined ? undefined : numberOption(values.tolerance, 'tolerance');
      const curves = [];
      for (const d of svgPathData(text())) {
        for (const spline of fromSVGPath(d, tolerance === undefined ? undefined : { tolerance })) {
          curves.push({ name: `path${curves.length + 1}`, spline });
        }
      }
      return curves;
    }
    case 'json': {
      const json = JSON.parse(text());
      if (json?.format === 'hermite-spline') return [{ name: 'curve', spline: HermiteSpline.fromJSON(json) }];
      return parseDocument(json).splines.map(({ name, spline }) => ({ name, spline }));
    }
    case 'gltf':
    case 'glb':
      return curvesOfClip(importGLTF(format === 'glb' ? new Uint8Array(bytes) : text()));
    default:
      throw new UsageError(`cannot read the format '${format}'`);
  }
}

/** Each translation track of a clip with Hermite or linear segments, as the spline with its keys as knots. */
function curvesOfClip(clip) {
  const curves = [];
  for (const [name, track] of clip.tracks) {
    if (track.kind !== 'vector' || track.keyCount < 2 || !name.endsWith('/translation')) continue;
    const n = track.keyCount;
    const times = track.times;
    const modes = track.interpolation;
    const points = [];
    const inTangents = [];
    const outTangents = [];
    for (let i = 0; i < n; i++) {
      points.push(Array.from(track.keyValue(i)));
      inTangents.push(Array.from(track.inTangent(i)));
      outTangents.push(Array.from(track.outTangent(i)));
    }
    for (let i = 0; i + 1 < n; i++) {
      if (modes[i] === 'step') throw new RangeError(`track ${name}: key ${i} steps, which a spline cannot hold`);
      if (modes[i] === 'linear') {
        // A linear segment is the Hermite segment whose tangents are both the chord's slope (exact).
        const slope = points[i + 1].map((x, k) => (x - points[i][k]) / (times[i + 1] - times[i]));
        outTangents[i] = slope;
        inTangents[i + 1] = slope;
      }
    }
    curves.push({
      name: name.slice(0, -'/translation'.length),
      spline: new HermiteSpline({ points, inTangents, outTangents, knots: times }),
    });
  }
  if (curves.length === 0) throw new RangeError('the glTF file has no translation track with two or more keys');
  return curves;
}

/** Flat `count × dimension` samples of a spline, evenly spaced in `by` ('parameter' or 'length'), in chunks. */
export function samplePoints(spline, count, by, onProgress = () => {}) {
  const d = spline.dimension;
  const out = new Float64Array(count * d);
  const CHUNK = 1 << 16;
  if (by === 'parameter' && count <= CHUNK) return spline.sample(count, out);
  const [u0, uN] = spline.domain;
  const total = by === 'length' ? spline.length() : uN - u0;
  const step = total / (count - 1);
  for (let start = 0; start < count; start += CHUNK) {
    const end = Math.min(count, start + CHUNK);
    const at = new Float64Array(end - start);
    for (let j = start; j < end; j++) at[j - start] = j === count - 1 ? total : j * step;
    const us =
      by === 'length' ? spline.parametersAtLengths(at) : at.map((x, j) => (start + j === count - 1 ? uN : u0 + x));
    spline.sampleAt(us, out.subarray(start * d, end * d));
    onProgress(end);
  }
  return out;
}

/** CSV text of flat points, one per line, with an `x,y,z` (or `x1,…,xn`) header. */
export function pointsToCSV(points, dimension) {
  const header =
    dimension <= 3 ? ['x', 'y', 'z'].slice(0, dimension) : Array.from({ length: dimension }, (_, k) => `x${k + 1}`);
  const lines = [header.join(',')];
  for (let i = 0; i < points.length; i += dimension)
    lines.push(Array.from(points.subarray(i, i + dimension)).join(','));
  return `${lines.join('\n')}\n`;
}

/** Lifts a spline of dimension ≤ 3 to 3-D (missing coordinates 0), keeping knots and tangents. */
function to3D(spline, what) {
  const d = spline.dimension;
  if (d > 3) throw new RangeError(`${what} needs curves of dimension 1–3, got ${d}`);
  if (d === 3) return spline;
  const pad = (v) => [...v, 0, 0].slice(0, 3);
  const points = [];
  const inTangents = [];
  const outTangents = [];
  for (let i = 0; i < spline.pointCount; i++) {
    points.push(pad(spline.knotPoint(i)));
    inTangents.push(pad(spline.inTangent(i)));
    outTangents.push(pad(spline.outTangent(i)));
  }
  return new HermiteSpline({ points, inTangents, outTangents, knots: spline.knots, closed: spline.closed });
}

/** One tube mesh around every curve (a circle profile of `radius`), merged. */
function tubes(curves, radius) {
  const profile = fromSVGPath(
    `M${radius} 0A${radius} ${radius} 0 0 1 ${-radius} 0A${radius} ${radius} 0 0 1 ${radius} 0Z`,
  )[0];
  const meshes = curves.map(({ spline }) => sweep(profile, to3D(spline, 'a swept mesh')));
  const sum = (key) => meshes.reduce((n, m) => n + m[key].length, 0);
  const merged = {
    positions: new Float32Array(sum('positions')),
    normals: new Float32Array(sum('normals')),
    uvs: new Float32Array(sum('uvs')),
    indices: new Uint32Array(sum('indices')),
  };
  const at = { positions: 0, normals: 0, uvs: 0, indices: 0 };
  for (const m of meshes) {
    const base = at.positions / 3;
    for (const key of ['positions', 'normals', 'uvs']) {
      merged[key].set(m[key], at[key]);
      at[key] += m[key].length;
    }
    merged.indices.set(
      m.indices.map((i) => i + base),
      at.indices,
    );
    at.indices += m.indices.length;
  }
  return merged;
}

/** The bytes of `curves` written as `format`. */
export function writeCurves(curves, format, values = {}) {
  if (curves.length === 0) throw new RangeError('the input holds no curve');
  switch (format) {
    case 'json':
      return `${JSON.stringify(documentToJSON(createDocument(curves.map(({ name, spline }) => ({ name, spline })))))}\n`;
    case 'svg':
      return svgDocument(curves, values);
    case 'csv': {
      if (curves.length > 1) {
        throw new RangeError(`CSV holds one curve and the input has ${curves.length}; pick one with --index`);
      }
      const { spline } = curves[0];
      const count = values.count === undefined ? 100 : countOption(values.count);
      return pointsToCSV(samplePoints(spline, count, byOption(values.by)), spline.dimension);
    }
    case 'gltf':
    case 'glb': {
      const tracks = curves.map(({ name, spline }, i) => [`${name || `curve${i + 1}`}/translation`, trackOf(spline)]);
      const clip = new Clip({ name: 'hermite', tracks });
      return format === 'glb' ? exportGLTF(clip) : `${JSON.stringify(exportGLTF(clip, { format: 'gltf' }))}\n`;
    }
    case 'obj':
    case 'glb-mesh': {
      const radius = values.radius === undefined ? 0.05 : numberOption(values.radius, 'radius');
      if (!(radius > 0)) throw new UsageError(`--radius must be > 0, got ${radius}`);
      const mesh = tubes(curves, radius);
      return format === 'obj' ? toOBJ(mesh) : toGLB(mesh);
    }
    default:
      throw new UsageError(`cannot write the format '${format}'`);
  }
}

/** The --by option: 'parameter' (the default) or 'length'. */
export function byOption(text) {
  const by = text ?? 'parameter';
  if (by !== 'parameter' && by !== 'length') throw new UsageError(`--by must be parameter or length, got '${by}'`);
  return by;
}

/** A count option: an integer ≥ 2. */
export function countOption(text) {
  const n = Number(text);
  if (!Number.isInteger(n) || n < 2) throw new UsageError(`--count must be an integer ≥ 2, got '${text}'`);
  return n;
}

/** A translation track whose Hermite segments are the spline's (keys at its knots; glTF uses the same tangents). */
function trackOf(spline) {
  const s = to3D(spline, 'a glTF animation');
  const n = s.pointCount;
  const values = [];
  const inTangents = [];
  const outTangents = [];
  for (let i = 0; i <= (s.closed ? n : n - 1); i++) {
    values.push(s.knotPoint(i % n));
    inTangents.push(s.inTangent(i % n));
    outTangents.push(s.outTangent(i % n));
  }
  return new KeyframeTrack({ times: s.knots, values, inTangents, outTangents, tangentMode: 'broken' });
}

function svgDocument(curves, values) {
  const digits = values.digits === undefined ? undefined : numberOption(values.digits, 'digits');
  let min = [Infinity, Infinity];
  let max = [-Infinity, -Infinity];
  const paths = curves.map(({ name, spline }) => {
    if (spline.dimension !== 2)
      throw new RangeError(`SVG holds 2-D curves; '${name}' has dimension ${spline.dimension}`);
    const b = spline.bounds();
    min = [Math.min(min[0], b.min[0]), Math.min(min[1], b.min[1])];
    max = [Math.max(max[0], b.max[0]), Math.max(max[1], b.max[1])];
    const d = spline.toSVGPath(digits === undefined ? undefined : { digits });
    return `  <path d="${d}"/>`;
  });
  const pad = 0.05 * Math.max(max[0] - min[0], max[1] - min[1], 1e-9);
  const box = [min[0] - pad, min[1] - pad, max[0] - min[0] + 2 * pad, max[1] - min[1] + 2 * pad].map(
    (x) => +x.toPrecision(12),
  );
  return [
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${box.join(' ')}">`,
    `<g fill="none" stroke="black" stroke-width="${+(pad / 5).toPrecision(3)}">`,
    ...paths,
    '</g>',
    '</svg>',
    '',
  ].join('\n');
}
