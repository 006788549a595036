import { describe, it, expect } from 'vitest';
import {
  Environment,
  JensenInputError,
  JensenVessel,
  RegularWave,
  jensenMotions,
  jensenParamsFromFloatingCondition,
  prepareJensenHull,
  type Complex,
  type HydroWarning,
  type JensenHullParams,
  type JensenMotions,
} from '../../src/index.js';

const g = 9.81;
const rho = 1025;
const deg = Math.PI / 180;

/** A 120 m cargo ship; B/T = 3.2, narrow prism γB/T = 1.6 — inside the roll fits. */
const ship: JensenHullParams = {
  length: 120,
  beam: 19.2,
  draft: 6,
  blockCoefficient: 0.68,
  waterplaneCoefficient: 0.8,
  gmt: 1.6,
};

const omegaForLambdaOverL = (ratio: number, L: number): number => Math.sqrt((g * 2 * Math.PI) / (ratio * L));
const abs = (z: Complex): number => Math.hypot(z.re, z.im);
const close = (a: Complex, b: Complex, tol: number): boolean => Math.hypot(a.re - b.re, a.im - b.im) <= tol;

function expectComplexClose(actual: Complex, expected: Complex, tol: number): void {
  const err = Math.hypot(actual.re - expected.re, actual.im - expected.im);
  if (!(err <= tol)) throw new Error(`expected ${JSON.stringify(actual)} within ${tol} of ${JSON.stringify(expected)} (error ${err})`);
}

/**
 * The moduli of Jensen, Mansour & Olsen (2004) as the paper writes them (Φw = ηF, Φθ = ηG, with k_e = |k cos β|),
 * coded independently from the library's complex form.
 */
function paperHeavePitchModuli(p: JensenHullParams, omega: number, beta: number): { heave: number; pitch: number } {
  const L = p.length;
  const T = p.draft;
  const B = p.blockCoefficient * p.beam;
  const k = (omega * omega) / g;
  const Fn = (p.speed ?? 0) / Math.sqrt(g * L);
  const alpha = 1 - Fn * Math.sqrt(k * L) * Math.cos(beta);
  const A = 2 * Math.sin(0.5 * k * B * alpha ** 2) * Math.exp(-k * T * alpha ** 2);
  const ke = Math.abs(k * Math.cos(beta));
  const kappa = Math.exp(-k * T);
  const f = Math.sqrt((1 - k * T) ** 2 + (A ** 2 / (k * B * alpha ** 3)) ** 2);
  const F = kappa * f * (2 / (ke * L)) * Math.sin((ke * L) / 2);
  const G = kappa * f * (24 / ((ke * L) ** 2 * L)) * (Math.sin((ke * L) / 2) - ((ke * L) / 2) * Math.cos((ke * L) / 2));
  const eta = 1 / Math.sqrt((1 - 2 * k * T * alpha ** 2) ** 2 + (A ** 2 / (k * B * alpha ** 2)) ** 2);
  return { heave: Math.abs(eta * F), pitch: Math.abs(eta * G) };
}

