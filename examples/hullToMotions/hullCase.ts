/**
 * The case of the hull-to-motions page: where the hull comes from (a bundled spec of specs/, an uploaded Vessel.js
 * spec, or an uploaded WAMIT .gdf), its panel mesh at the chosen draft and panel size (`meshFromHull`), the body the
 * solver gets (freely floating: mass ρ∇ of the mesh, centre of gravity above the centre of buoyancy at the spec's
 * KG, radii of gyration of the spec's weight model), and the closed form of the same ship at the same draft.
 */
import bargeText from '../../specs/barge.json?raw';
import fpsoText from '../../specs/fpso.json?raw';
import psvText from '../../specs/psv.json?raw';
import suezmaxText from '../../specs/suezmax.json?raw';
import {
  hullHydrostatics,
  jensenParamsFromFloatingCondition,
  meshFromHull,
  meshHydrostatics,
  parseGdf,
  parseShipSpec,
  rigidBodyMassMatrix,
  Ship,
  transferFromJensen,
  VesselHydroError,
  type PanelMesh,
  type TransferFunction,
} from 'vessel-hydro';
import type { BodyRequest } from './protocol.js';
import { formatNumber } from '../shared/format.js';

/** Ship specs bundled with the page (specs/*.json). */
export const SPEC_NAMES = ['psv', 'barge', 'fpso', 'suezmax'] as const;
const SPEC_TEXTS: Record<(typeof SPEC_NAMES)[number], string> = { psv: psvText, barge: bargeText, fpso: fpsoText, suezmax: suezmaxText };

/** Water density [kg/m³] of the page (the solver's default). */
const RHO = 1025;

/** Where a hull comes from. */
export type HullSource =
  | { kind: 'spec'; name: string; ship: Ship; designDraft: number; kg: number; radii: [number, number, number] }
  | { kind: 'gdf'; name: string; mesh: PanelMesh };

/** A ship spec as a source: its design draft, KG and radii of gyration (from its weight model). */
function specSource(text: string, fileName: string): HullSource {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    throw new VesselHydroError('spec.invalid-json', `${fileName}: not valid JSON (${e instanceof Error ? e.message : String(e)}).`, { fileName, cause: e });
  }
  const ship = new Ship(parseShipSpec(json, { fileName }), { fileName });
  const fc = ship.floatingCondition();
  const mp = ship.massProperties();
  const k = (i: number): number => Math.sqrt(i / mp.mass);
  return { kind: 'spec', name: fileName.replace(/\.json$/i, ''), ship, designDraft: fc.draft, kg: fc.kg, radii: [k(mp.inertia.ixx), k(mp.inertia.iyy), k(mp.inertia.izz)] };
}

/** One of the bundled specs. */
export function bundledSource(name: string): HullSource {
  const text = SPEC_TEXTS[name as (typeof SPEC_NAMES)[number]];
  if (text === undefined) throw new VesselHydroError('page.unknown-hull', `No bundled hull "${name}"; choose one of ${SPEC_NAMES.join(', ')}.`, { field: 'hull' });
  return specSource(text, `${name}.json`);
}

/**
 * An uploaded file: a Vessel.js spec (.json) or a WAMIT low-order mesh (.gdf), fully checked.
 * @throws the reader's error (file, line or JSON path) for a bad file
 */
export function parseUpload(text: string, fileName: string): HullSource {
  if (/\.gdf$/i.test(fileName)) return { kind: 'gdf', name: fileName.replace(/\.gdf$/i, ''), mesh: parseGdf(text, { fileName }) };
  return specSource(text, fileName);
}

/** A meshed case ready to solve. */
export interface HullCase {
  /** Base name of downloaded files. */
  baseName: string;
  mesh: PanelMesh;
  /** Lines describing the mesh and the body. */
  summary: string[];
  /** Centre of the mesh's bounding box [m] and its largest extent [m] (for the camera). */
  center: [number, number, number];
  size: number;
  /** The solver's body (fresh copies of the arrays, which the worker message transfers). */
  bodyRequest(): BodyRequest;
  /** The 6×6 (6N×6N) rigid-body mass matrix about the rotation centre [kg, kg·m, kg·m²]. */
  massMatrixFor(dofCount: number): number[][];
  /** Closed-form transfer function of the same ship at the same draft, for a roll damping [% critical]; null for a .gdf. */
  jensen: ((rollDampingPercent: number) => TransferFunction) | null;
}

function bounds(mesh: PanelMesh): { center: [number, number, number]; size: number } {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < mesh.vertexCount; v++) {
    for (let i = 0; i < 3; i++) {
      const x = mesh.vertices[3 * v + i]!;
      lo[i] = Math.min(lo[i]!, x);
      hi[i] = Math.max(hi[i]!, x);
    }
  }
  return { center: [0.5 * (lo[0]! + hi[0]!), 0.5 * (lo[1]! + hi[1]!), 0.5 * (lo[2]! + hi[2]!)], size: Math.max(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!) };
}

