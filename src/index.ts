/**
 * vessel-hydro core: ship entities and hydrostatics, waves, closed-form / time-domain / frequency-domain
 * motions, catenary moorings and hawsers. Runs the same in Node and in a browser; never imports three or the DOM.
 * Each area adds its exports under its own heading below.
 */

// --- math ---
export * from './math/complex.js';
export * from './math/rotation.js';
export * from './math/matrix.js';

// --- errors and warnings ---
export * from './errors.js';
export * from './warnings.js';

// --- environment (waves, spectra) ---
export * from './environment/environment.js';
export * from './environment/random.js';
export * from './environment/spectra.js';
export * from './environment/irregular.js';
export * from './environment/waves.js';

// --- ship entities, spec I/O, hydrostatics, weights ---
export * from './ship/spec.js';
export * from './io/shipSpec.js';
export * from './ship/weight.js';
export * from './ship/Hull.js';
export * from './ship/hydrostatics.js';
export * from './ship/hullSteelWeight.js';
export * from './ship/BaseObject.js';
export * from './ship/DerivedObject.js';
export * from './ship/ShipState.js';
export * from './ship/Structure.js';
export * from './ship/Ship.js';
export * from './ship/frames.js';
export * from './ship/scale.js';

// --- closed-form motions (Jensen) and fleets ---
export * from './motion/jensen.js';
export * from './motion/fleet.js';
// --- the one motion contract, the still model, RAO responses in regular waves ---
export { hasPoseAt, ClosedFormModel, type MotionModel, type PoseAtTime, type BodyPlacement } from './motion/model.js';
export * from './motion/still.js';
export * from './motion/raoResponse.js';

// --- imported hydrodynamics: WAMIT/Nemoh/RAO readers, RAO tables, frequency solver ---
export { WamitParseError, type ParseErrorDetail } from './io/text.js';
export * from './hydro/dofs.js';
export type { AxisLookupOptions } from './hydro/axes.js';
export * from './hydro/database.js';
export * from './io/wamit.js';
export * from './io/nemoh.js';
export * from './io/raoTable.js';
export * from './math/linear.js';
export * from './hydro/massMatrix.js';
export * from './hydro/raoTable.js';
export * from './hydro/frequency.js';

// --- mooring lines, hawsers, stiffness ---
export * from './mooring/errors.js';
export * from './mooring/catenary.js';
export * from './mooring/line.js';
export * from './mooring/system.js';
export * from './mooring/layouts.js';
export * from './mooring/hawser.js';

// --- time domain (Fossen) ---
export * from './math/ode.js';
export * from './motion/fossen.js';
export * from './motion/bargeCoefficients.js';
export * from './motion/timeDomain.js';

// --- irregular seas and response statistics ---
export * from './motion/response.js';
export * from './motion/operability.js';

// --- simulation: scenario, clock, process ---
export * from './simulation/clock.js';
export * from './simulation/process.js';
export * from './simulation/scenario.js';
