/**
 * Readers for the legacy Tecplot outputs of Nemoh 2 and Capytaine (`capytaine.io.legacy`):
 * `RadiationCoefficients.tec` (one zone per radiating DOF j, rows ω A₁ⱼ B₁ⱼ A₂ⱼ B₂ⱼ …) and `ExcitationForce.tec`
 * (one zone per wave direction, rows ω |F₁| arg F₁ |F₂| arg F₂ …, arguments in rad). Values are dimensional (Nemoh
 * multiplies by ρ and ρg itself) and use the e^{−iωt} time convention: the complex forces are conjugated on import
 * to WAMIT's e^{+iωt} (CONVENTIONS.md, "Complex amplitudes and phase"; Capytaine docs, "Conventions").
 */
import { ignoreWarnings, type WarningHandler } from '../warnings.js';
import { isDataLine, parseFortranNumber, SortedKeys, textLines, WamitParseError } from './text.js';
import { HydroDatabase } from '../hydro/database.js';
import type { TransferData } from '../hydro/grid.js';
import type { Wamit1Data } from './wamit.js';
import { joinByPeriod } from './joinPeriods.js';

/** Options of the Nemoh readers. */
export interface NemohOptions {
  /** Name used in error messages; defaults to the usual file name. */
  fileName?: string;
  /** Receives legal-but-suspicious findings. */
  onWarning?: WarningHandler;
}

interface Zone {
  /** The title line that opened the zone (e.g. `Zone t="Motion of body 1 in DOF 3",I= 40,F=POINT`). */
  title: string;
  titleLine: number;
  rows: { line: number; values: number[] }[];
}

const CODE = { code: 'nemoh.parse' } as const;

/**
 * Splits a Tecplot text into zones: a block of numeric rows after one or more title lines. A line is a title
 * when it is not meant as a row of numbers (`isDataLine`); a row whose values do not all parse is an error naming
 * its line and the column of the bad token, not a title.
 */
function zonesOf(text: string, fileName: string): Zone[] {
  const lines = textLines(text);
  const zones: Zone[] = [];
  let title = '';
  let titleLine = 0;
  let current: Zone | null = null;
  for (let index = 0; index < lines.length; index++) {
    const line = lines[index]!;
    if (!isDataLine(line)) {
      title = line.text;
      titleLine = line.line;
      current = null;
      continue;
    }
    const { tokens } = line;
    const values = tokens.map(parseFortranNumber);
    const bad = values.findIndex((value) => !Number.isFinite(value));
    if (bad >= 0) throw new WamitParseError(fileName, line.line, `column ${bad + 1} is '${tokens[bad]}', not a finite number.`, { ...CODE, column: line.columns[bad]! });
    if (current === null) {
      current = { title, titleLine, rows: [] };
      zones.push(current);
    }
    if (current.rows.length > 0 && values.length !== current.rows[0]!.values.length) {
      const reason = index === lines.length - 1 && values.length < current.rows[0]!.values.length ? ' (the file looks truncated)' : '';
      throw new WamitParseError(fileName, line.line, `found ${values.length} columns, expected ${current.rows[0]!.values.length} like the zone's first row on line ${current.rows[0]!.line}${reason}.`, CODE);
    }
    current.rows.push({ line: line.line, values });
  }
  return zones;
}

/** ω [rad/s] rows → ascending periods with, for each period, the row index within every zone. */
function periodGrid(zones: Zone[], fileName: string): { periods: Float64Array; rowOfPeriod: (zone: Zone, ip: number) => { line: number; values: number[] } } {
  const keys = new SortedKeys(zones.flatMap((zone) => zone.rows.map((row) => (2 * Math.PI) / row.values[0]!)));
  const maps = zones.map((zone) => {
    const map = new Map<number, { line: number; values: number[] }>();
    for (const row of zone.rows) {
      if (!(row.values[0]! > 0)) throw new WamitParseError(fileName, row.line, `column 1 (ω) is ${row.values[0]}; frequencies must be positive rad/s.`, CODE);
      const ip = keys.indexOf((2 * Math.PI) / row.values[0]!);
      const previous = map.get(ip);
      if (previous !== undefined) throw new WamitParseError(fileName, row.line, `duplicate row for ω = ${row.values[0]} rad/s in this zone (first given on line ${previous.line}, CODE); remove one of them.`);
      map.set(ip, row);
    }
    return map;
  });
  return {
    periods: keys.values,
    rowOfPeriod: (zone, ip) => {
      const row = maps[zones.indexOf(zone)]!.get(ip);
      if (row === undefined) throw new WamitParseError(fileName, zone.titleLine, `zone '${zone.title}' has no row for ω = ${((2 * Math.PI) / keys.values[ip]!).toPrecision(6)} rad/s, which other zones have; every zone needs the same frequencies.`, CODE);
      return row;
    },
  };
}

