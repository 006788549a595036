/**
 * Named measurement channels (`name [unit]`, the header cells of `ProcessRecorder.toCSV`) and the unit conversion
 * at the boundary of the twin's readers: a channel's kind (pose DOF, point acceleration, line tension, wave
 * elevation) comes from its name and unit, its values are converted once to SI (m, rad, N, m/s², s) and the inside
 * of the library never sees degrees, millimetres or kilonewtons (CONVENTIONS.md, Units).
 *
 * Channel names (the same as a `Scenario` records):
 * - `<body>.<dof>` with dof one of surge, sway, heave, roll, pitch, yaw: the earth-frame pose of the body origin
 *   (length for surge/sway/heave, angle for roll/pitch/yaw);
 * - `<body>.<point>.ax`, `.ay`, `.az`: acceleration of a named point of the body (earth-frame axes);
 * - any name with a force unit (`line 1 [N]`, `hawser.tension [kN]`): a line or hawser tension;
 * - `wave`, `elevation`, or a name ending in `.elevation` / ` elevation` with a length unit: wave elevation.
 */
import type { Channel } from '../channel.js';
import { DOF_NAMES, type DofName } from '../hydro/dofs.js';

/** Physical quantity of a unit. */
export type UnitQuantity = 'time' | 'length' | 'angle' | 'force' | 'acceleration';

/** Factor to SI of every unit the readers accept, by quantity (a value in the unit × factor = SI value). */
const UNITS: Record<UnitQuantity, Record<string, number>> = {
  time: { s: 1, ms: 1e-3, min: 60 },
  length: { m: 1, cm: 1e-2, mm: 1e-3, ft: 0.3048 },
  angle: { rad: 1, deg: Math.PI / 180, '°': Math.PI / 180, mrad: 1e-3 },
  force: { N: 1, kN: 1e3, MN: 1e6 },
  acceleration: { 'm/s^2': 1, 'm/s²': 1, 'm/s2': 1, 'mm/s^2': 1e-3, 'mm/s²': 1e-3, g: 9.80665 },
};

/** Every accepted unit spelling of `quantity`, for messages. */
export function unitsOf(quantity: UnitQuantity): string[] {
  return Object.keys(UNITS[quantity]);
}

/** The quantity and SI factor of `unit` (exact spelling, case-sensitive: `mN` is not `MN`), or undefined. */
export function unitFactor(unit: string): { quantity: UnitQuantity; factor: number } | undefined {
  for (const quantity of Object.keys(UNITS) as UnitQuantity[]) {
    const factor = UNITS[quantity][unit];
    if (factor !== undefined) return { quantity, factor };
  }
  return undefined;
}

/** Kind of a measurement channel. */
export type ChannelKind = 'pose' | 'acceleration' | 'tension' | 'elevation';

/**
 * One measurement channel as read from a header: a {@link Channel} (name and unit as in the header, e.g.
 * `psv.heave`, `psv.crane tip.az`, `hawser 1`; `deg`) with its kind, SI factor and what it measures.
 */
export interface MeasurementChannel extends Channel {
  /** What the channel measures. */
  kind: ChannelKind;
  /** Factor from the header unit to SI (value in file × factor = SI value). */
  factor: number;
  /** Body name (pose and acceleration channels). */
  body?: string;
  /** DOF of a pose channel. */
  dof?: DofName;
  /** Point name of an acceleration channel. */
  point?: string;
  /** Axis of an acceleration channel (earth frame). */
  axis?: 'x' | 'y' | 'z';
}

/** A header cell split into name and unit. */
export interface HeaderCell {
  /** The channel name, trimmed. */
  name: string;
  /** The unit between the brackets; undefined when the cell has none. */
  unit: string | undefined;
}

