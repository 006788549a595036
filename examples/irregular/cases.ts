/**
 * The cases of the irregular-sea page: one vessel with closed-form motions (Jensen et al. 2004), the FPSO and
 * the FPSO with a Suezmax alongside from BEM RAOs (WAMIT `.4`). Each case gives its bodies, its transfer
 * function, the data the operability worker rebuilds it from, the crane point and (side-by-side) the hawser.
 */
import { VesselHydroError, parseWamit4, raoTableFromWamit4, transferFromJensen, transferFromRaoTable, type JensenHullParams, type TransferFunction } from 'vessel-hydro';
import type { HullSpecName } from '../imported/specHulls.js';
import type { HawserCriterion, OperabilitySource } from './operability.worker.js';

/** The case names, as the `caseName` parameter offers them. */
export const CASE_NAMES = ['single vessel (closed form)', 'FPSO (BEM)', 'side-by-side (BEM)'] as const;
/** One of {@link CASE_NAMES}. */
export type CaseName = (typeof CASE_NAMES)[number];

/**
 * A body drawn: position of its origin in the earth frame [m], its main dimensions [m], and the ship spec of
 * `specs/` it is drawn from (BEM bodies; a box without one).
 */
export interface CaseBody {
  name: string;
  spec?: HullSpecName;
  x: number;
  y: number;
  length: number;
  beam: number;
  depth: number;
  draft: number;
}

/** One case: bodies to draw, the transfer function and what the worker needs to rebuild it. */
export interface IrregularCase {
  name: CaseName;
  bodies: CaseBody[];
  /** 6 per body. */
  dofCount: number;
  transfer: TransferFunction;
  source: OperabilitySource;
  /** Wave headings the data cover [deg] (side-by-side: 150–210 only). */
  headingsDeg: number[];
  /** Crane tip on body 0, relative to its origin [m]. */
  cranePoint: [number, number, number];
  hawser?: HawserCriterion;
  /** Side of the square ocean drawn [m]. */
  oceanSize: number;
  /** Camera position for the case [m]; it looks at the bodies' middle. */
  camera: [number, number, number];
}

const PSV: JensenHullParams = { length: 80, beam: 18, draft: 6, blockCoefficient: 0.7, waterplaneCoefficient: 0.85, gmt: 1.5 };
const EVERY_15 = Array.from({ length: 24 }, (_, i) => i * 15);
const FPSO: CaseBody = { name: 'vessel', spec: 'fpso', x: 0, y: 0, length: 316.5, beam: 56, depth: 23, draft: 10 };

/** The BEM transfer function of a WAMIT `.4` text, with the source the worker parses again. */
function fromWamit4(text4: string, fileName: string): Pick<IrregularCase, 'transfer' | 'source'> {
  const table = raoTableFromWamit4(parseWamit4(text4, { fileName }));
  return { transfer: transferFromRaoTable(table), source: { kind: 'bem', text4, fileName } };
}

async function load(name: CaseName): Promise<IrregularCase> {
  if (name === 'single vessel (closed form)') {
    return {
      name,
      bodies: [{ name: 'vessel', x: 0, y: 0, length: PSV.length, beam: PSV.beam, depth: 9, draft: PSV.draft }],
      dofCount: 6,
      transfer: transferFromJensen(PSV),
      source: { kind: 'jensen', hull: PSV },
      headingsDeg: EVERY_15,
      cranePoint: [25, -7, 12],
      oceanSize: 400,
      camera: [-120, -140, 60],
    };
  }
  if (name === 'FPSO (BEM)') {
    const text4 = (await import('../../data/fpso/fpso.4?raw')).default;
    return { name, bodies: [FPSO], dofCount: 6, ...fromWamit4(text4, 'fpso.4'), headingsDeg: EVERY_15, cranePoint: [120, 22, 30], oceanSize: 900, camera: [-420, -330, 160] };
  }
  const text4 = (await import('../../data/side-by-side/side-by-side.4?raw')).default;
  return {
    name,
    bodies: [FPSO, { name: 'suezmax', spec: 'suezmax', x: 0, y: -56, length: 264.8, beam: 48, depth: 18, draft: 16.4 }],
    dofCount: 12,
    ...fromWamit4(text4, 'side-by-side.4'),
    headingsDeg: [150, 165, 180, 195, 210],
    cranePoint: [120, 22, 30],
    // Bow hawser: FPSO side (y = −28) to the Suezmax's port bow (y = −56 + 24), 10 m apart along x.
    hawser: { a: [100, -28, 4], b: [90, 24, 4], stiffness: 1.2e6, pretension: 3e5, breakingLoad: 3e6, safetyFactor: 1.67 },
    oceanSize: 900,
    camera: [-420, -380, 170],
  };
}

const loaded = new Map<string, Promise<IrregularCase>>();

/**
 * The case called `name` (one of {@link CASE_NAMES}), loaded and parsed once: the same name gives the same
 * object, so a page can tell a new case from a new sea by identity. A failed load is not kept.
 */
export function loadCase(name: string): Promise<IrregularCase> {
  let c = loaded.get(name);
  if (!c) {
    if (!(CASE_NAMES as readonly string[]).includes(name)) return Promise.reject(new VesselHydroError('page.unknown-case', `unknown case "${name}"; known: ${CASE_NAMES.join(', ')}`, { field: 'caseName' }));
    c = load(name as CaseName);
    c.catch(() => loaded.delete(name));
    loaded.set(name, c);
  }
  return c;
}
