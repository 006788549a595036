/**
 * Panel of short-term (3-hour) statistics of a case's responses: every DOF, the crane tip's vertical
 * acceleration and (side-by-side) the hawser's dynamic tension; from the spectrum (significant value,
 * zero-crossing period, most probable maximum) and of the synthesised sea the animation shows.
 */
import {
  dofChannels,
  pointMotionChannel,
  relativeMotionChannel,
  responseStatistics,
  seaResponseStatistics,
  type IrregularSea,
  type ResponseChannel,
  type SeaState,
} from 'vessel-hydro';
import { createNote, createPanel, createTable, type Panel } from '../shared/panels.js';
import { formatNumber } from '../shared/format.js';
import type { IrregularCase } from './cases.js';

const DEG = Math.PI / 180;
/** Duration of the short-term statistics [s]. */
const DURATION_S = 10800;

/** One row of the panel, in display units (m, deg, m/s², kN). */
export interface StatisticsRow {
  channel: string;
  unit: string;
  /** From the spectrum: significant value 4√m0, zero-crossing period [s], 3-hour most probable maximum. */
  significant: number;
  tz: number;
  mpm3h: number;
  /** Of the synthesised sea's components (what the animation shows). */
  significantSea: number;
}

/** The channels of a case: every DOF, the crane tip's vertical acceleration and the hawser's dynamic tension. */
export function caseChannels(c: IrregularCase): ResponseChannel[] {
  const list: ResponseChannel[] = dofChannels(c.dofCount);
  list.push(pointMotionChannel({ dofCount: c.dofCount, point: c.cranePoint, derivative: 2, name: 'crane tip vertical acceleration' }));
  if (c.hawser) {
    const h = c.hawser;
    const direction = [h.b[0] - h.a[0], h.b[1] - h.a[1], h.b[2] - h.a[2]] as const;
    list.push(relativeMotionChannel({ dofCount: c.dofCount, a: { body: 0, point: h.a }, b: { body: 1, point: h.b }, direction, scale: h.stiffness, name: 'hawser dynamic tension' }));
  }
  return list;
}

/** Unit and display factor of a channel: rotations in degrees, tensions in kN. */
function display(channel: ResponseChannel): { unit: string; scale: number } {
  if (/roll|pitch|yaw/.test(channel.name)) return { unit: 'deg', scale: 1 / DEG };
  if (/acceleration/.test(channel.name)) return { unit: 'm/s²', scale: 1 };
  if (/tension/.test(channel.name)) return { unit: 'kN', scale: 1e-3 };
  return { unit: 'm', scale: 1 };
}

/** The rows for case `c` in `seaState` and its synthesised `sea`. */
export function statisticsRows(c: IrregularCase, seaState: SeaState, sea: IrregularSea): StatisticsRow[] {
  const channels = caseChannels(c);
  const spectral = responseStatistics(c.transfer, seaState, channels, { dofCount: c.dofCount, durationS: DURATION_S, directions: 15 });
  const synthesised = seaResponseStatistics(c.transfer, sea, channels, { dofCount: c.dofCount });
  return channels.map((ch, i) => {
    const { unit, scale } = display(ch);
    return {
      channel: ch.name,
      unit,
      significant: spectral[i]!.significant * scale,
      tz: spectral[i]!.zeroCrossingPeriod,
      mpm3h: spectral[i]!.mostProbableMaximum * scale,
      significantSea: synthesised[i]!.significant * scale,
    };
  });
}

/** The statistics table (`data-testid="statistics"`) and a note on what each column is. */
export class StatisticsPanel {
  /** The panel (append `panel.root` to the page). */
  readonly panel: Panel = createPanel('Short-term statistics (3 h)');
  private rows: StatisticsRow[] = [];

  /** Computes and shows the statistics of case `c` in `seaState` and `sea`. */
  show(c: IrregularCase, seaState: SeaState, sea: IrregularSea): void {
    this.rows = statisticsRows(c, seaState, sea);
    const f = (v: number, d = 3): string => (Number.isFinite(v) ? formatNumber(v, d) : '–');
    const label = (name: string): string => name.replace('vertical acceleration', 'vert. acc.').replace('dynamic tension', 'dyn. tension');
    const cells = this.rows.map((s) => [`${label(s.channel)} [${s.unit}]`, f(s.significant), f(s.significantSea), f(s.tz), f(s.mpm3h)]);
    this.panel.body.replaceChildren(createTable(['channel', 'sig. 4√m0', 'sea 4√m0', 'Tz [s]', 'MPM ampl.'], cells, 'statistics'));
    createNote(this.panel.body, `sig.: from |ξ|²S over frequency and spreading; sea: from the ${sea.count} drawn components (discretised Hs = ${sea.significantWaveHeight.toFixed(3)} m); MPM ampl.: most probable largest amplitude in 3 h.`);
  }

  /** Hook extension: the rows shown (display units: m, deg, m/s², kN). */
  hook(): { statistics: () => StatisticsRow[] } {
    return { statistics: () => this.rows.map((s) => ({ ...s })) };
  }
}
