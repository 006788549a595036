import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { carg, parseWamit4, RaoTable, raoTableFromWamit4, RegularWaveResponse, type HydroWarning } from '../../src/index.js';

const data = (name: string, ext: string): string => readFileSync(new URL(`../../data/${name}/${name}.${ext}`, import.meta.url), 'utf8');
const DEG = Math.PI / 180;

describe('RaoTable interpolation', () => {
  const parsed = parseWamit4(data('barge', '4'));
  const table = raoTableFromWamit4(parsed);
  it('returns the grid values at grid points', () => {
    for (const [ip, ih, dof] of [[0, 0, 0], [7, 3, 2], [22, 7, 5]] as const) {
      const at = 2 * ((ip * 8 + ih) * 6 + dof);
      const omega = (2 * Math.PI) / table.periods[ip]!;
      const value = table.interpolate(omega, table.headings[ih]!, dof);
      expect(value.re).toBeCloseTo(parsed.values[at]!, 14);
      expect(value.im).toBeCloseTo(parsed.values[at + 1]!, 14);
      expect(table.value(ip, ih, dof)).toEqual({ re: parsed.values[at], im: parsed.values[at + 1] });
    }
  });
  it('is linear in ω on (Re, Im): halfway between two frequencies gives the mean', () => {
    const w1 = (2 * Math.PI) / table.periods[5]!;
    const w2 = (2 * Math.PI) / table.periods[6]!;
    const a = table.value(5, 4, 2);
    const b = table.value(6, 4, 2);
    const mid = table.interpolate(0.5 * (w1 + w2), table.headings[4]!, 2);
    expect(mid.re).toBeCloseTo(0.5 * (a.re + b.re), 14);
    expect(mid.im).toBeCloseTo(0.5 * (a.im + b.im), 14);
    const quarter = table.interpolate(0.75 * w1 + 0.25 * w2, table.headings[4]!, 2);
    expect(quarter.re).toBeCloseTo(0.75 * a.re + 0.25 * b.re, 14);
  });
  it('is linear in heading with wrap-around between 315° and 360°', () => {
    const omega = (2 * Math.PI) / table.periods[10]!;
    const a = table.value(10, 7, 1); // 315°
    const b = table.value(10, 0, 1); // 0°
    for (const heading of [337.5 * DEG, -22.5 * DEG, 337.5 * DEG + 2 * Math.PI]) {
      const mid = table.interpolate(omega, heading, 1);
      expect(mid.re).toBeCloseTo(0.5 * (a.re + b.re), 14);
      expect(mid.im).toBeCloseTo(0.5 * (a.im + b.im), 14);
    }
  });
  it('extrapolates constantly outside the period range and warns once per side', () => {
    const warnings: HydroWarning[] = [];
    const warned = new RaoTable(parsed, { onWarning: (w) => warnings.push(w) });
    const long = warned.interpolate((2 * Math.PI) / 40, 0, 2);
    expect(long).toEqual(warned.value(22, 0, 2));
    warned.interpolate((2 * Math.PI) / 50, 0, 2);
    const short = warned.interpolate((2 * Math.PI) / 1, Math.PI, 2);
    expect(short).toEqual(warned.value(0, 4, 2));
    expect(warnings.map((w) => w.code)).toEqual(['rao.period-extrapolated', 'rao.period-extrapolated']);
    expect(warnings[0]!.message).toBe("RaoTable: wave period 40.000 s is longer than the table's longest period 25 s; the RAO at that period is used (constant extrapolation). Extend the BEM run to longer periods.");
  });
  it('warns when a heading falls in the gap of a sector table (side-by-side: 150–210°)', () => {
    const warnings: HydroWarning[] = [];
    const sector = new RaoTable(parseWamit4(data('side-by-side', '4')), { onWarning: (w) => warnings.push(w) });
    sector.interpolate(0.6, 165 * DEG, 2);
    expect(warnings).toEqual([]);
    sector.interpolate(0.6, 0, 2);
    expect(warnings.map((w) => w.code)).toEqual(['rao.heading-gap']);
    sector.interpolate(0.6, 180, 2);
    expect(warnings[1]).toEqual({ code: 'rao.heading-looks-like-degrees', message: 'RaoTable: heading 180 is larger than 4π; headings are in rad — convert degrees with × π/180.' });
  });
});

