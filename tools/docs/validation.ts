/**
 * The validation page's numbers, computed at build time with the library (src/) on the same data and by the
 * same procedures the tests use: BEM `.4` files of data/, the MoorPy fixtures of tests/fixtures/moorpy/, the
 * analytic hulls of tests/ship/hydrostatics.test.ts, the free decay of tests/motion/fossen.test.ts and the
 * spectral moments of tests/environment/spectra.test.ts. Each comparison carries the tolerance the test asserts,
 * imported from the test's tolerances module (see tolerances.ts); the procedures shared with a test are imported
 * from tests/ too (tests/motion/raoComparison.ts, tests/ship/analyticHulls.ts, tests/motion/fossenHelpers.ts).
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseWamit4, readWamit } from '../../src/io/wamit.js';
import { raoTableFromWamit4, type RaoTable } from '../../src/hydro/raoTable.js';
import { solveRaos } from '../../src/hydro/frequency.js';
import { blockDiagonal } from '../../src/hydro/massMatrix.js';
import { solveCatenary } from '../../src/mooring/catenary/solution.js';
import { Hull } from '../../src/ship/Hull.js';
import { hullHydrostatics } from '../../src/ship/hydrostatics.js';
import { bargeCoefficients } from '../../src/motion/fossen/bargeCoefficients.js';
import { jonswap } from '../../src/environment/spectra.js';
import { freeDecay } from '../../tests/motion/fossenHelpers.js';
import { compareRaos } from '../../tests/motion/raoComparison.js';
import { comparedStiffnessEntries, stiffnessError, tensionErrors, type MoorPyFixture } from '../../tests/mooring/moorpyComparison.js';
import { boxClosedForms, boxHull, prismClosedForms, prismHull, wigleyClosedForms, wigleyHull, type ClosedForm } from '../../tests/ship/analyticHulls.js';
import { DNV_GAMMAS, dnvPeriods, jonswapHsRatio, NORMALISATION_GAMMAS, PM_CASE, pmMoments } from '../../tests/environment/spectraChecks.js';
import { tolerance, type Tolerance } from './tolerances.js';
import { cabs, carg } from '../../src/math/complex.js';
import type { PlotSpec } from './svgPlot.js';
import { bemSection } from './bemValidation.js';

/** One checked quantity: its worst error over the compared set and the test's bound. */
export interface Comparison {
  /** What is compared, e.g. `FPSO |ξ| vs fpso.4`. */
  name: string;
  /** Largest error found (relative, or degrees when `unit` is `deg`). */
  worst: number;
  unit: 'relative' | 'deg';
  /** Where the worst error occurs, e.g. `T = 12 s, β = 150°, roll`. */
  where: string;
  /** Number of compared values. */
  count: number;
  tolerance: Tolerance;
}

/** A section of the page: comparisons, optional plots and tables (cells are plain text). */
export interface ValidationSection {
  id: string;
  title: string;
  /** Plain-text paragraphs. */
  intro: string[];
  comparisons: Comparison[];
  plots: PlotSpec[];
  /** Plot groups with a heading each (rendered in order after `plots`). */
  plotGroups?: { heading: string; plots: PlotSpec[] }[];
  tables: { caption: string; head: string[]; rows: string[][] }[];
}

/** Everything the validation page shows. */
export interface ValidationReport {
  sections: ValidationSection[];
}

const DEG = 180 / Math.PI;
const DOF_NAMES = ['surge', 'sway', 'heave', 'roll', 'pitch', 'yaw'];
const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b'];


// ------------------------------------------------------------------------------------------------------------
// Coupled RAOs against the BEM .4 files

interface CaseJson { bodies: { name: string; mass_matrix: number[][] }[]; rho: number; g: number }

