// The `hermite` command line: a table of commands, each with its options (Node's util.parseArgs), help text and
// run function. To add a command, add an entry to COMMANDS (see the existing ones); `--help` and the command list
// follow from the table. Exit codes: 0 done, 1 bad input or a library error, 2 a usage error.
import { readFileSync, writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { parseArgs } from 'node:util';
import { fitPoints, HermiteSpline, offset, simplify } from 'hermite';
import {
  byOption,
  countOption,
  formatOf,
  INPUT_FORMATS,
  interpolateOptions,
  numberOption,
  OUTPUT_FORMATS,
  parseCSVPoints,
  pointsToCSV,
  readCurves,
  samplePoints,
  sniffFormat,
  UsageError,
  writeCurves,
} from './formats.mjs';
import { progressBar } from './progress.mjs';

const VERSION = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8')).version;

/** Options every command takes. */
const COMMON = {
  help: { type: 'boolean', short: 'h', help: 'show this help' },
  debug: { type: 'boolean', help: 'print the stack trace of an error' },
};
const FROM = { type: 'string', help: `input format: ${INPUT_FORMATS.join(', ')} (default: from the extension)` };
const TO = { type: 'string', help: `output format: ${OUTPUT_FORMATS.join(', ')} (default: from the extension)` };
const OUT = { type: 'string', short: 'o', help: 'output file, - for stdout (the default)' };
const METHOD = {
  type: 'string',
  short: 'm',
  help: 'tangent rule: catmull-rom (default), centripetal, chordal, uniform, cardinal, kochanek-bartels, natural, monotone, akima, makima, finite-difference',
};
const COUNT = { type: 'string', short: 'n', help: 'number of points to sample, ≥ 2 (default 100)' };
const BY = { type: 'string', help: 'space the samples evenly in parameter (default) or length' };
const ALPHA = { type: 'string', help: 'Catmull–Rom knot exponent (0 uniform, 0.5 centripetal, 1 chordal)' };
const INDEX = { type: 'string', help: 'use only curve i (0-based) of the input' };

/** How CSV points become a curve (interpolate, and convert from CSV). */
const INTERPOLATION = {
  method: METHOD,
  alpha: ALPHA,
  tension: { type: 'string', help: 'cardinal / Kochanek–Bartels tension' },
  closed: { type: 'boolean', help: 'a closed curve through the CSV points' },
};
/** How curves are written: CSV samples, SVG digits, the tube of a swept mesh. */
const WRITING = {
  count: COUNT,
  by: BY,
  radius: { type: 'string', help: 'tube radius of a swept mesh (obj, glb-mesh; default 0.05)' },
  digits: { type: 'string', help: 'SVG output: fractional digits (default: exact)' },
};

/** The command table. `usage` and `summary` feed the help; `run(args, io)` does the work. */
const COMMANDS = {
  convert: {
    usage: 'hermite convert <in> <out> | hermite convert <in…> --out-dir <dir> --to <format>',
    summary: 'convert curves between SVG, JSON document, glTF/GLB animation, OBJ/GLB swept mesh and CSV points',
    details: [
      'CSV input is interpolated (--method); CSV output is sampled (--count, --by).',
      'glb is a glTF animation (one translation track per curve); glb-mesh and obj sweep a tube (--radius).',
      'Several inputs need --out-dir and --to; each output is named after its input.',
    ],
    options: {
      from: FROM,
      to: TO,
      'out-dir': { type: 'string', help: 'directory for the outputs of several inputs' },
      ...INTERPOLATION,
      index: INDEX,
      tolerance: { type: 'string', help: 'SVG arcs: the largest distance from the true ellipse (default 0.25)' },
      ...WRITING,
    },
    run: convert,
  },
  interpolate: {
    usage: 'hermite interpolate <points.csv> [--method <rule>] [--out <curve.svg|json|…>]',
    summary: 'interpolate CSV points with a tangent rule and write the curve',
    options: {
      ...INTERPOLATION,
      to: TO,
      out: OUT,
      ...WRITING,
    },
    run: interpolate,
  },
  sample: {
    usage: 'hermite sample <curve> [--count <n>] [--by parameter|length] [--out <points.csv>]',
    summary: 'sample points along a curve, evenly in parameter or in arc length, as CSV',
    options: { from: FROM, count: COUNT, by: BY, index: INDEX, out: OUT },
    run: sample,
  },
  fit: {
    usage: 'hermite fit <points.csv> [--tolerance <d>] [--corners] [--out <curve.svg|json|…>]',
    summary: 'fit the fewest cubic segments within a tolerance to CSV points (a pen stroke, a scan)',
    options: {
      tolerance: { type: 'string', help: 'the largest distance from the points (default 0.25)' },
      corners: { type: 'boolean', help: 'keep sharp corners as corners' },
      to: TO,
      out: OUT,
      ...WRITING,
    },
    run: fit,
  },
  simplify: {
    usage: 'hermite simplify <curve> [--tolerance <d>] [--out <curve.svg|json|…>]',
    summary: 'the same curves with fewer knots, within a tolerance',
    options: {
      from: FROM,
      tolerance: { type: 'string', help: 'the largest distance from the input curve (default 0.25)' },
      to: TO,
      out: OUT,
      ...WRITING,
    },
    run: simplifyCommand,
  },
  offset: {
    usage: 'hermite offset <curve> --distance <d> [--tolerance <d>] [--out <curve.svg|json|…>]',
    summary: 'the offset curves at a signed distance (left of travel for d > 0, in a y-up frame)',
    options: {
      from: FROM,
      distance: { type: 'string', short: 'd', help: 'the signed offset distance (required)' },
      tolerance: { type: 'string', help: 'the largest distance from the true offset (default 0.25)' },
      to: TO,
      out: OUT,
      ...WRITING,
    },
    run: offsetCommand,
  },
  measure: {
    usage: 'hermite measure <curve> [--json]',
    summary: 'print length, bounds, extrema and inflections of each curve',
    options: { from: FROM, json: { type: 'boolean', help: 'print JSON instead of text' }, index: INDEX },
    run: measure,
  },
};

function optionLines(options) {
  const rows = Object.entries({ ...options, ...COMMON }).map(([name, o]) => [
    `${o.short ? `-${o.short}, ` : '    '}--${name}${o.type === 'string' ? ' <value>' : ''}`,
    o.help,
  ]);
  const width = Math.max(...rows.map(([a]) => a.length));
  return rows.map(([a, b]) => `  ${a.padEnd(width)}  ${b}`);
}

function commandHelp(name) {
  const c = COMMANDS[name];
  return [`Usage: ${c.usage}`, '', c.summary, ...(c.details ?? []), '', 'Options:', ...optionLines(c.options), ''].join(
    '\n',
  );
}

function mainHelp() {
  const width = Math.max(...Object.keys(COMMANDS).map((n) => n.length));
  return [
    'Usage: hermite <command> [options]',
    '',
    'Cubic Hermite curves and splines from the command line. Files may be - for stdin or stdout.',
    '',
    'Commands:',
    ...Object.entries(COMMANDS).map(([n, c]) => `  ${n.padEnd(width)}  ${c.summary}`),
    '',
    'Options:',
    '  -h, --help     show help (hermite <command> --help for a command)',
    '  -V, --version  print the version',
    '  --debug        print the stack trace of an error',
    '',
  ].join('\n');
}

/**
 * Runs the command line `argv` (without `node` and the script) with the given streams; returns the exit code.
 * @param {string[]} argv
 * @param {{ stdin: NodeJS.ReadableStream & { fd?: number }, stdout: { write(s: string | Uint8Array): unknown }, stderr: { isTTY?: boolean, write(s: string): unknown } }} io
 */
export async function main(argv, io) {
  const debug = argv.includes('--debug');
  try {
    const [first, ...rest] = argv;
    if (first === undefined || first === '--help' || first === '-h' || first === 'help') {
      const topic = first === 'help' ? rest[0] : undefined;
      if (topic !== undefined && !(topic in COMMANDS)) throw new UsageError(`unknown command '${topic}'`);
      io.stdout.write(topic ? commandHelp(topic) : mainHelp());
      return first === undefined ? 2 : 0;
    }
    if (first === '--version' || first === '-V') {
      io.stdout.write(`${VERSION}\n`);
      return 0;
    }
    if (!Object.hasOwn(COMMANDS, first)) {
      throw new UsageError(`unknown command '${first}' (commands: ${Object.keys(COMMANDS).join(', ')})`);
    }
    const command = COMMANDS[first];
    let parsed;
    try {
      parsed = parseArgs({
        args: rest,
        options: { ...command.options, ...COMMON },
        allowPositionals: true,
        strict: true,
      });
    } catch (e) {
      throw new UsageError(e.message.split('\n')[0]);
    }
    if (parsed.values.help) {
      io.stdout.write(commandHelp(first));
      return 0;
    }
    await command.run(parsed, io);
    return 0;
  } catch (e) {
    const usage = e instanceof UsageError;
    const message = e instanceof Error ? e.message : String(e);
    io.stderr.write(`hermite: ${message}\n`);
    if (usage) io.stderr.write(`Try 'hermite ${COMMANDS[argv[0]] ? `${argv[0]} ` : ''}--help'.\n`);
    if (debug && e instanceof Error && e.stack) io.stderr.write(`${e.stack}\n`);
    return usage ? 2 : 1;
  }
}

async function readInput(file, io) {
  if (file === '-') {
    const chunks = [];
    for await (const chunk of io.stdin) chunks.push(typeof chunk === 'string' ? Buffer.from(chunk) : chunk);
    return Buffer.concat(chunks);
  }
  try {
    return readFileSync(file);
  } catch (e) {
    throw new Error(`cannot read ${file}: ${e.code === 'ENOENT' ? 'no such file' : e.message}`);
  }
}

function writeOutput(file, data, io) {
  if (file === undefined || file === '-') {
    io.stdout.write(data);
    return;
  }
  try {
    writeFileSync(file, data);
  } catch (e) {
    throw new Error(`cannot write ${file}: ${e.code === 'ENOENT' ? 'no such directory' : e.message}`);
  }
}

/** The curves of one input file, with its format from --from, its extension or (stdin) its first bytes. */
async function curvesOf(file, values, io) {
  const bytes = await readInput(file, io);
  const format =
    file === '-' && values.from === undefined ? sniffFormat(bytes) : formatOf(file, values.from, INPUT_FORMATS);
  const curves = readCurves(bytes, format, values);
  if (values.index === undefined) return curves;
  const i = Number(values.index);
  if (!Number.isInteger(i) || i < 0 || i >= curves.length) {
    throw new UsageError(`--index must be an integer in [0, ${curves.length - 1}], got '${values.index}'`);
  }
  return [curves[i]];
}

function one(positionals, what) {
  if (positionals.length !== 1) throw new UsageError(`expected one ${what}, got ${positionals.length} arguments`);
  return positionals[0];
}

async function convert({ values, positionals }, io) {
  if (positionals.length === 0) throw new UsageError('expected an input and an output file');
  if (values['out-dir'] === undefined) {
    if (positionals.length !== 2) {
      throw new UsageError(`expected <in> <out>, got ${positionals.length} arguments (several inputs need --out-dir)`);
    }
    const [input, output] = positionals;
    const format = formatOf(output, values.to, OUTPUT_FORMATS, output === '-' ? 'json' : undefined);
    writeOutput(output, writeCurves(await curvesOf(input, values, io), format, values), io);
    return;
  }
  if (values.to === undefined) throw new UsageError('--out-dir needs --to <format>');
  const format = formatOf('-', values.to, OUTPUT_FORMATS);
  const extension = format === 'glb-mesh' ? 'glb' : format;
  const bar = progressBar(io.stderr, positionals.length, 'files');
  for (let i = 0; i < positionals.length; i++) {
    const input = positionals[i];
    if (input === '-') throw new UsageError('--out-dir takes files, not -');
    const name = `${basename(input).replace(/\.[^.]*$/, '')}.${extension}`;
    writeOutput(join(values['out-dir'], name), writeCurves(await curvesOf(input, values, io), format, values), io);
    bar.tick(i + 1);
  }
  bar.end();
}

async function interpolate({ values, positionals }, io) {
  const input = one(positionals, 'CSV file of points');
  const points = parseCSVPoints((await readInput(input, io)).toString('utf8'));
  const spline = HermiteSpline.interpolate(points, interpolateOptions(values));
  const output = values.out ?? '-';
  const format = formatOf(output, values.to, OUTPUT_FORMATS, 'json');
  writeOutput(output, writeCurves([{ name: 'curve', spline }], format, values), io);
}

async function sample({ values, positionals }, io) {
  const curves = await curvesOf(one(positionals, 'curve file'), values, io);
  if (curves.length !== 1) {
    throw new UsageError(`the input has ${curves.length} curves; pick one with --index`);
  }
  const { spline } = curves[0];
  const by = byOption(values.by);
  const count = values.count === undefined ? 100 : countOption(values.count);
  const bar = count >= 1e6 ? progressBar(io.stderr, count, 'points') : progressBar({}, 0, '');
  const points = samplePoints(spline, count, by, (done) => bar.tick(done));
  bar.end();
  writeOutput(values.out ?? '-', pointsToCSV(points, spline.dimension), io);
}

async function measure({ values, positionals }, io) {
  const curves = await curvesOf(one(positionals, 'curve file'), values, io);
  const report = curves.map(({ name, spline }) => {
    const { min, max } = spline.bounds();
    return {
      name,
      dimension: spline.dimension,
      closed: spline.closed,
      segments: spline.segmentCount,
      domain: [...spline.domain],
      length: spline.length(),
      bounds: { min: Array.from(min), max: Array.from(max) },
      extrema: extremaOf(spline),
      inflections: spline.dimension === 2 ? Array.from(spline.inflections()) : null,
    };
  });
  if (values.json) {
    io.stdout.write(`${JSON.stringify(curves.length === 1 ? report[0] : report, null, 2)}\n`);
    return;
  }
  const fmt = (v) => `(${v.map((x) => +x.toPrecision(10)).join(', ')})`;
  const lines = [];
  for (const r of report) {
    lines.push(
      `${r.name}: ${r.dimension}-D, ${r.closed ? 'closed' : 'open'}, ${r.segments} segments, u in ${fmt(r.domain)}`,
    );
    lines.push(`  length       ${+r.length.toPrecision(12)}`);
    lines.push(`  bounds       ${fmt(r.bounds.min)} to ${fmt(r.bounds.max)}`);
    lines.push(
      `  extrema      ${r.extrema.length ? r.extrema.map((e) => `u=${+e.u.toPrecision(10)} (axis ${e.axis})`).join(', ') : 'none'}`,
    );
    if (r.inflections) {
      lines.push(
        `  inflections  ${r.inflections.length ? r.inflections.map((u) => `u=${+u.toPrecision(10)}`).join(', ') : 'none'}`,
      );
    }
  }
  io.stdout.write(`${lines.join('\n')}\n`);
}

/** The stationary points of the coordinates, as `{ u, axis, point }` in ascending u. */
function extremaOf(spline) {
  const { u, axis } = spline.extrema();
  return Array.from(u, (x, i) => ({ u: x, axis: axis[i], point: Array.from(spline.point(x)) }));
}

/** The `--tolerance` option as the library's options object (absent: the library's default). */
function toleranceOf(values) {
  return values.tolerance === undefined ? {} : { tolerance: numberOption(values.tolerance, 'tolerance') };
}

function writeResult(curves, values, io) {
  const output = values.out ?? '-';
  writeOutput(output, writeCurves(curves, formatOf(output, values.to, OUTPUT_FORMATS, 'json'), values), io);
}

async function fit({ values, positionals }, io) {
  const points = parseCSVPoints((await readInput(one(positionals, 'CSV file of points'), io)).toString('utf8'));
  const spline = fitPoints(points, { ...toleranceOf(values), corners: values.corners === true });
  writeResult([{ name: 'curve', spline }], values, io);
}

async function simplifyCommand({ values, positionals }, io) {
  const curves = await curvesOf(one(positionals, 'curve file'), values, io);
  const options = toleranceOf(values);
  writeResult(
    curves.map(({ name, spline }) => ({ name, spline: simplify(spline, options) })),
    values,
    io,
  );
}

async function offsetCommand({ values, positionals }, io) {
  if (values.distance === undefined) throw new UsageError('offset needs --distance <d>');
  const distance = numberOption(values.distance, 'distance');
  const curves = await curvesOf(one(positionals, 'curve file'), values, io);
  const options = toleranceOf(values);
  const out = [];
  for (const { name, spline } of curves) {
    const path = offset(spline, distance, options);
    const many = path.subpaths.length > 1;
    path.subpaths.forEach((s, k) => {
      out.push({ name: many ? `${name}-${k + 1}` : name, spline: s });
    });
  }
  writeResult(out, values, io);
}
