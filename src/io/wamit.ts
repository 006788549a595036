/**
 * Readers for WAMIT numeric output files (WAMIT User Manual v7, ch. 4 "Output": `.1` added mass and damping,
 * `.2`/`.3`/`.3fk`/`.3sc` exciting forces, `.4` motion RAOs, `.hst` hydrostatic restoring; ch. 4.3 / 4.9 for
 * the `.frc` and `.mmx` mass and external force matrices). The files are nondimensional with ρ, g and the
 * length scale ULEN = L; every reader returns dimensional SI values (CONVENTIONS.md, "WAMIT numeric output files"):
 * A = Ā ρ Lᵏ, B = B̄ ρ Lᵏ ω (k = 3, 4, 5), X = X̄ ρ g Lᵐ (m = 2, 3), ξ = ξ̄ / Lⁿ (n = 0, 1), C = C̄ ρ g Lᵏ (k = 2, 3, 4)
 * per metre of wave amplitude. Phases are WAMIT's e^{+iωt} leads relative to the incident wave at the earth origin.
 */
import type { Complex } from '../math/complex.js';
import type { Matrix } from '../math/matrix.js';
import { dispersionOmega } from '../environment/waves.js';
import { defaultEnvironment } from '../environment/environment.js';
import { HydroDatabase, flatToMatrix, type HydroBodyInput, type MeanDriftData, type WamitForceMatrices } from '../hydro/database.js';
import type { TransferData } from '../hydro/grid.js';
import { isRotationalDof } from '../hydro/dofs.js';
import { ignoreWarnings, type WarningHandler } from '../warnings.js';
import { parseFortranNumber, scanRows, SortedKeys, textLines, WamitParseError, type TextRow } from './text.js';

/**
 * What the first column of a WAMIT file holds (WAMIT's IPEROUT): period [s], ω [rad/s], f [Hz], wave number k [rad/m]
 * (HAMS `Output_frequency_type` 1 or 2, converted with ω² = g k tanh(k h) at the `depth` option), or detect.
 */
export type WamitFirstColumn = 'period' | 'omega' | 'hz' | 'wavenumber' | 'auto';

/** Options of the WAMIT readers. */
export interface WamitOptions {
  /** Water density [kg/m³] used to dimensionalise; default 1025. */
  rho?: number;
  /** Gravity [m/s²] used to dimensionalise; default 9.81. */
  g?: number;
  /** WAMIT length scale ULEN [m]; default 1. */
  ulen?: number;
  /** Name used in error messages; default e.g. `WAMIT .1 file`. */
  fileName?: string;
  /**
   * Meaning of the first column: `period` (default, IPEROUT = 1), `omega` (rad/s, IPEROUT = 2), `hz`, or `auto`
   * (frequency when every positive value is below 3.2 — full-scale wave periods are above 3.2 s — with a
   * `wamit.frequency-detected` warning).
   */
  firstColumn?: WamitFirstColumn;
  /**
   * Water depth h [m] used to turn a `wavenumber` first column into ω = √(g k tanh(k h)); default Infinity
   * (deep water, ω = √(g k)). Only read when `firstColumn` is `wavenumber`.
   */
  depth?: number;
  /**
   * Meaning of the `.1` limit rows. `wamit` (default): PER = −1 is ω = 0 and PER = 0 is ω = ∞ whatever the first
   * column holds, as WAMIT writes them. `by-value`: the value is read literally in the unit of the first column
   * (in a frequency file 0 is ω = 0 and −1 stands for ω = ∞), as HAMS writes frequency files. A `wavenumber`
   * first column (only HAMS writes those) defaults to `by-value`.
   */
  limitRows?: 'wamit' | 'by-value';
  /**
   * Program that wrote the file. `wamit` (default) reads every file as WAMIT defines it. `hams`: HAMS (Liu 2019)
   * writes its `.4` motion RAOs as i·ξ/(ρg) — 90° ahead and ρg too small, the same at every period, heading and DOF
   * (found on its certification cases; its `.1`, `.3` and `.hst` follow WAMIT) — and `parseWamit4` multiplies them
   * by −i·ρg. Only `.4` is affected. Pass HAMS's own g (9.80665) and ρ.
   */
  producer?: 'wamit' | 'hams';
  /** Forces the DOF count (6N) instead of taking it from the largest index in the file. */
  dofCount?: number;
  /** Receives legal-but-suspicious findings (detected frequency column, periods missing from a file). */
  onWarning?: WarningHandler;
}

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