function raoSection(root: string): ValidationSection {
  const cases = [
    { name: 'fpso', title: 'FPSO alone' },
    { name: 'suezmax', title: 'Suezmax alone' },
    { name: 'side-by-side', title: 'FPSO + Suezmax side by side (12 DOF)' },
  ];
  const ampTol = tolerance('RAO_VS_BEM', 'amplitude');
  const phaseTol = tolerance('RAO_VS_BEM', 'phaseDeg');
  const comparisons: Comparison[] = [];
  const plotGroups: { heading: string; plots: PlotSpec[] }[] = [];
  const rows: string[][] = [];
  for (const c of cases) {
    const text = (ext: string): string => readFileSync(resolve(root, 'data', c.name, `${c.name}.${ext}`), 'utf8');
    const json = JSON.parse(text('json')) as CaseJson;
    const db = readWamit({ '1': text('1'), '3': text('3'), hst: text('hst') }, { baseName: c.name, rho: json.rho, g: json.g });
    const mass = blockDiagonal(json.bodies.map((b) => b.mass_matrix));
    const reference = raoTableFromWamit4(parseWamit4(text('4'), { fileName: `${c.name}.4` }));
    const solved = solveRaos(db, { mass });
    const all = compareRaos(solved, reference);
    comparisons.push(
      { name: `${c.title}: |ξ| vs ${c.name}.4`, worst: all.amplitude, unit: 'relative', where: all.whereAmplitude, count: all.checked, tolerance: ampTol },
      { name: `${c.title}: phase vs ${c.name}.4`, worst: all.phaseDeg, unit: 'deg', where: all.wherePhase, count: all.checked, tolerance: phaseTol },
    );
    for (const headingDeg of [150, 210]) {
      const ih = Array.from(reference.headings).findIndex((h) => Math.abs(h * DEG - headingDeg) < 1e-6);
      if (ih < 0) continue;
      const at = compareRaos(solved, reference, (h) => Math.abs(h * DEG - headingDeg) < 1e-6);
      rows.push([c.title, `${headingDeg}°`, String(at.checked), pct(at.amplitude), `${at.phaseDeg.toFixed(3)}°`]);
      const plots: PlotSpec[] = [];
      const periods = Array.from(reference.periods);
      for (let body = 0; body < reference.dofCount / 6; body++) {
        for (const local of [2, 3, 4]) {
          const dof = 6 * body + local;
          const rotation = local >= 3;
          const scale = rotation ? DEG : 1;
          const unit = rotation ? 'deg/m' : 'm/m';
          const label = `${json.bodies[body]?.name ?? `body ${body + 1}`} ${DOF_NAMES[local]}`;
          const amp = (t: RaoTable): number[] => periods.map((_, ip) => cabs(t.value(ip, ih, dof)) * scale);
          const phase = (t: RaoTable): number[] => periods.map((_, ip) => carg(t.value(ip, ih, dof)) * DEG);
          plots.push(
            {
              title: `${label}, β = ${headingDeg}°: amplitude`, xLabel: 'period T [s]', yLabel: `|ξ| [${unit}]`, width: 400, height: 230,
              series: [
                { label: 'vessel-hydro solveRaos (Eq. 5)', x: periods, y: amp(solved), color: COLORS[0]! },
                { label: `Capytaine ${c.name}.4`, x: periods, y: amp(reference), color: COLORS[1]!, mode: 'markers' },
              ],
            },
            {
              title: `${label}, β = ${headingDeg}°: phase (lead, e^{+iωt})`, xLabel: 'period T [s]', yLabel: 'arg ξ [deg]', width: 400, height: 230, yRange: [-180, 180],
              series: [
                { label: 'vessel-hydro solveRaos (Eq. 5)', x: periods, y: phase(solved), color: COLORS[0]!, mode: 'line+markers' },
                { label: `Capytaine ${c.name}.4`, x: periods, y: phase(reference), color: COLORS[1]!, mode: 'markers' },
              ],
            },
          );
        }
      }
      plotGroups.push({ heading: `${c.title}, heading ${headingDeg}°`, plots });
    }
  }
  return {
    id: 'raos',
    title: 'Coupled RAOs against the BEM .4 files',
    intro: [
      'readWamit reads the Capytaine results of data/ (.1 added mass and damping, .3 exciting forces, .hst restoring); solveRaos solves the seed paper’s Eq. 5 with the rigid-body mass matrix of each case JSON, hydrodynamic coupling between the bodies included, and no external stiffness or damping. The reference is the .4 motion file the BEM run wrote for the same system.',
      'Errors are taken over every period, heading and DOF whose reference amplitude is above 1 % of that DOF’s maximum, exactly as tests/motion/frequency.test.ts does; the table below repeats them for the two headings of the seed paper (150°: FPSO shielded by the Suezmax; 210°: Suezmax shielded). Phases are leads relative to the wave crest at the earth origin (CONVENTIONS.md). The phase of a response near zero amplitude is ill-defined, which is why small entries are left out.',
    ],
    comparisons,
    plots: [],
    plotGroups,
    tables: [{ caption: 'Worst errors at the seed paper’s headings', head: ['case', 'heading', 'values compared', 'worst |ξ| error', 'worst phase error'], rows }],
  };
}

