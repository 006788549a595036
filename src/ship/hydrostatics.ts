import { VesselHydroError } from '../errors.js';
import { defaultEnvironment, type Environment } from '../environment/environment.js';
import type { Hull } from './Hull.js';

/**
 * Upright hydrostatics of a hull at one draft. Lengths in m, areas in m², volume in m³, displacement in kg.
 * Longitudinal positions in the spec frame (x from the aft end), vertical ones from the baseline.
 */
export interface Hydrostatics {
  /** Submerged volume ∇ [m³]. */
  volume: number;
  /** Displacement mass ρ∇ [kg]. */
  displacement: number;
  /** Waterplane area A_wp [m²]. */
  waterplaneArea: number;
  /** Length and breadth of the waterplane [m]. */
  lwl: number;
  /** Waterline breadth BWL = twice the largest half-breadth at the waterline [m]. */
  bwl: number;
  /** Centre of buoyancy [m]: x from the aft end, y from the centreline (positive to port), z above the baseline. */
  lcb: number;
  /** Transverse centre of buoyancy [m from the centreline, positive to port]; 0 upright (symmetric hull). */
  tcb: number;
  /** Vertical centre of buoyancy KB [m above the baseline]. */
  kb: number;
  /** Transverse and longitudinal metacentric radii BM = I / ∇ [m] (I about the waterplane's centroidal axes). */
  bmt: number;
  /** Longitudinal metacentric radius BM_L = I_L / ∇ [m]. */
  bml: number;
  /** Centre of flotation (waterplane centroid) [m from the aft end]. */
  lcf: number;
  /** Block ∇/(LWL·BWL·T), prismatic ∇/(A_M·LWL), midship-section A_M/(BWL·T), waterplane A_wp/(LWL·BWL) coefficients. */
  cb: number;
  /** Prismatic coefficient C_p = ∇/(A_M·LWL) [-], A_M the largest section area. */
  cp: number;
  /** Midship-section coefficient C_m = A_M/(BWL·T) [-]. */
  cm: number;
  /** Waterplane area coefficient C_wp = A_wp/(LWL·BWL) [-]. */
  cwp: number;
  /** Wetted surface: sides, flat bottom and immersed end sections (transom) [m²]. */
  wettedArea: number;
}

/** Why a hydrostatic question has no answer. */
export type HydrostaticsErrorCode = 'bad-draft' | 'bad-mass' | 'sinks' | 'above-table';

/** A draft or mass outside what the hull can answer; `kind` says which case, `code` is `hydrostatics.<kind>`. */
export class HydrostaticsError extends VesselHydroError {
  /** Which case: `bad-draft`, `bad-mass`, `sinks` or `above-table`. */
  readonly kind: HydrostaticsErrorCode;
  /** Stable code `hydrostatics.bad-draft`, `hydrostatics.bad-mass`, `hydrostatics.sinks` or `hydrostatics.above-table`. */
  declare readonly code: `hydrostatics.${HydrostaticsErrorCode}`;

  /** Creates the error for case `kind` with its message; `field` is `draft` or `mass`. */
  constructor(kind: HydrostaticsErrorCode, message: string) {
    super(`hydrostatics.${kind}`, message, { field: kind === 'bad-draft' || kind === 'above-table' ? 'draft' : 'mass' });
    this.name = 'HydrostaticsError';
    this.kind = kind;
  }
}

function checkDraft(hull: Hull, draft: number): void {
  if (!Number.isFinite(draft)) throw new HydrostaticsError('bad-draft', `Draft must be a finite number of metres, got ${draft}.`);
  if (draft <= hull.bottomZ) {
    throw new HydrostaticsError(
      'bad-draft',
      `Draft ${draft} m is at or below the lowest waterline of the offsets table (${hull.bottomZ} m): nothing is submerged. Give a draft above it.`,
    );
  }
  if (draft > hull.topZ * (1 + 1e-12)) {
    throw new HydrostaticsError(
      'above-table',
      `Draft ${draft} m is above the highest waterline of the offsets table (${hull.topZ} m): the hull is unknown there. Extend the table upwards.`,
    );
  }
}

/**
 * Upright hydrostatics at a draft [m above the baseline], integrated from the offsets table (see `Hull` for the
 * surface model and the meaning of nulls). Throws `HydrostaticsError` for a draft at or below the keel or above the
 * table. Definitions: Biran & López-Pulido, Ship Hydrostatics and Stability (2014), ch. 2–4.
 * @param env water density for the displacement (default 1025 kg/m³).
 */
