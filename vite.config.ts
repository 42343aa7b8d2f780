import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

const here = (p: string) => fileURLToPath(new URL(p, import.meta.url));

/**
 * Timeouts. No test's verdict may depend on machine speed (issue 11: a fresh clone's `npm test` failed on a busy
 * 2-core machine when three tests ran past vitest's 5 s default). Every unit test's CPU time alone was measured on the
 * 2-core development machine (one worker, a setup file reading `process.cpuUsage()` around each test):
 * - `unit`: every test is below 1 s alone (the slowest, 0.9 s, are segmentToQuadratics' exact-bound property in
 *   test/core/segment.test.ts and locateNear in test/measure/curvature-batch.test.ts; all others ≤ 0.7 s). 30 s is
 *   a margin of ≥ 30×: a worker that gets a third of a core (two CPU-bound processes beside two vitest workers on
 *   2 cores) still passes with 10× to spare.
 * - `heavy` (`*.heavy.test.ts`, the stress and fuzz tests of 1–4 s alone; each file states its own time): 120 s, a
 *   margin of ≥ 30× over the slowest, the 25,000-pair arc-length stress test (4.0 s alone).
 * Hooks get the same limits (no unit or heavy hook does real work).
 */
const UNIT_TIMEOUT = 30_000;
const HEAVY_TIMEOUT = 120_000;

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
          testTimeout: 60_000,
          hookTimeout: 120_000,
          fileParallelism: false,
        },
      },
    ],
  },
});