function pct(v: number): string {
  return v >= 1e-4 ? `${(v * 100).toPrecision(2)} %` : v.toExponential(1);
}

// ------------------------------------------------------------------------------------------------------------
// Catenary against MoorPy


const MOORPY_PROFILES: Record<number, string> = {
  0: 'on the seabed / slack (0)',
  1: 'fully suspended (1)',
  2: 'touchdown (2)',
  3: 'touchdown with friction (3)',
  4: 'slack, hanging (4)',
  6: 'vertical (6)',
};

function catenarySection(root: string): ValidationSection {
  const doc = JSON.parse(readFileSync(resolve(root, 'tests/fixtures/moorpy/catenary.json'), 'utf8')) as { cases: MoorPyFixture[]; moorpy_version?: string; generator?: string };
  const tensionTol = tolerance('MOORPY', 'tension');
  const stiffnessTol = tolerance('MOORPY', 'stiffness');
  let worstH = 0, worstV = 0, worstK = 0;
  let whereH = '', whereV = '', whereK = '';
  let countT = 0, countK = 0;
  const byProfile = new Map<number, { n: number; h: number; v: number; k: number }>();
  const parity = { hm: [] as number[], ho: [] as number[], vm: [] as number[], vo: [] as number[], km: [] as number[], ko: [] as number[] };
  doc.cases.forEach(({ input, moorpy }, index) => {
    const sol = solveCatenary(input);
    const { h: errH, v: errV } = tensionErrors(sol, { input, moorpy });
    const p = byProfile.get(moorpy.profileCode) ?? { n: 0, h: 0, v: 0, k: 0 };
    p.n++;
    const where = `case ${index} (${MOORPY_PROFILES[moorpy.profileCode] ?? moorpy.profileCode})`;
    if (moorpy.profileCode !== 6) {
      // MoorPy sets H = 0 on a vertical line (the test checks V only there).
      countT++;
      if (errH > worstH) { worstH = errH; whereH = where; }
      p.h = Math.max(p.h, errH);
      if (moorpy.fairleadHorizontal > 0) {
        parity.hm.push(moorpy.fairleadHorizontal);
        parity.ho.push(sol.fairleadHorizontal);
      }
    }
    if (errV > worstV) { worstV = errV; whereV = where; }
    p.v = Math.max(p.v, errV);
    if (moorpy.fairleadVertical > 0) {
      parity.vm.push(moorpy.fairleadVertical);
      parity.vo.push(sol.fairleadVertical);
    }
    // Stiffness entries compared as in the test: where both codes solve the same equations.
    const k = sol.stiffness;
    const m = moorpy.stiffness;
    for (const [i, j] of comparedStiffnessEntries({ input, moorpy })) {
      const e = stiffnessError(sol, { input, moorpy }, i, j);
      countK++;
      if (e > worstK) { worstK = e; whereK = `${where}, K[${i}][${j}]`; }
      p.k = Math.max(p.k, e);
    }
    if ([1, 2, 3].includes(moorpy.profileCode) && m[0]![0]! > 0) {
      parity.km.push(m[0]![0]!);
      parity.ko.push(k[0]![0]!);
    }
    byProfile.set(moorpy.profileCode, p);
  });
  const rows = [...byProfile.entries()].sort((a, b) => a[0] - b[0]).map(([code, p]) => [MOORPY_PROFILES[code] ?? String(code), String(p.n), code === 6 ? 'not compared (MoorPy sets H = 0)' : pct(p.h), pct(p.v), pct(p.k)]);
  const parityPlot = (title: string, x: number[], y: number[], unit: string): PlotSpec => ({
    title, xLabel: `MoorPy [${unit}]`, yLabel: `vessel-hydro [${unit}]`, xLog: true, yLog: true, diagonal: true, width: 360, height: 300,
    series: [{ label: `${x.length} configurations`, x, y, color: COLORS[0]!, mode: 'markers' }],
  });
  return {
    id: 'catenary',
    title: 'Catenary lines against MoorPy',
    intro: [
      `solveCatenary on the ${doc.cases.length} configurations of tests/fixtures/moorpy/catenary.json (fully suspended, touchdown with and without seabed friction, slack, vertical and taut lines), each also solved by MoorPy's catenary function (tools/moorpy/generate.py). Errors are relative to MoorPy's value, with a floor of 10⁻³ of the fairlead tension (or of the larger diagonal stiffness) so that near-zero components do not divide by zero — the same measure as tests/mooring/moorpy.test.ts.`,
      'Stiffness entries are compared where both codes solve the same equations: all four entries of [[dH/dx, dH/dz], [dV/dx, dV/dz]] for suspended and touchdown lines, dV/dz for slack and vertical lines (MoorPy adds an artificial 0.01·w to dH/dx of a slack line and approximates it by V/z on a vertical one), dH/dx for a frictionless line lying on the seabed.',
    ],
    comparisons: [
      { name: 'Fairlead horizontal tension H', worst: worstH, unit: 'relative', where: whereH, count: countT, tolerance: tensionTol },
      { name: 'Fairlead vertical tension V', worst: worstV, unit: 'relative', where: whereV, count: doc.cases.length, tolerance: tensionTol },
      { name: 'Fairlead stiffness entries', worst: worstK, unit: 'relative', where: whereK, count: countK, tolerance: stiffnessTol },
    ],
    plots: [
      parityPlot('Fairlead H: vessel-hydro vs MoorPy', parity.hm, parity.ho, 'N'),
      parityPlot('Fairlead V: vessel-hydro vs MoorPy', parity.vm, parity.vo, 'N'),
      parityPlot('dH/dx: vessel-hydro vs MoorPy', parity.km, parity.ko, 'N/m'),
    ],
    tables: [{ caption: 'Worst relative error by MoorPy profile type', head: ['MoorPy profile (ProfileType)', 'configurations', 'H', 'V', 'stiffness'], rows }],
  };
}

