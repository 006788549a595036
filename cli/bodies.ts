/**
 * The bodies of `vessel-hydro bem`: their meshes and mass properties read from the files the arguments name, the
 * solver's body of each, the external matrices, the checks of the floating condition (warnings with what they mean)
 * and the `.4` / `.mmx` outputs when every body has a mass matrix.
 */
import { readFileSync } from 'node:fs';
import { basename, extname } from 'node:path';
import {
  blockDiagonal,
  meshHydrostatics,
  parseGdf,
  parseNemohMesh,
  parseStl,
  rigidBodyMassMatrix,
  solveRaos,
  VesselHydroError,
  writeWamit4,
  writeWamitMmx,
  type BemBody,
  type HydroDatabase,
  type PanelMesh,
  type ReadonlyMatrix,
  type WarningHandler,
} from '../src/index.js';
import { parseMatrixText, type BemArguments, type BodyArguments } from './args.js';

/** A body of the run: its mesh (and the file's bytes, copied to the output), name and mass properties. */
export interface LoadedBody {
  /** The mesh file's name without folder and extension (unique in a run). */
  name: string;
  meshFile: string;
  bytes: Buffer;
  mesh: PanelMesh;
  rotationCenter: [number, number, number];
  mass: number | undefined;
  cg: [number, number, number] | undefined;
  /** 6×6 about the rotation centre, or null without --gyration / --mass-matrix. */
  massMatrix: number[][] | null;
}

/** Reads a file; a missing or unreadable one is a `cli.file` error naming it. */
export function readInput(path: string, what: string): Buffer {
  try {
    return readFileSync(path);
  } catch (e) {
    // Node's message repeats the path ("ENOENT: no such file or directory, open 'x.gdf'"): keep its first part only
    const reason = e instanceof Error ? e.message.replace(/, \w+ '.*'$/, '') : String(e);
    throw new VesselHydroError('cli.file', `cannot read the ${what} (${reason}).`, { fileName: path, cause: e });
  }
}

/**
 * Reads a mesh file by its extension (.gdf, Nemoh .dat, ASCII or binary .stl); errors carry the file name and line,
 * the reader's warnings (e.g. trailing zeros after a .gdf's panels) go to `onWarning`.
 */
export function readMesh(path: string, bytes: Buffer, onWarning?: WarningHandler): PanelMesh {
  const ext = extname(path).toLowerCase();
  const options = { fileName: basename(path), ...(onWarning !== undefined && { onWarning }) };
  if (ext === '.gdf') return parseGdf(bytes.toString('utf8'), options);
  if (ext === '.dat') return parseNemohMesh(bytes.toString('utf8'), options);
  if (ext === '.stl') return parseStl(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength), options);
  throw new VesselHydroError('cli.bad-argument', `unknown mesh type "${ext}"; give a WAMIT .gdf, a Nemoh .dat or an .stl file.`, { field: 'mesh', fileName: options.fileName });
}

/**
 * Mass and centre of gravity of a 6×6 mass matrix about `center` (rigidBodyMassMatrix's layout: M[0][4] = m z,
 * M[0][5] = −m y, M[1][5] = m x relative to the centre).
 */
function massOfMatrix(m: number[][], center: readonly number[]): { mass: number; cg: [number, number, number] } {
  const mass = m[0]![0]!;
  return { mass, cg: [center[0]! + m[1]![5]! / mass, center[1]! - m[0]![5]! / mass, center[2]! + m[0]![4]! / mass] };
}

/** The mass properties of one body from its arguments (a --mass-matrix file fills in --mass and --cg). */
function massProperties(b: BodyArguments): Pick<LoadedBody, 'mass' | 'cg' | 'massMatrix'> {
  const c = b.rotationCenter;
  if (b.massMatrixFile !== undefined) {
    const matrix = parseMatrixText(readInput(b.massMatrixFile, 'mass matrix file').toString('utf8'), b.massMatrixFile, 6);
    if (!(matrix[0]![0]! > 0)) throw new VesselHydroError('cli.bad-matrix', `the mass matrix's M11 (the mass) is ${matrix[0]![0]}; it must be positive kilograms.`, { fileName: b.massMatrixFile, line: 0 });
    const implied = massOfMatrix(matrix, c);
    if (b.mass !== undefined && Math.abs(b.mass - implied.mass) > 1e-6 * implied.mass) throw new VesselHydroError('cli.bad-argument', `--mass ${b.mass} kg differs from the mass matrix's M11 = ${implied.mass} kg; give one of them.`, { field: 'mass', fileName: b.massMatrixFile });
    const cg = b.cg ?? implied.cg;
    return { mass: implied.mass, cg, massMatrix: matrix };
  }
  if (b.mass === undefined || b.cg === undefined) return { mass: undefined, cg: undefined, massMatrix: null };
  const massMatrix = b.gyration ? rigidBodyMassMatrix({ mass: b.mass, cog: [b.cg[0] - c[0], b.cg[1] - c[1], b.cg[2] - c[2]], radiiOfGyration: b.gyration }) : null;
  return { mass: b.mass, cg: b.cg, massMatrix };
}

