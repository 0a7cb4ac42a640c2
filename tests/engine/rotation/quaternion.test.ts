import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  normalizeQuat, quatConjugate, quatExp, quatLog, quatMultiply, rotationAngle, sphereAngle,
} from '../../../src/engine/index';
import { maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { axisAngle, qmul, qneg, qnormalize, rotationAngleDD, rotationVector, unitError, type Quat } from '../../reference/rotationReference';
import { axis, unitQuat } from './cases';

const out = () => new Float64Array(4);
const turned = (a: Quat, ax: ArrayLike<number>, angle: number): Quat => qnormalize(qmul(a, axisAngle(ax, angle)));

describe('rotation/quaternion', () => {
  describe('rotationAngle', () => {
    it('is the angle of the rotation from a to b, for either sign of each, at every angle (property)', () => {
      const angle = fc.oneof(fc.double({ min: 1e-12, max: 1e-6, noNaN: true }), fc.double({ min: 0, max: Math.PI, noNaN: true }));
      fc.assert(fc.property(unitQuat, axis, angle, fc.boolean(), (a, ax, phi, flip) => {
        const b = turned(a, ax, phi);
        const reference = rotationAngleDD(a, b);
        const measured = rotationAngle(a, flip ? qneg(b) : b);
        // the |a - b|, |a + b| form also sees how far a and b are from unit length (~2e-16 each)
        expect(Math.abs(measured - reference)).toBeLessThan(2e-15);
        expect(measured).toBeGreaterThanOrEqual(0);
        expect(measured).toBeLessThanOrEqual(Math.PI);
      }), seeded());
    });

    it('is 1e-12 for rotations 1e-12 rad apart, where acos(a . b) would say 0', () => {
      // rot_z(1e-12) = [0, 0, 5e-13, cos 5e-13]; cos 5e-13 rounds to 1, so a . b = 1 exactly
      const b = [0, 0, Math.sin(5e-13), Math.cos(5e-13)];
      expect(2 * Math.acos(b[3]!)).toBe(0);
      expect(Math.abs(rotationAngle([0, 0, 0, 1], b) - 1e-12)).toBeLessThan(1e-27);
    });
  });

  describe('sphereAngle', () => {
    it('is the 4D angle between the quaternions as given, half the rotation angle on the near side (pi minus it on the far side)', () => {
      // identity and rot_z(2) = [0, 0, sin 1, cos 1]: sphere angle 1; against -rot_z(2): pi - 1
      const b = [0, 0, Math.sin(1), Math.cos(1)];
      expect(Math.abs(sphereAngle([0, 0, 0, 1], b) - 1)).toBeLessThan(2e-16);
      expect(Math.abs(sphereAngle([0, 0, 0, 1], qneg(b)) - (Math.PI - 1))).toBeLessThan(5e-16);
    });
  });

  describe('quatMultiply, quatConjugate', () => {
    it('are the Hamilton product (b first, then a) and the inverse of a unit quaternion (property)', () => {
      fc.assert(fc.property(unitQuat, unitQuat, (a, b) => {
        expect(maxDifference(quatMultiply(out(), a, b), qmul(a, b))).toBeLessThan(5e-16);
        expect(rotationAngleDD(quatMultiply(out(), a, quatConjugate(out(), a)), [0, 0, 0, 1])).toBeLessThan(1e-15);
      }), seeded());
    });

    it('compose 90 degrees about x then 90 about y into 120 degrees about (1, 1, -1)', () => {
      // ry(90) rx(90): [0, s, 0, s][s, 0, 0, s] with s = 1/sqrt2 = [1/2, 1/2, -1/2, 1/2]: cos 60, axis (1, 1, -1)/sqrt3
      const q = quatMultiply(out(), [0, Math.SQRT1_2, 0, Math.SQRT1_2], [Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
      expect(maxDifference(q, [0.5, 0.5, -0.5, 0.5])).toBeLessThan(2e-16);
    });
  });

  describe('quatLog, quatExp', () => {
    it('are inverse: exp(log q) = q and log is half the rotation vector, at tiny and large angles (property)', () => {
      const angle = fc.oneof(fc.double({ min: 1e-12, max: 1e-4, noNaN: true }), fc.double({ min: 0, max: Math.PI - 1e-6, noNaN: true }));
      fc.assert(fc.property(axis, angle, (ax, phi) => {
        const q = axisAngle(ax, phi);
        const v = quatLog(new Float64Array(3), q);
        const r = rotationVector(q);
        expect(maxDifference(v, [r[0] / 2, r[1] / 2, r[2] / 2])).toBeLessThanOrEqual(4e-16 * phi);
        const back = quatExp(out(), v);
        expect(maxDifference(back, q)).toBeLessThan(4e-16);
        expect(unitError(back)).toBeLessThan(1e-15);
      }), seeded());
    });

    it('log of the identity is 0 and exp of 0 is the identity', () => {
      expect(Array.from(quatLog(new Float64Array(3), [0, 0, 0, 1]))).toEqual([0, 0, 0]);
      expect(Array.from(quatExp(out(), [0, 0, 0]))).toEqual([0, 0, 0, 1]);
    });
  });

  describe('bad input', () => {
    it('rotationAngle and sphereAngle refuse NaN and non-unit quaternions, naming a or b', () => {
      for (const fn of [rotationAngle, sphereAngle]) {
        expectInvalidInput(() => fn([NaN, 0, 0, 1], [0, 0, 0, 1]), 'a');
        expectInvalidInput(() => fn([0, 0, 0, 1], [0, 0, 0, 2]), 'b');
        // a long a with a short b, |a|^2 + |b|^2 = 2 as for unit quaternions
        expectInvalidInput(() => fn([0, 0, 0, 1.2], [0, 0, Math.sqrt(0.56), 0]), 'a');
        expectInvalidInput(() => fn([0, 0, 0, 1], [0, 0, 1]), 'b');
      }
    });

    it('quatLog refuses a non-unit quaternion, quatExp a vector that is not finite', () => {
      expectInvalidInput(() => quatLog(new Float64Array(3), [0, 0, 0, 2]), 'q');
      expectInvalidInput(() => quatLog(new Float64Array(3), [0, NaN, 0, 1]), 'q');
      expectInvalidInput(() => quatExp(out(), [0, NaN, 0]), 'v');
      expectInvalidInput(() => quatExp(out(), [Infinity, 0, 0]), 'v');
    });
  });

  describe('normalizeQuat', () => {
    it('scales to unit length', () => {
      // [1, 2, 3, 4] / sqrt 30
      const s = Math.sqrt(30);
      expect(maxDifference(normalizeQuat(out(), [1, 2, 3, 4]), [1 / s, 2 / s, 3 / s, 4 / s])).toBeLessThan(2e-16);
    });

    it('refuses zero, NaN and the wrong length, naming the field it is given', () => {
      expectInvalidInput(() => normalizeQuat(out(), [0, 0, 0, 0]), 'q');
      expectInvalidInput(() => normalizeQuat(out(), [0, NaN, 0, 1], 'keys[2]'), 'keys[2]');
      expectInvalidInput(() => normalizeQuat(out(), [0, 0, 1]), 'q');
    });
  });
});
