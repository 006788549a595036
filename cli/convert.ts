/**
 * `vessel-hydro convert <in> <out>`: reads a hydrodynamic database in one format and writes it in another, each chosen
 * by the file's extension through one table of readers and one of writers (add a format: one line in each).
 *
 * In: WAMIT (`name.1` or any of `.1 .2 .3 .3fk .3sc .4 .hst .frc .mmx .8 .9`: every file of that stem next to it is
 * read), Nemoh results (`RadiationCoefficients.tec` or `ExcitationForce.tec`: both, and `KH.dat` when it is there, in
 * `../mesh/` or as `../Mechanics/Kh.dat`), WEC-Sim BEMIO (`.h5`), Capytaine datasets (`.nc`). Out: WAMIT (`name.1` or any WAMIT extension:
 * `name.1 .3 .hst` and the others the database has), BEMIO (`.h5`), Capytaine (`.nc`), OrcaFlex vessel type (`.yml`).
 */
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { basename, dirname, extname, join } from 'node:path';
import { blockDiagonal, RaoTable, readBemio, readCapytaineDataset, writeCapytaineDataset, readNemoh, readWamit, solveRaos, VesselHydroError, writeBemio, writeOrcaflexVesselType, writeWamit, type HydroDatabase, type WamitFiles, type WarningHandler } from '../src/index.js';
import { parseOptions } from './args.js';
import { readInput } from './bodies.js';
import { describeError, type CliStreams } from './main.js';

/** Options of `convert`: ρ and g of the nondimensional WAMIT files read or written. */
export interface ConvertOptions {
  rho: number;
  g: number;
  onWarning: WarningHandler;
}

/** A reader: the input path → the database (async: the HDF5 readers load h5wasm on first use). */
type Reader = (path: string, options: ConvertOptions) => HydroDatabase | Promise<HydroDatabase>;
/** A writer: the database and the output path → the files to write (path → text or bytes). */
type Writer = (db: HydroDatabase, path: string, options: ConvertOptions) => Record<string, string | Uint8Array> | Promise<Record<string, string | Uint8Array>>;

/** The WAMIT file extensions readWamit reads (keys of WamitFiles). */
const WAMIT_EXTENSIONS = ['1', '2', '3', '3fk', '3sc', '4', 'hst', 'frc', 'mmx', '8', '9'] as const;

/** Every WAMIT file of the stem of `path` that exists next to it. */
function readWamitStem(path: string, options: ConvertOptions): HydroDatabase {
  const stem = join(dirname(path), basename(path, extname(path)));
  const files: WamitFiles = {};
  for (const ext of WAMIT_EXTENSIONS) if (existsSync(`${stem}.${ext}`)) files[ext] = readInput(`${stem}.${ext}`, `WAMIT .${ext} file`).toString('utf8');
  if (files['1'] === undefined) throw new VesselHydroError('cli.file', `no ${basename(stem)}.1 next to it: a WAMIT database needs its .1 (added mass and damping).`, { fileName: `${stem}.1` });
  return readWamit(files, { baseName: basename(stem), rho: options.rho, g: options.g, onWarning: options.onWarning });
}

/** Nemoh's RadiationCoefficients.tec and ExcitationForce.tec of the folder of `path`, with KH.dat (there, in ../mesh/, or ../Mechanics/Kh.dat). */
function readNemohFolder(path: string, options: ConvertOptions): HydroDatabase {
  const folder = dirname(path);
  const text = (name: string): string => readInput(join(folder, name), `Nemoh ${name}`).toString('utf8');
  // Nemoh v2 writes KH.dat into mesh/, v3 Kh.dat into Mechanics/
  const kh = [join(folder, 'KH.dat'), join(folder, '..', 'mesh', 'KH.dat'), join(folder, '..', 'Mesh', 'KH.dat'), join(folder, '..', 'Mechanics', 'Kh.dat')].find((p) => existsSync(p));
  return readNemoh({ radiation: text('RadiationCoefficients.tec'), excitation: text('ExcitationForce.tec'), ...(kh !== undefined && { hydrostatics: readInput(kh, 'Nemoh KH.dat').toString('utf8') }) }, { onWarning: options.onWarning });
}

