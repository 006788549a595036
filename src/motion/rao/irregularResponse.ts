/**
 * Time histories of bodies in irregular seas by superposition of the sea's own components, so that the motions drawn
 * are those of the drawn ocean (transfer functions: `transferFunction.ts`; channels: `channels.ts`).
 */
import { rotatePhasors } from '../../math/phasor.js';
import type { IrregularSea } from '../../environment/irregular.js';
import { encounterFrequencyFromWaveNumber } from '../../environment/waves.js';
import { ClosedFormModel, placeMotionInto, resolvePlacements, type BodyPlacement } from '../model.js';
import { ChannelEvaluator, ResponseError, type ResponseChannel } from './channels.js';
import type { TransferFunction } from './transferFunction.js';

/** Options of `IrregularResponse`. */
export interface IrregularResponseOptions {
  /** Total DOFs of the transfer function (default 6). */
  dofCount?: number;
  /** Body heading ψ [rad] in the earth frame: component i is seen at βᵢ − ψ (default 0). */
  bodyHeading?: number;
  /**
   * Earth-frame point [m] that the transfer function's phases refer to (default the earth origin, as for
   * a multibody WAMIT run in global coordinates; for a single vessel's RAOs give its position).
   */
  origin?: { x: number; y: number };
  /** Extra channels (point motions, tensions) evaluated by `evaluateChannels`. */
  channels?: readonly ResponseChannel[];
  /**
   * Where each body sits at rest in the earth frame (one entry per body): `pose` and `poseAt` place the DOF motions
   * there (rotated by the heading). Default: every body at `origin` with heading `bodyHeading`.
   */
  placements?: readonly Readonly<BodyPlacement>[];
  /**
   * Forward speed U [m/s] along the body x axis (default 0): the phase reference point moves with the body,
   * origin + U t (cos ψ, sin ψ), so each component is felt at its encounter frequency ω − k U cos(β − ψ).
   */
  speed?: number;
}

/**
 * Time histories of all DOFs (and extra channels) of the bodies in an irregular sea, by superposition of
 * the sea's own components: ξ_d(t) = Σᵢ Re{Cᵢd e^{iω_e,ᵢ t}} with
 * Cᵢd = Aᵢ e^{i(φᵢ − kᵢ(x₀ cos βᵢ + y₀ sin βᵢ))} H_d(ωᵢ, βᵢ − ψ), the linear response to
 * ζ = Σ Aᵢ cos(ωᵢt − kᵢ·x + φᵢ) seen from the phase reference point (x₀, y₀) + U t (cos ψ, sin ψ), so that
 * ω_e,ᵢ = ωᵢ − kᵢ U cos(βᵢ − ψ) (= ωᵢ at rest). The coefficients are computed once; an instant costs 2N trigonometric
 * calls and 2N multiply–adds per output, and allocates nothing.
 * A {@link MotionModel} of dofCount / 6 bodies (closed form: `poseAt(t)`): `pose` is the earth-frame pose of each body
 * origin, the DOF motions placed at the body's placement (see {@link IrregularResponseOptions.placements}).
 */
export class IrregularResponse extends ClosedFormModel {
  /** The sea whose components drive the bodies (the same object the ocean is drawn from). */
  readonly sea: IrregularSea;
  /** Total DOFs, 6 per body. */
  readonly dofCount: number;
  /** Number of bodies N = dofCount / 6. */
  readonly bodyCount: number;
  /** Earth-frame pose of every body origin at {@link time} (6N values, m and rad). Updated in place. */
  readonly pose: Float64Array;
  /** Extra output channels, after the DOFs. */
  readonly channels: readonly ResponseChannel[];
  /** Coefficients, [output · N + i], outputs = DOFs then channels. */
  private readonly coefRe: Float64Array;
  private readonly coefIm: Float64Array;
  /** Frequency each component is felt at [rad/s]: ω, or the encounter frequency under way. */
  readonly timeOmega: Float64Array;
  private readonly cosBuf: Float64Array;
  private readonly sinBuf: Float64Array;
  private readonly one = new Float64Array(1);
  private readonly rotCos: Float64Array;
  private readonly rotSin: Float64Array;
  private lastT = NaN;
  private lastDelta = NaN;
  private rotations = 0;
  private readonly placements: Float64Array;
  private readonly motions: Float64Array;

