import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createQuaternionSpline } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { parameter, seeded } from '../../helpers/seeded';
import { axisAngle, qmul, rotationAngleDD, unitError, type Quat } from '../../reference/rotationReference';
import { jumpsAtKeys, keyOf, keyWalk } from './cases';

const c2 = (keys: ReadonlyArray<ArrayLike<number>>) => createQuaternionSpline(keys, { method: 'c2' });
const rz = (angle: number) => axisAngle([0, 0, 1], angle);

/** Keys from the identity, each the one before turned by `angle` about the given axis (in its own frame). */
function walkOf(steps: ReadonlyArray<readonly [ArrayLike<number>, number]>): Quat[] {
  const keys: Quat[] = [[0, 0, 0, 1]];
  for (const [axis, angle] of steps) keys.push(qmul(keys[keys.length - 1]!, axisAngle(axis, angle)));
  return keys;
}

describe('rotation/cumulativeBSpline', () => {
  describe('createQuaternionSpline({ method: "c2" })', () => {
    it('meets every key to 4e-15 rad, keys up to 2.5 rad apart (property)', () => {
      fc.assert(fc.property(keyWalk({ minLength: 2, maxLength: 12, minStep: 0.1, maxStep: 2.5 }), (keys) => {
        const spline = c2(keys);
        const n = keys.length - 1;
        for (let i = 0; i <= n; i++) {
          expect(rotationAngleDD(spline.at(i / n), keyOf(spline, i))).toBeLessThan(4e-15);
        }
      }), seeded());
    });

    it('meets the keys of a walk of 150-degree turns about x, y, z in turn, which the Jacobi fit it replaced refused', () => {
      const turn = (150 * Math.PI) / 180;
      const keys = walkOf([[[1, 0, 0], turn], [[0, 1, 0], turn], [[0, 0, 1], turn], [[1, 0, 0], turn], [[0, 1, 0], turn]]);
      const spline = c2(keys);
      for (let i = 0; i <= 5; i++) expect(rotationAngleDD(spline.at(i / 5), keyOf(spline, i))).toBeLessThan(4e-15);
      expect(jumpsAtKeys(spline, 1e-3).acceleration).toBeLessThan(1e-5);
    });

    it('is the uniform great arc for evenly spaced keys on one great circle: rot_z(u pi) through rot_z(k pi/4)', () => {
      // collinear, evenly spaced control points: c_k = q_k, every w_k the same w, and
      // q(v) = c_{i-1} exp(w (B~1 + B~2 + B~3)) with B~1 + B~2 + B~3 = 1 + v: rot_z((i + v) pi / 4)
      const spline = c2([0, 1, 2, 3, 4].map((k) => rz((k * Math.PI) / 4)));
      for (let k = 0; k <= 80; k++) expect(rotationAngleDD(spline.at(k / 80), rz((k / 80) * Math.PI))).toBeLessThan(2e-15);
    });

    it('stays on the unit sphere (property, 3e-15)', () => {
      fc.assert(fc.property(keyWalk({ minLength: 2, maxLength: 10, maxStep: 2 }), parameter, (keys, u) => {
        expect(unitError(c2(keys).at(u))).toBeLessThan(3e-15);
      }), seeded());
    });

    describe('continuity at the keys', () => {
      it('has continuous angular velocity and acceleration: one-sided second differences agree to 10 h^2 (h = 1e-3) (property)', () => {
        // the one-sided second-derivative stencil errs by O(h^3) + rounding 1e-16/h^2; measured ~1e-8.
        // 'bezier' and 'squad' give 0.09 to 1.4 on the same measure (below)
        const h = 1e-3;
        fc.assert(fc.property(keyWalk({ minLength: 3, maxLength: 8 }), (keys) => {
          const jumps = jumpsAtKeys(c2(keys), h);
          expect(jumps.velocity).toBeLessThan(h * h);
          expect(jumps.speed).toBeLessThan(h * h);
          expect(jumps.acceleration).toBeLessThan(10 * h * h);
        }), seeded());
      });

      it('is what bezier and squad are not: their acceleration jumps on the same keys', () => {
        const keys = walkOf([[[1, 0, 0], 1], [[0, 1, 0], 1.2], [[0, 0, 1], 0.8], [[1, 1, 0], 0.9]]);
        expect(jumpsAtKeys(c2(keys), 1e-3).acceleration).toBeLessThan(1e-5);
        for (const method of ['bezier', 'squad'] as const) {
          expect(jumpsAtKeys(createQuaternionSpline(keys, { method }), 1e-3).acceleration, method).toBeGreaterThan(0.05);
        }
      });
    });

    it('refuses keys it cannot fit (neighbours nearly half a turn apart), naming keys', () => {
      // 2.9 rad about (0, -1, 1), 3.1 rad about (-1, 2, -1), 2.9 rad about (0, -1, 1): the fit
      // stalls 2.4e-2 rad away from the keys, and a curve that misses its keys is not given out
      const keys = walkOf([[[0, -1, 1], 2.9], [[-1, 2, -1], 3.1], [[0, -1, 1], 2.9]]);
      const error = expectInvalidInput(() => c2(keys), 'keys');
      expect(error.message).toContain('half a turn');
      // the other methods take these keys
      for (const method of ['slerp', 'bezier', 'squad'] as const) expect(() => createQuaternionSpline(keys, { method })).not.toThrow();
    });
  });
});
