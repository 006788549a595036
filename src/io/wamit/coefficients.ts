/**
 * WAMIT `.1` (added mass and damping), `.2`/`.3` (exciting forces) and `.4` (motion RAOs) readers, dimensional
 * (WAMIT User Manual v7, ch. 4; scaling in src/io/wamit.ts).
 */
import type { TransferData } from '../../hydro/grid.js';
import { scanRows, SortedKeys, WamitParseError } from '../text.js';
import { checkComplete, checkHeading, dimensional, dofCountOf, firstColumnKind, isRotation, periodOf, reportIncomplete, resolve, toPeriod, type Resolved, type WamitOptions } from './options.js';

/** Dimensional added mass and damping of a WAMIT `.1` file. Matrices are row-major Float64Array(n·n). */
export interface Wamit1Data {
  /** Finite wave periods [s], ascending. */
  periods: Float64Array;
  /** 6N. */
  dofCount: number;
  /** A(ω) [kg, kg·m, kg·m²] per period, row-major n×n. */
  addedMass: Float64Array[];
  /** B(ω) [kg/s, kg·m/s, kg·m²/s] per period, row-major n×n. */
  damping: Float64Array[];
  /** A(ω = 0) (WAMIT PER = −1), or null when the file has no such rows. */
  addedMassZeroFrequency: Float64Array | null;
  /** A(ω = ∞) (WAMIT PER = 0), or null when the file has no such rows. */
  addedMassInfiniteFrequency: Float64Array | null;
}


/** Dimensional exciting forces of a `.2`/`.3`/`.3fk`/`.3sc` file. */
export type Wamit3Data = TransferData;
/** Dimensional motion RAOs of a `.4` file. */
export type Wamit4Data = TransferData;

/**
 * Reads a WAMIT `.1` file (PER I J Ā B̄; PER = −1 and PER = 0 rows, ω = 0 and ω = ∞, hold Ā only) into dimensional
 * added mass A = Ā ρ Lᵏ and damping B = B̄ ρ Lᵏ ω, k = 3 + (I rotational) + (J rotational) (WAMIT manual 4.2).
 * The limit rows follow WAMIT (PER = −1: ω = 0, PER = 0: ω = ∞) also in frequency files unless `limitRows: 'by-value'`.
 * @throws WamitParseError on a malformed, truncated or duplicated row
 */
export function parseWamit1(text: string, opts?: WamitOptions): Wamit1Data {
  const o = resolve(opts, 'WAMIT .1 file');
  const rows = scanRows(text, o.fileName, { columns: ['PER', 'I', 'J', 'A', 'B'], counts: [4, 5], integerColumns: [1, 2] });
  const kind = firstColumnKind(rows, o);
  let maxIndex = 0;
  const periodsRaw: number[] = [];
  for (const row of rows) {
    const [first, i, j] = row.values as [number, number, number];
    maxIndex = Math.max(maxIndex, i, j);
    if (first > 0) {
      if (row.values.length < 5) throw new WamitParseError(o.fileName, row.line, `a row at a finite period needs 5 columns (PER I J A B), found 4: the damping B is missing.`);
      periodsRaw.push(periodOf(first, kind, row.line, o));
    } else if (first !== 0 && first !== -1) {
      throw new WamitParseError(o.fileName, row.line, `column 1 (PER) is ${first}; it must be positive, or −1 / 0 for the zero- and infinite-frequency limits.`);
    }
  }
  const n = dofCountOf(maxIndex, o.dofCount, o.fileName);
  const keys = new SortedKeys(periodsRaw);
  const periods = keys.values;
  const addedMass = Array.from(periods, () => new Float64Array(n * n));
  const damping = Array.from(periods, () => new Float64Array(n * n));
  let zero: Float64Array | null = null;
  let infinite: Float64Array | null = null;
  // Line of the first row for each (period or limit, I, J), to report duplicates.
  const seen = new Int32Array((periods.length + 2) * n * n);
  const limitSlot = (value: number): 'zero' | 'infinite' => {
    // WAMIT: −1 is T = ∞ (ω = 0) and 0 is T = 0 (ω = ∞), in every IPEROUT; 'by-value' reads frequency files literally.
    // A wave-number column never comes from WAMIT (HAMS writes k = 0 for ω = 0), so it is read by value unless told.
    const byValue = kind === 'wavenumber' ? o.limitRows !== 'wamit' : o.limitRows === 'by-value';
    if (kind === 'period' || !byValue) return value === -1 ? 'zero' : 'infinite';
    return value === 0 ? 'zero' : 'infinite';
  };
  for (const row of rows) {
    const [first, iRaw, jRaw, aBar] = row.values as [number, number, number, number];
    const i = iRaw - 1;
    const j = jRaw - 1;
    const scale = o.rho * o.ulen ** (3 + (isRotation(i) ? 1 : 0) + (isRotation(j) ? 1 : 0));
    let slot: number;
    let target: Float64Array;
    if (first > 0) {
      slot = keys.indexOf(toPeriod(first, kind, o));
      target = addedMass[slot]!;
      const omega = (2 * Math.PI) / periods[slot]!;
      damping[slot]![i * n + j] = dimensional(row.values[4]!, scale * omega, row.line, `B(${iRaw},${jRaw})`, o.fileName);
    } else if (limitSlot(first) === 'zero') {
      slot = -1;
      target = zero ??= new Float64Array(n * n);
    } else {
      slot = -2;
      target = infinite ??= new Float64Array(n * n);
    }
    const key = ((slot + 2) * n + i) * n + j;
    const previous = seen[key]!;
    if (previous !== 0) throw new WamitParseError(o.fileName, row.line, `duplicate row for PER ${first}, I ${iRaw}, J ${jRaw} (first given on line ${previous}); remove one of them.`);
    seen[key] = row.line;
    target[i * n + j] = dimensional(aBar, scale, row.line, `A(${iRaw},${jRaw})`, o.fileName);
  }
  if (periods.length === 0 && zero === null && infinite === null) throw new WamitParseError(o.fileName, 0, 'no data rows (PER I J A B) found; is this a WAMIT .1 file?');
  checkRadiationComplete(seen, periods, n, o);
  return { periods, dofCount: n, addedMass, damping, addedMassZeroFrequency: zero, addedMassInfiniteFrequency: infinite };
}

