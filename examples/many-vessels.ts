// Seed paper Sect. 5.3: up to 100 vessels in one regular wave, each with its own closed-form response (Jensen
// et al. 2004), no interaction between them. Random layout and headings from a seed; extra ship specs can be
// uploaded (a bad file shows an error and leaves the fleet as it was).
import psvText from '../specs/psv.json?raw';
import bargeText from '../specs/barge.json?raw';
import type { Group } from 'three';
import { type FleetVessel, JensenFleet, type JensenHullParams, jensenParamsFromFloatingCondition, parseShipSpec, RegularWave, Scenario, Ship, type ShipSpec, VesselHydroError } from 'vessel-hydro';
import { derivedBoxes, OceanSurface, ShipObject } from 'vessel-hydro/three';
import { createCasePage, commonParams } from './shared/casePage.js';
import { createUpload } from './shared/upload.js';

const DEG = Math.PI / 180;
const SPACING = 160; // m between layout cells

/** A ship type of the fleet: its name, closed-form particulars and a scene template (cloned per vessel). */
interface VesselType {
  name: string;
  hull: JensenHullParams;
  template: Group;
  length: number;
}

/** Builds a vessel type from a spec, or throws a message naming the file. Nothing is changed on failure. */
function vesselType(spec: ShipSpec, fallbackName: string): VesselType {
  const ship = new Ship(spec);
  const fc = ship.floatingCondition();
  const hull = jensenParamsFromFloatingCondition(fc);
  const template = new ShipObject({ hull: spec.structure.hull, draft: fc.draft, boxes: derivedBoxes(spec) });
  const named = (spec.attributes as { name?: unknown } | undefined)?.name;
  return { name: typeof named === 'string' ? named : fallbackName, hull, template, length: spec.structure.hull.attributes.LOA };
}

const baseTypes = [
  vesselType(parseShipSpec(JSON.parse(psvText), { fileName: 'specs/psv.json' }), 'psv'),
  vesselType(parseShipSpec(JSON.parse(bargeText), { fileName: 'specs/barge.json' }), 'barge'),
];
const uploaded: VesselType[] = [];

/** Small deterministic PRNG (mulberry32) so a seed in the URL gives the same layout again. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const params = {
  vessels: { value: 12, min: 1, max: 100, step: 1, label: 'Number of vessels', folder: 'Fleet' },
  layoutSeed: { value: 1, min: 1, max: 999, step: 1, label: 'Layout seed (random positions, headings)', folder: 'Fleet' },
  waveAmplitude: { value: 1, min: 0, max: 5, step: 0.1, label: 'Wave amplitude [m]', folder: 'Wave' },
  wavePeriod: { value: 9, min: 3, max: 20, step: 0.5, label: 'Wave period [s]', folder: 'Wave' },
  waveHeadingDeg: { value: 150, min: 0, max: 360, step: 5, label: 'Wave heading [deg] (0 = following)', folder: 'Wave' },
  ...commonParams(),
};

let wave = new RegularWave({ amplitude: 1, period: 9 });
let fleet: JensenFleet | undefined;
let scenario: Scenario | undefined;
let ocean: OceanSurface | undefined;
let status: ((text: string) => void) | undefined;
let layoutKey = '';
let oceanSize = 0;

/** The fleet's vessels: the chosen number of base-type vessels plus one per uploaded spec, on a jittered grid. */
function layout(count: number, seed: number): { vessels: FleetVessel[]; types: VesselType[] } {
  const total = count + uploaded.length;
  const side = Math.ceil(Math.sqrt(total));
  const rnd = random(seed);
  const cells = Array.from({ length: side * side }, (_, i) => i);
  for (let i = cells.length - 1; i > 0; i--) {
    const j = Math.floor(rnd() * (i + 1));
    [cells[i], cells[j]] = [cells[j]!, cells[i]!];
  }
  const types: VesselType[] = [];
  for (let i = 0; i < count; i++) types.push(baseTypes[i % 3 === 2 ? 1 : 0]!);
  types.push(...uploaded);
  const vessels = types.map((type, i) => {
    const cell = cells[i]!;
    const jitter = (SPACING - type.length) * 0.3;
    return {
      x: ((cell % side) - (side - 1) / 2) * SPACING + (rnd() - 0.5) * jitter,
      y: (Math.floor(cell / side) - (side - 1) / 2) * SPACING + (rnd() - 0.5) * jitter,
      heading: rnd() * 2 * Math.PI,
      hull: type.hull,
    };
  });
  return { vessels, types };
}

