/**
 * Command-line arguments of `vessel-hydro bem`: ranges `start:stop:step` or comma lists of numbers, vectors
 * `x,y,z`, and the options of the panel-method run. Pure (no file or process access), so it is tested directly.
 */
import { parseArgs, type ParseArgsConfig } from 'node:util';
import { VesselHydroError } from '../src/index.js';

/** One body of `vessel-hydro bem`: its mesh file and the per-body options (given once per mesh, in mesh order). */
export interface BodyArguments {
  /** Mesh file (.gdf, .dat Nemoh, .stl). */
  mesh: string;
  /** Rotation centre (body origin of the DOFs) [m], earth frame; default (0, 0, 0). */
  rotationCenter: [number, number, number];
  /** Mass [kg] (with `cg`: the weight terms of the restoring; the RAOs and the drift need the mass matrix too). */
  mass: number | undefined;
  /** Centre of gravity [m], earth frame. */
  cg: [number, number, number] | undefined;
  /** Radii of gyration about the centre of gravity (k_xx, k_yy, k_zz) [m], for the mass matrix. */
  gyration: [number, number, number] | undefined;
  /** Text file of the 6×6 mass matrix about the rotation centre [kg, kg·m, kg·m²] (instead of `gyration`). */
  massMatrixFile: string | undefined;
}

/** What `vessel-hydro bem …` asks for. Lengths in metres, periods in seconds, headings in degrees as typed. */
export interface BemArguments {
  /** The bodies, one per mesh file, in the order given (body n owns DOFs 6n … 6n+5). */
  bodies: BodyArguments[];
  /** Wave periods [s], ascending, no duplicates. */
  periods: number[];
  /** Wave headings [deg] as given (propagation direction, CONVENTIONS.md), ascending, no duplicates. */
  headingsDeg: number[];
  /** Output folder. */
  out: string;
  /** Water depth [m]; Infinity for deep water. */
  depth: number;
  /** Worker threads; default every core. */
  threads: number | undefined;
  /** Compute the far-field mean drift (`.8`); needs every body's mass matrix. */
  drift: boolean;
  /** Solve the ω = 0 and ω = ∞ added mass (the `.1` rows PER = −1 and 0); default on. */
  limits: boolean;
  /** Text file of the 6N×6N external stiffness Cᴱ [N/m, N, N·m] (moorings, hawsers). */
  externalStiffnessFile: string | undefined;
  /** Text file of the 6N×6N external damping Bᴱ [N·s/m, N·s, N·m·s] (viscous roll damping). */
  externalDampingFile: string | undefined;
  /** Water density [kg/m³]. */
  rho: number;
  /** Gravity [m/s²]. */
  g: number;
  /** Irregular-frequency removal (interior lid); default on. */
  lid: boolean;
  /** Base name of the output files; default the mesh file's name without its extension (the names joined by `+` for several meshes). */
  name: string | undefined;
  /** A HAMS `ControlFile.in` or a `Nemoh.cal` that gives the bodies and the run (cli/bemCase.ts); absent for meshes. */
  caseFile?: string;
}

/** One-line usage, printed with an argument error. */
export const USAGE_HINT = 'Usage: vessel-hydro bem <mesh.gdf|.dat|.stl> [more meshes] --periods 4:30:1 --headings 0:360:15 --out <folder> [options]; see vessel-hydro bem --help\n';