/**
 * Checks that every finite period of a `.1` file has the same (I, J) entries (WAMIT leaves out pairs it did not
 * compute, the same at every period); the limit rows PER = −1 and 0 are not checked. `seen[((ip + 2)·n + i)·n + j]`
 * is nonzero where the file has a row.
 * @throws WamitParseError `wamit.incomplete` naming the first missing entries, unless `o.incomplete` is `warn`
 */
function checkRadiationComplete(seen: Int32Array, periods: Float64Array, n: number, o: Resolved): void {
  const nn = n * n;
  const expected = new Uint8Array(nn);
  for (let ip = 0; ip < periods.length; ip++) for (let k = 0; k < nn; k++) if (seen[(ip + 2) * nn + k] !== 0) expected[k] = 1;
  const wanted = expected.reduce((a, b) => a + b, 0);
  const gaps: string[] = [];
  let count = 0;
  for (let ip = 0; ip < periods.length; ip++) {
    const lacking: string[] = [];
    for (let k = 0; k < nn; k++) if (expected[k] === 1 && seen[(ip + 2) * nn + k] === 0) lacking.push(`${Math.floor(k / n) + 1} ${(k % n) + 1}`);
    if (lacking.length === 0) continue;
    count++;
    if (gaps.length < 4) gaps.push(`period ${periods[ip]} s: ${lacking.length === wanted ? 'no rows' : `no rows for (I J) = ${lacking.slice(0, 6).join(', ')}${lacking.length > 6 ? ` and ${lacking.length - 6} more` : ''}`}`);
  }
  if (count === 0) return;
  const what = `${count} of ${periods.length} periods lack (I, J) rows that the other periods have (${gaps.join('; ')}${count > gaps.length ? '; …' : ''})`;
  reportIncomplete(o, 'wamit.incomplete', `${what}; the file looks cut or damaged. Export it again, or pass incomplete: 'warn' to read the missing values as zero.`, 'wamit.rows-missing', `${o.fileName}: ${what}; those values are taken as zero. Check that the file is complete.`);
}