/** Dimensional restoring of a `.hst` file. */
export interface WamitHstData {
  /** 6N. */
  dofCount: number;
  /** C [N/m, N, N·m/rad] row-major n×n (hydrostatic plus gravitational, as WAMIT writes it). */
  restoring: Float64Array;
}

interface Resolved {
  rho: number;
  g: number;
  ulen: number;
  fileName: string;
  firstColumn: WamitFirstColumn;
  depth: number;
  limitRows: 'wamit' | 'by-value' | undefined;
  dofCount: number | undefined;
  onWarning: WarningHandler;
}

function resolve(opts: WamitOptions | undefined, defaultName: string): Resolved {
  const rho = opts?.rho ?? defaultEnvironment.rho;
  const g = opts?.g ?? defaultEnvironment.g;
  const ulen = opts?.ulen ?? 1;
  const fileName = opts?.fileName ?? defaultName;
  for (const [name, value] of [['rho', rho], ['g', g], ['ulen', ulen]] as const) {
    if (!(value > 0) || !Number.isFinite(value)) throw new WamitParseError(fileName, 0, `option ${name} must be a positive finite number, got ${value}.`, { code: 'wamit.invalid-option', field: name });
  }
  const dofCount = opts?.dofCount;
  if (dofCount !== undefined && !(Number.isInteger(dofCount) && dofCount > 0 && dofCount % 6 === 0)) {
    throw new WamitParseError(fileName, 0, `option dofCount must be a positive multiple of 6 (6 per body), got ${dofCount}.`, { code: 'wamit.invalid-option', field: 'dofCount' });
  }
  const depth = opts?.depth ?? Infinity;
  if (!(depth > 0)) throw new WamitParseError(fileName, 0, `option depth must be a positive number of metres (Infinity for deep water), got ${depth}.`, { code: 'wamit.invalid-option', field: 'depth' });
  const firstColumn = opts?.firstColumn ?? 'period';
  if (!['period', 'omega', 'hz', 'wavenumber', 'auto'].includes(firstColumn)) throw new WamitParseError(fileName, 0, `option firstColumn must be 'period', 'omega', 'hz', 'wavenumber' or 'auto', got '${String(firstColumn)}'.`, { code: 'wamit.invalid-option', field: 'firstColumn' });
  return { rho, g, ulen, fileName, firstColumn, depth, limitRows: opts?.limitRows, dofCount, onWarning: opts?.onWarning ?? ignoreWarnings };
}

const isRotation = isRotationalDof;

function dofCountOf(maxIndex: number, forced: number | undefined, fileName: string): number {
  const fromFile = Math.ceil(maxIndex / 6) * 6;
  if (forced === undefined) return Math.max(fromFile, 6);
  if (fromFile > forced) throw new WamitParseError(fileName, 0, `the file has DOF index ${maxIndex} but option dofCount is ${forced}; raise dofCount to at least ${fromFile}.`, { code: 'wamit.invalid-option', field: 'dofCount' });
  return forced;
}

/** Decides once per file whether the first column holds periods or frequencies. */
type ColumnKind = 'period' | 'omega' | 'hz' | 'wavenumber';

function firstColumnKind(rows: readonly TextRow[], o: Resolved): ColumnKind {
  if (o.firstColumn !== 'auto') return o.firstColumn;
  let largest = 0;
  for (const row of rows) largest = Math.max(largest, row.values[0]!);
  if (largest > 0 && largest < 3.2) {
    o.onWarning({ code: 'wamit.frequency-detected', message: `${o.fileName}: every value of the first column is below 3.2, so it was read as wave frequency ω [rad/s]; pass firstColumn: 'period' if these are periods in s (e.g. model scale), or firstColumn: 'wavenumber' (with depth) if the file is HAMS output with Output_frequency_type 1 or 2.` });
    return 'omega';
  }
  return 'period';
}

/** Period [s] of a positive first-column value (wave numbers through ω² = g k tanh(k h)). */
function toPeriod(value: number, kind: ColumnKind, o: Resolved): number {
  if (kind === 'period') return value;
  if (kind === 'omega') return (2 * Math.PI) / value;
  if (kind === 'wavenumber') return (2 * Math.PI) / dispersionOmega(value, o.depth, o.g);
  return 1 / value;
}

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
      periodsRaw.push(toPeriod(first, kind, o));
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
      damping[slot]![i * n + j] = row.values[4]! * scale * omega;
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
    target[i * n + j] = aBar * scale;
  }
  if (periods.length === 0 && zero === null && infinite === null) throw new WamitParseError(o.fileName, 0, 'no data rows (PER I J A B) found; is this a WAMIT .1 file?');
  return { periods, dofCount: n, addedMass, damping, addedMassZeroFrequency: zero, addedMassInfiniteFrequency: infinite };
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
    periodsRaw.push(toPeriod(first, kind, o));
    headingsRaw.push(row.values[1]!);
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
    values[2 * slot] = re * scale;
    values[2 * slot + 1] = im * scale;
  }
  reportGaps(seenLine, periodKeys.values, headingKeysDeg.values, n, o);
  const headings = Float64Array.from(headingKeysDeg.values, (deg) => (deg * Math.PI) / 180);
  return { periods: periodKeys.values, headings, dofCount: n, values };
}

