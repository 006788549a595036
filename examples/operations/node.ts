/**
 * What the Node entry of the operability study (`tools/operability.mjs`) needs from the page's case, bundled once
 * by Vite and imported by every worker thread: the case, the grid bookkeeping and one cell's run.
 */
import { HAWSER_BREAKING_LOAD } from '../imported/offloadingState.js';
import { SAFETY_FACTOR } from './settings.js';
import { DEFAULT_SETTINGS, type OperationSettings } from './settings.js';
import { allowedTension, type StudyRequest } from './study.js';

export { loadOperationCase } from './caseData.js';
export { runStudyCell } from './studyRun.js';
export { splitCells, studyCells } from './study.js';

/** Allowed hawser tension [N] of the study's go / no-go column. */
export const ALLOWED_HAWSER_TENSION = allowedTension(HAWSER_BREAKING_LOAD, SAFETY_FACTOR);

/** The study request of the command line: the grid, the duration and the settings that differ from the page's defaults. */
export function studyRequest(o: { hs: number[]; tp: number[]; headingsDeg: number[]; duration: number; settings: Partial<OperationSettings> }): StudyRequest {
  return { hs: o.hs, tp: o.tp, headingsDeg: o.headingsDeg, duration: o.duration, base: { ...DEFAULT_SETTINGS, ...o.settings } };
}