/** Splits a header cell `name [unit]` (the form ProcessRecorder.toCSV writes) into name and unit. */
export function splitHeaderCell(cell: string): HeaderCell {
  const match = /^(.*?)\s*\[([^\]]*)\]\s*$/.exec(cell.trim());
  if (!match) return { name: cell.trim(), unit: undefined };
  return { name: match[1]!.trim(), unit: match[2]!.trim() };
}

/** The quantity a pose DOF's unit must have. */
function dofQuantity(dof: DofName): UnitQuantity {
  return DOF_NAMES.indexOf(dof) < 3 ? 'length' : 'angle';
}

/** Why a header cell is not a usable channel (the caller adds file, line and column). */
export class ChannelProblem {
  /** `twin.unknown-unit`, `twin.wrong-unit`, `twin.unknown-channel` or `twin.missing-unit`. */
  readonly code: string;
  /** What is wrong and how to fix it. */
  readonly reason: string;
  /** A problem with `code` and `reason`. */
  constructor(code: string, reason: string) {
    this.code = code;
    this.reason = reason;
  }
}

const ELEVATION_NAME = /^(?:wave|elevation|wave elevation|zeta)$|[. ](?:elevation|zeta)$/i;

/** Describes the channel names the readers accept, for messages. */
export const CHANNEL_FORMS =
  '<body>.<surge|sway|heave|roll|pitch|yaw>, <body>.<point>.<ax|ay|az>, a tension with a force unit (N, kN, MN), or wave / <probe>.elevation';

/**
 * Classifies the header cell `name [unit]` as a measurement channel, or says why it is not one: a unit the
 * readers do not know, a unit of the wrong quantity for the channel (`psv.roll [m]`), or a name that is none of
 * {@link CHANNEL_FORMS}.
 */
export function classifyChannel(name: string, unit: string | undefined): MeasurementChannel | ChannelProblem {
  if (unit === undefined || unit === '') {
    return new ChannelProblem('twin.missing-unit', `channel '${name}' has no unit; write the header cell as '${name} [unit]' (e.g. '${name} [m]').`);
  }
  const known = unitFactor(unit);
  if (!known) {
    return new ChannelProblem('twin.unknown-unit', `channel '${name}' has the unknown unit '${unit}'; use one of ${Object.values(UNITS).flatMap((u) => Object.keys(u)).join(', ')}.`);
  }
  const wrong = (wanted: UnitQuantity, what: string): ChannelProblem =>
    new ChannelProblem('twin.wrong-unit', `channel '${name}' is ${what} but its unit '${unit}' is a${/^[aeiou]/.test(known.quantity) ? 'n' : ''} ${known.quantity}; use one of ${unitsOf(wanted).join(', ')}.`);
  const parts = name.split('.');
  const last = parts[parts.length - 1]!;
  if (parts.length >= 2 && (DOF_NAMES as readonly string[]).includes(last)) {
    const dof = last as DofName;
    const wanted = dofQuantity(dof);
    if (known.quantity !== wanted) return wrong(wanted, `a ${dof} motion`);
    return { name, unit, kind: 'pose', factor: known.factor, body: parts.slice(0, -1).join('.'), dof };
  }
  if (parts.length >= 3 && /^a[xyz]$/.test(last)) {
    if (known.quantity !== 'acceleration') return wrong('acceleration', 'a point acceleration');
    return { name, unit, kind: 'acceleration', factor: known.factor, body: parts[0]!, point: parts.slice(1, -1).join('.'), axis: last[1] as 'x' | 'y' | 'z' };
  }
  if (known.quantity === 'force') return { name, unit, kind: 'tension', factor: known.factor };
  if (ELEVATION_NAME.test(name)) {
    if (known.quantity !== 'length') return wrong('length', 'a wave elevation');
    return { name, unit, kind: 'elevation', factor: known.factor };
  }
  return new ChannelProblem('twin.unknown-channel', `channel '${name} [${unit}]' is not a measurement the twin knows; name it ${CHANNEL_FORMS}.`);
}