/**
 * Warns (`wamit.rows-missing`) when some (period, heading) pairs lack rows for DOFs that other pairs of the file have:
 * a heading block missing for one period, or a DOF dropped from part of the file. Those values stay zero, as the
 * readers promise for missing pairs, but a user should know that the grid is not complete.
 */
function reportGaps(seenLine: Int32Array, periods: Float64Array, headingsDeg: Float64Array, n: number, o: Resolved): void {
  const nP = periods.length;
  const nH = headingsDeg.length;
  const present = new Uint8Array(n);
  for (let slot = 0; slot < seenLine.length; slot++) if (seenLine[slot] !== 0) present[slot % n] = 1;
  const gaps: string[] = [];
  let count = 0;
  for (let ip = 0; ip < nP; ip++) {
    for (let ih = 0; ih < nH; ih++) {
      const lacking: number[] = [];
      for (let dof = 0; dof < n; dof++) if (present[dof] === 1 && seenLine[(ip * nH + ih) * n + dof] === 0) lacking.push(dof + 1);
      if (lacking.length === 0) continue;
      count++;
      if (gaps.length < 4) gaps.push(`period ${periods[ip]} s, heading ${headingsDeg[ih]}°: ${lacking.length === present.reduce((a, b) => a + b, 0) ? 'no rows' : `no rows for I = ${lacking.join(', ')}`}`);
    }
  }
  if (count > 0) {
    o.onWarning({ code: 'wamit.rows-missing', message: `${o.fileName}: ${count} of ${nP * nH} (period, heading) pairs lack rows that the rest of the file has (${gaps.join('; ')}${count > gaps.length ? '; …' : ''}); those values are taken as zero. Check that the file is complete.` });
  }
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
  const data = parseTransfer(text, o, (dof) => (isRotation(dof) ? 1 / o.ulen : 1), 'ξ');
  if (opts?.producer === 'hams') {
    // HAMS writes i·ξ/(ρg): multiply by −i·ρg, i.e. (re, im) → ρg·(im, −re).
    const v = data.values;
    const rhoG = o.rho * o.g;
    for (let k = 0; k < v.length; k += 2) {
      const re = v[k]!;
      v[k] = rhoG * v[k + 1]!;
      v[k + 1] = -rhoG * re;
    }
  }
  return data;
}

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
    if (beta1 !== beta2) {
      bidirectionalRows++;
      continue;
    }
    kept.push(row);
    periodsRaw.push(toPeriod(first, kind, o));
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
    values[slot] = row.values[6]! * o.rho * o.g * o.ulen ** (isRotation(dof) ? 2 : 1);
  });
  reportGaps(seenLine, periodKeys.values, headingKeys.values, n, o);
  return { periods: periodKeys.values, headings: Float64Array.from(headingKeys.values, (deg) => (deg * Math.PI) / 180), dofCount: n, values, bidirectionalRows };
}

/**
 * Reads a WAMIT `.hst` file (I J C̄) into the dimensional restoring matrix C = C̄ ρ g Lᵏ,
 * k = 2 + (I rotational) + (J rotational) (WAMIT manual 4.1): N/m heave–heave, N heave–rotation, N·m/rad rotation–rotation.
 * @throws WamitParseError on a malformed, truncated or duplicated row
 */
