/**
 * Reader of measurement records in CSV (RFC 4180): a header of named channels with units, `time [s],psv.heave
 * [m],psv.roll [deg],hawser 1 [kN],…` — the header `ProcessRecorder.toCSV` and `Scenario.toCSV` write, so the
 * library's own export reads back — then one row per sample. Lines starting with `#` (before or between rows)
 * are comments; blank lines are skipped. Values are converted to SI once, here (deg → rad, mm → m, kN → N …).
 *
 * What is an error (the file is refused with a {@link TwinError} naming file, line and column) and what is a
 * warning (reported through `onWarning`, the record keeps what it can, nothing is invented):
 * - errors: no header, a first column that is not the time, an unknown or wrong unit, an unknown or repeated
 *   channel name, a row with the wrong number of cells, a cell that is not a number, a time that is missing or not
 *   finite (`Infinity`, `1e999`, `1e307` min),
 *   samples out of time order, two samples at the same time with different values;
 * - warnings: a header cell without a unit read in the `units` option's unit, a missing value (empty cell, `NaN`,
 *   `Infinity`, a number that overflows before or after the unit conversion: kept as NaN, it ends a segment), a
 *   repeated sample
 *   (same time and values: the copy is dropped), a gap (a step longer than `gapTolerance × nominal step`: the
 *   record is split into segments there — never interpolated across), and, with `unknownChannels: 'ignore'`, each
 *   skipped column.
 */
import { DOF_NAMES } from '../hydro/dofs.js';
import { isNumberToken, parseFortranNumber } from '../io/text.js';
import { ignoreWarnings, type WarningHandler } from '../warnings.js';
import { ChannelProblem, classifyChannel, splitHeaderCell, unitFactor, unitsOf, type MeasurementChannel } from './channels.js';
import { checkGapTolerance, MeasurementRecord, medianStep } from './record.js';
import { TwinError } from './errors.js';

/** Options of {@link readMeasurementCsv}. */
export interface MeasurementCsvOptions {
  /** File name for messages; default `measurement CSV`. */
  fileName?: string;
  /** Receives the warnings (missing values, repeated samples, gaps, skipped columns). */
  onWarning?: WarningHandler;
  /** A step longer than `gapTolerance × nominalStep` is a gap; default 1.5. */
  gapTolerance?: number;
  /** Nominal sample step [s]; default the median step of the file. */
  nominalStep?: number;
  /** `error` (default): an unknown channel refuses the file; `ignore`: its column is skipped with a warning. */
  unknownChannels?: 'error' | 'ignore';
  /** Warnings of one kind reported one by one before a summary; default 10. */
  maxWarningsPerKind?: number;
  /**
   * Units of the header cells that have none (motion-sensor logs often write `t,heave,roll,pitch`), by quantity:
   * e.g. `{ time: 's', length: 'm', angle: 'deg' }`. A cell without a unit whose quantity is given here is read in
   * that unit with a `twin.unit-assumed` warning naming the column; without it (default) such a cell is a
   * `twin.missing-unit` error. A column without a unit is never taken as a tension (any name with a force unit is one).
   */
  units?: DefaultUnits;
  /**
   * Body of the columns named by a DOF alone (`heave`, `roll [deg]` become `<body>.heave`, `<body>.roll`); without
   * it (default) such a column is an unknown channel.
   */
  body?: string;
}

/** Default units of {@link MeasurementCsvOptions.units}: a unit spelling the readers know, per quantity. */
export type DefaultUnits = Partial<Record<'time' | 'length' | 'angle' | 'acceleration', string>>;

/** One CSV cell: its text (unquoted, trimmed) and 1-based character column. */
export interface CsvCell {
  /** The cell's text, unquoted and trimmed. */
  text: string;
  /** 1-based character column where the cell starts. */
  column: number;
}

/**
 * Splits one CSV line into cells (RFC 4180 quoting: `"a,b"`, `""` inside quotes); returns undefined for an
 * unterminated quote.
 */
export function splitCsvLine(line: string): CsvCell[] | undefined {
  const cells: CsvCell[] = [];
  let i = 0;
  for (;;) {
    const column = i + 1;
    if (line[i] === '"') {
      let text = '';
      i++;
      for (;;) {
        if (i >= line.length) return undefined;
        if (line[i] === '"') {
          if (line[i + 1] === '"') {
            text += '"';
            i += 2;
            continue;
          }
          i++;
          break;
        }
        text += line[i++];
      }
      const comma = line.indexOf(',', i);
      text += (comma < 0 ? line.slice(i) : line.slice(i, comma)).trim();
      cells.push({ text, column });
      if (comma < 0) return cells;
      i = comma + 1;
    } else {
      const comma = line.indexOf(',', i);
      cells.push({ text: (comma < 0 ? line.slice(i) : line.slice(i, comma)).trim(), column });
      if (comma < 0) return cells;
      i = comma + 1;
    }
  }
}

