/**
 * The irregular-frequency lid under mesh refinement (docs/BEM.md, "Irregular frequencies: the lid"): a truncated
 * cylinder (R = 2 m, draft 2 m) at three levels refined 2× (112, 448, 1792 hull panels with 48, 224, 896 lid panels) at
 * T = 2.5 s, away from its first irregular frequency (about 1.8 s), against Capytaine on the same panels
 * (tests/fixtures/bem/cylinder_lid_refine.json, tools/capytaine/lid_convergence.py).
 *
 * Away from irregular frequencies a lid may only change the discretisation error, so (1) what the lid changes must
 * vanish under refinement, and (2) on every mesh solveBem with the lid must match Capytaine with the lid once
 * Capytaine integrates the lid's self-influence accurately (Gauss-Legendre 2 and the exact 2k/r₁ term). Capytaine's
 * default one-point quadrature is further from both, and from its own refined answers, on every level.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { solveBem } from '../../src/hydro/bem/solver.js';
import type { HydroDatabase } from '../../src/hydro/database.js';
import { caseBodies, loadCase, meshOf } from './bemHelpers.js';

interface Variant { addedMass: number[]; damping: number[] }
interface Level {
  vertices: number[][];
  panels: number[][];
  lidVertices: number[][];
  lidPanels: number[][];
  mass: number;
  results: Record<'default' | 'accurate', { lid: Variant; noLid: Variant }>;
}
interface Study { rho: number; g: number; period: number; dofs: string[]; dofIndices: number[]; levels: Level[] }

const study = JSON.parse(readFileSync(new URL('../fixtures/bem/cylinder_lid_refine.json', import.meta.url), 'utf8')) as Study;

function solve(level: Level, withLid: boolean): HydroDatabase {
  const body = {
    mesh: meshOf(level.vertices, level.panels, 'cylinder'),
    rotationCenter: [0, 0, 0],
    ...(withLid ? { lid: meshOf(level.lidVertices, level.lidPanels, 'lid') } : {}),
  };
  return solveBem([body], { periods: [study.period], headings: [], rho: study.rho, g: study.g, irregularFrequencyRemoval: withLid });
}

describe('irregular-frequency lid under refinement (cylinder, T = 2.5 s)', () => {
  const runs = study.levels.map((level) => ({ level, lid: solve(level, true), noLid: solve(level, false) }));
  const diag = (db: HydroDatabase, kind: 'A' | 'B', k: number): number => {
    const i = study.dofIndices[k]!;
    return kind === 'A' ? db.addedMass(0)[i]![i]! : db.damping(0)[i]![i]!;
  };

  it('the three levels are 112, 448, 1792 hull panels with 48, 224, 896 lid panels', () => {
    expect(study.levels.map((l) => l.panels.length)).toEqual([112, 448, 1792]);
    expect(study.levels.map((l) => l.lidPanels.length)).toEqual([48, 224, 896]);
  });

  it('what the lid changes shrinks at every refinement (damping of surge, heave, pitch; added mass of surge, pitch)', () => {
    for (const kind of ['A', 'B'] as const) {
      for (let k = 0; k < study.dofs.length; k++) {
        if (kind === 'A' && study.dofs[k] === 'Heave') continue; // the lid changes A33 by < 0.1 % on every level
        const change = runs.map((r) => Math.abs(diag(r.lid, kind, k) - diag(r.noLid, kind, k)) / Math.abs(diag(r.noLid, kind, k)));
        expect(change[1]!, `${kind} ${study.dofs[k]}: ${change.map((c) => (100 * c).toFixed(2)).join(' → ')} %`).toBeLessThan(change[0]!);
        expect(change[2]!, `${kind} ${study.dofs[k]}: ${change.map((c) => (100 * c).toFixed(2)).join(' → ')} %`).toBeLessThan(change[1]!);
      }
    }
    // the largest effect, surge damping: 3.9 % on the coarse mesh, about 1 % on the finest
    const surge = Math.abs(diag(runs[2]!.lid, 'B', 0) - diag(runs[2]!.noLid, 'B', 0)) / diag(runs[2]!.noLid, 'B', 0);
    expect(surge).toBeLessThan(0.015);
  });

  it('with and without the lid, solveBem matches accurate Capytaine on every level within 1 % (surge, pitch) and 2 % (the small heave damping)', () => {
    runs.forEach((r, level) => {
      for (const withLid of [true, false]) {
        const ref = r.level.results.accurate[withLid ? 'lid' : 'noLid'];
        const db = withLid ? r.lid : r.noLid;
        for (let k = 0; k < study.dofs.length; k++) {
          const bound = study.dofs[k] === 'Heave' ? 0.02 : 0.01;
          const eA = Math.abs(diag(db, 'A', k) - ref.addedMass[k]!) / Math.abs(ref.addedMass[k]!);
          const eB = Math.abs(diag(db, 'B', k) - ref.damping[k]!) / Math.abs(ref.damping[k]!);
          expect(eA, `A ${study.dofs[k]} level ${level} ${withLid ? 'lid' : 'no lid'}`).toBeLessThan(0.01);
          expect(eB, `B ${study.dofs[k]} level ${level} ${withLid ? 'lid' : 'no lid'}`).toBeLessThan(bound);
        }
      }
    });
  });

  it('Capytaine’s default quadrature with the lid is further than its accurate one from the finest accurate answer, on every level', () => {
    const finest = study.levels[2]!.results.accurate.lid;
    for (const level of study.levels) {
      for (const k of [0, 2]) {
        const fromDefault = Math.abs(level.results.default.lid.damping[k]! - finest.damping[k]!);
        const fromAccurate = Math.abs(level.results.accurate.lid.damping[k]! - finest.damping[k]!);
        expect(fromAccurate, `B ${study.dofs[k]}`).toBeLessThan(fromDefault);
      }
    }
  });

  it('the answer does not depend on how far below z = 0 the lid lies (0.1 % … 3 % of a lid cell), as it must not', () => {
    // cylinder.json's hull and lid (rings 2/3 m wide); the exact image and 2k/r₁ integrals keep the lid rows right as
    // the lid approaches its image, where a one-point rule (Capytaine's default) drifts towards the no-lid answer
    const c = loadCase('cylinder');
    const b = c.bodies[0]!;
    const at = (fraction: number): HydroDatabase => {
      const lid = meshOf(b.lidVertices.map((v) => [v[0]!, v[1]!, (-fraction * 2) / 3]), b.lidPanels, 'lid');
      return solveBem([{ ...caseBodies(c, false)[0]!, lid }], { periods: [2.5], headings: [], rho: c.rho, g: c.g });
    };
    const reference = at(0.01);
    for (const fraction of [0.001, 0.03]) {
      const db = at(fraction);
      for (const i of [0, 2, 4]) {
        expect(Math.abs(db.damping(0)[i]![i]! - reference.damping(0)[i]![i]!) / reference.damping(0)[i]![i]!, `B${i + 1}${i + 1} at ${fraction}`).toBeLessThan(0.002);
        expect(Math.abs(db.addedMass(0)[i]![i]! - reference.addedMass(0)[i]![i]!) / reference.addedMass(0)[i]![i]!, `A${i + 1}${i + 1} at ${fraction}`).toBeLessThan(0.002);
      }
    }
  });
});
