/**
 * The FPSO's spread mooring (seed paper Sect. 5.6, Table 2), built with the library's catenary and stiffness
 * functions: four clusters of polyester lines from fairleads on the side shell to anchors on the seabed. The
 * user picks pretension, line length and line count; the anchor radius that gives that pretension is solved here.
 */
import {
  VesselHydroError,
  mooringStiffness,
  solveCatenary,
  type CatenarySolution,
  type MooringLineSpec,
} from 'vessel-hydro';
import {
  CLUSTER_SPREAD_DEG,
  POLYESTER_EA,
  SPREAD_LAYOUT,
  WATER_DEPTH,
  polyesterWeightInWater,
} from './design.js';

/** Parameters of the spread mooring, in GUI units. */
export interface SpreadMooringParams {
  /** Fairlead tension of each line at the reference pose [kN]. */
  pretensionKN: number;
  /** Unstretched length of each line [m]. */
  lineLength: number;
  /** Number of lines, a positive multiple of 4 (one quarter per cluster). */
  lineCount: number;
  /** Water depth [m] (default {@link WATER_DEPTH}). */
  depth?: number;
  /** Water density [kg/m³] and gravity [m/s²] for the line's weight in water. */
  rho?: number;
  g?: number;
}

/** A solved spread mooring: the lines as the library takes them, and what was solved. */
export interface SpreadMooring {
  /** Lines, fairleads in the FPSO body frame, anchors in the earth frame (z = −depth). */
  lines: MooringLineSpec[];
  /** Horizontal fairlead–anchor distance of every line [m] (the same for all: the layout is symmetric). */
  horizontalSpan: number;
  /** Fairlead height above the seabed [m]. */
  verticalSpan: number;
  /** Catenary of one line at the reference pose. */
  reference: CatenarySolution;
  /** Water depth [m]. */
  depth: number;
  /** Line azimuths from +x, counterclockwise [rad], in line order. */
  azimuths: number[];
}

/** Tension at the fairlead √(H² + V²) [N] of a catenary solution. */
export function fairleadTension(solution: CatenarySolution): number {
  return Math.hypot(solution.fairleadHorizontal, solution.fairleadVertical);
}

/**
 * Azimuths [rad] of `lineCount` lines in four clusters around the directions ±θ and 180° ∓ θ
 * (θ = {@link SPREAD_LAYOUT}.clusterAngleDeg), neighbouring lines {@link CLUSTER_SPREAD_DEG} apart, together with
 * the fairlead corner of each line (bow/stern, port/starboard).
 */
export function spreadAzimuths(lineCount: number): { azimuth: number; fairlead: [number, number, number] }[] {
  if (!Number.isInteger(lineCount) || lineCount < 4 || lineCount % 4 !== 0) {
    throw new VesselHydroError('mooring.invalid-input', `spread mooring: lineCount must be a positive multiple of 4 (4 clusters), got ${lineCount}.`, { field: 'lineCount' });
  }
  const perCluster = lineCount / 4;
  const { fairleadX, fairleadY, fairleadZ, clusterAngleDeg } = SPREAD_LAYOUT;
  const clusters: { centreDeg: number; x: number; y: number }[] = [
    { centreDeg: clusterAngleDeg, x: fairleadX, y: fairleadY }, // bow, port
    { centreDeg: 180 - clusterAngleDeg, x: -fairleadX, y: fairleadY }, // stern, port
    { centreDeg: 180 + clusterAngleDeg, x: -fairleadX, y: -fairleadY }, // stern, starboard
    { centreDeg: 360 - clusterAngleDeg, x: fairleadX, y: -fairleadY }, // bow, starboard
  ];
  const out: { azimuth: number; fairlead: [number, number, number] }[] = [];
  for (const c of clusters) {
    for (let k = 0; k < perCluster; k++) {
      const offsetDeg = (k - (perCluster - 1) / 2) * CLUSTER_SPREAD_DEG;
      out.push({ azimuth: ((c.centreDeg + offsetDeg) * Math.PI) / 180, fairlead: [c.x, c.y, fairleadZ] });
    }
  }
  return out;
}