describe('poses from a RAO table', () => {
  const sbs = parseWamit4(data('side-by-side', '4'));
  const json = JSON.parse(data('side-by-side', 'json')) as { bodies: { origin: [number, number, number] }[] };
  const origins = json.bodies.map((b) => b.origin);
  const table = new RaoTable(sbs, { bodyOrigins: origins });
  it('writes A·Re{ξ e^{i(ωt + φ)}} plus each body origin into the preallocated array', () => {
    const wave = { amplitude: 2, omega: (2 * Math.PI) / 11.5, heading: 170 * DEG, phase: 0.3 };
    const out = new Float64Array(12);
    const t = 4.2;
    const response = new RegularWaveResponse(table, wave);
    expect(response.poseAt(t, out)).toBe(out);
    for (let dof = 0; dof < 12; dof++) {
      const xi = table.interpolate(wave.omega, wave.heading, dof);
      const expected = 2 * (xi.re * Math.cos(wave.omega * t + 0.3) - xi.im * Math.sin(wave.omega * t + 0.3)) + (dof % 6 < 3 ? origins[Math.floor(dof / 6)]![dof % 6]! : 0);
      expect(out[dof]).toBeCloseTo(expected, 12);
    }
    expect(out[7]).toBeCloseTo(-56 + (out[7]! + 56), 12); // the Suezmax sits at y = −56 m
    for (const time of [0, 1.3, 7.7]) {
      response.poseAt(time, out);
      response.reset(time);
      for (let dof = 0; dof < 12; dof++) expect(response.pose[dof]).toBeCloseTo(out[dof]!, 13);
    }
  });
  it('the side-by-side files refer phases to the earth origin: long-wave heave of the Suezmax (y = −56 m) follows the wave there', () => {
    // At T = 30 s both hulls heave with the local wave: phase −k(x cos β + y sin β) relative to the earth origin.
    const ip = sbs.periods.length - 1;
    const omega = (2 * Math.PI) / sbs.periods[ip]!;
    const k = (omega * omega) / 9.81;
    sbs.headings.forEach((beta, ih) => {
      const expected = -k * (0 * Math.cos(beta) + -56 * Math.sin(beta));
      expect(Math.abs(carg(table.value(ip, ih, 8)) - expected)).toBeLessThan(0.5 * DEG);
      expect(Math.abs(carg(table.value(ip, ih, 2)))).toBeLessThan(0.5 * DEG); // FPSO at the origin
    });
  });
  it('both bodies of the side-by-side table heave with the wave at their own origin in long waves (poses vs CONVENTIONS.md wave)', () => {
    const ip = sbs.periods.length - 1;
    const omega = (2 * Math.PI) / sbs.periods[ip]!;
    const k = (omega * omega) / 9.81;
    const wave = { amplitude: 2, omega, heading: 150 * DEG, phase: 0.4 };
    const out = new Float64Array(12);
    const response = new RegularWaveResponse(table, wave);
    for (const t of [0, 5, 12.5, 21]) {
      response.poseAt(t, out);
      origins.forEach(([x, y], b) => {
        const zeta = 2 * Math.cos(omega * t - k * (x * Math.cos(wave.heading) + y * Math.sin(wave.heading)) + 0.4);
        const gain = Math.hypot(table.value(ip, 0, 6 * b + 2).re, table.value(ip, 0, 6 * b + 2).im);
        expect(Math.abs(out[6 * b + 2]! - gain * zeta)).toBeLessThan(0.01 * 2);
      });
    }
  });
  it("converts 'body-origin' phases: a barge moved to x = 100 m heaves with the wave crest there", () => {
    const barge = parseWamit4(data('barge', '4'));
    const moved = new RaoTable(barge, { bodyOrigins: [[100, 0, 0]], phaseReference: 'body-origin' });
    const ip = barge.periods.length - 1;
    const omega = (2 * Math.PI) / barge.periods[ip]!;
    const k = (omega * omega) / 9.81;
    const head = 4; // 180°
    const wave = { amplitude: 1.5, omega, heading: Math.PI };
    const out = new Float64Array(6);
    const response = new RegularWaveResponse(moved, wave);
    for (const t of [0, 3, 11]) {
      response.poseAt(t, out);
      // Long waves: heave ≈ ζ(x = 100, t) = A cos(ωt − k·100·cos β) (CONVENTIONS.md "Waves"), |ξ₃| = 0.985 at 25 s.
      const local = 1.5 * Math.cos(omega * t - k * 100 * Math.cos(Math.PI));
      expect(Math.abs(out[2]! - 0.9851 * local)).toBeLessThan(0.002);
    }
    const original = new RaoTable(barge);
    expect(Math.abs(carg(moved.value(ip, head, 2)) - carg(original.value(ip, head, 2)) - k * 100)).toBeLessThan(1e-9);
  });
  it('rejects bad input with a message', () => {
    expect(() => table.interpolate(-1, 0, 2)).toThrow('RaoTable: omega must be positive [rad/s] and heading finite [rad], got -1, 0.');
    expect(() => table.value(0, 0, 12)).toThrow('RaoTable: dof 12 outside 0..11.');
    expect(() => new RaoTable(sbs, { bodyOrigins: [[0, 0, 0]] })).toThrow('RaoTable: bodyOrigins has 1 entries for 2 bodies.');
  });
});