/** Reads every body's mesh and mass properties. @throws VesselHydroError naming the file (and line) of the first bad input, or two meshes of the same name */
export function loadBodies(args: BemArguments, onWarning?: WarningHandler): LoadedBody[] {
  const names = new Map<string, string>();
  return args.bodies.map((b) => {
    const name = basename(b.mesh, extname(b.mesh));
    const other = names.get(name);
    if (other !== undefined) throw new VesselHydroError('cli.bad-argument', `two meshes are named "${name}" (${other} and ${b.mesh}); body names come from the file names, so rename one.`, { field: 'mesh' });
    names.set(name, b.mesh);
    const bytes = readInput(b.mesh, 'mesh file');
    return { name, meshFile: b.mesh, bytes, mesh: readMesh(b.mesh, bytes, onWarning), rotationCenter: b.rotationCenter, ...massProperties(b) };
  });
}

/** The solver's body: named after the mesh file, mass properties about the rotation centre when given. */
export function bemBodyOf(body: Omit<LoadedBody, 'bytes' | 'meshFile'>): BemBody {
  return {
    mesh: body.mesh,
    rotationCenter: body.rotationCenter,
    name: body.name,
    ...(body.mass !== undefined && body.cg !== undefined && { mass: body.mass, centerOfGravity: body.cg }),
    ...(body.massMatrix && { massMatrix: body.massMatrix }),
  };
}

/** The 6N×6N external stiffness and damping files of the arguments, or null where not given. */
export function externalMatrices(args: BemArguments): { stiffness: number[][] | null; damping: number[][] | null } {
  const n = 6 * args.bodies.length;
  const read = (file: string | undefined, what: string): number[][] | null => (file === undefined ? null : parseMatrixText(readInput(file, what).toString('utf8'), file, n));
  return { stiffness: read(args.externalStiffnessFile, 'external stiffness file'), damping: read(args.externalDampingFile, 'external damping file') };
}

/** Relative difference between a body's mass and ρ∇ of its mesh above which {@link floatingWarnings} warns. */
export const MASS_MISMATCH = 0.02;

/**
 * Warnings about the floating condition, each saying what it means: a body without mass properties, a mass more
 * than {@link MASS_MISMATCH} from ρ∇, a body statically unstable in roll or pitch (C44 or C55 of the run's 6N×6N
 * `restoring` [N·m/rad] plus the external stiffness below zero).
 */
export function floatingWarnings(bodies: readonly LoadedBody[], restoring: ReadonlyMatrix, externalStiffness: ReadonlyMatrix | null, rho: number, g: number): string[] {
  const warnings: string[] = [];
  const c = restoring;
  bodies.forEach((b, ib) => {
    if (b.mass === undefined || b.cg === undefined) {
      warnings.push(`${b.name}: no --mass and --cg, so the .hst holds buoyancy only (no weight terms) and no .4 or .mmx is written; give the mass properties for the RAOs.`);
      return;
    }
    const displaced = rho * meshHydrostatics(b.mesh, { rotationCenter: b.rotationCenter, rho, g }).volume;
    const ratio = b.mass / displaced;
    if (Math.abs(ratio - 1) > MASS_MISMATCH) {
      warnings.push(`${b.name}: the mass ${b.mass.toPrecision(4)} kg is ${(100 * Math.abs(ratio - 1)).toFixed(1)} % ${ratio > 1 ? 'above' : 'below'} ρ∇ = ${displaced.toPrecision(4)} kg of the mesh: the body does not float at this draft (it would ${ratio > 1 ? 'sink deeper' : 'rise'} until weight and buoyancy match) unless mooring or other external forces carry the difference; check --mass and the mesh's draft.`);
    }
    for (const [k, mode, gm] of [[3, 'roll', 'GMt'], [4, 'pitch', 'GMl']] as const) {
      const d = 6 * ib + k;
      const total = c[d]![d]! + (externalStiffness?.[d]?.[d] ?? 0);
      if (total < 0) {
        warnings.push(`${b.name}: statically unstable in ${mode}: C${k + 1}${k + 1} = ${total.toPrecision(4)} N·m/rad < 0 with the external stiffness (${gm} = C/(m g) = ${(total / (b.mass * g)).toFixed(3)} m): the centre of gravity is above the metacentre, so the body would heel over to another equilibrium instead of oscillating, and the ${mode} RAOs in the .4 mean nothing. Check the vertical centre of gravity (--cg) or add the mooring or ballast stiffness (--external-stiffness).`);
      }
    }
  });
  return warnings;
}

/** The `.4` and `.mmx` texts when every body has a mass matrix (RAOs of Eq. 5 with the external matrices), else null. */
export function motionFiles(bodies: readonly LoadedBody[], db: HydroDatabase, external: { stiffness: number[][] | null; damping: number[][] | null }): { '4': string; mmx: string } | null {
  if (bodies.some((b) => b.massMatrix === null)) return null;
  const mass = blockDiagonal(bodies.map((b) => b.massMatrix!));
  const raos = solveRaos(db, { mass, ...(external.stiffness && { externalStiffness: external.stiffness }), ...(external.damping && { externalDamping: external.damping }) });
  return { '4': writeWamit4(raos), mmx: writeWamitMmx({ mass, externalDamping: external.damping, externalStiffness: external.stiffness }, bodies.map((b) => b.name).join(' + ')) };
}