/**
 * Builds the spread mooring: finds by bisection the horizontal span X at which one line (length L, EA, weight w,
 * fairlead height h above the seabed) has fairlead tension equal to the pretension, then places every anchor at
 * X from its fairlead along the line's azimuth. Tension grows monotonically with X (the line lifts off the
 * seabed, then stretches), so the root is unique.
 * @throws VesselHydroError (`mooring.invalid-input`, `mooring.impossible`, the offending parameter as `field`) when no span gives the pretension (line shorter than the depth, pretension below the
 *   weight of the hanging line or above what the line can carry)
 */
export function buildSpreadMooring(params: SpreadMooringParams): SpreadMooring {
  const depth = params.depth ?? WATER_DEPTH;
  const weight = polyesterWeightInWater(params.rho, params.g);
  const pretension = params.pretensionKN * 1e3;
  const length = params.lineLength;
  const layout = spreadAzimuths(params.lineCount);
  const verticalSpan = depth + SPREAD_LAYOUT.fairleadZ;
  if (!(pretension > 0) || !(length > 0)) {
    throw new VesselHydroError('mooring.invalid-input', `spread mooring: pretension (${params.pretensionKN} kN) and line length (${length} m) must be positive.`, {
      field: pretension > 0 ? 'lineLength' : 'pretensionKN',
    });
  }
  if (length <= verticalSpan) {
    throw new VesselHydroError('mooring.impossible', `spread mooring: a ${length} m line cannot reach the seabed ${verticalSpan.toFixed(0)} m below the fairlead; use a line longer than the depth.`, {
      field: 'lineLength',
    });
  }
  const solve = (horizontalSpan: number): CatenarySolution =>
    solveCatenary({ horizontalSpan, verticalSpan, length, ea: POLYESTER_EA, weight });
  // Upper bracket: a straight line stretched to twice the pretension's strain is certainly tighter.
  const stretched = length * (1 + (2 * pretension) / POLYESTER_EA);
  let high = Math.sqrt(stretched * stretched - verticalSpan * verticalSpan);
  let low = Math.max(1e-3 * verticalSpan, length - verticalSpan - 1e-6 * length) * 0.5;
  let lowTension = fairleadTension(solve(low));
  if (lowTension > pretension) {
    throw new VesselHydroError(
      'mooring.impossible',
      `spread mooring: pretension ${params.pretensionKN} kN is below the weight of the hanging line (${(lowTension / 1e3).toFixed(0)} kN at the slackest layout); raise the pretension or shorten the line.`,
      { field: 'pretensionKN' },
    );
  }
  const highTension = fairleadTension(solve(high));
  if (highTension < pretension) {
    high *= 1.5;
    if (fairleadTension(solve(high)) < pretension) {
      throw new VesselHydroError('mooring.impossible', `spread mooring: pretension ${params.pretensionKN} kN cannot be reached with a ${length} m line; lower it.`, { field: 'pretensionKN' });
    }
  }
  for (let iteration = 0; iteration < 200 && high - low > 1e-9 * high; iteration++) {
    const mid = 0.5 * (low + high);
    lowTension = fairleadTension(solve(mid));
    if (lowTension < pretension) low = mid;
    else high = mid;
  }
  const horizontalSpan = 0.5 * (low + high);
  const reference = solve(horizontalSpan);
  const lines: MooringLineSpec[] = layout.map(({ azimuth, fairlead }) => ({
    anchor: [fairlead[0] + horizontalSpan * Math.cos(azimuth), fairlead[1] + horizontalSpan * Math.sin(azimuth), -depth],
    fairlead,
    length,
    ea: POLYESTER_EA,
    weight,
  }));
  return { lines, horizontalSpan, verticalSpan, reference, depth, azimuths: layout.map((l) => l.azimuth) };
}

/** 6×6 linearised restoring of the spread mooring on the FPSO about its reference pose (force = −K·q). */
export function spreadMooringStiffness(mooring: SpreadMooring): number[][] {
  return mooringStiffness(mooring.lines);
}
