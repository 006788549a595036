/**
 * First-order wave excitation of a Cummins model at the mean position: F(t) = r(t) Σᵢ Re{Aᵢ e^{iφᵢ} X(ωᵢ, βᵢ) e^{iωᵢt}}
 * over the components of a regular wave or an irregular sea, X by the grid rule of src/hydro/grid.ts, phases of the
 * wave at the database origin, r the wave ramp (`waveRamp`, from sea time 0). Evaluated at the half steps of the
 * integration, e^{iωt} by rotation from the previous half step (re-anchored every 64), cached in three slots.
 */
import type { HydroDatabase } from '../../hydro/database.js';
import { TransferGrid } from '../../hydro/grid.js';
import { waveRamp } from '../../environment/ramp.js';
import { RegularWave } from '../../environment/waves.js';
import { IrregularSea } from '../../environment/irregular.js';
import { phasorsInto, rotatePhasors } from '../../math/phasor.js';
import type { WarningHandler } from '../../warnings.js';
import type { DatabaseFrame } from './frame.js';
import { fail } from './options.js';

interface Component {
  omega: number;
  amplitude: number;
  direction: number;
  phase: number;
  k: number;
}

function components(waves: RegularWave | IrregularSea | undefined): Component[] {
  if (waves === undefined) return [];
  if (waves instanceof RegularWave) return [{ omega: waves.omega, amplitude: waves.amplitude, direction: waves.heading, phase: waves.phase, k: waves.k }];
  if (waves instanceof IrregularSea) return Array.from({ length: waves.count }, (_, i) => ({ omega: waves.omega[i]!, amplitude: waves.amplitude[i]!, direction: waves.direction[i]!, phase: waves.phase[i]!, k: waves.waveNumber[i]! }));
  return fail('waves', 'waves must be a RegularWave or an IrregularSea.');
}

/** The wave excitation of one model (6N DOFs, database axes) at its half-step times. */
export class WaveExcitation {
  private readonly n: number;
  private readonly count: number;
  private readonly rampDuration: number;
  private readonly omega: Float64Array;
  private readonly re: Float64Array; // [dof * count + i]
  private readonly im: Float64Array;
  private readonly rampedCos: Float64Array; // ramp · cos ωᵢt of the excitation being summed
  private readonly rampedSin: Float64Array;
  private readonly phasorCos: Float64Array;
  private readonly phasorSin: Float64Array;
  private readonly halfCos: Float64Array;
  private readonly halfSin: Float64Array;
  private phasorIndex = NaN;
  private phasorRotations = 0;
  private readonly cache: Float64Array[]; // three slots
  private readonly cacheIndex: Float64Array;

  /** One complex coefficient per component and DOF: A e^{i(φ − k(x₀ cos β + y₀ sin β))} X(ω, β − heading). */
  constructor(db: HydroDatabase, waves: RegularWave | IrregularSea | undefined, frame: DatabaseFrame, timeStep: number, rampDuration: number, onWarning: WarningHandler | undefined) {
    const n = db.dofCount;
    const list = components(waves);
    const count = list.length;
    this.n = n;
    this.count = count;
    this.rampDuration = rampDuration;
    this.omega = Float64Array.from(list, (c) => c.omega);
    this.re = new Float64Array(n * count);
    this.im = new Float64Array(n * count);
    const x = new Float64Array(2 * n);
    const grid = new TransferGrid(db, { owner: 'CumminsModel', code: 'cummins', quantity: 'excitation', ...(onWarning && { onWarning }) });
    const table = db.excitationInterleaved();
    list.forEach((c, i) => {
      // Wave at the database origin, heading relative to the database axes.
      const phase = c.phase - c.k * (frame.originX * Math.cos(c.direction) + frame.originY * Math.sin(c.direction));
      const ar = c.amplitude * Math.cos(phase);
      const ai = c.amplitude * Math.sin(phase);
      grid.interpolateInto(table, c.omega, c.direction - frame.heading, x);
      for (let d = 0; d < n; d++) {
        this.re[d * count + i] = ar * x[2 * d]! - ai * x[2 * d + 1]!;
        this.im[d * count + i] = ar * x[2 * d + 1]! + ai * x[2 * d]!;
      }
    });
    this.rampedCos = new Float64Array(count);
    this.rampedSin = new Float64Array(count);
    this.phasorCos = new Float64Array(count);
    this.phasorSin = new Float64Array(count);
    this.halfCos = new Float64Array(count);
    this.halfSin = new Float64Array(count);
    phasorsInto(this.omega, 0.5 * timeStep, null, this.halfCos, this.halfSin);
    this.cache = [new Float64Array(n), new Float64Array(n), new Float64Array(n)];
    this.cacheIndex = new Float64Array([NaN, NaN, NaN]);
  }

  /** Forgets the cached values and phasors (after a restart). */
  clear(): void {
    this.phasorIndex = NaN;
    this.cacheIndex.fill(NaN);
  }

  /** The ramped excitation at half-step index `index`, sea time `t` [s], from its cache slot (6N, database axes). */
  at(index: number, t: number): Float64Array {
    const slot = index % 3;
    const out = this.cache[slot]!;
    if (this.cacheIndex[slot] === index) return out;
    this.cacheIndex[slot] = index;
    const n = this.n;
    const count = this.count;
    if (count === 0) return out.fill(0);
    const pc = this.phasorCos;
    const ps = this.phasorSin;
    if (index === this.phasorIndex + 1 && this.phasorRotations < 64) {
      rotatePhasors(this.halfCos, this.halfSin, pc, ps);
      this.phasorRotations++;
    } else if (index !== this.phasorIndex) {
      phasorsInto(this.omega, t, null, pc, ps);
      this.phasorRotations = 0;
    }
    this.phasorIndex = index;
    const ramp = waveRamp(t, this.rampDuration);
    // Coefficients are stored DOF-major ([d·count + i]): each DOF's sum runs over contiguous components in a local.
    const re = this.re;
    const im = this.im;
    const rc = this.rampedCos;
    const rs = this.rampedSin;
    for (let i = 0; i < count; i++) {
      rc[i] = ramp * pc[i]!;
      rs[i] = ramp * ps[i]!;
    }
    for (let d = 0; d < n; d++) {
      const base = d * count;
      let sum = 0;
      for (let i = 0; i < count; i++) sum = sum + re[base + i]! * rc[i]! - im[base + i]! * rs[i]!;
      out[d] = sum;
    }
    return out;
  }
}