// ------------------------------------------------------------------------------------------------------------
// Hydrostatics of analytic hulls (the hulls of tests/ship/hydrostatics.test.ts)

function hydrostaticsSection(): ValidationSection {
  const boxTol = tolerance('HYDROSTATICS', 'exactTable');
  const prismTol = boxTol;
  const wigleyTol = tolerance('HYDROSTATICS', 'wigley');
  const hulls: { name: string; formula: string; hull: Hull; draft: number; rows: ClosedForm[]; tolerance: Tolerance }[] = [];
  {
    const L = 42, B = 8, D = 4, T = 2;
    hulls.push({
      name: 'Box 42 × 8 × 4 m', formula: 'V = LBT, KB = T/2, BMt = B²/12T, BMl = L²/12T', hull: new Hull(boxHull(L, B, D)), draft: T, tolerance: boxTol,
      rows: boxClosedForms(L, B, T),
    });
  }
  {
    const L = 20, B = 10, D = 4, T = 2.5;
    hulls.push({
      name: 'Triangular prism 20 × 10 × 4 m (V section)', formula: 'half-breadth b(z) = (B/2) z/D', hull: new Hull(prismHull(L, B, D)), draft: T, tolerance: prismTol,
      rows: prismClosedForms(L, B, D, T),
    });
  }
  {
    const L = 100, B = 10, T = 6.25;
    hulls.push({
      name: 'Wigley hull 100 × 10 × 6.25 m, 41 × 81 offsets', formula: 'y = (B/2)(1 − (2x/L)²)(1 − (z′/T)²)', hull: new Hull(wigleyHull(L, B, T, 41, 81)), draft: T, tolerance: wigleyTol,
      rows: wigleyClosedForms(L, B, T),
    });
  }
  const comparisons: Comparison[] = [];
  const rows: string[][] = [];
  for (const h of hulls) {
    const hs = hullHydrostatics(h.hull, h.draft);
    let worst = 0;
    let where = '';
    for (const [key, formula, exact] of h.rows) {
      const value = hs[key] as number;
      const e = Math.abs(value - exact) / Math.abs(exact);
      if (e > worst) { worst = e; where = String(key); }
      rows.push([h.name, `${String(key)} = ${formula}`, value.toPrecision(8), exact.toPrecision(8), e === 0 ? '0' : e.toExponential(1)]);
    }
    comparisons.push({ name: `${h.name} at T = ${h.draft} m (${h.formula})`, worst, unit: 'relative', where, count: h.rows.length, tolerance: h.tolerance });
  }
  // Volume against draft: computed points on the analytic curves.
  const drafts = Array.from({ length: 12 }, (_, i) => 0.3 + (i * 3.6) / 11);
  const box = new Hull(boxHull(42, 8, 4));
  const prism = new Hull(prismHull(20, 10, 4));
  const fine = Array.from({ length: 60 }, (_, i) => 0.3 + (i * 3.6) / 59);
  return {
    id: 'hydrostatics',
    title: 'Hydrostatics of analytic hulls',
    intro: [
      'hullHydrostatics integrates the Vessel.js offset table exactly for piecewise-linear sections, so the box and the prism (whose tables are exact) must agree with the closed forms to round-off; the Wigley hull’s parabolic sections are tabulated on 41 waterlines × 81 stations and agree to the discretisation error. Hulls and tolerances are those of tests/ship/hydrostatics.test.ts.',
    ],
    comparisons,
    plots: [{
      title: 'Displaced volume against draft', xLabel: 'draft T [m]', yLabel: 'V [m³]', width: 440, height: 260,
      series: [
        { label: 'box, LBT', x: fine, y: fine.map((t) => 42 * 8 * t), color: COLORS[0]! },
        { label: 'box, hullHydrostatics', x: drafts, y: drafts.map((t) => hullHydrostatics(box, t).volume), color: COLORS[0]!, mode: 'markers' },
        { label: 'prism, LBT²/(2D)', x: fine, y: fine.map((t) => (20 * 10 * t * t) / 8), color: COLORS[1]! },
        { label: 'prism, hullHydrostatics', x: drafts, y: drafts.map((t) => hullHydrostatics(prism, t).volume), color: COLORS[1]!, mode: 'markers' },
      ],
    }],
    tables: [{ caption: 'Computed against closed form', head: ['hull', 'quantity = closed form', 'hullHydrostatics', 'closed form', 'relative error'], rows }],
  };
}

