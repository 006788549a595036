// Statistics of time-domain runs: the streaming statistics against a two-pass computation of the same samples,
// runTimeDomain over a Scenario — a closed-form irregular-sea response whose long-run standard deviation is the
// spectral value of the same components, the transient rule, progress / stop — and the errors for bad options.
import { describe, expect, it } from 'vitest';
import { IrregularResponse, Scenario, StreamingStatistics, irregularSea, jonswapSpectrum, runTimeDomain, seaResponseStatistics, dofChannel, type MotionModel, type TransferFunction } from '../../src/index.js';
import { thrown } from '../helpers/thrown.js';

/** Heave follows the wave with a lag (a lightly damped oscillator's transfer), the other DOFs are still. */
const heaveOscillator: TransferFunction = (w, _b, dof) => {
  if (dof !== 2) return { re: 0, im: 0 };
  const wn = 0.6;
  const zeta = 0.1;
  const re = wn * wn - w * w;
  const im = 2 * zeta * wn * w;
  const d = re * re + im * im;
  return { re: (wn * wn * re) / d, im: (-wn * wn * im) / d };
};

function twoPass(samples: readonly number[]): { mean: number; std: number; min: number; max: number } {
  const mean = samples.reduce((a, b) => a + b, 0) / samples.length;
  const variance = samples.reduce((a, b) => a + (b - mean) ** 2, 0) / samples.length;
  return { mean, std: Math.sqrt(variance), min: Math.min(...samples), max: Math.max(...samples) };
}

describe('StreamingStatistics', () => {
  it('equals the two-pass mean, standard deviation, min and max, also on a large offset', () => {
    const a: number[] = [];
    const b: number[] = [];
    const stats = new StreamingStatistics(2);
    for (let k = 0; k < 5000; k++) {
      const x = Math.sin(0.37 * k) + 0.2 * Math.cos(1.91 * k);
      const y = 3e5 + 1e3 * Math.sin(0.011 * k * k); // a pretension with a small dynamic part
      a.push(x);
      b.push(y);
      stats.record(k, [x, y]);
    }
    for (const [i, samples] of [a, b].entries()) {
      const ref = twoPass(samples);
      expect(Math.abs(stats.mean(i) - ref.mean) / Math.abs(ref.mean)).toBeLessThan(1e-13);
      expect(Math.abs(stats.std(i) - ref.std) / ref.std).toBeLessThan(1e-10);
      expect(stats.min(i)).toBe(ref.min);
      expect(stats.max(i)).toBe(ref.max);
    }
    expect(stats.count).toBe(5000);
    stats.clear();
    expect(stats.count).toBe(0);
    expect(stats.mean(0)).toBeNaN();
  });

  it('counts only samples after `from`, not the one at `from` itself despite round-off', () => {
    const stats = new StreamingStatistics({ channelCount: 1, from: 60 });
    for (let k = 0; k <= 1300; k++) stats.record(k * 0.05, [k]); // k · 0.05 is 60 ± round-off at k = 1200
    expect(stats.count).toBe(100);
    expect(stats.min(0)).toBe(1201);
    expect(stats.channel(0)).toEqual({ mean: 1250.5, std: stats.std(0), min: 1201, max: 1300 });
  });

  it('rejects a channel count that is not a whole number, and a NaN start', () => {
    const e = thrown(() => new StreamingStatistics(1.5));
    expect(e.code).toBe('simulation.invalid-option');
    expect(e.field).toBe('channelCount');
    expect(thrown(() => new StreamingStatistics({ channelCount: 1, from: Number.NaN })).field).toBe('from');
  });
});

describe('runTimeDomain', () => {
  const sea = irregularSea(jonswapSpectrum({ hs: 2, tp: 10, gamma: 3.3 }), { seed: 7, count: 150, heading: Math.PI });
  /** A scenario of `model` at the fixed `step` whose one channel is the heave. */
  const scenario = (model: MotionModel, step: number, sinks: StreamingStatistics[] = []): Scenario =>
    new Scenario({ bodies: [{ name: 'ship' }], model, clock: { fixedStep: step }, record: { motions: false, extraChannels: [{ name: 'heave', unit: 'm' }], sample: (sc, out) => void (out[0] = sc.poses[2]!) }, sinks });

  it('gives the spectral standard deviation of the same components for a long closed-form run (1 %)', () => {
    const model = new IrregularResponse(sea, heaveOscillator);
    const result = runTimeDomain(scenario(model, 0.25), { duration: 4 * 3600, transient: 0 });
    const expected = seaResponseStatistics(heaveOscillator, sea, [dofChannel(2, 6)])[0]!.rms;
    expect(result.samples).toBe(4 * 3600 * 4);
    expect(Math.abs(result.statistics[0]!.std - expected) / expected).toBeLessThan(0.01);
    expect(Math.abs(result.statistics[0]!.mean)).toBeLessThan(0.02 * expected);
    expect(result.time).toBeCloseTo(4 * 3600, 6);
  });

  it('counts only samples after the transient, and the same run gives the same numbers', () => {
    const live = new StreamingStatistics({ channelCount: 1, from: 100 });
    const run = scenario(new IrregularResponse(sea, heaveOscillator), 0.5, [live]);
    const after: number[] = [];
    for (let k = 0; k < 600; k++) {
      run.advance(0.5);
      if (k + 1 > 200) after.push(run.poses[2]!);
    }
    expect(live.count).toBe(400);
    expect(live.std(0)).toBeCloseTo(twoPass(after).std, 12);
    const again = runTimeDomain(scenario(new IrregularResponse(sea, heaveOscillator), 0.5), { transient: 100, duration: 200 });
    expect(again.samples).toBe(400);
    expect(again.statistics[0]!.std).toBe(live.std(0));
    expect(again.statistics[0]!.max).toBe(live.max(0));
  });

  it('reports progress and stops when asked', () => {
    const fractions: number[] = [];
    const result = runTimeDomain(scenario(new IrregularResponse(sea, heaveOscillator), 1), {
      duration: 1000, progressInterval: 100, onProgress: (f) => fractions.push(f), shouldStop: () => fractions.length >= 3,
    });
    expect(fractions).toEqual([0.1, 0.2, 0.3]);
    expect(result.stopped).toBe(true);
    expect(result.samples).toBe(300);
  });

  it('rejects a bad transient or duration with the field', () => {
    const run = scenario(new IrregularResponse(sea, heaveOscillator), 0.1);
    for (const [options, field] of [[{ transient: -1 }, 'transient'], [{ duration: Number.NaN }, 'duration']] as const) {
      const e = thrown(() => runTimeDomain(run, { duration: 10, ...options }));
      expect(e.code).toBe('simulation.invalid-option');
      expect(e.field).toBe(field);
    }
  });
});
