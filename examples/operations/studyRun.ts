/**
 * One cell of the operability study run to its result — shared by the page's Web Workers and the Node entry:
 * the time-domain run of the cell's settings (`runOperationCell`), reduced to the largest hawser tension and fender
 * load, with its wall time and speed-up over real time.
 */
import { runOperationCell, type CellOptions, type OperationCase } from './case.js';
import { TRANSIENT } from './settings.js';
import { cellSettings, extremeOf, type CellResult, type StudyCell, type StudyRequest } from './study.js';

/** Runs cell `cell` of `request` on case `c`. */
export function runStudyCell(c: OperationCase, request: StudyRequest, cell: StudyCell, options: Omit<CellOptions, 'duration'> = {}): CellResult & { speedUp: number } {
  const result = runOperationCell(c, cellSettings(request, cell), { ...options, duration: request.duration });
  return {
    index: cell.index,
    maxHawserTension: extremeOf(result.names, result.statistics, 'hawser ', ' tension'),
    // The library's fender load is minus the compression: the largest compression is minus the smallest load.
    maxFenderLoad: -extremeOf(result.names, result.statistics, 'fender ', ' load', 'min'),
    elapsedMs: result.elapsedMs,
    speedUp: ((request.duration + TRANSIENT) * 1000) / Math.max(result.elapsedMs, 1e-3),
  };
}
