// Seed paper Sect. 5.5: the barge of Sect. 5.4 held by a spread of catenary mooring lines. The lines' quasi-static
// loads enter the 6-DOF equations of motion; each line is drawn as its catenary (resting on the seabed where it
// touches down), coloured by tension / breaking load, and disappears when it breaks.
import { earthFrameForces, FossenModel, MooringSystem, Scenario, spreadMooring } from 'vessel-hydro';
import { BoxObject, CatenaryLineObject, type LineState, MarkerObject, OceanSurface, SeabedObject } from 'vessel-hydro/three';
import type { Object3D } from 'three';
import { createCasePage, commonParams } from './shared/casePage.js';
import type { PlotSeries } from './shared/plot.js';
import { BARGE, BARGE_HEIGHT, bargeModelCoefficients } from './shared/barge.js';

const DEG = Math.PI / 180;
const LINE_POINTS = 48;
const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2', '#17becf', '#bcbd22', '#7f7f7f', '#393b79', '#637939'];

const params = {
  lineCount: { value: 4, min: 3, max: 12, step: 1, label: 'Number of lines', folder: 'Mooring' },
  azimuthOffsetDeg: { value: 45, min: 0, max: 90, step: 5, label: 'Arrangement: azimuth of line 1 [deg]', folder: 'Mooring' },
  anchorRadius: { value: 260, min: 120, max: 500, step: 10, label: 'Anchor radius [m]', folder: 'Mooring' },
  lineLength: { value: 280, min: 100, max: 600, step: 10, label: 'Line length [m]', folder: 'Mooring' },
  lineWeight: { value: 1000, min: 100, max: 5000, step: 50, label: 'Line weight in water [N/m]', folder: 'Mooring' },
  depth: { value: 50, min: 15, max: 200, step: 5, label: 'Water depth [m]', folder: 'Mooring' },
  breakingLoadKN: { value: 3000, min: 100, max: 10000, step: 50, label: 'Breaking load [kN]', folder: 'Mooring' },
  initialSurge: { value: 6, min: -20, max: 20, step: 0.5, label: 'Initial surge [m]', folder: 'Initial state' },
  initialHeave: { value: 0.3, min: -2, max: 2, step: 0.05, label: 'Initial heave [m]', folder: 'Initial state' },
  initialPitchDeg: { value: 0.5, min: -3, max: 3, step: 0.1, label: 'Initial pitch [deg]', folder: 'Initial state' },
  ...commonParams(),
};

let system: MooringSystem | undefined;
let lineObjects: CatenaryLineObject[] = [];
let lineStates: LineState[] = [];
let statics: Object3D[] = [];
let status: ((text: string) => void) | undefined;
let ocean: OceanSurface | undefined;
let statusText = '';
let shownBroken = 0;

/** Fairlead on the deck edge of the barge (body frame, on the waterplane) in direction `azimuth` [rad]. */
function deckEdgePoint(azimuth: number): number[] {
  const c = Math.cos(azimuth), s = Math.sin(azimuth);
  const t = Math.min(BARGE.length / 2 / Math.max(Math.abs(c), 1e-9), BARGE.beam / 2 / Math.max(Math.abs(s), 1e-9));
  return [t * c, t * s, 0];
}