  /** Computes the coefficients Cᵢd of every component and output once; throws ResponseError for a bad DOF count, transfer function or channel. */
  constructor(sea: IrregularSea, transfer: TransferFunction, options: IrregularResponseOptions = {}) {
    super('IrregularResponse');
    const dofCount = options.dofCount ?? 6;
    if (!Number.isInteger(dofCount) || dofCount < 1 || dofCount % 6 !== 0) throw new ResponseError(`IrregularResponse: dofCount must be a positive integer (6 per body), got ${dofCount}.`, 'dofCount');
    if (typeof transfer !== 'function') throw new ResponseError('IrregularResponse: transfer must be a function (omega, heading, dof) => Complex, e.g. (w, b, d) => raoTable.interpolate(w, b, d).');
    const psi = options.bodyHeading ?? 0;
    const x0 = options.origin?.x ?? 0;
    const y0 = options.origin?.y ?? 0;
    const speed = options.speed ?? 0;
    if (!Number.isFinite(speed)) throw new ResponseError(`IrregularResponse: speed must be finite in m/s, got ${speed}.`);
    this.sea = sea;
    this.dofCount = dofCount;
    this.bodyCount = dofCount / 6;
    this.pose = new Float64Array(dofCount);
    this.motions = new Float64Array(dofCount);
    this.placements = resolvePlacements(
      this.bodyCount,
      options.placements ?? Array.from({ length: this.bodyCount }, () => ({ x: x0, y: y0, heading: psi })),
      'IrregularResponse',
    );
    this.channels = options.channels ?? [];
    const n = sea.count;
    const outputs = dofCount + this.channels.length;
    this.coefRe = new Float64Array(outputs * n);
    this.coefIm = new Float64Array(outputs * n);
    this.cosBuf = new Float64Array(n);
    this.sinBuf = new Float64Array(n);
    this.timeOmega = new Float64Array(n);
    this.rotCos = new Float64Array(n);
    this.rotSin = new Float64Array(n);
    const evaluator = new ChannelEvaluator(transfer, this.channels, dofCount, 'IrregularResponse');
    const h = new Float64Array(2);
    for (let i = 0; i < n; i++) {
      const w = sea.omega[i]!;
      const beta = sea.direction[i]! - psi;
      const phase = sea.phase[i]! - (sea.kx[i]! * x0 + sea.ky[i]! * y0);
      const we = encounterFrequencyFromWaveNumber(w, sea.waveNumber[i]!, beta, speed);
      this.timeOmega[i] = we;
      const ar = sea.amplitude[i]! * Math.cos(phase);
      const ai = sea.amplitude[i]! * Math.sin(phase);
      for (let d = 0; d < dofCount; d++) {
        const hd = transfer(w, beta, d);
        if (!Number.isFinite(hd.re) || !Number.isFinite(hd.im)) {
          throw new ResponseError(`IrregularResponse: transfer(${w}, ${beta}, ${d}) returned a non-finite value; check the RAO table covers ω = ${w.toFixed(4)} rad/s.`);
        }
        this.coefRe[d * n + i] = ar * hd.re - ai * hd.im;
        this.coefIm[d * n + i] = ar * hd.im + ai * hd.re;
      }
      if (this.channels.length > 0) {
        evaluator.load(w, beta);
        for (let c = 0; c < this.channels.length; c++) {
          evaluator.valueInto(c, w, beta, we, h);
          const o = (dofCount + c) * n + i;
          this.coefRe[o] = ar * h[0]! - ai * h[1]!;
          this.coefIm[o] = ar * h[1]! + ai * h[0]!;
        }
      }
    }
    this.reset();
  }

  /**
   * e^{iω_e,ᵢ t} into (cosBuf, sinBuf). A fixed-step clock asks for t, t + δ, t + 2δ …: then the previous
   * phasors are rotated by cached e^{iω_e,ᵢ δ} (four multiplications instead of two trigonometric calls),
   * re-anchored on exact values every 64 steps so rounding cannot accumulate (drift < 1e-13 rad).
   */
  private phases(t: number): void {
    if (t === this.lastT) return;
    const { sea, cosBuf, sinBuf, rotCos, rotSin, timeOmega } = this;
    const n = sea.count;
    const delta = t - this.lastT;
    const sameStep = Math.abs(delta - this.lastDelta) <= 1e-12 * Math.abs(delta);
    if (sameStep && this.rotations < 64) {
      rotatePhasors(rotCos, rotSin, cosBuf, sinBuf);
      this.rotations++;
    } else {
      for (let i = 0; i < n; i++) {
        const arg = timeOmega[i]! * t;
        cosBuf[i] = Math.cos(arg);
        sinBuf[i] = Math.sin(arg);
      }
      if (!sameStep && Number.isFinite(delta)) {
        for (let i = 0; i < n; i++) {
          const arg = timeOmega[i]! * delta;
          rotCos[i] = Math.cos(arg);
          rotSin[i] = Math.sin(arg);
        }
        this.lastDelta = delta;
      }
      this.rotations = 0;
    }
    this.lastT = t;
  }

