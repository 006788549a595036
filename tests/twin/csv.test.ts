// The measurement CSV reader (src/twin/csv.ts): the library's own export (ProcessRecorder.toCSV, Scenario.toCSV)
// reads back; units are converted at the boundary; every defect is an error or a warning with its exact text,
// naming file, line and column; gaps split the record and are never interpolated across.
import { describe, expect, it } from 'vitest';
import {
  JensenVessel,
  ProcessRecorder,
  RegularWave,
  Scenario,
  TwinError,
  VesselHydroError,
  jensenMotions,
  readMeasurementCsv,
  type HydroWarning,
} from '../../src/index.js';
import { splitCsvLine } from '../../src/twin/csv.js';
import { thrown } from '../helpers/thrown.js';

const DEG = Math.PI / 180;

function read(text: string, options: Parameters<typeof readMeasurementCsv>[1] = {}): { record: ReturnType<typeof readMeasurementCsv>; warnings: HydroWarning[] } {
  const warnings: HydroWarning[] = [];
  const record = readMeasurementCsv(text, { fileName: 'ship.csv', onWarning: (w) => warnings.push(w), ...options });
  return { record, warnings };
}

/** The error of a refused file: a TwinError (so a VesselHydroError) named TwinError. */
function refused(text: string, options: Parameters<typeof readMeasurementCsv>[1] = {}): TwinError {
  const e = thrown(() => readMeasurementCsv(text, { fileName: 'ship.csv', ...options }), TwinError);
  expect(e).toBeInstanceOf(VesselHydroError);
  expect(e.name).toBe('TwinError');
  return e;
}

/** Code and message of a refused file. */
function refusal(text: string): [string, string] {
  const e = refused(text);
  return [e.code, e.message];
}

describe('readMeasurementCsv: round trip of the library export', () => {
  it('reads ProcessRecorder.toCSV back: channels, units and every value to the 10 printed digits', () => {
    const recorder = new ProcessRecorder({
      channels: [
        { name: 'psv.surge', unit: 'm' }, { name: 'psv.sway', unit: 'm' }, { name: 'psv.heave', unit: 'm' },
        { name: 'psv.roll', unit: 'rad' }, { name: 'psv.pitch', unit: 'rad' }, { name: 'psv.yaw', unit: 'rad' },
        { name: 'hawser, bow', unit: 'kN' }, { name: 'wave', unit: 'm' }, { name: 'psv.crane tip.az', unit: 'm/s²' },
      ],
      capacity: 500,
    });
    for (let i = 0; i < 400; i++) {
      const t = 0.1 * i;
      recorder.record(t, [0.1 * Math.sin(t), 0, Math.cos(0.7 * t), 0.05 * Math.sin(0.5 * t + 1), -0.01 * t, 1e-7 * i, 250 + 10 * Math.sin(t), 0.3 * Math.cos(t), -9.81e-3 * t]);
    }
    const { record, warnings } = read(recorder.toCSV());
    expect(warnings).toEqual([]);
    const source = recorder.toArrays();
    expect(record.length).toBe(400);
    expect(record.channels.map((c) => `${c.name} [${c.unit}] ${c.kind}`)).toEqual([
      'psv.surge [m] pose', 'psv.sway [m] pose', 'psv.heave [m] pose', 'psv.roll [rad] pose', 'psv.pitch [rad] pose', 'psv.yaw [rad] pose',
      'hawser, bow [kN] tension', 'wave [m] elevation', 'psv.crane tip.az [m/s²] acceleration',
    ]);
    const factors = [1, 1, 1, 1, 1, 1, 1000, 1, 1];
    for (let i = 0; i < 400; i++) {
      expect(Math.abs(record.time[i]! - source.time[i]!)).toBeLessThanOrEqual(1e-9 * Math.abs(source.time[i]!));
      for (let c = 0; c < 9; c++) {
        const want = source.values[c]![i]! * factors[c]!;
        expect(Math.abs(record.values[c]![i]! - want), `channel ${c} sample ${i}`).toBeLessThanOrEqual(5e-10 * Math.abs(want));
      }
    }
    expect(record.bodies.map((b) => b.name)).toEqual(['psv']);
    expect(record.bodies[0]!.pose.every((p) => p !== undefined)).toBe(true);
    expect(record.tensions[0]!.channel.name).toBe('hawser, bow');
    expect(record.accelerations[0]!.channel).toMatchObject({ body: 'psv', point: 'crane tip', axis: 'z' });
    expect(record.segments).toEqual([{ start: 0, end: 400 }]);
    expect(Math.abs(record.nominalStep - 0.1)).toBeLessThan(1e-12);
  });

  it('reads a Scenario export (JensenVessel in a regular wave) and finds the closed-form heave amplitude in it', () => {
    const hull = { length: 80, beam: 18, draft: 6, blockCoefficient: 0.7, waterplaneCoefficient: 0.8, gmt: 1.5 };
    const wave = new RegularWave({ amplitude: 1.5, period: 9, heading: 150 * DEG });
    const model = new JensenVessel(hull, wave, {}, { translate: false });
    const scenario = new Scenario({ bodies: [{ name: 'psv' }], model, clock: { fixedStep: 1 / 40 }, record: { interval: 0.1, capacity: 2000 } });
    scenario.advance(90);
    const { record, warnings } = read(scenario.toCSV());
    expect(warnings).toEqual([]);
    const heave = record.body('psv').pose[2]!;
    let max = 0;
    for (let i = 0; i < heave.length; i++) if (record.time[i]! > 45) max = Math.max(max, Math.abs(heave[i]!));
    const amplitude = 1.5 * Math.hypot(jensenMotions(hull, { omega: wave.omega, heading: wave.heading }).heave.re, jensenMotions(hull, { omega: wave.omega, heading: wave.heading }).heave.im);
    // Sampled at 0.1 s of a 9 s period: the largest sample is within 1 − cos(π·0.1/9) ≈ 6e-4 of the amplitude.
    expect(Math.abs(max / amplitude - 1)).toBeLessThan(1e-3);
  });
});