/** Default panel size [m]: L / 20 (a few hundred panels, a solve of seconds). */
function autoPanelSize(ship: Ship): number {
  const loa = ship.structure.hull.toSpec().attributes.LOA;
  return Math.max(0.2, Math.round((loa / 20) * 10) / 10);
}

/**
 * Meshes `source` at `draftInput` [m] (0: the design draft) with panels of about `panelSizeInput` [m] (0: auto) and
 * builds the body: freely floating, m = ρ∇ of the mesh, centre of gravity at (x_B, y_B, KG − T), rotation centre
 * (x_B, y_B, 0) on the waterplane; for a .gdf, the centre of gravity is put at (x_B, y_B, 0) and the radii of
 * gyration at 0.35 B, 0.25 L, 0.25 L (the file carries no mass properties).
 * @throws the mesher's error for a draft or panel size it cannot mesh
 */
export function buildCase(source: HullSource, draftInput: number, panelSizeInput: number): HullCase {
  let mesh: PanelMesh;
  let kg = 0;
  let draft = 0;
  let radii: [number, number, number];
  let jensen: HullCase['jensen'] = null;
  const summary: string[] = [];
  if (source.kind === 'spec') {
    draft = draftInput > 0 ? draftInput : source.designDraft;
    const panelSize = panelSizeInput > 0 ? panelSizeInput : autoPanelSize(source.ship);
    mesh = meshFromHull(source.ship, { draft, panelSize });
    kg = source.kg;
    radii = source.radii;
    const hs = hullHydrostatics(source.ship.structure.hull, draft);
    const gmt = hs.kb + hs.bmt - kg;
    const fc = { lwl: hs.lwl, bwl: hs.bwl, draft, cb: hs.cb, cwp: hs.cwp, gmt };
    jensen = gmt > 0 ? (percent) => transferFromJensen(jensenParamsFromFloatingCondition(fc, { criticalDampingPercent: percent })) : null;
    summary.push(`${source.name}: draft ${draft.toFixed(2)} m${draftInput > 0 ? '' : ' (design)'}, panel size ${panelSize.toFixed(1)} m${panelSizeInput > 0 ? '' : ' (auto)'}`);
    summary.push(`KG ${kg.toFixed(2)} m, GMt ${gmt.toFixed(2)} m (offsets)${gmt > 0 ? '' : ': unstable, no closed form'}`);
  } else {
    mesh = source.mesh;
    const b = bounds(mesh);
    const extent = [0, 1].map((i) => {
      let lo = Infinity;
      let hi = -Infinity;
      for (let v = 0; v < mesh.vertexCount; v++) {
        lo = Math.min(lo, mesh.vertices[3 * v + i]!);
        hi = Math.max(hi, mesh.vertices[3 * v + i]!);
      }
      return hi - lo;
    });
    radii = [0.35 * extent[1]!, 0.25 * extent[0]!, 0.25 * extent[0]!];
    summary.push(`${source.name}.gdf as uploaded (${b.size.toFixed(1)} m long at most); centre of gravity on the waterplane, radii of gyration 0.35 B, 0.25 L`);
  }
  const hydro = meshHydrostatics(mesh, { rho: RHO });
  const [xb, yb] = hydro.centerOfBuoyancy;
  const mass = RHO * hydro.volume;
  const cg: [number, number, number] = source.kind === 'spec' ? [xb, yb, kg - draft] : [xb, yb, 0];
  const rotationCenter: [number, number, number] = [xb, yb, 0];
  const massMatrix = rigidBodyMassMatrix({ mass, cog: [cg[0] - rotationCenter[0], cg[1] - rotationCenter[1], cg[2] - rotationCenter[2]], radiiOfGyration: radii });
  summary.unshift(`${mesh.panelCount} panels${mesh.lid ? ` (+ ${mesh.lid.panelCount} lid)` : ''}, ∇ = ${formatNumber(hydro.volume)} m³, m = ρ∇ = ${formatNumber(mass / 1e3)} t`);
  const { center, size } = bounds(mesh);
  return {
    baseName: source.name,
    mesh,
    summary,
    center,
    size,
    bodyRequest: () => ({
      name: source.name,
      vertices: Float64Array.from(mesh.vertices),
      panels: Uint32Array.from(mesh.panels),
      ...(mesh.lid ? { lid: { vertices: Float64Array.from(mesh.lid.vertices), panels: Uint32Array.from(mesh.lid.panels) } } : {}),
      rotationCenter,
      mass,
      centerOfGravity: cg,
      massMatrix: massMatrix.map((row) => [...row]),
    }),
    massMatrixFor: () => massMatrix.map((row) => [...row]),
    jensen,
  };
}
