/**
 * Command-line arguments of `vessel-hydro bem`: ranges `start:stop:step` or comma lists of numbers, vectors
 * `x,y,z`, and the options of the panel-method run. Pure (no file or process access), so it is tested directly.
 */
import { VesselHydroError } from '../src/index.js';

/** What `vessel-hydro bem …` asks for. Lengths in metres, periods in seconds, headings in degrees as typed. */
export interface BemArguments {
  /** Mesh file (.gdf, .dat Nemoh, .stl). */
  mesh: string;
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
  /** Rotation centre (body origin of the DOFs) [m], earth frame; default (0, 0, 0). */
  rotationCenter: [number, number, number];
  /** Mass [kg] (with `cg`: the weight terms of the restoring, and the RAOs/drift need it). */
  mass: number | undefined;
  /** Centre of gravity [m], earth frame. */
  cg: [number, number, number] | undefined;
  /** Radii of gyration about the centre of gravity (k_xx, k_yy, k_zz) [m], for the mass matrix (drift). */
  gyration: [number, number, number] | undefined;
  /** Compute the far-field mean drift (`.8`); needs mass, cg and gyration. */
  drift: boolean;
  /** Water density [kg/m³]. */
  rho: number;
  /** Gravity [m/s²]. */
  g: number;
  /** Irregular-frequency removal (interior lid); default on. */
  lid: boolean;
  /** Base name of the output files; default the mesh file's name without its extension. */
  name: string | undefined;
}

/** Usage text of the command. */
export const USAGE = `Usage: vessel-hydro bem <mesh.gdf|mesh.dat|mesh.stl> --periods 4:30:1 --headings 0:360:15 --out <folder> [options]

Solves the first-order radiation and diffraction problem of the mesh with the panel method on every core and
writes WAMIT files <name>.1 (added mass, damping), <name>.3 (exciting forces), <name>.hst (restoring),
<name>.8 (mean drift, with --drift) and a copy of the mesh as <name>.gdf.

  --periods a:b:step | p1,p2,…    wave periods [s] (a range includes b when it falls on the step)
  --headings a:b:step | h1,h2,…   wave headings [deg], propagation direction (0 = towards +x)
  --out <folder>                  output folder (created when missing)
  --depth <m>                     water depth [m] (default: infinite)
  --threads <N>                   worker threads (default: every core)
  --rotation-center x,y,z         origin of the rotational DOFs [m] (default 0,0,0)
  --mass <kg> --cg x,y,z          mass and centre of gravity [m]: weight terms in the .hst
  --gyration kxx,kyy,kzz          radii of gyration about the centre of gravity [m] (for --drift)
  --drift                         far-field mean drift forces (.8); needs --mass, --cg, --gyration
  --rho <kg/m³>  --g <m/s²>       water density (1025) and gravity (9.81)
  --no-lid                        no irregular-frequency removal
  --name <base>                   base name of the output files (default: the mesh file's name)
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

const VALUE_OPTIONS = new Set(['periods', 'headings', 'out', 'depth', 'threads', 'rotation-center', 'mass', 'cg', 'gyration', 'rho', 'g', 'name']);
const FLAG_OPTIONS = new Set(['drift', 'no-lid']);

/**
 * Parses the arguments after `bem` (`--option value` or `--option=value`).
 * @throws VesselHydroError `cli.bad-argument` naming the option: unknown options, a missing value or mesh, periods ≤ 0, bad numbers, --drift without mass properties
 */
export function parseBemArguments(argv: readonly string[]): BemArguments {
  const values = new Map<string, string>();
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
    } else if (VALUE_OPTIONS.has(key)) {
      const value = eq >= 0 ? arg.slice(eq + 1) : argv[++i];
      if (value === undefined || (eq < 0 && value.startsWith('--'))) throw bad(`--${key} needs a value.`, key);
      values.set(key, value);
    } else throw bad(`unknown option --${key} (see vessel-hydro bem --help).`, key);
  }
  if (positional.length !== 1) throw bad(positional.length === 0 ? 'give one mesh file (.gdf, .dat or .stl).' : `give one mesh file, got ${positional.length}: ${positional.join(' ')}.`, 'mesh');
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
  const massText = values.get('mass');
  const mass = massText === undefined ? undefined : number(massText, 'mass');
  if (mass !== undefined && !(mass > 0)) throw bad(`mass must be positive kilograms, got ${mass}.`, 'mass');
  const cgText = values.get('cg');
  const cg = cgText === undefined ? undefined : vector3(cgText, 'cg');
  if ((mass === undefined) !== (cg === undefined)) throw bad('give --mass and --cg together.', mass === undefined ? 'mass' : 'cg');
  const gyrationText = values.get('gyration');
  const gyration = gyrationText === undefined ? undefined : vector3(gyrationText, 'gyration');
  if (gyration && gyration.some((k) => k < 0)) throw bad('radii of gyration must be non-negative metres.', 'gyration');
  const drift = flags.has('drift');
  if (drift && (mass === undefined || gyration === undefined)) throw bad('--drift needs the mass properties: --mass, --cg and --gyration.', 'drift');
  const rotationText = values.get('rotation-center');
  const rho = values.has('rho') ? number(values.get('rho')!, 'rho') : 1025;
  const g = values.has('g') ? number(values.get('g')!, 'g') : 9.81;
  if (!(rho > 0)) throw bad(`rho must be positive, got ${rho}.`, 'rho');
  if (!(g > 0)) throw bad(`g must be positive, got ${g}.`, 'g');
  return {
    mesh: positional[0]!,
    periods,
    headingsDeg,
    out,
    depth,
    threads,
    rotationCenter: rotationText === undefined ? [0, 0, 0] : vector3(rotationText, 'rotation-center'),
    mass,
    cg,
    gyration,
    drift,
    rho,
    g,
    lid: !flags.has('no-lid'),
    name: values.get('name'),
  };
}

// The split of periods over workers is shared with the hull-to-motions page (src/hydro/databaseParts.ts).
export { splitInterleaved } from '../src/index.js';
