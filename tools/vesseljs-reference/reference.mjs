// Computes reference weights, drafts and hydrostatics by running the real Vessel.js (shiplab/vesseljs, MIT) in Node.
// Vessel.js is not part of this project: fetch it yourself and point VESSELJS at its `source/jsm` folder, e.g.
//   git clone https://github.com/shiplab/vesseljs /tmp/vesseljs   (reference run: commit f5af042)
//   echo '{"type":"module"}' > /tmp/vesseljs/source/package.json
//   VESSELJS=/tmp/vesseljs/source/jsm node tools/vesseljs-reference/reference.mjs tests/fixtures/vesseljs \
//     > tests/ship/fixtures/vesseljs-reference.json
// Load states: the design state, every tank empty (common fullness 0), every tank full (common fullness 1), and for
// PX121 one tank (Tank3) overridden by id to 0.9 on top of the design state.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const root = process.env.VESSELJS;
if (!root) throw new Error('Set VESSELJS to the source/jsm folder of a Vessel.js checkout.');
const { Ship } = await import(pathToFileURL(path.join(root, 'ship/Ship.js')).href);
const { ShipState } = await import(pathToFileURL(path.join(root, 'ship/ShipState.js')).href);
const write = process.stdout.write.bind(process.stdout);
console.log = () => {}; // Vessel.js logs cache use on every call
console.warn = () => {};

const dir = process.argv[2];
const out = { source: 'shiplab/vesseljs source/jsm (commit f5af042), run in Node by tools/vesseljs-reference/reference.mjs', specs: {} };
for (const file of ['PX121.json', 'gunnerus.json', 'blockCase.json']) {
  const spec = JSON.parse(fs.readFileSync(path.join(dir, file), 'utf8'));
  const ship = new Ship(spec);
  const states = {
    design: ship.designState.getSpecification(),
    empty: { ...ship.designState.getSpecification(), objectOverrides: { common: { fullness: 0 } } },
    full: { ...ship.designState.getSpecification(), objectOverrides: { common: { fullness: 1 } } },
  };
  if (file === 'PX121.json') {
    const s = JSON.parse(JSON.stringify(ship.designState.getSpecification()));
    s.objectOverrides.derivedByID = { Tank3: { fullness: 0.9 } };
    states.tank3 = s;
  }
  const results = {};
  for (const [name, stateSpec] of Object.entries(states)) {
    const state = new ShipState(JSON.parse(JSON.stringify(stateSpec)));
    const w = ship.getWeight(state);
    const draft = ship.calculateDraft(state);
    const h = ship.structure.hull.calculateAttributesAtDraft(draft);
    results[name] = {
      state: stateSpec,
      mass: w.mass,
      cg: w.cg,
      draft,
      hydrostatics: { volume: h.Vs, lcb: h.LCB, kb: h.KB, bmt: h.BMt, bml: h.BMl, waterplaneArea: h.Awp, lcf: h.LCF, lwl: h.LWL, bwl: h.BWL, cwp: h.Cwp, wettedArea: h.As },
    };
  }
  const structure = ship.structure.getWeight(ship.designState);
  const hull = ship.structure.hull.getWeight(ship.designState);
  out.specs[file] = { structure, hullSteel: hull, states: results };
}
write(JSON.stringify(out, null, 1) + '\n');
