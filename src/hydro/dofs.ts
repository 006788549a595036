/**
 * The rigid-body degrees of freedom, defined once for the whole library (STYLE.md rule 9): names, SI units and the
 * mapping between a name with a body number and the 0-based index in a 6N vector or matrix (CONVENTIONS.md: body b,
 * 0-based, owns indices 6b … 6b + 5 in the order surge, sway, heave, roll, pitch, yaw).
 */
import { VesselHydroError } from '../errors.js';

/** The six rigid-body DOFs of one body, in index order. */
export const DOF_NAMES = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'] as const;

/** Name of one rigid-body DOF. */
export type DofName = (typeof DOF_NAMES)[number];

/** SI unit of each DOF's motion: m for the translations, rad for the rotations (same order as {@link DOF_NAMES}). */
export const DOF_UNITS = ['m', 'm', 'm', 'rad', 'rad', 'rad'] as const;

/**
 * A DOF given by its 0-based index in a 6N vector, by name (body 0), or by name and 0-based body
 * (`{ name: 'heave', body: 1 }`).
 */
export type DofKey = number | DofName | { name: DofName; body: number };

/** True when `name` is one of {@link DOF_NAMES}. */
export function isDofName(name: string): name is DofName {
  return (DOF_NAMES as readonly string[]).includes(name);
}

/**
 * 0-based index of DOF `name` of body `body` (0-based) in a 6N vector: 6·body + position of `name` in
 * {@link DOF_NAMES}. E.g. `dofIndex('heave') = 2`, `dofIndex('roll', 1) = 9`.
 * @throws VesselHydroError `dof.unknown-name` for a name that is not a DOF, `dof.invalid-body` for a body that is
 *   not a non-negative integer (or not below `bodyCount` when given)
 */
export function dofIndex(name: DofName, body = 0, bodyCount?: number): number {
  const position = (DOF_NAMES as readonly string[]).indexOf(name);
  if (position < 0) throw new VesselHydroError('dof.unknown-name', `dofIndex: '${String(name)}' is not a DOF; use one of ${DOF_NAMES.join(', ')}.`, { field: 'name' });
  if (!(Number.isInteger(body) && body >= 0) || (bodyCount !== undefined && body >= bodyCount)) {
    const range = bodyCount !== undefined ? `0 … ${bodyCount - 1}` : 'a non-negative integer';
    throw new VesselHydroError('dof.invalid-body', `dofIndex: body must be ${range}, got ${body}.`, { field: 'body' });
  }
  return 6 * body + position;
}

/** Name of the DOF at 0-based index `dof` within its body (`dofName(9) = 'roll'`); see `dofBody`. */
export function dofName(dof: number): DofName {
  if (!(Number.isInteger(dof) && dof >= 0)) throw new VesselHydroError('dof.invalid-index', `dofName: dof must be a non-negative integer, got ${dof}.`, { field: 'dof' });
  return DOF_NAMES[dof % 6]!;
}

/** The 0-based body that owns DOF index `dof` (⌊dof / 6⌋). */
export function dofBody(dof: number): number {
  return Math.floor(dof / 6);
}

/** SI unit of the motion at DOF index `dof`: `m` (translation) or `rad` (rotation). */
export function dofUnit(dof: number): 'm' | 'rad' {
  return DOF_UNITS[DOF_NAMES.indexOf(dofName(dof))]!;
}

/** True for the rotational DOFs (roll, pitch, yaw of any body; 0-based index). */
export function isRotationalDof(dof: number): boolean {
  return dof % 6 >= 3;
}

/**
 * Reads a DOF written as a name with an optional 1-based body number, as files write them (`heave`, `heave2`,
 * `Roll3`, case-insensitive), into its 0-based index; undefined when `text` is no such name.
 */
export function dofFromName(text: string): number | undefined {
  const match = /^([a-z]+)(\d*)$/i.exec(text);
  if (!match) return undefined;
  const name = match[1]!.toLowerCase();
  if (!isDofName(name)) return undefined;
  const body = match[2] ? Number(match[2]) - 1 : 0;
  return body >= 0 ? dofIndex(name, body) : undefined;
}

/**
 * Label of DOF index `dof` in a model of `dofCount` DOFs: the bare name for one body (`heave`), `body <b> <name>`
 * (0-based body) for several, as the response channels are named.
 */
export function dofLabel(dof: number, dofCount: number): string {
  return dofCount > 6 ? `body ${dofBody(dof)} ${dofName(dof)}` : dofName(dof);
}

/** Resolves a {@link DofKey} to a checked 0-based index below `dofCount`; `owner` names the caller in messages. */
export function resolveDof(key: DofKey, dofCount: number, owner = 'dof'): number {
  const index = typeof key === 'number' ? key : typeof key === 'string' ? dofIndex(key, 0, dofCount / 6) : dofIndex(key.name, key.body, dofCount / 6);
  if (!(Number.isInteger(index) && index >= 0 && index < dofCount)) throw new VesselHydroError('hydro.index-out-of-range', `${owner}: dof ${index} outside 0..${dofCount - 1}.`, { field: 'dof' });
  return index;
}