export function parseWamitHst(text: string, opts?: WamitOptions): WamitHstData {
  const o = resolve(opts, 'WAMIT .hst file');
  const rows = scanRows(text, o.fileName, { columns: ['I', 'J', 'C'], counts: [3], integerColumns: [0, 1] });
  if (rows.length === 0) throw new WamitParseError(o.fileName, 0, 'no data rows (I J C) found; is this a WAMIT .hst file?');
  let maxIndex = 0;
  for (const row of rows) maxIndex = Math.max(maxIndex, row.values[0]!, row.values[1]!);
  const n = dofCountOf(maxIndex, o.dofCount, o.fileName);
  const restoring = new Float64Array(n * n);
  const seen = new Map<number, number>();
  for (const row of rows) {
    const [iRaw, jRaw, cBar] = row.values as [number, number, number];
    const i = iRaw - 1;
    const j = jRaw - 1;
    const previous = seen.get(i * n + j);
    if (previous !== undefined) throw new WamitParseError(o.fileName, row.line, `duplicate row for I ${iRaw}, J ${jRaw} (first given on line ${previous}); remove one of them.`);
    seen.set(i * n + j, row.line);
    restoring[i * n + j] = cBar * o.rho * o.g * o.ulen ** (2 + (isRotation(i) ? 1 : 0) + (isRotation(j) ? 1 : 0));
  }
  return { dofCount: n, restoring };
}


function numericLines(text: string): { line: number; values: number[] }[] {
  return textLines(text).map(({ line, tokens }) => {
    // WAMIT input lines may carry a comment after the numbers (`0   VCG(1)`, `... XPRDCT`): keep the leading numbers.
    const values: number[] = [];
    for (const token of tokens) {
      const value = parseFortranNumber(token);
      if (!Number.isFinite(value)) break;
      values.push(value);
    }
    return { line, values };
  });
}

/**
 * Reads a WAMIT force-control `.frc` file (WAMIT manual 4.3). Alternative 2 (title, IOPTN, RHO, XCG YCG ZCG,
 * IMASS + 6 rows, IDAMP + 6 rows, ISTIF + 6 rows, …) gives dimensional mass, external damping and stiffness;
 * alternative 1 (title, IOPTN, VCG, 3 rows of XPRDCT, …) gives VCG and the radii of gyration, from which
 * `massMatrix` builds M. Lines after the matrices (NBETAH, NFIELD …) are ignored.
 * @throws WamitParseError when a matrix row is missing or not numeric
 */
export function parseWamitFrc(text: string, opts?: Pick<WamitOptions, 'fileName'>): WamitForceMatrices {
  const fileName = opts?.fileName ?? 'WAMIT .frc file';
  const lines = numericLines(text);
  // Line 1 is the title; line 2 the IOPTN flags.
  let cursor = 2;
  const take = (count: number, what: string): number[] => {
    const entry = lines[cursor];
    if (entry === undefined) throw new WamitParseError(fileName, 0, `the file ends before ${what}; see WAMIT manual 4.3 for the .frc layout.`);
    if (entry.values.length !== count) throw new WamitParseError(fileName, entry.line, `expected ${count} number(s) for ${what}, found '${text.split(/\r\n|\n|\r/)[entry.line - 1]!.trim()}'.`);
    cursor++;
    return entry.values;
  };
  const matrix = (what: string): number[][] => Array.from({ length: 6 }, (_, row) => take(6, `row ${row + 1} of ${what}`));
  if (lines.length < 3) throw new WamitParseError(fileName, 0, 'too few lines for a .frc file (title, IOPTN, then VCG or RHO).');
  const single = take(1, 'VCG (alternative 1) or RHO (alternative 2)')[0]!;
  const three = take(3, 'XCG YCG ZCG or the first row of XPRDCT');
  const next = lines[cursor];
  if (next !== undefined && next.values.length === 3) {
    const radii = [three, take(3, 'row 2 of XPRDCT'), take(3, 'row 3 of XPRDCT')];
    const bodies = [{ vcg: single, radiiOfGyration: radii }];
    // Further bodies: one number (VCG) followed by three rows of three (XPRDCT); NBETAH / NFIELD lines are not.
    while (lines[cursor]?.values.length === 1 && [1, 2, 3].every((k) => lines[cursor + k]?.values.length === 3)) {
      const vcg = take(1, `VCG(${bodies.length + 1})`)[0]!;
      bodies.push({ vcg, radiiOfGyration: [1, 2, 3].map((row) => take(3, `row ${row} of XPRDCT(${bodies.length + 1})`)) });
    }
    return { mass: null, externalDamping: null, externalStiffness: null, vcg: single, radiiOfGyration: radii, bodies };
  }
  const flag = (what: string): boolean => take(1, what)[0] === 1;
  const mass = flag('IMASS') ? matrix('the mass matrix') : null;
  const externalDamping = flag('IDAMP') ? matrix('the external damping matrix') : null;
  const externalStiffness = flag('ISTIF') ? matrix('the external stiffness matrix') : null;
  return { mass, externalDamping, externalStiffness, rho: single, centreOfGravity: [three[0]!, three[1]!, three[2]!] };
}