// ------------------------------------------------------------------------------------------------------------
// Free decay against the analytic damped oscillator

function decaySection(): ValidationSection {
  const periodTol = tolerance('FREE_DECAY', 'period');
  const decrementTol = tolerance('FREE_DECAY', 'decrement');
  const zeta = 0.05;
  const coefficients = bargeCoefficients({ length: 100, beam: 20, draft: 5, kg: 6, radiiOfGyration: [7, 26, 27], dampingRatios: [0, 0, zeta, zeta, zeta, 0] });
  const comparisons: Comparison[] = [];
  const plots: PlotSpec[] = [];
  const rows: string[][] = [];
  for (const { dof, name, initial } of [{ dof: 2, name: 'heave', initial: 0.5 }, { dof: 3, name: 'roll', initial: 0.05 }, { dof: 4, name: 'pitch', initial: 0.01 }]) {
    const { dt, samples, dampedPeriod, logDecrement, periods, measuredPeriod, decrements, measuredDecrement, exact } = freeDecay(coefficients, dof, initial);
    let curve = 0;
    samples.forEach((x, i) => { curve = Math.max(curve, Math.abs(x - exact(i * dt))); });
    const ePeriod = Math.abs(measuredPeriod / dampedPeriod - 1);
    const eDecrement = Math.abs(measuredDecrement / logDecrement - 1);
    comparisons.push(
      { name: `${name}: damped period (zero up-crossings)`, worst: ePeriod, unit: 'relative', where: `${periods.length} periods`, count: periods.length, tolerance: periodTol },
      { name: `${name}: logarithmic decrement (peaks)`, worst: eDecrement, unit: 'relative', where: `${decrements.length} decrements`, count: decrements.length, tolerance: decrementTol },
    );
    const rotation = dof >= 3;
    rows.push([name, `${dampedPeriod.toFixed(4)} s`, `${measuredPeriod.toFixed(4)} s`, logDecrement.toFixed(5), measuredDecrement.toFixed(5), `${(curve / initial).toExponential(1)} of x₀`]);
    const scale = rotation ? DEG : 1;
    const every = 5;
    const t = samples.map((_, i) => i * dt).filter((_, i) => i % every === 0);
    plots.push({
      title: `${name} free decay, ζ = ${zeta}`, xLabel: 'time t [s]', yLabel: `${name} [${rotation ? 'deg' : 'm'}]`, width: 440, height: 240,
      series: [
        { label: 'analytic x₀e^{−ζωₙt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t)', x: t, y: t.map((time) => exact(time) * scale), color: COLORS[1]! },
        { label: 'FossenModel.advance (Dormand–Prince)', x: t.filter((_, i) => i % 4 === 0), y: samples.filter((_, i) => i % (every * 4) === 0).map((v) => v * scale), color: COLORS[0]!, mode: 'markers' },
      ],
    });
  }
  return {
    id: 'decay',
    title: 'Free decay against the analytic oscillator',
    intro: [
      'FossenModel integrates the 6-DOF equations of motion of the 100 × 20 × 5 m box barge of bargeCoefficients (KG 6 m, 5 % of critical damping in heave, roll and pitch), released from rest with one DOF displaced. Surge, sway and yaw have no restoring, so each decay is a single mode whose inertia is M + A with those DOFs eliminated (tests/motion/fossenHelpers.ts); its damped period 2π/ω_d and logarithmic decrement 2πζ/√(1 − ζ²) are the references, exactly as in tests/motion/fossen.test.ts.',
    ],
    comparisons,
    plots,
    tables: [{ caption: 'Measured against analytic', head: ['DOF', 'analytic damped period', 'measured', 'analytic log decrement', 'measured', 'max |x − x_exact| (not asserted)'], rows }],
  };
}

