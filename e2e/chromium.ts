/**
 * Browser-test support: Debian's Chromium through playwright-core (never a browser download), and the editor app
 * built and served by Vite on a free port.
 * @module
 */
import { mkdtemp, rm } from 'node:fs/promises';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { type Browser, chromium } from 'playwright-core';
import { build, preview } from 'vite';

/** The Chromium binary: `CHROMIUM_PATH`, or Debian's. */
export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** Launch flags. Never `--user-data-dir`: `launch()` already uses a fresh temporary profile, and refuses it. */
export const CHROMIUM_ARGS: readonly string[] = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

export function launchChromium(): Promise<Browser> {
  return chromium.launch({ executablePath: CHROMIUM, headless: true, args: [...CHROMIUM_ARGS] });
}

/** The repository's Vite config (root `editor/`, alias `hermite` → `src/index.ts`). */
export const CONFIG_FILE = fileURLToPath(new URL('../vite.config.ts', import.meta.url));

/** A built and served editor app. */
export interface App {
  /** The page's URL, ending in `/`. */
  readonly url: string;
  /** Stops the server and removes the build. */
  close(): Promise<void>;
}

/**
 * Builds the app with the repository's Vite config and serves the build with `vite preview` on 127.0.0.1 and a
 * port the OS picks. The build goes to a fresh temporary directory rather than `dist-app/`, so parallel runs and a
 * developer's own `npm run build:app` never overwrite each other.
 */
export async function startApp(): Promise<App> {
  const outDir = await mkdtemp(join(tmpdir(), 'hermite-e2e-'));
  try {
    await build({ configFile: CONFIG_FILE, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
    const server = await preview({
      configFile: CONFIG_FILE,
      logLevel: 'warn',
      build: { outDir },
      preview: { host: '127.0.0.1', port: 0, strictPort: true, open: false },
    });
    const address = server.httpServer.address() as AddressInfo | string | null;
    if (!address || typeof address === 'string') {
      await server.close();
      throw new Error(`vite preview is not listening on a TCP port (address: ${String(address)})`);
    }
    return {
      url: `http://127.0.0.1:${address.port}/`,
      async close() {
        await server.close();
        await rm(outDir, { recursive: true, force: true });
      },
    };
  } catch (e) {
    await rm(outDir, { recursive: true, force: true });
    throw e;
  }
}