/**
 * Reads `RadiationCoefficients.tec` (Nemoh 2 or Capytaine legacy export) into dimensional added mass and damping
 * on ascending periods. Zone j holds the coefficients of radiating DOF j; entry (i, j) is the force in DOF i.
 * @throws WamitParseError when zones differ in size, the DOF count is not 6N, or a row is malformed
 */
export function parseNemohRadiation(text: string, opts?: NemohOptions): Wamit1Data {
  const fileName = opts?.fileName ?? 'RadiationCoefficients.tec';
  const zones = zonesOf(text, fileName);
  const n = zones.length;
  if (n === 0) throw new WamitParseError(fileName, 0, 'no numeric rows found; is this a Nemoh RadiationCoefficients.tec file?', CODE);
  if (n % 6 !== 0) throw new WamitParseError(fileName, 0, `found ${n} radiation zones; the solver needs 6 DOFs per body (run Nemoh/Capytaine with all six rigid-body DOFs of every body).`, CODE);
  for (const zone of zones) {
    const columns = zone.rows[0]!.values.length;
    if (columns !== 1 + 2 * n) throw new WamitParseError(fileName, zone.rows[0]!.line, `found ${columns} columns, expected ${1 + 2 * n} (ω and A, B for each of the ${n} DOFs).`, CODE);
  }
  const { periods, rowOfPeriod } = periodGrid(zones, fileName);
  const addedMass = Array.from(periods, () => new Float64Array(n * n));
  const damping = Array.from(periods, () => new Float64Array(n * n));
  zones.forEach((zone, j) => {
    for (let ip = 0; ip < periods.length; ip++) {
      const values = rowOfPeriod(zone, ip).values;
      for (let i = 0; i < n; i++) {
        addedMass[ip]![i * n + j] = values[1 + 2 * i]!;
        damping[ip]![i * n + j] = values[2 + 2 * i]!;
      }
    }
  });
  return { periods, dofCount: n, addedMass, damping, addedMassZeroFrequency: null, addedMassInfiniteFrequency: null };
}

/**
 * Heading [rad] from a zone title: Nemoh's `beta = 30.000 deg` (Nemoh 3, Capytaine's Nemoh-style export), Nemoh 2's
 * `beta =  30.000",I=…` (degrees without the unit: its postProcessor writes beta·180/π with F7.3) or Capytaine's
 * `angle=0.5236` (rad).
 */