/**
 * Reads the matrix tables of a WAMIT `.mmx` output file (WAMIT manual 4.9) into 6N×6N matrices. Two layouts occur:
 * - an `External force matrices` table, rows `I J` followed by the mass, external damping and external stiffness
 *   entries (dimensional); the column order is taken from the table's title line (`I J Mass Damping Stiffness` or
 *   any order of those words); without a title, mass, damping, stiffness is assumed and a
 *   `wamit.mmx-column-order-assumed` warning is sent;
 * - a `Normalized mass matrix` table titled `I J MASS(I,J)/RHO` (WAMIT v7, as in WEC-Sim's examples): one column,
 *   made dimensional like the added mass, M = M̄ ρ Lᵏ with k = 3, 4, 5 (L from the file's `Length scale:` header,
 *   else the `ulen` option; ρ from the `rho` option, default 1025).
 * Per-body sections whose title names the body (`body 2`, `body N = 2`) and whose indices run 1..6 are placed at DOFs
 * 6(N−1)+1..6N. Other header lines (gravity, volumes, centres) are skipped.
 * @throws WamitParseError on a malformed row
 */
export function parseWamitMmx(text: string, opts?: Pick<WamitOptions, 'fileName' | 'dofCount' | 'onWarning' | 'rho' | 'ulen'>): WamitForceMatrices {
  const fileName = opts?.fileName ?? 'WAMIT .mmx file';
  const rho = opts?.rho ?? defaultEnvironment.rho;
  if (!(rho > 0) || !Number.isFinite(rho)) throw new WamitParseError(fileName, 0, `option rho must be a positive finite number, got ${rho}.`, { code: 'wamit.invalid-option', field: 'rho' });
  let ulen = opts?.ulen ?? 1;
  type Column = 'mass' | 'damping' | 'stiffness';
  const rows: { line: number; i: number; j: number; entries: number[]; order: Column[] | null; normalized: boolean }[] = [];
  let order: Column[] | null = null;
  let normalized = false;
  let body = 1;
  for (const { line: lineNumber, text: trimmed, tokens, columns } of textLines(text)) {
    // Table rows start with two integers; every other line (gravity, CG, volumes, titles) is header.
    if (tokens.length >= 3 && /^\d+$/.test(tokens[0]!) && /^\d+$/.test(tokens[1]!)) {
      const entries = tokens.slice(2).map(parseFortranNumber);
      const bad = entries.findIndex((value) => !Number.isFinite(value));
      if (bad >= 0) throw new WamitParseError(fileName, lineNumber, `column ${bad + 3} is '${tokens[bad + 2]}', not a finite number.`, { column: columns[bad + 2]! });
      if (entries.length > 3) throw new WamitParseError(fileName, lineNumber, `found ${tokens.length} columns, expected at most 5 (I J and three matrix entries).`);
      let i = Number(tokens[0]);
      let j = Number(tokens[1]);
      if (body > 1 && i <= 6 && j <= 6) {
        i += 6 * (body - 1);
        j += 6 * (body - 1);
      }
      if (i < 1 || j < 1) throw new WamitParseError(fileName, lineNumber, 'DOF indices I and J must be positive integers (1..6N).');
      rows.push({ line: lineNumber, i, j, entries, order, normalized });
      continue;
    }
    const lower = trimmed.toLowerCase();
    const scale = /length\s+scale\s*:?\s*(\S+)/.exec(lower);
    if (scale && opts?.ulen === undefined) {
      const value = parseFortranNumber(scale[1]!);
      if (value > 0 && Number.isFinite(value)) ulen = value;
    }
    const bodyMatch = /\bbody\s*(?:number|no\.?|n)?\s*[:=#]?\s*(\d+)/.exec(lower);
    if (bodyMatch) body = Number(bodyMatch[1]);
    if (/^i\s+j\b/.test(lower)) {
      const positions = (['mass', 'damping', 'stiffness'] as const).map((word) => ({ word, at: lower.search(new RegExp(`\\b${word}\\b`)) })).filter((p) => p.at >= 0);
      if (positions.length >= 1) {
        order = positions.sort((a, b) => a.at - b.at).map((p) => p.word);
        normalized = /\/\s*rho\b/.test(lower);
      }
    }
  }
  if (rows.length === 0 && !/mass\s+matri/i.test(text)) throw new WamitParseError(fileName, 0, 'no matrix rows (I J MASS DAMPING STIFFNESS) found; is this a WAMIT .mmx file?');
  if (rows.some((row) => row.order === null)) {
    opts?.onWarning?.({ code: 'wamit.mmx-column-order-assumed', message: `${fileName}: no 'I J Mass Damping Stiffness' title line found; the columns were read as mass, damping, stiffness. Add the title line if your file differs.` });
  }
  let maxIndex = 0;
  for (const row of rows) maxIndex = Math.max(maxIndex, row.i, row.j);
  const n = dofCountOf(maxIndex, opts?.dofCount, fileName);
  const zeros = (): number[][] => Array.from({ length: n }, () => new Array<number>(n).fill(0));
  const matrices = { mass: zeros(), damping: zeros(), stiffness: zeros() };
  const found = { mass: false, damping: false, stiffness: false };
  for (const row of rows) {
    const columns = row.order ?? ['mass', 'damping', 'stiffness'];
    if (row.entries.length > columns.length) throw new WamitParseError(fileName, row.line, `found ${row.entries.length} matrix entries but the table title names only ${columns.join(', ')}.`);
    const k = 3 + (isRotation(row.i - 1) ? 1 : 0) + (isRotation(row.j - 1) ? 1 : 0);
    row.entries.forEach((value, c) => {
      const which = columns[c]!;
      found[which] = true;
      matrices[which][row.i - 1]![row.j - 1] = row.normalized ? value * rho * ulen ** k : value;
    });
  }
  if (rows.length === 0) found.mass = true; // a normalized mass table with no rows: the bodies have zero mass
  return { mass: found.mass ? matrices.mass : null, externalDamping: found.damping ? matrices.damping : null, externalStiffness: found.stiffness ? matrices.stiffness : null };
}



/** The texts of a WAMIT run, keyed by file extension (without the dot). */
export interface WamitFiles {
  /** Added mass and radiation damping (`.1`); required by `readWamit`. */
  '1'?: string;
  /** Haskind exciting forces (`.2`); used when there is no `.3`. */
  '2'?: string;
  /** Diffraction exciting forces (`.3`); preferred over `.2` and `.3fk` + `.3sc`. */
  '3'?: string;
  /** Froude–Krylov exciting forces (`.3fk`); summed with `.3sc` when neither `.3` nor `.2` is given. */
  '3fk'?: string;
  /** Scattering exciting forces (`.3sc`); see `3fk`. */
  '3sc'?: string;
  /** Motion RAOs (`.4`), kept as `HydroDatabase.motionRaos`. */
  '4'?: string;
  /** Hydrostatic restoring (`.hst`); zero restoring when absent. */
  hst?: string;
  /** Force-control file (`.frc`) with mass and external matrices; used when there is no `.mmx`. */
  frc?: string;
  /** Mass and external matrices (`.mmx`); preferred over `.frc`. */
  mmx?: string;
  /** Mean drift from momentum conservation / far field (`.8`): surge, sway and yaw of the whole system. */
  '8'?: string;
  /** Mean drift from pressure integration (`.9`): all 6N DOFs, per body. */
  '9'?: string;
}

/** Options of {@link readWamit}: those of the single readers plus a base name for messages. */
export interface ReadWamitOptions extends Omit<WamitOptions, 'fileName' | 'dofCount'> {
  /** Base name for messages, e.g. `side-by-side` gives `side-by-side.1`; default `WAMIT`. */
  baseName?: string;
  /** Which mean drift file to keep when both `.8` and `.9` are given: `'8'` (default, far field) or `'9'` (pressure). */
  meanDriftFile?: '8' | '9';
}

/** 6×6 block of body `b` of a 6N×6N (or, for one body, 6×6) mass matrix, or null. */
function massBlock(mass: Matrix | null, b: number, n: number): Matrix | null {
  if (mass === null || (mass.length !== n && mass.length !== 6)) return null;
  const at = mass.length === n ? 6 * b : b === 0 ? 0 : -1;
  if (at < 0) return null;
  return Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (__, j) => mass[at + i]![at + j]!));
}