describe('readMeasurementCsv: units at the boundary', () => {
  it('converts deg, mm, cm, kN, MN, g and ms to SI', () => {
    const text = 'time [ms],ship.roll [deg],ship.heave [mm],ship.sway [cm],line 1 [kN],line 2 [MN],ship.bow.az [g],probe.elevation [cm]\n0,90,1500,20,3,0.5,1,-10\n250,45,-2,0,0,0,0.5,0\n';
    const { record } = read(text);
    expect(Array.from(record.time)).toEqual([0, 0.25]);
    expect(record.values[0]![0]).toBeCloseTo(Math.PI / 2, 15);
    expect(record.values[0]![1]).toBeCloseTo(Math.PI / 4, 15);
    expect(record.values[1]![0]).toBeCloseTo(1.5, 15);
    expect(record.values[1]![1]).toBeCloseTo(-0.002, 15);
    expect(record.values[2]![0]).toBeCloseTo(0.2, 15);
    expect(record.values[3]![0]).toBe(3000);
    expect(record.values[4]![0]).toBe(5e5);
    expect(record.values[5]![0]).toBe(9.80665);
    expect(record.values[6]![0]).toBeCloseTo(-0.1, 15);
    expect(record.elevations.map((e) => e.channel.name)).toEqual(['probe.elevation']);
  });

  it('refuses unknown units, wrong quantities and missing units, naming file, line and column', () => {
    let e = refused('time [s],ship.roll [grad]\n0,1\n');
    expect(e.code).toBe('twin.unknown-unit');
    expect(e.message).toBe("ship.csv, line 1: column 2: channel 'ship.roll' has the unknown unit 'grad'; use one of s, ms, min, m, cm, mm, ft, rad, deg, °, mrad, N, kN, MN, m/s^2, m/s², m/s2, mm/s^2, mm/s², g.");
    expect([e.fileName, e.line, e.column]).toEqual(['ship.csv', 1, 10]);
    expect(refusal('time [s],ship.roll [m]\n0,1\n')).toEqual(['twin.wrong-unit', "ship.csv, line 1: column 2: channel 'ship.roll' is a roll motion but its unit 'm' is a length; use one of rad, deg, °, mrad."]);
    expect(refusal('time [s],ship.heave\n0,1\n')).toEqual(['twin.missing-unit', "ship.csv, line 1: column 2: channel 'ship.heave' has no unit; write the header cell as 'ship.heave [unit]' (e.g. 'ship.heave [m]')."]);
    e = refused('time [h],ship.heave [m]\n0,1\n');
    expect(e.code).toBe('twin.unknown-unit');
    expect(e.message).toBe("ship.csv, line 1: the time column's unit is 'h'; use one of s, ms, min ('time [s]').");
    expect(e.column).toBe(1);
  });
});

