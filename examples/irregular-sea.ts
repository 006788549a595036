/**
 * Irregular seas (issue 6): a case (single vessel with closed-form motions, FPSO or side-by-side from BEM
 * RAOs) in a JONSWAP sea with optional cos^{2s} spreading and a seed. The ocean and the motions come from the
 * same wave components, so the vessels ride the waves drawn. Panels: wave and response spectra, short-term
 * statistics (spectral and of the synthesised sea), and an operability table computed in a Web Worker.
 *
 * Recipe: `params` declares the controls; `build` turns their values into a sea, a motion model and what the
 * panels show; `frame` moves the scene. The cases, the scene and the panels are modules in `./irregular/`.
 */
import { IrregularResponse, cos2sSpreading, irregularSea, jonswapSpectrum, type SeaState } from 'vessel-hydro';
import { createCasePage, commonParams } from './shared/casePage.js';
import { addPanels } from './shared/panels.js';
import { StatusLine } from './shared/statusLine.js';
import { CASE_NAMES, loadCase } from './irregular/cases.js';
import { SeaScene } from './irregular/scene.js';
import { SpectraPanel } from './irregular/spectra.js';
import { StatisticsPanel } from './irregular/statistics.js';
import { OperabilityPanel } from './irregular/operability.js';

const DEG = Math.PI / 180;

const params = {
  caseName: { value: 'FPSO (BEM)' as string, options: CASE_NAMES, label: 'Case', folder: 'Case' },
  hs: { value: 3, min: 0, max: 10, step: 0.25, label: 'Hs [m]', folder: 'Sea state' },
  tp: { value: 11, min: 4, max: 20, step: 0.5, label: 'Tp [s]', folder: 'Sea state' },
  gamma: { value: 3.3, min: 1, max: 7, step: 0.1, label: 'JONSWAP γ (1 = PM)', folder: 'Sea state' },
  waveHeadingDeg: { value: 165, min: 0, max: 360, step: 15, label: 'Wave heading [deg] (180 = head)', folder: 'Sea state' },
  spreadingS: { value: 0, min: 0, max: 10, step: 1, label: 'Spreading s, cos^2s (0 = long-crested)', folder: 'Sea state' },
  seed: { value: 1, min: 1, max: 9999, step: 1, label: 'Seed', folder: 'Sea state' },
  components: { value: 200, min: 20, max: 400, step: 10, label: 'Wave components', folder: 'Sea state' },
  rollLimitDeg: { value: 2, min: 0.5, max: 10, step: 0.5, label: 'Roll sig. amplitude limit [deg]', folder: 'Operability' },
  accelerationLimit: { value: 1.5, min: 0.2, max: 5, step: 0.1, label: 'Crane tip acc. MPM limit [m/s²]', folder: 'Operability' },
  ...commonParams(),
};

const scene = new SeaScene();
const spectra = new SpectraPanel();
const statistics = new StatisticsPanel();
const operability = new OperabilityPanel();
const status = new StatusLine();

void createCasePage({
  title: 'Irregular sea: responses and operability',
  description: 'JONSWAP sea with random phases from a seed; the ocean and all motions are sums of the same components. Spectra, 3-hour statistics and a go / no-go table.',
  params,
  camera: { cameraPosition: [-420, -330, 160], target: [0, 0, 0], far: 8000 },
  plot: {
    title: 'Body 0 motions',
    series: [
      { channel: 'vessel.heave', label: 'heave', unit: 'm', color: '#2e7d32' },
      { channel: 'vessel.roll', label: 'roll', unit: 'deg', scale: 1 / DEG, color: '#c62828' },
      { channel: 'vessel.pitch', label: 'pitch', unit: 'deg', scale: 1 / DEG, color: '#ef6c00' },
    ],
    windowSeconds: 120,
    height: 170,
  },
  async build(_changed, p, ctx) {
    // Build everything new before the scene replaces anything, so a failure keeps the running case.
    const c = await loadCase(p.caseName); // bodies, transfer function, crane point, hawser (parsed once)
    const spreading = p.spreadingS > 0 ? { spreading: cos2sSpreading(p.spreadingS) } : {};
    const seaState: SeaState = { spectrum: jonswapSpectrum({ hs: p.hs, tp: p.tp, gamma: p.gamma }), heading: p.waveHeadingDeg * DEG, ...spreading };
    const sea = irregularSea(seaState.spectrum, { count: p.components, seed: p.seed, heading: seaState.heading, ...spreading });
    // The response is the motion model; the case's body positions are its placements.
    const model = new IrregularResponse(sea, c.transfer, { dofCount: c.dofCount, placements: c.bodies.map((b) => ({ x: b.x, y: b.y })) });
    const scenario = scene.show(ctx.viewer, c, sea, model);
    const gap = c.headingsDeg.includes(p.waveHeadingDeg) || c.name !== 'side-by-side (BEM)' ? '' : ' (outside the 150–210° of the BEM data: interpolated across the gap)';
    status.show(ctx.hud, `${c.name}: ${sea.count} components, seed ${p.seed}, Hs ${p.hs} m, Tp ${p.tp} s, γ ${p.gamma}, heading ${p.waveHeadingDeg}°${gap}.`);
    statistics.show(c, seaState, sea);
    spectra.show(c.transfer, c.dofCount, seaState);
    operability.setCase(c, p);
    return scenario;
  },
  frame(sc, _dt, ctx) {
    ctx.viewer.sync.update({ time: sc.time, poses: sc.poses });
  },
}).then((ctx) => {
  addPanels(ctx.layout, { column: [spectra.panel], right: [operability.panel, statistics.panel] });
  ctx.controls.gui.folders.find((f) => f._title === 'Simulation')?.close();
  // Hook extensions for tests and users' scripts (window.vesselHydro).
  Object.assign(window.vesselHydro!, scene.hook(), statistics.hook(), operability.hook());
});
