// The public names of the design document API.md (docs/ once moved there), called exactly as users and acceptance checks call them, from the
// package root and from vessel-hydro/three. Each call checks a number against an independent answer.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import * as core from '../../src/index.js';
import * as three from '../../src/three/index.js';

const root = resolve(import.meta.dirname, '../..');
const read = (p: string) => readFileSync(resolve(root, p), 'utf8');

describe('API.md contract', () => {
  it('exports every documented name from the package root', () => {
    for (const name of [
      'parseShipSpec', 'SpecError', 'Ship', 'Hull', 'Structure', 'BaseObject', 'DerivedObject', 'ShipState', 'hullHydrostatics',
      'Environment', 'waveNumber', 'jonswap', 'jensenMotions',
      'parseWamit1', 'parseWamit3', 'parseWamit4', 'parseWamitHst', 'WamitParseError', 'readWamit', 'solveRaos', 'RaoTable', 'raoTableFromWamit4',
      'solveCatenary', 'MooringError', 'mooringStiffness', 'hawserStiffness', 'FossenModel',
    ]) {
      expect(core, name).toHaveProperty(name);
      expect(typeof (core as Record<string, unknown>)[name], name).toBe('function');
    }
  });

  it('exports the scene synchroniser from vessel-hydro/three', () => {
    expect(typeof (three as Record<string, unknown>).SceneSync).toBe('function');
  });

  it('hullHydrostatics of a box spec gives V = LBT and BMt = B²/12T with every documented field', () => {
    const spec = core.parseShipSpec(JSON.parse(read('specs/barge.json')));
    const ship = new core.Ship(spec);
    const hull = ship.structure.hull;
    expect(hull).toBeInstanceOf(core.Hull);
    // specs/barge.json is a 42 × 8 × 4 m box (half-breadth table all 1): closed forms at T = 2 m.
    const [L, B, T] = [42, 8, 2];
    const h = core.hullHydrostatics(hull, T);
    expect(h.volume).toBeCloseTo(L * B * T, 6);
    expect(h.displacement).toBeCloseTo(1025 * L * B * T, 3);
    expect(h.waterplaneArea).toBeCloseTo(L * B, 6);
    expect([h.lwl, h.bwl]).toEqual([expect.closeTo(L, 9), expect.closeTo(B, 9)]);
    expect(h.lcb).toBeCloseTo(L / 2, 6);
    expect(h.lcf).toBeCloseTo(L / 2, 6);
    expect(h.tcb).toBeCloseTo(0, 9);
    expect(h.kb).toBeCloseTo(T / 2, 6);
    expect(h.bmt).toBeCloseTo((B * B) / (12 * T), 6);
    expect(h.bml).toBeCloseTo((L * L) / (12 * T), 6);
    for (const c of [h.cb, h.cp, h.cm, h.cwp]) expect(c).toBeCloseTo(1, 6);
    expect(h.wettedArea).toBeCloseTo(L * B + 2 * (L + B) * T, 3); // bottom + sides and ends up to T
    // Environment: the displacement scales with the water density given.
    expect(core.hullHydrostatics(hull, T, new core.Environment({ rho: 1000 })).displacement).toBeCloseTo(1000 * L * B * T, 3);
    // Floating condition of a box: T = m/(ρLB), GMt = T/2 + B²/(12T) − KG with KG the weight's centre.
    const w = ship.weight();
    const fc = ship.floatingCondition();
    expect(fc.draft).toBeCloseTo(w.mass / (1025 * L * B), 6);
    expect(fc.kg).toBeCloseTo(w.cg.z, 6);
    expect(fc.gmt).toBeCloseTo(fc.draft / 2 + (B * B) / (12 * fc.draft) - w.cg.z, 6);
    expect(fc.gml).toBeCloseTo(fc.draft / 2 + (L * L) / (12 * fc.draft) - w.cg.z, 3);
    expect(fc.displacement).toBeCloseTo(w.mass, -1);
    expect(Math.abs(fc.heel)).toBeLessThan(1e-9);
    expect(new core.Ship(spec).toSpec()).toEqual(JSON.parse(read('specs/barge.json')));
  });

  it('Structure, BaseObject, DerivedObject, ShipState: weights by hand from the barge spec', () => {
    const ship = new core.Ship(core.parseShipSpec(JSON.parse(read('specs/barge.json'))));
    expect(ship.structure).toBeInstanceOf(core.Structure);
    // Structure: Watson–Gilfillan hull steel (L = 42, B = 8, T = 2.5, D = 4, C_B = 1, K = 0.032 → t), two
    // 42 × 8 m decks and two 8 × 4 m bulkheads, all 10 mm of 7850 kg/m³ steel.
    const e = 42 * (8 + 2.5) + 0.85 * 42 * (4 - 2.5);
    const cbCorrected = 1; // C_B + (1 − C_B)(0.8D − T)/(3T) with C_B = 1
    const steel = 1000 * 0.032 * Math.pow(e, 1.36) * (1 + 0.5 * (cbCorrected - 0.7));
    const plates = 2 * 42 * 8 * 0.01 * 7850 + 2 * 8 * 4 * 0.01 * 7850;
    expect(ship.structure.weight(ship.designState).mass).toBeCloseTo(steel + plates, 3);
    // BaseObject / DerivedObject: the cargo tank holds 881.28 m³ of 1025 kg/m³ on 18 t of steel.
    const tank = ship.derivedObjects.find((d) => d.id === 'CargoTank1')!;
    expect(tank).toBeInstanceOf(core.DerivedObject);
    expect(tank.baseObject).toBeInstanceOf(core.BaseObject);
    expect(tank.baseObject.capacityMass).toBeCloseTo(1025 * 881.28, 6);
    expect(tank.baseObject.weight(0.5).mass).toBeCloseTo(18000 + 0.5 * 1025 * 881.28, 6);
    // ShipState: filling every tank from 0 to 1 adds exactly the cargo's mass.
    const at = (fullness: number) => ship.weight(new core.ShipState({ objectOverrides: { common: { fullness } } })).mass;
    expect(at(1) - at(0)).toBeCloseTo(1025 * 881.28, 4);
    expect(ship.weight().mass).toBeCloseTo(at(0.5), 6); // the design state is half full
  });

  it('parseShipSpec reports the JSON path of the first bad field', () => {
    const spec = JSON.parse(read('specs/barge.json'));
    spec.structure.hull.halfBreadths.table[1][0] = 'wide';
    try {
      core.parseShipSpec(spec);
      expect.unreachable('a text offset must be rejected');
    } catch (e) {
      expect(e).toBeInstanceOf(core.SpecError);
      expect((e as InstanceType<typeof core.SpecError>).path).toBe('structure.hull.halfBreadths.table[1][0]');
    }
  });

  it('waveNumber: deep water ω²/g, finite depth satisfies the dispersion relation', () => {
    expect(core.waveNumber(1)).toBeCloseTo(1 / 9.81, 14);
    const k = core.waveNumber(0.6, 30, 9.81);
    expect(9.81 * k * Math.tanh(k * 30)).toBeCloseTo(0.36, 12);
  });

  it('jonswap with gamma = 1 integrates to Hs²/16', () => {
    let m0 = 0;
    const dw = 0.0005;
    for (let w = dw / 2; w < 6; w += dw) m0 += core.jonswap(w, { hs: 3, tp: 9, gamma: 1 }) * dw;
    expect(4 * Math.sqrt(m0)).toBeCloseTo(3, 2);
  });

  it('jensenMotions returns complex heave, pitch, roll; long head waves heave → 1', () => {
    const r = core.jensenMotions(
      { length: 100, beam: 16, draft: 6, blockCoefficient: 0.7, waterplaneCoefficient: 0.8, gmt: 1.5 },
      { omega: 0.15, heading: Math.PI },
    );
    expect(Math.hypot(r.heave.re, r.heave.im)).toBeCloseTo(1, 1);
    expect(Math.hypot(r.roll.re, r.roll.im)).toBeLessThan(1e-9);
  });

  it('readWamit + solveRaos + raoTableFromWamit4 agree on the FPSO heave RAO', () => {
    const db = core.readWamit({ '1': read('data/fpso/fpso.1'), '3': read('data/fpso/fpso.3'), hst: read('data/fpso/fpso.hst') });
    expect(db.dofCount).toBe(6);
    const mass = (JSON.parse(read('data/fpso/fpso.json')) as { bodies: { mass_matrix: number[][] }[] }).bodies[0]!.mass_matrix;
    const solved = core.solveRaos(db, { mass });
    const ref = core.raoTableFromWamit4(core.parseWamit4(read('data/fpso/fpso.4')));
    const iH = db.headings.findIndex((h) => Math.abs(h - (150 * Math.PI) / 180) < 1e-9);
    const iP = db.periods.reduce((best, p, i) => (Math.abs(p - 10) < Math.abs(db.periods[best]! - 10) ? i : best), 0);
    expect(db.headings[iH]).toBeCloseTo((150 * Math.PI) / 180, 12);
    expect(db.periods[iP]).toBeCloseTo(10.275862, 5); // the grid's nearest period to 10 s (4–30 s in 29 steps)
    const a = solved.value(iP, iH, 2);
    const b = ref.value(ref.periods.findIndex((p) => Math.abs(p - db.periods[iP]!) < 1e-4), ref.headings.findIndex((h) => Math.abs(h - db.headings[iH]!) < 1e-9), 2);
    expect(Math.hypot(a.re - b.re, a.im - b.im)).toBeLessThan(5e-3 * Math.hypot(b.re, b.im));
    const z = solved.interpolate((2 * Math.PI) / db.periods[iP]!, (150 * Math.PI) / 180, 2);
    expect(Math.hypot(z.re - a.re, z.im - a.im)).toBeLessThan(1e-9);
  });

  it('solveCatenary: a taut weightless line is a spring EA/L; the inextensible limit is the closed form; MooringError on impossible input', () => {
    const s = core.solveCatenary({ horizontalSpan: 300, verticalSpan: 400, length: 490, ea: 1e8, weight: 1e-9 });
    const stretch = 500 - 490;
    expect(Math.hypot(s.fairleadHorizontal, s.fairleadVertical)).toBeCloseTo((1e8 * stretch) / 490, -2);
    expect(s.fairleadVertical / s.fairleadHorizontal).toBeCloseTo(400 / 300, 6); // pulls along the chord
    expect(s.lengthOnSeabed).toBe(0);
    expect(s.profileType).toBe('taut');
    const pts = s.points(10);
    expect(pts.length).toBe(10);
    expect(pts[9]!.x).toBeCloseTo(300, 6);
    expect(pts[9]!.z).toBeCloseTo(400, 6);
    // Inextensible touchdown: for a = H/w, the suspended part s = √(h(h + 2a)) spans x = L − s + a·acosh(1 + h/a).
    const [a, hh, w, len] = [300, 150, 1000, 900];
    const suspended = Math.sqrt(hh * (hh + 2 * a));
    const x = len - suspended + a * Math.acosh(1 + hh / a);
    const c = core.solveCatenary({ horizontalSpan: x, verticalSpan: hh, length: len, ea: Infinity, weight: w });
    expect(c.fairleadHorizontal).toBeCloseTo(a * w, 3);
    expect(c.fairleadVertical).toBeCloseTo(w * suspended, 3);
    expect(c.lengthOnSeabed).toBeCloseTo(len - suspended, 6);
    expect(c.anchorVertical).toBe(0);
    // … and a very stiff elastic line tends to it (EA = 1e13 N: stretch ~ 1e-7).
    const stiff = core.solveCatenary({ horizontalSpan: x, verticalSpan: hh, length: len, ea: 1e13, weight: w });
    expect(stiff.fairleadHorizontal / c.fairleadHorizontal - 1).toBeLessThan(1e-4);
    expect(() => core.solveCatenary({ horizontalSpan: 812, verticalSpan: 0, length: 800, ea: Infinity, weight: 100 })).toThrow(core.MooringError);
  });

  it('mooringStiffness and hawserStiffness: four symmetric lines and one axial spring, by hand', () => {
    const lines = [0, 1, 2, 3].map((i) => {
      const a = (i * Math.PI) / 2;
      return { anchor: [800 * Math.cos(a), 800 * Math.sin(a), -200] as [number, number, number], fairlead: [20 * Math.cos(a), 20 * Math.sin(a), 0] as [number, number, number], length: 850, ea: 5e8, weight: 800 };
    });
    const K = core.mooringStiffness(lines);
    expect(K.length).toBe(6);
    // Each line spans 780 m horizontally, 200 m vertically. Surge: the two lines along x add their in-plane
    // stiffness ∂H/∂x, the two along y their transverse (pendulum) stiffness H/x. Heave: 4 ∂V/∂z.
    const one = core.solveCatenary({ horizontalSpan: 780, verticalSpan: 200, length: 850, ea: 5e8, weight: 800 });
    const surge = 2 * one.stiffness[0][0] + (2 * one.fairleadHorizontal) / 780;
    expect(K[0]![0]! / surge - 1).toBeCloseTo(0, 6);
    expect(K[1]![1]! / surge - 1).toBeCloseTo(0, 6);
    expect(K[2]![2]! / (4 * one.stiffness[1][1]) - 1).toBeCloseTo(0, 6);
    expect(Math.abs(K[0]![1]!)).toBeLessThan(1e-6 * K[0]![0]!);
    // One hawser along y between (0, −28, 5) on A and (0, −32, 5) on B, k = 1e6 N/m, no pretension:
    // K = k cᵀc with the elongation c·q = (u_B − u_A)_y + lever terms; the 5 m lever above each origin couples
    // sway with roll: ∂/∂φ of the y-displacement of a point at height z is −z.
    const k = 1e6;
    const H = core.hawserStiffness({ pointA: [0, -28, 5], pointB: [0, -32, 5], originA: [0, 0, 0], originB: [0, -56, 0], stiffness: k });
    expect(H.length).toBe(12);
    expect(H[1]![1]).toBeCloseTo(k, 3);
    expect(H[1]![7]).toBeCloseTo(-k, 3);
    expect(H[3]![3]).toBeCloseTo(25 * k, 3); // roll of A: k z²
    expect(H[1]![3]).toBeCloseTo(-5 * k, 3);
    expect(H[3]![9]).toBeCloseTo(-25 * k, 3);
    for (const i of [0, 2, 4, 5, 6, 8, 10, 11]) expect(Math.abs(H[i]![i]!)).toBeLessThan(1e-6 * k); // nothing else
    for (let i = 0; i < 12; i++) for (let j = 0; j < 12; j++) expect(H[i]![j]).toBeCloseTo(H[j]![i]!, 6);
  });

  it('parseWamit1/3/4/Hst dimensionalise as the WAMIT manual says; WamitParseError names the line; RaoTable', () => {
    const [rho, g, ulen] = [1025, 9.81, 2];
    const opts = { rho, g, ulen };
    // .1: A_ij = Ā ρ L^k, B_ij = B̄ ρ ω L^k with k = 3 (translation–translation) and 5 (rotation–rotation).
    const one = core.parseWamit1(['  10.0  3  3  2.0  0.5', '  10.0  4  4  3.0  0.25'].join('\n'), opts);
    const omega = (2 * Math.PI) / 10;
    expect(Array.from(one.periods)).toEqual([10]);
    expect(one.addedMass[0]![2 * 6 + 2]).toBeCloseTo(2 * rho * ulen ** 3, 9);
    expect(one.damping[0]![2 * 6 + 2]).toBeCloseTo(0.5 * rho * omega * ulen ** 3, 9);
    expect(one.addedMass[0]![3 * 6 + 3]).toBeCloseTo(3 * rho * ulen ** 5, 9);
    // .hst: C_ij = C̄ ρ g L^k (k = 2 heave, 4 roll).
    const hst = core.parseWamitHst('  3  3  2.0\n  4  4  0.5\n', opts);
    expect(hst.restoring[2 * 6 + 2]).toBeCloseTo(2 * rho * g * ulen ** 2, 9);
    expect(hst.restoring[3 * 6 + 3]).toBeCloseTo(0.5 * rho * g * ulen ** 4, 9);
    // .3: X_i = X̄ ρ g A L^m (m = 2 forces, 3 moments), per metre of wave amplitude; columns PER β I |X| φ Re Im.
    const three3 = core.parseWamit3(['10.0  90.0  3  1.0  0.0  0.6  0.8', '10.0  90.0  4  0.5  0.0  0.0  -0.5'].join('\n'), opts);
    expect(three3.headings[0]).toBeCloseTo(Math.PI / 2, 12);
    expect(three3.values[2 * 2]).toBeCloseTo(0.6 * rho * g * ulen ** 2, 6);
    expect(three3.values[2 * 2 + 1]).toBeCloseTo(0.8 * rho * g * ulen ** 2, 6);
    expect(three3.values[2 * 3 + 1]).toBeCloseTo(-0.5 * rho * g * ulen ** 3, 6);
    // .4: ξ = ξ̄ for translations, ξ̄ / L for rotations.
    const rao = core.raoTableFromWamit4(core.parseWamit4(['10.0  180.0  3  1.0  0.0  1.0  0.0', '10.0  180.0  5  0.2  90.0  0.0  0.2'].join('\n'), opts));
    expect(rao).toBeInstanceOf(core.RaoTable);
    expect(rao.value(0, 0, 2)).toEqual({ re: expect.closeTo(1, 12), im: expect.closeTo(0, 12) });
    expect(rao.value(0, 0, 4).im).toBeCloseTo(0.2 / ulen, 12);
    // A corrupted number inside the table is an error naming the file and line.
    try {
      core.parseWamitHst('  3  3  2.0\n  4  4  x.yzE+00\n', { fileName: 'bad.hst' });
      expect.unreachable('a corrupted number must be rejected');
    } catch (e) {
      expect(e).toBeInstanceOf(core.WamitParseError);
      expect((e as InstanceType<typeof core.WamitParseError>).fileName).toBe('bad.hst');
      expect((e as InstanceType<typeof core.WamitParseError>).line).toBe(2);
    }
  });

  it('FossenModel: an undamped heave oscillator has period 2π√((M+A)/C)', () => {
    const I = (d: number[]) => d.map((v, i) => d.map((_, j) => (i === j ? v : 0)));
    const mass = I([1e6, 1e6, 1e6, 1e8, 1e9, 1e9]);
    const addedMass = I([0, 0, 5e5, 0, 0, 0]);
    const damping = I([0, 0, 0, 0, 0, 0]);
    const restoring = I([0, 0, 2e6, 0, 0, 0]);
    const model = new core.FossenModel({ mass, addedMass, damping, restoring });
    model.setState({ pose: [0, 0, 1, 0, 0, 0], velocity: [0, 0, 0, 0, 0, 0] });
    const period = 2 * Math.PI * Math.sqrt(1.5e6 / 2e6);
    model.advance(period);
    expect(model.time).toBeCloseTo(period, 6);
    expect(model.pose[2]).toBeCloseTo(1, 3);
    model.advance(period / 2);
    expect(model.pose[2]).toBeCloseTo(-1, 3);
  });
});