void createCasePage({
  title: 'Moored barge',
  description: 'The box barge held by catenary mooring lines; line loads enter the 6-DOF equations of motion. Lines break above their breaking load.',
  params,
  camera: { cameraPosition: [-190, -250, 110], target: [0, 0, -20] },
  plot: { title: 'Fairlead tensions', series: [], range: 'positive' },
  build(_changed, p, ctx) {
    const n = p.lineCount;
    const fairleads = Array.from({ length: n }, (_, i) => deckEdgePoint(p.azimuthOffsetDeg * DEG + (2 * Math.PI * i) / n));
    const specs = spreadMooring({
      lineCount: n, fairleads, anchorRadius: p.anchorRadius, depth: p.depth,
      length: p.lineLength, ea: 1.2e9, weight: p.lineWeight,
    });
    const names = specs.map((_, i) => `line ${i + 1}`);
    const breakingLoad = p.breakingLoadKN * 1000;
    const sys = new MooringSystem(specs, { breakingLoad, names });
    const c = bargeModelCoefficients('estimated', [0, 0, 0.05, 0.03, 0.05, 0]);
    // Slow horizontal modes need damping too (the box formulas give none in surge, sway, yaw): 5 % of the
    // mass-based scale m·ω with ω = 0.05 rad/s, a small viscous drag.
    for (const i of [0, 1, 5]) c.damping[i]![i]! += 0.05 * (c.mass[i]![i]! + c.addedMass[i]![i]!) * 0.05;
    const initial = [p.initialSurge, 0, p.initialHeave, 0, p.initialPitchDeg * DEG, 0];
    sys.loads(initial); // solve every line once: a line too short for the anchor spread throws MooringError here
    const model = new FossenModel({
      mass: c.mass, addedMass: c.addedMass, damping: c.damping, restoring: c.restoring,
      forces: earthFrameForces(sys.addLoads), fixedStep: 0.05, coriolis: 'rigid-body',
      initialState: { pose: initial },
    });

    // Scene: replace lines, markers and seabed; the barge and the ocean are built once.
    system = sys;
    const sync = ctx.viewer.sync;
    for (const o of sync.clearLines()) o.dispose();
    for (const o of statics) o.removeFromParent();
    statics = [];
    if (!ocean) {
      const barge = new BoxObject({ length: BARGE.length, breadth: BARGE.beam, height: BARGE_HEIGHT, draft: BARGE.draft });
      sync.addBody(barge);
      ocean = new OceanSurface(() => 0, { size: 1200, segments: 1, opacity: 0.55 });
      sync.setOcean(ocean);
      status = ctx.hud.addStatus('');
    }
    const barge = sync.body(0);
    for (const old of barge.children.filter((o) => o.name === 'marker')) old.removeFromParent();
    const bed = new SeabedObject(p.depth, { size: 1400 });
    sync.addStatic(bed);
    statics.push(bed);
    lineObjects = [];
    lineStates = [];
    for (const line of sys.lines) {
      const obj = new CatenaryLineObject(LINE_POINTS);
      sync.addLine(obj);
      lineObjects.push(obj);
      lineStates.push({ anchor: line.anchor, fairlead: line.fairleadPosition, points: new Float64Array(3 * LINE_POINTS), tensionRatio: 0 });
      const anchorMarker = new MarkerObject(line.anchor, 2.5, '#444444');
      sync.addStatic(anchorMarker);
      statics.push(anchorMarker);
      barge.add(new MarkerObject(line.fairlead, 1.2));
    }

    const series: PlotSeries[] = names.map((name, i) => ({ channel: name, label: name, unit: 'kN', color: COLORS[i % COLORS.length]! }));
    ctx.plot.setSeries(series);
    const scenario = new Scenario({
      clock: { fixedStep: 1 / 60, maxSubSteps: 120 },
      bodies: [{ name: 'barge' }],
      model,
      // Reset also repairs broken lines.
      onReset: () => {
        for (const line of sys.lines) line.repair();
      },
      record: {
        interval: 1 / 10,
        capacity: 1200,
        extraChannels: names.map((name) => ({ name, unit: 'kN' })),
        sample: (sc, out) => {
          for (let i = 0; i < sys.lines.length; i++) {
            const line = sys.lines[i]!;
            if (!line.broken) line.update(sc.poses);
            out[i] = line.fairleadTension / 1000;
          }
        },
      },
    });
    statusText = `${n} lines, ${p.lineLength} m, ${p.lineWeight} N/m, breaking load ${p.breakingLoadKN} kN, depth ${p.depth} m`;
    status!(statusText);
    shownBroken = 0;
    return scenario;
  },
  frame(sc, _dt, ctx) {
    const sys = system!;
    let broken = 0;
    for (let i = 0; i < sys.lines.length; i++) {
      const line = sys.lines[i]!;
      const state = lineStates[i]!;
      if (!line.broken) line.update(sc.poses);
      state.broken = line.broken;
      if (line.broken) {
        broken++;
        continue;
      }
      line.pointsInto(LINE_POINTS, state.points as Float64Array);
      state.tensionRatio = Math.max(line.fairleadTension, line.anchorTension) / line.breakingLoad;
    }
    ctx.viewer.sync.update({ time: sc.time, poses: sc.poses, lines: lineStates });
    if (broken !== shownBroken) {
      shownBroken = broken;
      status!(broken > 0 ? `${broken} of ${sys.lines.length} lines broken (tension above the breaking load); Reset or change a parameter to restore them.` : statusText);
    }
  },
});
