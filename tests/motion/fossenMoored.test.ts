/**
 * Moored barge in the time domain: catenary loads from `src/mooring/` evaluated inside the right-hand side.
 * Acceptance: static offset = (K + C)⁻¹ F with K from `mooringStiffness` for a small force; one hour with waves
 * and 8 lines stays finite and bounded and its wave-frequency response equals the linear moored solution and
 * Capytaine's RAOs; a line above its breaking load leaves the force sum and says so.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readWamit } from '../../src/io/wamit.js';
import { spreadMooring } from '../../src/mooring/layouts.js';
import { MooringLine } from '../../src/mooring/line.js';
import { MooringSystem, mooringStiffness } from '../../src/mooring/system.js';
import { bargeCoefficients } from '../../src/motion/fossen/bargeCoefficients.js';
import { FossenModel } from '../../src/motion/fossen/model.js';
import type { LoadFunction } from '../../src/motion/model.js';
import { bemCoefficients, combineForces, earthFrameForces, regularWaveForcesFromDatabase } from '../../src/motion/fossen/forces.js';
import type { HydroWarning } from '../../src/warnings.js';

const lines = spreadMooring({
  lineCount: 8,
  fairleadRadius: 10,
  fairleadZ: -2,
  azimuthOffset: Math.PI / 8,
  anchorRadius: 400,
  depth: 60,
  length: 400,
  ea: 5.8e8,
  weight: 1076,
});

/** Steady earth-frame force [N] at the body origin. */
const steadyForce = (fx: number, fy = 0): LoadFunction => (_t, _pose, _velocity, out) => {
  out[0] = out[0]! + fx;
  out[1] = out[1]! + fy;
};

/** Geometry coefficients with heave/roll/pitch damped and surge/sway/yaw damped near critical on the mooring. */
function mooredCoefficients(): ReturnType<typeof bargeCoefficients> {
  const base = bargeCoefficients({ length: 100, beam: 20, draft: 5, kg: 6, dampingRatios: [0, 0, 0.2, 0.2, 0.2, 0] });
  const k = mooringStiffness(lines);
  for (const i of [0, 1, 5]) {
    base.damping[i]![i] = 2 * 0.8 * Math.sqrt(k[i]![i]! * (base.mass[i]![i]! + base.addedMass[i]![i]!));
  }
  return base;
}

/** Solves the 6×6 real system a x = b (Gaussian elimination with partial pivoting). */
function solve6(a: number[][], b: number[]): number[] {
  const m = a.map((row, i) => [...row, b[i]!]);
  for (let c = 0; c < 6; c++) {
    let p = c;
    for (let r = c + 1; r < 6; r++) if (Math.abs(m[r]![c]!) > Math.abs(m[p]![c]!)) p = r;
    [m[c], m[p]] = [m[p]!, m[c]!];
    for (let r = c + 1; r < 6; r++) {
      const f = m[r]![c]! / m[c]![c]!;
      for (let j = c; j < 7; j++) m[r]![j]! -= f * m[c]![j]!;
    }
  }
  const x = new Array<number>(6).fill(0);
  for (let r = 5; r >= 0; r--) {
    let s = m[r]![6]!;
    for (let j = r + 1; j < 6; j++) s -= m[r]![j]! * x[j]!;
    x[r] = s / m[r]![r]!;
  }
  return x;
}

function equilibrium(force: LoadFunction, system: MooringSystem, seconds = 900): Float64Array {
  const model = new FossenModel({ ...mooredCoefficients(), forces: earthFrameForces(system.addLoads, force) });
  model.setState({ pose: [0, 0, 0, 0, 0, 0] });
  model.advance(seconds);
  return Float64Array.from(model.pose);
}