/** The bodies of a WAMIT run: the mass matrix of the `.frc`/`.mmx` where it gives one (names and origins are not in these files). */
function wamitBodies(forceMatrices: WamitForceMatrices | null, n: number): HydroBodyInput[] {
  return Array.from({ length: n / 6 }, (_, b) => ({ massMatrix: massBlock(forceMatrices?.mass ?? null, b, n) }));
}

/**
 * Assembles a {@link HydroDatabase} from WAMIT files: `.1` (required), exciting forces from `.3`, else `.2`, else
 * `.3fk` + `.3sc` summed (Froude–Krylov plus scattering), `.hst` (zero restoring if absent), optional
 * `.frc` / `.mmx` matrices and an optional `.4` kept as `motionRaos`. Periods present in `.1` but missing from the force file are dropped with a
 * `wamit.period-missing` warning. All files are padded to the largest DOF count found. `bodies` carry the mass
 * matrix of the `.frc`/`.mmx` where it gives one; the numeric files hold no names or origins (WAMIT keeps XBODY in
 * the `.cfg`): give those with `db.withBodies([{ name, origin }, …])`.
 * @throws WamitParseError naming the file and line of the first problem
 */
export function readWamit(files: WamitFiles, opts?: ReadWamitOptions): HydroDatabase {
  const base = opts?.baseName ?? 'WAMIT';
  const onWarning = opts?.onWarning ?? ignoreWarnings;
  const optsFor = (extension: string, dofCount?: number): WamitOptions => ({ ...opts, fileName: `${base}.${extension}`, dofCount });
  if (files['1'] === undefined) throw new WamitParseError(`${base}.1`, 0, 'readWamit needs the .1 file (added mass and damping); to animate a .4 file alone use raoTableFromWamit4(parseWamit4(text)).');
  const forceKeys = files['3'] !== undefined ? (['3'] as const) : files['2'] !== undefined ? (['2'] as const) : files['3fk'] !== undefined && files['3sc'] !== undefined ? (['3fk', '3sc'] as const) : null;
  if (forceKeys === null) throw new WamitParseError(`${base}.3`, 0, 'readWamit needs exciting forces: a .3 file, a .2 file, or both .3fk and .3sc.');
  const parseAll = (dofCount?: number) => {
    const radiation = parseWamit1(files['1']!, optsFor('1', dofCount));
    const forces = forceKeys.map((key) => parseWamit3(files[key]!, optsFor(key, dofCount)));
    const hst = files.hst !== undefined ? parseWamitHst(files.hst, optsFor('hst', dofCount)) : null;
    const raos = files['4'] !== undefined ? parseWamit4(files['4'], optsFor('4', dofCount)) : null;
    return { radiation, forces, hst, raos };
  };
  let parsed = parseAll();
  if (parsed.radiation.periods.length === 0) throw new WamitParseError(`${base}.1`, 0, 'the file holds only the ω = 0 and ω = ∞ limit rows (PER −1 and 0) and no finite wave period; export the run again with its wave periods (HAMS: a positive Number_of_frequencies).');
  const n = Math.max(parsed.radiation.dofCount, ...parsed.forces.map((f) => f.dofCount), parsed.hst?.dofCount ?? 0, parsed.raos?.dofCount ?? 0);
  if (parsed.radiation.dofCount !== n || parsed.forces.some((f) => f.dofCount !== n) || (parsed.hst !== null && parsed.hst.dofCount !== n) || (parsed.raos !== null && parsed.raos.dofCount !== n)) parsed = parseAll(n);
  const { radiation, hst } = parsed;
  let force = parsed.forces[0]!;
  if (parsed.forces.length === 2) force = sumTransfers(force, parsed.forces[1]!, `${base}.3sc`);
  const forceName = `${base}.${forceKeys.length === 2 ? '3fk' : forceKeys[0]}`;
  const periodKeys = new SortedKeys(force.periods);
  const kept: number[] = [];
  const missing: number[] = [];
  for (let ip = 0; ip < radiation.periods.length; ip++) {
    // Files of one run may print periods with different precision: join within 1e-5.
    const inForce = periodKeys.indexOf(radiation.periods[ip]!, 1e-5);
    if (inForce >= 0) kept.push(ip);
    else missing.push(radiation.periods[ip]!);
  }
  if (kept.length === 0) throw new WamitParseError(forceName, 0, `no period of ${base}.1 appears in this file; the two files come from different runs.`);
  if (missing.length > 0) onWarning({ code: 'wamit.period-missing', message: `${forceName} has no rows for period(s) ${missing.join(', ')} s of ${base}.1; those periods were dropped.` });
  const nH = force.headings.length;
  const excitation = new Float64Array(kept.length * nH * n * 2);
  kept.forEach((ip, k) => {
    const from = periodKeys.indexOf(radiation.periods[ip]!, 1e-5);
    excitation.set(force.values.subarray(from * nH * n * 2, (from + 1) * nH * n * 2), k * nH * n * 2);
  });
  let forceMatrices: WamitForceMatrices | null = null;
  if (files.mmx !== undefined) forceMatrices = parseWamitMmx(files.mmx, { fileName: `${base}.mmx`, dofCount: n, onWarning, ...(opts?.rho !== undefined && { rho: opts.rho }), ...(opts?.ulen !== undefined && { ulen: opts.ulen }) });
  else if (files.frc !== undefined) forceMatrices = parseWamitFrc(files.frc, { fileName: `${base}.frc` });
  const keptPeriods = Float64Array.from(kept, (ip) => radiation.periods[ip]!);
  const meanDrift = readDrift(files, opts, base, keptPeriods, force.headings, n, onWarning);
  return new HydroDatabase({
    periods: Float64Array.from(kept, (ip) => radiation.periods[ip]!),
    headings: force.headings,
    dofCount: n,
    addedMass: kept.map((ip) => radiation.addedMass[ip]!),
    damping: kept.map((ip) => radiation.damping[ip]!),
    excitation,
    restoring: hst?.restoring ?? new Float64Array(n * n),
    addedMassZeroFrequency: radiation.addedMassZeroFrequency,
    addedMassInfiniteFrequency: radiation.addedMassInfiniteFrequency,
    forceMatrices,
    motionRaos: parsed.raos,
    meanDrift,
    bodies: wamitBodies(forceMatrices, n),
  });
}

