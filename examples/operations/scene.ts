/**
 * The 3-D scene of the operations page: the FPSO and the Suezmax drawn from their ship specs, the seabed with
 * the anchors, the spread-mooring catenaries solved quasi-statically for the FPSO's current pose, the hawsers
 * coloured by their tension, fender markers on the FPSO's side, and the ocean drawn from the same irregular sea
 * that drives the motions. Objects are created once per layout; `update` moves them and allocates nothing.
 */
import type { IrregularSea, MooringLineSpec, OceanGridEvaluator } from 'vessel-hydro';
import { CatenaryLineObject, HawserObject, MarkerObject, OceanSurface, SeabedObject, type HawserState } from 'vessel-hydro/three';
import { WATER_DEPTH } from '../imported/design.js';
import { LINE_POINTS, OffloadingState } from '../imported/offloadingState.js';
import { specShipObject } from '../imported/specHulls.js';
import type { Viewer } from '../shared/viewer.js';

/** Segments of the ocean patch along each side. */
const SEGMENTS = 160;
/** Side of the ocean patch [m]. */
export const OCEAN_SIZE = 1400;

/** What one frame shows of a coupling (hawser or fender): its two ends (earth frame) and its load / breaking load. */
export interface CouplingDraw {
  readonly positionA: ArrayLike<number>;
  readonly positionB: ArrayLike<number>;
  /** Load over the breaking (hawser) or rated (fender) load. */
  ratio: number;
}

/** Ocean heights for `OceanSurface` from one grid pass per frame (its vertex rows run from +y to −y). */
function gridElevation(sea: IrregularSea): { elevation: (x: number, y: number, t: number) => number; evaluator: OceanGridEvaluator } {
  const spacing = OCEAN_SIZE / SEGMENTS;
  const evaluator = sea.createGridEvaluator({ x0: -OCEAN_SIZE / 2, y0: OCEAN_SIZE / 2, dx: spacing, dy: -spacing, nx: SEGMENTS + 1, ny: SEGMENTS + 1 });
  return { elevation: evaluator.elevationFunction(), evaluator };
}

/** Scene objects of the operations page. */
export class OperationsScene {
  private ocean: OceanSurface | undefined;
  private lines: OffloadingState = new OffloadingState([], []);
  private readonly hawserObjects: HawserObject[] = [];
  private readonly hawserStates: HawserState[] = [];
  private anchors: MarkerObject[] = [];
  private fenderMarkers: MarkerObject[] = [];
  /** Set when a mooring line could not be drawn for the pose (the previous shape stays). */
  lineError = '';

  constructor(private readonly viewer: Viewer, hawserCount: number) {
    const sync = viewer.sync;
    sync.addStatic(new SeabedObject(WATER_DEPTH, { size: 5200, gridSpacing: 200 }));
    sync.addBody(specShipObject('fpso', { color: '#c9c9c9' }));
    sync.addBody(specShipObject('suezmax', { color: '#d8c49a' }));
    for (let i = 0; i < hawserCount; i++) {
      const object = new HawserObject();
      this.hawserObjects.push(object);
      sync.addHawser(object);
      this.hawserStates.push({ a: new Float64Array(3), b: new Float64Array(3), tensionRatio: 0, broken: true });
    }
  }

  /** Draws `sea` on the ocean patch (same components as the motions). */
  setSea(sea: IrregularSea): void {
    const grid = gridElevation(sea);
    if (this.ocean) this.ocean.elevation = grid.elevation;
    else this.viewer.sync.setOcean((this.ocean = new OceanSurface(grid.elevation, { size: OCEAN_SIZE, segments: SEGMENTS, opacity: 0.65 })));
  }

  /** The mooring lines drawn (none when the mooring is off) and the fender markers (FPSO body frame points). */
  setLayout(lines: readonly MooringLineSpec[], fenderPoints: readonly (readonly number[])[]): void {
    const sync = this.viewer.sync;
    for (const line of sync.clearLines()) line.dispose();
    for (const m of [...this.anchors, ...this.fenderMarkers]) {
      m.removeFromParent();
      m.dispose();
    }
    this.lines = new OffloadingState(lines, []);
    this.anchors = lines.map((line) => new MarkerObject(line.anchor, 12, '#ffcc00'));
    for (const marker of this.anchors) {
      sync.addLine(new CatenaryLineObject(LINE_POINTS));
      sync.addStatic(marker);
    }
    const fpso = sync.body(0);
    this.fenderMarkers = fenderPoints.map((p) => new MarkerObject([p[0]!, p[1]! - 1.5, p[2]!], 2.2, '#222222'));
    for (const m of this.fenderMarkers) fpso.add(m);
  }

  /** Moves everything to `poses` (12 numbers) at `time`; `hawsers` are the current hawser ends and loads (none: hidden). */
  update(time: number, poses: ArrayLike<number>, hawsers: readonly CouplingDraw[]): void {
    this.lines.update(poses, 0, -1);
    this.lineError = this.lines.lastError;
    for (let i = 0; i < this.hawserStates.length; i++) {
      const h = hawsers[i];
      const s = this.hawserStates[i]!;
      s.broken = !h;
      if (!h) continue;
      s.a = h.positionA;
      s.b = h.positionB;
      s.tensionRatio = h.ratio;
    }
    this.viewer.sync.update({ time, poses, lines: this.lines.lineStates, hawsers: this.hawserStates });
  }

  /** Fairlead tensions of the drawn lines [N] at the last update. */
  get lineTensions(): Float64Array {
    return this.lines.lineTensions;
  }
}
