// The `time-domain` kind of study (issue 26) on the data/barge box barge (Capytaine, 23 periods, mean drift in
// barge.8): the columns, a cell's heave and pitch against the frequency-domain prediction of the same sea
// components (solveRaos + seaResponseStatistics), the statistics against the same model built and stepped by hand, the
// go column, a calm sea, the mooring's mean tension and the drift offset against their static values, determinism
// across loads and orders, and every bad field of the study file refused with its name.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  CumminsModel,
  DriftLoads,
  MooringLine,
  MooringSystem,
  criticalDampingMatrix,
  dofChannel,
  irregularSea,
  jonswapSpectrum,
  readBemio,
  readCapytaineDataset,
  readWamit,
  rigidBodyMassMatrix,
  seaResponseStatistics,
  solveRaos,
  transferFromRaoTable,
  VesselHydroError,
  type HydroWarning,
  runTimeDomainCell,
  timeDomainStudy,
  type TimeDomainCase,
  DEFAULT_ROLL_DAMPING,
  cellCount,
  parseStudy,
  STUDY_KINDS,
} from '../../../src/index.js';
import { readTimeDomainSpec } from '../../../src/simulation/study/timeDomainCase.js';
import type { Study, StudyCell, StudyLoadContext } from '../../../src/simulation/study/kind.js';
import { thrown } from '../../helpers/thrown.js';

/** The barge's mass as data/barge/barge.json gives it: 10 250 t, G 1 m above the waterplane, radii 7, 26, 27 m. */
const BARGE_MASS = { mass: 10250000, cog: [0, 0, 1], radiiOfGyration: [7, 26, 27] };

/** A load context over data/barge (WAMIT .1 .3 .hst, and .8 when `drift`), warnings kept in `warnings`. */
function bargeContext(warnings: HydroWarning[] = [], drift = true): StudyLoadContext {
  const dir = 'data/barge/';
  return {
    readText: async (p) => readFileSync(dir + p, 'utf8'),
    readBytes: async (p) => readFileSync(dir + p),
    readDatabase: async (p) => {
      const stem = p.replace(/\.\w+$/, '');
      const files: Record<string, string> = {};
      for (const ext of ['1', '3', 'hst', ...(drift ? ['8'] : [])]) files[ext] = readFileSync(`${dir}${stem}.${ext}`, 'utf8');
      return readWamit(files, { baseName: stem, rho: 1025, g: 9.81 });
    },
    onWarning: (w) => warnings.push(w),
  };
}

/** A study of the barge: `case` fields over the defaults of the test (0.1 s step, short runs). */
function bargeStudy(caseFields: Record<string, unknown> = {}, more: Partial<Study> = {}): Study {
  return {
    name: 'barge',
    kind: 'time-domain',
    seed: 1,
    axes: [
      { name: 'hs', values: [2] },
      { name: 'tp', values: [8, 10] },
    ],
    case: { database: 'barge.1', mass: BARGE_MASS, timeStep: 0.1, ramp: 20, transient: 40, duration: 120, ...caseFields },
    statistics: undefined,
    criteria: undefined,
    fileName: 'barge.study.json',
    digest: '0',
    ...more,
  };
}

function cell(values: Record<string, number>, seed = 7, index = 0): StudyCell {
  return { index, values, seed };
}

/** Four lines in a spread, 45° off the barge's axes, 200 m of chain (1000 N/m in water, EA 1 GN) in 50 m of water. */
const SPREAD = [45, 135, 225, 315].map((deg) => {
  const c = Math.cos((deg * Math.PI) / 180);
  const s = Math.sin((deg * Math.PI) / 180);
  return { fairlead: [40 * Math.sign(c), 8 * Math.sign(s), -5], anchor: [40 * Math.sign(c) + 185 * c, 8 * Math.sign(s) + 185 * s, -50], length: 200, weight: 1000, stiffness: 1e9 };
});

