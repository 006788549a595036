/**
 * The 3-D scene of an irregular-sea case: one hull per body (the BEM bodies drawn from their ship specs) and an ocean patch drawn from the same wave
 * components the motions use, so the vessels ride the waves drawn. A new case gets a new `Scenario` (the plot
 * restarts) and new objects; a new sea for the same case only swaps the motion model and the ocean heights.
 */
import { Scenario, type IrregularResponse, type IrregularSea, type OceanGridEvaluator } from 'vessel-hydro';
import { BoxObject, OceanSurface } from 'vessel-hydro/three';
import type { Viewer } from '../shared/viewer.js';
import { specShipObject } from '../imported/specHulls.js';
import type { IrregularCase } from './cases.js';

/** Segments of the ocean patch along each side. */
const SEGMENTS = 128;

/** Ocean heights for `OceanSurface` from one grid pass per frame (its vertex rows run from +y to −y). */
function gridElevation(sea: IrregularSea, size: number): { elevation: (x: number, y: number, t: number) => number; evaluator: OceanGridEvaluator } {
  const spacing = size / SEGMENTS;
  const evaluator = sea.createGridEvaluator({ x0: -size / 2, y0: size / 2, dx: spacing, dy: -spacing, nx: SEGMENTS + 1, ny: SEGMENTS + 1 });
  return { elevation: evaluator.elevationFunction(), evaluator };
}

interface Shown {
  case: IrregularCase;
  sea: IrregularSea;
  scenario: Scenario;
  ocean: OceanSurface;
  grid: OceanGridEvaluator;
}

/** Bodies, ocean and scenario of the case shown. */
export class SeaScene {
  private shown: Shown | undefined;

  /** Shows case `c` in `sea` moved by `model` (its placements are the case's body positions); returns the scenario. */
  show(viewer: Viewer, c: IrregularCase, sea: IrregularSea, model: IrregularResponse): Scenario {
    const grid = gridElevation(sea, c.oceanSize);
    if (this.shown && this.shown.case === c) {
      this.shown.scenario.setModel(model);
      this.shown.ocean.elevation = grid.elevation;
      this.shown = { ...this.shown, sea, grid: grid.evaluator };
      return this.shown.scenario;
    }
    const scenario = new Scenario({ bodies: c.bodies.map((b) => ({ name: b.name })), model, record: { interval: 1 / 20, capacity: 2400 } });
    for (const old of viewer.sync.clearBodies()) old.dispose();
    c.bodies.forEach((b, i) => {
      const color = i === 0 ? '#c9c9c9' : '#d9c9a0';
      viewer.sync.addBody(b.spec
        ? specShipObject(b.spec, { length: b.length, beam: b.beam, depth: b.depth, draft: b.draft, color })
        : new BoxObject({ length: b.length, breadth: b.beam, height: b.depth, draft: b.draft, upperColor: color }));
    });
    this.shown?.ocean.dispose();
    const ocean = new OceanSurface(grid.elevation, { size: c.oceanSize, segments: SEGMENTS });
    viewer.sync.setOcean(ocean);
    viewer.setView(c.camera, [0, c.bodies.length > 1 ? -28 : 0, 0]);
    this.shown = { case: c, sea, scenario, ocean, grid: grid.evaluator };
    return scenario;
  }

  /** Hook extensions: the sea shown and a check of the drawn ocean against it. */
  hook(): { sea: () => SeaSummary | null; oceanCheck: (row: number, column: number) => OceanCheck | null } {
    return {
      sea: () => {
        const sea = this.shown?.sea;
        return sea ? { count: sea.count, seed: sea.seed, hs: sea.significantWaveHeight, phases: Array.from(sea.phase.subarray(0, 5)), omega: Array.from(sea.omega.subarray(0, 5)) } : null;
      },
      oceanCheck: (row, column) => {
        if (!this.shown) return null;
        const { case: c, ocean, sea, scenario, grid } = this.shown;
        const x = -c.oceanSize / 2 + (column * c.oceanSize) / SEGMENTS;
        const y = c.oceanSize / 2 - (row * c.oceanSize) / SEGMENTS;
        return { drawn: ocean.heightAt(row, column), expected: sea.elevation(x, y, scenario.time), time: scenario.time, x, y, grid: grid.nx };
      },
    };
  }
}

/** The synthesised sea: component count, seed, discretised Hs [m] and the first five phases [rad] and ω [rad/s]. */
export interface SeaSummary {
  count: number;
  seed: number;
  hs: number;
  phases: number[];
  omega: number[];
}

/** Drawn ocean height of vertex (row, column) against the sea's own ζ there at the scenario time [m, s]. */
export interface OceanCheck {
  drawn: number;
  expected: number;
  time: number;
  x: number;
  y: number;
  grid: number;
}
