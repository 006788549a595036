// checkFloatingCondition (src/hydro/floatingCheck.ts) against the analytic box and cylinder: GM_T = z_B + BM_T − z_G
// with BM_T = B²/(12T) (box) and R²/(4T) (vertical cylinder), GM_L with L²/(12T); C44 = ρg∇·GM_T for a freely
// floating body; the warnings' codes and sentences for an unstable spar, a mass far from ρ∇, an off-centre G and
// a mooring stiffness that makes a GM < 0 body stable.
import { describe, expect, it } from 'vitest';
import { checkFloatingCondition, FLOATING_MASS_TOLERANCE, meshVolume, restoringMatrix, type HydroWarning, VesselHydroError } from '../../src/index.js';
import { boxMesh, cylinderMesh, gridMesh } from '../helpers/meshes.js';
import { thrown } from '../helpers/thrown.js';

const rho = 1025;
const g = 9.81;
const codes = (w: readonly HydroWarning[]): string[] => w.map((x) => x.code);

describe('checkFloatingCondition: analytic GM', () => {
  it('box L × B × T with G at KG: GM_T = T/2 + B²/(12T) − KG, GM_L with L², C44 = ρg∇ GM_T, no warnings', () => {
    const L = 12, B = 6, T = 2, KG = 2;
    const V = L * B * T;
    const check = checkFloatingCondition(boxMesh(L, B, T, 1), { mass: rho * V, centerOfGravity: [0, 0, KG - T] });
    const gmt = T / 2 + B ** 2 / (12 * T) - KG;
    const gml = T / 2 + L ** 2 / (12 * T) - KG;
    expect(check.gmt).toBeCloseTo(gmt, 12);
    expect(check.gml).toBeCloseTo(gml, 12);
    expect(check.displacedMass / (rho * V)).toBeCloseTo(1, 12);
    expect(check.massRatio).toBeCloseTo(1, 12);
    expect(check.c33 / (rho * g * L * B)).toBeCloseTo(1, 12);
    expect(check.c44 / (rho * g * V * gmt)).toBeCloseTo(1, 12);
    expect(check.c55 / (rho * g * V * gml)).toBeCloseTo(1, 12);
    check.hydrostatics.rotationCenter.forEach((c) => expect(c).toBeCloseTo(0, 12)); // (x_B, y_B, 0)
    expect(check.equilibriumHeave).toBeCloseTo(0, 12);
    expect(check.staticHeelDeg).toBeCloseTo(0, 12);
    expect(check.warnings).toEqual([]);
  });

  it('vertical cylinder (spar) R, T: GM_T = GM_L = −T/2 + R²/(4T) − z_G within the 128-gon error (0.1 %)', () => {
    const R = 5, T = 20;
    const mesh = cylinderMesh(R, T, 128, 8, 4);
    const zg = -15;
    // The mass of the circle is 0.04 % above ρ∇ of the inscribed polygon: inside the 2 % tolerance.
    const circle = checkFloatingCondition(mesh, { mass: rho * Math.PI * R * R * T, centerOfGravity: [0, 0, zg] });
    expect(circle.massRatio).toBeCloseTo((2 * Math.PI) / (128 * Math.sin((2 * Math.PI) / 128)), 10); // circle / 128-gon area
    expect(circle.massRatio - 1).toBeLessThan(FLOATING_MASS_TOLERANCE);
    expect(circle.warnings).toEqual([]);
    // Freely floating (m = ρ∇ of the polygon):
    const check = checkFloatingCondition(mesh, { mass: rho * meshVolume(mesh), centerOfGravity: [0, 0, zg] });
    const gm = -T / 2 + R ** 2 / (4 * T) - zg; // 5.3125 m
    expect(Math.abs(check.gmt / gm - 1)).toBeLessThan(1e-3);
    expect(Math.abs(check.gml / gm - 1)).toBeLessThan(1e-3);
    // C44 = ρg∇ GM_T of the polygon (its own ∇, exactly).
    expect(check.c44 / (rho * g * check.hydrostatics.volume * check.gmt)).toBeCloseTo(1, 10);
    expect(check.massRatio).toBeCloseTo(1, 12);
    expect(check.warnings).toEqual([]);
  });

  it('the restoring is restoringMatrix plus the external stiffness, about the given rotation centre', () => {
    const mesh = boxMesh(10, 4, 2, 1);
    const body = { mass: 8e4, centerOfGravity: [0.5, 0.2, -0.4], rotationCenter: [1, 0, -0.5] };
    const external = Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (_, j) => (i === j ? 1e5 * (i + 1) : 0)));
    const check = checkFloatingCondition(mesh, { ...body, externalStiffness: external });
    const C = restoringMatrix(mesh, body);
    for (let i = 0; i < 6; i++) for (let j = 0; j < 6; j++) expect(check.restoring[i]![j]).toBeCloseTo(C[i]![j]! + external[i]![j]!, 4);
  });
});

