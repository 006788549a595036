/**
 * Case logic of the BEM pages (examples/imported): mass properties, the FPSO spread mooring, the side-by-side
 * hawser/fender matrix, toggles → model, and RAOs with and without Cᴱ. References: the BEM `.4` files of data/
 * (Capytaine), an independent complex Gaussian elimination of Eq. 5, finite differences of catenary forces, and
 * invariances (symmetric layouts, rigid motions of the assembly).
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { parseWamit4, raoTableFromWamit4, solveCatenary } from '../../src/index.js';
import { couplingStiffness, SIDE_BY_SIDE_ORIGINS } from '../../examples/imported/couplings.js';
import {
  COUPLINGS,
  DEFAULT_MOORING,
  POLYESTER_EA,
  POLYESTER_MASS_PER_METRE,
  polyesterWeightInWater,
  SPREAD_LAYOUT,
  WATER_DEPTH,
} from '../../examples/imported/design.js';
import { parseMassProperties } from '../../examples/imported/massProperties.js';
import { VesselHydroError } from '../../src/errors.js';
import { buildModel, chooseOffloadingModel, loadBemCase, solveModel, type OffloadingCases } from '../../examples/imported/models.js';
import { buildSpreadMooring, fairleadTension, spreadMooringStiffness } from '../../examples/imported/spreadMooring.js';
import { caseTexts, complexSolve, dataText, maxAbs } from './helpers.js';

const cases: OffloadingCases = {
  fpso: loadBemCase('fpso', caseTexts('fpso')),
  suezmax: loadBemCase('suezmax', caseTexts('suezmax')),
  sideBySide: loadBemCase('side-by-side', caseTexts('side-by-side')),
};

describe('design choices', () => {
  it('polyester weight in water is mass × g × (1 − ρw/ρpolyester) (Archimedes)', () => {
    const w = polyesterWeightInWater(1025, 9.81);
    expect(POLYESTER_MASS_PER_METRE).toBeCloseTo(797.8 * 0.04, 10);
    expect(POLYESTER_EA).toBeCloseTo(1.09e9 * 0.04, 3);
    const displacedMass = (POLYESTER_MASS_PER_METRE / 1380) * 1025;
    expect(w).toBeCloseTo((POLYESTER_MASS_PER_METRE - displacedMass) * 9.81, 10);
  });

  it('fender precompression balances the hawsers’ transverse pull', () => {
    let pull = 0;
    let push = 0;
    for (const c of COUPLINGS) {
      const d = c.pointSuezmax.map((v, i) => v - c.pointFpso[i]!);
      const transverse = Math.abs(d[1]!) / Math.hypot(d[0]!, d[1]!, d[2]!);
      if (c.kind === 'hawser') pull += c.preload * transverse;
      else push += c.preload * transverse;
    }
    expect(push).toBeCloseTo(pull, 6);
  });
});

describe('mass properties', () => {
  it('reads the side-by-side bodies with origins and mass matrices', () => {
    const props = parseMassProperties(JSON.parse(dataText('side-by-side/side-by-side.json')));
    expect(props.bodies.map((b) => b.name)).toEqual(['fpso', 'suezmax']);
    expect(props.bodies[1]!.origin).toEqual([0, -56, 0]);
    // m·z_G coupling (Fossen 2011, Eq. 3.44: M12 = −m S(r_G)): M[0][4] = m·z_G, M[1][3] = −m·z_G, z_G = KG − T
    const suez = props.bodies[1]!;
    expect(suez.massMatrix[0]![4]! / suez.mass).toBeCloseTo(10.0 - 16.4, 9);
    expect(suez.massMatrix[1]![3]! / suez.mass).toBeCloseTo(-(10.0 - 16.4), 9);
    expect(cases.sideBySide.mass[6]![6]).toBe(suez.mass);
    expect(cases.sideBySide.mass[0]![6]).toBe(0);
  });

  it('names the JSON path of a bad entry', () => {
    const json = JSON.parse(dataText('fpso/fpso.json')) as { bodies: { mass_matrix: unknown[][] }[] };
    json.bodies[0]!.mass_matrix[3]![3] = 'heavy';
    expect(() => parseMassProperties(json, 'fpso.json')).toThrow(VesselHydroError);
    const error = (() => { try { parseMassProperties(json, 'fpso.json'); } catch (e) { return e as VesselHydroError; } return undefined; })();
    expect([error?.code, error?.field, error?.fileName]).toEqual(['mass-properties.invalid', 'bodies[0].mass_matrix[3][3]', 'fpso.json']);
    expect(() => parseMassProperties(json, 'fpso.json')).toThrow('fpso.json: bodies[0].mass_matrix[3][3]: expected a finite number, found "heavy".');
  });
});

describe('FPSO spread mooring', () => {
  const mooring = buildSpreadMooring(DEFAULT_MOORING);

  it('places anchors on the seabed at the span that gives the pretension', () => {
    expect(mooring.lines).toHaveLength(DEFAULT_MOORING.lineCount);
    expect(fairleadTension(mooring.reference) / 1e3).toBeCloseTo(DEFAULT_MOORING.pretensionKN, 4);
    for (const line of mooring.lines) {
      expect(line.anchor[2]).toBe(-WATER_DEPTH);
      const span = Math.hypot(line.anchor[0]! - line.fairlead[0]!, line.anchor[1]! - line.fairlead[1]!);
      expect(span).toBeCloseTo(mooring.horizontalSpan, 6);
      // an independent catenary solve at that span gives the same tension
      const solution = solveCatenary({ horizontalSpan: span, verticalSpan: WATER_DEPTH + SPREAD_LAYOUT.fairleadZ, length: line.length, ea: line.ea, weight: line.weight });
      expect(Math.hypot(solution.fairleadHorizontal, solution.fairleadVertical) / 1e3).toBeCloseTo(DEFAULT_MOORING.pretensionKN, 3);
    }
  });

  it('rejects a pretension below the weight of the hanging line and a line shorter than the depth', () => {
    expect(() => buildSpreadMooring({ ...DEFAULT_MOORING, pretensionKN: 10 })).toThrow(/below the weight of the hanging line/);
    expect(() => buildSpreadMooring({ ...DEFAULT_MOORING, lineLength: 900 })).toThrow(/cannot reach the seabed/);
    expect(() => buildSpreadMooring({ ...DEFAULT_MOORING, lineCount: 6 })).toThrow(/multiple of 4/);
  });

  it('has the symmetric stiffness of a symmetric layout (K11 = K22, no surge–sway coupling)', () => {
    const k = spreadMooringStiffness(mooring);
    expect(k[0]![0]).toBeGreaterThan(0);
    expect(k[0]![0]! / k[1]![1]!).toBeCloseTo(1, 9);
    expect(Math.abs(k[0]![1]!)).toBeLessThan(1e-9 * k[0]![0]!);
    expect(Math.abs(k[0]![5]!)).toBeLessThan(1e-9 * k[0]![0]! * 100);
  });

  it('equals finite differences of the summed catenary forces on the displaced hull', () => {
    const k = spreadMooringStiffness(mooring);
    const verticalLoads = (pose: number[]): number[] => {
      // small-rotation kinematics about the body origin, central differences cancel the second-order terms
      const [x, y, z, rx, ry, rz] = pose as [number, number, number, number, number, number];
      const total = [0, 0, 0, 0, 0, 0];
      for (const line of mooring.lines) {
        const f = line.fairlead as number[];
        // rotation about one axis at a time: exact rotation matrices
        let p = [...f];
        if (rx) p = [p[0]!, p[1]! * Math.cos(rx) - p[2]! * Math.sin(rx), p[1]! * Math.sin(rx) + p[2]! * Math.cos(rx)];
        if (ry) p = [p[0]! * Math.cos(ry) + p[2]! * Math.sin(ry), p[1]!, -p[0]! * Math.sin(ry) + p[2]! * Math.cos(ry)];
        if (rz) p = [p[0]! * Math.cos(rz) - p[1]! * Math.sin(rz), p[0]! * Math.sin(rz) + p[1]! * Math.cos(rz), p[2]!];
        const lever = [...p];
        const fx = p[0]! + x;
        const fy = p[1]! + y;
        const fz = p[2]! + z;
        const dx = line.anchor[0]! - fx;
        const dy = line.anchor[1]! - fy;
        const span = Math.hypot(dx, dy);
        const s = solveCatenary({ horizontalSpan: span, verticalSpan: fz - line.anchor[2]!, length: line.length, ea: line.ea, weight: line.weight });
        const force = [(s.fairleadHorizontal * dx) / span, (s.fairleadHorizontal * dy) / span, -s.fairleadVertical];
        total[0]! += force[0]!;
        total[1]! += force[1]!;
        total[2]! += force[2]!;
        total[3]! += lever[1]! * force[2]! - lever[2]! * force[1]!;
        total[4]! += lever[2]! * force[0]! - lever[0]! * force[2]!;
        total[5]! += lever[0]! * force[1]! - lever[1]! * force[0]!;
      }
      return total;
    };
    const steps = [0.05, 0.05, 0.05, 1e-5, 1e-5, 1e-5];
    const scale = [k[0]![0]!, k[1]![1]!, k[2]![2]!, k[3]![3]!, k[4]![4]!, k[5]![5]!];
    for (let j = 0; j < 6; j++) {
      const plus = [0, 0, 0, 0, 0, 0];
      const minus = [0, 0, 0, 0, 0, 0];
      plus[j] = steps[j]!;
      minus[j] = -steps[j]!;
      const fp = verticalLoads(plus);
      const fm = verticalLoads(minus);
      for (let i = 0; i < 6; i++) {
        const fd = -(fp[i]! - fm[i]!) / (2 * steps[j]!);
        const tolerance = 2e-3 * Math.sqrt(scale[i]! * scale[j]!) + 1e-6;
        expect(Math.abs(fd - k[i]![j]!), `K[${i}][${j}] = ${k[i]![j]} vs FD ${fd}`).toBeLessThan(tolerance);
      }
    }
  });
});

describe('side-by-side hawsers and fenders', () => {
  let k: number[][] = [];
  beforeAll(() => {
    k = couplingStiffness();
  });

  it('is a symmetric 12×12 matrix', () => {
    expect(k).toHaveLength(12);
    const size = maxAbs(k);
    for (let i = 0; i < 12; i++) for (let j = 0; j < 12; j++) expect(Math.abs(k[i]![j]! - k[j]![i]!)).toBeLessThan(1e-12 * size);
  });

  it('exerts no force when both hulls move together as one rigid body', () => {
    const size = maxAbs(k);
    const rigid = (t: number[], r: number[]): number[] => {
      const q: number[] = [];
      for (const o of SIDE_BY_SIDE_ORIGINS) {
        // displacement of the body origin under a rotation r about the earth origin: t + r × o
        q.push(t[0]! + r[1]! * o[2] - r[2]! * o[1], t[1]! + r[2]! * o[0] - r[0]! * o[2], t[2]! + r[0]! * o[1] - r[1]! * o[0], r[0]!, r[1]!, r[2]!);
      }
      return q;
    };
    for (const q of [rigid([1, 0, 0], [0, 0, 0]), rigid([0, 1, 0], [0, 0, 0]), rigid([0, 0, 1], [0, 0, 0]), rigid([0, 0, 0], [0.01, 0, 0]), rigid([0, 0, 0], [0, 0.01, 0]), rigid([0, 0, 0], [0, 0, 0.01])]) {
      const norm = Math.max(...q.map(Math.abs));
      for (let i = 0; i < 12; i++) {
        let f = 0;
        for (let j = 0; j < 12; j++) f += k[i]![j]! * q[j]!;
        expect(Math.abs(f)).toBeLessThan(1e-9 * size * norm * 100);
      }
    }
  });

  it('stores the elastic energy Σ ½k·δ² of the springs for any small motion', () => {
    let seed = 7;
    const random = (): number => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    for (let trial = 0; trial < 5; trial++) {
      const q = Array.from({ length: 12 }, (_, i) => random() * (i % 6 < 3 ? 1 : 0.01));
      let quadratic = 0;
      for (let i = 0; i < 12; i++) for (let j = 0; j < 12; j++) quadratic += q[i]! * k[i]![j]! * q[j]!;
      let energy = 0;
      for (const c of COUPLINGS) {
        const move = (body: number, p: readonly number[]): number[] => {
          const o = SIDE_BY_SIDE_ORIGINS[body]!;
          const t = q.slice(6 * body, 6 * body + 3);
          const r = q.slice(6 * body + 3, 6 * body + 6);
          const l = [p[0]! - o[0], p[1]! - o[1], p[2]! - o[2]];
          return [t[0]! + r[1]! * l[2]! - r[2]! * l[1]!, t[1]! + r[2]! * l[0]! - r[0]! * l[2]!, t[2]! + r[0]! * l[1]! - r[1]! * l[0]!];
        };
        const a = move(0, c.pointFpso);
        const b = move(1, c.pointSuezmax);
        const axis = c.pointSuezmax.map((v, i) => v - c.pointFpso[i]!);
        const length = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
        const stretch = ((b[0]! - a[0]!) * axis[0]! + (b[1]! - a[1]!) * axis[1]! + (b[2]! - a[2]!) * axis[2]!) / length;
        energy += c.stiffness * stretch * stretch;
      }
      expect(quadratic / energy).toBeCloseTo(1, 9);
    }
  });
});

describe('toggles → hydrodynamic model', () => {
  const mooring = buildSpreadMooring(DEFAULT_MOORING);

  it('uses the FPSO-alone case without the Suezmax and the 12-DOF case with it', () => {
    const alone = chooseOffloadingModel(cases, { suezmaxPresent: false, fpsoMoored: true, hawsers: true }, mooring);
    expect(alone.bemCase.db.dofCount).toBe(6);
    expect(alone.hawsers).toBe(false);
    expect(alone.externalStiffness).toEqual(spreadMooringStiffness(mooring));
    const both = chooseOffloadingModel(cases, { suezmaxPresent: true, fpsoMoored: false, hawsers: false }, mooring);
    expect(both.bemCase.db.dofCount).toBe(12);
    expect(maxAbs(both.externalStiffness)).toBe(0);
    expect(both.description).toBe('FPSO + Suezmax (12 DOF)');
  });

  it('puts the mooring on the FPSO block and the hawsers across both bodies', () => {
    const full = chooseOffloadingModel(cases, { suezmaxPresent: true, fpsoMoored: true, hawsers: true }, mooring);
    const k = full.externalStiffness;
    const km = spreadMooringStiffness(mooring);
    const kh = couplingStiffness();
    for (let i = 0; i < 12; i++) {
      for (let j = 0; j < 12; j++) {
        const moor = i < 6 && j < 6 ? km[i]![j]! : 0;
        expect(k[i]![j]).toBeCloseTo(moor + kh[i]![j]!, 6);
      }
    }
    expect(full.description).toBe('FPSO + Suezmax (12 DOF), FPSO moored (16 lines), hawsers + fenders');
  });
});

describe('RAOs from the coefficients', () => {
  const relativeError = (table: ReturnType<typeof solveModel>, reference: ReturnType<typeof raoTableFromWamit4>): number => {
    let worst = 0;
    for (let dof = 0; dof < table.dofCount; dof++) {
      let scale = 0;
      for (let ip = 0; ip < table.periods.length; ip++) for (let ih = 0; ih < table.headings.length; ih++) {
        const v = reference.value(ip, ih, dof);
        scale = Math.max(scale, Math.hypot(v.re, v.im));
      }
      for (let ip = 0; ip < table.periods.length; ip++) for (let ih = 0; ih < table.headings.length; ih++) {
        const a = table.value(ip, ih, dof);
        const b = reference.value(ip, ih, dof);
        worst = Math.max(worst, Math.hypot(a.re - b.re, a.im - b.im) / scale);
      }
    }
    return worst;
  };

  it('reproduce the BEM .4 files without Cᴱ (FPSO, Suezmax, side by side)', () => {
    for (const [bemCase, name] of [[cases.fpso, 'fpso'], [cases.suezmax, 'suezmax'], [cases.sideBySide, 'side-by-side']] as const) {
      const table = solveModel(buildModel(bemCase));
      const reference = raoTableFromWamit4(parseWamit4(dataText(`${name}/${name}.4`)));
      expect(relativeError(table, reference), name).toBeLessThan(2e-3);
    }
  });

  it('solve Eq. 5 with mooring, hawsers and roll damping (independent complex elimination)', () => {
    const model = buildModel(cases.sideBySide, { mooring: DEFAULT_MOORING, hawsers: true, rollDampingPercent: 5 });
    const table = solveModel(model);
    const db = cases.sideBySide.db;
    const n = 12;
    for (const ip of [3, 8, 18]) {
      const omega = db.omegas[ip]!;
      const a = db.addedMass(ip);
      const b = db.damping(ip);
      const real = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => -omega * omega * (cases.sideBySide.mass[i]![j]! + a[i]![j]!) + db.restoring[i]![j]! + model.externalStiffness[i]![j]!));
      const imag = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => omega * (b[i]![j]! + model.externalDamping[i]![j]!)));
      for (let ih = 0; ih < db.headings.length; ih++) {
        const x = db.excitation(ip, ih);
        const xi = complexSolve(real, imag, x.map((c) => c.re), x.map((c) => c.im));
        for (let dof = 0; dof < n; dof++) {
          const v = table.value(ip, ih, dof);
          const size = Math.max(1e-9, Math.hypot(xi.re[dof]!, xi.im[dof]!));
          expect(Math.hypot(v.re - xi.re[dof]!, v.im - xi.im[dof]!) / size).toBeLessThan(1e-8);
        }
      }
    }
    // roll damping: only roll terms, positive
    expect(model.externalDamping[3]![3]).toBeGreaterThan(0);
    expect(model.externalDamping[9]![9]).toBeGreaterThan(0);
    expect(model.externalDamping[2]![2]).toBe(0);
  });

  it('the moored isolated FPSO responds alike at 150° and 210° (port–starboard symmetry)', () => {
    const table = solveModel(buildModel(cases.fpso, { mooring: DEFAULT_MOORING }));
    const i150 = Array.from(table.headings).findIndex((h) => Math.abs(h - (150 * Math.PI) / 180) < 1e-9);
    const i210 = Array.from(table.headings).findIndex((h) => Math.abs(h - (210 * Math.PI) / 180) < 1e-9);
    for (let ip = 0; ip < table.periods.length; ip++) {
      for (const dof of [2, 3, 4]) {
        const a = table.value(ip, i150, dof);
        const b = table.value(ip, i210, dof);
        expect(Math.hypot(a.re, a.im)).toBeCloseTo(Math.hypot(b.re, b.im), 8);
      }
    }
  });

  it('roll damping lowers the FPSO roll peak monotonically', () => {
    const peaks = [0, 2, 5, 10].map((percent) => {
      const table = solveModel(buildModel(cases.fpso, { rollDampingPercent: percent }));
      let peak = 0;
      for (let ip = 0; ip < table.periods.length; ip++) for (let ih = 0; ih < table.headings.length; ih++) {
        const v = table.value(ip, ih, 3);
        peak = Math.max(peak, Math.hypot(v.re, v.im));
      }
      return peak;
    });
    for (let i = 1; i < peaks.length; i++) expect(peaks[i]!).toBeLessThan(peaks[i - 1]!);
  });
});