describe('timeDomainStudy: columns and load', () => {
  it('names every channel of the database and the lines, each statistic with its unit, and go after them', async () => {
    const study = bargeStudy({ mooring: { lines: SPREAD } }, { criteria: [{ column: 'body 1.heave max [m]', max: 2 }] });
    timeDomainStudy.check(study);
    const c = await timeDomainStudy.load(study, bargeContext());
    const names = timeDomainStudy.columns(study, c).map((col) => col.name);
    expect(names.slice(0, 4)).toEqual(['body 1.surge max [m]', 'body 1.surge min [m]', 'body 1.surge mean [m]', 'body 1.surge std [m]']);
    expect(names).toContain('body 1.roll std [deg]');
    expect(names).toContain('line 1 tension max [N]');
    expect(names).toContain('line 4 tension std [N]');
    expect(names.length).toBe(4 * (6 + 4) + 1);
    expect(timeDomainStudy.columns(study, c).at(-1)).toEqual({ name: 'go', role: 'go', type: 'number' });
    expect(c.drift).toBe(true); // barge.8 and a mooring: drift by default
  });

  it('gives the columns of explicit channels without the case, and asks for the case otherwise', () => {
    const study = bargeStudy({}, { statistics: { channels: ['body 1.heave', 'body 1.pitch'], of: ['std', 'max'] } });
    expect(timeDomainStudy.columns(study).map((c) => c.name)).toEqual(['body 1.heave std [m]', 'body 1.heave max [m]', 'body 1.pitch std [deg]', 'body 1.pitch max [deg]']);
    const e = thrown(() => timeDomainStudy.columns(bargeStudy()));
    expect([e.code, e.field]).toEqual(['study.invalid', 'statistics.channels']);
  });

  it('takes the mass matrices of the database when it has them, and says which body lacks one', async () => {
    const e = await thrownAsync(() => timeDomainStudy.load(bargeStudy({ mass: undefined }), bargeContext()));
    expect([e.code, e.field]).toEqual(['study.invalid', 'case.mass']);
    expect(e.message).toContain("no mass matrix for 'body 1'");
    const base = bargeContext();
    const withMass: StudyLoadContext = {
      ...base,
      readDatabase: async (p) => {
        const db = await base.readDatabase(p);
        return db.withBodies([{ name: 'barge', massMatrix: rigidBodyMassMatrix({ mass: 10250000, cog: [0, 0, 1], radiiOfGyration: [7, 26, 27] }) }]);
      },
    };
    const study = bargeStudy({ mass: undefined });
    const fromDb = await timeDomainStudy.load(study, withMass);
    const given = await timeDomainStudy.load(bargeStudy(), base);
    expect(fromDb.mass).toEqual(given.mass);
    expect(values(fromDb, study, cell({ hs: 2, tp: 8 }))['barge.heave std [m]']).toBeGreaterThan(0);
  });
});

async function thrownAsync(f: () => Promise<unknown>): Promise<VesselHydroError> {
  try {
    await f();
  } catch (e) {
    if (e instanceof VesselHydroError) return e;
    throw e;
  }
  throw new Error('expected a VesselHydroError');
}

function values(c: TimeDomainCase, study: Study, x: StudyCell): Record<string, number> {
  return runTimeDomainCell(c, x, study).values as Record<string, number>;
}

