import { describe, it, expect } from 'vitest';
import { JensenFleet, JensenInputError, JensenVessel, RegularWave, jensenMotions, type FleetVessel, type HydroWarning, type JensenHullParams } from '../../src/index.js';
import { FLEET_POSE_STRIDE } from '../../src/motion/jensen/fleet.js';

const base: JensenHullParams = { length: 90, beam: 16, draft: 5.2, blockCoefficient: 0.66, waterplaneCoefficient: 0.8, gmt: 1.3 };

/** Deterministic pseudo-random fleet (LCG), so the test is reproducible. */
function makeFleet(n: number): FleetVessel[] {
  let state = 12345;
  const rand = (): number => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return state / 2147483648;
  };
  const vessels: FleetVessel[] = [];
  for (let i = 0; i < n; i++) {
    const s = 0.5 + rand();
    vessels.push({
      x: (rand() - 0.5) * 2000,
      y: (rand() - 0.5) * 2000,
      heading: rand() * 2 * Math.PI,
      speed: rand() * 8,
      hull: { ...base, length: base.length * s, beam: base.beam * s, draft: base.draft * s, gmt: base.gmt * s, criticalDampingPercent: 10 + 20 * rand() },
    });
  }
  return vessels;
}

describe('JensenFleet', () => {
  const wave = new RegularWave({ amplitude: 1.5, period: 9, heading: 2.1, phase: 0.4 });
  const vessels = makeFleet(25);

  it('writes the same poses as independent JensenVessel objects, 6 values per vessel', () => {
    const fleet = new JensenFleet(vessels, wave);
    const singles = vessels.map((v) => new JensenVessel({ ...v.hull, speed: v.speed }, wave, { x: v.x, y: v.y, heading: v.heading }));
    for (const t of [0, 2.5, 33.3]) {
      const poses = fleet.poseAt(t, fleet.pose);
      expect(poses).toBe(fleet.pose);
      expect(poses.length).toBe(FLEET_POSE_STRIDE * vessels.length);
      singles.forEach((single, i) => {
        const p = single.poseAt(t, new Float64Array(6));
        for (let j = 0; j < 6; j++) expect(poses[6 * i + j]).toBeCloseTo(p[j] as number, 12);
      });
    }
  });

  it('amplitudes are jensenMotions at each vessel’s relative heading, and a wave change recomputes all of them', () => {
    const fleet = new JensenFleet(vessels, wave);
    const check = (w: RegularWave): void => {
      vessels.forEach((v, i) => {
        const m = jensenMotions({ ...v.hull, speed: v.speed }, { omega: w.omega, heading: w.heading - v.heading });
        const a = fleet.amplitudes;
        expect([a[6 * i], a[6 * i + 1], a[6 * i + 2], a[6 * i + 3], a[6 * i + 4], a[6 * i + 5]]).toEqual([
          m.heave.re, m.heave.im, m.pitch.re, m.pitch.im, m.roll.re, m.roll.im,
        ]);
        expect(fleet.encounterFrequencies[i]).toBeCloseTo(w.omega - w.k * (v.speed ?? 0) * Math.cos(w.heading - v.heading), 12);
      });
    };
    check(wave);
    const next = wave.with({ period: 13, heading: 0.3 });
    fleet.setWave(next);
    expect(fleet.wave).toBe(next);
    check(next);
  });

  it('heave follows the surface at each vessel in long waves; yaw is the heading', () => {
    const long = new RegularWave({ amplitude: 1, omega: Math.sqrt((9.81 * 2 * Math.PI) / 30000), heading: 1 });
    const fleet = new JensenFleet(vessels, long);
    const poses = fleet.poseAt(100, fleet.pose);
    vessels.forEach((v, i) => {
      expect(poses[6 * i + 2]).toBeCloseTo(long.elevation(poses[6 * i] as number, poses[6 * i + 1] as number, 100), 2);
      expect(poses[6 * i + 5]).toBe(v.heading);
      expect(poses[6 * i]).toBeCloseTo(v.x + (v.speed ?? 0) * 100 * Math.cos(v.heading), 9);
    });
  });

  it('setVessel replaces one vessel; translate: false keeps positions', () => {
    const fleet = new JensenFleet(vessels, wave, { translate: false });
    fleet.setVessel(3, { x: 5, y: 6, heading: wave.heading, speed: 0, hull: base });
    const poses = fleet.poseAt(50, fleet.pose);
    expect([poses[18], poses[19], poses[23]]).toEqual([5, 6, wave.heading]);
    expect(Math.abs(poses[21] as number)).toBeLessThan(1e-12); // following seas: no roll
    expect(poses[6]).toBe(vessels[1]!.x);
    expect(() => fleet.setVessel(25, vessels[0]!)).toThrow(/index must be an integer in \[0, 24\]/);
  });

  it('point displacement and acceleration of a vessel', () => {
    const fleet = new JensenFleet(vessels, wave);
    const single = new JensenVessel({ ...vessels[7]!.hull, speed: vessels[7]!.speed }, wave, { x: vessels[7]!.x, y: vessels[7]!.y, heading: vessels[7]!.heading });
    expect(fleet.verticalDisplacementAt(7, 30, -4, 12)).toBeCloseTo(single.verticalDisplacementAt(30, -4, 12), 12);
    expect(fleet.verticalAccelerationAt(7, 30, -4, 12)).toBeCloseTo(single.verticalAccelerationAt(30, -4, 12), 10);
  });

  it('names the vessel and field of bad input, and tags warnings with the vessel', () => {
    const bad = [...vessels.slice(0, 2), { ...vessels[2]!, hull: { ...base, gmt: 0 } }];
    try {
      new JensenFleet(bad, wave);
      throw new Error('expected a JensenInputError');
    } catch (error) {
      expect(error).toBeInstanceOf(JensenInputError);
      expect((error as JensenInputError).field).toBe('vessels[2].hull.gmt');
      expect((error as Error).message).toMatch(/^JensenFleet: vessels\[2\]: jensenMotions: hullParams\.gmt must be a positive/);
    }
    expect(() => new JensenFleet([{ ...vessels[0]!, heading: Number.NaN }], wave)).toThrow(/vessels\[0\]\.heading must be a finite number/);
    const warnings: HydroWarning[] = [];
    new JensenFleet([vessels[0]!, { ...vessels[1]!, hull: { ...base, beam: 50 } }], wave, { onWarning: (w) => warnings.push(w) });
    expect(warnings.length).toBeGreaterThan(0);
    expect(warnings.every((w) => w.code === 'jensen.bt-clamped' && w.message.startsWith('vessels[1]: '))).toBe(true);
  });
});