/** Shared reader of the 7-column period × heading files (`.2`, `.3`, `.3fk`, `.3sc`, `.4`). */
function parseTransfer(text: string, o: Resolved, scaleOf: (dof: number) => number, valueName: string): TransferData {
  const rows = scanRows(text, o.fileName, { columns: ['PER', 'BETA', 'I', `|${valueName}|`, 'phase', `Re ${valueName}`, `Im ${valueName}`], counts: [7], integerColumns: [2] });
  const kind = firstColumnKind(rows, o);
  let maxIndex = 0;
  const periodsRaw: number[] = [];
  const headingsRaw: number[] = [];
  for (const row of rows) {
    const first = row.values[0]!;
    if (!(first > 0)) throw new WamitParseError(o.fileName, row.line, `column 1 (PER) is ${first}; exciting forces and RAOs need a positive period or frequency.`);
    periodsRaw.push(periodOf(first, kind, row.line, o));
    headingsRaw.push(checkHeading(row.values[1]!, row.line, 2, o));
    maxIndex = Math.max(maxIndex, row.values[2]!);
  }
  if (rows.length === 0) throw new WamitParseError(o.fileName, 0, `no data rows (PER BETA I |${valueName}| phase Re Im) found; is this the right file?`);
  const n = dofCountOf(maxIndex, o.dofCount, o.fileName);
  const periodKeys = new SortedKeys(periodsRaw);
  const headingKeysDeg = new SortedKeys(headingsRaw);
  const nP = periodKeys.values.length;
  const nH = headingKeysDeg.values.length;
  const values = new Float64Array(nP * nH * n * 2);
  const seenLine = new Int32Array(nP * nH * n);
  for (let r = 0; r < rows.length; r++) {
    const row = rows[r]!;
    const [, betaDeg, iRaw, , , re, im] = row.values as [number, number, number, number, number, number, number];
    const ip = periodKeys.indexOf(periodsRaw[r]!);
    const ih = headingKeysDeg.indexOf(betaDeg);
    const dof = iRaw - 1;
    const slot = (ip * nH + ih) * n + dof;
    if (seenLine[slot] !== 0) throw new WamitParseError(o.fileName, row.line, `duplicate row for PER ${row.values[0]}, BETA ${betaDeg}, I ${iRaw} (first given on line ${seenLine[slot]}); remove one of them.`);
    seenLine[slot] = row.line;
    const scale = scaleOf(dof);
    values[2 * slot] = dimensional(re, scale, row.line, `Re ${valueName}`, o.fileName);
    values[2 * slot + 1] = dimensional(im, scale, row.line, `Im ${valueName}`, o.fileName);
  }
  checkComplete(seenLine, periodKeys.values, headingKeysDeg.values, n, o);
  const headings = Float64Array.from(headingKeysDeg.values, (deg) => (deg * Math.PI) / 180);
  return { periods: periodKeys.values, headings, dofCount: n, values };
}

/**
 * Reads a WAMIT `.3` exciting-force file (also `.2` Haskind, `.3fk` Froude–Krylov, `.3sc` scattering: same format
 * PER BETA I |X̄| phase Re Im) into dimensional forces per metre of wave amplitude, X = X̄ ρ g Lᵐ, m = 2 for forces
 * and 3 for moments (WAMIT manual 4.3). Re and Im columns are used; BETA is converted to rad.
 * @throws WamitParseError on a malformed, truncated or duplicated row
 */
export function parseWamit3(text: string, opts?: WamitOptions): Wamit3Data {
  const o = resolve(opts, 'WAMIT .3 file');
  return parseTransfer(text, o, (dof) => o.rho * o.g * o.ulen ** (isRotation(dof) ? 3 : 2), 'X');
}

/** Alias of {@link parseWamit3} for the Haskind `.2` file (same format and scaling). */
export function parseWamit2(text: string, opts?: WamitOptions): Wamit3Data {
  return parseWamit3(text, { ...opts, fileName: opts?.fileName ?? 'WAMIT .2 file' });
}

/**
 * Reads a WAMIT `.4` motion-RAO file (PER BETA I |ξ̄| phase Re Im) into RAOs per metre of wave amplitude,
 * ξ = ξ̄ / Lⁿ with n = 0 for translations [m/m] and 1 for rotations [rad/m] (WAMIT manual 4.4).
 * @throws WamitParseError on a malformed, truncated or duplicated row
 */
export function parseWamit4(text: string, opts?: WamitOptions): Wamit4Data {
  const o = resolve(opts, 'WAMIT .4 file');
  const hams = opts?.producer === 'hams';
  // HAMS writes i·ξ/(ρg): multiply by −i·ρg, i.e. ρg in the scale (checked for overflow per row), then (re, im) → (im, −re).
  const rhoG = hams ? o.rho * o.g : 1;
  const data = parseTransfer(text, o, (dof) => (isRotation(dof) ? rhoG / o.ulen : rhoG), 'ξ');
  if (hams) {
    const v = data.values;
    for (let k = 0; k < v.length; k += 2) {
      const re = v[k]!;
      v[k] = v[k + 1]!;
      v[k + 1] = -re;
    }
  }
  return data;
}
