import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

const here = (p: string) => fileURLToPath(new URL(p, import.meta.url));

/**
 * Timeouts. No test's verdict may depend on machine speed: a fresh clone's `npm test` failed on a busy 2-core machine
 * when three tests ran past vitest's 5 s default (issue 11). Each test's CPU time alone was measured on the 2-core
 * development machine (one worker, `--no-file-parallelism`, `process.cpuUsage()` around every test; three runs,
 * the last on main after the merges):
 * - `unit`: every test takes ≤ 1.5 s. The slowest is segmentToQuadratics' exact bound (test/core/segment.test.ts,
 *   0.9–1.5 s across runs); locateNear, locateInterval, the track JSON round trip and affineData take about 1 s, the
 *   rest ≤ 0.85 s. 60 s is a margin of ≥ 40×. In a full `npm test` beside two CPU-bound processes, with other work
 *   on the machine (load ≈ 9 on 2 cores), the slowest took 6.7 s: 9× below.
 * - `heavy` (`*.heavy.test.ts`: the arc-length stress test, the JSON and SVG fuzzers, nearest on long splines; each
 *   file states its times): the slowest is the 25,000-pair arc-length stress test at 4.0–4.6 s alone and 25 s in that
 *   busy run. 300 s is a margin of ≥ 65× over its time alone and 12× over the busy run.
 * Hooks get the same limits (no unit or heavy hook does real work). `npm test` runs all three projects.
 */
const UNIT_TIMEOUT = 60_000;
const HEAVY_TIMEOUT = 300_000;
/**
 * The browser tests wait on Chromium and a preview server, so their time is wall time: the slowest e2e test (a 3-D
 * sweep render in e2e/sweep3d.e2e.test.ts) took 15.5 s in a full `npm test` on the 2-core machine at load ≈ 11, and
 * 25.7 s beside two CPU-bound processes. 120 s per test (240 s for the hooks, which build the app and launch
 * Chromium) leaves ≥ 4.6× on such a machine.
 */
const E2E_TIMEOUT = 120_000;

// The editor app lives in editor/ and builds to dist-app/ so it never clobbers the library's dist/.
// It imports the library as 'hermite', exactly as a user would.
export default defineConfig({
  root: here('./editor'),
  resolve: { alias: { hermite: here('./src/index.ts') } },
  server: { host: '127.0.0.1', port: 5173, strictPort: false },
  preview: { host: '127.0.0.1' },
  build: { outDir: here('./dist-app'), emptyOutDir: true },
  test: {
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          root: here('.'),
          include: ['test/**/*.test.ts'],
          exclude: ['test/**/*.heavy.test.ts'],
          environment: 'node',
          testTimeout: UNIT_TIMEOUT,
          hookTimeout: UNIT_TIMEOUT,
        },
      },
      {
        extends: true,
        test: {
          name: 'heavy',
          root: here('.'),
          include: ['test/**/*.heavy.test.ts'],
          environment: 'node',
          testTimeout: HEAVY_TIMEOUT,
          hookTimeout: HEAVY_TIMEOUT,
        },
      },
      {
        extends: true,
        test: {
          name: 'e2e',
          root: here('.'),
          include: ['e2e/**/*.e2e.test.ts'],
          environment: 'node',
          testTimeout: E2E_TIMEOUT,
          hookTimeout: 2 * E2E_TIMEOUT,
          fileParallelism: false,
        },
      },
    ],
  },
});
