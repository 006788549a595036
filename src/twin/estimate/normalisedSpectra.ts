/**
 * The measured cross-spectra as the fit sees them: the real components of Φᵢⱼ at the Welch bins of the fit, each
 * row scaled by a weight (first 1/√(max Φᵢᵢ · max Φⱼⱼ) of the measured autospectra, then the reweighting of the
 * iteratively reweighted least squares).
 */
import type { CrossSpectra } from '../spectral.js';

/** Component q of a bin: channels i, j and the part of Φᵢⱼ (as `ResponseModel.pairs`). */
export type ComponentPair = readonly [number, number, 'auto' | 're' | 'im'];

/** Weighted measured components at row (bin − firstBin)·Q + q. */
export class NormalisedSpectra {
  /** Channels C and real components Q per bin. */
  readonly channelCount: number;
  readonly components: number;
  /** Rows of the fit: (lastBin − firstBin + 1)·Q. */
  readonly rows: number;
  /** Weighted data [-] at each row. */
  readonly data: Float64Array;
  /** Weight of each row [1/(unit_i·unit_j·s/rad)]. */
  readonly rowWeight: Float64Array;
  /** Σ data² of the current weights. */
  dataNorm = 0;

  /** Rows of bins `firstBin` … `lastBin` of `measured`, weighted by the measured autospectra's peaks. */
  constructor(
    readonly measured: CrossSpectra,
    readonly pairs: readonly ComponentPair[],
    readonly firstBin: number,
    readonly lastBin: number,
  ) {
    const C = measured.channelCount;
    const Q = pairs.length;
    this.channelCount = C;
    this.components = Q;
    const peak = new Float64Array(C);
    for (let b = firstBin; b <= lastBin; b++) for (let i = 0; i < C; i++) peak[i] = Math.max(peak[i]!, measured.re[(b * C + i) * C + i]!);
    const weight = Float64Array.from(pairs, ([i, j]) => 1 / Math.sqrt(peak[i]! * peak[j]!));
    this.rows = (lastBin - firstBin + 1) * Q;
    this.data = new Float64Array(this.rows);
    this.rowWeight = new Float64Array(this.rows);
    for (let r = 0; r < this.rows; r++) this.rowWeight[r] = weight[r % Q]!;
    this.refresh();
  }

  /** Recomputes `data` and `dataNorm` from the measured spectra and the current `rowWeight`. */
  refresh(): void {
    const { measured, firstBin, lastBin, data, rowWeight } = this;
    const C = this.channelCount;
    const Q = this.components;
    this.dataNorm = 0;
    for (let b = firstBin; b <= lastBin; b++) {
      this.pairs.forEach(([i, j, part], q) => {
        const at = (b * C + i) * C + j;
        const r = (b - firstBin) * Q + q;
        data[r] = rowWeight[r]! * (part === 'im' ? measured.im[at]! : measured.re[at]!);
        this.dataNorm += data[r]! ** 2;
      });
    }
  }

  /**
   * Reweights the rows by the current model (iteratively reweighted least squares): the scatter of a Welch estimate
   * is proportional to the spectrum itself (var Φ̂ᵢⱼ ≈ ΦᵢᵢΦⱼⱼ/ν), so each row gets 1/√((Φᵢᵢ + f)(Φⱼⱼ + f)) of the model
   * `hs2 · unit` (weighted rows, autos first), with a floor f of 2 % of each channel's peak (below which sensor noise,
   * not in the model, dominates); then refreshes the data.
   */
  reweight(unit: Float64Array, hs2: number): void {
    const { firstBin, lastBin, rowWeight } = this;
    const C = this.channelCount;
    const Q = this.components;
    const level = new Float64Array((lastBin + 1) * C);
    const top = new Float64Array(C);
    for (let b = firstBin; b <= lastBin; b++) {
      for (let i = 0; i < C; i++) {
        const v = (hs2 * unit[(b - firstBin) * Q + i]!) / rowWeight[(b - firstBin) * Q + i]!;
        level[b * C + i] = v;
        top[i] = Math.max(top[i]!, v);
      }
    }
    for (let b = firstBin; b <= lastBin; b++) {
      this.pairs.forEach(([i, j], q) => {
        rowWeight[(b - firstBin) * Q + q] = 1 / Math.sqrt((level[b * C + i]! + 0.02 * top[i]!) * (level[b * C + j]! + 0.02 * top[j]!));
      });
    }
    this.refresh();
  }
}
