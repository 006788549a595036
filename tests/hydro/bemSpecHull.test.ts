// The panel-method solver on a hull of specs/ (issue 14, "one of specs/ meshed by meshFromHull"): the PSV at its
// design draft panelled by meshFromHull (warped quadrilaterals split into flat triangles), the same panels
// (tests/fixtures/bem/psv-hull/psv.gdf) solved by Capytaine (tools/capytaine/spec_hull_reference.py →
// capytaine.json, Gauss-Legendre 2 quadrature and the exact 2k/r₁ term: see the README there). Added mass and damping
// within 3 % of the diagonal scale, exciting forces within 3 % of each DOF's peak and 4° where they matter (≥ 10 % of
// the peak), RAOs within 3 % of each DOF's peak (from Capytaine's coefficients with the same mass matrix and the
// restoring below), restoring within 1 % of the diagonal scale against the spec's own offsets hydrostatics
// (Capytaine's waterplane moments use one point per panel, a few % off on 4 m panels).
//
// Regenerate (after a change of meshFromHull or of the case):
//   WRITE_BEM_CASE=1 npx vitest run --project unit tests/hydro/bemSpecHull.test.ts   (writes psv.gdf and case.json)
//   OMP_NUM_THREADS=1 python3 tools/capytaine/spec_hull_reference.py tests/fixtures/bem/psv-hull/case.json
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { meshFromHull, meshHydrostatics, parseShipSpec, Ship, weightRestoring, writeGdf, type PanelMesh } from '../../src/index.js';
import { BEM_SPEC_HULL } from './tolerances.js';
import { matrixError, offsetsRestoring, planarPanels, restoringError, solveSpecHull, transferError, type SpecHullCase } from '../helpers/bemReference.js';

const root = resolve(import.meta.dirname, '../..');
const dir = resolve(root, 'tests/fixtures/bem/psv-hull');
const RHO = 1025;
const G = 9.81;
/** Panel size [m] of the case (462 panels on the 80 m PSV). */
const PANEL_SIZE = 4;
/** Periods [s] (from 7 s; see the README for 6 s). */
const PERIODS = [7, 8, 9, 10, 11, 12, 14, 17, 20, 25];
const HEADINGS_DEG = [90, 135, 180];

/**
 * The case from the spec: freely floating at the design draft, G above the centre of buoyancy at the spec's KG;
 * meshFromHull's panels with the warped quadrilaterals split in two (see planarPanels).
 */
function caseFromSpec(): { mesh: PanelMesh; case: Record<string, unknown> } {
  const ship = new Ship(parseShipSpec(JSON.parse(readFileSync(resolve(root, 'specs/psv.json'), 'utf8')), { fileName: 'psv.json' }));
  const fc = ship.floatingCondition();
  const mesh = planarPanels(meshFromHull(ship, { draft: fc.draft, panelSize: PANEL_SIZE, name: 'psv' }));
  const centre = meshHydrostatics(mesh, { rho: RHO, g: G }).centerOfBuoyancy;
  const rc = [centre[0], 0, 0];
  const cg = [centre[0], 0, fc.kg - fc.draft];
  const h = meshHydrostatics(mesh, { rho: RHO, g: G, rotationCenter: rc });
  const weight = weightRestoring(RHO * h.volume, cg, rc, { g: G });
  const mp = ship.massProperties();
  const k = [mp.inertia.ixx, mp.inertia.iyy, mp.inertia.izz].map((i) => Math.sqrt(i / mp.mass));
  return {
    mesh,
    case: {
      name: 'psv',
      source: `specs/psv.json at its design draft ${fc.draft.toFixed(4)} m, meshFromHull panel size ${PANEL_SIZE} m`,
      mesh: 'psv.gdf',
      rho: RHO,
      g: G,
      depth: null,
      lid: true,
      rotation_center: rc,
      center_of_gravity: cg,
      mass: RHO * h.volume,
      // The restoring both codes' RAOs use (so that the RAOs compare A, B and X): vessel-hydro's of these panels
      // (meshHydrostatics + weightRestoring); the test checks it separately against the offsets' hydrostatics.
      hydrostatic_stiffness: h.restoring.map((row, i) => row.map((value, j) => value + weight[i]![j]!)),
      hydrostatic_stiffness_source: 'vessel-hydro meshHydrostatics of the panels + weightRestoring (checked against the specs/psv.json offsets in tests/hydro/bemSpecHull.test.ts)',
      radii_of_gyration: k,
      periods: PERIODS,
      headings_deg: HEADINGS_DEG,
    },
  };
}