/** The paper's roll modulus (Sect. 4, as the formula is usually coded), with the non-dimensional ω̂ = ω_e √(B/2g). */
function paperRollModulus(p: JensenHullParams, omega: number, beta: number): number {
  const L = p.length;
  const T = p.draft;
  const B0 = p.beam;
  const delta = p.prismaticLengthRatio ?? 0.6;
  const mu = (p.criticalDampingPercent ?? 20) / 100;
  const k = (omega * omega) / g;
  const we = Math.abs(omega - k * (p.speed ?? 0) * Math.cos(beta));
  const ke = Math.abs(k * Math.cos(beta));
  const gamma = (p.waterplaneCoefficient - delta) / (1 - delta);
  const B1 = gamma * B0;
  const A0 = (p.blockCoefficient * B0 * T) / (delta + gamma * (1 - delta));
  const A1 = gamma * A0;
  const fit = (bt: number): number[] =>
    bt >= 3 ? [0.256 * bt - 0.286, -0.11 * bt - 2.55, 0.033 * bt - 1.419] : [-3.94 * bt + 13.69, -2.12 * bt - 1.89, 1.16 * bt - 7.97];
  const b44 = (A: number, B: number): number => {
    const [a, b, d] = fit(B / T) as [number, number, number];
    const w = we * Math.sqrt(B / (2 * g));
    return rho * A * B * B * Math.sqrt((2 * g) / B) * a * Math.exp(b * w ** -1.3) * w ** d;
  };
  const b0 = b44(A0, B0);
  const b1 = b44(A1, B1);
  const r = Math.sqrt(b1 / b0);
  const TN = (2 * Math.PI * 0.4 * B0) / Math.sqrt(g * p.gmt);
  const C44 = rho * g * p.blockCoefficient * L * B0 * T * p.gmt;
  const B44 = L * b0 * (delta + r * r * (1 - delta)) + (mu * C44 * TN) / Math.PI;
  const s0 = Math.sin(0.5 * delta * L * ke);
  const s1 = Math.sin(0.5 * (1 - delta) * L * ke);
  const M =
    Math.abs(Math.sin(beta)) * Math.sqrt((rho * g * g) / we) * Math.sqrt(b0) * (2 / ke) *
    Math.sqrt(s0 * s0 + r * r * s1 * s1 + 2 * r * s0 * s1 * Math.cos(0.5 * L * ke));
  return M / Math.sqrt((1 - (we * TN / (2 * Math.PI)) ** 2) ** 2 * C44 * C44 + (we * B44) ** 2);
}

describe('jensenMotions: moduli reproduce the paper', () => {
  it('heave, pitch and roll moduli equal the paper formulas over periods, headings and speeds', () => {
    let worst = 0;
    for (const speed of [0, 5, 8]) {
      const p = { ...ship, speed };
      for (const ratio of [0.4, 0.7, 1, 1.5, 2.5, 5]) {
        const omega = omegaForLambdaOverL(ratio, p.length);
        for (const hd of [0, 20, 45, 75, 105, 150, 180, 210, 300]) {
          const beta = hd * deg;
          const m = jensenMotions(p, { omega, heading: beta });
          const ref = paperHeavePitchModuli(p, omega, beta);
          worst = Math.max(worst, Math.abs(abs(m.heave) - ref.heave), Math.abs(abs(m.pitch) - ref.pitch) * p.length);
          if (hd % 180 !== 0) {
            const roll = paperRollModulus(p, omega, beta);
            expect(abs(m.roll) / roll).toBeCloseTo(1, 9);
          }
        }
      }
    }
    expect(worst).toBeLessThan(1e-12);
  });
});