describe('timeDomainStudy: the numbers of a cell', () => {
  it('gives the heave and pitch std and most probable maximum of the frequency-domain prediction of the same sea components (within 5 %)', async () => {
    // Free-floating barge in head seas: heave and pitch are linear, so a long run's std tends to
    // √(Σ Aᵢ²/2 |H(ωᵢ)|²) with H the RAOs of the same mass and damping (solveRaos).
    const study = bargeStudy({ duration: 1800, drift: false }, { statistics: { of: ['max', 'min', 'mean', 'std', 'mpm'] } });
    const c = await timeDomainStudy.load(study, bargeContext());
    const x = cell({ hs: 2, tp: 10 }, 11);
    const v = values(c, study, x);
    const sea = irregularSea(jonswapSpectrum({ hs: 2, tp: 10, gamma: 3.3 }), { count: 200, seed: 11, heading: Math.PI });
    const raos = solveRaos(c.database, { mass: c.mass, externalDamping: c.externalDamping });
    const [heave, pitch] = seaResponseStatistics(transferFromRaoTable(raos), sea, [dofChannel(2, 6), dofChannel(4, 6)], { durationS: 1800 });
    // The most probable maximum of the 30 minutes from the run's own σ and zero-crossing period, and from the moments.
    expect(Math.abs(v['body 1.heave mpm [m]']! / heave!.mostProbableMaximum - 1)).toBeLessThan(0.05);
    expect(Math.abs(v['body 1.pitch mpm [deg]']! / ((pitch!.mostProbableMaximum * 180) / Math.PI) - 1)).toBeLessThan(0.05);
    // Its zero-crossing period, Tz = D / exp((mpm − mean)² / 2σ²), against 2π√(m0/m2) of the same components.
    const lift = (v['body 1.heave mpm [m]']! - v['body 1.heave mean [m]']!) / v['body 1.heave std [m]']!;
    expect(Math.abs(1800 / Math.exp((lift * lift) / 2) / heave!.zeroCrossingPeriod - 1)).toBeLessThan(0.03);
    expect(Math.abs(v['body 1.heave std [m]']! / heave!.rms - 1)).toBeLessThan(0.05);
    expect(Math.abs(v['body 1.pitch std [deg]']! / ((pitch!.rms * 180) / Math.PI) - 1)).toBeLessThan(0.05);
    expect(v['body 1.heave max [m]']!).toBeGreaterThan(2 * heave!.rms);
    expect(Math.abs(v['body 1.heave mean [m]']!)).toBeLessThan(0.05 * heave!.rms);
  }, 30000);

  it('equals the same model built from the library parts and stepped by hand', async () => {
    const study = bargeStudy({ drift: false, damping: { roll: 0.08 } });
    const c = await timeDomainStudy.load(study, bargeContext());
    const x = cell({ hs: 2, tp: 8 }, 3);
    const v = values(c, study, x);
    const db = c.database;
    const mass = rigidBodyMassMatrix({ mass: 10250000, cog: [0, 0, 1], radiiOfGyration: [7, 26, 27] });
    const sea = irregularSea(jonswapSpectrum({ hs: 2, tp: 8, gamma: 3.3 }), { count: 200, seed: 3, heading: Math.PI });
    const model = new CumminsModel({ database: db, mass, externalDamping: criticalDampingMatrix(db, mass, [0, 0, 0, 8, 0, 0]), waves: sea, rampDuration: 20, timeStep: 0.1, radiation: c.radiation! });
    const heave: number[] = [];
    for (let k = 1; k <= 1600; k++) {
      model.advance(0.1);
      if (k > 400) heave.push(model.pose[2]!);
    }
    const mean = heave.reduce((a, b) => a + b, 0) / heave.length;
    const std = Math.sqrt(heave.reduce((a, b) => a + (b - mean) ** 2, 0) / heave.length);
    expect(v['body 1.heave max [m]']).toBe(Math.max(...heave));
    expect(v['body 1.heave min [m]']).toBe(Math.min(...heave));
    expect(Math.abs(v['body 1.heave std [m]']! - std)).toBeLessThan(1e-12 * std);
    expect(Math.abs(v['body 1.heave mean [m]']! - mean)).toBeLessThan(1e-12 * std);
  });

  it('sets go to 1 when every criterion holds and 0 when one fails', async () => {
    const probe = bargeStudy();
    const c0 = await timeDomainStudy.load(probe, bargeContext());
    const x = cell({ hs: 2, tp: 8 });
    const heaveMax = values(c0, probe, x)['body 1.heave max [m]']!;
    const goOf = async (criteria: unknown[]): Promise<number> => {
      const study = bargeStudy({}, { criteria });
      return values(await timeDomainStudy.load(study, bargeContext()), study, x).go!;
    };
    expect(await goOf([{ column: 'body 1.heave max [m]', max: heaveMax }])).toBe(1);
    expect(await goOf([{ column: 'body 1.heave max [m]', max: heaveMax * 0.999 }])).toBe(0);
    expect(await goOf([{ column: 'body 1.heave max [m]', max: heaveMax * 1.001 }, { column: 'body 1.heave max [m]', min: heaveMax * 1.0001 }])).toBe(0);
    expect(await goOf([{ column: 'body 1.heave max [m]', min: 0, max: heaveMax * 1.001 }, { column: 'body 1.pitch std [deg]', max: 90 }])).toBe(1);
  });

  it('keeps a free barge still in a calm sea (hs 0) and moves it by about hs in a tiny one', async () => {
    const study = bargeStudy({ drift: false });
    const c = await timeDomainStudy.load(study, bargeContext());
    const calm = values(c, study, cell({ hs: 0, tp: 8 }));
    for (const [name, value] of Object.entries(calm)) expect([name, Math.abs(value)]).toEqual([name, 0]);
    const tiny = values(c, study, cell({ hs: 1e-4, tp: 8 }));
    expect(tiny['body 1.heave std [m]']!).toBeGreaterThan(0);
    expect(tiny['body 1.heave max [m]']!).toBeLessThan(1e-4);
  });

  it('gives the moored barge in a calm sea its static line tension, and in waves the offset of the static balance with the mean drift', async () => {
    // 20 % of critical in surge (about the moored surge period, ≈ 130 s) damps the start and the slow-drift resonance.
    const study = bargeStudy({ mooring: { lines: SPREAD }, damping: { surge: 0.2 }, transient: 300, duration: 900 });
    const c = await timeDomainStudy.load(study, bargeContext());
    // Calm: the tension stays the catenary's at rest, up to the heave the lines' weight pulls down (small).
    const calm = values(c, study, cell({ hs: 0, tp: 8 }));
    const line = new MooringLine({ fairlead: SPREAD[0]!.fairlead, anchor: SPREAD[0]!.anchor, length: 200, weight: 1000, ea: 1e9 }).update([0, 0, 0, 0, 0, 0]);
    expect(Math.abs(calm['line 1 tension mean [N]']! / line.fairleadTension - 1)).toBeLessThan(0.01);
    // Head seas: the mean surge is where the lines balance the sea's mean drift force (bisection on the catenaries).
    const waves = values(c, study, cell({ hs: 3, tp: 8 }, 5));
    const sea = irregularSea(jonswapSpectrum({ hs: 3, tp: 8, gamma: 3.3 }), { count: 200, seed: 5, heading: Math.PI });
    const drift = new DriftLoads({ database: c.database, sea }).mean[0]!;
    const system = new MooringSystem(SPREAD.map((l) => ({ fairlead: l.fairlead, anchor: l.anchor, length: l.length, weight: l.weight, ea: l.stiffness })));
    let lo = -20;
    let hi = 0;
    for (let i = 0; i < 60; i++) {
      const mid = (lo + hi) / 2;
      if (system.loads([mid, 0, 0, 0, 0, 0])[0]! + drift > 0) lo = mid;
      else hi = mid;
    }
    expect(lo).toBeLessThan(-0.5);
    expect(Math.abs(waves['body 1.surge mean [m]']! / lo - 1)).toBeLessThan(0.05);
  }, 30000);

  it('starts a moored barge at the static balance of its lines and the hydrostatics, so a calm sea stays still', async () => {
    // The spread with its bow port line 5 m shorter: it pulls the barge towards its anchor, down and over; released
    // from rest the barge would swing about that offset.
    const lines = [{ ...SPREAD[0]!, length: 195 }, ...SPREAD.slice(1)];
    const study = bargeStudy({ mooring: { lines }, duration: 60 });
    const c = await timeDomainStudy.load(study, bargeContext());
    const x = Array.from(c.start);
    expect(x[0]!).toBeGreaterThan(0.1);
    expect(x[1]!).toBeGreaterThan(0.1);
    // The balance, checked with the lines and the database's restoring: line loads = C·x in every DOF.
    const loads = new MooringSystem(lines.map((l) => ({ fairlead: l.fairlead, anchor: l.anchor, length: l.length, weight: l.weight, ea: l.stiffness }))).loads(c.start);
    const restoring = c.database.restoring.map((row) => row.reduce((sum, v, j) => sum + v * x[j]!, 0));
    expect(-loads[2]!).toBeGreaterThan(1e5);
    for (const dof of [0, 1, 2, 3, 4, 5]) expect([dof, Math.abs(loads[dof]! - restoring[dof]!) < 1e-6 * -loads[2]! * (dof < 3 ? 1 : 100)]).toEqual([dof, true]);
    const calm = values(c, study, cell({ hs: 0, tp: 8 }));
    expect(calm['body 1.surge mean [m]']).toBeCloseTo(x[0]!, 6);
    expect(calm['body 1.heave mean [m]']).toBeCloseTo(x[2]!, 6);
    for (const name of ['body 1.surge std [m]', 'body 1.sway std [m]', 'body 1.heave std [m]', 'body 1.roll std [deg]', 'body 1.pitch std [deg]']) expect([name, calm[name]! < 1e-6]).toEqual([name, true]);
    expect(calm['line 1 tension std [N]']! / calm['line 1 tension mean [N]']!).toBeLessThan(1e-6);
  });

  it("reports the database's warnings once at load, not again for every cell; a cell's own warnings reach the context", async () => {
    const warnings: HydroWarning[] = [];
    const study = bargeStudy({ drift: false });
    const c = await timeDomainStudy.load(study, bargeContext(warnings));
    const atLoad = warnings.map((w) => w.code);
    expect(atLoad).toContain('cummins.negative-damping'); // barge.1's heave and pitch damping below zero at 2 periods
    warnings.length = 0;
    values(c, study, cell({ hs: 2, tp: 6 }));
    values(c, study, cell({ hs: 2, tp: 6 }, 8, 1));
    expect(warnings.filter((w) => w.code === 'cummins.negative-damping' || w.code === 'cummins.fit-tolerance')).toEqual([]);
    // Tp 6 s puts components beyond the table's shortest period (3 s): each cell's model says so once.
    expect(warnings.filter((w) => w.code === 'cummins.period-extrapolated').length).toBe(2);
  });

  it('starts a barge on a single line where the line hangs slack, 30 m towards its anchor, and keeps it there', async () => {
    const study = bargeStudy({ mooring: { lines: [SPREAD[0]] }, duration: 60 });
    const warnings: HydroWarning[] = [];
    const c = await timeDomainStudy.load(study, bargeContext(warnings));
    expect(warnings.map((w) => w.code)).not.toContain('study.no-equilibrium');
    // Nothing else holds the barge horizontally: it balances where the chain's horizontal tension vanishes, its
    // fairlead (length − depth) = 200 − 45 m from the anchor horizontally, along the 45° line to it.
    const line = new MooringLine({ fairlead: SPREAD[0]!.fairlead, anchor: SPREAD[0]!.anchor, length: 200, weight: 1000, ea: 1e9 }).update(c.start);
    expect(line.catenary.fairleadHorizontal).toBeLessThan(1);
    expect(Math.abs(c.start[0]! - c.start[1]!)).toBeLessThan(0.5);
    expect(Math.hypot(c.start[0]!, c.start[1]!)).toBeGreaterThan(185 - 155 - 1);
    const calm = values(c, study, cell({ hs: 0, tp: 8 }));
    expect(calm['body 1.surge std [m]']!).toBeLessThan(1e-3);
  });

  it('warns and starts at rest when the equilibrium is beyond the search (a single line in 2 km of water, slack 1.2 km away)', async () => {
    const warnings: HydroWarning[] = [];
    // Anchor 2 km ahead and 2 km down, 2830 m of chain: it hangs slack only 835 m from the anchor horizontally.
    const deep = [{ fairlead: [40, 0, -5], anchor: [2040, 0, -2000], length: 2830, weight: 1000, stiffness: 1e10 }];
    const c = await timeDomainStudy.load(bargeStudy({ mooring: { lines: deep } }), bargeContext(warnings));
    expect(warnings.map((w) => w.code)).toContain('study.no-equilibrium');
    expect(Array.from(c.start)).toEqual([0, 0, 0, 0, 0, 0]);
  });

  it('breaks a line above its breaking load: it carries nothing from then on, and the warning reaches the context', async () => {
    const line = new MooringLine({ fairlead: SPREAD[0]!.fairlead, anchor: SPREAD[0]!.anchor, length: 200, weight: 1000, ea: 1e9 }).update([0, 0, 0, 0, 0, 0]);
    const lines = [{ ...SPREAD[0]!, breakingLoad: 1.2 * line.fairleadTension }, ...SPREAD.slice(1)];
    const warnings: HydroWarning[] = [];
    const study = bargeStudy({ mooring: { lines }, damping: { surge: 0.2 }, transient: 40, duration: 300 });
    const c = await timeDomainStudy.load(study, bargeContext(warnings));
    expect(warnings.filter((w) => w.code === 'mooring.line-broken')).toEqual([]);
    const v = values(c, study, cell({ hs: 3, tp: 8 }, 5));
    expect(warnings.filter((w) => w.code === 'mooring.line-broken').length).toBe(1);
    expect(warnings.find((w) => w.code === 'mooring.line-broken')!.message).toContain('line 1 broke');
    expect(v['line 1 tension min [N]']).toBe(0);
    expect(v['line 1 tension max [N]']!).toBeLessThanOrEqual(1.2 * line.fairleadTension);
    expect(v['line 2 tension min [N]']!).toBeGreaterThan(0);
  });

  it('gives the same numbers for Pierson–Moskowitz and JONSWAP with gamma 1, and spreading moves the barge in roll', async () => {
    const pm = bargeStudy({ sea: { spectrum: 'pierson-moskowitz' } });
    const j1 = bargeStudy({ sea: { gamma: 1 } });
    const x = cell({ hs: 2, tp: 8 });
    const a = values(await timeDomainStudy.load(pm, bargeContext()), pm, x);
    const b = values(await timeDomainStudy.load(j1, bargeContext()), j1, x);
    expect(a).toEqual(b);
    const spread = bargeStudy({ sea: { spreading: 2 } });
    const s = values(await timeDomainStudy.load(spread, bargeContext()), spread, x);
    expect(s['body 1.roll std [deg]']!).toBeGreaterThan(1e3 * Math.abs(b['body 1.roll std [deg]']!));
  });
});

