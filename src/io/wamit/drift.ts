/** WAMIT `.8` / `.9` mean drift readers, dimensional (WAMIT User Manual v7, ch. 4.8–4.9). */
import { scanRows, SortedKeys, WamitParseError, type TextRow } from '../text.js';
import { checkComplete, checkHeading, dimensional, dofCountOf, firstColumnKind, isRotation, periodOf, resolve, type WamitOptions } from './options.js';

/** Dimensional mean drift coefficients of a WAMIT `.8` (momentum / far field) or `.9` (pressure) file. */
export interface WamitDriftData {
  /** Wave periods [s], ascending. */
  periods: Float64Array;
  /** Wave headings β [rad] of the unidirectional rows (BETA1 = BETA2), ascending. */
  headings: Float64Array;
  /** 6N (6 for a `.8` file, whose momentum drift is one set of surge, sway and yaw for the whole system). */
  dofCount: number;
  /** Mean load per unit wave amplitude squared at index (iPeriod·nHeadings + iHeading)·dofCount + dof: forces [N/m²], moments [N·m/m²]. */
  values: Float64Array;
  /** Number of bidirectional rows (BETA1 ≠ BETA2) the file held; they are not kept. */
  bidirectionalRows: number;
}

/**
 * Reads a WAMIT mean drift file, `.8` (momentum conservation / far field, DOFs 1, 2, 6) or `.9` (pressure
 * integration, DOFs 1 … 6N), rows `PER BETA1 BETA2 I |F̄| phase Re Im` (WAMIT manual 4.8 and 4.9), into dimensional
 * loads per unit wave amplitude squared: F = F̄ ρ g L for forces [N/m²] and M = M̄ ρ g L² for moments [N·m/m²]
 * (L = ULEN). Only the unidirectional rows BETA1 = BETA2, whose values are real, are kept (their Re column);
 * bidirectional rows are counted and skipped.
 * @throws WamitParseError on a malformed, truncated or duplicated row, a non-positive period, or a file with no unidirectional row
 */
export function parseWamitDrift(text: string, opts?: WamitOptions): WamitDriftData {
  const o = resolve(opts, 'WAMIT .8 file');
  const rows = scanRows(text, o.fileName, { columns: ['PER', 'BETA1', 'BETA2', 'I', '|F|', 'phase', 'Re F', 'Im F'], counts: [8], integerColumns: [3] });
  if (rows.length === 0) throw new WamitParseError(o.fileName, 0, 'no data rows (PER BETA1 BETA2 I |F| phase Re Im) found; is this a WAMIT .8 or .9 mean drift file?');
  const kind = firstColumnKind(rows, o);
  const kept: TextRow[] = [];
  const periodsRaw: number[] = [];
  let maxIndex = 0;
  let bidirectionalRows = 0;
  for (const row of rows) {
    const [first, beta1, beta2, dof] = row.values as [number, number, number, number];
    if (!(first > 0)) throw new WamitParseError(o.fileName, row.line, `column 1 (PER) is ${first}; mean drift needs a positive period or frequency.`, { column: 1 });
    checkHeading(beta1, row.line, 2, o);
    checkHeading(beta2, row.line, 3, o);
    if (beta1 !== beta2) {
      bidirectionalRows++;
      continue;
    }
    kept.push(row);
    periodsRaw.push(periodOf(first, kind, row.line, o));
    maxIndex = Math.max(maxIndex, dof);
  }
  if (kept.length === 0) throw new WamitParseError(o.fileName, 0, `all ${rows.length} rows are bidirectional (BETA1 ≠ BETA2); mean drift needs the unidirectional rows BETA1 = BETA2.`);
  const n = dofCountOf(maxIndex, o.dofCount, o.fileName);
  const periodKeys = new SortedKeys(periodsRaw);
  const headingKeys = new SortedKeys(kept.map((row) => row.values[1]!));
  const nH = headingKeys.values.length;
  const values = new Float64Array(periodKeys.values.length * nH * n);
  const seenLine = new Int32Array(values.length);
  kept.forEach((row, r) => {
    const dof = row.values[3]! - 1;
    const slot = (periodKeys.indexOf(periodsRaw[r]!) * nH + headingKeys.indexOf(row.values[1]!)) * n + dof;
    if (seenLine[slot] !== 0) throw new WamitParseError(o.fileName, row.line, `duplicate row for PER ${row.values[0]}, BETA ${row.values[1]}, I ${row.values[3]} (first given on line ${seenLine[slot]}); remove one of them.`);
    seenLine[slot] = row.line;
    values[slot] = dimensional(row.values[6]!, o.rho * o.g * o.ulen ** (isRotation(dof) ? 2 : 1), row.line, 'Re F', o.fileName);
  });
  checkComplete(seenLine, periodKeys.values, headingKeys.values, n, o);
  return { periods: periodKeys.values, headings: Float64Array.from(headingKeys.values, (deg) => (deg * Math.PI) / 180), dofCount: n, values, bidirectionalRows };
}
