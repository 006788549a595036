/**
 * Progress of `vessel-hydro bem` over all its problems (every period of every worker, and the ω = 0 / ∞ limits): a
 * bar with the elapsed time and an estimate of the time left, one updating line on a terminal, a line per tenth
 * otherwise. The totals are known before any worker starts, so the bar never counts only the threads that reported.
 */

/** Where a run stands: `done` of `total` problems after `elapsedS` seconds. */
export interface ProgressState {
  /** Work done (may be fractional: cells part run); shown rounded down. */
  done: number;
  total: number;
  elapsedS: number;
  /** What is counted (default `problems`). */
  unit?: string;
  /** Put before the bar, e.g. `shard 1/4:`. */
  label?: string;
}

/** A duration as `42 s`, `3 min 20 s` or `1 h 05 min`. */
export function formatDuration(seconds: number): string {
  const s = Math.max(0, Math.round(seconds));
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${String(s % 60).padStart(2, '0')} s`;
  return `${Math.floor(s / 3600)} h ${String(Math.floor((s % 3600) / 60)).padStart(2, '0')} min`;
}

/**
 * The progress line: `[#######.............] 35 % 7/20 problems, 12 s elapsed, about 22 s left`. The time left is
 * the elapsed time scaled by the problems still to do (`estimating…` before the first one is done).
 */
export function progressLine({ done, total, elapsedS, unit = 'problems', label }: ProgressState, width = 24): string {
  const fraction = total > 0 ? Math.min(1, done / total) : 0;
  const filled = Math.round(width * fraction);
  const bar = `[${'#'.repeat(filled)}${'.'.repeat(width - filled)}]`;
  const left = done >= total ? 'done' : done > 0 ? `about ${formatDuration((elapsedS * (total - done)) / done)} left` : 'estimating the time left';
  return `${label ? `${label} ` : ''}${bar} ${(100 * fraction).toFixed(0).padStart(3)} % ${Math.floor(done + 1e-9)}/${total} ${unit}, ${formatDuration(elapsedS)} elapsed, ${left}`;
}

/** Writes progress lines to `write`: on a terminal the same line redrawn (also by `tick()`, for the clock), else one line each tenth. */
export class ProgressPrinter {
  private lastTenth = -1;
  private state: ProgressState;

  constructor(private readonly write: (text: string) => void, private readonly terminal: boolean, total: number, private readonly now: () => number, private readonly started = now(), private readonly words: Pick<ProgressState, 'unit' | 'label'> = {}) {
    this.state = { done: 0, total, elapsedS: 0, ...words };
  }

  /** Records `done` problems finished and prints when due. */
  update(done: number): void {
    this.state = { done, total: this.state.total, elapsedS: (this.now() - this.started) / 1000, ...this.words };
    if (this.terminal) {
      this.write(`\r${progressLine(this.state)}${done >= this.state.total ? '\n' : ''}`);
      return;
    }
    const tenth = Math.floor((10 * done) / this.state.total);
    if (tenth > this.lastTenth) {
      this.lastTenth = tenth;
      this.write(`${progressLine(this.state)}\n`);
    }
  }

  /** Redraws the terminal line with the current clock (between reports); nothing otherwise. */
  tick(): void {
    if (this.terminal && this.state.done < this.state.total) this.update(this.state.done);
  }
}