describe('timeDomainStudy: determinism', () => {
  it('gives bit-identical values for a cell in fresh loads, in any order, with progress reported', async () => {
    const study = bargeStudy({ mooring: { lines: SPREAD } }, { axes: [{ name: 'hs', values: [1, 3] }, { name: 'tp', values: [8] }, { name: 'replication', values: [1, 2] }] });
    const cells = [cell({ hs: 1, tp: 8, replication: 1 }, 101, 0), cell({ hs: 1, tp: 8, replication: 2 }, 202, 1), cell({ hs: 3, tp: 8, replication: 1 }, 303, 2)];
    const first = await timeDomainStudy.load(study, bargeContext());
    const forward = cells.map((x) => values(first, study, x));
    const second = await timeDomainStudy.load(study, bargeContext());
    const progress: number[] = [];
    const backward = [...cells].reverse().map((x) => runTimeDomainCell(second, x, study, (f) => progress.push(f)).values as Record<string, number>).reverse();
    for (let i = 0; i < cells.length; i++) {
      for (const [name, value] of Object.entries(forward[i]!)) expect([name, Object.is(value, backward[i]![name])]).toEqual([name, true]);
    }
    expect(forward[0]).not.toEqual(forward[1]); // another seed, another sea
    expect(progress.at(-1)).toBe(1);
  }, 30000);
});

