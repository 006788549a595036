/**
 * Helpers that build common mooring layouts as {@link MooringLineSpec} lists.
 */
import { MooringError } from './errors.js';
import { formatNumber as fmt } from './format.js';
import type { MooringLineSpec } from './line.js';

/** Options of {@link spreadMooring}. Lengths in m, angles in rad. */
export interface SpreadMooringOptions {
  /** Number of lines, evenly spaced in azimuth. */
  lineCount: number;
  /** Horizontal radius of the fairleads from the body origin [m] (ignored when `fairleads` is given). */
  fairleadRadius?: number;
  /** Height of the fairleads in the body frame [m] (default 0, on the waterplane). */
  fairleadZ?: number;
  /** Explicit body-frame fairlead points, one per line; each anchor lies radially outside its fairlead. */
  fairleads?: readonly (readonly number[])[];
  /** Horizontal radius of the anchors from the earth origin [m]. */
  anchorRadius: number;
  /** Water depth [m]: anchors at z = −depth. */
  depth: number;
  /** Azimuth of line 0 [rad], counterclockwise from the body x axis (default 0). */
  azimuthOffset?: number;
  /** Unstretched line length [m]. */
  length: number;
  /** Axial stiffness EA [N]. */
  ea: number;
  /** Weight in water per metre [N/m]. */
  weight: number;
  /** Coulomb seabed friction coefficient (default 0). */
  seabedFriction?: number;
}

/**
 * A spread mooring of `lineCount` identical lines. With `fairleadRadius`, line i leaves the fairlead
 * (r_f cos φᵢ, r_f sin φᵢ, fairleadZ) towards the anchor (r_a cos φᵢ, r_a sin φᵢ, −depth), φᵢ = offset + 2π i/n.
 * With `fairleads`, line i runs radially outwards (from the body origin) through fairlead i to the anchor at
 * horizontal radius `anchorRadius`. Body at the reference pose: body and earth frames coincide.
 */
export function spreadMooring(options: Readonly<SpreadMooringOptions>): MooringLineSpec[] {
  const { lineCount, anchorRadius, depth, length, ea, weight } = options;
  if (!Number.isInteger(lineCount) || lineCount < 1) {
    throw new MooringError('mooring.invalid-input', `spreadMooring lineCount must be a whole number ≥ 1, got ${fmt(lineCount)}.`, { field: 'lineCount' });
  }
  if (!(depth > 0) || !Number.isFinite(depth)) {
    throw new MooringError('mooring.invalid-input', `spreadMooring depth must be a finite water depth > 0 m, got ${fmt(depth)}.`, { field: 'depth' });
  }
  const fairleadZ = options.fairleadZ ?? 0;
  const offset = options.azimuthOffset ?? 0;
  const lines: MooringLineSpec[] = [];
  for (let i = 0; i < lineCount; i++) {
    let fairlead: number[];
    let azimuth: number;
    if (options.fairleads) {
      const f = options.fairleads[i];
      if (!f || f.length !== 3) {
        throw new MooringError('mooring.invalid-input', `spreadMooring fairleads[${i}] must be a body-frame point [x, y, z]; give one per line.`, { field: `fairleads[${i}]` });
      }
      fairlead = [f[0]!, f[1]!, f[2]!];
      azimuth = Math.atan2(f[1]!, f[0]!);
    } else {
      const radius = options.fairleadRadius;
      if (radius === undefined || !(radius >= 0)) {
        throw new MooringError('mooring.invalid-input', 'spreadMooring needs fairleadRadius ≥ 0 m or a list of fairleads.', { field: 'fairleadRadius' });
      }
      azimuth = offset + (2 * Math.PI * i) / lineCount;
      fairlead = [radius * Math.cos(azimuth), radius * Math.sin(azimuth), fairleadZ];
    }
    if (!(anchorRadius > Math.hypot(fairlead[0]!, fairlead[1]!))) {
      throw new MooringError(
        'mooring.impossible',
        `spreadMooring anchorRadius ${fmt(anchorRadius)} m must exceed the fairlead radius ${fmt(Math.hypot(fairlead[0]!, fairlead[1]!))} m of line ${i}.`,
        { field: 'anchorRadius' },
      );
    }
    lines.push({
      anchor: [anchorRadius * Math.cos(azimuth), anchorRadius * Math.sin(azimuth), -depth],
      fairlead,
      length,
      ea,
      weight,
      seabedFriction: options.seabedFriction ?? 0,
    });
  }
  return lines;
}
