/**
 * The plain RAO table text format, for users without WAMIT (README, "Plain RAO table format"): `#` header lines
 * naming the units, then one row per (period, heading, DOF) with amplitude and phase:
 *
 * ```
 * # period: s              (or: period: rad/s | Hz — the first column is then a frequency)
 * # heading: deg           (or rad; propagation direction, 0 = following seas, 180 = head seas)
 * # phase: deg lead        (deg | rad, lead | lag; relative to the wave crest at the earth origin)
 * # rotation: deg/m        (deg/m | rad/m: unit of roll, pitch and yaw amplitudes)
 * period heading dof amplitude phase
 * 10.0   180     heave  0.95   -12.5
 * ```
 * DOFs are 1-based indices 1..6N (body n owns 6n−5..6n) or the names surge, sway, heave, roll, pitch, yaw
 * (optionally with a body number: `heave2`). Translations are in m per m of wave amplitude.
 */
import { isDataLine, parseFortranNumber, SortedKeys, textLines, WamitParseError, type ParseErrorDetail, type TextLine } from './text.js';
import type { TransferData } from '../hydro/grid.js';
import { dofFromName, isRotationalDof } from '../hydro/dofs.js';

/** Units declared in a plain RAO table header. */
export interface RaoTableUnits {
  /** First column: period in s, or frequency in rad/s or Hz. */
  period: 's' | 'rad/s' | 'Hz';
  /** Unit of the heading column (propagation direction; converted to rad). */
  heading: 'deg' | 'rad';
  /** Unit of the phase column (converted to rad; see `phaseSense` for the sign). */
  phase: 'deg' | 'rad';
  /** Whether the phase is a lead (x = A|ξ| cos(ωt + φ), WAMIT) or a lag (x = A|ξ| cos(ωt − λ), seed paper Eq. 1). */
  phaseSense: 'lead' | 'lag';
  /** Unit of rotational amplitudes per metre of wave amplitude. */
  rotation: 'deg/m' | 'rad/m';
}

/** Result of {@link parseRaoTable}: SI grid data (rad, rad/m, e^{+iωt} lead) plus the units the file declared. */
export interface PlainRaoTableData extends TransferData {
  /** The units the file header declared (the data are already converted to SI). */
  units: RaoTableUnits;
}


const UNIT_CHOICES: Record<string, { key: keyof RaoTableUnits; values: readonly string[] }[]> = {
  period: [{ key: 'period', values: ['s', 'rad/s', 'Hz'] }],
  heading: [{ key: 'heading', values: ['deg', 'rad'] }],
  phase: [
    { key: 'phase', values: ['deg', 'rad'] },
    { key: 'phaseSense', values: ['lead', 'lag'] },
  ],
  rotation: [{ key: 'rotation', values: ['deg/m', 'rad/m'] }],
};

/** Options of {@link parseRaoTable}. */
export interface RaoTableParseOptions {
  /** Name used in error messages; default `RAO table`. */
  fileName?: string;
}

/** One data row as written in the file (file units, 1-based DOF) and its line number. */
interface RaoRow {
  line: number;
  period: number;
  heading: number;
  dof: number;
  amplitude: number;
  phase: number;
}

/** Refuses the file at a line (0: the whole file), optionally at a 1-based column. */
type Fail = (lineNumber: number, reason: string, column?: number) => never;

/**
 * Parses a plain RAO table (format above) into interleaved complex RAOs on ascending periods and headings [rad],
 * translations in m/m and rotations in rad/m, phases as e^{+iωt} leads. Missing rows are zero.
 * @throws WamitParseError for a missing or unknown unit, a malformed, truncated or duplicated row, or a NaN
 */
