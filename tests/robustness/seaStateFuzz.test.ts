// Seeded mutations of measured-motion records given to estimateSeaState (issue 24): a channel zeroed, held constant,
// stuck, spiked (up to 1e300), scaled by 10^±150 or 40 orders below the others, a NaN or Infinity sample, times
// shifted, duplicated, reversed or scaled to microseconds, samples cut, and hostile options (speed, ranges, prior,
// segment length, band). Every outcome is either a TwinError (a VesselHydroError with a twin.* code and the field) or
// an estimate with finite, positive Hs and Tp inside its bounds, finite γ, heading and spreading, and every dropped
// channel reported — never a SpectrumError, a NaN, or Hs 0 m. Most mutations are refused by the checks in
// microseconds; the ones that reach the fit are few, so the whole set stays within seconds.
import { describe, expect, it } from 'vitest';
import { SeededRandom, TwinError, VesselHydroError, type HydroWarning } from '../../src/index.js';
import { estimateSeaState } from '../../src/twin/estimate.js';
import { synthesizeMeasurements } from '../../src/twin/synthesize.js';
import { psvTable } from '../twin/vessels.js';
import { report } from '../helpers/report.js';

const DEG = Math.PI / 180;
const table = psvTable(0);
const source = synthesizeMeasurements(table, { hs: 2, tp: 9, heading: 120 * DEG, spreading: 6, seed: 77, duration: 420, sampleInterval: 1 });
const NAMES = ['heave', 'roll', 'pitch'] as const;

type Case = { time: number[]; channels: Record<string, number[]>; options: Record<string, unknown>; what: string };

/** One or two mutations of the record or its options. */
function mutated(random: SeededRandom): Case {
  const pick = <T>(list: readonly T[]): T => list[Math.floor(random.next() * list.length)]!;
  const time = [...source.time];
  const channels: Record<string, number[]> = Object.fromEntries(NAMES.map((n) => [n, [...source.channels[n]]]));
  const options: Record<string, unknown> = { directional: false };
  const what: string[] = [];
  const count = 1 + Math.floor(random.next() * 2);
  for (let m = 0; m < count; m++) {
    const name = pick(NAMES);
    const x = channels[name]!;
    const at = Math.floor(random.next() * time.length);
    switch (Math.floor(random.next() * 12)) {
      case 0: x.fill(0); what.push(`${name} zero`); break;
      case 1: x.fill(pick([0.1, -3, 1e300])); what.push(`${name} constant`); break;
      case 2: x.fill(x[0]!, 0, Math.ceil(0.6 * x.length)); what.push(`${name} stuck`); break;
      case 3: x[at] = pick([1e300, -1e300, 1e6, Infinity, NaN]); what.push(`${name}[${at}] = ${x[at]}`); break;
      case 4: { const f = 10 ** pick([150, -150, 40, -40, 300]); for (const n of NAMES) channels[n] = channels[n]!.map((v) => v * f); what.push(`all × ${f}`); break; }
      case 5: channels[name] = x.map((v) => v * 1e-40); what.push(`${name} × 1e-40`); break;
      case 6: for (let i = 0; i < time.length; i++) time[i] = time[i]! * pick([1e-6, 1e-3, 1e3]); what.push('time scaled'); break;
      case 7: time[at] = at > 0 ? time[at - 1]! : NaN; what.push(`time[${at}] repeated`); break;
      case 8: time.reverse(); what.push('time reversed'); break;
      case 9: { const cut = Math.floor(random.next() * time.length); time.splice(cut); for (const n of NAMES) channels[n]!.splice(cut); what.push(`cut at ${cut}`); break; }
      case 10: options[pick(['speed', 'segmentLength', 'encounterMax', 'minimumDuration'])] = pick([1e6, -1e6, NaN, 0, -1, 7, 1e9, 60]); what.push(`option ${JSON.stringify(options)}`); break;
      default: options[pick(['tpRange', 'gammaRange', 'spreadingRange', 'omegaRange'])] = pick([[0, 1], [5, 2], [NaN, 3], [1, Infinity], [0.5, 40]]); what.push(`range ${JSON.stringify(options)}`); break;
    }
  }
  return { time, channels, options, what: what.join(', ') };
}

describe('estimateSeaState on mutated records', () => {
  it('60 seeded mutations: a TwinError with a twin.* code and field, or a finite sea state with its dropped channels reported', () => {
    const random = new SeededRandom(2_402_025);
    const started = performance.now();
    const tally = { estimated: 0, refused: 0, fits: 0 };
    for (let k = 0; k < 60; k++) {
      const c = mutated(random);
      const label = `case ${k}: ${c.what}`;
      const warnings: HydroWarning[] = [];
      const before = performance.now();
      try {
        const e = estimateSeaState({ time: c.time, channels: c.channels }, table, { ...c.options, onWarning: (w) => warnings.push(w) });
        tally.fits++;
        const tpRange = (c.options.tpRange as [number, number] | undefined) ?? [3, 25];
        expect(e.hs > 0 && Number.isFinite(e.hs), `${label}: hs ${e.hs}`).toBe(true);
        expect(e.tp >= tpRange[0] * (1 - 1e-12) && e.tp <= tpRange[1] * (1 + 1e-12), `${label}: tp ${e.tp}`).toBe(true);
        expect([e.gamma, e.heading, e.spreading].every(Number.isFinite), label).toBe(true);
        expect(e.diagnostics.dropped.length, label).toBe(warnings.filter((w) => w.code === 'twin.channel-dropped').length);
        expect(e.diagnostics.channels.length + e.diagnostics.dropped.length, label).toBe(3);
        tally.estimated++;
      } catch (error) {
        if (!(error instanceof VesselHydroError)) throw new Error(`${label}: ${String(error)}`);
        expect(error, label).toBeInstanceOf(TwinError);
        expect(error.code, label).toMatch(/^twin\./);
        expect(error.field, label).toBeTruthy();
        tally.refused++;
      }
      expect(performance.now() - before, `${label} took too long`).toBeLessThan(15_000);
    }
    report(`estimateSeaState fuzz: ${tally.estimated} estimated, ${tally.refused} refused in ${((performance.now() - started) / 1000).toFixed(1)} s`);
    expect(tally.estimated).toBeGreaterThan(3);
    expect(tally.refused).toBeGreaterThan(15);
    expect(performance.now() - started).toBeLessThan(40_000);
  }, 300_000);
});
