// A progress bar on stderr for long batches (many files, millions of points), drawn only when stderr is a terminal,
// so pipes, logs and tests see nothing of it. At most one redraw per 1 % of progress.

/**
 * @param {{ isTTY?: boolean, columns?: number, write(text: string): unknown }} stream where to draw (stderr)
 * @param {number} total the number of steps, > 0
 * @param {string} label what is being counted, e.g. "files" or "points"
 * @returns {{ tick(done: number): void, end(): void }} `tick(done)` with the steps done so far; `end()` clears the line
 */
export function progressBar(stream, total, label) {
  if (!stream.isTTY || !(total > 0)) return { tick() {}, end() {} };
  let shown = -1;
  const width = Math.max(10, Math.min(40, (stream.columns ?? 80) - 40));
  return {
    tick(done) {
      const percent = Math.floor((100 * Math.min(done, total)) / total);
      if (percent === shown) return;
      shown = percent;
      const filled = Math.round((width * percent) / 100);
      stream.write(`\r[${'#'.repeat(filled)}${'.'.repeat(width - filled)}] ${percent}% ${done}/${total} ${label}`);
    },
    end() {
      if (shown >= 0) stream.write('\r\x1b[2K');
    },
  };
}
