/**
 * Motions of every body of an RAO table in one regular wave (seed paper Eq. 1 with complex RAOs and the lead
 * convention of CONVENTIONS.md): each DOF moves as x_d(t) = A·Re{ξ_d e^{i(ωt + φ)}} = A|ξ_d| cos(ωt + φ + arg ξ_d)
 * about its body's placement, phase relative to the wave crest at the origin of the table's frame.
 */
import { defaultEnvironment, type Environment } from '../../environment/environment.js';
import { waveNumber } from '../../environment/waves.js';
import { VesselHydroError } from '../../errors.js';
import type { RaoTable } from '../../hydro/raoTable.js';
import { ClosedFormModel, placeMotionInto, resolvePlacements, type BodyPlacement } from '../model.js';

/** A regular wave for {@link RegularWaveResponse}: ζ(0, 0, t) = amplitude·cos(ωt + phase) at the earth origin. */
export interface RaoWave {
  /** Wave amplitude A [m]. */
  amplitude: number;
  /** Circular frequency ω [rad/s]. */
  omega: number;
  /** Propagation direction β [rad] in the earth frame (0 = along +x; following seas for a body at heading 0, π = head seas). */
  heading: number;
  /** Phase of the wave at the earth origin [rad]; default 0 (crest at the origin at t = 0). */
  phase?: number;
}

/** Options of {@link RegularWaveResponse}. */
export interface RegularWaveResponseOptions {
  /**
   * Where each body sits at rest (earth frame; one entry per body). Default: the table's `bodyOrigins` at
   * heading 0 (where the BEM run put them). The table's frame is taken to sit at body 0's placement minus its
   * table origin, rotated by body 0's heading: the wave is seen at β − ψ₀ and its phase is shifted to that frame.
   */
  placements?: readonly Readonly<BodyPlacement>[];
  /** Gravity and depth for the wave number of the phase shift (default sea water, deep). */
  environment?: Environment;
}

/**
 * A {@link MotionModel} of the N bodies of an RAO table in one regular wave (closed form: `poseAt(t)`): the table
 * is interpolated once per wave (linear in ω and heading on (Re, Im)), then each instant costs one cosine and one
 * sine. `pose` is the earth-frame pose of every body origin, placement included. Allocates nothing per call.
 */
export class RegularWaveResponse extends ClosedFormModel {
  /** Number of bodies N = dofCount / 6. */
  readonly bodyCount: number;
  /** Earth-frame pose of every body origin at {@link time} (6N values, m and rad). Updated in place. */
  readonly pose: Float64Array;
  /** Interpolated ξ per DOF at the current wave, interleaved (re, im) [m/m, rad/m]. */
  readonly rao: Float64Array;
  /** The RAO table. */
  readonly table: RaoTable;
  private currentWave: Readonly<RaoWave>;
  private readonly placements: Float64Array;
  private readonly environment: Environment;
  private readonly motions: Float64Array;
  private phaseShift = 0;

  /**
   * Interpolates `table` for `wave` and places the bodies (see {@link RegularWaveResponseOptions}).
   * @throws VesselHydroError `rao.invalid-wave` for a non-positive ω or negative amplitude, `motion.invalid-placement`
   */
  constructor(table: RaoTable, wave: Readonly<RaoWave>, options: RegularWaveResponseOptions = {}) {
    super('RegularWaveResponse');
    this.table = table;
    this.bodyCount = table.dofCount / 6;
    this.pose = new Float64Array(table.dofCount);
    this.motions = new Float64Array(table.dofCount);
    this.rao = new Float64Array(2 * table.dofCount);
    this.environment = options.environment ?? defaultEnvironment;
    this.placements = resolvePlacements(
      this.bodyCount,
      options.placements ?? table.bodyOrigins.map((o) => ({ x: o[0], y: o[1], z: o[2] })),
      'RegularWaveResponse',
    );
    this.currentWave = { ...wave };
    this.setWave(wave);
    this.reset();
  }

  /** The current wave (a copy). */
  get wave(): Readonly<RaoWave> {
    return this.currentWave;
  }

  /** Circular frequency ω of the current wave [rad/s]. */
  get omega(): number {
    return this.currentWave.omega;
  }

  /** Replaces the wave: interpolates the table again and updates `pose` at the current time. */
  setWave(wave: Readonly<RaoWave>): void {
    if (!(wave.omega > 0) || !Number.isFinite(wave.omega)) {
      throw new VesselHydroError('rao.invalid-wave', `RegularWaveResponse: wave.omega must be a positive circular frequency in rad/s, got ${wave.omega}`, { field: 'wave.omega' });
    }
    if (!(wave.amplitude >= 0) || !Number.isFinite(wave.amplitude)) {
      throw new VesselHydroError('rao.invalid-wave', `RegularWaveResponse: wave.amplitude must be a finite amplitude ≥ 0 in m, got ${wave.amplitude}`, { field: 'wave.amplitude' });
    }
    this.currentWave = { ...wave };
    const p = this.placements;
    const psi = p[3]!;
    const origin = this.table.bodyOrigins[0]!;
    const c = Math.cos(psi);
    const s = Math.sin(psi);
    // Earth position of the table frame's origin: body 0's placement minus its rotated table origin.
    const dx = p[0]! - (c * origin[0] - s * origin[1]);
    const dy = p[1]! - (s * origin[0] + c * origin[1]);
    const k = dx === 0 && dy === 0 ? 0 : waveNumber(wave.omega, this.environment.depth, this.environment.g);
    this.phaseShift = -k * (dx * Math.cos(wave.heading) + dy * Math.sin(wave.heading));
    this.table.interpolateAllInto(wave.omega, wave.heading - psi, this.rao);
    this.refreshPose();
  }

  /** Writes the earth-frame pose of every body origin at time t [s] into `out` (length 6N) and returns it. Allocates nothing. */
  poseAt(t: number, out: Float64Array): Float64Array {
    const wave = this.currentWave;
    const phase = wave.omega * t + (wave.phase ?? 0) + this.phaseShift;
    const c = wave.amplitude * Math.cos(phase);
    const s = wave.amplitude * Math.sin(phase);
    const xi = this.rao;
    const m = this.motions;
    // A·Re{(ξr + iξi)(cos φ + i sin φ)} = A(ξr cos φ − ξi sin φ)
    for (let d = 0; d < m.length; d++) m[d] = xi[2 * d]! * c - xi[2 * d + 1]! * s;
    for (let b = 0; b < this.bodyCount; b++) placeMotionInto(this.placements, b, m, out);
    return out;
  }

  /** RAO |ξ| of DOF `dof` at the current wave, per metre of wave amplitude [m/m or rad/m]. */
  raoAmplitude(dof: number): number {
    return Math.hypot(this.rao[2 * dof]!, this.rao[2 * dof + 1]!);
  }

  /** Motion amplitude A|ξ| of DOF `dof` in the current wave [m or rad]. */
  amplitude(dof: number): number {
    return this.currentWave.amplitude * this.raoAmplitude(dof);
  }
}
