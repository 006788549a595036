// Seed paper Sect. 5.2: one PSV in a regular wave, motions from the closed-form expressions of Jensen et al.
// (2004). Sliders for the wave and for scaling the ship in x, y, z (rebuilds hull, weights and response).
import psvText from '../specs/psv.json?raw';
import { jensenParamsFromFloatingCondition, JensenVessel, parseShipSpec, RegularWave, scaleShip, Scenario, Ship } from 'vessel-hydro';
import { derivedBoxes, OceanSurface, ShipObject } from 'vessel-hydro/three';
import { createCasePage, commonParams } from './shared/casePage.js';
import { formatNumber } from './shared/format.js';

const DEG = Math.PI / 180;
const baseSpec = parseShipSpec(JSON.parse(psvText), { fileName: 'specs/psv.json' });

const params = {
  waveAmplitude: { value: 1, min: 0, max: 5, step: 0.1, label: 'Wave amplitude [m]', folder: 'Wave' },
  wavePeriod: { value: 8, min: 3, max: 20, step: 0.5, label: 'Wave period [s]', folder: 'Wave' },
  waveHeadingDeg: { value: 135, min: 0, max: 360, step: 5, label: 'Wave heading [deg] (0 = following)', folder: 'Wave' },
  scaleX: { value: 1, min: 0.5, max: 2, step: 0.05, label: 'Scale length (x) [×]', folder: 'Ship' },
  scaleY: { value: 1, min: 0.5, max: 2, step: 0.05, label: 'Scale beam (y) [×]', folder: 'Ship' },
  scaleZ: { value: 1, min: 0.5, max: 2, step: 0.05, label: 'Scale depth (z) [×]', folder: 'Ship' },
  ...commonParams(),
};

let wave = new RegularWave({ amplitude: 1, period: 8 });
let vessel: JensenVessel | undefined;
const ocean = new OceanSurface((x, y, t) => wave.elevation(x, y, t), { size: 500, segments: 160 });
let status: ((text: string) => void) | undefined;
let scenario: Scenario | undefined;

void createCasePage({
  title: 'Single vessel, closed form',
  description: 'A platform supply vessel in a regular wave; heave, roll and pitch from closed-form expressions (Jensen et al. 2004). Scaling the ship scales its hull, objects and their lightweights, then recomputes weights, draft, GMt and the response.',
  params,
  camera: { cameraPosition: [-70, -90, 45], target: [0, 0, 0] },
  plot: {
    title: 'Motions at the body origin',
    series: [
      { channel: 'psv.heave', label: 'heave', unit: 'm', color: '#1f77b4' },
      { channel: 'psv.roll', label: 'roll', unit: 'deg', scale: 1 / DEG, color: '#d62728' },
      { channel: 'psv.pitch', label: 'pitch', unit: 'deg', scale: 1 / DEG, color: '#2ca02c' },
    ],
  },
  build(changed, p, ctx) {
    const rebuildShip = !vessel || changed.some((k) => k === 'scaleX' || k === 'scaleY' || k === 'scaleZ');
    wave = new RegularWave({ amplitude: p.waveAmplitude, period: p.wavePeriod, heading: p.waveHeadingDeg * DEG });
    if (rebuildShip) {
      // Equipment and tank lightweights scale with their boxes, so the whole ship scales consistently (a PSV
      // shrunk with its equipment kept at full mass would simply sink).
      const spec = scaleShip(baseSpec, { length: p.scaleX, beam: p.scaleY, depth: p.scaleZ }, { lightweight: 'volume' });
      const ship = new Ship(spec);
      const fc = ship.floatingCondition();
      const hullParams = jensenParamsFromFloatingCondition(fc);
      if (vessel) vessel.setHull(hullParams);
      else vessel = new JensenVessel(hullParams, wave, {}, { translate: false });
      const object = new ShipObject({ hull: spec.structure.hull, draft: fc.draft, boxes: derivedBoxes(spec) });
      for (const old of ctx.viewer.sync.clearBodies()) old.dispose();
      ctx.viewer.sync.addBody(object);
      if (!status) {
        ctx.viewer.sync.setOcean(ocean);
        status = ctx.hud.addStatus('');
      }
      status(`LWL ${fc.lwl.toFixed(1)} m, B ${fc.bwl.toFixed(1)} m, T ${fc.draft.toFixed(2)} m, GMt ${fc.gmt.toFixed(2)} m, Δ ${formatNumber(fc.displacement / 1000)} t`);
    }
    vessel!.setWave(wave);
    // The vessel is the motion model (it implements MotionModel): the scenario advances it at every clock step.
    if (scenario) {
      scenario.setModel(vessel!);
      return scenario;
    }
    scenario = new Scenario({ clock: { fixedStep: 1 / 60, maxSubSteps: 120 }, bodies: [{ name: 'psv' }], model: vessel!, record: { interval: 1 / 20, capacity: 1200 } });
    return scenario;
  },
  frame(sc, _dt, ctx) {
    ctx.viewer.sync.update({ time: sc.time, poses: sc.poses });
  },
});