/** WAMIT files of the stem of `path`: `.1 .3 .hst` and those the database has (`.8`/`.9`). */
function writeWamitStem(db: HydroDatabase, path: string, options: ConvertOptions): Record<string, string> {
  const stem = join(dirname(path), basename(path, extname(path)));
  const out: Record<string, string> = {};
  for (const [ext, text] of Object.entries(writeWamit(db, { rho: options.rho, g: options.g })) as [string, string | undefined][]) if (text !== undefined) out[`${stem}.${ext}`] = text;
  return out;
}

/**
 * The RAOs an OrcaFlex vessel type carries: the database's own motion RAOs (a WAMIT `.4`), else the free-floating
 * RAOs solved from its coefficients with the bodies' mass matrices (a `.mmx`, BEMIO or Capytaine file has them).
 * @throws VesselHydroError `cli.file` when the database has neither
 */
function orcaflexRaos(db: HydroDatabase, path: string): RaoTable {
  if (db.motionRaos) return new RaoTable(db.motionRaos);
  const masses = db.bodies.map((b) => b.massMatrix);
  if (masses.every((m) => m !== null)) return solveRaos(db, { mass: blockDiagonal(masses) });
  throw new VesselHydroError('cli.file', `cannot write ${basename(path)}: an OrcaFlex vessel type needs motion RAOs, and the input has neither RAOs (a WAMIT .4) nor the bodies' mass matrices (a .mmx) to solve them.`, { fileName: path });
}

/** Readers by extension (lower case, without the dot; `RadiationCoefficients.tec` and `ExcitationForce.tec` by `tec`). */
export const READERS: Readonly<Record<string, Reader>> = {
  ...Object.fromEntries(WAMIT_EXTENSIONS.map((ext) => [ext, readWamitStem])),
  tec: readNemohFolder,
  h5: (path, options) => readBemio(readInput(path, 'BEMIO file'), { fileName: basename(path), onWarning: options.onWarning }),
  nc: (path, options) => readCapytaineDataset(readInput(path, 'Capytaine dataset'), { fileName: basename(path), onWarning: options.onWarning }),
};

/** Writers by extension. */
export const WRITERS: Readonly<Record<string, Writer>> = {
  ...Object.fromEntries(WAMIT_EXTENSIONS.map((ext) => [ext, writeWamitStem])),
  h5: async (db, path, options) => ({ [path]: await writeBemio(db, { rho: options.rho, g: options.g }) }),
  nc: async (db, path, options) => ({ [path]: await writeCapytaineDataset(db, { rho: options.rho, g: options.g }) }),
  yml: (db, path, options) => ({ [path]: writeOrcaflexVesselType(db, orcaflexRaos(db, path), { name: basename(path, extname(path)), onWarning: options.onWarning }) }),
};

/** The format key of a file: its extension without the dot, lower case (the key of READERS, WRITERS and the study's table writers). */
export function formatOf(path: string): string {
  return extname(path).slice(1).toLowerCase();
}