describe('jensenMotions: limits', () => {
  it('long head and following waves: heave → 1, pitch → the wave slope with the right sign', () => {
    const omega = omegaForLambdaOverL(400, ship.length);
    const k = (omega * omega) / g;
    const head = jensenMotions(ship, { omega, heading: Math.PI });
    const following = jensenMotions(ship, { omega, heading: 0 });
    // a hull that follows the surface ζ = A e^{−ikx cos β} pitches (bow down positive) as θ = −∂ζ/∂x = i k cos β
    expectComplexClose(head.heave, { re: 1, im: 0 }, 2e-3);
    expectComplexClose(following.heave, { re: 1, im: 0 }, 2e-3);
    expectComplexClose({ re: head.pitch.re / k, im: head.pitch.im / k }, { re: 0, im: -1 }, 2e-3);
    expectComplexClose({ re: following.pitch.re / k, im: following.pitch.im / k }, { re: 0, im: 1 }, 2e-3);
    // oblique: the slope along the ship is k cos β
    const oblique = jensenMotions(ship, { omega, heading: 135 * deg });
    expect(oblique.pitch.im / k).toBeCloseTo(Math.cos(135 * deg), 2);
  });

  it('very short waves: heave and pitch vanish at every heading', () => {
    const omega = omegaForLambdaOverL(0.03, ship.length);
    for (let hd = 0; hd < 360; hd += 15) {
      const m = jensenMotions({ ...ship, speed: 6 }, { omega, heading: hd * deg });
      expect(abs(m.heave)).toBeLessThan(1e-3);
      expect(abs(m.pitch) * ship.length).toBeLessThan(1e-3);
      // roll at zero speed (with speed, short overtaking waves can meet the roll resonance at ω_e = ω_N)
      const still = jensenMotions(ship, { omega, heading: hd * deg });
      expect(abs(still.roll)).toBeLessThan(1e-3 * ((omega * omega) / g)); // a thousandth of the wave slope
      const shorter = jensenMotions(ship, { omega: omega * 2, heading: hd * deg });
      expect(abs(shorter.roll)).toBeLessThanOrEqual(abs(still.roll));
    }
  });

  it('zero roll in head and following seas, at any speed and period', () => {
    for (const speed of [0, 7]) {
      for (const ratio of [0.5, 1, 3]) {
        const omega = omegaForLambdaOverL(ratio, ship.length);
        for (const beta of [0, Math.PI, -Math.PI, 2 * Math.PI]) {
          expect(abs(jensenMotions({ ...ship, speed }, { omega, heading: beta }).roll)).toBeLessThan(1e-15);
        }
      }
    }
  });

  it('beam seas: finite, no NaN, equal to the limit from either side, no pitch', () => {
    for (const ratio of [0.3, 1, 2, 10]) {
      const omega = omegaForLambdaOverL(ratio, ship.length);
      for (const speed of [0, 6]) {
        const p = { ...ship, speed };
        const at = jensenMotions(p, { omega, heading: Math.PI / 2 });
        const below = jensenMotions(p, { omega, heading: Math.PI / 2 - 1e-7 });
        const above = jensenMotions(p, { omega, heading: Math.PI / 2 + 1e-7 });
        for (const key of ['heave', 'pitch', 'roll'] as const) {
          expect(Number.isFinite(at[key].re) && Number.isFinite(at[key].im)).toBe(true);
          expect(close(at[key], below[key], 1e-6 * Math.max(1, abs(at[key])))).toBe(true);
          expect(close(at[key], above[key], 1e-6 * Math.max(1, abs(at[key])))).toBe(true);
        }
        expect(abs(at.pitch)).toBeLessThan(1e-15);
        expect(abs(at.roll)).toBeGreaterThan(0);
        const atStarboard = jensenMotions(p, { omega, heading: (3 * Math.PI) / 2 });
        expect(Number.isFinite(atStarboard.roll.re)).toBe(true);
      }
    }
  });

  it('long beam waves: heave → 1 with the wave crest', () => {
    const m = jensenMotions(ship, { omega: omegaForLambdaOverL(300, ship.length), heading: Math.PI / 2 });
    expectComplexClose(m.heave, { re: 1, im: 0 }, 2e-3);
  });

  it('zero frequency and zero encounter frequency stay finite', () => {
    const still = jensenMotions(ship, { omega: 0, heading: 1 });
    expectComplexClose(still.heave, { re: 1, im: 0 }, 1e-15);
    expect(abs(still.pitch) + abs(still.roll)).toBe(0);
    // following seas with the ship riding the wave: α = 0 at U = g/ω
    const omega = 0.6;
    const u = g / omega;
    const results = [u * (1 - 1e-9), u, u * (1 + 1e-9)].map((speed) => jensenMotions({ ...ship, speed }, { omega, heading: 0.3 * Math.PI / 180 }));
    for (const r of results) {
      for (const key of ['heave', 'pitch', 'roll'] as const) expect(Number.isFinite(r[key].re) && Number.isFinite(r[key].im)).toBe(true);
    }
    expect(close(results[0]!.heave, results[2]!.heave, 1e-6)).toBe(true);
  });
});