describe('timeDomainStudy: bad study files', () => {
  const cases: [string, Partial<Study> | Record<string, unknown>, string][] = [
    ['no database', { database: undefined }, 'case.database'],
    ['an unknown case field', { tiemStep: 0.1 }, 'case.tiemStep'],
    ['a zero step', { timeStep: 0 }, 'case.timeStep'],
    ['a step in ms', { timeStep: 50 }, 'case.timeStep'],
    ['a negative transient', { transient: -1 }, 'case.transient'],
    ['a ramp longer than the transient', { ramp: 50 }, 'case.ramp'],
    ['a zero duration', { duration: 0 }, 'case.duration'],
    ['a duration of a few steps', { duration: 0.5 }, 'case.duration'],
    ['a text depth', { waterDepth: 'deep' }, 'case.waterDepth'],
    ['a negative depth', { waterDepth: -50 }, 'case.waterDepth'],
    ['a zero g', { g: 0 }, 'case.g'],
    ['roll damping in percent', { damping: { roll: 5 } }, 'case.damping.roll'],
    ['an unknown DOF', { damping: { rol: 0.05 } }, 'case.damping.rol'],
    ['an unknown memory', { memory: 'fft' }, 'case.memory'],
    ['drift as text', { drift: 'yes' }, 'case.drift'],
    ['an empty mass list', { mass: [] }, 'case.mass'],
    ['a mass in t as text', { mass: { ...BARGE_MASS, mass: '10250 t' } }, 'case.mass.mass'],
    ['a mass without radii', { mass: { mass: 1e7, cog: [0, 0, 0] } }, 'case.mass.radiiOfGyration'],
    ['a zero radius', { mass: [{ ...BARGE_MASS, radiiOfGyration: [0, 26, 27] }] }, 'case.mass[0].radiiOfGyration'],
    ['a cog of two numbers', { mass: { ...BARGE_MASS, cog: [0, 1] } }, 'case.mass.cog'],
    ['an unknown spectrum', { sea: { spectrum: 'bretschneider' } }, 'case.sea.spectrum'],
    ['gamma below 1', { sea: { gamma: 0.5 } }, 'case.sea.gamma'],
    ['gamma with Pierson–Moskowitz', { sea: { spectrum: 'pierson-moskowitz', gamma: 2 } }, 'case.sea.gamma'],
    ['hs also an axis', { sea: { hs: 2 } }, 'case.sea.hs'],
    ['a fractional component count', { sea: { components: 10.5 } }, 'case.sea.components'],
    ['a negative spreading', { sea: { spreading: -1 } }, 'case.sea.spreading'],
    ['an unknown sea field', { sea: { heigth: 2 } }, 'case.sea.heigth'],
    ['lines not a list', { mooring: { lines: SPREAD[0] } }, 'case.mooring.lines'],
    ['a line without length', { mooring: { lines: [{ ...SPREAD[0], length: undefined }] } }, 'case.mooring.lines[0].length'],
    ['a line of negative weight', { mooring: { lines: [{ ...SPREAD[0], weight: -1 }] } }, 'case.mooring.lines[0].weight'],
    ['a line anchor of text', { mooring: { lines: [{ ...SPREAD[0], anchor: 'seabed' }] } }, 'case.mooring.lines[0].anchor'],
    ['two lines of one name', { mooring: { lines: [{ ...SPREAD[0], name: 'a' }, { ...SPREAD[1], name: 'a' }] } }, 'case.mooring.lines[1].name'],
    ['a line on body −1', { mooring: { lines: [{ ...SPREAD[0], body: -1 }] } }, 'case.mooring.lines[0].body'],
    ['statistics not an object', { statistics: ['max'] }, 'statistics'],
    ['an unknown statistic', { statistics: { of: ['max', 'p99'] } }, 'statistics.of'],
    ['a statistic twice', { statistics: { of: ['max', 'max'] } }, 'statistics.of'],
    ['an empty channel list', { statistics: { channels: [] } }, 'statistics.channels'],
    ['criteria not a list', { criteria: { column: 'go', max: 1 } }, 'criteria'],
    ['a criterion without limit', { criteria: [{ column: 'body 1.heave max [m]' }] }, 'criteria[0].max'],
    ['a criterion min above max', { criteria: [{ column: 'body 1.heave max [m]', min: 3, max: 2 }] }, 'criteria[0].min'],
    ['a criterion of an unknown field', { criteria: [{ column: 'body 1.heave max [m]', below: 2 }] }, 'criteria[0].below'],
    ['a negative hs axis value', { axes: [{ name: 'hs', values: [2, -1] }, { name: 'tp', values: [8] }] }, 'axes.hs'],
    ['a zero tp axis value', { axes: [{ name: 'hs', values: [2] }, { name: 'tp', values: [0] }] }, 'axes.tp'],
    ['no tp at all', { axes: [{ name: 'hs', values: [2] }] }, 'case.sea.tp'],
  ];
  const STUDY_KEYS = ['statistics', 'criteria', 'axes'];
  for (const [title, change, field] of cases) {
    it(`refuses ${title} naming ${field}`, () => {
      const study = bargeStudy();
      const caseFields = { ...study.case } as Record<string, unknown>;
      const more: Record<string, unknown> = {};
      for (const [k, v] of Object.entries(change)) (STUDY_KEYS.includes(k) ? more : caseFields)[k] = v;
      const e = thrown(() => timeDomainStudy.check({ ...study, ...more, case: caseFields }));
      expect([e.code, e.field]).toEqual(['study.invalid', field]);
      expect(e.message).toContain(field);
      expect(e.fileName).toBe('barge.study.json');
    });
  }

  it('refuses at load a drift the database lacks, a line on an unknown body, a line out of reach, an unknown channel or criterion column', async () => {
    const failures: [Record<string, unknown>, Partial<Study>, string, boolean][] = [
      [{ drift: true }, {}, 'case.drift', false],
      [{ mass: [BARGE_MASS, BARGE_MASS] }, {}, 'case.mass', true],
      [{ mooring: { lines: [{ ...SPREAD[0], body: 'tug' }] } }, {}, 'case.mooring.lines[0].body', true],
      [{ mooring: { lines: [{ ...SPREAD[0], length: 50, stiffness: undefined }] } }, {}, 'case.mooring.lines', true],
      [{}, { statistics: { channels: ['barge.heave'] } }, 'statistics.channels[0]', true],
      [{}, { criteria: [{ column: 'body 1.heave max [cm]', max: 200 }] }, 'criteria[0].column', true],
    ];
    for (const [caseFields, more, field, drift] of failures) {
      const e = await thrownAsync(() => timeDomainStudy.load(bargeStudy(caseFields, more), bargeContext([], drift)));
      expect([e.code, e.field]).toEqual(['study.invalid', field]);
    }
  });

  it('warns of drift on an unmoored body', async () => {
    const warnings: HydroWarning[] = [];
    await timeDomainStudy.load(bargeStudy({ drift: true, memory: 'convolution' }), bargeContext(warnings));
    expect(warnings.map((w) => w.code)).toContain('study.drift-unmoored');
  });
});