describe('checkFloatingCondition: warnings', () => {
  it('a spar with G on the waterplane (the old page default for a .gdf) is unstable in roll and pitch, with what it means', () => {
    const R = 5, T = 20;
    const mesh = cylinderMesh(R, T, 64, 8, 4);
    const seen: HydroWarning[] = [];
    const check = checkFloatingCondition(mesh, { mass: rho * Math.PI * R * R * T, centerOfGravity: [0, 0, 0] }, { onWarning: (w) => seen.push(w) });
    expect(check.gmt).toBeLessThan(0);
    expect(Math.abs(check.gmt / (-T / 2 + R ** 2 / (4 * T)) - 1)).toBeLessThan(1e-3);
    expect(codes(check.warnings)).toEqual(['floating.unstable-roll', 'floating.unstable-pitch']);
    expect(seen).toEqual(check.warnings);
    const pitch = check.warnings[1]!.message;
    expect(pitch).toMatch(/^statically unstable in pitch: GM_L = -9\.6\d m < 0, C55 = -1\.5\de\+8 N·m\/rad ≤ 0 \(hydrostatics \+ weight\); the RAOs are not physical: enter the body's own mass, centre of gravity and radii of gyration, or an external \(mooring\) stiffness\.$/);
    expect(check.staticHeelDeg).toBeNaN();
  });

  it('a mooring stiffness larger than −C44 makes the same spar stable: no warning', () => {
    const R = 5, T = 20;
    const mesh = cylinderMesh(R, T, 64, 8, 4);
    const free = checkFloatingCondition(mesh, { mass: rho * Math.PI * R * R * T, centerOfGravity: [0, 0, 0] });
    const k = 1.01 * -Math.min(free.c44, free.c55);
    const external = Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (_, j) => (i === j && (i === 3 || i === 4) ? k : 0)));
    const moored = checkFloatingCondition(mesh, { mass: rho * Math.PI * R * R * T, centerOfGravity: [0, 0, 0], externalStiffness: external });
    expect(moored.gmt).toBe(free.gmt); // GM is the hydrostatics' …
    expect(moored.c44).toBeGreaterThan(0); // … the restoring includes the mooring
    expect(moored.warnings).toEqual([]);
    // Half that mooring is not enough: still unstable, and the message says the external stiffness is included.
    const weak = external.map((row) => row.map((v) => v / 2.02));
    const half = checkFloatingCondition(mesh, { mass: rho * Math.PI * R * R * T, centerOfGravity: [0, 0, 0], externalStiffness: weak });
    expect(half.c44).toBeCloseTo(free.c44 / 2, -3);
    expect(half.warnings[0]!.message).toMatch(/^statically unstable in roll: GM_T = -9\.6\d m < 0, C44 = -7\.\d\de\+7 N·m\/rad ≤ 0 \(hydrostatics \+ weight \+ external stiffness\);/);
  });

  it('a mass 10 % above ρ∇: floating.mass-mismatch with the heave to equilibrium (m − ρ∇) g / C33', () => {
    const L = 12, B = 6, T = 2;
    const V = L * B * T;
    const check = checkFloatingCondition(boxMesh(L, B, T, 1), { mass: 1.1 * rho * V, centerOfGravity: [0, 0, 0.5 - T] });
    // The box sinks 10 % of its draft: ΔT = 0.1 ∇ / A_wp = 0.2 m.
    expect(check.equilibriumHeave).toBeCloseTo(-0.1 * T, 12);
    expect(codes(check.warnings)).toEqual(['floating.mass-mismatch']);
    expect(check.warnings[0]!.message).toBe('mass 162 t is 10 % off the displaced mass ρ∇ = 148 t (tolerance 2 %): the body is not in equilibrium at the mesh\'s draft; it would sink about 0.2 m to float freely; the RAOs assume it is (unless an external force holds it, e.g. mooring pretension).');
    // 1.9 % is inside the default tolerance, outside a 1 % one.
    expect(checkFloatingCondition(boxMesh(L, B, T, 1), { mass: 1.019 * rho * V, centerOfGravity: [0, 0, 0.5 - T] }).warnings).toEqual([]);
    expect(codes(checkFloatingCondition(boxMesh(L, B, T, 1), { mass: 1.019 * rho * V, centerOfGravity: [0, 0, 0.5 - T] }, { massTolerance: 0.01 }).warnings)).toEqual(['floating.mass-mismatch']);
  });

  it('G 0.5 m to port of B: floating.not-level with the static heel m g Δy / C44', () => {
    const L = 12, B = 6, T = 2, KG = 2;
    const V = L * B * T;
    const check = checkFloatingCondition(boxMesh(L, B, T, 1), { mass: rho * V, centerOfGravity: [0, 0.5, KG - T] });
    const gmt = T / 2 + B ** 2 / (12 * T) - KG;
    // M_x = −m g y_G, C44 = ρ g ∇ GM_T: φ = −0.5 / GM_T rad.
    expect(check.staticHeelDeg).toBeCloseTo((-0.5 / gmt) * (180 / Math.PI), 10);
    expect(check.staticTrimDeg).toBeCloseTo(0, 10);
    expect(codes(check.warnings)).toEqual(['floating.not-level']);
    expect(check.warnings[0]!.message).toMatch(/^the centre of gravity is not above the centre of buoyancy: weight and buoyancy give a static heel -57\.3 ° \(tolerance 1 °\)/);
  });

  it('a fully submerged body has no heave restoring: floating.unstable-heave', () => {
    // A closed 4 × 2 × 2 m box from z = −3 to z = −1: no waterplane (A_wp = 0).
    const x = (i: number): number => -2 + i, y = (j: number): number => -1 + j, z = (k: number): number => -3 + k;
    const mesh = gridMesh([
      { ni: 4, nj: 2, at: (i, j) => [x(i), y(j), -3] },
      { ni: 4, nj: 2, at: (i, j) => [x(i), y(j), -1] },
      { ni: 4, nj: 2, at: (i, k) => [x(i), -1, z(k)] },
      { ni: 4, nj: 2, at: (i, k) => [x(i), 1, z(k)] },
      { ni: 2, nj: 2, at: (j, k) => [-2, y(j), z(k)] },
      { ni: 2, nj: 2, at: (j, k) => [2, y(j), z(k)] },
    ], [0, 0, -2], 'submerged box');
    const check = checkFloatingCondition(mesh, { mass: rho * 16, centerOfGravity: [0, 0, -2.5] });
    expect(check.hydrostatics.volume).toBeCloseTo(16, 10);
    expect(check.hydrostatics.waterplaneArea).toBeCloseTo(0, 10);
    expect(codes(check.warnings)[0]).toBe('floating.unstable-heave');
    expect(check.warnings[0]!.message).toMatch(/^statically unstable in heave: C33 = -?\d.* N\/m ≤ 0 \(hydrostatics \+ weight; no waterplane area: A_wp = /);
    expect(check.equilibriumHeave).toBeNaN();
    // G 0.5 m below B: roll and pitch restoring ρg∇ (z_B − z_G) > 0 (a submerged body's BM is zero).
    expect(check.c44 / (rho * g * 16 * 0.5)).toBeCloseTo(1, 8);
    expect(check.gmt).toBeCloseTo(0.5, 8);
  });

  it('rejects a bad mass, tolerance or external stiffness with a code and the field', () => {
    const mesh = boxMesh(4, 2, 1, 1);
    const e1 = thrown(() => checkFloatingCondition(mesh, { mass: 0, centerOfGravity: [0, 0, 0] }), VesselHydroError);
    expect([e1.code, e1.field, e1.message]).toEqual(['hydro.invalid-option', 'mass', 'checkFloatingCondition: mass must be a finite number > 0, got 0.']);
    const e2 = thrown(() => checkFloatingCondition(mesh, { mass: 1, centerOfGravity: [0, 0, 0] }, { massTolerance: Number.NaN }), VesselHydroError);
    expect([e2.code, e2.field]).toEqual(['hydro.invalid-option', 'massTolerance']);
    const e3 = thrown(() => checkFloatingCondition(mesh, { mass: 1, centerOfGravity: [0, 0, 0], externalStiffness: [[1]] }), VesselHydroError);
    expect([e3.code, e3.field]).toEqual(['hydro.invalid-matrix', 'externalStiffness']);
    const e4 = thrown(() => checkFloatingCondition(mesh, { mass: 1, centerOfGravity: [0, 0] }), VesselHydroError);
    expect([e4.code, e4.field]).toEqual(['mesh.invalid-option', 'centerOfGravity']);
  });
});