describe('readMeasurementCsv: channels and structure', () => {
  it('refuses an unknown channel, or skips it with a warning when asked', () => {
    const text = '# logger v2\ntime [s],ship.heave [m],engine rpm [m]\n0,1,2\n0.5,1,2\n';
    const e = refused(text);
    expect(e.code).toBe('twin.unknown-channel');
    expect(e.message).toBe("ship.csv, line 2: column 3: channel 'engine rpm [m]' is not a measurement the twin knows; name it <body>.<surge|sway|heave|roll|pitch|yaw>, <body>.<point>.<ax|ay|az>, a tension with a force unit (N, kN, MN), or wave / <probe>.elevation.");
    expect(e.column).toBe(25);
    const { record, warnings } = read(text, { unknownChannels: 'ignore' });
    expect(record.channels.map((c) => c.name)).toEqual(['ship.heave']);
    expect(warnings.map((w) => w.code)).toEqual(['twin.unknown-channel']);
    expect(warnings[0]!.message).toMatch(/^ship\.csv, line 2, column 25: channel 'engine rpm \[m\]' is not a measurement .* The column is skipped\.$/);
  });

  it('refuses a repeated channel, a first column that is not the time, an empty file and a header without rows', () => {
    expect(refusal('time [s],a.heave [m],a.heave [m]\n0,1,1\n')).toEqual(['twin.duplicate-channel', "ship.csv, line 1: channel 'a.heave' appears twice (columns 2 and 3); each channel may appear once."]);
    expect(refusal('a.heave [m],time [s]\n0,1\n')).toEqual(['twin.csv-header', "ship.csv, line 1: column 1 is 'a.heave [m]'; the first column must be the sample time, e.g. 'time [s]'."]);
    expect(refusal('\n# only a comment\n')).toEqual(['twin.csv-empty', "ship.csv: no header line; the first line must name the columns, e.g. 'time [s],psv.heave [m],psv.roll [deg]'."]);
    expect(refusal('time [s],a.heave [m]\n')).toEqual(['twin.csv-empty', 'ship.csv: the header (line 1) is followed by no sample row.']);
  });

  it('refuses a row with the wrong number of cells (and says when the file looks truncated)', () => {
    expect(refusal('time [s],a.heave [m],a.roll [rad]\n0,1,2\n0.5,1,2,3\n1,1,2\n')).toEqual(['twin.csv-columns', 'ship.csv, line 3: found 4 cells, expected 3 as in the header on line 1. Check the separator (a comma) and that no row is split or merged.']);
    expect(refusal('time [s],a.heave [m],a.roll [rad]\n0,1,2\n0.5,1\n')).toEqual(['twin.csv-columns', 'ship.csv, line 3: found 2 cells, expected 3 as in the header on line 1. The file looks truncated; export it again or delete the incomplete row.']);
  });

  it('refuses a cell that is not a number and a missing time, naming the column', () => {
    const e = refused('time [s],a.heave [m],a.roll [rad]\n0,1,2\n0.5,1,x2\n');
    expect(e.code).toBe('twin.csv-number');
    expect(e.message).toBe("ship.csv, line 3: column 3 (a.roll) is 'x2', not a number.");
    expect(e.column).toBe(7);
    expect(refusal('time [s],a.heave [m]\n0,1\n,2\n')).toEqual(['twin.csv-number', "ship.csv, line 3: the time (column 1) is '', not a number; every sample needs its time."]);
    expect(refused('time [s],"a.heave [m]\n0,1\n').code).toBe('twin.csv-quote');
  });
});

