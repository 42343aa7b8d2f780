// The kurbo peer (bench/kurbo/, interface in bench/kurbo/README.md): built with cargo on first use in a process,
// run once per command on geometry written as JSON. Every function returns `{ skipped: reason }` instead of throwing
// when cargo is missing or the build fails, so that a workload can put a note in the table and go on.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT } from './geometry.mjs';

const DIR = join(ROOT, 'bench/kurbo');
const EXE = join(DIR, 'target/release/hermite-kurbo-peer');
let built;

/** Builds the peer once per process (offline first: Cargo.lock pins every crate; online if the cache is empty). */
export function buildKurbo() {
  if (built) return built;
  try {
    execFileSync('cargo', ['--version'], { stdio: 'ignore' });
  } catch {
    built = { skipped: 'cargo not found, kurbo peer skipped' };
    return built;
  }
  const cargo = (extra) =>
    execFileSync('cargo', ['build', '--release', '--locked', '--quiet', ...extra], {
      cwd: DIR,
      stdio: 'pipe',
      encoding: 'utf8',
    });
  try {
    try {
      cargo(['--offline']);
    } catch {
      cargo([]);
    }
    const version = /name = "kurbo"\nversion = "([^"]+)"/.exec(readFileSync(join(DIR, 'Cargo.lock'), 'utf8'))?.[1];
    built = { exe: EXE, version: version ?? 'unknown' };
  } catch (error) {
    built = { skipped: `cargo build of bench/kurbo failed: ${String(error.stderr || error.message).split('\n')[0]}` };
  }
  return built;
}

/**
 * Runs one command of the peer. `input` is the command's JSON (command, beziers, …; see bench/kurbo/README.md);
 * typed arrays are written as plain arrays. Returns the parsed output, or `{ skipped }`.
 */
export function runKurbo(input) {
  const session = kurboSession(input);
  if (session.skipped) return session;
  try {
    return session.run();
  } catch (error) {
    return { skipped: error.message };
  } finally {
    session.close();
  }
}

/** One round of a peer's timing: a short warm-up (the process is new), one round of ≥ 60 ms. */
export const ONE_ROUND = { warmupMs: 100, warmupOps: 2, rounds: 1, minRoundMs: 60, maxRepsPerRound: 10_000 };

/**
 * The input written once; `run(override)` runs the program with `override` (an object whose keys replace the
 * input's: `timing`, `accuracies`, …) and returns the parsed output (throws with the program's message on failure).
 * `measured(override, pick)` is a case for `timeCases`: each round runs the program once with ONE_ROUND timing (plus
 * `override`), keeps the output in `.last` and reports `pick(output).ms`. `close()` removes the files.
 */
export function kurboSession(input) {
  const b = buildKurbo();
  if (b.skipped) return b;
  const dir = mkdtempSync(join(tmpdir(), 'hermite-kurbo-'));
  const plain = (_k, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v);
  writeFileSync(join(dir, 'in.json'), JSON.stringify(input, plain));
  const run = (override) => {
    const args = [join(dir, 'in.json'), join(dir, 'out.json')];
    if (override) args.push(JSON.stringify(override));
    try {
      execFileSync(b.exe, args, { stdio: 'pipe' });
    } catch (error) {
      throw new Error(`kurbo peer failed on ${input.command}: ${String(error.stderr || error.message).split('\n')[0]}`);
    }
    return JSON.parse(readFileSync(join(dir, 'out.json'), 'utf8'));
  };
  const measured = (name, override = {}, pick = (o) => o) => {
    const c = {
      name,
      last: undefined,
      measure: () => {
        c.last = pick(run({ timing: ONE_ROUND, ...override }));
        return c.last.ms;
      },
    };
    return c;
  };
  return { run, measured, close: () => rmSync(dir, { recursive: true, force: true }) };
}

/** The label of the peer in the table. */
export function kurboLabel(call) {
  return `kurbo ${buildKurbo().version ?? ''} (${call})`;
}
