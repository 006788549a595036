/**
 * The physical environment shared by every model: water density, gravity and water depth.
 * Never a global: pass one to the functions that need it (CONVENTIONS.md, "Units").
 */

import { VesselHydroError } from '../errors.js';
export interface EnvironmentOptions {
  /** Water density [kg/m³]; default 1025. */
  rho?: number;
  /** Acceleration of gravity [m/s²]; default 9.81. */
  g?: number;
  /** Water depth [m], positive; `Infinity` for deep water (default). The seabed is at z = −depth. */
  depth?: number;
}

/** Immutable environment {rho, g, depth}. */
export class Environment {
  /** Water density [kg/m³]. */
  readonly rho: number;
  /** Acceleration of gravity [m/s²]. */
  readonly g: number;
  /** Water depth [m] (`Infinity` = deep water). */
  readonly depth: number;

  /** Checks and freezes the options (defaults ρ = 1025 kg/m³, g = 9.81 m/s², depth = Infinity); throws VesselHydroError (`environment.invalid-option`) for a non-positive or non-finite rho or g, or a non-positive depth. */
  constructor(options: EnvironmentOptions = {}) {
    const { rho = 1025, g = 9.81, depth = Infinity } = options;
    if (!(rho > 0) || !Number.isFinite(rho)) throw new VesselHydroError('environment.invalid-option', `Environment: rho must be a positive density in kg/m³, got ${rho}`, { field: 'rho' });
    if (!(g > 0) || !Number.isFinite(g)) throw new VesselHydroError('environment.invalid-option', `Environment: g must be a positive acceleration in m/s², got ${g}`, { field: 'g' });
    if (!(depth > 0)) throw new VesselHydroError('environment.invalid-option', `Environment: depth must be positive in m (Infinity for deep water), got ${depth}`, { field: 'depth' });
    this.rho = rho;
    this.g = g;
    this.depth = depth;
  }

  /** Weight density ρg [N/m³]. */
  get specificWeight(): number {
    return this.rho * this.g;
  }
}

/** The default environment: sea water 1025 kg/m³, g = 9.81 m/s², deep water. */
export const defaultEnvironment: Environment = Object.freeze(new Environment()) as Environment;
