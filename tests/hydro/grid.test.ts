/**
 * The one interpolation rule of src/hydro/grid.ts, rule by rule, on a small grid whose values are a known linear
 * function of ω and of the heading index, and the callers that use it (RaoTable, CumminsModel excitation, drift).
 */
import { describe, expect, it } from 'vitest';
import { TransferGrid } from '../../src/hydro/grid.js';
import type { HydroWarning } from '../../src/warnings.js';

const DEG = Math.PI / 180;
// Periods 4, 8, 16 s; headings 0°, 90°, 180°, 270°; two numbers per grid point: ω and 10·(heading index).
const periods = Float64Array.of(4, 8, 16);
const headings = Float64Array.of(0, 90 * DEG, 180 * DEG, 270 * DEG);
const values = new Float64Array(3 * 4 * 2);
for (let ip = 0; ip < 3; ip++) {
  for (let ih = 0; ih < 4; ih++) {
    values[2 * (ip * 4 + ih)] = (2 * Math.PI) / periods[ip]!;
    values[2 * (ip * 4 + ih) + 1] = 10 * ih;
  }
}
const omega = (period: number): number => (2 * Math.PI) / period;

function grid(options: ConstructorParameters<typeof TransferGrid>[1] = {}): { grid: TransferGrid; warnings: HydroWarning[] } {
  const warnings: HydroWarning[] = [];
  return { grid: new TransferGrid({ periods, headings, dofCount: 6 }, { owner: 'test', onWarning: (w) => warnings.push(w), ...options }), warnings };
}

describe('TransferGrid.interpolateInto', () => {
  it('inside the grid: linear in ω and in heading, exact at grid points, writes into out and returns it', () => {
    const { grid: g, warnings } = grid();
    const out = new Float64Array(2);
    expect(g.interpolateInto(values, omega(8), 90 * DEG, out)).toBe(out);
    expect(Array.from(out)).toEqual([omega(8), 10]);
    const between = 0.25 * omega(8) + 0.75 * omega(4);
    g.interpolateInto(values, between, 135 * DEG, out);
    expect(out[0]).toBeCloseTo(between, 14);
    expect(out[1]).toBeCloseTo(15, 12);
    expect(warnings).toEqual([]);
  });

  it('wraps across 0/2π: 315° is halfway between 270° and 0°, and −45° and 675° are the same direction', () => {
    const { grid: g, warnings } = grid();
    const out = new Float64Array(2);
    for (const heading of [315 * DEG, -45 * DEG, 675 * DEG]) {
      g.interpolateInto(values, omega(8), heading, out);
      expect(out[1]).toBeCloseTo(0.5 * (30 + 0), 12);
    }
    expect(warnings).toEqual([]);
  });

  it('beyond the ends: holds the end values, and warns once per grid and side however often it is asked', () => {
    const { grid: g, warnings } = grid({ code: 'x', quantity: 'value' });
    const out = new Float64Array(2);
    for (let k = 0; k < 5; k++) {
      g.interpolateInto(values, omega(40), 0, out);
      expect(out[0]).toBe(omega(16));
      g.interpolateInto(values, omega(2), 0, out);
      expect(out[0]).toBe(omega(4));
    }
    expect(warnings.map((w) => w.code)).toEqual(['x.period-extrapolated', 'x.period-extrapolated']);
    expect(warnings[0]!.message).toBe("test: wave period 40.000 s is longer than the table's longest period 16 s; the value at that period is used (constant extrapolation). Extend the BEM run to longer periods.");
    // A second grid on the same axes has its own warnings (once per call site or model, not per database).
    const other = grid();
    other.grid.interpolateInto(values, omega(40), 0, out);
    expect(other.warnings).toHaveLength(1);
  });

  it('ω = 0: held at the longest period, or for a quantity that vanishes there (drift) falling linearly to 0, unwarned', () => {
    const hold = grid();
    const out = new Float64Array(2);
    hold.grid.interpolateInto(values, 0, 0, out);
    expect(out[0]).toBe(omega(16));
    const zero = grid({ zeroFrequency: 'zero' });
    zero.grid.interpolateInto(values, 0.5 * omega(16), 90 * DEG, out);
    expect(out[0]).toBeCloseTo(0.5 * omega(16), 14);
    expect(out[1]).toBeCloseTo(5, 12);
    zero.grid.interpolateInto(values, -1, 0, out);
    expect(Array.from(out)).toEqual([0, 0]);
    expect(zero.warnings).toEqual([]);
  });

  it('a heading in a wide gap of a sector grid and a heading in degrees warn once each', () => {
    const warnings: HydroWarning[] = [];
    const sector = new TransferGrid({ periods, headings: Float64Array.of(150 * DEG, 180 * DEG, 210 * DEG), dofCount: 6 }, { owner: 'test', code: 'x', onWarning: (w) => warnings.push(w) });
    const sectorValues = new Float64Array(3 * 3 * 2);
    const out = new Float64Array(2);
    sector.interpolateInto(sectorValues, omega(8), 165 * DEG, out);
    expect(warnings).toEqual([]);
    sector.interpolateInto(sectorValues, omega(8), 0, out);
    sector.interpolateInto(sectorValues, omega(8), 10 * DEG, out);
    sector.interpolateInto(sectorValues, omega(8), 180, out);
    sector.interpolateInto(sectorValues, omega(8), 190, out);
    expect(warnings.map((w) => w.code)).toEqual(['x.heading-gap', 'x.heading-looks-like-degrees']);
  });

  it('rejects a non-finite ω or heading', () => {
    const { grid: g } = grid();
    expect(() => g.interpolateInto(values, Number.NaN, 0, new Float64Array(2))).toThrow('test: omega [rad/s] and heading [rad] must be finite, got NaN, 0.');
  });
});

describe('TransferGrid lookup', () => {
  it('finds periods, frequencies and headings by value (headings modulo 2π) and names the owner when it cannot', () => {
    const { grid: g } = grid();
    expect(g.periodIndex(8)).toBe(1);
    expect(g.omegaIndex(omega(16))).toBe(2);
    expect(g.headingIndex(-90 * DEG)).toBe(3);
    expect(() => g.periodIndex(9)).toThrow('test.periodIndex: period 9 s is not on the grid; the nearest are 4 s (index 0) and 8 s (index 1). Interpolate, or pick a grid value.');
    expect(g.gridOffset(2, 1, 12)).toBe((2 * 4 + 1) * 12);
    expect(() => g.gridOffset(3, 0, 12)).toThrow('test: period index 3 outside 0..2.');
  });
});
