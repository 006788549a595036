/**
 * Case logic of the BEM pages (seed paper Sect. 5.6–5.8): which hydrodynamic model a choice of toggles means —
 * one body or two, with or without Cᴱ — and its RAOs, solved by the library's coupled solver (Eq. 5) from the
 * `.1`/`.3`/`.hst` coefficients. Nothing here is pre-baked: every toggle and slider rebuilds Cᴱ and Bᴱ from the
 * mooring and hawser models and solves again.
 */
import { addBlock, addMatrix, criticalDampingMatrix, readWamit, solveRaos, VesselHydroError, zeroMatrix, type HydroDatabase, type RaoTable } from 'vessel-hydro';
import { couplingStiffness } from './couplings.js';
import { COUPLINGS } from './design.js';
import { assembleMassMatrix, parseMassProperties, type MassPropertiesBody, type BemMassProperties } from './massProperties.js';
import { buildSpreadMooring, spreadMooringStiffness, type SpreadMooring, type SpreadMooringParams } from './spreadMooring.js';

/** Texts of one BEM case in `data/NAME/`: WAMIT `.1`, `.3`, `.hst`, the `.4` (for checks), the `.8` drift if any, and the mass JSON. */
export interface BemCaseTexts {
  '1': string;
  '3': string;
  hst: string;
  '4'?: string;
  /** WAMIT `.8` mean drift (far field), when the case has one. */
  '8'?: string;
  json: string;
}

/** A loaded BEM case: coefficients, bodies with their mass matrices. */
export interface BemCase {
  /** Case name (`fpso`, `suezmax`, `side-by-side`, or an uploaded base name). */
  name: string;
  db: HydroDatabase;
  properties: BemMassProperties;
  /** 6N×6N rigid-body mass matrix. */
  mass: number[][];
}

/** Reads a case from its texts (the library's `readWamit`, then the mass JSON). */
export function loadBemCase(name: string, texts: BemCaseTexts): BemCase {
  const properties = parseMassProperties(JSON.parse(texts.json) as unknown, `${name}.json`);
  const read = readWamit({ '1': texts['1'], '3': texts['3'], hst: texts.hst, ...(texts['8'] !== undefined ? { '8': texts['8'] } : {}) }, { baseName: name, rho: properties.rho, g: properties.g });
  if (read.dofCount !== 6 * properties.bodies.length) {
    throw new VesselHydroError(
      'bem.dof-mismatch',
      `${name}: the WAMIT files have ${read.dofCount} DOFs but ${name}.json describes ${properties.bodies.length} bodies (${6 * properties.bodies.length} DOFs).`,
      { fileName: `${name}.json`, field: 'bodies' },
    );
  }
  // The numeric files hold no names or origins: the mass JSON gives them, and every later stage reads db.bodies.
  const db = read.withBodies(properties.bodies.map((b) => ({ name: b.name, origin: b.origin, massMatrix: b.massMatrix })));
  return { name, db, properties, mass: assembleMassMatrix(properties.bodies) };
}

/** Index of the body called `name` in `bemCase`, or −1. */
export function bodyIndex(bemCase: BemCase, name: string): number {
  return bemCase.properties.bodies.findIndex((b) => b.name.toLowerCase() === name.toLowerCase());
}

/** External loads chosen for a model. */
export interface ExternalOptions {
  /** FPSO spread mooring on the FPSO's DOFs (ignored when the case has no FPSO). */
  mooring?: SpreadMooringParams | SpreadMooring | null;
  /** Hawsers and fenders between FPSO and Suezmax (only when both are in the case). */
  hawsers?: boolean;
  /** Viscous roll damping of every body [% of critical]; 0 = potential flow only. */
  rollDampingPercent?: number;
}

/** A hydrodynamic model ready to solve: the case, its external matrices and a description for the page. */
export interface HydroModel {
  bemCase: BemCase;
  /** Cᴱ, 6N×6N [N/m, N, N·m/rad]. */
  externalStiffness: number[][];
  /** Bᴱ, 6N×6N [N·s/m, N·s, N·m·s/rad]. */
  externalDamping: number[][];
  /** The mooring used, if any. */
  mooring: SpreadMooring | null;
  /** True when hawsers and fenders are in Cᴱ. */
  hawsers: boolean;
  /** Plain-words summary, e.g. `FPSO + Suezmax (12 DOF), FPSO moored (16 lines), hawsers + fenders`. */
  description: string;
}

function isSolvedMooring(value: SpreadMooringParams | SpreadMooring): value is SpreadMooring {
  return 'lines' in value;
}

/**
 * Builds Cᴱ and Bᴱ for `bemCase`: mooring stiffness on the FPSO block, the 12×12 hawser/fender matrix when
 * both vessels are present and `hawsers` is on, then viscous roll damping (which depends on the roll
 * stiffness, so it comes last).
 */