describe('readMeasurementCsv: time order, repeats, gaps and missing values', () => {
  it('refuses samples out of order and a repeated time with different values; drops an exact repeat with a warning', () => {
    expect(refusal('time [s],a.heave [m]\n0,1\n0.5,2\n0.25,3\n')).toEqual(['twin.csv-order', 'ship.csv, line 4: time 0.25 s is earlier than 0.5 s on line 3; samples must be in time order (sort the file, or split a file merged from several recordings).']);
    expect(refusal('time [s],a.heave [m]\n0,1\n0.5,2\n0.5,3\n')).toEqual(['twin.csv-duplicate', 'ship.csv, line 4: a second sample at 0.5 s (the first is on line 3) with different values; remove one of them.']);
    const { record, warnings } = read('time [s],a.heave [m]\n0,1\n0.5,2\n0.5,2\n1,3\n');
    expect(Array.from(record.time)).toEqual([0, 0.5, 1]);
    expect(warnings).toEqual([{ code: 'twin.duplicate-sample', message: 'ship.csv, line 4: repeats the sample at 0.5 s of line 3; the copy is dropped.' }]);
  });

  it('reports a gap and splits the record there; the estimator input never spans it', () => {
    const rows = ['time [s],a.heave [m],a.roll [deg]'];
    for (let i = 0; i < 20; i++) rows.push(`${0.5 * i},${i},0`);
    for (let i = 0; i < 30; i++) rows.push(`${20 + 0.5 * i},${100 + i},1`);
    const { record, warnings } = read(rows.join('\n'));
    expect(warnings).toEqual([{ code: 'twin.gap', message: 'ship.csv, line 22: gap of 10.5 s after 9.5 s (line 21), 21.0 × the nominal step 0.5 s; the record is split into segments there, nothing is interpolated.' }]);
    expect(record.segments).toEqual([{ start: 0, end: 20 }, { start: 20, end: 50 }]);
    const input = record.toSeaStateInput();
    expect(input.time[0]).toBe(20);
    expect(input.time.length).toBe(30);
    expect(input.channels.heave![0]).toBe(100);
    expect(input.channels.roll![0]).toBeCloseTo(DEG, 15);
    expect(Object.keys(input.channels)).toEqual(['heave', 'roll']);
    expect(record.toSeaStateInput({ segment: 0 }).time.at(-1)).toBe(9.5);
    // A step just inside the tolerance is not a gap.
    expect(read('time [s],a.heave [m]\n0,0\n1,0\n2,0\n3.4,0\n4.4,0\n').warnings).toEqual([]);
  });

  it('keeps missing cells (empty, NaN, Infinity) as NaN with a warning, splitting the segments around them', () => {
    const { record, warnings } = read('time [s],a.heave [m],a.roll [rad]\n0,1,0\n1,,0\n2,1,NaN\n3,1,0\n4,1,Infinity\n5,1,0\n6,1,0\n');
    expect(warnings.map((w) => w.message)).toEqual([
      'ship.csv, line 3, column 3 (a.heave): empty cell, kept as a missing value; the record is split into segments around it, nothing is interpolated.',
      "ship.csv, line 4, column 5 (a.roll): 'NaN', kept as a missing value; the record is split into segments around it, nothing is interpolated.",
      "ship.csv, line 6, column 5 (a.roll): 'Infinity', kept as a missing value; the record is split into segments around it, nothing is interpolated.",
    ]);
    expect(Number.isNaN(record.values[0]![1]!)).toBe(true);
    expect(record.segments).toEqual([{ start: 0, end: 1 }, { start: 3, end: 4 }, { start: 5, end: 7 }]);
  });

  it('reports the first warnings of a kind one by one, then a summary', () => {
    const rows = ['time [s],a.heave [m]'];
    for (let i = 0; i < 8; i++) rows.push(`${i},`);
    const { warnings } = read(rows.join('\n'), { maxWarningsPerKind: 3 });
    expect(warnings.length).toBe(4);
    expect(warnings[3]!.message).toBe('ship.csv: 5 more twin.missing-value warnings like the ones above (8 in all).');
  });

  it('reads CRLF lines, a byte-order mark, comments between rows and quoted header cells', () => {
    const { record } = read('\ufefftime [s],"x.heave [m]"\r\n0,1\r\n# pause\r\n1,2\r\n');
    expect(record.channels[0]!.name).toBe('x.heave');
    expect(Array.from(record.values[0]!)).toEqual([1, 2]);
    expect(splitCsvLine('a,"b ""c"", d",e')).toEqual([{ text: 'a', column: 1 }, { text: 'b "c", d', column: 3 }, { text: 'e', column: 16 }]);
  });
});

