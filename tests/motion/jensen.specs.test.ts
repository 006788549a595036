// The closed-form model on the real Vessel.js specifications copied into tests/fixtures/vesseljs (MIT, see its
// README; a missing file fails): from spec to floating condition to motions, as the single- and many-vessel pages do.
import { readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, it, expect } from 'vitest';
import {
  JensenFleet,
  RegularWave,
  Ship,
  jensenMotions,
  jensenParamsFromFloatingCondition,
  parseShipSpec,
  type HydroWarning,
  type JensenHullParams,
} from '../../src/index.js';

const folder = fileURLToPath(new URL('../fixtures/vesseljs/', import.meta.url));
const files = readdirSync(folder).filter((f) => f.endsWith('.json'));

describe('jensenMotions on Vessel.js specifications', () => {
  it('has the three fixture files', () => expect([...files].sort()).toEqual(['PX121.json', 'blockCase.json', 'gunnerus.json']));
  for (const name of files) {
    it(`${name}: finite motions at every heading and period, heave → 1 and pitch → slope in long waves, roll resonance phase at T_N`, () => {
      const spec = parseShipSpec(JSON.parse(readFileSync(folder + name, 'utf8')), { fileName: name });
      const ship = new Ship(spec);
      const fc = ship.floatingCondition();
      expect(fc.gmt).toBeGreaterThan(0); // all three fixtures are stable at their design state (a roll period exists)
      const ratio = spec.structure.hull.attributes.prismaticLengthRatio;
      const params: JensenHullParams = jensenParamsFromFloatingCondition(fc, {
        prismaticLengthRatio: typeof ratio === 'number' && ratio < fc.cwp ? ratio : undefined,
        criticalDampingPercent: 2,
      });
      const warnings: HydroWarning[] = [];
      const onWarning = (w: HydroWarning): void => void warnings.push(w);
      for (let period = 3; period <= 30; period += 1.5) {
        for (let hd = 0; hd < 360; hd += 22.5) {
          const m = jensenMotions({ ...params, speed: 5 }, { omega: (2 * Math.PI) / period, heading: (hd * Math.PI) / 180 }, { onWarning });
          for (const v of [m.heave.re, m.heave.im, m.pitch.re, m.pitch.im, m.roll.re, m.roll.im]) expect(Number.isFinite(v)).toBe(true);
        }
      }
      expect(warnings.every((w) => w.code.startsWith('jensen.'))).toBe(true);
      const long = Math.sqrt((9.81 * 2 * Math.PI) / (300 * fc.lwl));
      const head = jensenMotions(params, { omega: long, heading: Math.PI });
      expect(Math.hypot(head.heave.re - 1, head.heave.im)).toBeLessThan(5e-3);
      expect(head.pitch.im / ((long * long) / 9.81)).toBeCloseTo(-1, 2);
      // At the natural roll frequency the restoring and inertia cancel: roll lags its moment (−i in beam seas
      // from starboard) by 90°, i.e. it is real and negative. (Where the peak of |roll| lies also depends on how
      // fast the fitted excitation falls with period, so it is checked on a generic hull in jensen.test.ts.)
      const tn = (2 * Math.PI * 0.4 * fc.bwl) / Math.sqrt(9.81 * fc.gmt);
      const atResonance = jensenMotions(params, { omega: (2 * Math.PI) / tn, heading: Math.PI / 2 }).roll;
      expect(Math.abs(Math.abs(Math.atan2(atResonance.im, atResonance.re)) - Math.PI)).toBeLessThan(1e-9);
      const fleet = new JensenFleet([{ x: 0, y: 0, heading: 0, hull: params }, { x: 200, y: 0, heading: 1, hull: params }], new RegularWave({ amplitude: 1, period: 9, heading: 2 }));
      for (const v of fleet.poseAt(3.5, fleet.pose)) expect(Number.isFinite(v)).toBe(true);
    });
  }
});
