/**
 * The panel-method study (`kind: bem`, docs/studies/bem.md): hulls × drafts × periods, one cell a hull at a draft
 * solved at one period for every heading of the case (`solveBem` with all the study's periods and `claimPeriod`
 * taking the cell's, so the solver's choices that depend on the period range — deep water, the lid — are those of
 * one serial solve), its part of the database kept as the cell's payload (bemPayload.ts), and the parts merged back
 * (`mergeByPeriod`) into one database per hull and draft, written as WAMIT and Capytaine files. The cell at the
 * shortest period also solves the ω = 0 / ∞ limits when the case asks for them, so the merged database is the
 * serial solve's bit for bit.
 */
import { VesselHydroError } from '../../errors.js';
import { solveBem } from '../../hydro/bem/solver.js';
import type { HydroDatabase } from '../../hydro/database.js';
import { databaseData, mergeByPeriod, type DatabaseData } from '../../hydro/databaseParts.js';
import { solveRaos } from '../../hydro/frequency.js';
import { writeCapytaineDataset } from '../../io/capytaine.js';
import { writeWamit, writeWamit4, writeWamitMmx } from '../../io/wamitWrite.js';
import { bemSettings, bemConditionKey, invalid, loadBemCase, type BemCase, type BemSettings } from './bemCase.js';
import { decodeDatabaseData, encodeDatabaseData } from './bemPayload.js';
import type { CellOutput, Study, StudyCell, StudyColumn, StudyKind } from './kind.js';

const DEG = Math.PI / 180;

/** The headline columns of a cell (heave and pitch of the first body, excitation at the case's first heading). */
function headlineColumns(firstHeadingDeg: number): { name: string; dof: number; what: 'A' | 'B' | 'X' }[] {
  return [
    { name: 'A33 [kg]', dof: 2, what: 'A' },
    { name: 'B33 [kg/s]', dof: 2, what: 'B' },
    { name: `|X3| at ${firstHeadingDeg} deg [N/m]`, dof: 2, what: 'X' },
    { name: 'A55 [kg·m²]', dof: 4, what: 'A' },
    { name: 'B55 [kg·m²/s]', dof: 4, what: 'B' },
    { name: `|X5| at ${firstHeadingDeg} deg [N·m/m]`, dof: 4, what: 'X' },
  ];
}

/** The result columns of a bem study: panel count, displacement, headline coefficients at the cell's period. */
function bemColumns(study: Study): StudyColumn[] {
  const settings = bemSettings(study);
  return [
    { name: 'panels', role: 'value', type: 'number' },
    { name: 'displacement [kg]', role: 'value', type: 'number' },
    ...headlineColumns(settings.headingsDeg[0]!).map((c) => ({ name: c.name, role: 'value' as const, type: 'number' as const })),
  ];
}

/** The hull and draft of a cell (the case's only hull without a `hull` axis; null without a `draft` axis). */
function cellCondition(settings: BemSettings, cell: StudyCell): { hull: string; draft: number | null } {
  const hull = cell.values.hull ?? settings.hullNames[0]!;
  const draft = cell.values.draft ?? null;
  if (typeof hull !== 'string' || (draft !== null && typeof draft !== 'number')) throw invalid('cell', `cell ${cell.index} has a hull ${JSON.stringify(hull)} and draft ${JSON.stringify(draft)} the study does not have.`);
  return { hull, draft };
}

/** Solves one cell: its hull at its draft at its period (every heading), the part as payload. */
function runBemCell(c: BemCase, cell: StudyCell, onProgress?: (fraction: number) => void): CellOutput {
  const s = c.settings;
  const { hull, draft } = cellCondition(s, cell);
  const condition = c.conditions.get(bemConditionKey(hull, draft));
  const index = s.periods.indexOf(cell.values.period as number);
  if (!condition || index < 0) throw invalid('cell', `cell ${cell.index} (hull ${hull}, draft ${draft}, period ${cell.values.period}) is not a cell of this study.`);
  const limits = s.frequencyLimits && index === 0;
  const db = solveBem([condition.body], {
    periods: s.periods,
    claimPeriod: (i) => i === index,
    headings: s.headingsDeg.map((h) => h * DEG),
    depth: s.depth,
    rho: s.rho,
    g: s.g,
    irregularFrequencyRemoval: s.irregularFrequencyRemoval,
    meanDrift: s.meanDrift,
    frequencyLimits: limits,
    onWarning: c.onWarning,
    // the steps of a claimPeriod solve: setup, the cell's period, the limits (the solver's total counts every period)
    ...(onProgress && { onProgress: (done: number) => onProgress(Math.min(1, done / (limits ? 3 : 2))) }),
  });
  const data = databaseData(db);
  const values: Record<string, number> = { panels: condition.body.mesh.panelCount, 'displacement [kg]': condition.displacement };
  const n = data.dofCount;
  const heading = Array.prototype.indexOf.call(data.headings, s.headingsDeg[0]! * DEG);
  for (const col of headlineColumns(s.headingsDeg[0]!)) {
    const k = col.dof;
    const x = 2 * (heading * n + k);
    values[col.name] = col.what === 'A' ? data.addedMass[0]![k * n + k]! : col.what === 'B' ? data.damping[0]![k * n + k]! : Math.hypot(data.excitation[x]!, data.excitation[x + 1]!);
  }
  return { values, payload: encodeDatabaseData(data) };
}

