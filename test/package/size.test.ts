// The bundle-size target of issue 17: an application that imports interpolate + sample ships under 8 kB gzip
// (esbuild --bundle --minify, gzip -9, as bench/size.mjs measures; here on src/, which esbuild strips as tsc emits).
// Sizes are deterministic for a given esbuild and source, so this is a real guard: a static import that drags the
// HermiteSpline class or the measurement code into the free functions fails it (that bundle is 3–4× larger).
import { expect, test } from 'vitest';
import { bundleSize, ENTRIES, TARGET_BYTES } from '../../bench/size.mjs';

const SRC = new URL('../../src/index.ts', import.meta.url).pathname;

test('interpolate + sample stays under 8 kB gzip, and below the HermiteSpline class', async () => {
  const free = ENTRIES.find((e) => e.id === 'interpolate-sample')!;
  const klass = ENTRIES.find((e) => e.id === 'class-interpolate-sample')!;
  const small = await bundleSize(free.code, SRC);
  const large = await bundleSize(klass.code, SRC);
  expect(small.gzip).toBeLessThan(TARGET_BYTES);
  expect(small.gzip).toBeLessThan(large.gzip / 2);
});