/** Usage text of the command. */
export const USAGE = `Usage: vessel-hydro bem <mesh.gdf|mesh.dat|mesh.stl> [more meshes] --periods 4:30:1 --headings 0:360:15 --out <folder> [options]

Solves the first-order radiation and diffraction problem of the meshes (one body per mesh, full interaction) with
the panel method on every core and writes WAMIT files <name>.1 (added mass, damping; with the ω = 0 and ω = ∞ rows
PER = -1 and 0), <name>.3 (exciting forces), <name>.hst (restoring), a copy of each mesh as <body>.gdf and, when every
body has a mass matrix (--gyration or --mass-matrix), <name>.4 (motion RAOs) and <name>.mmx (mass and external matrices).

  --periods a:b:step | p1,p2,…    wave periods [s] (a range includes b when it falls on the step)
  --headings a:b:step | h1,h2,…   wave headings [deg], propagation direction (0 = towards +x)
  --out <folder>                  output folder (created when missing)
  --depth <m>                     water depth [m] (default: infinite)
  --threads <N>                   worker threads (default: every core)
  --no-limits                     skip the ω = 0 and ω = ∞ added mass (at finite depth only ω = ∞ is solved)
  --drift                         far-field mean drift forces (.8); needs every body's mass matrix
  --rho <kg/m³>  --g <m/s²>       water density (1025) and gravity (9.81)
  --no-lid                        no irregular-frequency removal
  --name <base>                   base name of the output files (default: the mesh file's name)
  --version                       print the version

Per body (give each once per mesh, in the order of the meshes; - leaves it out for that body):
  --rotation-center x,y,z         origin of the body's rotational DOFs [m] (default 0,0,0)
  --mass <kg> --cg x,y,z          mass and centre of gravity [m], earth frame: the weight terms of the .hst
  --gyration kxx,kyy,kzz          radii of gyration about the centre of gravity [m]: the mass matrix
  --mass-matrix <file>            or the 6×6 mass matrix about the rotation centre [kg, kg·m, kg·m²] (36 numbers,
                                  6 rows; # comments); it also gives --mass and --cg when they are left out

Whole system:
  --external-stiffness <file>     6N×6N external stiffness [N/m, N, N·m] (moorings, hawsers) for the RAOs and checks
  --external-damping <file>       6N×6N external damping [N·s/m, N·s, N·m·s] (viscous roll damping) for the RAOs

Warnings go to stderr: a mass more than 2 % from ρ∇ of the mesh, and a body that is statically unstable in roll or
pitch (C44 or C55 plus the external stiffness below zero: the RAOs of that mode mean nothing).
`;

function bad(message: string, field: string): VesselHydroError {
  return new VesselHydroError('cli.bad-argument', `vessel-hydro bem: ${message}`, { field });
}

function number(text: string, field: string): number {
  const t = text.trim();
  const v = t === '' ? Number.NaN : Number(t);
  if (!Number.isFinite(v)) throw bad(`${field} expects a number, got "${text}".`, field);
  return v;
}

/**
 * Parses `start:stop:step` (stop included when it falls on the grid, to 1e-9 of the step) or a comma list
 * `a,b,c` into numbers, sorted ascending without duplicates.
 * @throws VesselHydroError `cli.bad-argument` naming the option for text that is not numbers, a step ≤ 0, stop < start or more than 100 000 values
 */
export function parseNumberList(text: string, field: string): number[] {
  let values: number[];
  if (text.includes(':')) {
    const parts = text.split(':');
    if (parts.length !== 3) throw bad(`${field} expects start:stop:step or a comma list, got "${text}".`, field);
    const [start, stop, step] = parts.map((p) => number(p, field)) as [number, number, number];
    if (!(step > 0)) throw bad(`${field}: the step must be positive, got ${step}.`, field);
    if (stop < start) throw bad(`${field}: stop ${stop} is below start ${start}.`, field);
    const count = Math.floor((stop - start) / step + 1e-9) + 1;
    if (count > 100_000) throw bad(`${field}: ${count} values are too many.`, field);
    values = Array.from({ length: count }, (_, i) => start + i * step);
  } else {
    values = text.split(',').map((p) => number(p, field));
  }
  if (values.length === 0) throw bad(`${field} is empty.`, field);
  return [...new Set(values)].sort((a, b) => a - b);
}

function vector3(text: string, field: string): [number, number, number] {
  const parts = text.split(',');
  if (parts.length !== 3) throw bad(`${field} expects x,y,z (three numbers separated by commas), got "${text}".`, field);
  return parts.map((p) => number(p, field)) as [number, number, number];
}

const VALUE_OPTIONS = new Set(['periods', 'headings', 'out', 'depth', 'threads', 'rho', 'g', 'name', 'external-stiffness', 'external-damping']);
/** Options given once per mesh. */
const BODY_OPTIONS = new Set(['rotation-center', 'mass', 'cg', 'gyration', 'mass-matrix']);
const FLAG_OPTIONS = new Set(['drift', 'no-lid', 'no-limits']);