describe('timeDomainStudy: several bodies', () => {
  it('runs the side-by-side ships of data/side-by-side-lid (masses from its .mmx), the channels of each body under its name', async () => {
    const dir = 'data/side-by-side-lid/';
    const context: StudyLoadContext = {
      ...bargeContext(),
      readDatabase: async () => {
        const files: Record<string, string> = {};
        for (const ext of ['1', '3', 'hst', 'mmx']) files[ext] = readFileSync(`${dir}side-by-side-lid.${ext}`, 'utf8');
        return readWamit(files, { baseName: 'side-by-side-lid', rho: 1025, g: 9.81 });
      },
    };
    // Two lines on the second ship, fore and aft along x from its origin (the first ship floats free).
    const lines = [1, -1].map((side) => ({ body: 'body 2', fairlead: [side * 100, 0, -10], anchor: [side * 400, 0, -100], length: 330, weight: 1000, stiffness: 1e9 }));
    const study = bargeStudy({ database: 'side-by-side-lid.1', mass: undefined, memory: 'convolution', duration: 60, mooring: { lines } }, { statistics: { of: ['std'] } });
    const warnings: HydroWarning[] = [];
    const c = await timeDomainStudy.load(study, { ...context, onWarning: (w) => warnings.push(w) });
    expect(warnings.map((w) => w.code)).not.toContain('study.no-equilibrium');
    const names = c.database.bodies.map((b) => b.name);
    expect(names.length).toBe(2);
    expect(c.lineBodies).toEqual([1, 1]);
    const v = values(c, study, cell({ hs: 2, tp: 10 }));
    expect(Object.keys(v)).toEqual([...names.flatMap((b) => ['surge [m]', 'sway [m]', 'heave [m]', 'roll [deg]', 'pitch [deg]', 'yaw [deg]'].map((d) => `${b}.${d.replace(' ', ' std ')}`)), 'line 1 tension std [N]', 'line 2 tension std [N]']);
    // Ships of 300 m and more heave less than the waves (std hs / 4 = 0.5 m) at Tp 10 s, but they heave.
    for (const b of names) expect([b, v[`${b}.heave std [m]`]! > 0.01, v[`${b}.heave std [m]`]! < 0.5]).toEqual([b, true, true]);
  }, 30000);

  it("asks for the mass of a WEC-Sim BEMIO file's body by its name (the file has no mass matrix)", async () => {
    const bytes = readFileSync('tests/fixtures/bemio/wavestar.h5');
    const context: StudyLoadContext = { ...bargeContext(), readDatabase: async () => readBemio(bytes, { fileName: 'wavestar.h5' }) };
    const e = await thrownAsync(() => timeDomainStudy.load(bargeStudy({ database: 'wavestar.h5', mass: undefined }), context));
    expect([e.code, e.field]).toEqual(['study.invalid', 'case.mass']);
    expect(e.message).toContain("wavestar.h5 has no mass matrix for 'Float'");
  });

  it('refuses at load, before any run, a database whose 3 periods give no radiation memory', async () => {
    const bytes = readFileSync('tests/fixtures/capytaine-nc/two-bodies.nc');
    const context: StudyLoadContext = { ...bargeContext(), readDatabase: async () => readCapytaineDataset(bytes, { fileName: 'two-bodies.nc' }) };
    const study = bargeStudy({ database: 'two-bodies.nc', mass: undefined, waterDepth: 30, memory: 'convolution', drift: false });
    const e = await thrownAsync(() => timeDomainStudy.load(study, context));
    expect(e.code).toMatch(/^cummins\./);
    expect(e.message).toContain('3 wave periods');
  });
});