// ------------------------------------------------------------------------------------------------------------
// Spectral moments

function spectraSection(): ValidationSection {
  const comparisons: Comparison[] = [];
  const rows: string[][] = [];
  // Pierson–Moskowitz moments against m_n = Hs²/16 · ωpⁿ (5/4)^{n/4} Γ(1 − n/4).
  const { hs, tp } = PM_CASE;
  const { computed: got, exact } = pmMoments();
  const bounds = [tolerance('SPECTRA', 'moment01'), tolerance('SPECTRA', 'moment01'), tolerance('SPECTRA', 'moment2')];
  ['m₀ = Hs²/16', 'm₁ = m₀ωp(5/4)^{1/4}Γ(3/4)', 'm₂ = m₀ωp²(5/4)^{1/2}√π'].forEach((label, n) => {
    const e = Math.abs(got[n]! / exact[n]! - 1);
    comparisons.push({ name: `Pierson–Moskowitz (Hs ${hs} m, Tp ${tp} s) ${label}`, worst: e, unit: 'relative', where: `ω from 0.3ωp to 400ωp`, count: 1, tolerance: bounds[n]! });
    rows.push([`PM ${label}`, got[n]!.toPrecision(8), exact[n]!.toPrecision(8), e.toExponential(1)]);
  });
  // JONSWAP normalisation: 4√m0 = Hs for every γ.
  let worstHs = 0, whereHs = '';
  for (const gamma of NORMALISATION_GAMMAS) {
    const ratio = jonswapHsRatio(gamma);
    const e = Math.abs(ratio - 1);
    rows.push([`JONSWAP γ = ${gamma}: 4√m₀ / Hs`, ratio.toPrecision(8), '1', e.toExponential(1)]);
    if (e > worstHs) { worstHs = e; whereHs = `γ = ${gamma}`; }
  }
  comparisons.push({ name: 'JONSWAP normalisation 4√m₀ = Hs', worst: worstHs, unit: 'relative', where: whereHs, count: NORMALISATION_GAMMAS.length, tolerance: tolerance('SPECTRA', 'normalisation') });
  // Mean and zero-crossing periods against the DNV-RP-C205 fits.
  let worstT = 0, whereT = '';
  for (const gamma of DNV_GAMMAS) {
    const { tz, tzFit, t1, t1Fit } = dnvPeriods(gamma);
    for (const [label, a, b] of [['Tz', tz, tzFit], ['T1', t1, t1Fit]] as const) {
      const e = Math.abs(a / b - 1);
      rows.push([`JONSWAP γ = ${gamma}, Tp 10 s: ${label} vs DNV-RP-C205 fit`, `${a.toFixed(4)} s`, `${b.toFixed(4)} s`, e.toExponential(1)]);
      if (e > worstT) { worstT = e; whereT = `${label}, γ = ${gamma}`; }
    }
  }
  comparisons.push({ name: 'JONSWAP Tz and T1 against DNV-RP-C205 eq. 3.5.5.8 fits', worst: worstT, unit: 'relative', where: whereT, count: 2 * DNV_GAMMAS.length, tolerance: tolerance('SPECTRA', 'dnvPeriodFits') });
  const omegas = Array.from({ length: 240 }, (_, i) => 0.2 + (i * 1.8) / 239);
  return {
    id: 'spectra',
    title: 'Wave spectra and their moments',
    intro: [
      'spectralMoments integrates a spectrum by the composite Simpson rule. The Pierson–Moskowitz moments have closed forms; JONSWAP is normalised so that 4√m₀ = Hs for any γ (checked here with an independent trapezoidal rule on the raw jonswap function), and its mean and zero-crossing periods follow DNV-RP-C205’s polynomial fits to within their stated accuracy. These are the checks of tests/environment/spectra.test.ts.',
    ],
    comparisons,
    plots: [{
      title: 'JONSWAP spectra, Hs = 2 m, Tp = 10 s', xLabel: 'ω [rad/s]', yLabel: 'S(ω) [m²·s/rad]', width: 460, height: 260,
      series: [1, 3.3, 7].map((gamma, i) => ({ label: `γ = ${gamma}${gamma === 1 ? ' (Pierson–Moskowitz)' : ''}`, x: omegas, y: omegas.map((w) => jonswap(w, { hs: 2, tp: 10, gamma })), color: COLORS[i]! })),
    }],
    tables: [{ caption: 'Moments and periods', head: ['quantity', 'vessel-hydro', 'reference', 'relative error'], rows }],
  };
}

/** Computes every section (a few seconds: it solves the three BEM cases, integrates three decays and runs the panel method on the PSV). */
export function computeValidation(root: string): ValidationReport {
  return { sections: [raoSection(root), catenarySection(root), hydrostaticsSection(), decaySection(), spectraSection(), bemSection(root)] };
}