/** The stem of a merged database's files: `<hull>` or `<hull>_T<draft>` (a decimal point written `p`: `barge_T2p5`). */
export function bemDatabaseStem(hull: string, draft: number | null): string {
  return draft === null ? hull : `${hull}_T${String(draft).replace('.', 'p')}`;
}

/** The files of one merged database: WAMIT .1 .3 .hst (.8), with mass matrices .4 and .mmx, and a Capytaine .nc. */
async function databaseFiles(db: HydroDatabase, stem: string, s: BemSettings, out: Record<string, string | Uint8Array>): Promise<Record<string, string | Uint8Array>> {
  const hull = db.bodies[0]!.name;
  for (const [ext, text] of Object.entries(writeWamit(db, { rho: s.rho, g: s.g }))) if (typeof text === 'string') out[`${hull}/${stem}.${ext}`] = text;
  const mass = db.bodies[0]!.massMatrix;
  if (mass) {
    out[`${hull}/${stem}.4`] = writeWamit4(solveRaos(db, { mass }));
    out[`${hull}/${stem}.mmx`] = writeWamitMmx({ mass }, stem);
  }
  out[`${hull}/${stem}.nc`] = await writeCapytaineDataset(db, { rho: s.rho, g: s.g, waterDepth: s.depth });
  return out;
}

/**
 * The merged databases of a bem study's cells: the cells grouped by (hull, draft) in index order, each group's parts
 * merged by period into one {@link HydroDatabase}, by file stem ({@link bemDatabaseStem}).
 * @throws VesselHydroError `study.corrupt-payload` for a cell without a readable part, `study.incomplete` for a
 *   hull and draft missing a period of the study, `hydro.invalid-data` for parts that do not fit together
 */
export function mergeBemCells(study: Study, cells: readonly { cell: StudyCell; output: CellOutput }[]): Map<string, HydroDatabase> {
  const s = bemSettings(study);
  const groups = new Map<string, { hull: string; draft: number | null; parts: DatabaseData[] }>();
  for (const { cell, output } of cells) {
    const { hull, draft } = cellCondition(s, cell);
    const key = bemConditionKey(hull, draft);
    if (!output.payload) throw new VesselHydroError('study.corrupt-payload', `cell ${cell.index} (hull ${hull}, draft ${draft}, period ${cell.values.period} s) has no panel-method part; run the study again to redo it.`, { field: 'payload' });
    const group = groups.get(key) ?? { hull, draft, parts: [] };
    group.parts.push(decodeDatabaseData(output.payload));
    groups.set(key, group);
  }
  const merged = new Map<string, HydroDatabase>();
  for (const { hull, draft, parts } of groups.values()) {
    const db = mergeByPeriod(parts);
    const missing = s.periods.filter((p) => !db.periods.includes(p));
    if (missing.length > 0) throw new VesselHydroError('study.incomplete', `hull ${hull}${draft === null ? '' : ` at draft ${draft} m`} lacks the cells of period ${missing.join(', ')} s; run them before the merge.`, { field: 'cells' });
    merged.set(bemDatabaseStem(hull, draft), db);
  }
  return merged;
}

/**
 * The panel-method study kind (`kind: bem`): axes `hull` (names of `case.hulls`), `draft` [m] and `period` [s];
 * each cell one hull at one draft and one period (all the case's headings), merged into one database per hull and
 * draft: `<hull>/<hull>_T<draft>.1 .3 .hst` (+ `.8` with mean drift, `.4` and `.mmx` with mass properties) and `.nc`.
 */
export const bemStudy: StudyKind<BemCase> = {
  name: 'bem',
  axes: {
    hull: { description: 'hull (a name of case.hulls)', unit: '', type: 'name' },
    draft: { description: 'draft at the baseline', unit: 'm', type: 'number' },
    period: { description: 'wave period', unit: 's', type: 'number' },
  },
  check: (study) => void bemSettings(study),
  columns: bemColumns,
  load: loadBemCase,
  run: (c, cell, _study, onProgress) => runBemCell(c, cell, onProgress),
  async merge(study, cells) {
    const s = bemSettings(study);
    const out: Record<string, string | Uint8Array> = {};
    for (const [stem, db] of mergeBemCells(study, cells)) await databaseFiles(db, stem, s, out);
    return out;
  },
};
