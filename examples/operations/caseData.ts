/** The operation's case with the side-by-side data files bundled by Vite (page, Web Worker, Node bundle). */
import { loadCaseTexts, loadDriftText } from '../imported/data.js';
import { operationCase, type OperationCase } from './case.js';

/** Loads the texts of `data/side-by-side/` (and the ships' own data with their `.8` drift) and builds the case. */
export async function loadOperationCase(): Promise<OperationCase> {
  const [sbs, fpso, suezmax, fpso8, suezmax8] = await Promise.all([loadCaseTexts('side-by-side'), loadCaseTexts('fpso'), loadCaseTexts('suezmax'), loadDriftText('fpso'), loadDriftText('suezmax')]);
  return operationCase(sbs, { fpso: { ...fpso, '8': fpso8 }, suezmax: { ...suezmax, '8': suezmax8 } });
}