/** Splits argv into option values (per-body options as lists), flags and positional arguments. */
function tokenize(argv: readonly string[]): { values: Map<string, string>; bodyValues: Map<string, string[]>; flags: Set<string>; positional: string[] } {
  const values = new Map<string, string>();
  const bodyValues = new Map<string, string[]>();
  const flags = new Set<string>();
  const positional: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i]!;
    if (!arg.startsWith('--')) {
      positional.push(arg);
      continue;
    }
    const eq = arg.indexOf('=');
    const key = arg.slice(2, eq < 0 ? undefined : eq);
    if (FLAG_OPTIONS.has(key)) {
      if (eq >= 0) throw bad(`--${key} takes no value.`, key);
      flags.add(key);
    } else if (VALUE_OPTIONS.has(key) || BODY_OPTIONS.has(key)) {
      const value = eq >= 0 ? arg.slice(eq + 1) : argv[++i];
      if (value === undefined || (eq < 0 && value.startsWith('--'))) throw bad(`--${key} needs a value.`, key);
      if (BODY_OPTIONS.has(key)) bodyValues.set(key, [...(bodyValues.get(key) ?? []), value]);
      else if (values.has(key)) throw bad(`--${key} is given twice.`, key);
      else values.set(key, value);
    } else throw bad(`unknown option --${key}.`, key);
  }
  return { values, bodyValues, flags, positional };
}

/** The per-body options of `count` meshes: each option given once per mesh or not at all. */
function bodyArguments(meshes: readonly string[], bodyValues: Map<string, string[]>): BodyArguments[] {
  for (const [key, list] of bodyValues) {
    if (list.length !== meshes.length) throw bad(`--${key} is given ${list.length} time${list.length === 1 ? '' : 's'} for ${meshes.length} mesh${meshes.length === 1 ? '' : 'es'}; give it once per mesh, in the order of the meshes.`, key);
  }
  return meshes.map((mesh, ib) => {
    // `-` leaves an option out for this body (e.g. --gyration for one body, --mass-matrix for the other)
    const at = (key: string): string | undefined => {
      const v = bodyValues.get(key)?.[ib];
      return v === '-' ? undefined : v;
    };
    const field = (key: string): string => (meshes.length === 1 ? key : `${key}[${ib}]`);
    const massText = at('mass');
    const mass = massText === undefined ? undefined : number(massText, field('mass'));
    if (mass !== undefined && !(mass > 0)) throw bad(`mass must be positive kilograms, got ${mass}.`, field('mass'));
    const cgText = at('cg');
    const cg = cgText === undefined ? undefined : vector3(cgText, field('cg'));
    const massMatrixFile = at('mass-matrix');
    if (massMatrixFile === undefined && (mass === undefined) !== (cg === undefined)) throw bad('give --mass and --cg together (or --mass-matrix).', field(mass === undefined ? 'mass' : 'cg'));
    const gyrationText = at('gyration');
    const gyration = gyrationText === undefined ? undefined : vector3(gyrationText, field('gyration'));
    if (gyration && gyration.some((k) => k < 0)) throw bad('radii of gyration must be non-negative metres.', field('gyration'));
    if (gyration && massMatrixFile !== undefined) throw bad('give --gyration or --mass-matrix, not both.', field('gyration'));
    if (gyration && mass === undefined) throw bad('--gyration needs --mass and --cg.', field('gyration'));
    const rotationText = at('rotation-center');
    return { mesh, rotationCenter: rotationText === undefined ? [0, 0, 0] : vector3(rotationText, field('rotation-center')), mass, cg, gyration, massMatrixFile };
  });
}

/**
 * Parses the arguments after `bem` (`--option value` or `--option=value`; per-body options once per mesh).
 * @throws VesselHydroError `cli.bad-argument` naming the option: unknown or repeated options, a missing value or mesh, periods ≤ 0, bad numbers, --drift without mass matrices
 */
