import { describe, expect, it } from 'vitest';
import { addBlock, addMatrix, zeroMatrix } from '../../src/math/matrix.js';
import { VesselHydroError } from '../../src/errors.js';

describe('matrix assembly', () => {
  it('zeroMatrix makes independent rows of zeros', () => {
    const z = zeroMatrix(3);
    expect(z).toEqual([[0, 0, 0], [0, 0, 0], [0, 0, 0]]);
    z[0]![1] = 5;
    expect(z[1]![1]).toBe(0);
    expect(zeroMatrix(2, 4)).toEqual([[0, 0, 0, 0], [0, 0, 0, 0]]);
    expect(zeroMatrix(0)).toEqual([]);
    expect(() => zeroMatrix(-1)).toThrow('zeroMatrix: rows must be a non-negative integer, got -1');
  });

  it('addMatrix adds in place, returns the target and leaves the source alone', () => {
    const t = [[1, 2], [3, 4]];
    const s = [[10, 20], [30, 40]];
    expect(addMatrix(t, s)).toBe(t);
    expect(t).toEqual([[11, 22], [33, 44]]);
    expect(s).toEqual([[10, 20], [30, 40]]);
    expect(() => addMatrix(t, [[1, 2, 3]])).toThrow('addMatrix: source is 1×3 but target is 2×2');
  });

  it('addBlock adds a body block at DOF 6n, or an off-diagonal coupling block', () => {
    const k = zeroMatrix(12);
    const block = Array.from({ length: 6 }, (_, i) => Array.from({ length: 6 }, (_, j) => 10 * i + j + 1));
    addBlock(k, block, 6);
    addBlock(k, block, 6);
    expect(k[6]![6]).toBe(2);
    expect(k[11]![11]).toBe(2 * 56);
    expect(k[7]![9]).toBe(2 * 14);
    expect(k[0]![0]).toBe(0);
    expect(k.flat().reduce((a, b) => a + b, 0)).toBe(2 * block.flat().reduce((a, b) => a + b, 0));
    addBlock(k, [[1, 2]], 0, 10);
    expect([k[0]![10], k[0]![11]]).toEqual([1, 2]);
    const error = (() => { try { addBlock(k, block, 8); } catch (e) { return e as VesselHydroError; } return undefined; })();
    expect(error).toBeInstanceOf(VesselHydroError);
    expect([error?.code, error?.message]).toEqual(['matrix.shape-mismatch', 'addBlock: a 6×6 block at (8, 8) does not fit a 12×12 matrix']);
  });
});
