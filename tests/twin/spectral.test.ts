// The twin's checked Welch analysis (src/twin/spectral.ts): the e^{+iωt} sign of the cross-spectrum of two channels
// and the refusals of bad records with their exact messages (the estimator itself: tests/math/welch.test.ts).
import { describe, expect, it } from 'vitest';
import { TwinError } from '../../src/twin/errors.js';
import { welchCrossSpectra } from '../../src/twin/spectral.js';
import { thrown } from '../helpers/thrown.js';

describe('welchCrossSpectra', () => {
  const dt = 0.5;
  const n = 4096;
  it('cross-spectrum of two channels: Φ₀₁ ∝ H₀H₁* (channel 0 leading by φ gives arg Φ₀₁ = φ), Hermitian, coherence 1', () => {
    const w = 0.9;
    const phi = 0.7;
    const a = Array.from({ length: n }, (_, i) => 2 * Math.cos(w * i * dt + phi));
    const b = Array.from({ length: n }, (_, i) => Math.cos(w * i * dt));
    const cs = welchCrossSpectra([a, b], dt, { segmentLength: 512 });
    let best = 0;
    for (let k = 0; k < cs.omega.length; k++) if (cs.re[k * 4]! > cs.re[best * 4]!) best = k;
    const at = (i: number, j: number) => (best * 2 + i) * 2 + j;
    expect(Math.atan2(cs.im[at(0, 1)]!, cs.re[at(0, 1)]!)).toBeCloseTo(phi, 6);
    expect(cs.im[at(1, 0)]!).toBeCloseTo(-cs.im[at(0, 1)]!, 12);
    const coherence = (cs.re[at(0, 1)]! ** 2 + cs.im[at(0, 1)]! ** 2) / (cs.re[at(0, 0)]! * cs.re[at(1, 1)]!);
    expect(coherence).toBeCloseTo(1, 9);
    expect(cs.re[at(0, 0)]! / cs.re[at(1, 1)]!).toBeCloseTo(4, 6); // linear detrending of a segment touches the two phases slightly differently
  });

  it('bad input: twin.invalid-input with the field and the exact message', () => {
    const refusal = (run: () => unknown): [string, string | undefined, string] => {
      const e = thrown(run, TwinError);
      return [e.code, e.field, e.message];
    };
    expect(refusal(() => welchCrossSpectra([], 1))).toEqual(['twin.invalid-input', 'channels', 'welchCrossSpectra: no channels given; pass at least one time series.']);
    expect(refusal(() => welchCrossSpectra([[1, 2, 3], [1, 2]], 1))).toEqual(['twin.invalid-input', 'channels[1]', 'welchCrossSpectra: channel 1 has 2 samples but channel 0 has 3; give every channel the same samples.']);
    expect(refusal(() => welchCrossSpectra([[1, NaN, 3]], 1))).toEqual(['twin.invalid-input', 'channels[0]', 'welchCrossSpectra: channel 0 sample 1 is NaN; remove or repair non-finite samples before the analysis.']);
    expect(refusal(() => welchCrossSpectra([[1, 2, 3]], 1, { segmentLength: 8 }))).toEqual(['twin.invalid-input', 'segmentLength', 'welchCrossSpectra: segmentLength must be an integer in 2 … 3 (the record length), got 8.']);
    expect(refusal(() => welchCrossSpectra([[1]], 1))).toEqual(['twin.invalid-input', 'segmentLength', 'welchCrossSpectra: segmentLength must be an integer in 2 … 1 (the record length), got 1.']);
    expect(refusal(() => welchCrossSpectra([[1, 2, 3]], 0))).toEqual(['twin.invalid-input', 'sampleInterval', 'welchCrossSpectra: sampleInterval must be a positive time step in s, got 0.']);
    expect(refusal(() => welchCrossSpectra([[1, 2, 3]], 1, { overlap: 1 }))).toEqual(['twin.invalid-input', 'overlap', 'welchCrossSpectra: overlap must be a fraction in [0, 1), got 1.']);
  });
});
