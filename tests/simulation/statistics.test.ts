import { describe, expect, it } from 'vitest';
import { channelStatistics, recorderStatistics, statisticsToCSV } from '../../src/simulation/statistics.js';
import { ProcessRecorder } from '../../src/simulation/process.js';
import { VesselHydroError } from '../../src/errors.js';
import { thrown } from '../helpers/thrown.js';

const sampled = (duration: number, dt: number, f: (t: number) => number) => {
  const time: number[] = [];
  const values: number[] = [];
  for (let i = 0; i * dt <= duration + 1e-9; i++) {
    time.push(i * dt);
    values.push(f(i * dt));
  }
  return { time, values };
};

describe('channelStatistics', () => {
  it('of a sine over whole periods: mean 0, std A/√2, extremes ±A, time above L = T(π − 2 asin(L/A))/(2π) per period', () => {
    const a = 3;
    const period = 10;
    const w = (2 * Math.PI) / period;
    const { time, values } = sampled(20 * period, 0.01, (t) => a * Math.sin(w * t));
    const s = channelStatistics(time.slice(0, -1), values.slice(0, -1), { limit: 2 });
    expect(s.count).toBe(20000);
    expect(Math.abs(s.mean)).toBeLessThan(1e-9);
    expect(s.std / (a / Math.SQRT2) - 1).toBeCloseTo(0, 8);
    expect(s.max).toBeCloseTo(a, 5);
    expect(s.min).toBeCloseTo(-a, 5);
    const above = (20 * period * (Math.PI - 2 * Math.asin(2 / a))) / (2 * Math.PI);
    expect(Math.abs(s.timeAboveLimit - above)).toBeLessThan(1e-4 * above);
    expect(s.slackEvents).toBe(20); // the sine falls through 0 once per period (at t = 5, 15, …)
  });

  it('counts each fall of a tension to zero once: T = max(0, T₀ + a sin ωt) with a > T₀ goes slack once per period', () => {
    const period = 8;
    const { time, values } = sampled(100, 0.05, (t) => Math.max(0, 1e5 + 3e5 * Math.sin((2 * Math.PI * t) / period)));
    const s = channelStatistics(time, values);
    // Slack intervals start where sin = −1/3 while falling: t = T(1/2 + asin(1/3)/(2π)) + kT.
    const start = period * (0.5 + Math.asin(1 / 3) / (2 * Math.PI));
    expect(s.slackEvents).toBe(Math.floor((100 - start) / period) + 1);
    expect(s.min).toBe(0);
    expect(s.timeAboveLimit).toBe(0);
    expect(s.limit).toBe(Infinity);
    // Starting slack is not an event; a custom threshold counts falls below it.
    expect(channelStatistics([0, 1, 2, 3], [0, 0, 5, 0]).slackEvents).toBe(1);
    expect(channelStatistics([0, 1, 2, 3], [9, 4, 9, 2], { slackThreshold: 5 }).slackEvents).toBe(2);
  });

  it('time above a limit is exact for piecewise-linear records', () => {
    // 0 → 10 over 10 s, then flat, limit 4: above from t = 4 to 12.
    const s = channelStatistics([0, 10, 12], [0, 10, 10], { limit: 4 });
    expect(s.timeAboveLimit).toBeCloseTo(8, 12);
    // Falling through the limit: 10 → 0 over 10 s is above 4 for the first 6 s.
    expect(channelStatistics([0, 10], [10, 0], { limit: 4 }).timeAboveLimit).toBeCloseTo(6, 12);
  });

  it('rejects bad input with code and field', () => {
    const cases: [() => unknown, string][] = [
      [() => channelStatistics([0, 1], [1]), 'values'],
      [() => channelStatistics([], []), 'values'],
      [() => channelStatistics([0, 2, 1], [1, 2, 3]), 'time[2]'],
      [() => channelStatistics([0, 1], [1, NaN]), 'values[1]'],
    ];
    for (const [run, field] of cases) {
      const error = thrown(run, VesselHydroError);
      expect([error.code, error.field]).toEqual(['statistics.invalid-input', field]);
    }
  });
});

describe('recorderStatistics and statisticsToCSV', () => {
  it('summarise the recorder channels after a start time and write one CSV row per channel', () => {
    const recorder = new ProcessRecorder({ channels: [{ name: 'surge', unit: 'm' }, { name: 'hawser 0 tension', unit: 'N' }], capacity: 100 });
    const rows = [[0, 5, 0], [1, 1, 2e5], [2, 2, 0], [3, 3, 4e5], [4, 1, 0]] as const;
    for (const [t, x, tension] of rows) recorder.record(t, [x, tension]);
    const stats = recorderStatistics(recorder, { from: 1, limits: { 'hawser 0 tension': 3e5 } });
    expect(stats.map((s) => [s.name, s.unit, s.count])).toEqual([['surge', 'm', 4], ['hawser 0 tension', 'N', 4]]);
    expect(stats[0]!.mean).toBeCloseTo(7 / 4, 12);
    expect(stats[0]!.std).toBeCloseTo(Math.sqrt((0.75 ** 2 + 0.25 ** 2 + 1.25 ** 2 + 0.75 ** 2) / 4), 12);
    expect(stats[1]!.slackEvents).toBe(2);
    // Above 3e5 N: from t = 2.75 to 3 and from 3 to 3.25.
    expect(stats[1]!.timeAboveLimit).toBeCloseTo(0.5, 12);
    expect(statisticsToCSV(stats)).toBe(
      'channel,unit,samples,duration [s],mean,std,min,max,slack events,limit,time above limit [s]\n' +
      `surge,m,4,3,1.75,${Number(stats[0]!.std.toPrecision(10))},1,3,0,Infinity,0\n` +
      'hawser 0 tension,N,4,3,150000,165831.2395,0,400000,2,300000,0.5\n',
    );
    expect(recorderStatistics(recorder, { channels: ['hawser 0 tension'] })[0]!.count).toBe(5);
    expect(thrown(() => recorderStatistics(recorder, { channels: ['gap'] })).message).toBe("recorderStatistics: no channel named 'gap' (channels: surge, hawser 0 tension).");
    expect(thrown(() => recorderStatistics(recorder, { from: 9 })).field).toBe('from');
  });
});
