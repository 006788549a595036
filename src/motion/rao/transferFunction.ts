/**
 * Transfer functions of the irregular-sea responses: callbacks `(omega, heading, dof) => Complex` — complex amplitude
 * per metre of wave amplitude, e^{+iωt}, phase relative to the wave crest at the earth origin (CONVENTIONS.md) — so
 * both `RaoTable.interpolate` and the closed-form model plug in, e.g.
 * `(w, b, dof) => dof === 2 ? jensenMotions(hull, { omega: w, heading: b }).heave : ZERO`.
 */
import type { Complex } from '../../math/complex.js';
import { prepareJensenHull, type JensenHullParams, type JensenOptions } from '../jensen/hull.js';
import { jensenResponseInto } from '../jensen/motions.js';

/** Complex transfer function of DOF `dof` [m/m or rad/m] at ω [rad/s] and wave heading β [rad] relative to the body x axis. */
export type TransferFunction = (omega: number, heading: number, dof: number) => Complex;

/** Anything with RaoTable's `interpolateAllInto` (interleaved re, im of every DOF at ω [rad/s], β [rad]). */
export interface RaoTableLike {
  /** Total DOFs of the table (6 per body). */
  readonly dofCount: number;
  /** Writes ξ(ω, β) of every DOF as interleaved (re, im), length 2·dofCount, into `out` and returns it; ω [rad/s], β [rad]. */
  interpolateAllInto(omega: number, heading: number, out: Float64Array): Float64Array;
}

/**
 * A transfer function from an RAO table (`RaoTable`, imported or solved): the table is interpolated once
 * per (ω, β) for all DOFs and the DOFs are served from that cache, so a 6N-DOF query costs one interpolation.
 */
export function transferFromRaoTable(table: RaoTableLike): TransferFunction {
  const buffer = new Float64Array(2 * table.dofCount);
  let lastOmega = NaN;
  let lastHeading = NaN;
  return (omega, heading, dof) => {
    if (omega !== lastOmega || heading !== lastHeading) {
      table.interpolateAllInto(omega, heading, buffer);
      lastOmega = omega;
      lastHeading = heading;
    }
    return { re: buffer[2 * dof]!, im: buffer[2 * dof + 1]! };
  };
}

/**
 * A 6-DOF transfer function from the closed-form model of Jensen et al. (2004) (`jensenMotions`): heave
 * (DOF 2), roll (3) and pitch (4) at the wave frequency ω and heading β relative to the ship; surge, sway and
 * yaw are zero. The hull is prepared once; one model evaluation serves the three DOFs of an (ω, β).
 */
export function transferFromJensen(hullParams: Readonly<JensenHullParams>, options: JensenOptions = {}): TransferFunction {
  const hull = prepareJensenHull(hullParams, options);
  const buffer = new Float64Array(6);
  let lastOmega = NaN;
  let lastHeading = NaN;
  return (omega, heading, dof) => {
    if (dof < 2 || dof > 4) return { re: 0, im: 0 };
    if (omega !== lastOmega || heading !== lastHeading) {
      jensenResponseInto(hull, omega, heading, buffer, 0);
      lastOmega = omega;
      lastHeading = heading;
    }
    // buffer: heave, pitch, roll (re, im each)
    const at = dof === 2 ? 0 : dof === 4 ? 2 : 4;
    return { re: buffer[at]!, im: buffer[at + 1]! };
  };
}
