import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { solveCatenary } from '../../src/mooring/catenary/solution.js';
import type { CatenaryProfile } from '../../src/mooring/catenary/input.js';
import { MOORPY } from './tolerances.js';
import { comparedStiffnessEntries, stiffnessError, tensionErrors, type MoorPyFixture } from './moorpyComparison.js';

const doc = JSON.parse(readFileSync(new URL('../fixtures/moorpy/catenary.json', import.meta.url), 'utf8')) as { cases: MoorPyFixture[] };

/** MoorPy ProfileType → our profile names (its 1 covers our suspended and taut; 4 and 0-slack are our slack). */
const PROFILE: Record<number, CatenaryProfile[]> = {
  0: ['seabed', 'slack'],
  1: ['suspended', 'taut'],
  2: ['touchdown'],
  3: ['touchdown-friction'],
  4: ['slack'],
  // MoorPy treats x/z < 1e-4 as vertical; we solve the catenary down to x/z = 1e-7.
  6: ['vertical', 'taut', 'suspended'],
};

describe('solveCatenary against MoorPy (tests/fixtures/moorpy, tools/moorpy/generate.py)', () => {
  it('has at least 200 configurations covering every profile', () => {
    expect(doc.cases.length).toBeGreaterThanOrEqual(200);
    const codes = new Set(doc.cases.map((c) => c.moorpy.profileCode));
    expect([...codes].sort()).toEqual([0, 1, 2, 3, 4, 6]);
    const ours = new Set(doc.cases.map((c) => solveCatenary(c.input).profileType));
    expect([...ours].sort()).toEqual(['seabed', 'slack', 'suspended', 'taut', 'touchdown', 'touchdown-friction', 'vertical']);
  });

  it('fairlead H and V within 0.1 %, anchor tensions and seabed length agree, same profile', () => {
    let worstH = 0;
    let worstV = 0;
    for (const fixture of doc.cases) {
      const { input, moorpy } = fixture;
      const sol = solveCatenary(input);
      expect(PROFILE[moorpy.profileCode], JSON.stringify(input)).toContain(sol.profileType);
      const scale = Math.hypot(moorpy.fairleadHorizontal, moorpy.fairleadVertical) + 1e-9 * input.weight * input.length;
      const { h: errH, v: errV } = tensionErrors(sol, fixture);
      if (moorpy.profileCode === 6) {
        // MoorPy sets H = 0 on a (nearly) vertical line; ours keeps the first-order lateral pull H = (∂H/∂x)·x.
        expect(moorpy.fairleadHorizontal).toBe(0);
        expect(sol.fairleadHorizontal).toBeLessThanOrEqual(1.01 * sol.stiffness[0][0] * input.horizontalSpan + 1e-12);
        expect(errV, `V ${JSON.stringify(input)}`).toBeLessThan(MOORPY.tension);
        continue;
      }
      worstH = Math.max(worstH, errH);
      worstV = Math.max(worstV, errV);
      expect(errH, `H ${JSON.stringify(input)}`).toBeLessThan(MOORPY.tension);
      expect(errV, `V ${JSON.stringify(input)}`).toBeLessThan(MOORPY.tension);
      expect(Math.abs(sol.anchorHorizontal - moorpy.anchorHorizontal)).toBeLessThan(1e-3 * scale);
      expect(Math.abs(sol.anchorVertical - moorpy.anchorVertical)).toBeLessThan(1e-3 * scale);
      expect(Math.abs(sol.lengthOnSeabed - moorpy.lengthOnSeabed)).toBeLessThan(1e-3 * input.length);
    }
    expect(worstH).toBeLessThan(MOORPY.tension);
    expect(worstV).toBeLessThan(MOORPY.tension);
  });

  it('fairlead stiffness within 1 % where both codes solve the same equations', () => {
    let compared = 0;
    for (const fixture of doc.cases) {
      const { input, moorpy } = fixture;
      const sol = solveCatenary(input);
      for (const [i, j] of comparedStiffnessEntries(fixture)) {
        expect(stiffnessError(sol, fixture, i, j), `K[${i}][${j}] ${sol.stiffness[i]![j]} vs ${moorpy.stiffness[i]![j]}, ${JSON.stringify(input)}`).toBeLessThan(MOORPY.stiffness);
      }
      // MoorPy puts a small artificial 0.01·w in dH/dx of a slack line to keep its system solver moving; ours is 0.
      if (moorpy.profileCode === 4) expect(sol.stiffness[0]![0]).toBe(0);
      compared++;
    }
    expect(compared).toBe(doc.cases.length);
  });
});