export function parseRaoTable(text: string, opts?: RaoTableParseOptions): PlainRaoTableData {
  const fileName = opts?.fileName ?? 'RAO table';
  const lines = textLines(text);
  const units: Partial<RaoTableUnits> = {};
  const rows: RaoRow[] = [];
  const fail: Fail = (lineNumber, reason, column) => {
    const detail: ParseErrorDetail = { code: 'rao-table.parse' };
    if (column !== undefined) detail.column = column;
    throw new WamitParseError(fileName, lineNumber, reason, detail);
  };
  let started = false;
  for (let index = 0; index < lines.length; index++) {
    const line = lines[index]!;
    if (line.text.startsWith('#')) {
      readUnitHeader(line, units, fail);
      continue;
    }
    // Column titles may precede the table; inside it every line that is not a `#` comment is a data row.
    if (!started && !isDataLine(line)) continue;
    started = true;
    rows.push(readDataRow(line, index === lines.length - 1, fail));
  }
  const resolved = resolvedUnits(units, fail);
  if (rows.length === 0) fail(0, 'no data rows (period heading dof amplitude phase) found.');
  return { ...raoGrid(rows, resolved, fail), units: resolved };
}

/** A `# key: unit …` header line into `units`; other `#` lines are comments. */
function readUnitHeader(line: TextLine, units: Partial<RaoTableUnits>, fail: Fail): void {
  const match = /^#\s*([A-Za-z]+)\s*:\s*(.*)$/.exec(line.text);
  const choices = match ? UNIT_CHOICES[match[1]!.toLowerCase()] : undefined;
  if (!match || !choices) return; // a comment
  const words = match[2]!.replace(/\(.*$/, '').trim().split(/[\s,]+/).filter((w) => w !== '');
  for (const choice of choices) {
    const word = words.find((w) => choice.values.some((v) => v.toLowerCase() === w.toLowerCase()));
    if (word === undefined) fail(line.line, `header '${match[1]}' must name one of ${choice.values.join(', ')}; found '${match[2]!.trim()}'.`);
    (units as Record<string, string>)[choice.key] = choice.values.find((v) => v.toLowerCase() === word!.toLowerCase())!;
  }
}

/** One data row `period heading dof amplitude phase`, checked; `isLast` marks the file's last line (truncation). */
function readDataRow(line: TextLine, isLast: boolean, fail: Fail): RaoRow {
  const lineNumber = line.line;
  const { tokens } = line;
  if (tokens.length !== 5) {
    const truncated = isLast && tokens.length < 5;
    fail(lineNumber, truncated
      ? `the last row has ${tokens.length} columns, expected 5 (period heading dof amplitude phase): the file looks truncated; export it again or delete the incomplete row.`
      : `found ${tokens.length} columns, expected 5 (period heading dof amplitude phase).`);
  }
  const numbers: number[] = [];
  const names = ['period', 'heading', 'dof', 'amplitude', 'phase'];
  for (let column = 0; column < 5; column++) {
    const token = tokens[column]!;
    let value = parseFortranNumber(token);
    if (column === 2) {
      const named = dofFromName(token);
      if (named !== undefined) value = named + 1;
      if (!(Number.isInteger(value) && value >= 1)) fail(lineNumber, `column 3 (dof) is '${token}'; give a DOF index 1..6N or a name surge, sway, heave, roll, pitch, yaw (with a body number, e.g. heave2).`, line.columns[column]);
    }
    if (!Number.isFinite(value)) fail(lineNumber, `column ${column + 1} (${names[column]}) is '${token}', not a finite number.`, line.columns[column]);
    numbers.push(value);
  }
  const [period, heading, dof, amplitude, phase] = numbers as [number, number, number, number, number];
  if (!(period > 0)) fail(lineNumber, `column 1 (period) is ${period}; it must be positive.`, line.columns[0]);
  if (amplitude < 0) fail(lineNumber, `column 4 (amplitude) is ${amplitude}; amplitudes are non-negative (put the sign into the phase).`, line.columns[3]);
  return { line: lineNumber, period, heading, dof, amplitude, phase };
}

/** The declared units, refusing a file that omits the heading, phase or rotation unit (the period defaults to s). */
function resolvedUnits(units: Partial<RaoTableUnits>, fail: Fail): RaoTableUnits {
  for (const key of ['heading', 'phase', 'rotation'] as const) {
    if (units[key] === undefined) {
      const example = { heading: '# heading: deg', phase: '# phase: deg lead', rotation: '# rotation: deg/m' }[key];
      fail(0, `the header does not state the ${key} unit; add a line such as '${example}' before the data.`);
    }
  }
  return { period: units.period ?? 's', heading: units.heading!, phase: units.phase!, phaseSense: units.phaseSense!, rotation: units.rotation! };
}

/** The rows in SI on the grid of their periods [s] and headings [rad]; a (period, heading, DOF) given twice is refused. */
function raoGrid(rows: RaoRow[], resolved: RaoTableUnits, fail: Fail): TransferData {
  const toPeriod = (value: number): number => (resolved.period === 's' ? value : resolved.period === 'rad/s' ? (2 * Math.PI) / value : 1 / value);
  const angle = (value: number, unit: 'deg' | 'rad'): number => (unit === 'deg' ? (value * Math.PI) / 180 : value);
  const periodKeys = new SortedKeys(rows.map((row) => toPeriod(row.period)));
  const headingKeys = new SortedKeys(rows.map((row) => angle(row.heading, resolved.heading)));
  const n = Math.ceil(Math.max(...rows.map((row) => row.dof)) / 6) * 6;
  const nH = headingKeys.values.length;
  const values = new Float64Array(periodKeys.values.length * nH * n * 2);
  const seen = new Int32Array(periodKeys.values.length * nH * n);
  const rotationScale = resolved.rotation === 'deg/m' ? Math.PI / 180 : 1;
  for (const row of rows) {
    const ip = periodKeys.indexOf(toPeriod(row.period));
    const ih = headingKeys.indexOf(angle(row.heading, resolved.heading));
    const dof = row.dof - 1;
    const slot = (ip * nH + ih) * n + dof;
    if (seen[slot] !== 0) fail(row.line, `duplicate row for period ${row.period}, heading ${row.heading}, dof ${row.dof} (first given on line ${seen[slot]}); remove one of them.`);
    seen[slot] = row.line;
    const modulus = row.amplitude * (isRotationalDof(dof) ? rotationScale : 1);
    const lead = angle(row.phase, resolved.phase) * (resolved.phaseSense === 'lag' ? -1 : 1);
    values[2 * slot] = modulus * Math.cos(lead);
    values[2 * slot + 1] = modulus * Math.sin(lead);
  }
  return { periods: periodKeys.values, headings: headingKeys.values, dofCount: n, values };
}

/**
 * Writes RAO grid data (e.g. `parseWamit4`'s result or a solved table's data) as a plain RAO table with periods in s,
 * headings in deg, phases in deg (lead) and rotations in deg/m; `parseRaoTable` reads it back.
 */
export function formatRaoTable(data: TransferData, title = 'vessel-hydro plain RAO table'): string {
  const { periods, headings, dofCount: n, values } = data;
  const out = [`# ${title}`, '# period: s', '# heading: deg (propagation direction, 0 = following seas, 180 = head seas)', '# phase: deg lead (relative to the wave crest at the earth origin)', '# rotation: deg/m', 'period heading dof amplitude phase'];
  for (let ip = 0; ip < periods.length; ip++) {
    for (let ih = 0; ih < headings.length; ih++) {
      for (let dof = 0; dof < n; dof++) {
        const at = 2 * ((ip * headings.length + ih) * n + dof);
        const scale = dof % 6 >= 3 ? 180 / Math.PI : 1;
        const amplitude = Math.hypot(values[at]!, values[at + 1]!) * scale;
        const phase = (Math.atan2(values[at + 1]!, values[at]!) * 180) / Math.PI;
        out.push(`${periods[ip]} ${Number(((headings[ih]! * 180) / Math.PI).toFixed(10))} ${dof + 1} ${amplitude.toExponential(9)} ${phase.toFixed(6)}`);
      }
    }
  }
  return `${out.join('\n')}\n`;
}