/** The time column's header: `time` or `t` with a time unit (`assumed` when it has none). */
function timeFactor(cell: CsvCell, fail: (what: string, reason: string, column: number) => never, assumed: string | undefined): number {
  const split = splitHeaderCell(cell.text);
  const name = split.name;
  const unit = split.unit === undefined || split.unit === '' ? assumed : split.unit;
  if (!/^(?:time|t)$/i.test(name)) fail('csv-header', `column 1 is '${cell.text}'; the first column must be the sample time, e.g. 'time [s]'.`, cell.column);
  const known = unit === undefined ? undefined : unitFactor(unit);
  if (!known || known.quantity !== 'time') fail('unknown-unit', `the time column's unit is '${unit ?? ''}'; use one of ${unitsOf('time').join(', ')} ('time [s]').`, cell.column);
  return known!.factor;
}

/** Counts warnings per code and reports the first `limit` of each, then one summary per code at the end. */
class WarningLimiter {
  private readonly counts = new Map<string, number>();
  constructor(private readonly handler: WarningHandler, private readonly limit: number, private readonly fileName: string) {}
  warn(code: string, message: string): void {
    const n = (this.counts.get(code) ?? 0) + 1;
    this.counts.set(code, n);
    if (n <= this.limit) this.handler({ code, message });
  }
  finish(): void {
    for (const [code, n] of this.counts) {
      if (n > this.limit) this.handler({ code, message: `${this.fileName}: ${n - this.limit} more ${code} warnings like the ones above (${n} in all).` });
    }
  }
}

/**
 * Reads a measurement record from CSV text (see the module comment for the format, the errors and the warnings).
 * @throws TwinError with code `twin.csv-empty`, `twin.csv-header`, `twin.unknown-unit`, `twin.wrong-unit`,
 *   `twin.missing-unit`, `twin.unknown-channel`, `twin.duplicate-channel`, `twin.csv-quote`, `twin.csv-columns`,
 *   `twin.csv-number`, `twin.csv-order` or `twin.csv-duplicate`, naming the file, the line and the column; with
 *   `twin.invalid-option` for a `gapTolerance` that is not a number ≥ 1 or a `nominalStep` that is not positive and finite
 */
export function readMeasurementCsv(text: string, options: MeasurementCsvOptions = {}): MeasurementRecord {
  return new CsvRecordReader(text, options).read();
}

/** One pass over the lines of a measurement CSV: the header, then the sample rows, then the gap check. */
class CsvRecordReader {
  private readonly fileName: string;
  private readonly warnings: WarningLimiter;
  private readonly gapTolerance: number;
  private readonly lines: string[];
  private lineNumber = 0;
  private header: CsvCell[] | undefined;
  private headerLine = 0;
  private readonly channels: MeasurementChannel[] = [];
  /** Cell index of each kept channel. */
  private readonly keep: number[] = [];
  private timeScale = 1;
  private readonly time: number[] = [];
  private readonly columns: number[][] = [];
  private readonly rowLines: number[] = [];

  constructor(text: string, private readonly options: MeasurementCsvOptions) {
    this.fileName = options.fileName ?? 'measurement CSV';
    this.warnings = new WarningLimiter(options.onWarning ?? ignoreWarnings, options.maxWarningsPerKind ?? 10, this.fileName);
    this.gapTolerance = checkGapTolerance(options.gapTolerance, this.fileName);
    if (options.nominalStep !== undefined && !(options.nominalStep > 0 && Number.isFinite(options.nominalStep))) {
      throw new TwinError('invalid-option', `${this.fileName}: option nominalStep must be a positive, finite time step in s, got ${options.nominalStep}.`, 'nominalStep');
    }
    this.lines = text.split(/\r\n|\n|\r/);
    if (this.lines.length > 0 && this.lines[0]!.charCodeAt(0) === 0xfeff) this.lines[0] = this.lines[0]!.slice(1);
  }

  /** Refuses the file at the current line with `twin.<what>`. */
  private readonly fail = (what: string, reason: string, column?: number): never => {
    throw TwinError.inFile(what, this.fileName, this.lineNumber, reason, column);
  };