/** Usage text of `convert`. */
export const CONVERT_USAGE = `Usage: vessel-hydro convert <in> <out> [--rho <kg/m³>] [--g <m/s²>]

Reads a hydrodynamic database and writes it in another format, each chosen by the file's extension:
  in:  WAMIT  name.1 (or any of .2 .3 .3fk .3sc .4 .hst .frc .mmx .8 .9: every file of that stem next to it is read)
       Nemoh  RadiationCoefficients.tec or ExcitationForce.tec (both are read, with KH.dat there, in ../mesh/
              or ../Mechanics/Kh.dat)
       BEMIO  name.h5 (WEC-Sim)
       Capytaine name.nc (a dataset as Capytaine writes it, NetCDF-4)
  out: WAMIT  name.1 (or any WAMIT extension): name.1 .3 .hst and .8 / .9 when the database has mean drift
       BEMIO  name.h5 (WEC-Sim; normalized with --rho and --g, the values the WEC-Sim run must use)
       Capytaine name.nc (NetCDF-4 that xarray.open_dataset + capytaine merge_complex_values read)
       OrcaFlex name.yml (vessel type: the .4 RAOs, or RAOs solved with the .mmx mass matrices)

  --rho <kg/m³>  --g <m/s²>   density and gravity of the nondimensional WAMIT files (1025 and 9.81)
`;

/** One-line usage, printed with an argument error. */
const CONVERT_HINT = 'Usage: vessel-hydro convert <in> <out> [--rho <kg/m³>] [--g <m/s²>]; see vessel-hydro convert --help\n';

function bad(message: string, field: string): VesselHydroError {
  return new VesselHydroError('cli.bad-argument', `vessel-hydro convert: ${message}`, { field });
}

/** The arguments of `convert`: input, output, ρ and g. @throws VesselHydroError `cli.bad-argument` naming the option */
export function parseConvertArguments(argv: readonly string[]): { input: string; output: string; rho: number; g: number } {
  const parsed = parseOptions(argv, { rho: { type: 'string' }, g: { type: 'string' } }, bad);
  const values = new Map<string, number>();
  for (const key of ['rho', 'g'] as const) {
    const text = parsed.values[key];
    if (text === undefined) continue;
    const value = text.trim() === '' ? Number.NaN : Number(text);
    if (!(value > 0) || !Number.isFinite(value)) throw bad(`--${key} expects a positive number, got "${text}".`, key);
    values.set(key, value);
  }
  const positional = parsed.positionals;
  if (positional.length !== 2) throw bad(`give an input and an output file, got ${positional.length} file name${positional.length === 1 ? '' : 's'}.`, 'files');
  const [input, output] = positional as [string, string];
  if (READERS[formatOf(input)] === undefined) throw bad(`cannot read "${basename(input)}": the input formats are ${Object.keys(READERS).map((k) => `.${k}`).join(' ')}.`, 'in');
  if (WRITERS[formatOf(output)] === undefined) throw bad(`cannot write "${basename(output)}": the output formats are ${Object.keys(WRITERS).map((k) => `.${k}`).join(' ')}.`, 'out');
  return { input, output, rho: values.get('rho') ?? 1025, g: values.get('g') ?? 9.81 };
}

/** `vessel-hydro convert …`: returns the exit code (0 done, 1 failed, 2 bad arguments); the files written go to stdout. */
export async function runConvert(argv: readonly string[], streams: CliStreams): Promise<number> {
  if (argv.includes('--help') || argv.includes('-h')) {
    streams.stdout(CONVERT_USAGE);
    return 0;
  }
  let args: ReturnType<typeof parseConvertArguments>;
  try {
    args = parseConvertArguments(argv);
  } catch (e) {
    streams.stderr(`${describeError(e)}\n${CONVERT_HINT}`);
    return 2;
  }
  try {
    const options: ConvertOptions = { rho: args.rho, g: args.g, onWarning: (w) => streams.stderr(`vessel-hydro convert: warning: ${w.message}\n`) };
    const db = await READERS[formatOf(args.input)]!(args.input, options);
    const files = await WRITERS[formatOf(args.output)]!(db, args.output, options);
    const folder = dirname(args.output);
    if (folder !== '') mkdirSync(folder, { recursive: true });
    for (const [path, content] of Object.entries(files)) writeFileSync(path, content);
    streams.stdout(`${Object.keys(files).join('\n')}\n`);
    return 0;
  } catch (e) {
    streams.stderr(`vessel-hydro convert: ${describeError(e)}\n`);
    return 1;
  }
}
