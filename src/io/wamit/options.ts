/**
 * Options shared by the WAMIT readers and their resolution: densities, gravity, length scale, the first column's
 * meaning, and the checks every reader makes on DOF indices and periods.
 */
import { dispersionOmega } from '../../environment/waves.js';
import { defaultEnvironment } from '../../environment/environment.js';
import { isRotationalDof } from '../../hydro/dofs.js';
import { ignoreWarnings, type WarningHandler } from '../../warnings.js';
import { MAX_DOF_INDEX, WamitParseError, type TextRow } from '../text.js';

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
  /**
   * What to do with an incomplete file or run (docs/CONVENTIONS.md, "Complete WAMIT files"): a (period, heading,
   * DOF) entry (`.2`–`.4`, `.8`, `.9`) or (period, I, J) entry (`.1`) that the file has at other periods but not at
   * this one, or periods / headings / bodies that the files of one run do not share. `error` (default) throws a
   * `wamit.incomplete` or `wamit.grid-mismatch` WamitParseError naming the missing entries; `warn` reads them as
   * zero (or drops the periods) with a `wamit.rows-missing` / `wamit.period-missing` warning.
   */
  incomplete?: 'error' | 'warn';
  /** Receives legal-but-suspicious findings (detected frequency column, periods missing from a file). */
  onWarning?: WarningHandler;
}


/** Options of a single reader with their defaults resolved. */
export interface Resolved {
  rho: number;
  g: number;
  ulen: number;
  fileName: string;
  firstColumn: WamitFirstColumn;
  depth: number;
  limitRows: 'wamit' | 'by-value' | undefined;
  dofCount: number | undefined;
  incomplete: 'error' | 'warn';
  onWarning: WarningHandler;
}

/** `opts` with defaults, for messages under `defaultName`. */
export function resolve(opts: WamitOptions | undefined, defaultName: string): Resolved {
  const rho = opts?.rho ?? defaultEnvironment.rho;
  const g = opts?.g ?? defaultEnvironment.g;
  const ulen = opts?.ulen ?? 1;
  const fileName = opts?.fileName ?? defaultName;
  for (const [name, value] of [['rho', rho], ['g', g], ['ulen', ulen]] as const) {
    if (!(value > 0) || !Number.isFinite(value)) throw new WamitParseError(fileName, 0, `option ${name} must be a positive finite number, got ${value}.`, { code: 'wamit.invalid-option', field: name });
  }
  const dofCount = opts?.dofCount;
  if (dofCount !== undefined && !(Number.isInteger(dofCount) && dofCount > 0 && dofCount % 6 === 0 && dofCount <= MAX_DOF_INDEX)) {
    throw new WamitParseError(fileName, 0, `option dofCount must be a positive multiple of 6 (6 per body) up to ${MAX_DOF_INDEX}, got ${dofCount}.`, { code: 'wamit.invalid-option', field: 'dofCount' });
  }
  const depth = opts?.depth ?? Infinity;
  if (!(depth > 0)) throw new WamitParseError(fileName, 0, `option depth must be a positive number of metres (Infinity for deep water), got ${depth}.`, { code: 'wamit.invalid-option', field: 'depth' });
  const firstColumn = opts?.firstColumn ?? 'period';
  if (!['period', 'omega', 'hz', 'wavenumber', 'auto'].includes(firstColumn)) throw new WamitParseError(fileName, 0, `option firstColumn must be 'period', 'omega', 'hz', 'wavenumber' or 'auto', got '${String(firstColumn)}'.`, { code: 'wamit.invalid-option', field: 'firstColumn' });
  const incomplete = opts?.incomplete ?? 'error';
  if (incomplete !== 'error' && incomplete !== 'warn') throw new WamitParseError(fileName, 0, `option incomplete must be 'error' or 'warn', got '${String(incomplete)}'.`, { code: 'wamit.invalid-option', field: 'incomplete' });
  return { rho, g, ulen, fileName, firstColumn, depth, limitRows: opts?.limitRows, dofCount, incomplete, onWarning: opts?.onWarning ?? ignoreWarnings };
}

/** True for the rotational DOFs (roll, pitch, yaw of any body). */
export const isRotation = isRotationalDof;

/** 6N from the largest DOF index of a file (or the forced count). */
export function dofCountOf(maxIndex: number, forced: number | undefined, fileName: string): number {
  const fromFile = Math.ceil(maxIndex / 6) * 6;
  if (forced === undefined) return Math.max(fromFile, 6);
  if (fromFile > forced) throw new WamitParseError(fileName, 0, `the file has DOF index ${maxIndex} but option dofCount is ${forced}; raise dofCount to at least ${fromFile}.`, { code: 'wamit.invalid-option', field: 'dofCount' });
  return forced;
}

/** Decides once per file whether the first column holds periods or frequencies. */
/** What the first column of a file holds. */
export type ColumnKind = 'period' | 'omega' | 'hz' | 'wavenumber';