describe('timeDomainStudy: docs/studies/time-domain.md', () => {
  const doc = readFileSync('docs/studies/time-domain.md', 'utf8');

  it('states the defaults the kind has', () => {
    const spec = readTimeDomainSpec(bargeStudy({ timeStep: undefined, ramp: undefined, transient: undefined, duration: undefined }));
    const documented = (field: string): string => {
      const row = new RegExp(`^\\| \`${field.replace('.', '\\.')}\` \\| ([^|]+) \\|`, 'm').exec(doc);
      expect(row, field).not.toBeNull();
      return row![1]!.trim();
    };
    const numbers: [string, number][] = [
      ['timeStep', spec.timeStep], ['ramp', spec.ramp], ['transient', spec.transient], ['duration', spec.duration], ['g', spec.g],
      ['sea.components', spec.sea.components], ['sea.heading', spec.sea.heading!], ['sea.gamma', spec.sea.gamma!], ['sea.spreading', spec.sea.spreading!],
    ];
    for (const [field, value] of numbers) expect([field, Number(documented(field))]).toEqual([field, value]);
    expect(documented('damping')).toBe(`\`{ roll: ${DEFAULT_ROLL_DAMPING} }\``);
    expect(spec.damping).toEqual([0, 0, 0, 0.05, 0, 0]);
    expect(documented('memory')).toBe(`\`'${spec.memory}'\``);
    expect([documented('waterDepth'), spec.waterDepth]).toEqual(["`'infinite'`", Infinity]);
    expect(documented('sea.spectrum')).toBe(`\`'${spec.sea.spectrum}'\``);
  });

  it('has a complete study file that loads, has the columns listed, and runs', async () => {
    const text = /```json\n([\s\S]*?)```/.exec(doc)![1]!;
    const file = JSON.parse(text) as { case: Record<string, unknown> };
    // the study file as the command reads it
    const study = parseStudy(text, { fileName: 'docs/studies/barge-operability.json', kinds: STUDY_KINDS });
    expect(cellCount(study)).toBe(54);
    expect(study.axes.find((a) => a.name === 'replication')!.values).toEqual([1, 2, 3]);
    timeDomainStudy.check(study);
    const root = bargeContext();
    const context: StudyLoadContext = { ...root, readDatabase: async (p) => root.readDatabase(p.replace('../../data/barge/', '')) };
    expect(file.case.database).toBe('../../data/barge/barge.1');
    const c = await timeDomainStudy.load(study, context);
    const listed = /after the machinery's own \(index, axes, seed\):\n\n```\n([\s\S]*?)```/.exec(doc)![1]!.split(',').map((s) => s.trim());
    expect(timeDomainStudy.columns(study, c).map((col) => col.name)).toEqual(listed);
    expect(c.drift).toBe(true);
    const short = { ...study, case: { ...study.case, timeStep: 0.1, transient: 40, duration: 60 } };
    const v = values(await timeDomainStudy.load(short, context), short, cell({ hs: 2, tp: 10, heading: 225, replication: 1 }));
    expect(Object.keys(v)).toEqual(listed);
    expect(v['bow port tension min [N]']!).toBeGreaterThan(0);
    expect([0, 1]).toContain(v.go);
  }, 30000);
});
