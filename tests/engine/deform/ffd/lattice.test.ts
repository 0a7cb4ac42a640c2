import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createLattice, registerPoints, type LatticeOptions } from '../../../../src/engine/index';
import { expectInvalidInput } from '../../../helpers/invalid';
import { expectVecClose } from '../../../helpers/numeric';
import { seeded } from '../../../helpers/seeded';
import { latticeArb, latticePoint, pointsAt, stuArb } from './helpers';

const ok = (): LatticeOptions => ({ origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], divisions: [2, 2, 2] });

describe('deform/ffd/lattice', () => {
  describe('createLattice', () => {
    it('lays P_ijk = P0 + i/l S + j/m T + k/n U out at index (i (m+1) + j)(n+1) + k', () => {
      // origin (1, 2, 3); S = (4, 0, 0), T = (0, 2, 0), U = (0, 0, 6); l, m, n = 1, 2, 3
      const lat = createLattice({ origin: [1, 2, 3], axes: [[4, 0, 0], [0, 2, 0], [0, 0, 6]], divisions: [1, 2, 3] });
      expect(lat.restPoints.length).toBe(2 * 3 * 4 * 3);
      const at = (i: number, j: number, k: number) => Array.from(lat.restPoints.subarray(3 * ((i * 3 + j) * 4 + k), 3 * ((i * 3 + j) * 4 + k) + 3));
      expect(at(0, 0, 0)).toEqual([1, 2, 3]);
      // (0, 0, 1): + U / 3 = (0, 0, 2)
      expect(at(0, 0, 1)).toEqual([1, 2, 5]);
      // (0, 1, 0): + T / 2 = (0, 1, 0)
      expect(at(0, 1, 0)).toEqual([1, 3, 3]);
      // (1, 2, 3): the far corner P0 + S + T + U = (5, 4, 9)
      expect(at(1, 2, 3)).toEqual([5, 4, 9]);
      expect(Array.from(lat.controlPoints)).toEqual(Array.from(lat.restPoints));
      expect(lat.controlPoints).not.toBe(lat.restPoints);
      expect(lat.divisions).toEqual([1, 2, 3]);
    });

    it('takes skew axes: the rest points are P0 + i/l S + j/m T + k/n U on them too', () => {
      // S = (2, 0, 0), T = (1, 1, 0), U = (1, 1, 3): (1, 1, 1) with l = m = n = 2 is (S + T + U) / 2 = (2, 1, 1.5)
      const lat = createLattice({ origin: [0, 0, 0], axes: [[2, 0, 0], [1, 1, 0], [1, 1, 3]], divisions: [2, 2, 2] });
      expect(Array.from(lat.restPoints.subarray(3 * 13, 3 * 13 + 3))).toEqual([2, 1, 1.5]);
    });

    it('accepts every division from 1 to 6 on each axis', () => {
      for (let d = 1; d <= 6; d++) {
        for (const divisions of [[d, 1, 1], [1, d, 1], [1, 1, d], [d, d, d]] as Array<[number, number, number]>) {
          const lat = createLattice({ ...ok(), divisions });
          expect(lat.restPoints.length).toBe(3 * (divisions[0] + 1) * (divisions[1] + 1) * (divisions[2] + 1));
        }
      }
    });

    it('refuses zero and coplanar axes, divisions out of range, non-finite numbers, the field named', () => {
      expect(expectInvalidInput(() => createLattice({ ...ok(), axes: [[1, 0, 0], [0, 0, 0], [0, 0, 1]] }), 'axes[1]').code).toBe('zero-length');
      // U = S + T lies in the plane of S and T
      expectInvalidInput(() => createLattice({ ...ok(), axes: [[1, 0, 0], [0, 1, 0], [1, 1, 0]] }), 'axes');
      // nearly coplanar: U tilted out of the plane by 1e-12
      expectInvalidInput(() => createLattice({ ...ok(), axes: [[1, 0, 0], [0, 1, 0], [1, 1, 1e-12]] }), 'axes');
      expectInvalidInput(() => createLattice({ ...ok(), axes: [[1, 0, 0], [0, 1, 0]] as unknown as LatticeOptions['axes'] }), 'axes');
      expectInvalidInput(() => createLattice({ ...ok(), axes: [[1, 0, 0], [0, 1, 0], [0, NaN, 1]] }), 'axes[2]');
      expectInvalidInput(() => createLattice({ ...ok(), origin: [0, Infinity, 0] }), 'origin');
      expectInvalidInput(() => createLattice({ ...ok(), origin: [0, 0] }), 'origin');
      expectInvalidInput(() => createLattice({ ...ok(), divisions: [0, 2, 2] }), 'divisions[0]');
      expectInvalidInput(() => createLattice({ ...ok(), divisions: [2, 17, 2] }), 'divisions[1]');
      expect(expectInvalidInput(() => createLattice({ ...ok(), divisions: [2, 2, 1.5] }), 'divisions[2]').code).toBe('not-integer');
      expectInvalidInput(() => createLattice({ ...ok(), divisions: [2, 2] as unknown as [number, number, number] }), 'divisions');
      expectInvalidInput(() => createLattice(null as unknown as LatticeOptions), 'options');
    });
  });

  describe('registerPoints', () => {
    it('gives (s, t, u) by the chapter\'s cross products on skew axes', () => {
      // S = (2, 0, 0), T = (1, 1, 0), U = (0, 0, 4), P0 = (1, 1, 1):
      // P = P0 + 0.5 S + 0.25 T + 0.75 U = (1 + 1 + 0.25, 1 + 0.25, 1 + 3) = (2.25, 1.25, 4)
      // s = (T x U).(P - P0) / ((T x U).S): T x U = (4, -4, 0); (4, -4, 0).(1.25, 0.25, 3) = 4; (T x U).S = 8: s = 0.5
      const lat = createLattice({ origin: [1, 1, 1], axes: [[2, 0, 0], [1, 1, 0], [0, 0, 4]], divisions: [1, 1, 1] });
      expect(Array.from(registerPoints(lat, Float64Array.of(2.25, 1.25, 4, 1, 1, 1)))).toEqual([0.5, 0.25, 0.75, 0, 0, 0]);
    });

    it('inverts P0 + s S + t T + u U, inside and outside the lattice (seeded)', () => {
      fc.assert(fc.property(latticeArb, fc.array(stuArb(-0.5, 1.5), { minLength: 1, maxLength: 12 }), (lat, coordinates) => {
        const stu = registerPoints(lat, pointsAt(lat, coordinates));
        // axes of length >= 0.5 not flatter than 0.2: s is a dot product of P - P0 (<= ~20) with a row of length <= 2 / 0.2
        expectVecClose(stu, coordinates.flat(), 1e-12, 'registered');
      }), seeded());
    });

    it('does not read the control points, so moving them does not change the registration', () => {
      const lat = createLattice(ok());
      const p = Float64Array.of(0.3, 0.6, 0.9);
      const before = registerPoints(lat, p);
      lat.controlPoints.fill(7);
      expect(Array.from(registerPoints(lat, p))).toEqual(Array.from(before));
      expect(latticePoint(lat, before[0]!, before[1]!, before[2]!).map((x, d) => Math.abs(x - p[d]!) < 1e-15)).toEqual([true, true, true]);
    });

    it('refuses positions that are not finite or not 3 a point', () => {
      const lat = createLattice(ok());
      expectInvalidInput(() => registerPoints(lat, Float64Array.of(0, NaN, 0)), 'positions');
      expectInvalidInput(() => registerPoints(lat, Float64Array.of(0, 0)), 'positions');
      expectInvalidInput(() => registerPoints({} as never, Float64Array.of(0, 0, 0)), 'lattice');
    });
  });
});