describe('readMeasurementCsv: overflow and options (issue 24)', () => {
  it('a value that overflows (1e999, or 1e306 kN once in N) is a missing value with a warning, as the literal Infinity is', () => {
    const { record, warnings } = read('time [s],a.heave [m],hawser [kN]\n0,1,1\n1,1e999,1\n2,1,1e306\n3,1,1\n4,1,-1e306\n5,1,1\n');
    expect(warnings.map((w) => w.message)).toEqual([
      "ship.csv, line 3, column 3 (a.heave): '1e999' overflows (Infinity in SI), kept as a missing value; the record is split into segments around it, nothing is interpolated.",
      "ship.csv, line 4, column 5 (hawser): '1e306' overflows (Infinity in SI), kept as a missing value; the record is split into segments around it, nothing is interpolated.",
      "ship.csv, line 6, column 5 (hawser): '-1e306' overflows (-Infinity in SI), kept as a missing value; the record is split into segments around it, nothing is interpolated.",
    ]);
    expect(warnings.every((w) => w.code === 'twin.missing-value')).toBe(true);
    for (const column of record.values) for (const v of column) expect(Number.isNaN(v) || Number.isFinite(v)).toBe(true);
    expect(Number.isNaN(record.values[0]![1]!)).toBe(true);
    expect(Number.isNaN(record.values[1]![2]!)).toBe(true);
    expect(record.values[1]![0]).toBe(1000); // 1 kN, in range, is kept
    // 1e305 kN = 1e308 N is finite: kept.
    expect(read('time [s],hawser [kN]\n0,1e305\n1,1\n').record.values[0]![0]).toBe(1e308);
  });
  it('a time that overflows (1e999 s, or 1e307 min once in s) is refused naming line and column', () => {
    expect(refusal('time [s],a.heave [m]\n0,1\n1e999,1\n')).toEqual(['twin.csv-number', "ship.csv, line 3: the time (column 1) '1e999' is Infinity s, not a finite time; every sample needs its time."]);
    const e = refused('time [min],a.heave [m]\n0,1\n1e307,1\n');
    expect([e.code, e.line, e.column]).toEqual(['twin.csv-number', 3, 1]);
    expect(refusal('time [s],a.heave [m]\n0,1\nInfinity,1\n')[0]).toBe('twin.csv-number');
    // Two finite times whose step overflows.
    expect(refusal('time [s],a.heave [m]\n-1e308,1\n1e308,1\n')).toEqual(['twin.csv-number', 'ship.csv, line 3: the step from -1e+308 s (line 2) to 1e+308 s is not a finite time; check the time column.']);
  });
  it('refuses gapTolerance NaN, −1, 0 or 0.5 and nominalStep 0, −1, NaN or Infinity with twin.invalid-option', () => {
    const text = 'time [s],a.heave [m]\n0,1\n1,1\n';
    for (const gapTolerance of [Number.NaN, -1, 0, 0.5]) {
      const e = refused(text, { gapTolerance });
      expect([e.code, e.field]).toEqual(['twin.invalid-option', 'gapTolerance']);
      expect(e.message).toBe(`ship.csv: option gapTolerance must be a number ≥ 1 (a step longer than gapTolerance × the nominal step is a gap), got ${gapTolerance}.`);
    }
    for (const nominalStep of [0, -1, Number.NaN, Infinity]) {
      const e = refused(text, { nominalStep });
      expect([e.code, e.field]).toEqual(['twin.invalid-option', 'nominalStep']);
    }
    // The bounds themselves are accepted: gapTolerance 1 and Infinity (no gaps at all).
    expect(read('time [s],a.heave [m]\n0,1\n1,1\n5,1\n', { gapTolerance: Infinity }).record.segments).toEqual([{ start: 0, end: 3 }]);
    expect(read('time [s],a.heave [m]\n0,1\n1,1\n2,1\n', { gapTolerance: 1 }).warnings).toEqual([]);
  });
});