describe('moored barge: static offset equals (K + C)⁻¹ F for a small force', () => {
  for (const [fx, fy] of [[3e4, 0], [0, 2e4], [2e4, 2e4]] as const) {
    it(`F = (${fx}, ${fy}) N`, () => {
      const c = mooredCoefficients();
      const q0 = equilibrium(steadyForce(0), new MooringSystem(lines));
      const q1 = equilibrium(steadyForce(fx, fy), new MooringSystem(lines));
      // Linearised about the unloaded equilibrium (the lines' weight pulls the barge down a little).
      const k = mooringStiffness(lines, Array.from(q0));
      const total = k.map((row, i) => row.map((v, j) => v + c.restoring[i]![j]!));
      const expected = solve6(total, [fx, fy, 0, 0, 0, 0]);
      const dx = q1[0]! - q0[0]!;
      const dy = q1[1]! - q0[1]!;
      const planar = Math.hypot(expected[0]!, expected[1]!);
      expect(Math.abs(dx - expected[0]!)).toBeLessThan(0.01 * planar);
      expect(Math.abs(dy - expected[1]!)).toBeLessThan(0.01 * planar);
      // Uncoupled estimate F/K along the force for the symmetric spread.
      if (fy === 0) expect(dx / (fx / k[0]![0]!) - 1).toBeCloseTo(expected[0]! / (fx / k[0]![0]!) - 1, 2);
    });
  }
});

describe('moored barge: dynamics with the lines inside the right-hand side', () => {
  it('surge and yaw free oscillations have the periods 2π √((M + A) / K) of mooringStiffness', () => {
    const base = bargeCoefficients({ length: 100, beam: 20, draft: 5, kg: 6, dampingRatios: [0, 0, 0.2, 0.2, 0.2, 0] });
    const q0 = equilibrium(steadyForce(0), new MooringSystem(lines));
    const k = mooringStiffness(lines, Array.from(q0));
    for (const [dof, offset] of [[0, 0.3], [5, 0.005]] as const) {
      const system = new MooringSystem(lines);
      let calls = 0;
      const counted: LoadFunction = (t, pose, velocity, out) => {
        calls++;
        system.addLoads(t, pose, velocity, out);
      };
      const model = new FossenModel({ ...base, forces: earthFrameForces(counted) });
      const start = Array.from(q0);
      start[dof] = start[dof]! + offset;
      model.setState({ pose: start });
      const samples: number[] = [];
      const dt = 0.1;
      for (let n = 0; n < 4000; n++) {
        model.advance(dt);
        samples.push(model.pose[dof]! - q0[dof]!);
      }
      // Every stage of the integrator saw fresh line loads (none frozen over a step).
      expect(calls).toBe(model.integrator.evaluations);
      const crossings: number[] = [];
      for (let n = 1; n < samples.length; n++) {
        if (samples[n - 1]! < 0 && samples[n]! >= 0) crossings.push((n - 1 + samples[n - 1]! / (samples[n - 1]! - samples[n]!)) * dt);
      }
      const measured = (crossings[crossings.length - 1]! - crossings[0]!) / (crossings.length - 1);
      const expected = 2 * Math.PI * Math.sqrt((base.mass[dof]![dof]! + base.addedMass[dof]![dof]!) / k[dof]![dof]!);
      expect(Math.abs(measured / expected - 1)).toBeLessThan(0.02);
    }
  });
});

