// Comparison and alarms of the twin (src/twin/compare.ts) against independent values: the RMS of a known
// difference, a known drift of the gain, the spectral statistics of seaResponseStatistics for the same sea, and the
// defining property of the most probable maximum (exceedance probability 1 − 1/e at that level).
import { describe, expect, it } from 'vitest';
import { dofChannel, mostProbableMaximum, seaResponseStatistics, transferFromRaoTable } from '../../src/index.js';
import { compareChannels, evaluateAlarms, spectralStatistics } from '../../src/twin/compare.js';
import { synthesizeMeasurements } from '../../src/twin/synthesize.js';
import { TwinError } from '../../src/twin/errors.js';
import { thrown } from '../helpers/thrown.js';
import { psvTable } from './vessels.js';

const dt = 0.5;
const time = Array.from({ length: 7200 }, (_, i) => i * dt); // one hour

describe('compareChannels', () => {
  it('RMS of the difference, ratio of the standard deviations and its drift per hour', () => {
    const model = time.map((t) => Math.sin(0.7 * t) + 0.5 * Math.sin(1.3 * t + 1));
    // measured = model + an offset sinusoid of amplitude 0.2 (RMS 0.2/√2)
    const offset = time.map((t, i) => model[i]! + 0.2 * Math.cos(0.31 * t));
    // measured = gain(t) × model with gain 1 → 1.5 over the hour: drift 0.5 per hour
    const growing = time.map((t, i) => (1 + (0.5 * t) / 3600) * model[i]!);
    const [a, b] = compareChannels({ time, channels: { roll: offset, heave: growing } }, { roll: model, heave: model }, { windowDuration: 300 });
    expect(a!.rmsDifference).toBeCloseTo(0.2 / Math.SQRT2, 3);
    expect(a!.windows.length).toBe(12);
    expect(b!.ratioDrift).toBeCloseTo(0.5, 2);
    expect(b!.stdRatio).toBeGreaterThan(1.2);
    expect(b!.stdRatio).toBeLessThan(1.3);
    expect(b!.windows[0]!.stdRatio).toBeCloseTo(1 + (0.5 * 150) / 3600, 2);
  });
  it('bad input: a channel the model lacks, unequal lengths', () => {
    expect(thrown(() => compareChannels({ time, channels: { roll: time } }, {}), TwinError).message).toBe("compareChannels: channel 'roll' is missing.");
    expect(thrown(() => compareChannels({ time, channels: { roll: [1, 2] } }, { roll: [1, 2] }), TwinError).message).toBe("compareChannels: channel 'roll' has 2 samples but time has 7200.");
  });
});

describe('spectralStatistics and evaluateAlarms', () => {
  const table = psvTable(0);
  const record = synthesizeMeasurements(table, { hs: 3, tp: 9, heading: (120 * Math.PI) / 180, spreading: 5, duration: 3600, noise: 0, seed: 424242 });
  const roll = record.channels.roll;

  it('measured roll statistics agree with the spectral statistics of the same sea (seaResponseStatistics)', () => {
    const measured = spectralStatistics(record.time, roll, 10800, 'roll');
    const [expected] = seaResponseStatistics(transferFromRaoTable(table), record.truth.sea, [dofChannel(3, 6)], { durationS: 10800 });
    expect(measured.rms / expected!.rms).toBeGreaterThan(0.9);
    expect(measured.rms / expected!.rms).toBeLessThan(1.1);
    expect(measured.zeroCrossingPeriod / expected!.zeroCrossingPeriod).toBeGreaterThan(0.95);
    expect(measured.zeroCrossingPeriod / expected!.zeroCrossingPeriod).toBeLessThan(1.05);
    expect(measured.mostProbableMaximum).toBeCloseTo(mostProbableMaximum(measured.m0, measured.m2, 10800), 12);
  });

  it('levels and exceedance probability: P = 1 − 1/e at the most probable maximum, alarm above, ok well below', () => {
    const stats = spectralStatistics(record.time, roll, 10800, 'roll');
    const at = evaluateAlarms({ time: record.time, channels: { roll } }, [{ channel: 'roll', limit: stats.mostProbableMaximum }])[0]!;
    expect(at.exceedanceProbability).toBeCloseTo(1 - Math.exp(-1), 9);
    const high = evaluateAlarms({ time: record.time, channels: { roll } }, [{ channel: 'roll', limit: 3 * stats.mostProbableMaximum }])[0]!;
    expect(high.level).toBe('ok');
    expect(high.exceedanceProbability).toBeLessThan(1e-6);
    const warn = evaluateAlarms({ time: record.time, channels: { roll } }, [{ channel: 'roll', limit: 1.1 * stats.mostProbableMaximum }])[0]!;
    expect(warn.level).toBe('warning');
    const low = evaluateAlarms({ time: record.time, channels: { roll } }, [{ channel: 'roll', limit: 0.5 * stats.mostProbableMaximum }])[0]!;
    expect(low.level).toBe('alarm');
    expect(low.measuredMax).toBeGreaterThan(0.5 * stats.mostProbableMaximum);
  });

  it('an upper limit on a hawser tension (pretension + k × heave) counts amplitudes above the mean', () => {
    const heave = record.channels.heave;
    const tension = heave.map((z) => 4e5 + 2e5 * z);
    const heaveMean = heave.reduce((a, b) => a + b, 0) / heave.length;
    const stats = spectralStatistics(record.time, tension, 10800, 'hawser');
    expect(stats.mean).toBeCloseTo(4e5 + 2e5 * heaveMean, 6);
    expect(stats.rms).toBeCloseTo(2e5 * spectralStatistics(record.time, heave).rms, 3);
    const [state] = evaluateAlarms({ time: record.time, channels: { hawser: tension } }, [{ channel: 'hawser', limit: 4e5 + stats.mostProbableMaximum, kind: 'upper' }]);
    expect(state!.predictedMax).toBeCloseTo(4e5 + stats.mostProbableMaximum, -3);
    expect(state!.exceedanceProbability).toBeGreaterThan(0.6);
    expect(state!.exceedanceProbability).toBeLessThan(0.66);
  });

  it('bad input: a limit on a missing channel, a non-positive amplitude limit', () => {
    expect(thrown(() => evaluateAlarms({ time: record.time, channels: { roll } }, [{ channel: 'hawser', limit: 1 }]), TwinError).message).toBe("evaluateAlarms: there is no channel 'hawser' for its limit; the channels are roll.");
    expect(thrown(() => evaluateAlarms({ time: record.time, channels: { roll } }, [{ channel: 'roll', limit: 0 }]), TwinError).message).toBe("evaluateAlarms: the limit of 'roll' must be a finite number (> 0 for an amplitude limit), got 0.");
  });
});