/**
 * The mean drift of `.8` or `.9` on the database's period × heading grid. Periods or headings of the database
 * missing from the drift file stay zero with a `wamit.rows-missing` warning. A `.8` file (system surge, sway and
 * yaw) of a multibody run goes into body 0's DOFs, so that `HydroDatabase.meanDrift` gives the system values.
 */
function readDrift(files: WamitFiles, opts: ReadWamitOptions | undefined, base: string, periods: Float64Array, headings: Float64Array, n: number, onWarning: WarningHandler): MeanDriftData | null {
  const which = files['8'] !== undefined && files['9'] !== undefined ? (opts?.meanDriftFile ?? '8') : files['8'] !== undefined ? '8' : files['9'] !== undefined ? '9' : null;
  if (which === null) return null;
  const fileName = `${base}.${which}`;
  const drift = parseWamitDrift(files[which]!, { ...opts, fileName, ...(which === '9' && { dofCount: n }) });
  if (drift.dofCount > n) throw new WamitParseError(fileName, 0, `the file has ${drift.dofCount} DOFs but ${base}.1 has ${n}; the two files come from different runs.`);
  const nH = headings.length;
  const values = new Float64Array(periods.length * nH * n);
  const driftPeriods = new SortedKeys(drift.periods);
  const driftHeadings = drift.headings;
  const missing: string[] = [];
  for (let ip = 0; ip < periods.length; ip++) {
    const jp = driftPeriods.indexOf(periods[ip]!, 1e-5);
    for (let ih = 0; ih < nH; ih++) {
      let jh = -1;
      for (let k = 0; k < driftHeadings.length; k++) if (Math.abs(driftHeadings[k]! - headings[ih]!) < 1e-6) jh = k;
      if (jp < 0 || jh < 0) {
        if (missing.length < 4) missing.push(`period ${periods[ip]} s, heading ${((headings[ih]! * 180) / Math.PI).toFixed(3)}°`);
        else missing.push('');
        continue;
      }
      const from = (jp * driftHeadings.length + jh) * drift.dofCount;
      values.set(drift.values.subarray(from, from + drift.dofCount), (ip * nH + ih) * n);
    }
  }
  if (missing.length > 0) {
    onWarning({ code: 'wamit.rows-missing', message: `${fileName}: ${missing.length} of ${periods.length * nH} (period, heading) pairs of the database have no mean drift rows (${missing.filter((m) => m !== '').join('; ')}${missing.length > 4 ? '; …' : ''}); their drift is taken as zero.` });
  }
  return { values, method: which === '8' ? 'far-field' : 'pressure' };
}

/** a + b on the same grid (Froude–Krylov plus scattering). */
function sumTransfers(a: TransferData, b: TransferData, nameOfB: string): TransferData {
  const same = a.periods.length === b.periods.length && a.headings.length === b.headings.length && a.periods.every((p, i) => Math.abs(p - b.periods[i]!) <= 1e-9 * p) && a.headings.every((h, i) => Math.abs(h - b.headings[i]!) <= 1e-9);
  if (!same) throw new WamitParseError(nameOfB, 0, 'the .3fk and .3sc files must have the same periods and headings to be summed.');
  const values = new Float64Array(a.values.length);
  for (let k = 0; k < values.length; k++) values[k] = a.values[k]! + b.values[k]!;
  return { ...a, values };
}