describe('jensenMotions: symmetry and phase', () => {
  it('β and 360° − β give the same heave and pitch and opposite roll', () => {
    for (const speed of [0, 4, 9]) {
      for (const ratio of [0.6, 1, 1.8, 4]) {
        const omega = omegaForLambdaOverL(ratio, ship.length);
        for (const hd of [10, 45, 80, 90, 120, 170]) {
          const a = jensenMotions({ ...ship, speed }, { omega, heading: hd * deg });
          const b = jensenMotions({ ...ship, speed }, { omega, heading: (360 - hd) * deg });
          expectComplexClose(b.heave, a.heave, 1e-12);
          expectComplexClose(b.pitch, a.pitch, 1e-14);
          expectComplexClose(b.roll, { re: -a.roll.re, im: -a.roll.im }, 1e-14);
        }
      }
    }
  });

  it('at zero speed, pitch changes sign between β and 180° − β while heave is the same', () => {
    for (const ratio of [0.8, 1.3, 3]) {
      const omega = omegaForLambdaOverL(ratio, ship.length);
      for (const hd of [0, 30, 60]) {
        const a = jensenMotions(ship, { omega, heading: hd * deg });
        const b = jensenMotions(ship, { omega, heading: (180 - hd) * deg });
        expectComplexClose(b.heave, a.heave, 1e-12);
        expectComplexClose(b.pitch, { re: -a.pitch.re, im: -a.pitch.im }, 1e-14);
      }
    }
  });

  it('long beam waves from starboard: the roll moment acts with the wave slope (roll lags the crest)', () => {
    // far below resonance the roll follows its exciting moment, which the model puts in phase with the slope −i k
    const m = jensenMotions({ ...ship, criticalDampingPercent: 0 }, { omega: 0.25, heading: Math.PI / 2 });
    expect(Math.atan2(m.roll.im, m.roll.re)).toBeLessThan(0);
    expect(Math.atan2(m.roll.im, m.roll.re)).toBeGreaterThan(-Math.PI / 2 - 0.2);
  });
});

describe('jensenMotions: roll resonance', () => {
  const lightlyDamped = { ...ship, criticalDampingPercent: 1 };
  const naturalPeriod = (2 * Math.PI * 0.4 * ship.beam) / Math.sqrt(g * ship.gmt);

  it('the roll RAO in beam seas peaks at the natural roll period 2π·0.4B/√(g GMt)', () => {
    let best = 0;
    let bestPeriod = 0;
    for (let period = 0.5 * naturalPeriod; period <= 1.5 * naturalPeriod; period += 0.001 * naturalPeriod) {
      const a = abs(jensenMotions(lightlyDamped, { omega: (2 * Math.PI) / period, heading: Math.PI / 2 }).roll);
      if (a > best) {
        best = a;
        bestPeriod = period;
      }
    }
    expect(Math.abs(bestPeriod / naturalPeriod - 1)).toBeLessThan(0.01);
  });

  it('at the natural frequency the roll lags its moment by 90°: real and negative for beam seas from starboard', () => {
    const m = jensenMotions(ship, { omega: (2 * Math.PI) / naturalPeriod, heading: Math.PI / 2 });
    expect(Math.abs(Math.abs(Math.atan2(m.roll.im, m.roll.re)) - Math.PI)).toBeLessThan(1e-9);
  });

  it('a user natural period and more damping move and lower the peak', () => {
    const tn = 14;
    const at = (p: JensenHullParams, period: number): number => abs(jensenMotions(p, { omega: (2 * Math.PI) / period, heading: Math.PI / 2 }).roll);
    const phase = jensenMotions({ ...ship, naturalRollPeriod: tn }, { omega: (2 * Math.PI) / tn, heading: Math.PI / 2 }).roll;
    expect(Math.abs(Math.abs(Math.atan2(phase.im, phase.re)) - Math.PI)).toBeLessThan(1e-9);
    expect(at({ ...ship, criticalDampingPercent: 40 }, naturalPeriod)).toBeLessThan(at({ ...ship, criticalDampingPercent: 20 }, naturalPeriod));
  });
});

describe('jensenMotions: scaling', () => {
  it('is Froude-scale invariant: heave, pitch·L and roll·L unchanged for a hull scaled by s at ω/√s and U√s', () => {
    const s = 3.7;
    for (const hd of [30, 90, 160]) {
      for (const omega of [0.35, 0.6, 0.9]) {
        const model: JensenHullParams = { ...ship, speed: 5 };
        const full: JensenHullParams = {
          ...model,
          length: model.length * s,
          beam: model.beam * s,
          draft: model.draft * s,
          gmt: model.gmt * s,
          speed: 5 * Math.sqrt(s),
        };
        const a = jensenMotions(model, { omega, heading: hd * deg });
        const b = jensenMotions(full, { omega: omega / Math.sqrt(s), heading: hd * deg });
        expectComplexClose(b.heave, a.heave, 1e-12);
        expectComplexClose({ re: b.pitch.re * s, im: b.pitch.im * s }, a.pitch, 1e-12);
        expectComplexClose({ re: b.roll.re * s, im: b.roll.im * s }, a.roll, 1e-12 + 1e-10 * abs(a.roll));
      }
    }
  });
});

