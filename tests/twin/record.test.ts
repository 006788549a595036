// The measurement record (src/twin/record.ts): bodies and series from the channels, segments that end at gaps and
// missing values, the conversion to estimateSeaState's { time, channels } shape (one segment, optional last
// window, measured DOFs only), and the live ring buffer (wrap-around, snapshot of the last seconds).
import { describe, expect, it } from 'vitest';
import { classifyChannel, findSegments, MeasurementRecord, ProcessRecorder, VesselHydroError, type MeasurementChannel } from '../../src/index.js';
import { medianStep } from '../../src/twin/record.js';
import { TwinError } from '../../src/twin/errors.js';
import { thrown } from '../helpers/thrown.js';

function channel(name: string, unit: string): MeasurementChannel {
  const c = classifyChannel(name, unit);
  if (!('kind' in c)) throw new Error(c.reason);
  return c;
}

const channels = [channel('a.heave', 'm'), channel('a.roll', 'rad'), channel('b.pitch', 'rad'), channel('line 1', 'N'), channel('wave', 'm'), channel('a.crane.az', 'm/s^2')];

function record(time: number[], columns: number[][]): MeasurementRecord {
  return new MeasurementRecord({ time: Float64Array.from(time), channels, values: columns.map((c) => Float64Array.from(c)) });
}

describe('MeasurementRecord', () => {
  it('groups pose channels by body and lists tensions, elevations and accelerations', () => {
    const r = record([0, 1, 2], channels.map((_, k) => [k, k + 0.5, k + 1]));
    expect(r.bodies.map((b) => [b.name, b.pose.map((p) => (p ? p[0] : null))])).toEqual([
      ['a', [null, null, 0, 1, null, null]],
      ['b', [null, null, null, null, 2, null]],
    ]);
    expect(r.tensions.map((t) => t.channel.name)).toEqual(['line 1']);
    expect(r.elevations.map((t) => t.channel.name)).toEqual(['wave']);
    expect(r.accelerations.map((t) => [t.channel.body, t.channel.point, t.channel.axis])).toEqual([['a', 'crane', 'z']]);
    expect(Array.from(r.series('line 1')!)).toEqual([3, 3.5, 4]);
    expect(r.series('nothing')).toBeUndefined();
    expect(r.body('b').pose[4]![2]).toBe(3);
    expect(thrown(() => r.body('c')).message).toBe("record: no measured body 'c'; the record has a, b.");
    expect(thrown(() => r.body(2), TwinError).code).toBe('twin.unknown-body');
    expect([r.length, r.duration, r.nominalStep]).toEqual([3, 2, 1]);
  });

  it('refuses unordered times and mismatched lengths', () => {
    const e = thrown(() => record([0, 2, 1], channels.map(() => [0, 0, 0])), TwinError);
    expect(e.code).toBe('twin.invalid-record');
    expect(e.message).toBe('MeasurementRecord: times must be strictly ascending; sample 2 (1 s) follows 2 s');
    expect(thrown(() => record([0, 1], channels.map(() => [0, 0, 0]))).message).toBe("MeasurementRecord: channel 'a.heave' has 3 values for 2 times");
  });

  it('converts one segment to the estimator input: m and rad, measured DOFs of the body, last window only', () => {
    // 0…4 s, a gap, 10…20 s at 1 s.
    const time = [0, 1, 2, 3, 4, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20];
    const r = record(time, channels.map((_, k) => time.map((t) => k * 100 + t)));
    expect(r.segments).toEqual([{ start: 0, end: 5 }, { start: 5, end: 16 }]);
    const input = r.toSeaStateInput();
    expect(input).toEqual({ time: time.slice(5), channels: { heave: time.slice(5), roll: time.slice(5).map((t) => 100 + t) } });
    expect(r.toSeaStateInput({ body: 'b' }).channels).toEqual({ pitch: time.slice(5).map((t) => 200 + t) });
    expect(r.toSeaStateInput({ segment: 0 }).time).toEqual([0, 1, 2, 3, 4]);
    expect(r.toSeaStateInput({ segment: 'last', window: 4 }).time).toEqual([16, 17, 18, 19, 20]);
    expect(r.toSeaStateInput({ window: 0.5 }).time).toEqual([19, 20]); // at least two samples
    const empty = record([0, 1, 2], channels.map(() => [0, NaN, 0]));
    expect(thrown(() => empty.toSeaStateInput()).message).toBe('record: no gap-free run of finite samples to estimate from (2 segments in 3 samples).');
  });

  it('finds segments and the median step independently of the constructor', () => {
    expect(medianStep([0, 1, 2, 4, 5])).toBe(1);
    expect(medianStep([0, 0.5, 1, 1.25])).toBe(0.5);
    expect(Number.isNaN(medianStep([3]))).toBe(true);
    expect(findSegments([0, 1, 2, 3, 4, 5], [[0, 0, NaN, 0, 0, 0]], 1)).toEqual([{ start: 0, end: 2 }, { start: 3, end: 6 }]);
    // A step of exactly gapTolerance × nominal is not a gap; a longer one is.
    expect(findSegments([0, 1, 2.6, 3.6], [[0, 0, 0, 0]], 1, 1.5)).toEqual([{ start: 0, end: 2 }, { start: 2, end: 4 }]);
    expect(findSegments([0, 1, 2.5, 3.5], [[0, 0, 0, 0]], 1, 1.5)).toEqual([{ start: 0, end: 4 }]);
  });
});

describe('MeasurementRecord.fromRecorder (a live source in the one ring buffer, ProcessRecorder)', () => {
  it('keeps the last capacity samples in order across the wrap and snapshots the last seconds', () => {
    const buffer = new ProcessRecorder({ channels: channels.slice(0, 2), capacity: 5 });
    expect(MeasurementRecord.fromRecorder(buffer).length).toBe(0);
    for (let i = 0; i < 8; i++) buffer.record(0.5 * i, [i, -i]);
    expect([buffer.length, buffer.firstTime, buffer.lastTime, buffer.lastValue(1)]).toEqual([5, 1.5, 3.5, -7]);
    const all = MeasurementRecord.fromRecorder(buffer, { source: 'ws://x' });
    expect(Array.from(all.time)).toEqual([1.5, 2, 2.5, 3, 3.5]);
    expect(Array.from(all.values[0]!)).toEqual([3, 4, 5, 6, 7]);
    expect(all.channels).toEqual(channels.slice(0, 2)); // the measurement channels with their kinds and factors
    expect(all.source).toBe('ws://x');
    expect(Array.from(MeasurementRecord.fromRecorder(buffer, { lastSeconds: 1 }).time)).toEqual([2.5, 3, 3.5]);
    expect([buffer.time(0), buffer.time(4), buffer.value(0, 0), buffer.value(1, 4)]).toEqual([1.5, 3.5, 3, -7]);
    buffer.clear();
    expect([buffer.length, Number.isNaN(buffer.lastTime), Number.isNaN(buffer.firstTime), Number.isNaN(buffer.lastValue(0))]).toEqual([0, true, true, true]);
    expect(thrown(() => new ProcessRecorder({ channels, capacity: 1 })).message).toBe('ProcessRecorder: capacity must be an integer ≥ 2, got 1');
  });
});
