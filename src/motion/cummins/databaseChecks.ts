/**
 * What a {@link CumminsModel} checks of its database before it builds anything (issue 24): the radiation table is
 * checked where the kernels and fits read it (`radiationSamples`: finite added mass and damping, no DOF whose damping
 * is negative over the band); here the rest of what the equations of motion use — finite restoring and excitation —
 * and a warning for diagonal damping that is negative at some periods (a BEM artefact the state-space fit takes as
 * zero but the convolution uses as it is).
 */
import { VesselHydroError } from '../../errors.js';
import type { HydroDatabase } from '../../hydro/database.js';
import { dofLabel } from '../../hydro/dofs.js';
import type { WarningHandler } from '../../warnings.js';
import { radiationSamples } from '../radiation/samples.js';

/** Throws `cummins.invalid-database` for the first non-finite restoring or excitation value, naming the entry (and period, heading). */
function checkFiniteExcitation(db: HydroDatabase): void {
  const n = db.dofCount;
  const restoring = db.restoringRowMajor();
  for (let e = 0; e < n * n; e++) {
    if (!Number.isFinite(restoring[e]!)) {
      const i = Math.floor(e / n);
      throw new VesselHydroError('cummins.invalid-database', `CumminsModel: restoring ${dofLabel(i, n)} – ${dofLabel(e - i * n, n)} is ${restoring[e]}; the restoring matrix must be finite.`, { field: `database.restoring[${i}][${e - i * n}]` });
    }
  }
  const excitation = db.excitationInterleaved();
  const perPeriod = 2 * n * db.headings.length;
  for (let k = 0; k < excitation.length; k++) {
    if (Number.isFinite(excitation[k]!)) continue;
    const ip = Math.floor(k / perPeriod);
    const ih = Math.floor((k - ip * perPeriod) / (2 * n));
    const dof = Math.floor((k - ip * perPeriod - ih * 2 * n) / 2);
    throw new VesselHydroError('cummins.invalid-database', `CumminsModel: the excitation of ${dofLabel(dof, n)} at period ${db.periods[ip]!.toPrecision(6)} s, heading ${((db.headings[ih]! * 180) / Math.PI).toPrecision(4)}° is ${excitation[k]}; every excitation value must be finite.`, { field: `database.excitation[${ip}][${ih}][${dof}]` });
  }
}

/**
 * Warns `cummins.negative-damping` once per DOF whose diagonal damping is below zero (beyond 10⁻⁶ of its largest
 * value) at some periods, naming how many and the most negative one; `memory` says what the model does with them.
 */
function warnNegativeDamping(db: HydroDatabase, memory: 'state-space' | 'convolution', onWarning: WarningHandler): void {
  const n = db.dofCount;
  for (let d = 0; d < n; d++) {
    let largest = 0;
    for (let ip = 0; ip < db.periods.length; ip++) largest = Math.max(largest, Math.abs(db.dampingRowMajor(ip)[d * n + d]!));
    let count = 0;
    let worst = 0;
    let at = 0;
    for (let ip = 0; ip < db.periods.length; ip++) {
      const value = db.dampingRowMajor(ip)[d * n + d]!;
      if (value < -1e-6 * largest) count++;
      if (value < worst) {
        worst = value;
        at = db.periods[ip]!;
      }
    }
    if (count === 0) continue;
    const effect = memory === 'state-space' ? 'the state-space fit takes it as zero there' : 'the convolution kernel uses it as it is, so the run may gain energy near those periods (the state-space memory takes it as zero)';
    onWarning({ code: 'cummins.negative-damping', message: `CumminsModel: the radiation damping of ${dofLabel(d, n)} is negative at ${count} of ${db.periods.length} periods (down to ${worst.toExponential(3)} at ${at.toPrecision(4)} s), usually a BEM artefact near irregular frequencies; ${effect}.` });
  }
}

/**
 * The database checks of a {@link CumminsModel} (module comment), before any kernel or fit is computed.
 * @throws VesselHydroError `cummins.invalid-database` naming the entry and period, `cummins.negative-damping`, and
 *   the other errors of `radiationSamples` (too few periods, a damping peak outside the band)
 */
export function checkCumminsDatabase(db: HydroDatabase, memory: 'state-space' | 'convolution', onWarning: WarningHandler): void {
  radiationSamples(db);
  checkFiniteExcitation(db);
  warnNegativeDamping(db, memory, onWarning);
}