describe('moored barge: one hour in waves with 8 lines', () => {
  it('stays finite and bounded, and its wave-frequency surge, heave and pitch equal Capytaine\'s RAOs (BEM coefficients at T = 10 s, A = 1 m, β = 135°)', () => {
    const dir = new URL('../../data/barge/', import.meta.url);
    const read = (name: string): string => readFileSync(new URL(name, dir), 'utf8');
    const db = readWamit({ '1': read('barge.1'), '3': read('barge.3'), hst: read('barge.hst') }, { baseName: 'barge' });
    const mass = (JSON.parse(read('barge.json')) as { bodies: { mass_matrix: number[][] }[] }).bodies[0]!.mass_matrix;
    const c = bemCoefficients(db, { mass, periodS: 10 });
    // Viscous roll damping, 5 % of critical (the potential damping alone is tiny in roll).
    c.damping[3]![3]! += 2 * 0.05 * Math.sqrt(c.restoring[3]![3]! * (mass[3]![3]! + c.addedMass[3]![3]!));
    const iHeading = Array.from(db.headings).findIndex((h) => Math.abs(h - (3 * Math.PI) / 4) < 1e-9);
    const waves = regularWaveForcesFromDatabase(db, { iPeriod: c.iPeriod, iHeading, amplitude: 1, rampDuration: 30 });
    const system = new MooringSystem(lines, { breakingLoad: 4.9e6 });
    const model = new FossenModel({ ...c, coriolis: 'rigid-body', forces: combineForces(earthFrameForces(system.addLoads), waves) });
    model.setState({ pose: [0, 0, 0, 0, 0, 0] });
    const max = [0, 0, 0, 0, 0, 0];
    const maxFirstHalf = [0, 0, 0, 0, 0, 0];
    // Fourier component at ω = 2π/10 s over the second half hour (180 whole periods, 10 samples per period),
    // Hann-windowed so that the slowly decaying start-up oscillation at the surge natural period does not leak in:
    // X = (2/Σw) Σ w(t) x(t) e^{−iωt}, the complex amplitude of x = Re(X e^{iωt}) against ζ(0, 0, t) = A cos ωt.
    const omega = (2 * Math.PI) / 10;
    const fourier = Array.from({ length: 6 }, () => ({ re: 0, im: 0 }));
    for (let k = 0; k < 3600; k++) {
      model.advance(1);
      if (model.time > 1800 + 1e-9) {
        const w = (2 / 900) * Math.sin((Math.PI * (model.time - 1800)) / 1800) ** 2; // 2/Σw with Σw = 900
        for (let i = 0; i < 6; i++) {
          fourier[i]!.re += w * model.pose[i]! * Math.cos(omega * model.time);
          fourier[i]!.im -= w * model.pose[i]! * Math.sin(omega * model.time);
        }
      }
      for (let i = 0; i < 6; i++) {
        const v = model.pose[i]!;
        expect(Number.isFinite(v)).toBe(true);
        max[i] = Math.max(max[i]!, Math.abs(v));
        if (k < 1800) maxFirstHalf[i] = Math.max(maxFirstHalf[i]!, Math.abs(v));
      }
    }
    expect(model.time).toBeCloseTo(3600, 9);
    expect(system.brokenLines).toHaveLength(0);
    expect(Math.hypot(max[0]!, max[1]!)).toBeLessThan(10);
    expect(max[2]).toBeLessThan(2);
    expect(Math.max(max[3]!, max[4]!)).toBeLessThan(0.2);
    expect(max[5]).toBeLessThan(0.3);
    // Bounded: the second half hour reaches no larger excursion than the first (no growth).
    for (let i = 0; i < 6; i++) expect(max[i]!).toBeLessThanOrEqual(maxFirstHalf[i]! * 1.05 + 1e-9);
    // The steady wave-frequency response is Capytaine's frequency-domain solution in barge.4 (free floating, same
    // A, B, C at 10 s; read here without the library's reader): surge, heave and pitch do not couple with the
    // viscous roll damping added above, and the lines' stiffness is small beside ω²(M + A).
    const rao = new Map<number, { re: number; im: number }>();
    for (const row of read('barge.4').split('\n')) {
      const f = row.trim().split(/\s+/).map(Number);
      if (f.length === 7 && f[0] === 10 && f[1] === 135) rao.set(f[2]! - 1, { re: f[5]!, im: f[6]! });
    }
    // Surge also feels the lines: below its natural period the mooring stiffness partly cancels the inertia. The
    // moored answer: [−ω²(M + A) + iωB + C + K] ξ = X, solved here (complex Gauss) with K = mooringStiffness.
    const kMoor = mooringStiffness(lines);
    const x = db.excitation(c.iPeriod, iHeading);
    const aug = Array.from({ length: 6 }, (_, i) => [
      ...Array.from({ length: 6 }, (_, j) => ({
        re: -omega * omega * (mass[i]![j]! + c.addedMass[i]![j]!) + c.restoring[i]![j]! + kMoor[i]![j]!,
        im: omega * c.damping[i]![j]!,
      })),
      { re: x[i]!.re, im: x[i]!.im },
    ]);
    const cmul = (a: { re: number; im: number }, b: { re: number; im: number }) => ({ re: a.re * b.re - a.im * b.im, im: a.re * b.im + a.im * b.re });
    const cdiv = (a: { re: number; im: number }, b: { re: number; im: number }) => {
      const d = b.re * b.re + b.im * b.im;
      return { re: (a.re * b.re + a.im * b.im) / d, im: (a.im * b.re - a.re * b.im) / d };
    };
    for (let col = 0; col < 6; col++) {
      let p = col;
      for (let r = col + 1; r < 6; r++) if (Math.hypot(aug[r]![col]!.re, aug[r]![col]!.im) > Math.hypot(aug[p]![col]!.re, aug[p]![col]!.im)) p = r;
      [aug[col], aug[p]] = [aug[p]!, aug[col]!];
      for (let r = 0; r < 6; r++) {
        if (r === col) continue;
        const f = cdiv(aug[r]![col]!, aug[col]![col]!);
        for (let j = col; j < 7; j++) {
          const t = cmul(f, aug[col]![j]!);
          aug[r]![j] = { re: aug[r]![j]!.re - t.re, im: aug[r]![j]!.im - t.im };
        }
      }
    }
    const moored = aug.map((row, i) => cdiv(row[6]!, row[i]!));
    const err = (a: { re: number; im: number }, b: { re: number; im: number }): number => Math.hypot(a.re - b.re, a.im - b.im) / Math.hypot(b.re, b.im);
    // Heave and pitch: the linear moored solution and Capytaine's own free-floating RAOs (the lines hardly touch
    // them), within 1 % in complex value (found: 0.1 % and 0.6 %).
    for (const dof of [2, 4]) {
      expect(err(fourier[dof]!, moored[dof]!)).toBeLessThan(0.01);
      expect(err(fourier[dof]!, rao.get(dof)!)).toBeLessThan(0.01);
    }
    // Surge: 4.8 % above the free-floating RAO, as the lines' stiffness (partly cancelling the inertia) makes it;
    // within 5 % of the linear moored solution (found: 2.6 %) — the nearly taut lines (394 m of 400 m spanned) are
    // stiffer on one side than the other over a 0.45 m oscillation, which the tangent stiffness K does not see.
    expect(Math.hypot(fourier[0]!.re, fourier[0]!.im) / Math.hypot(rao.get(0)!.re, rao.get(0)!.im)).toBeGreaterThan(1.02);
    expect(err(fourier[0]!, moored[0]!)).toBeLessThan(0.05);
  }, 120_000);
});