export function buildModel(bemCase: BemCase, options: ExternalOptions = {}): HydroModel {
  const n = bemCase.db.dofCount;
  const stiffness = zeroMatrix(n);
  const fpso = bodyIndex(bemCase, 'fpso');
  const suezmax = bodyIndex(bemCase, 'suezmax');
  const parts: string[] = [bemCase.properties.bodies.map((b) => b.name.toUpperCase() === 'FPSO' ? 'FPSO' : capitalise(b.name)).join(' + ') + ` (${n} DOF)`];
  let mooring: SpreadMooring | null = null;
  if (options.mooring && fpso >= 0) {
    mooring = isSolvedMooring(options.mooring) ? options.mooring : buildSpreadMooring(options.mooring);
    addBlock(stiffness, spreadMooringStiffness(mooring), 6 * fpso);
    parts.push(`FPSO moored (${mooring.lines.length} lines)`);
  }
  const hawsers = options.hawsers === true && fpso >= 0 && suezmax >= 0;
  if (hawsers) {
    const origins = bemCase.properties.bodies.map((b) => b.origin);
    addMatrix(stiffness, couplingStiffness(COUPLINGS, origins, fpso, suezmax));
    parts.push('hawsers + fenders');
  }
  const percent = options.rollDampingPercent ?? 0;
  // Roll damping as a fraction of each body's critical roll damping, with the roll stiffness including Cᴱ.
  const percentOfCritical = Array.from({ length: n }, (_, dof) => (dof % 6 === 3 ? percent : 0));
  const damping = percent > 0 ? criticalDampingMatrix(bemCase.db, bemCase.mass, percentOfCritical, stiffness) : zeroMatrix(n);
  if (percent > 0) parts.push(`roll damping ${percent} % of critical`);
  return { bemCase, externalStiffness: stiffness, externalDamping: damping, mooring, hawsers, description: parts.join(', ') };
}

function capitalise(name: string): string {
  return name.charAt(0).toUpperCase() + name.slice(1);
}

/** Solves Eq. 5 for the model with the library's `solveRaos`. */
export function solveModel(model: HydroModel): RaoTable {
  return solveRaos(model.bemCase.db, {
    mass: model.bemCase.mass,
    externalDamping: model.externalDamping,
    externalStiffness: model.externalStiffness,
  });
}

/** The three cases of the offloading pages. */
export interface OffloadingCases {
  fpso: BemCase;
  suezmax: BemCase;
  sideBySide: BemCase;
}

/** The GUI toggles of the side-by-side page (Sect. 5.8). */
export interface OffloadingToggles {
  suezmaxPresent: boolean;
  fpsoMoored: boolean;
  hawsers: boolean;
}

/**
 * Maps the toggles to a model: without the Suezmax, the FPSO-alone BEM case (6 DOF); with it, the side-by-side
 * case (12 DOF, hydrodynamic coupling) — with the spread mooring in Cᴱ when `fpsoMoored`, and the hawsers and
 * fenders when `hawsers` (which needs the Suezmax; it is ignored without it).
 */
export function chooseOffloadingModel(
  cases: OffloadingCases,
  toggles: OffloadingToggles,
  mooring: SpreadMooringParams | SpreadMooring,
  rollDampingPercent = 0,
): HydroModel {
  const bemCase = toggles.suezmaxPresent ? cases.sideBySide : cases.fpso;
  return buildModel(bemCase, {
    mooring: toggles.fpsoMoored ? mooring : null,
    hawsers: toggles.suezmaxPresent && toggles.hawsers,
    rollDampingPercent,
  });
}

/** Bodies of a model in order, with their names and earth-frame origins. */
export function modelBodies(model: HydroModel): MassPropertiesBody[] {
  return model.bemCase.properties.bodies;
}

/**
 * A case from uploaded coefficients: the database and mass matrix of the upload, with the bodies of its mass
 * JSON, or else those of `template` (names and origins: body 0 the FPSO, body 1 the Suezmax) when the DOF
 * count matches.
 * @throws RangeError when neither gives one body per 6 DOFs
 */
export function caseFromUpload(name: string, db: HydroDatabase, mass: number[][], bodies: MassPropertiesBody[] | null, template: BemCase): BemCase {
  const count = db.dofCount / 6;
  const list = bodies ?? (template.properties.bodies.length === count ? template.properties.bodies : null);
  if (list === null || list.length !== count) {
    throw new VesselHydroError('bem.no-bodies', `${name}: ${db.dofCount} DOFs (${count} bodies) but no mass .json naming the bodies; add one (bodies[].name, origin, mass_matrix).`, { field: 'bodies' });
  }
  return { name, db, properties: { bodies: list, rho: template.properties.rho, g: template.properties.g }, mass };
}
