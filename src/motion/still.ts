/** The model that does not move: every body rests at its placement. */
import { VesselHydroError } from '../errors.js';
import { ClosedFormModel, placeMotionInto, resolvePlacements, type BodyPlacement } from './model.js';

const ZERO6 = new Float64Array(6);

/** A {@link MotionModel} whose bodies rest at their placements (earth frame) at every time (closed form: `poseAt(t)`). */
export class StillModel extends ClosedFormModel {
  /** Number of bodies N. */
  readonly bodyCount: number;
  /** Earth-frame pose of every body origin (6N values): its placement. */
  readonly pose: Float64Array;
  private readonly placements: Float64Array;

  /** `bodyCount` bodies at `placements` (one per body; default all at the earth origin, heading 0). */
  constructor(bodyCount: number, placements?: readonly Readonly<BodyPlacement>[]) {
    super('StillModel');
    if (!Number.isInteger(bodyCount) || bodyCount < 1) {
      throw new VesselHydroError('motion.invalid-body-count', `StillModel: bodyCount must be a positive integer, got ${bodyCount}`, { field: 'bodyCount' });
    }
    this.bodyCount = bodyCount;
    this.pose = new Float64Array(6 * bodyCount);
    this.placements = resolvePlacements(bodyCount, placements, 'StillModel');
    this.reset();
  }

  /** Writes every body's placement as its pose into `out` (6N values) and returns it; `t` [s] does not matter. */
  poseAt(_t: number, out: Float64Array): Float64Array {
    for (let b = 0; b < this.bodyCount; b++) {
      for (let d = 0; d < 6; d++) out[6 * b + d] = ZERO6[d]!;
      placeMotionInto(this.placements, b, out, out);
    }
    return out;
  }
}