  read(): MeasurementRecord {
    const { lines, fail, time } = this;
    for (let index = 0; index < lines.length; index++) {
      this.lineNumber = index + 1;
      const raw = lines[index]!;
      const trimmed = raw.trim();
      if (trimmed === '' || trimmed.startsWith('#')) continue;
      const cells = splitCsvLine(raw);
      if (!cells) fail('csv-quote', 'a quoted cell is not closed; close the quote (write "" for a quote inside a quoted cell).', raw.indexOf('"') + 1);
      if (!this.header) this.readHeader(cells!);
      else this.readRow(cells!, index);
    }
    this.lineNumber = 0;
    if (!this.header) fail('csv-empty', "no header line; the first line must name the columns, e.g. 'time [s],psv.heave [m],psv.roll [deg]'.");
    if (time.length === 0) fail('csv-empty', `the header (line ${this.headerLine}) is followed by no sample row.`);
    const nominalStep = this.options.nominalStep ?? medianStep(time);
    this.warnGaps(nominalStep);
    this.warnings.finish();
    return new MeasurementRecord({
      time: Float64Array.from(time),
      channels: this.channels,
      values: this.columns.map((c) => Float64Array.from(c)),
      nominalStep,
      gapTolerance: this.gapTolerance,
      source: this.fileName,
    });
  }

  /** The header line: the time column's unit, then each channel (kept, or skipped with a warning). */
  private readHeader(header: CsvCell[]): void {
    const { fail, channels } = this;
    this.header = header;
    this.headerLine = this.lineNumber;
    const units = checkedUnits(this.options, this.fileName);
    if (units.time !== undefined && !splitHeaderCell(header[0]!.text).unit) this.warnAssumed(header[0]!, 'time', units.time);
    this.timeScale = timeFactor(header[0]!, fail, units.time);
    const seen = new Map<string, number>();
    for (let k = 1; k < header.length; k++) {
      const cell = header[k]!;
      const split = splitHeaderCell(cell.text);
      const body = this.options.body;
      const name = body !== undefined && (DOF_NAMES as readonly string[]).includes(split.name) ? `${body}.${split.name}` : split.name;
      let unit = split.unit;
      if (unit === undefined || unit === '') {
        const assumed = assumedUnit(name, units);
        if (assumed !== undefined) {
          unit = assumed;
          this.warnAssumed(cell, name, assumed);
        }
      }
      const previous = seen.get(name);
      if (previous !== undefined) fail('duplicate-channel', `channel '${name}' appears twice (columns ${previous} and ${k + 1}); each channel may appear once.`, cell.column);
      seen.set(name, k + 1);
      const channel = classifyChannel(name, unit);
      if (channel instanceof ChannelProblem) {
        if (channel.code === 'twin.unknown-channel' && this.options.unknownChannels === 'ignore') {
          this.warnings.warn('twin.unknown-channel', `${this.fileName}, line ${this.lineNumber}, column ${cell.column}: ${channel.reason} The column is skipped.`);
          continue;
        }
        fail(channel.code.slice('twin.'.length), `column ${k + 1}: ${channel.reason}`, cell.column); // ChannelProblem codes are `twin.<what>`
      }
      channels.push(channel as MeasurementChannel);
      this.keep.push(k);
    }
    this.columns.push(...channels.map(() => []));
  }

  /** Reports that the header cell `cell` (channel `name`) is read in the default unit `unit`. */
  private warnAssumed(cell: CsvCell, name: string, unit: string): void {
    this.warnings.warn('twin.unit-assumed', `${this.fileName}, line ${this.lineNumber}, column ${cell.column}: '${cell.text}' has no unit; read as ${name} [${unit}] (the units option).`);
  }

