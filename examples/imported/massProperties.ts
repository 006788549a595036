/**
 * Reader of the mass-properties JSON that accompanies each BEM case in `data/` (`NAME.json`, written with the Capytaine
 * run that produced the WAMIT files): per body its name, main dimensions, body origin in the earth frame and the
 * 6×6 rigid-body mass matrix about that origin. Validated once; a bad field raises a `VesselHydroError` (`mass-properties.invalid`)
 * with its JSON path.
 */
import { blockDiagonal, defaultEnvironment, VesselHydroError } from 'vessel-hydro';

/** One body of a BEM case's mass-properties file (not the library's `BemBody`, the solver input). */
export interface MassPropertiesBody {
  /** Body name, e.g. `fpso`. */
  name: string;
  /** Length, beam, draft [m]. */
  length: number;
  beam: number;
  draft: number;
  /** Mass [kg]. */
  mass: number;
  /** Body origin in the earth frame [m] (on the waterplane; motions are about it). */
  origin: [number, number, number];
  /** 6×6 rigid-body mass matrix about the origin [kg, kg·m, kg·m²]. */
  massMatrix: number[][];
}

/** The bodies of a BEM case and the fluid it was computed for. */
export interface BemMassProperties {
  bodies: MassPropertiesBody[];
  /** Water density [kg/m³] of the BEM run. */
  rho: number;
  /** Gravity [m/s²] of the BEM run. */
  g: number;
}

/**
 * The error for a mass-properties file that cannot be used: a `VesselHydroError` with code
 * `mass-properties.invalid`, `field` the JSON path of the first bad field and `fileName` the file.
 */
function invalid(fileName: string, path: string, reason: string): VesselHydroError {
  return new VesselHydroError('mass-properties.invalid', `${fileName}: ${path}: ${reason}`, { field: path, fileName });
}

function finite(value: unknown, fileName: string, path: string): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw invalid(fileName, path, `expected a finite number, found ${JSON.stringify(value)}.`);
  }
  return value;
}

/**
 * Validates a parsed mass-properties JSON value.
 * @param json the result of `JSON.parse` of the file
 * @param fileName shown in error messages
 * @throws VesselHydroError (`mass-properties.invalid`) naming the JSON path (e.g. `bodies[1].mass_matrix[3][3]`) and the fix
 */
export function parseMassProperties(json: unknown, fileName = 'mass properties JSON'): BemMassProperties {
  if (typeof json !== 'object' || json === null) throw invalid(fileName, '$', 'expected a JSON object with a "bodies" array.');
  const root = json as Record<string, unknown>;
  const rho = root.rho === undefined ? defaultEnvironment.rho : finite(root.rho, fileName, 'rho');
  const g = root.g === undefined ? defaultEnvironment.g : finite(root.g, fileName, 'g');
  if (!Array.isArray(root.bodies) || root.bodies.length === 0) {
    throw invalid(fileName, 'bodies', 'expected a non-empty array of bodies, each with name, origin and mass_matrix (6×6).');
  }
  const bodies = root.bodies.map((raw: unknown, b: number): MassPropertiesBody => {
    const at = `bodies[${b}]`;
    if (typeof raw !== 'object' || raw === null) throw invalid(fileName, at, 'expected an object.');
    const body = raw as Record<string, unknown>;
    const origin = body.origin === undefined ? [0, 0, 0] : body.origin;
    if (!Array.isArray(origin) || origin.length !== 3) throw invalid(fileName, `${at}.origin`, 'expected [x, y, z] in m.');
    const matrix = body.mass_matrix;
    if (!Array.isArray(matrix) || matrix.length !== 6) throw invalid(fileName, `${at}.mass_matrix`, 'expected a 6×6 array (kg, kg·m, kg·m²) about the body origin.');
    const massMatrix = matrix.map((row: unknown, i: number) => {
      if (!Array.isArray(row) || row.length !== 6) throw invalid(fileName, `${at}.mass_matrix[${i}]`, 'expected a row of 6 numbers.');
      return row.map((v: unknown, j: number) => finite(v, fileName, `${at}.mass_matrix[${i}][${j}]`));
    });
    for (let i = 0; i < 6; i++) {
      if (!(massMatrix[i]![i]! > 0)) throw invalid(fileName, `${at}.mass_matrix[${i}][${i}]`, 'a diagonal mass or inertia term must be positive.');
    }
    const num = (key: string): number => (body[key] === undefined ? Number.NaN : finite(body[key], fileName, `${at}.${key}`));
    return {
      name: typeof body.name === 'string' ? body.name : `body ${b + 1}`,
      length: num('length'),
      beam: num('beam'),
      draft: num('draft'),
      mass: massMatrix[0]![0]!,
      origin: [finite(origin[0], fileName, `${at}.origin[0]`), finite(origin[1], fileName, `${at}.origin[1]`), finite(origin[2], fileName, `${at}.origin[2]`)],
      massMatrix,
    };
  });
  return { bodies, rho, g };
}

/** Block-diagonal 6N×6N mass matrix of `bodies` in DOF order (body n owns DOFs 6n..6n+5). */
export function assembleMassMatrix(bodies: readonly MassPropertiesBody[]): number[][] {
  return blockDiagonal(bodies.map((body) => body.massMatrix));
}
