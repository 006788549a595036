/**
 * The operability study on time-domain statistics, as plain data shared by the page's Web Workers and the Node
 * entry (`tools/operability.mjs`): the cells of an Hs × Tp × heading grid, their split among workers, and the
 * table of each cell's largest hawser tension in the simulated duration against the allowed tension
 * (minimum breaking load over a safety factor).
 */
import type { OperationSettings } from './settings.js';

/** One cell of the grid. */
export interface StudyCell {
  /** Position in the grid: (iHs · nTp + iTp) · nHeading + iHeading. */
  index: number;
  hs: number;
  tp: number;
  headingDeg: number;
}

/** The grid and the run settings shared by every cell. */
export interface StudyRequest {
  hs: readonly number[];
  tp: readonly number[];
  headingsDeg: readonly number[];
  /** Settings of every cell except the sea (hs, tp, heading are the cell's). */
  base: OperationSettings;
  /** Simulated time per cell after the transient [s]. */
  duration: number;
}

/** What a cell gives: the largest tension of any hawser [N], and the largest compression of any fender [N]. */
export interface CellResult {
  index: number;
  maxHawserTension: number;
  maxFenderLoad: number;
  /** Wall time of the cell [ms]. */
  elapsedMs: number;
}

/** Every cell of `request`, Hs-major, then Tp, then heading. */
export function studyCells(request: Pick<StudyRequest, 'hs' | 'tp' | 'headingsDeg'>): StudyCell[] {
  const cells: StudyCell[] = [];
  for (const hs of request.hs) for (const tp of request.tp) for (const headingDeg of request.headingsDeg) cells.push({ index: cells.length, hs, tp, headingDeg });
  return cells;
}

/** Deals `cells` out to `workers` lists, round robin (neighbouring cells, similar in cost, go to different workers). */
export function splitCells<T>(cells: readonly T[], workers: number): T[][] {
  const n = Math.max(1, Math.min(workers, cells.length));
  const out: T[][] = Array.from({ length: n }, () => []);
  cells.forEach((c, i) => out[i % n]!.push(c));
  return out;
}

/** The settings of cell `cell` of `request`. */
export function cellSettings(request: Pick<StudyRequest, 'base'>, cell: StudyCell): OperationSettings {
  return { ...request.base, hs: cell.hs, tp: cell.tp, headingDeg: cell.headingDeg };
}

/**
 * Most extreme value of the channels whose names start with `prefix` and end with `suffix` in a run's
 * statistics: the largest `max`, or with `'min'` the smallest `min` (±∞ when there are none).
 */
export function extremeOf(names: readonly string[], statistics: readonly { min: number; max: number }[], prefix: string, suffix: string, which: 'min' | 'max' = 'max'): number {
  let most = which === 'max' ? -Infinity : Infinity;
  names.forEach((name, i) => {
    if (!name.startsWith(prefix) || !name.endsWith(suffix)) return;
    most = which === 'max' ? Math.max(most, statistics[i]!.max) : Math.min(most, statistics[i]!.min);
  });
  return most;
}

/** Allowed hawser tension [N]: minimum breaking load over the safety factor. */
export function allowedTension(breakingLoad: number, safetyFactor: number): number {
  return breakingLoad / safetyFactor;
}