describe('jensenMotions: warnings and errors', () => {
  it('clamps B/T outside the roll-damping fits with a warning, never NaN', () => {
    const warnings: HydroWarning[] = [];
    const wide = { ...ship, beam: 60, draft: 6 }; // B/T = 10
    const m = jensenMotions(wide, { omega: 0.7, heading: 1.2 }, { onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toContain('jensen.bt-clamped');
    expect(warnings[0]!.message).toMatch(/breadth\/draft ratio 10\.000 of the full-breadth prism \(B\/T\) is outside the range \[1, 6\]/);
    for (const key of ['heave', 'pitch', 'roll'] as const) expect(Number.isFinite(m[key].re) && Number.isFinite(m[key].im)).toBe(true);
    const deep = { ...ship, beam: 8, draft: 10 }; // B/T = 0.8
    const quiet: HydroWarning[] = [];
    expect(Number.isFinite(jensenMotions(deep, { omega: 0.7, heading: 1.2 }, { onWarning: (w) => quiet.push(w) }).roll.re)).toBe(true);
    expect(quiet.some((w) => w.code === 'jensen.bt-clamped' && /B\/T = 1 instead/.test(w.message))).toBe(true);
    const none: HydroWarning[] = [];
    jensenMotions(ship, { omega: 0.7, heading: 1.2 }, { onWarning: (w) => none.push(w) });
    expect(none).toEqual([]);
  });

  it('clamps a prismatic length ratio at or above Cwp with a warning', () => {
    const warnings: HydroWarning[] = [];
    const m = jensenMotions({ ...ship, prismaticLengthRatio: 0.9 }, { omega: 0.6, heading: 1 }, { onWarning: (w) => warnings.push(w) });
    expect(warnings.some((w) => w.code === 'jensen.breadth-ratio-clamped' && /Choose δ < Cwp/.test(w.message))).toBe(true);
    expect(Number.isFinite(m.roll.re)).toBe(true);
  });

  it('warns that the model is deep-water when k·h < π', () => {
    const warnings: HydroWarning[] = [];
    jensenMotions(ship, { omega: 0.4, heading: 1 }, { environment: new Environment({ depth: 30 }), onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).toEqual(['jensen.finite-depth']);
  });

  it('warns about a heading that looks like degrees and an omega that looks like a period', () => {
    const warnings: HydroWarning[] = [];
    jensenMotions(ship, { omega: 10, heading: 180 }, { onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code).sort()).toEqual(['jensen.heading-looks-like-degrees', 'jensen.omega-looks-like-period']);
    expect(warnings.find((w) => w.code === 'jensen.heading-looks-like-degrees')!.message).toMatch(/pass radians \(headingDeg · π\/180\)/);
  });

  it('throws JensenInputError naming the bad field', () => {
    const bad = (p: Partial<JensenHullParams>): unknown => {
      try {
        jensenMotions({ ...ship, ...p } as JensenHullParams, { omega: 1, heading: 0 });
      } catch (error) {
        return error;
      }
      return undefined;
    };
    const e = bad({ gmt: -0.2 }) as JensenInputError;
    expect(e).toBeInstanceOf(JensenInputError);
    expect(e.field).toBe('hullParams.gmt');
    expect(e.message).toMatch(/hullParams\.gmt must be a positive transverse metacentric height in m/);
    expect((bad({ blockCoefficient: 1.2 }) as JensenInputError).field).toBe('hullParams.blockCoefficient');
    // a box's hydrostatics give 1 + roundoff: accepted as exactly 1
    const box = { ...ship, blockCoefficient: 1 + 2e-16, waterplaneCoefficient: 1 + 2e-16 };
    expect(jensenMotions(box, { omega: 0.5, heading: 2 })).toEqual(jensenMotions({ ...ship, blockCoefficient: 1, waterplaneCoefficient: 1 }, { omega: 0.5, heading: 2 }));
    expect((bad({ length: Number.NaN }) as JensenInputError).field).toBe('hullParams.length');
    expect((bad({ prismaticLengthRatio: 1 }) as JensenInputError).field).toBe('hullParams.prismaticLengthRatio');
    expect(() => jensenMotions(ship, { omega: -1, heading: 0 })).toThrow(/wave\.omega must be a finite circular frequency ≥ 0 in rad\/s/);
    expect(() => jensenMotions(ship, { omega: 1, heading: Number.NaN })).toThrow(/wave\.heading must be a finite angle in rad/);
  });
});

describe('jensenParamsFromFloatingCondition', () => {
  const fc = { lwl: 82.8, bwl: 19.2, draft: 6, cb: 0.65, cwp: 0.82, gmt: 1.1, trim: 0, displacement: 6.3e6 };

  it('maps the floating-condition fields and keeps extras', () => {
    const p = jensenParamsFromFloatingCondition(fc, { speed: 5, criticalDampingPercent: 10 });
    expect(p).toEqual({ length: 82.8, beam: 19.2, draft: 6, blockCoefficient: 0.65, waterplaneCoefficient: 0.82, gmt: 1.1, speed: 5, criticalDampingPercent: 10 });
  });

  it('a scaled floating condition gives the Froude-scaled response', () => {
    const s = 2;
    const scaled = { ...fc, lwl: fc.lwl * s, bwl: fc.bwl * s, draft: fc.draft * s, gmt: fc.gmt * s };
    const a = jensenMotions(jensenParamsFromFloatingCondition(fc), { omega: 0.7, heading: 2 });
    const b = jensenMotions(jensenParamsFromFloatingCondition(scaled), { omega: 0.7 / Math.sqrt(s), heading: 2 });
    expectComplexClose(b.heave, a.heave, 1e-12);
    expect(abs(jensenMotions(jensenParamsFromFloatingCondition(scaled), { omega: 0.7, heading: 2 }).heave)).not.toBeCloseTo(abs(a.heave), 3);
  });

  it('names a missing field', () => {
    const { cwp: _omit, ...partial } = fc;
    expect(() => jensenParamsFromFloatingCondition(partial as unknown as typeof fc)).toThrow(/floatingCondition\.cwp must be a finite number, got undefined/);
  });
});

describe('JensenVessel: state over time (seed paper Eq. 1 with the spatial phase)', () => {
  it('in long waves the hull follows the surface at bow, stern and sides, wherever and however it is placed', () => {
    const L = ship.length;
    const wave = new RegularWave({ amplitude: 1.3, omega: omegaForLambdaOverL(300, L), heading: 0.4, phase: 0.9 });
    for (const [x0, y0, psi, speed] of [[0, 0, 0, 0], [350, -120, 2.2, 0], [-80, 40, -0.7, 6]] as const) {
      const vessel = new JensenVessel({ ...ship, speed }, wave, { x: x0, y: y0, heading: psi });
      for (const t of [0, 3.1, 17.4, 40]) {
        const pose = vessel.poseAt(t, new Float64Array(6));
        for (const [xb, yb] of [[L / 2, 0], [-L / 2, 0], [0, 0]] as const) {
          const xe = (pose[0] as number) + xb * Math.cos(psi) - yb * Math.sin(psi);
          const ye = (pose[1] as number) + xb * Math.sin(psi) + yb * Math.cos(psi);
          expect(Math.abs(vessel.verticalDisplacementAt(xb, yb, t) - wave.elevation(xe, ye, t))).toBeLessThan(0.01 * wave.amplitude);
        }
        expect(pose[5]).toBe(psi);
        expect(pose[0]).toBeCloseTo(x0 + speed * t * Math.cos(psi), 12);
        expect(pose[2]).toBeCloseTo(vessel.verticalDisplacementAt(0, 0, t), 14);
      }
    }
  });

  it('oscillates at the encounter frequency ω − kU cos β and its acceleration is −ω_e² × displacement', () => {
    const wave = new RegularWave({ amplitude: 2, period: 9, heading: Math.PI });
    const vessel = new JensenVessel({ ...ship, speed: 7 }, wave, { heading: 0 });
    const we = wave.omega + wave.k * 7;
    expect(vessel.encounterFrequency).toBeCloseTo(we, 12);
    const period = (2 * Math.PI) / we;
    for (const t of [0.3, 5]) {
      const a = vessel.poseAt(t, new Float64Array(6));
      const b = vessel.poseAt(t + period, new Float64Array(6));
      for (const i of [2, 3, 4]) expect(b[i]).toBeCloseTo(a[i] as number, 10);
      const dt = 1e-3;
      const numeric = (vessel.verticalDisplacementAt(30, 5, t + dt) - 2 * vessel.verticalDisplacementAt(30, 5, t) + vessel.verticalDisplacementAt(30, 5, t - dt)) / (dt * dt);
      expect(vessel.verticalAccelerationAt(30, 5, t)).toBeCloseTo(numeric, 3);
      const v = (vessel.verticalDisplacementAt(30, 5, t + dt) - vessel.verticalDisplacementAt(30, 5, t - dt)) / (2 * dt);
      expect(vessel.verticalVelocityAt(30, 5, t)).toBeCloseTo(v, 4);
    }
    expect(vessel.verticalAccelerationAmplitudeAt(0, 0)).toBeCloseTo(we * we * 2 * abs(vessel.motions.heave), 12);
  });

  it('point motion = heave + roll·y − pitch·x, and a new wave or hull recomputes the amplitudes', () => {
    const wave = new RegularWave({ amplitude: 1, period: 8, heading: 2 });
    const vessel = new JensenVessel(ship, wave, { heading: 0.5 });
    const m: JensenMotions = vessel.motions;
    const h = vessel.verticalTransferAt(-20, 6);
    expect(h.re).toBeCloseTo(m.heave.re + 6 * m.roll.re + 20 * m.pitch.re, 14);
    expect(h.im).toBeCloseTo(m.heave.im + 6 * m.roll.im + 20 * m.pitch.im, 14);
    vessel.setWave(wave.with({ period: 12 }));
    expect(vessel.motions).toEqual(jensenMotions(ship, { omega: (2 * Math.PI) / 12, heading: 2 - 0.5 }));
    vessel.setHull({ ...ship, gmt: 3 });
    expect(vessel.motions).toEqual(jensenMotions({ ...ship, gmt: 3 }, { omega: (2 * Math.PI) / 12, heading: 2 - 0.5 }));
    vessel.setPlacement({ heading: 2 });
    expect(abs(vessel.motions.roll)).toBeLessThan(1e-15);
    expect(vessel.relativeHeading).toBe(0);
  });

  it('translate: false keeps the origin in place with the same motions', () => {
    const wave = new RegularWave({ amplitude: 1, period: 8, heading: 2.5 });
    const moving = new JensenVessel({ ...ship, speed: 5 }, wave, { x: 10, y: 20, heading: 0.3 });
    const fixed = new JensenVessel({ ...ship, speed: 5 }, wave, { x: 10, y: 20, heading: 0.3 }, { translate: false });
    const a = moving.poseAt(12, new Float64Array(6));
    const b = fixed.poseAt(12, new Float64Array(6));
    expect([b[0], b[1]]).toEqual([10, 20]);
    for (const i of [2, 3, 4, 5]) expect(b[i]).toBe(a[i]);
  });

  it('prepareJensenHull exposes the model constants', () => {
    const hull = prepareJensenHull(ship);
    expect(hull.boxBreadth).toBeCloseTo(0.68 * 19.2, 12);
    expect(hull.breadthRatio).toBeCloseTo((0.8 - 0.6) / 0.4, 12);
    expect(hull.naturalRollFrequency).toBeCloseTo(Math.sqrt(g * 1.6) / (0.4 * 19.2), 12);
    expect(hull.length * (hull.prismaticLengthRatio * hull.area0 + (1 - hull.prismaticLengthRatio) * hull.area1)).toBeCloseTo(0.68 * 120 * 19.2 * 6, 8);
  });
});