const page = createCasePage({
  title: 'Many vessels, closed form',
  description: 'Up to 100 vessels in one regular wave, each with its own closed-form response; upload more ship specs (.json).',
  params,
  camera: { cameraPosition: [-420, -520, 330], target: [0, 0, 0] },
  plot: {
    title: 'Motions of vessel 1',
    series: [
      { channel: 'vessel 1.heave', label: 'heave', unit: 'm', color: '#1f77b4' },
      { channel: 'vessel 1.roll', label: 'roll', unit: 'deg', scale: 1 / DEG, color: '#d62728' },
      { channel: 'vessel 1.pitch', label: 'pitch', unit: 'deg', scale: 1 / DEG, color: '#2ca02c' },
    ],
  },
  build(changed, p, ctx) {
    wave = new RegularWave({ amplitude: p.waveAmplitude, period: p.wavePeriod, heading: p.waveHeadingDeg * DEG });
    const key = `${p.vessels}/${p.layoutSeed}/${uploaded.length}`;
    if (fleet && scenario && key === layoutKey) {
      fleet.setWave(wave);
      return scenario;
    }
    void changed;
    const { vessels, types } = layout(p.vessels, p.layoutSeed);
    // The fleet is the motion model (it implements MotionModel); each vessel's x, y, heading is its placement.
    const next = new JensenFleet(vessels, wave, { translate: false });
    const names = types.map((type, i) => (i === 0 ? 'vessel 1' : `vessel ${i + 1} (${type.name})`));
    const sc = new Scenario({
      clock: { fixedStep: 1 / 60, maxSubSteps: 120 },
      bodies: names.map((name) => ({ name })), model: next, record: { interval: 1 / 20, capacity: 1200 }, startTime: scenario?.time ?? 0,
    });
    // Commit the new fleet only now that every part was built.
    fleet = next;
    scenario = sc;
    layoutKey = key;
    const sync = ctx.viewer.sync;
    sync.clearBodies();
    for (const type of types) sync.addBody(type.template.clone());
    const extent = Math.ceil(Math.sqrt(types.length)) * SPACING + 300;
    if (!ocean || oceanSize < extent) {
      ocean?.dispose();
      oceanSize = extent;
      ocean = new OceanSurface((x, y, t) => wave.elevation(x, y, t), { size: extent, segments: Math.min(256, Math.ceil(extent / 6)) });
      sync.setOcean(ocean);
    }
    status ??= ctx.hud.addStatus('');
    status(`${types.length} vessels (${uploaded.length} uploaded); wavelength ${wave.wavelength.toFixed(0)} m`);
    return sc;
  },
  frame(sc, _dt, ctx) {
    ctx.viewer.sync.update({ time: sc.time, poses: sc.poses });
  },
});

void page.then((ctx) => {
  const upload = createUpload({
    label: 'Add a ship specification (Vessel.js .json, ≤ 50 MB)',
    accept: ['.json'],
    onFile: async (text, fileName) => {
      let json: unknown;
      try {
        json = JSON.parse(text);
      } catch (e) {
        throw new VesselHydroError('upload.invalid-json', `${fileName}: not valid JSON (${e instanceof Error ? e.message : String(e)}); the fleet is unchanged.`, { fileName, cause: e });
      }
      let type: VesselType;
      try {
        const spec = parseShipSpec(json, { fileName });
        type = vesselType(spec, fileName.replace(/\.json$/i, ''));
      } catch (e) {
        const message = e instanceof Error ? e.message : String(e);
        const code = e instanceof VesselHydroError ? e.code : 'upload.invalid-spec';
        throw new VesselHydroError(code, `${message.includes(fileName) ? '' : `${fileName}: `}${message} The fleet is unchanged.`, { fileName, cause: e });
      }
      uploaded.push(type);
      layoutKey = '';
      try {
        await ctx.controls.refresh(['vessels']);
      } catch (e) {
        uploaded.pop();
        layoutKey = '';
        await ctx.controls.refresh(['vessels']);
        throw e;
      }
      return `${fileName}: added "${type.name}" to the fleet.`;
    },
  });
  ctx.hud.element.appendChild(upload.element);
});
