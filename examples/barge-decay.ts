// Seed paper Sect. 5.4: a box barge on calm water released from an initial heave, roll and pitch; the 6-DOF
// equations of motion (Fossen 2011) are solved in real time and the motion decays through damping.
import { FossenModel, Scenario } from 'vessel-hydro';
import { BoxObject, OceanSurface } from 'vessel-hydro/three';
import { createCasePage, commonParams } from './shared/casePage.js';
import { BARGE, BARGE_HEIGHT, bargeModelCoefficients, type CoefficientSource } from './shared/barge.js';

const DEG = Math.PI / 180;
const SOURCES: readonly CoefficientSource[] = ['estimated', 'imported (.1/.hst)'];

const params = {
  initialHeave: { value: 0.5, min: -2, max: 2, step: 0.05, label: 'Initial heave [m]', folder: 'Initial state' },
  initialRollDeg: { value: 4, min: -10, max: 10, step: 0.5, label: 'Initial roll [deg]', folder: 'Initial state' },
  initialPitchDeg: { value: 1, min: -3, max: 3, step: 0.1, label: 'Initial pitch [deg]', folder: 'Initial state' },
  heaveDampingPercent: { value: 5, min: 0, max: 50, step: 1, label: 'Heave damping [% critical]', folder: 'Damping' },
  rollDampingPercent: { value: 3, min: 0, max: 50, step: 1, label: 'Roll damping [% critical]', folder: 'Damping' },
  pitchDampingPercent: { value: 5, min: 0, max: 50, step: 1, label: 'Pitch damping [% critical]', folder: 'Damping' },
  coefficients: { value: 'estimated', options: SOURCES, label: 'Coefficients', folder: 'Damping' },
  ...commonParams(),
};

let status: ((text: string) => void) | undefined;

void createCasePage({
  title: 'Barge radiation problem',
  description: 'A box barge on calm water released from an initial displacement; 6-DOF equations of motion solved in real time.',
  params,
  camera: { cameraPosition: [-110, -140, 60], target: [0, 0, -2] },
  plot: {
    title: 'Decaying motions',
    series: [
      { channel: 'barge.heave', label: 'heave', unit: 'm', color: '#1f77b4' },
      { channel: 'barge.roll', label: 'roll', unit: 'deg', scale: 1 / DEG, color: '#d62728' },
      { channel: 'barge.pitch', label: 'pitch', unit: 'deg', scale: 1 / DEG, color: '#2ca02c' },
    ],
  },
  build(changed, p, ctx) {
    const ratios = [0, 0, p.heaveDampingPercent / 100, p.rollDampingPercent / 100, p.pitchDampingPercent / 100, 0];
    const c = bargeModelCoefficients(p.coefficients as CoefficientSource, ratios);
    // The Fossen model is the motion model: it starts (and resets) at its initial state; the scenario's clock steps it.
    const model = new FossenModel({
      mass: c.mass, addedMass: c.addedMass, damping: c.damping, restoring: c.restoring, fixedStep: 0.05,
      initialState: { pose: [0, 0, p.initialHeave, p.initialRollDeg * DEG, p.initialPitchDeg * DEG, 0] },
    });
    if (!status) {
      ctx.viewer.sync.addBody(new BoxObject({ length: BARGE.length, breadth: BARGE.beam, height: BARGE_HEIGHT, draft: BARGE.draft }));
      ctx.viewer.sync.setOcean(new OceanSurface(() => 0, { size: 600, segments: 1 }));
      status = ctx.hud.addStatus('');
    }
    status(c.note);
    void changed;
    // Every change restarts the release from the new initial state.
    return new Scenario({ clock: { fixedStep: 1 / 60, maxSubSteps: 120 }, bodies: [{ name: 'barge' }], model, record: { interval: 1 / 20, capacity: 1200 } });
  },
  frame(sc, _dt, ctx) {
    ctx.viewer.sync.update({ time: sc.time, poses: sc.poses });
  },
});