  /** One sample row (line `index + 1`): appended, or dropped as a repeat of the previous sample. */
  private readRow(row: CsvCell[], index: number): void {
    const { fail, channels, time, columns, rowLines } = this;
    const header = this.header!;
    if (row.length !== header.length) {
      const isLast = this.lines.slice(index + 1).every((l) => l.trim() === '' || l.trim().startsWith('#'));
      const truncated = isLast && row.length < header.length ? ' The file looks truncated; export it again or delete the incomplete row.' : ' Check the separator (a comma) and that no row is split or merged.';
      fail('csv-columns', `found ${row.length} cells, expected ${header.length} as in the header on line ${this.headerLine}.${truncated}`);
    }
    const t = row[0]!.text;
    if (!isNumberToken(t)) fail('csv-number', `the time (column 1) is '${t}', not a number; every sample needs its time.`, row[0]!.column);
    const sampleTime = parseFortranNumber(t) * this.timeScale;
    if (!Number.isFinite(sampleTime)) fail('csv-number', `the time (column 1) '${t}' is ${sampleTime} s, not a finite time; every sample needs its time.`, row[0]!.column);
    const values = this.keep.map((k, c) => this.cellValue(row[k]!, k, channels[c]!));
    const last = time.length - 1;
    if (last >= 0 && !Number.isFinite(sampleTime - time[last]!)) fail('csv-number', `the step from ${fmtTime(time[last]!)} s (line ${rowLines[last]}) to ${fmtTime(sampleTime)} s is not a finite time; check the time column.`, row[0]!.column);
    if (last >= 0 && sampleTime <= time[last]!) {
      const here = `${fmtTime(sampleTime)}`;
      if (sampleTime < time[last]!) {
        fail('csv-order', `time ${here} s is earlier than ${fmtTime(time[last]!)} s on line ${rowLines[last]}; samples must be in time order (sort the file, or split a file merged from several recordings).`, row[0]!.column);
      }
      const same = values.every((v, c) => Object.is(v, columns[c]![last]) || v === columns[c]![last]);
      if (!same) fail('csv-duplicate', `a second sample at ${here} s (the first is on line ${rowLines[last]}) with different values; remove one of them.`, row[0]!.column);
      this.warnings.warn('twin.duplicate-sample', `${this.fileName}, line ${this.lineNumber}: repeats the sample at ${here} s of line ${rowLines[last]}; the copy is dropped.`);
      return;
    }
    time.push(sampleTime);
    rowLines.push(this.lineNumber);
    values.forEach((v, c) => columns[c]!.push(v));
  }

  /**
   * The value of the cell in column k + 1 of `channel`, in SI; NaN, with a warning, when missing — an empty cell,
   * `NaN`, `Infinity`, or a number that overflows (`1e999`, or `1e306` kN once in N).
   */
  private cellValue(cell: CsvCell, k: number, channel: MeasurementChannel): number {
    const t = cell.text;
    const missing = t === '' || /^[+-]?(?:nan|inf|infinity)$/i.test(t);
    if (!missing && !isNumberToken(t)) this.fail('csv-number', `column ${k + 1} (${channel.name}) is '${t}', not a number.`, cell.column);
    const value = missing ? NaN : parseFortranNumber(t) * channel.factor;
    if (!Number.isFinite(value)) {
      const what = t === '' ? 'empty cell' : missing ? `'${t}'` : `'${t}' overflows (${value} in SI)`;
      this.warnings.warn('twin.missing-value', `${this.fileName}, line ${this.lineNumber}, column ${cell.column} (${channel.name}): ${what}, kept as a missing value; the record is split into segments around it, nothing is interpolated.`);
      return NaN;
    }
    return value;
  }

  /** Warns of every step longer than `gapTolerance × nominalStep` [s]. */
  private warnGaps(nominalStep: number): void {
    const { time, rowLines } = this;
    for (let i = 1; i < time.length; i++) {
      const dt = time[i]! - time[i - 1]!;
      if (dt > this.gapTolerance * nominalStep) {
        this.warnings.warn('twin.gap', `${this.fileName}, line ${rowLines[i]}: gap of ${fmtTime(dt)} s after ${fmtTime(time[i - 1]!)} s (line ${rowLines[i - 1]}), ${(dt / nominalStep).toFixed(1)} × the nominal step ${fmtTime(nominalStep)} s; the record is split into segments there, nothing is interpolated.`);
      }
    }
  }
}

/** The `units` option, each unit checked to be a known spelling of its quantity. */
function checkedUnits(options: MeasurementCsvOptions, fileName: string): DefaultUnits {
  const units = options.units ?? {};
  for (const [quantity, unit] of Object.entries(units) as [keyof DefaultUnits, string | undefined][]) {
    if (unit === undefined) continue;
    if (!['time', 'length', 'angle', 'acceleration'].includes(quantity)) throw new TwinError('invalid-option', `${fileName}: option units.${quantity} is not a quantity the units option takes; give time, length, angle or acceleration.`, `units.${quantity}`);
    if (unitFactor(unit)?.quantity !== quantity) throw new TwinError('invalid-option', `${fileName}: option units.${quantity} is '${unit}'; use one of ${unitsOf(quantity).join(', ')}.`, `units.${quantity}`);
  }
  return units;
}

/** The default unit for the channel `name` (given without a unit), or undefined when `units` has none for it. */
function assumedUnit(name: string, units: DefaultUnits): string | undefined {
  for (const quantity of ['length', 'angle', 'acceleration'] as const) {
    const unit = units[quantity];
    if (unit === undefined) continue;
    const channel = classifyChannel(name, unit);
    if (!(channel instanceof ChannelProblem)) return unit;
  }
  return undefined;
}

/** A time [s] with up to 6 significant digits and no trailing zeros. */
function fmtTime(t: number): string {
  return String(Number(t.toPrecision(6)));
}
