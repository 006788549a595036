/**
 * The offloading case of the seed paper (Sect. 4.6, 5.6–5.8) as this site builds it: the FPSO and the Suezmax
 * of Table 1 (box hulls, BEM data in `data/`), the FPSO's spread mooring from Table 2's polyester line, and the
 * hawsers and fenders that hold the Suezmax alongside. Every number the paper does not give is chosen here,
 * once, with the reason; the pages print these choices.
 *
 * Frames and units follow CONVENTIONS.md: earth frame x forward (both bows point to +x), y to port, z up from
 * the calm surface; SI units; body origins on the waterplane amidships (the BEM reference points).
 */
import { defaultEnvironment } from 'vessel-hydro';

/** Main dimensions of a box hull [m] (seed paper Table 1; the BEM meshes are boxes of these sizes). */
export interface HullDimensions {
  /** Length overall [m]. */
  length: number;
  /** Beam [m]. */
  beam: number;
  /** Depth (keel to deck) [m]. */
  depth: number;
  /** Draft [m]. */
  draft: number;
}

/** FPSO, ballast condition (Table 1). */
export const FPSO_HULL: HullDimensions = { length: 316.5, beam: 56.0, depth: 23.0, draft: 10.0 };
/** Suezmax, loaded condition (Table 1). */
export const SUEZMAX_HULL: HullDimensions = { length: 264.8, beam: 48.0, depth: 18.0, draft: 16.4 };
/** Earth-frame origin of the Suezmax when alongside (the BEM side-by-side case: centre y = −56 m, gap 4 m). */
export const SUEZMAX_ALONGSIDE_ORIGIN: readonly [number, number, number] = [0, -56, 0];

/**
 * Water depth of the mooring [m]. The BEM results are for infinite depth; 1000 m keeps them valid for every
 * period on file: at T = 30 s the deep-water wavelength is g T²/(2π) = 1405 m, so k h ≥ 4.47 and
 * tanh(k h) > 0.9997 (deep water to 0.03 %). Typical of spread-moored FPSOs off Brazil, the paper's setting.
 */
export const WATER_DEPTH = 1000;

/**
 * The polyester line of Table 2. The table is typeset garbled; it reads as the per-diameter² coefficients of a
 * polyester rope (D = nominal diameter in m): mass 0.8 t/m per m² of D² (797.8·D² kg/m) and axial stiffness
 * 1,090,000·D² kN (1.09e9·D² N), the polyester coefficients of NREL's MoorPy/MAP++ property library. We choose
 * D = 0.20 m (a common FPSO polyester size, minimum breaking load about 12 MN).
 */
export const POLYESTER_DIAMETER = 0.2;
/** Axial stiffness EA [N] = 1.09e9 · D² (Table 2). */
export const POLYESTER_EA = 1.09e9 * POLYESTER_DIAMETER ** 2;
/** Mass per metre in air [kg/m] = 797.8 · D² (Table 2, "density 0.8"). */
export const POLYESTER_MASS_PER_METRE = 797.8 * POLYESTER_DIAMETER ** 2;
/** Material density of polyester [kg/m³] (specific gravity 1.38), for the buoyancy of the rope. */
export const POLYESTER_MATERIAL_DENSITY = 1380;

/**
 * Weight in water per metre [N/m] of the polyester line: mass minus displaced water,
 * w = m·g·(1 − ρ_water/ρ_polyester) (Archimedes). About 80.8 N/m for D = 0.20 m.
 */
export function polyesterWeightInWater(rho = defaultEnvironment.rho, g = defaultEnvironment.g): number {
  return POLYESTER_MASS_PER_METRE * g * (1 - rho / POLYESTER_MATERIAL_DENSITY);
}

/**
 * Spread-mooring layout of the FPSO: four clusters (bow port, bow starboard, stern port, stern starboard), lines
 * spread by {@link CLUSTER_SPREAD_DEG} inside a cluster, fairleads on the side shell near bow and stern.
 */
export const SPREAD_LAYOUT = {
  /** Fairlead distance from midship, forward and aft [m] (20 m inside the ends). */
  fairleadX: FPSO_HULL.length / 2 - 20,
  /** Fairlead transverse position [m]: on the side shell. */
  fairleadY: FPSO_HULL.beam / 2,
  /** Fairlead height [m]: 2 m above the keel (z = −8 m). */
  fairleadZ: -(FPSO_HULL.draft - 2),
  /** Direction of the bow-port cluster from +x, counterclockwise [deg]; the others are mirrored. */
  clusterAngleDeg: 45,
};
/** Angle between neighbouring lines of one cluster [deg]. */
export const CLUSTER_SPREAD_DEG = 5;