if (process.env.WRITE_BEM_CASE) {
  const { mesh, case: c } = caseFromSpec();
  mkdirSync(dir, { recursive: true });
  writeFileSync(resolve(dir, 'psv.gdf'), writeGdf(mesh, { title: `specs/psv.json by meshFromHull, panel size ${PANEL_SIZE} m` }));
  writeFileSync(resolve(dir, 'case.json'), `${JSON.stringify(c, null, 1)}\n`);
}

describe('panel method on the PSV of specs/ against Capytaine on the same panels', () => {
  let c: SpecHullCase;

  beforeAll(() => {
    c = solveSpecHull(root); // a missing fixture fails here
  }, 600_000);

  it('the reference panels are those meshFromHull makes from specs/psv.json today', () => {
    const fresh = caseFromSpec();
    expect(fresh.mesh.panelCount).toBe(c.mesh.panelCount);
    expect(c.ref.panel_count).toBe(c.mesh.panelCount);
    let worst = 0;
    for (let p = 0; p < c.mesh.panelCount; p++) for (let i = 0; i < 3; i++) worst = Math.max(worst, Math.abs(fresh.mesh.centroids[3 * p + i]! - c.mesh.centroids[3 * p + i]!));
    expect(worst).toBeLessThan(1e-6);
    const written = JSON.parse(readFileSync(resolve(dir, 'case.json'), 'utf8')) as { mass: number };
    expect(written.mass / (fresh.case.mass as number)).toBeCloseTo(1, 9);
    expect(c.ref.mass).toBe(written.mass);
  });

  it('added mass within 3 % of the diagonal scale', () => {
    const addedMass = matrixError('A', (ip) => c.db.addedMass(ip), c.ref.added_mass, c.ref.periods);
    expect(addedMass.worst, addedMass.where).toBeLessThan(BEM_SPEC_HULL.addedMass);
  });

  // Against Capytaine's default one-point quadrature this was 5.7 % (B44 at 8 s); see the fixture README.
  it('radiation damping within 3 % of the diagonal scale', () => {
    const damping = matrixError('B', (ip) => c.db.damping(ip), c.ref.radiation_damping, c.ref.periods);
    expect(damping.worst, damping.where).toBeLessThan(BEM_SPEC_HULL.damping);
  });

  it('exciting forces within 3 % of each DOF peak and 4° where they matter', () => {
    const x = transferError('X', (ip, ih, k) => c.db.excitation(ip, ih)[k]!, c.ref.excitation_re, c.ref.excitation_im, c.ref.periods, c.ref.headings);
    expect(x.amplitude.worst, x.amplitude.where).toBeLessThan(BEM_SPEC_HULL.excitation);
    expect(x.phaseDeg.worst, x.phaseDeg.where).toBeLessThan(BEM_SPEC_HULL.excitationPhaseDeg);
  });

  // Undamped (no viscous roll damping), so the roll RAO near its resonance (about 9.4 s) is the sharpest check.
  it('RAOs within 3 % of each DOF peak', () => {
    const rao = transferError('ξ', (ip, ih, k) => c.raos.value(ip, ih, k), c.ref.rao_re, c.ref.rao_im, c.ref.periods, c.ref.headings);
    expect(rao.amplitude.worst, rao.amplitude.where).toBeLessThan(BEM_SPEC_HULL.rao);
  });

  it('restoring within 1 % of the diagonal scale', () => {
    const fresh = caseFromSpec().case as { rotation_center: number[]; center_of_gravity: number[]; mass: number };
    const ship = new Ship(parseShipSpec(JSON.parse(readFileSync(resolve(root, 'specs/psv.json'), 'utf8')), { fileName: 'psv.json' }));
    const fc = ship.floatingCondition();
    const offsets = offsetsRestoring(ship, fc.draft, fc.kg, fresh.mass, fresh.rotation_center, fresh.center_of_gravity, RHO, G);
    const restoring = restoringError(c.db.restoring, offsets);
    expect(restoring.worst, restoring.where).toBeLessThan(BEM_SPEC_HULL.restoring);
    // Surge, sway and yaw have no restoring.
    const scale = Math.abs(offsets[2]![2]!);
    for (const i of [0, 1, 5]) for (let j = 0; j < 6; j++) expect(Math.abs(c.db.restoring[i]![j]!)).toBeLessThan(1e-6 * scale);
  });
});
