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
  const b = buildKurbo();
  if (b.skipped) return b;
  const dir = mkdtempSync(join(tmpdir(), 'hermite-kurbo-'));
  try {
    const plain = (_k, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v);
    writeFileSync(join(dir, 'in.json'), JSON.stringify(input, plain));
    execFileSync(b.exe, [join(dir, 'in.json'), join(dir, 'out.json')], { stdio: 'pipe' });
    return JSON.parse(readFileSync(join(dir, 'out.json'), 'utf8'));
  } catch (error) {
    return {
      skipped: `kurbo peer failed on ${input.command}: ${String(error.stderr || error.message).split('\n')[0]}`,
    };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The label of the peer in the table. */
export function kurboLabel(call) {
  return `kurbo ${buildKurbo().version ?? ''} (${call})`;
}