  private sum(first: number, count: number, derivative: number, out: Float64Array): void {
    const { sea, coefRe, coefIm, cosBuf, sinBuf, timeOmega } = this;
    const n = sea.count;
    for (let o = 0; o < count; o++) {
      const base = (first + o) * n;
      let value = 0;
      if (derivative === 0) {
        for (let i = 0; i < n; i++) value += coefRe[base + i]! * cosBuf[i]! - coefIm[base + i]! * sinBuf[i]!;
      } else if (derivative === 1) {
        // d/dt Re{C e^{iωt}} = Re{iω C e^{iωt}} = −ω (Cre sin + Cim cos)
        for (let i = 0; i < n; i++) value -= timeOmega[i]! * (coefRe[base + i]! * sinBuf[i]! + coefIm[base + i]! * cosBuf[i]!);
      } else {
        for (let i = 0; i < n; i++) {
          const w = timeOmega[i]!;
          value -= w * w * (coefRe[base + i]! * cosBuf[i]! - coefIm[base + i]! * sinBuf[i]!);
        }
      }
      out[o] = value;
    }
  }

  /**
   * Earth-frame pose of every body origin at time t [s] into `out` (length ≥ dofCount): the DOF motions (m, rad;
   * body axes, about each body origin) placed at each body's placement. Returns `out`; allocates nothing.
   */
  poseAt(t: number, out: Float64Array): Float64Array {
    if (out.length < this.dofCount) throw new ResponseError(`IrregularResponse.poseAt: out has ${out.length} entries, needs ${this.dofCount}.`, 'out');
    this.phases(t);
    this.sum(0, this.dofCount, 0, this.motions);
    for (let b = 0; b < this.bodyCount; b++) placeMotionInto(this.placements, b, this.motions, out);
    return out;
  }

  /**
   * Time derivatives of the DOF motions at time t [s] (body axes, about each body origin) into `out` (length ≥
   * dofCount): `derivative` 1 gives velocities [m/s, rad/s], 2 accelerations [m/s², rad/s²]. Returns `out`.
   */
  dofRatesAt(t: number, derivative: 1 | 2, out: Float64Array): Float64Array {
    if (out.length < this.dofCount) throw new ResponseError(`IrregularResponse.dofRatesAt: out has ${out.length} entries, needs ${this.dofCount}.`, 'out');
    this.phases(t);
    this.sum(0, this.dofCount, derivative, out);
    return out;
  }

  /** Values of the extra channels at time t [s] (in their units) into `out` (length ≥ channels.length). Returns `out`. */
  evaluateChannels(t: number, out: Float64Array): Float64Array {
    return this.channelsInto('evaluateChannels', t, 0, out);
  }

  /** Time derivatives of the extra channels at time t [s] into `out` (length ≥ channels.length): `derivative` 1 or 2. Returns `out`. */
  channelRatesAt(t: number, derivative: 1 | 2, out: Float64Array): Float64Array {
    return this.channelsInto('channelRatesAt', t, derivative, out);
  }

  private channelsInto(where: string, t: number, derivative: 0 | 1 | 2, out: Float64Array): Float64Array {
    if (out.length < this.channels.length) throw new ResponseError(`IrregularResponse.${where}: out has ${out.length} entries, needs ${this.channels.length}.`);
    this.phases(t);
    this.sum(this.dofCount, this.channels.length, derivative, out);
    return out;
  }

  /**
   * A time history of one output (DOF index, or dofCount + channel index) at t0, t0 + dt, … into out.
   * Returns `out`.
   */
  record(output: number, t0: number, dt: number, out: Float64Array): Float64Array {
    const outputs = this.dofCount + this.channels.length;
    if (!Number.isInteger(output) || output < 0 || output >= outputs) throw new ResponseError(`IrregularResponse.record: output must be an integer in 0 … ${outputs - 1}, got ${output}.`);
    for (let j = 0; j < out.length; j++) {
      this.phases(t0 + j * dt);
      this.sum(output, 1, 0, this.one);
      out[j] = this.one[0]!;
    }
    return out;
  }
}