describe('moored barge: a line above its breaking load leaves the force sum', () => {
  it('breaks, warns once, drops from the loads, and the barge settles on the 7 others', () => {
    const pull = steadyForce(-8e5);
    // Tension line 0 (anchored ahead, azimuth 22.5°) reaches when the intact mooring holds the pull.
    const probe = new MooringSystem(lines);
    const qIntact = equilibrium(pull, probe, 600);
    const pretension = new MooringLine(lines[0]!).update([0, 0, 0, 0, 0, 0]).fairleadTension;
    const loaded = probe.lines[0]!.update(qIntact).fairleadTension;
    expect(loaded).toBeGreaterThan(1.1 * pretension);

    const warnings: HydroWarning[] = [];
    const breakingLoad = lines.map((_, i) => (i === 0 ? 0.5 * (pretension + loaded) : Infinity));
    const system = new MooringSystem(lines, { breakingLoad, onWarning: (w) => warnings.push(w) });
    const qBroken = equilibrium(pull, system, 900);

    expect(system.lines[0]!.broken).toBe(true);
    expect(system.brokenLines.map((l) => l.name)).toEqual(['line 0']);
    expect(warnings.filter((w) => w.code === 'mooring.line-broken')).toHaveLength(1);
    // The sum now equals the seven intact lines solved independently at the same pose.
    const sum = Float64Array.from(system.loads(qBroken));
    const others = new Float64Array(6);
    for (let i = 1; i < 8; i++) new MooringLine(lines[i]!).addLoads(qBroken, others);
    const scale = Math.max(...Array.from(others, Math.abs));
    for (let i = 0; i < 6; i++) expect(Math.abs(sum[i]! - others[i]!)).toBeLessThan(1e-7 * scale);
    // Without line 0 the barge drifts further astern, and the 7 lines balance the pull there.
    expect(qBroken[0]!).toBeLessThan(qIntact[0]! - 0.05);
    expect(Math.abs(sum[0]! - 8e5)).toBeLessThan(1e-3 * 8e5);
  });
});