function headingOfZone(zone: Zone, fileName: string): number {
  const deg = /beta\s*=\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][-+]?\d+)?)\s*(?:deg\b|["',]|$)/i.exec(zone.title);
  if (deg) return (parseFortranNumber(deg[1]!) * Math.PI) / 180;
  const rad = /angle\s*=\s*([-+0-9.eEdD]+)/i.exec(zone.title);
  if (rad) return parseFortranNumber(rad[1]!);
  throw new WamitParseError(fileName, zone.titleLine, `cannot read the wave direction from the zone title '${zone.title}'; expected 'beta = <deg> deg' (Nemoh) or 'angle=<rad>' (Capytaine).`, CODE);
}

/**
 * Reads `ExcitationForce.tec` (Nemoh 2 or Capytaine legacy export) into exciting forces per metre of wave amplitude
 * [N/m, N·m/m] in WAMIT's e^{+iωt} convention: X = conj(|F| e^{i arg F}) = |F| e^{−i arg F}.
 * @throws WamitParseError when a zone title has no direction, zones differ, or a row is malformed
 */
export function parseNemohExcitation(text: string, opts?: NemohOptions): TransferData {
  const fileName = opts?.fileName ?? 'ExcitationForce.tec';
  const zones = zonesOf(text, fileName);
  if (zones.length === 0) throw new WamitParseError(fileName, 0, 'no numeric rows found; is this a Nemoh ExcitationForce.tec file?', CODE);
  const columns = zones[0]!.rows[0]!.values.length;
  const n = (columns - 1) / 2;
  if (!Number.isInteger(n) || n % 6 !== 0 || n === 0) throw new WamitParseError(fileName, zones[0]!.rows[0]!.line, `found ${columns} columns; expected 1 + 2·6N (ω, then |F| and arg F for 6 DOFs per body).`, CODE);
  const headingsRaw = zones.map((zone) => headingOfZone(zone, fileName));
  const headingKeys = new SortedKeys(headingsRaw);
  if (headingKeys.values.length !== zones.length) throw new WamitParseError(fileName, 0, 'two zones have the same wave direction; remove the duplicate zone.', CODE);
  for (const zone of zones) if (zone.rows[0]!.values.length !== columns) throw new WamitParseError(fileName, zone.rows[0]!.line, `found ${zone.rows[0]!.values.length} columns, expected ${columns} like the first zone.`, CODE);
  const { periods, rowOfPeriod } = periodGrid(zones, fileName);
  const nH = zones.length;
  const values = new Float64Array(periods.length * nH * n * 2);
  zones.forEach((zone, z) => {
    const ih = headingKeys.indexOf(headingsRaw[z]!);
    for (let ip = 0; ip < periods.length; ip++) {
      const row = rowOfPeriod(zone, ip).values;
      for (let dof = 0; dof < n; dof++) {
        const modulus = row[1 + 2 * dof]!;
        const argument = row[2 + 2 * dof]!;
        const at = 2 * ((ip * nH + ih) * n + dof);
        values[at] = modulus * Math.cos(argument);
        values[at + 1] = -modulus * Math.sin(argument);
      }
    }
  });
  return { periods, headings: headingKeys.values, dofCount: n, values };
}

/** Reads a square restoring matrix written as n rows of n numbers (Nemoh `Mesh/KH.dat`) [N/m, N, N·m/rad]. */
export function parseNemohHydrostatics(text: string, opts?: NemohOptions): Float64Array {
  const fileName = opts?.fileName ?? 'KH.dat';
  const rows: number[][] = [];
  for (const { line, tokens, columns } of textLines(text)) {
    const values = tokens.map(parseFortranNumber);
    const bad = values.findIndex((value) => !Number.isFinite(value));
    if (bad >= 0) throw new WamitParseError(fileName, line, `column ${bad + 1} is '${tokens[bad]}', not a finite number; KH.dat holds only numbers.`, { ...CODE, column: columns[bad]! });
    rows.push(values);
  }
  const n = rows.length;
  if (n === 0 || n % 6 !== 0 || rows.some((row) => row.length !== n)) throw new WamitParseError(fileName, 0, `expected a square 6N×6N matrix, found ${n} rows of ${rows.map((row) => row.length).join('/')} numbers.`, CODE);
  return Float64Array.from(rows.flat());
}

/** The texts of a Nemoh / Capytaine legacy results folder. */
export interface NemohFiles {
  /** `RadiationCoefficients.tec`. */
  radiation: string;
  /** `ExcitationForce.tec`. */
  excitation: string;
  /** `KH.dat` (6N×6N restoring); zero restoring if absent. */
  hydrostatics?: string;
}

/**
 * Assembles a {@link HydroDatabase} from Nemoh / Capytaine legacy `.tec` outputs, converted to e^{+iωt}.
 * Frequencies missing from the excitation file are dropped with a `nemoh.period-missing` warning. The `.tec` files
 * carry no body names, origins or masses (they are in `Nemoh.cal`): the bodies are the defaults (`body 1` … at the
 * earth origin); give them with `db.withBodies([{ name, origin, massMatrix }, …])`.
 * @throws WamitParseError naming the file and line of the first problem
 */
export function readNemoh(files: NemohFiles, opts?: Omit<NemohOptions, 'fileName'>): HydroDatabase {
  const onWarning = opts?.onWarning ?? ignoreWarnings;
  const radiation = parseNemohRadiation(files.radiation, { onWarning });
  const excitation = parseNemohExcitation(files.excitation, { onWarning });
  const n = radiation.dofCount;
  if (excitation.dofCount !== n) throw new WamitParseError('ExcitationForce.tec', 0, `has ${excitation.dofCount} DOFs but RadiationCoefficients.tec has ${n}; both must come from the same run.`, CODE);
  const restoring = files.hydrostatics !== undefined ? parseNemohHydrostatics(files.hydrostatics) : new Float64Array(n * n);
  if (restoring.length !== n * n) throw new WamitParseError('KH.dat', 0, `is ${Math.sqrt(restoring.length)}×${Math.sqrt(restoring.length)} but the radiation file has ${n} DOFs.`, CODE);
  const joined = joinByPeriod(radiation, excitation);
  if (joined.missing.length > 0) onWarning({ code: 'nemoh.period-missing', message: `ExcitationForce.tec lacks ${joined.missing.length} of the radiation file's frequencies; those were dropped.` });
  if (joined.periods.length === 0) throw new WamitParseError('ExcitationForce.tec', 0, 'shares no frequency with RadiationCoefficients.tec; both must come from the same run.', CODE);
  return new HydroDatabase({
    periods: joined.periods,
    headings: excitation.headings,
    dofCount: n,
    addedMass: joined.addedMass,
    damping: joined.damping,
    excitation: joined.excitation,
    restoring,
  });
}