export function parseBemArguments(argv: readonly string[]): BemArguments {
  const { values, bodyValues, flags, positional } = tokenize(argv);
  if (positional.length === 0) throw bad('give at least one mesh file (.gdf, .dat or .stl).', 'mesh');
  const bodies = bodyArguments(positional, bodyValues);
  const required = (key: string): string => {
    const v = values.get(key);
    if (v === undefined) throw bad(`--${key} is required.`, key);
    return v;
  };
  const periods = parseNumberList(required('periods'), 'periods');
  if (periods[0]! <= 0) throw bad(`periods must be positive seconds, got ${periods[0]}.`, 'periods');
  const headingsDeg = parseNumberList(required('headings'), 'headings');
  const out = required('out');
  const depthText = values.get('depth');
  const depth = depthText === undefined || /^inf(inity)?$/i.test(depthText) ? Infinity : number(depthText, 'depth');
  if (!(depth > 0)) throw bad(`depth must be positive metres, got ${depth}.`, 'depth');
  const threadsText = values.get('threads');
  let threads: number | undefined;
  if (threadsText !== undefined) {
    threads = number(threadsText, 'threads');
    if (!Number.isInteger(threads) || threads < 1) throw bad(`threads must be a whole number ≥ 1, got ${threadsText}.`, 'threads');
  }
  const drift = flags.has('drift');
  if (drift && bodies.some((b) => b.gyration === undefined && b.massMatrixFile === undefined)) throw bad('--drift needs every body\'s mass matrix: --mass, --cg and --gyration, or --mass-matrix.', 'drift');
  const rho = values.has('rho') ? number(values.get('rho')!, 'rho') : 1025;
  const g = values.has('g') ? number(values.get('g')!, 'g') : 9.81;
  if (!(rho > 0)) throw bad(`rho must be positive, got ${rho}.`, 'rho');
  if (!(g > 0)) throw bad(`g must be positive, got ${g}.`, 'g');
  return {
    bodies,
    periods,
    headingsDeg,
    out,
    depth,
    threads,
    drift,
    limits: !flags.has('no-limits'),
    externalStiffnessFile: values.get('external-stiffness'),
    externalDampingFile: values.get('external-damping'),
    rho,
    g,
    lid: !flags.has('no-lid'),
    name: values.get('name'),
  };
}

/**
 * Parses a matrix file: `size` rows of `size` numbers (spaces, tabs or commas between them; blank lines and
 * `#` comments skipped) [SI].
 * @throws VesselHydroError `cli.bad-matrix` with the file name and line for a row of the wrong length, a token that is not a finite number, or too few / too many rows
 */
export function parseMatrixText(text: string, fileName: string, size: number): number[][] {
  const rows: number[][] = [];
  const lines = text.split(/\r\n|\n|\r/);
  let lastLine = 0;
  for (let k = 0; k < lines.length; k++) {
    const content = lines[k]!.replace(/#.*$/, '').trim();
    if (content === '') continue;
    const line = k + 1;
    const tokens = content.split(/[\s,]+/).filter((t) => t !== '');
    const row = tokens.map((t) => Number(t.replace(/[dD]/, 'e')));
    const badToken = row.findIndex((v) => !Number.isFinite(v));
    if (badToken >= 0) throw new VesselHydroError('cli.bad-matrix', `"${tokens[badToken]}" is not a finite number.`, { fileName, line });
    if (row.length !== size) throw new VesselHydroError('cli.bad-matrix', `a row of the ${size}×${size} matrix needs ${size} numbers, found ${row.length}.`, { fileName, line });
    if (rows.length === size) throw new VesselHydroError('cli.bad-matrix', `more than ${size} rows; the matrix is ${size}×${size}.`, { fileName, line });
    rows.push(row);
    lastLine = line;
  }
  if (rows.length < size) throw new VesselHydroError('cli.bad-matrix', `${rows.length} rows found, the ${size}×${size} matrix needs ${size}.`, { fileName, line: lastLine });
  return rows;
}

// The split of periods over workers is shared with the hull-to-motions page (src/hydro/databaseParts.ts).
export { splitInterleaved } from '../src/index.js';

/**
 * `node:util` parseArgs of `argv` with `options` and positional arguments; its errors ("Unknown option '--x'",
 * "Option '--out <value>' argument missing") become the command's `bad(message, field)` error naming the option.
 */
export function parseOptions<T extends NonNullable<ParseArgsConfig['options']>>(argv: readonly string[], options: T, bad: (message: string, field: string) => Error): ReturnType<typeof parseArgs<{ args: string[]; options: T; allowPositionals: true }>> {
  try {
    return parseArgs({ args: [...argv], options, allowPositionals: true });
  } catch (e) {
    const option = /'(--[\w-]+)/.exec(e instanceof Error ? e.message : '')?.[1] ?? 'option';
    throw bad(`${/argument missing/.test(String(e)) ? `${option} needs a value` : `unknown option ${option}`}.`, option.replace(/^--/, ''));
  }
}