/** Default mooring parameters (GUI units: kN, m, count). */
export const DEFAULT_MOORING = {
  /** Fairlead tension of every line at the reference pose [kN] (about 12 % of the breaking load). */
  pretensionKN: 1500,
  /** Unstretched line length [m]. */
  lineLength: 2000,
  /** Number of lines, a multiple of 4 (4 clusters). */
  lineCount: 16,
};

/** One linear spring between a point of the FPSO (body 0) and a point of the Suezmax (body 1). */
export interface CouplingSpring {
  /** Name shown in plots, e.g. `fwd breast`. */
  name: string;
  /** `hawser` (pulls, carries a pretension) or `fender` (pushes, carries a precompression). */
  kind: 'hawser' | 'fender';
  /** Point on the FPSO, earth frame at the reference pose [m]. */
  pointFpso: [number, number, number];
  /** Point on the Suezmax, earth frame at the reference pose [m]. */
  pointSuezmax: [number, number, number];
  /** Linearised axial stiffness [N/m]. */
  stiffness: number;
  /** Axial force at the reference pose [N]: hawser tension or fender compression. */
  preload: number;
}

const FPSO_DECK = FPSO_HULL.depth - FPSO_HULL.draft; // 13 m above the waterline
const SUEZ_DECK = SUEZMAX_HULL.depth - SUEZMAX_HULL.draft; // 1.6 m above the waterline
const FPSO_SIDE = -FPSO_HULL.beam / 2; // starboard side shell, y = −28 m
const SUEZ_SIDE = SUEZMAX_ALONGSIDE_ORIGIN[1] + SUEZMAX_HULL.beam / 2; // port side shell, y = −32 m

/**
 * Hawser stiffness [N/m]: a 0.12 m polyester hawser (EA = 1.09e9·0.12² = 15.7 MN, Table 2's coefficient) with
 * 40 m effective length from winch to bitt: EA/L ≈ 0.39 MN/m.
 */
export const HAWSER_STIFFNESS = (1.09e9 * 0.12 ** 2) / 40;
/** Hawser pretension at the reference pose [N] (for the tension plots; the linear stiffness has none). */
export const HAWSER_PRETENSION = 300e3;
/**
 * Linearised fender stiffness [N/m]: a 3.3 m × 6.5 m pneumatic fender gives about 2.5 MN at 60 % deflection
 * (≈ 2 m), 1.25 MN/m. Fenders are precompressed by the hawsers, so in the linear model they act both ways.
 */
export const FENDER_STIFFNESS = 1.25e6;

/** One hawser from the FPSO deck edge (2 m inboard) to Suezmax bitts (6 m inboard) [m, earth frame]. */
function hawser(name: string, xFpso: number, xSuezmax: number): CouplingSpring {
  return {
    name,
    kind: 'hawser',
    pointFpso: [xFpso, FPSO_SIDE + 2, FPSO_DECK],
    pointSuezmax: [xSuezmax, SUEZ_SIDE - 6, SUEZ_DECK],
    stiffness: HAWSER_STIFFNESS,
    preload: HAWSER_PRETENSION,
  };
}

/** Breast lines (nearly transverse) near bow and stern, spring lines running fore and aft from midship. */
const HAWSERS: CouplingSpring[] = [
  hawser('fwd breast', 110, 110),
  hawser('fwd spring', 20, 60),
  hawser('aft spring', -20, -60),
  hawser('aft breast', -110, -110),
];

/** Fender positions along the hull [m]. */
const FENDER_X = [90, 30, -30, -90];

/**
 * Transverse pull of the hawsers' pretension across the gap [N]; the fenders' precompression balances it, so
 * each fender carries an equal share at the reference pose.
 */
function hawserTransversePull(): number {
  let pull = 0;
  for (const h of HAWSERS) {
    const dx = h.pointSuezmax[0] - h.pointFpso[0];
    const dy = h.pointSuezmax[1] - h.pointFpso[1];
    const dz = h.pointSuezmax[2] - h.pointFpso[2];
    pull += (h.preload * Math.abs(dy)) / Math.hypot(dx, dy, dz);
  }
  return pull;
}

/**
 * Hawsers and fenders of the side-by-side case. Fenders sit side shell to side shell at the waterline, across
 * the 4 m gap; their precompression balances the hawsers' transverse pull.
 */
export const COUPLINGS: readonly CouplingSpring[] = [
  ...HAWSERS,
  ...FENDER_X.map((x, i): CouplingSpring => ({
    name: `fender ${i + 1}`,
    kind: 'fender',
    pointFpso: [x, FPSO_SIDE, 0],
    pointSuezmax: [x, SUEZ_SIDE, 0],
    stiffness: FENDER_STIFFNESS,
    preload: hawserTransversePull() / FENDER_X.length,
  })),
];
