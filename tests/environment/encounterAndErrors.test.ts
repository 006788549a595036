/**
 * Encounter frequency computed in one place (environment/waves.ts) with g and depth from the Environment, and the
 * environment layer's errors as VesselHydroErrors with stable codes and fields.
 */
import { describe, expect, it } from 'vitest';
import { Environment, JensenVessel, RandomSeedError, RegularWave, SeededRandom, SpectrumError, VesselHydroError, WaveParameterError, bretschneiderSpectrum, encounterFrequency, jonswapSpectrum, waveNumber, type HydroWarning } from '../../src/index.js';
import { encounterFrequencyFromWaveNumber } from '../../src/environment/waves.js';
import { jensenEncounterFrequency } from '../../src/motion/jensen/motions.js';
import { thrown } from '../helpers/thrown.js';

describe('encounter frequency, one formula', () => {
  it('ω_e = ω − k U cos β with k from the Environment (deep and finite depth, other g)', () => {
    // Head seas (β = π) at 5 m/s, ω = 0.8 rad/s, deep water: ω_e = 0.8 + 0.64/9.81·5.
    expect(encounterFrequency(0.8, Math.PI, 5)).toBeCloseTo(0.8 + (0.64 / 9.81) * 5, 14);
    const shallow = new Environment({ depth: 12, g: 9.80665 });
    expect(encounterFrequency(0.8, 0, 5, shallow)).toBeCloseTo(0.8 - waveNumber(0.8, 12, 9.80665) * 5, 14);
    expect(encounterFrequency(0.8, Math.PI / 3, 0, shallow)).toBe(0.8);
    expect(encounterFrequencyFromWaveNumber(0.8, 0.1, Math.PI / 3, 4)).toBeCloseTo(0.8 - 0.1 * 4 * 0.5, 15);
  });

  it('Jensen (deep water, its own g) and JensenVessel use it', () => {
    expect(jensenEncounterFrequency(0.7, Math.PI, 6, 9.80665)).toBe(encounterFrequency(0.7, Math.PI, 6, { g: 9.80665, depth: Infinity }));
    const wave = new RegularWave({ amplitude: 1, omega: 0.6, heading: Math.PI, environment: new Environment({ depth: 30 }) });
    const vessel = new JensenVessel({ length: 100, beam: 16, draft: 6, blockCoefficient: 0.7, waterplaneCoefficient: 0.8, gmt: 1.5, speed: 4 }, wave);
    expect(vessel.encounterFrequency).toBe(encounterFrequency(0.6, Math.PI, 4, wave.environment));
  });
});

describe('environment errors are VesselHydroErrors with codes and fields', () => {
  it('Environment, waves, spectra, seeds', () => {
    const env = thrown(() => new Environment({ g: -1 }));
    expect([env.code, env.field, env.message]).toEqual(['environment.invalid-option', 'g', 'Environment: g must be a positive acceleration in m/s², got -1']);
    const wave = thrown(() => waveNumber(-1));
    expect(wave).toBeInstanceOf(WaveParameterError);
    expect([wave.code, wave.field]).toEqual(['waves.invalid-parameter', 'omega']);
    const spectrum = thrown(() => jonswapSpectrum({ hs: -1, tp: 10 }));
    expect(spectrum).toBeInstanceOf(SpectrumError);
    expect(spectrum.code).toBe('spectrum.invalid');
    const seed = thrown(() => new SeededRandom(Number.NaN));
    expect(seed).toBeInstanceOf(RandomSeedError);
    expect([seed.code, seed.field]).toEqual(['random.invalid-seed', 'seed']);
  });

  it('the steepness warning takes g from the environment option', () => {
    const warnings: HydroWarning[] = [];
    // 2π·10/(g·9²): 0.0776 > 1/15 with g = 9.81, 0.0654 < 1/15 with g = 11.65.
    bretschneiderSpectrum({ hs: 10, tp: 9 }, { onWarning: (w) => warnings.push(w) });
    bretschneiderSpectrum({ hs: 10, tp: 9 }, { onWarning: (w) => warnings.push(w), environment: new Environment({ g: 11.65 }) });
    expect(warnings.map((w) => w.code)).toEqual(['spectrum.steep-sea']);
  });
});

describe('SpectrumError names the offending parameter', () => {
  it('field from the message', () => {
    expect(thrown(() => jonswapSpectrum({ hs: 2, tp: 8, gamma: -1 })).field).toBe('gamma');
    expect(thrown(() => jonswapSpectrum({ hs: -1, tp: 8 })).field).toBe('hs');
  });
});
