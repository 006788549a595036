/**
 * The panel-method (BEM) section of the validation page: the PSV of specs/ panelled by meshFromHull and solved by
 * solveBem, against Capytaine on the same panels (tests/fixtures/bem/psv-hull/), with the measures and the
 * tolerances of tests/hydro/bemSpecHull.test.ts (imported from tests/hydro/tolerances.ts, which that test asserts).
 */
import { cabs, carg } from '../../src/math/complex.js';
import { matrixError, restoringError, solveSpecHull, specHullOffsetsRestoring, transferError, type Worst } from '../../tests/helpers/bemReference.js';
import { tolerance, type Tolerance } from './tolerances.js';
import type { Comparison, ValidationSection } from './validation.js';
import type { PlotSpec } from './svgPlot.js';

const DEG = 180 / Math.PI;
const OURS = '#1f77b4';
const THEIRS = '#d62728';


function comparison(name: string, w: Worst, unit: 'relative' | 'deg', tolerance: Tolerance): Comparison {
  return { name, worst: w.worst, unit, where: w.where, count: w.count, tolerance };
}

/** The BEM section (solves the ~500-panel case once: some seconds). */
export function bemSection(root: string): ValidationSection {
  const c = solveSpecHull(root);
  const { ref, db, raos } = c;
  const a = matrixError('A', (ip) => db.addedMass(ip), ref.added_mass, ref.periods);
  const b = matrixError('B', (ip) => db.damping(ip), ref.radiation_damping, ref.periods);
  const x = transferError('X', (ip, ih, k) => db.excitation(ip, ih)[k]!, ref.excitation_re, ref.excitation_im, ref.periods, ref.headings);
  const xi = transferError('ξ', (ip, ih, k) => raos.value(ip, ih, k), ref.rao_re, ref.rao_im, ref.periods, ref.headings);
  const offsets = specHullOffsetsRestoring(root, ref);
  const cr = restoringError(db.restoring, offsets);
  const comparisons: Comparison[] = [
    comparison('PSV added mass A(ω), all 36 entries', a, 'relative', tolerance('BEM_SPEC_HULL', 'addedMass')),
    comparison('PSV radiation damping B(ω), all 36 entries', b, 'relative', tolerance('BEM_SPEC_HULL', 'damping')),
    comparison('PSV exciting force X(ω, β) (Froude–Krylov + diffraction)', x.amplitude, 'relative', tolerance('BEM_SPEC_HULL', 'excitation')),
    comparison('PSV exciting force phase, where |X| ≥ 10 % of the DOF peak', x.phaseDeg, 'deg', tolerance('BEM_SPEC_HULL', 'excitationPhaseDeg')),
    comparison('PSV RAOs ξ(ω, β), no external damping', xi.amplitude, 'relative', tolerance('BEM_SPEC_HULL', 'rao')),
    comparison('PSV restoring C (heave, roll, pitch; weight included) vs the spec’s offsets hydrostatics', cr, 'relative', tolerance('BEM_SPEC_HULL', 'restoring')),
  ];
  const periods = ref.periods;
  const ih = ref.headings.findIndex((h) => Math.abs(h * DEG - 180) < 1e-6);
  const ihBeam = ref.headings.findIndex((h) => Math.abs(h * DEG - 90) < 1e-6);
  const diag = (m: number[][][], k: number): number[] => m.map((p) => p[k]![k]!);
  const plots: PlotSpec[] = [];
  for (const [k, name, unitA, unitB] of [[2, 'heave', 'kg', 'kg/s'], [3, 'roll', 'kg·m²', 'kg·m²/s'], [4, 'pitch', 'kg·m²', 'kg·m²/s']] as const) {
    plots.push(
      {
        title: `A${k + 1}${k + 1}, ${name}`, xLabel: 'period T [s]', yLabel: `[${unitA}]`, width: 400, height: 230,
        series: [
          { label: 'vessel-hydro solveBem', x: periods, y: periods.map((_, ip) => db.addedMass(ip)[k]![k]!), color: OURS },
          { label: 'Capytaine, same panels', x: periods, y: diag(ref.added_mass, k), color: THEIRS, mode: 'markers' },
        ],
      },
      {
        title: `B${k + 1}${k + 1}, ${name}`, xLabel: 'period T [s]', yLabel: `[${unitB}]`, width: 400, height: 230,
        series: [
          { label: 'vessel-hydro solveBem', x: periods, y: periods.map((_, ip) => db.damping(ip)[k]![k]!), color: OURS },
          { label: 'Capytaine, same panels', x: periods, y: diag(ref.radiation_damping, k), color: THEIRS, mode: 'markers' },
        ],
      },
    );
  }
  for (const [k, name, h, unit, scale] of [[2, 'heave', ih, 'm/m', 1], [4, 'pitch', ih, 'deg/m', DEG], [3, 'roll', ihBeam, 'deg/m', DEG]] as const) {
    if (h < 0) continue;
    const beta = (ref.headings[h]! * DEG).toFixed(0);
    plots.push(
      {
        title: `|X${k + 1}|, ${name}, β = ${beta}°`, xLabel: 'period T [s]', yLabel: k >= 3 ? '[N·m/m]' : '[N/m]', width: 400, height: 230,
        series: [
          { label: 'vessel-hydro solveBem', x: periods, y: periods.map((_, ip) => cabs(db.excitation(ip, h)[k]!)), color: OURS },
          { label: 'Capytaine, same panels', x: periods, y: periods.map((_, ip) => Math.hypot(ref.excitation_re[ip]![h]![k]!, ref.excitation_im[ip]![h]![k]!)), color: THEIRS, mode: 'markers' },
        ],
      },
      {
        title: `RAO ${name}, β = ${beta}°`, xLabel: 'period T [s]', yLabel: `|ξ| [${unit}]`, width: 400, height: 230,
        series: [
          { label: 'vessel-hydro solveBem + solveRaos', x: periods, y: periods.map((_, ip) => cabs(raos.value(ip, h, k)) * scale), color: OURS },
          { label: 'Capytaine, same panels', x: periods, y: periods.map((_, ip) => Math.hypot(ref.rao_re[ip]![h]![k]!, ref.rao_im[ip]![h]![k]!) * scale), color: THEIRS, mode: 'markers' },
        ],
      },
      {
        title: `RAO phase ${name}, β = ${beta}° (lead, e^{+iωt})`, xLabel: 'period T [s]', yLabel: 'arg ξ [deg]', width: 400, height: 230, yRange: [-180, 180],
        series: [
          { label: 'vessel-hydro', x: periods, y: periods.map((_, ip) => carg(raos.value(ip, h, k)) * DEG), color: OURS, mode: 'line+markers' },
          { label: 'Capytaine', x: periods, y: periods.map((_, ip) => Math.atan2(ref.rao_im[ip]![h]![k]!, ref.rao_re[ip]![h]![k]!) * DEG), color: THEIRS, mode: 'markers' },
        ],
      },
    );
  }
  const K = offsets;
  const rows = ([[2, 2], [3, 3], [4, 4], [2, 4]] as const).map(([i, j]) => [`C${i + 1}${j + 1}`, db.restoring[i]![j]!.toExponential(4), K[i]![j]!.toExponential(4), (Math.abs(db.restoring[i]![j]! - K[i]![j]!) / Math.sqrt(Math.abs(K[i]![i]! * K[j]![j]!))).toExponential(1)]);
  return {
    id: 'bem',
    title: 'Panel method (solveBem) against Capytaine on a hull of specs/',
    intro: [
      `The PSV of specs/psv.json at its design draft, panelled by meshFromHull (${c.mesh.panelCount} panels), freely floating (mass ρ∇ of the mesh, centre of gravity above the centre of buoyancy at the spec’s KG, radii of gyration of its weight model), is solved by solveBem (constant-strength panels, infinite depth, irregular-frequency lid) and by ${ref.source.split(',')[0]} on the same panels (${ref.lid_panel_count} lid panels of its own). ${periods.length} periods from ${periods[0]} to ${periods[periods.length - 1]} s, headings ${ref.headings.map((h) => `${(h * DEG).toFixed(0)}°`).join(', ')}.`,
      'Capytaine runs with Gauss-Legendre 2 panel quadrature and gf_singularities = "low_freq_with_rankine_part" (tools/capytaine/spec_hull_reference.py). With its one-point default the roll damping B44 came out 4 % of its scale lower on these panels (5.7 % from solveBem): the one-point wave part of the panels at the waterline, and of the lid panels on themselves, is the error there (docs/BEM.md). Capytaine’s RAOs are solved in the generator from its coefficients with the case’s mass matrix and restoring.',
      'Measures, as in tests/hydro/bemSpecHull.test.ts: added mass and damping entry (i, j) against √(s_i s_j), s_i the largest diagonal value of DOF i over the periods; exciting forces and RAOs |z − z_ref| against the peak of the DOF over periods and headings; phases where the reference is at least 10 % of that peak; restoring (heave, roll, pitch) against the diagonal scale, the reference being the spec’s own hydrostatics (hullHydrostatics integrates the table of offsets exactly; Capytaine’s waterplane moments take one point per panel, a few % off on 4 m panels). Both RAOs use the same mass matrix and vessel-hydro’s restoring, so that the RAOs compare the hydrodynamic coefficients. Warped quadrilaterals of meshFromHull are split into flat triangles and a back-to-back pair of panels at the forefoot is left out, so that both codes see one geometry. Both codes use e^{+iωt} here (Capytaine’s values conjugated) and the incident wave at the earth origin as phase reference.',
    ],
    comparisons,
    plots,
    tables: [
      { caption: 'Restoring (weight terms included) against hullHydrostatics of the table of offsets', head: ['entry', 'vessel-hydro (panels)', 'offsets of specs/psv.json', 'error / diagonal scale'], rows },
    ],
  };
}
