/**
 * The operations page's operability study (FPSO + Suezmax side by side: coupled 12-DOF Cummins model with the gap lid,
 * 16 lines, 4 hawsers, 4 fenders, drift) as a study kind, so the seed paper's headline case runs as a sharded batch:
 * `node tools/operability.mjs --write-kind operations-kind.mjs` bundles this module with the case's data into one file,
 * and a study file names it (`kind: ./operations-kind.mjs`) for `vessel-hydro study run`. Each cell is the page's run of
 * its Hs, Tp and heading with the settings of the `case` block, its phases seeded by the cell's seed; it reports the
 * largest hawser tension and fender load after the transient, go when the tension stays within MBL / safety factor.
 */
import { studyInvalid, type VesselHydroError, type CellOutput, type Study, type StudyCell, type StudyColumn, type StudyKind } from 'vessel-hydro';
import { HAWSER_BREAKING_LOAD } from '../imported/offloadingState.js';
import { coupledRadiation, type OperationCase } from './case.js';
import { loadOperationCase } from './caseData.js';
import { DEFAULT_SETTINGS, SAFETY_FACTOR, type OperationSettings } from './settings.js';
import { allowedTension } from './study.js';
import { runStudyCell } from './studyRun.js';

/** The `case` fields: the page's settings other than the sea, and the simulated duration after the transient [s]. */
const CASE_FIELDS = ['duration', 'spreadingS', 'hydro', 'memory', 'drift', 'mooring', 'hawsers', 'fenders', 'rollDampingPercent', 'timeStep', 'suezmaxOffset'] as const;

/** The result columns. */
const COLUMNS: StudyColumn[] = [
  { name: 'max hawser tension [N]', role: 'value', type: 'number' },
  { name: 'max fender load [N]', role: 'value', type: 'number' },
  { name: 'go', role: 'go', type: 'number' },
];

function invalid(study: Study, field: string, message: string): VesselHydroError {
  return studyInvalid(study.fileName, field, message);
}

/** The settings and duration of the `case` block, checked field by field against the page's settings. */
function caseSettings(study: Study): { base: OperationSettings; duration: number } {
  const block = study.case;
  for (const key of Object.keys(block)) if (!(CASE_FIELDS as readonly string[]).includes(key)) throw invalid(study, `case.${key}`, `is not a setting of the operations study (settings: ${CASE_FIELDS.join(', ')}).`);
  const base: OperationSettings = { ...DEFAULT_SETTINGS };
  for (const key of CASE_FIELDS) {
    if (key === 'duration' || block[key] === undefined) continue;
    const value = block[key];
    const expected = typeof DEFAULT_SETTINGS[key];
    if (typeof value !== expected) throw invalid(study, `case.${key}`, `must be a ${expected}, like the page's default ${JSON.stringify(DEFAULT_SETTINGS[key])}.`);
    if (key === 'hydro' && value !== 'coupled-lid' && value !== 'per-ship') throw invalid(study, 'case.hydro', 'must be "coupled-lid" or "per-ship".');
    if (key === 'memory' && value !== 'state-space' && value !== 'convolution') throw invalid(study, 'case.memory', 'must be "state-space" or "convolution".');
    if (typeof value === 'number' && (!Number.isFinite(value) || value < 0 || (key === 'timeStep' && value === 0))) throw invalid(study, `case.${key}`, `must be a finite number ≥ 0${key === 'timeStep' ? ' (and > 0)' : ''}, got ${value}.`);
    (base as unknown as Record<string, unknown>)[key] = value;
  }
  const duration = block['duration'] ?? 10800;
  if (typeof duration !== 'number' || !(duration > 0) || !Number.isFinite(duration)) throw invalid(study, 'case.duration', `must be a positive time in s, got ${JSON.stringify(duration)}.`);
  return { base, duration };
}

/** A worker's loaded case: the page's case and the study's settings, read once. */
interface LoadedOperations {
  c: OperationCase;
  base: OperationSettings;
  duration: number;
}

/** The operations study kind. */
export const operationsStudy: StudyKind<LoadedOperations> = {
  name: 'operations',
  axes: {
    hs: { description: 'significant wave height', unit: 'm', type: 'number' },
    tp: { description: 'peak period', unit: 's', type: 'number' },
    heading: { description: 'main wave direction, travelling to, from the earth x axis (180 = head seas)', unit: 'deg', type: 'number' },
    replication: { description: 'replication (another seed of the same sea state)', unit: '', type: 'number' },
  },
  check: (study) => void caseSettings(study),
  columns: () => COLUMNS,
  load: async (study) => {
    const c = await loadOperationCase();
    const { base, duration } = caseSettings(study);
    // the state-space memory is fitted once per worker, before its first cell
    if (base.hydro === 'coupled-lid' && base.memory === 'state-space') coupledRadiation(c);
    return { c, base, duration };
  },
  run: ({ c, base, duration }: LoadedOperations, cell: StudyCell, _study: Study, onProgress?: (fraction: number) => void): CellOutput => {
    const number = (name: string, fallback: number): number => (typeof cell.values[name] === 'number' ? (cell.values[name] as number) : fallback);
    const request = { hs: [], tp: [], headingsDeg: [], duration, base: { ...base, seed: cell.seed } };
    const r = runStudyCell(c, request, { index: cell.index, hs: number('hs', base.hs), tp: number('tp', base.tp), headingDeg: number('heading', base.headingDeg) }, onProgress ? { onProgress } : {});
    const allowed = allowedTension(HAWSER_BREAKING_LOAD, SAFETY_FACTOR);
    return { values: { 'max hawser tension [N]': r.maxHawserTension, 'max fender load [N]': r.maxFenderLoad, go: r.maxHawserTension <= allowed ? 1 : 0 } };
  },
};

export default operationsStudy;
