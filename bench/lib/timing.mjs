// Timing: warm up, then repeated rounds; the figure is the median over rounds of the mean time per operation.
// An operation may have an untimed `prepare` step (fresh objects, so that no library answers from a cache).

const now = () => Number(process.hrtime.bigint()) / 1e6; // milliseconds

/** The timing settings of a run: full (median of many rounds) or quick (one short round, a smoke test). */
export function timingSettings(quick) {
  return quick
    ? { warmupMs: 0, warmupOps: 1, rounds: 1, minRoundMs: 0, maxRepsPerRound: 1 }
    : { warmupMs: 400, warmupOps: 3, rounds: 9, minRoundMs: 60, maxRepsPerRound: 10_000 };
}

/**
 * Times `op(state)`, with `state = prepare()` made before each call and not timed.
 * @returns {{ ms: number, roundsMs: number[], reps: number }} median milliseconds per op, every round's mean, and
 *   the reps per round of the last round.
 */
export function timeOp(op, settings, prepare = undefined, overrides = {}) {
  const s = { ...settings, ...overrides };
  // Warm-up: at least warmupOps calls and warmupMs of wall time, so the JIT has compiled the hot paths.
  const start = now();
  for (let i = 0; i < s.warmupOps || now() - start < s.warmupMs; i++) {
    const state = prepare?.();
    op(state);
  }
  const roundsMs = [];
  let reps = 0;
  for (let r = 0; r < s.rounds; r++) {
    let total = 0;
    reps = 0;
    do {
      const state = prepare?.();
      const t0 = now();
      op(state);
      total += now() - t0;
      reps++;
    } while (total < s.minRoundMs && reps < s.maxRepsPerRound);
    roundsMs.push(total / reps);
  }
  const sorted = [...roundsMs].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  const ms = sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
  return { ms, roundsMs, reps };
}

/**
 * Times several cases interleaved: after each case's warm-up, every round runs every case once (the order rotating
 * from round to round), so that a load spike on a shared machine hits all cases alike and the ratios between them
 * stay meaningful. Each case: { name, op(state), prepare?() → state, overrides? } (overrides of minRoundMs,
 * maxRepsPerRound, warmupMs, warmupOps for that case; `rounds` is common). A case measured elsewhere (another
 * process: kurbo, C) has `measure()` → milliseconds per op instead of `op`: it is called once per round, in the same
 * rotation, and does its own warm-up.
 * @returns {Record<string, { ms: number, roundsMs: number[] }>} the median milliseconds per op of each case.
 */
export function timeCases(cases, settings) {
  const now2 = () => Number(process.hrtime.bigint()) / 1e6;
  const config = cases.map((c) => ({ ...settings, ...(c.overrides ?? {}) }));
  cases.forEach((c, i) => {
    if (c.measure) return;
    const s = config[i];
    const start = now2();
    for (let k = 0; k < s.warmupOps || now2() - start < s.warmupMs; k++) c.op(c.prepare?.());
  });
  const rounds = cases.map(() => []);
  for (let r = 0; r < settings.rounds; r++) {
    for (let j = 0; j < cases.length; j++) {
      const i = (j + r) % cases.length;
      const c = cases[i];
      const s = config[i];
      if (c.measure) {
        rounds[i].push(c.measure());
        continue;
      }
      let total = 0;
      let reps = 0;
      do {
        const state = c.prepare?.();
        const t0 = now2();
        c.op(state);
        total += now2() - t0;
        reps++;
      } while (total < s.minRoundMs && reps < s.maxRepsPerRound);
      rounds[i].push(total / reps);
    }
  }
  const out = {};
  cases.forEach((c, i) => {
    const sorted = [...rounds[i]].sort((a, b) => a - b);
    const mid = sorted.length >> 1;
    out[c.name] = {
      ms: sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2,
      roundsMs: rounds[i],
    };
  });
  return out;
}
