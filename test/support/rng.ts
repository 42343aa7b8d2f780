/**
 * Seeded random numbers for tests (mulberry32). `SEED=1234 npm run test:unit` reproduces a run; every test that
 * draws from it should report `seed` when it fails (use {@link withSeed}).
 */

/** The suite's seed when `SEED` is unset or empty. */
export const DEFAULT_SEED = 0x5eed1234;

/**
 * Reads a seed from the text of the `SEED` environment value: unset or empty gives {@link DEFAULT_SEED}; otherwise it
 * must be an integer (decimal, or 0x… hex) in [−2³¹, 2³² − 1], the range of both the unsigned seeds this module
 * prints and the signed seeds fast-check prints. It is returned as an unsigned 32-bit integer (`>>> 0`). Anything
 * else (`SEED=abc`, `SEED=1.5`, `SEED=1e3`, `SEED= `, `SEED=4294967296`) is a RangeError naming SEED and the value,
 * rather than the silent 0 that `Number(text) >>> 0` made of it.
 */
export function parseSeed(text: string | undefined): number {
  if (text === undefined || text === '') return DEFAULT_SEED;
  const value = /^\s*([+-]?\d+|0[xX][\da-fA-F]+)\s*$/.test(text) ? Number(text) : Number.NaN;
  if (!(value >= -(2 ** 31) && value <= 2 ** 32 - 1)) {
    throw new RangeError(
      `SEED must be an integer in [-2147483648, 4294967295] (decimal or 0x hex), got ${JSON.stringify(text)}`,
    );
  }
  return value >>> 0;
}

/** The suite's seed: `parseSeed(process.env.SEED)`. */
export const SEED: number = parseSeed(process.env.SEED);

/** A deterministic generator of uniform numbers in [0, 1). */
export interface Rng {
  readonly seed: number;
  /** Uniform in [0, 1). */
  next(): number;
  /** Uniform in [lo, hi). */
  uniform(lo: number, hi: number): number;
  /** Integer in [lo, hi]. */
  int(lo: number, hi: number): number;
  /** `count` points of `dimension` coordinates, uniform in [lo, hi). */
  points(count: number, dimension: number, lo?: number, hi?: number): number[][];
}

/** Creates a mulberry32 generator. */
export function rng(seed: number = SEED): Rng {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const uniform = (lo: number, hi: number) => lo + (hi - lo) * next();
  return {
    seed,
    next,
    uniform,
    int: (lo, hi) => lo + Math.floor(next() * (hi - lo + 1)),
    points: (count, dimension, lo = -1, hi = 1) =>
      Array.from({ length: count }, () => Array.from({ length: dimension }, () => uniform(lo, hi))),
  };
}

/** Runs `body` and, if it throws, rethrows with the seed in the message so the failure can be replayed. */
export function withSeed<T>(seed: number, body: () => T): T {
  try {
    return body();
  } catch (error) {
    if (error instanceof Error) error.message = `[seed ${seed}; replay with SEED=${seed}] ${error.message}`;
    throw error;
  }
}

/** fast-check parameters with the suite's seed, so property runs are reproducible and report it. */
export function fcParams(numRuns = 200): { seed: number; numRuns: number } {
  return { seed: SEED | 0, numRuns };
}