/** The first column's kind, from the option or guessed from the rows. */
export function firstColumnKind(rows: readonly TextRow[], o: Resolved): ColumnKind {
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
/** The wave period [s] of a first-column value of kind `kind`. */
export function toPeriod(value: number, kind: ColumnKind, o: Resolved): number {
  if (kind === 'period') return value;
  if (kind === 'omega') return (2 * Math.PI) / value;
  if (kind === 'wavenumber') return (2 * Math.PI) / dispersionOmega(value, o.depth, o.g);
  return 1 / value;
}

/**
 * The period [s] of the first-column value of the row on `line` ({@link toPeriod}), checked positive and finite (a
 * frequency of 1e-320 rad/s would be a period of Infinity).
 * @throws WamitParseError naming the line
 */
export function periodOf(value: number, kind: ColumnKind, line: number, o: Resolved): number {
  const period = toPeriod(value, kind, o);
  if (period > 0 && Number.isFinite(period)) return period;
  throw new WamitParseError(o.fileName, line, `column 1 is ${value} (${kind}), a period of ${period} s: not a positive, finite period.`);
}

/** Largest |BETA| the readers accept [deg]: WAMIT writes headings from −180° to 360°. */
const MAX_HEADING_DEG = 360;

/**
 * A heading BETA [deg] in data column `column` of the row on `line`, checked finite and within ±360°.
 * @throws WamitParseError naming the line and the column
 */
export function checkHeading(deg: number, line: number, column: number, o: Resolved): number {
  if (Math.abs(deg) <= MAX_HEADING_DEG) return deg;
  throw new WamitParseError(o.fileName, line, `column ${column} (BETA) is ${deg}°; a wave heading lies within ±${MAX_HEADING_DEG}°.`);
}

/**
 * `value × scale`, a file's nondimensional value made dimensional (ρ, g, ULEN powers, ω), checked finite: a value
 * near the largest double (1e306) or a ULEN whose power overflows is an error naming the line, never Infinity data.
 * @throws WamitParseError (`wamit.overflow`) naming the file and line
 */
export function dimensional(value: number, scale: number, line: number, what: string, fileName: string): number {
  const product = value * scale;
  if (Number.isFinite(product)) return product;
  throw new WamitParseError(fileName, line, `${what} = ${value} is ${product} once dimensional (× ${scale.toPrecision(4)} from ρ, g, ULEN and ω): the value or the length scale ULEN is out of range.`, { code: 'wamit.overflow' });
}

/**
 * Checks that a period × heading file is complete (docs/CONVENTIONS.md, "Complete WAMIT files"): every heading
 * appears at every period, and at each heading the same DOFs at every period. A DOF may be absent at a heading
 * throughout (WAMIT leaves out modes it did not compute, and a writer may leave out values zero by symmetry, which
 * depend on the heading but never on the period); a DOF present at some periods of a heading and not at others
 * is a cut or damaged file. `seenLine[(ip·nH + ih)·n + dof]` is nonzero where the file has a row.
 * @throws WamitParseError `wamit.incomplete` naming the first missing entries, unless `o.incomplete` is `warn`
 *   (then a `wamit.rows-missing` warning, the values staying zero)
 */
export function checkComplete(seenLine: Int32Array, periods: Float64Array, headingsDeg: Float64Array, n: number, o: Resolved): void {
  const nP = periods.length;
  const nH = headingsDeg.length;
  const expected = new Uint8Array(nH * n);
  for (let slot = 0; slot < seenLine.length; slot++) if (seenLine[slot] !== 0) expected[slot % (nH * n)] = 1;
  const gaps: string[] = [];
  let count = 0;
  for (let ip = 0; ip < nP; ip++) {
    for (let ih = 0; ih < nH; ih++) {
      const lacking: number[] = [];
      let wanted = 0;
      for (let dof = 0; dof < n; dof++) {
        if (expected[ih * n + dof] !== 1) continue;
        wanted++;
        if (seenLine[(ip * nH + ih) * n + dof] === 0) lacking.push(dof + 1);
      }
      if (lacking.length === 0) continue;
      count++;
      if (gaps.length < 4) gaps.push(`period ${periods[ip]} s, heading ${headingsDeg[ih]}°: ${lacking.length === wanted ? 'no rows' : `no rows for I = ${lacking.join(', ')}`}`);
    }
  }
  if (count === 0) return;
  const what = `${count} of ${nP * nH} (period, heading) pairs lack rows that the rest of the file has (${gaps.join('; ')}${count > gaps.length ? '; …' : ''})`;
  reportIncomplete(o, 'wamit.incomplete', `${what}; the file looks cut or damaged. Export it again, or pass incomplete: 'warn' to read the missing values as zero.`, 'wamit.rows-missing', `${o.fileName}: ${what}; those values are taken as zero. Check that the file is complete.`);
}

/** Throws `errorCode` (file-level WamitParseError) or, with `incomplete: 'warn'`, sends `warningCode`. */
export function reportIncomplete(o: Pick<Resolved, 'fileName' | 'incomplete' | 'onWarning'>, errorCode: string, reason: string, warningCode: string, warning: string): void {
  if (o.incomplete === 'warn') o.onWarning({ code: warningCode, message: warning });
  else throw new WamitParseError(o.fileName, 0, reason, { code: errorCode });
}
