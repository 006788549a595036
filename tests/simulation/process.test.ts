import { describe, it, expect } from 'vitest';
import { ProcessRecorder } from '../../src/simulation/process.js';

describe('ProcessRecorder', () => {
  it('keeps the newest samples in chronological order when the ring wraps', () => {
    const rec = new ProcessRecorder({ channels: [{ name: 'a', unit: 'm' }, { name: 'b', unit: 'rad' }], capacity: 4 });
    for (let i = 0; i < 7; i++) rec.record(i * 0.5, [i, -i]);
    expect(rec.length).toBe(4);
    expect([0, 1, 2, 3].map((i) => rec.time(i))).toEqual([1.5, 2, 2.5, 3]);
    expect([0, 1, 2, 3].map((i) => rec.value(1, i))).toEqual([-3, -4, -5, -6]);
    expect(rec.lastTime).toBe(3);
    const t = new Float64Array(4);
    const b = new Float64Array(4);
    expect(rec.copyInto([1], t, [b])).toBe(4);
    expect(Array.from(t)).toEqual([1.5, 2, 2.5, 3]);
    expect(Array.from(b)).toEqual([-3, -4, -5, -6]);
    expect(() => rec.time(4)).toThrow('ProcessRecorder: sample 4 out of range 0..3');
  });

  it('exports CSV that parses back to the recorded numbers', () => {
    const rec = new ProcessRecorder({ channels: [{ name: 'ship, 1.heave', unit: 'm' }, { name: 'pitch', unit: 'rad' }] });
    const values: number[][] = [];
    for (let i = 0; i < 50; i++) {
      const t = i / 20;
      const v = [Math.cos(1.3 * t) * 1.7, Math.sin(0.4 * t) * 1e-3];
      values.push(v);
      rec.record(t, v);
    }
    const lines = rec.toCSV().trimEnd().split('\n');
    expect(lines[0]).toBe('time [s],"ship, 1.heave [m]",pitch [rad]');
    expect(lines).toHaveLength(51);
    for (let i = 0; i < 50; i++) {
      const cells = lines[i + 1]!.split(',').map(Number);
      expect(cells[0]).toBeCloseTo(i / 20, 12);
      expect(Math.abs(cells[1]! - values[i]![0]!)).toBeLessThan(1e-9);
      expect(Math.abs(cells[2]! - values[i]![1]!)).toBeLessThan(1e-12);
    }
  });

  it('marks missing values NaN and clears', () => {
    const rec = new ProcessRecorder({ channels: [{ name: 'a', unit: 'm' }, { name: 'b', unit: 'm' }], capacity: 3 });
    rec.record(0, [1]);
    expect(rec.value(1, 0)).toBeNaN();
    expect(rec.toCSV()).toBe('time [s],a [m],b [m]\n0,1,NaN\n');
    rec.clear();
    expect(rec.length).toBe(0);
    expect(rec.lastTime).toBeNaN();
  });
});