export function hullHydrostatics(hull: Hull, draft: number, env: Environment = defaultEnvironment): Hydrostatics {
  checkDraft(hull, draft);
  const sub = hull.submergedBelow(draft, { volume: 0, xc: 0, zc: 0, side: 0 });
  const wp = hull.waterplane(draft);
  const lwl = wp.area > 0 ? wp.maxX - wp.minX : 0;
  const bwl = 2 * wp.maxHalfBreadth;
  let sectionMax = 0;
  const nSt = hull.stationCount;
  for (let j = 0; j < nSt; j++) sectionMax = Math.max(sectionMax, hull.sectionAreaAtStation(j, draft));
  const bottom = hull.waterplane(hull.bottomZ).area;
  const ends = hull.sectionAreaAtStation(0, draft) + hull.sectionAreaAtStation(nSt - 1, draft);
  const volume = sub.volume;
  return {
    volume,
    displacement: env.rho * volume,
    waterplaneArea: wp.area,
    lwl,
    bwl,
    lcb: sub.xc,
    tcb: 0,
    kb: sub.zc,
    bmt: wp.ixx / volume,
    bml: wp.iyy / volume,
    lcf: wp.xc,
    cb: volume / (lwl * bwl * draft),
    cp: volume / (sectionMax * lwl),
    cm: sectionMax / (bwl * draft),
    cwp: wp.area / (lwl * bwl),
    wettedArea: sub.side + bottom + ends,
  };
}

/** Submerged volume [m³] at a draft [m]; 0 at or below the keel. Cheap: O(stations). */
export function submergedVolume(hull: Hull, draft: number): number {
  if (!(draft > hull.bottomZ)) return 0;
  return hull.submergedBelow(Math.min(draft, hull.topZ), { volume: 0, xc: 0, zc: 0, side: 0 }).volume;
}

/**
 * Equilibrium (upright) draft [m] at which the hull displaces `mass` [kg] in water of density `env.rho`.
 *
 * Bracketed and exact for the bilinear surface: the waterplane area is linear in z between two waterlines, so the
 * volume is quadratic there; the interval holding the target volume is found from the cumulative volumes, then the
 * quadratic is solved in closed form. The search is limited to the depth (deck edge at the waterline). Throws
 * `HydrostaticsError` when the mass is not positive (`bad-mass`), when the ship sinks — it needs more volume than the
 * hull has up to its depth (`sinks`) — or when its waterline would lie above the table's highest waterline where
 * that is below the depth (`above-table`: it floats out of the table).
 */
export function draftAtMass(hull: Hull, mass: number, env: Environment = defaultEnvironment): number {
  if (!(mass > 0) || !Number.isFinite(mass)) {
    throw new HydrostaticsError('bad-mass', `Mass must be a positive number of kg, got ${mass}.`);
  }
  const target = mass / env.rho;
  const limit = Math.min(hull.depth, hull.topZ);
  const vLimit = submergedVolume(hull, limit);
  if (target > vLimit) {
    if (hull.topZ < hull.depth) {
      throw new HydrostaticsError(
        'above-table',
        `A mass of ${mass.toExponential(4)} kg needs ${target.toFixed(2)} m³ of displacement, but the hull holds only ${vLimit.toFixed(2)} m³ up to the offsets table's highest waterline (${hull.topZ} m, below the depth ${hull.depth} m): it floats out of the table. Extend the table to the deck.`,
      );
    }
    throw new HydrostaticsError(
      'sinks',
      `A mass of ${mass.toExponential(4)} kg needs ${target.toFixed(2)} m³ of displacement, but the hull displaces only ${vLimit.toFixed(2)} m³ with its deck edge at the waterline (depth ${hull.depth} m): the ship sinks. Reduce the mass or enlarge the hull.`,
    );
  }
  // Find the waterline interval [z_i, z_{i+1}] holding the target volume.
  const zs = hull.waterlineZ;
  let i = 0;
  while (i < hull.waterlineCount - 2 && zs[i + 1]! < limit && submergedVolume(hull, zs[i + 1]!) < target) i++;
  const z0 = zs[i]!;
  const z1 = Math.min(zs[i + 1]!, limit);
  const v0 = submergedVolume(hull, z0);
  const h = z1 - z0;
  if (!(h > 0)) return z0; // zero-height interval (repeated waterline at the limit): the volume is reached at z0
  // The area is linear in z inside the open interval; evaluate it at the start and the middle, not at z1, where a
  // repeated waterline (a step, as in Vessel.js barges) would give the area above the step.
  const a0 = hull.waterplane(z0).area;
  const a1 = 2 * hull.waterplane(z0 + 0.5 * h).area - a0;
  // V(z0 + s) = v0 + a0 s + (a1 − a0) s² / (2h); solve for s in [0, h].
  const dv = target - v0;
  const c2 = (a1 - a0) / (2 * h);
  let s: number;
  if (Math.abs(c2) * h < 1e-12 * Math.max(a0, 1e-300)) s = dv / a0;
  else {
    const disc = Math.max(0, a0 * a0 + 4 * c2 * dv);
    s = (2 * dv) / (a0 + Math.sqrt(disc));
  }
  let draft = z0 + Math.min(Math.max(s, 0), h);
  // One Newton polish against the full integration (guards rounding in the cumulative sums).
  const area = hull.waterplane(draft).area;
  if (area > 0) draft = Math.min(Math.max(draft - (submergedVolume(hull, draft) - target) / area, z0), z1);
  return draft;
}