describe('header cells without units (the units and body options)', () => {
  const bare = 't,heave,roll,pitch\n0,0.5,1,-2\n0.5,0.25,2,-1\n';
  const explicit = 'time [s],vessel.heave [m],vessel.roll [deg],vessel.pitch [deg]\n0,0.5,1,-2\n0.5,0.25,2,-1\n';

  it('reads t,heave,roll,pitch in the given units, as the same file with units written, with one warning per assumed column', () => {
    const { record, warnings } = read(bare, { units: { time: 's', length: 'm', angle: 'deg' }, body: 'vessel' });
    const reference = read(explicit).record;
    expect(record.channels.map((c) => c.name)).toEqual(['vessel.heave', 'vessel.roll', 'vessel.pitch']);
    expect(record.values.map((v) => Array.from(v))).toEqual(reference.values.map((v) => Array.from(v)));
    expect(Array.from(record.time)).toEqual(Array.from(reference.time));
    expect(warnings.map((w) => w.code)).toEqual(['twin.unit-assumed', 'twin.unit-assumed', 'twin.unit-assumed', 'twin.unit-assumed']);
    expect(warnings[2]!.message).toBe("ship.csv, line 1, column 9: 'roll' has no unit; read as vessel.roll [deg] (the units option).");
  });

  it('converts the assumed units to SI (mm, rad, ms) and keeps units written in the header', () => {
    const { record } = read('t,heave,roll [deg]\n0,500,1\n250,250,2\n', { units: { time: 'ms', length: 'mm', angle: 'rad' }, body: 'b' });
    expect(Array.from(record.time)).toEqual([0, 0.25]);
    expect(record.values[0]![0]).toBeCloseTo(0.5, 15);
    expect(record.values[1]![0]).toBeCloseTo(DEG, 15);
  });

  it('without the options the bare header is still refused; a unit-less column that is no channel is refused; bad options are errors', () => {
    expect(refused(bare).code).toBe('twin.unknown-unit'); // the time column 't' has no unit
    expect(refused(bare, { units: { time: 's', length: 'm', angle: 'deg' } }).code).toBe('twin.missing-unit'); // 'heave' names no body
    expect(refused('time [s],line 1\n0,1\n', { units: { length: 'm' } }).code).toBe('twin.missing-unit'); // never a tension
    const bad = refused(bare, { units: { angle: 'm' } });
    expect([bad.code, bad.message]).toEqual(['twin.invalid-option', "ship.csv: option units.angle is 'm'; use one of rad, deg, °, mrad."]);
  });
});
