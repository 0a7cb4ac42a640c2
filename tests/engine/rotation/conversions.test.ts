import fc from 'fast-check';
import { mat3, quat } from 'gl-matrix';
import { Euler, Matrix4, Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import {
  axisAngleFromQuat, EULER_ORDERS, eulerFromQuat, mat3FromQuat, quatFromAxisAngle, quatFromEuler, quatFromMat3,
  type EulerOrder,
} from '../../../src/engine/index';
import { maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { axisAngle, qconj, qmul, qnormalize, rotationAngleDD, unitError, type Quat } from '../../reference/rotationReference';
import { axis, unitQuat } from './cases';

const q4 = () => new Float64Array(4);
const v3 = () => new Float64Array(3);
const AXES = 'XYZ';
/** Index (0 x, 1 y, 2 z) of the middle axis of an order: the angle that locks at +-pi/2. */
const middle = (order: EulerOrder) => AXES.indexOf(order[1]!);
const first = (order: EulerOrder) => AXES.indexOf(order[0]!);

const angle = (bound: number) => fc.double({ min: -bound, max: bound, noNaN: true });
/** Euler angles [x, y, z] with the middle angle of `order` in [-bound, bound] and the others in [-pi, pi]. */
const eulerAngles = (order: EulerOrder, middleBound = Math.PI / 2) => fc.tuple(angle(Math.PI), angle(Math.PI), angle(Math.PI), angle(middleBound))
  .map(([a, b, c, m]) => {
    const e = [a, b, c];
    e[middle(order)] = m;
    return e;
  });

/** v turned by q, as q (v, 0) q^-1 (from the definition). */
const rotate = (q: ArrayLike<number>, v: ArrayLike<number>) => qmul(qmul(q, [v[0]!, v[1]!, v[2]!, 0]), qconj(q)).slice(0, 3);

/** A gl-matrix (column-major) 3x3 from three.js's 4x4 elements (also column-major). */
const mat3Of = (m: Matrix4) => { const e = m.elements; return [e[0]!, e[1]!, e[2]!, e[4]!, e[5]!, e[6]!, e[8]!, e[9]!, e[10]!]; };

describe('rotation/conversions', () => {
  describe('quatFromEuler', () => {
    it('is the product of the axis rotations in the order\'s sequence: XYZ = qx qy qz', () => {
      // [pi/2, 0, 0] XYZ: 90 degrees about x = [sin 45, 0, 0, cos 45]
      expect(maxDifference(quatFromEuler(q4(), [Math.PI / 2, 0, 0], 'XYZ'), [Math.SQRT1_2, 0, 0, Math.SQRT1_2])).toBeLessThan(2e-16);
      // [pi/2, pi/2, 0] XYZ = rx(90) ry(90) = [s, 0, 0, s][0, s, 0, s] = [1/2, 1/2, 1/2, 1/2] (s = 1/sqrt2)
      expect(maxDifference(quatFromEuler(q4(), [Math.PI / 2, Math.PI / 2, 0], 'XYZ'), [0.5, 0.5, 0.5, 0.5])).toBeLessThan(3e-16);
      // the same angles ZYX = ry(90) rx(90) = [1/2, 1/2, -1/2, 1/2]
      expect(maxDifference(quatFromEuler(q4(), [Math.PI / 2, Math.PI / 2, 0], 'ZYX'), [0.5, 0.5, -0.5, 0.5])).toBeLessThan(3e-16);
      // the default order is XYZ
      expect(maxDifference(quatFromEuler(q4(), [0.1, 0.2, 0.3]), quatFromEuler(q4(), [0.1, 0.2, 0.3], 'XYZ'))).toBe(0);
    });

    describe.each(EULER_ORDERS.map((order) => ({ order })))('$order', ({ order }) => {
      it('matches three.js Quaternion.setFromEuler (property)', () => {
        fc.assert(fc.property(eulerAngles(order, Math.PI), (e) => {
          const t = new Quaternion().setFromEuler(new Euler(e[0], e[1], e[2], order));
          expect(maxDifference(quatFromEuler(q4(), e, order), [t.x, t.y, t.z, t.w])).toBeLessThan(5e-16);
        }), seeded());
      });
    });
  });

  describe('eulerFromQuat', () => {
    describe.each(EULER_ORDERS.map((order) => ({ order })))('$order', ({ order }) => {
      it('rebuilds the rotation: quatFromEuler(eulerFromQuat(q)) is q to 2e-15 rad (property)', () => {
        fc.assert(fc.property(unitQuat, (q) => {
          const e = eulerFromQuat(v3(), q, order);
          expect(rotationAngleDD(quatFromEuler(q4(), e, order), q)).toBeLessThan(2e-15);
          // in range: the middle angle in [-pi/2, pi/2], the others in [-pi, pi]
          expect(Math.abs(e[middle(order)]!)).toBeLessThanOrEqual(Math.PI / 2);
          for (const x of e) expect(Math.abs(x)).toBeLessThanOrEqual(Math.PI);
        }), seeded());
      });

      it('gives back the angles, for the middle one in (-pi/2, pi/2): to 1e-15 / cos(middle) (property)', () => {
        fc.assert(fc.property(eulerAngles(order, Math.PI / 2 - 1e-3), (e) => {
          const back = eulerFromQuat(v3(), quatFromEuler(q4(), e, order), order);
          // the outer angles are only as well defined as 1/cos of the middle one
          const scale = 1 / Math.cos(e[middle(order)]!);
          const wrapped = back.map((x, i) => (Math.abs(x - e[i]!) > Math.PI ? x - Math.sign(x - e[i]!) * 2 * Math.PI : x));
          expect(maxDifference(wrapped, e)).toBeLessThan(4e-15 * scale);
        }), seeded());
      });

      it('agrees with three.js Euler.setFromQuaternion away from gimbal lock (|middle| < 1.5) (property)', () => {
        fc.assert(fc.property(eulerAngles(order, 1.5), (e) => {
          const q = quatFromEuler(q4(), e, order);
          const t = new Euler().setFromQuaternion(new Quaternion(q[0], q[1], q[2], q[3]), order);
          // three takes the middle angle by asin, which loses digits as |sin| -> 1: 1e-12 at 1.5 rad
          expect(maxDifference(eulerFromQuat(v3(), q, order), [t.x, t.y, t.z])).toBeLessThan(1e-12);
        }), seeded());
      });

      it('is exact at gimbal lock: the middle angle at exactly +-pi/2 rebuilds the rotation to 2e-15 rad, first angle 0 (property)', () => {
        fc.assert(fc.property(eulerAngles(order), fc.boolean(), (e, negative) => {
          const locked = e.slice();
          locked[middle(order)] = negative ? -Math.PI / 2 : Math.PI / 2;
          const q = quatFromEuler(q4(), locked, order);
          const back = eulerFromQuat(v3(), q, order);
          expect(rotationAngleDD(quatFromEuler(q4(), back, order), q)).toBeLessThan(2e-15);
          // only a + c (or a - c) is defined there: the first angle is taken as 0 and the third carries the turn
          expect(back[first(order)]).toBe(0);
          expect(Math.abs(Math.abs(back[middle(order)]!) - Math.PI / 2)).toBeLessThan(1e-7);
        }), seeded());
      });

      it('is exact near gimbal lock: the middle angle within 1e-9 (down to 1e-16) of +-pi/2 rebuilds the rotation to 2e-14 rad (property)', () => {
        // the issue asks ~1e-12 rad; a 1e-12 cut-off to "locked" gave exactly that, measured 1e-12
        const offset = fc.oneof(fc.double({ min: 1e-12, max: 1e-9, noNaN: true }), fc.double({ min: 1e-16, max: 1e-12, noNaN: true }));
        fc.assert(fc.property(eulerAngles(order), offset, fc.boolean(), (e, d, negative) => {
          const near = e.slice();
          near[middle(order)] = negative ? -(Math.PI / 2 - d) : Math.PI / 2 - d;
          const q = quatFromEuler(q4(), near, order);
          expect(rotationAngleDD(quatFromEuler(q4(), eulerFromQuat(v3(), q, order), order), q)).toBeLessThan(2e-14);
        }), seeded());
      });
    });

    it('gives [0, pi/2, a + c] for XYZ at lock: rx(a) ry(pi/2) rz(c) = ry(pi/2) rz(a + c)', () => {
      // ry(90) takes z to x, so rx(a) ry(90) = ry(90) rz(a): [0.3, pi/2, 0.5] comes back as [0, pi/2, 0.8]
      const back = eulerFromQuat(v3(), quatFromEuler(q4(), [0.3, Math.PI / 2, 0.5], 'XYZ'), 'XYZ');
      expect(maxDifference(back, [0, Math.PI / 2, 0.8])).toBeLessThan(1e-7);
      expect(back[0]).toBe(0);
    });
  });

  describe('quatFromAxisAngle, axisAngleFromQuat', () => {
    it('give the closed form: pi/2 about (0, 0, 2) is [0, 0, sin 45, cos 45]; the identity is angle 0 about x', () => {
      expect(maxDifference(quatFromAxisAngle(q4(), [0, 0, 2], Math.PI / 2), [0, 0, Math.SQRT1_2, Math.SQRT1_2])).toBeLessThan(2e-16);
      const a = v3();
      expect(axisAngleFromQuat(a, [0, 0, 0, 1])).toBe(0);
      expect(Array.from(a)).toEqual([1, 0, 0]);
      // a zero axis is fine for a zero angle
      expect(Array.from(quatFromAxisAngle(q4(), [0, 0, 0], 0))).toEqual([0, 0, 0, 1]);
    });

    it('round-trip at every angle, tiny (1e-12) and near pi (pi - 1e-9) included: angle to 4e-16 relative, axis to 4e-16 (property)', () => {
      const angles = fc.oneof(fc.double({ min: 1e-12, max: 1e-9, noNaN: true }), fc.double({ min: 1e-9, max: Math.PI - 1e-9, noNaN: true }),
        fc.double({ min: Math.PI - 1e-9, max: Math.PI - 1e-12, noNaN: true }));
      fc.assert(fc.property(axis, angles, (ax, phi) => {
        const q = quatFromAxisAngle(q4(), ax, phi);
        expect(unitError(q)).toBeLessThan(4e-16);
        const a = v3();
        const back = axisAngleFromQuat(a, q);
        expect(Math.abs(back - phi) / phi).toBeLessThan(4e-16);
        const n = Math.hypot(...ax);
        expect(maxDifference(a, ax.map((x) => x / n))).toBeLessThan(4e-16);
      }), seeded());
    });

    it('report angles in [0, pi]: a turn of pi + 0.5 about n is pi - 0.5 about -n', () => {
      const a = v3();
      const back = axisAngleFromQuat(a, quatFromAxisAngle(q4(), [0, 3, 4], Math.PI + 0.5));
      expect(Math.abs(back - (Math.PI - 0.5))).toBeLessThan(1e-15);
      expect(maxDifference(a, [0, -0.6, -0.8])).toBeLessThan(2e-16);
      // -q is the same rotation: the same axis and angle
      const b = v3();
      expect(axisAngleFromQuat(b, quatFromAxisAngle(q4(), [0, 3, 4], Math.PI + 0.5).map((x) => -x))).toBe(back);
      expect(maxDifference(a, b)).toBe(0);
    });

    it('match gl-matrix\'s setAxisAngle, and its getAxisAngle where acos keeps its digits (angles over 0.5 rad) (property)', () => {
      // getAxisAngle's acos(w) errs by eps / sin(phi/2): 1e-15 rad at 0.5 rad, 1e-4 rad at 1e-12
      fc.assert(fc.property(axis, fc.double({ min: 0.5, max: Math.PI - 0.1, noNaN: true }), (ax, phi) => {
        const n = Math.hypot(...ax);
        const unitAxis = ax.map((x) => x / n) as [number, number, number];
        const g = new Float64Array(4);
        quat.setAxisAngle(g, unitAxis, phi);
        expect(maxDifference(quatFromAxisAngle(q4(), ax, phi), g)).toBeLessThan(3e-16);
        const gAxis = new Float64Array(3);
        const gAngle = quat.getAxisAngle(gAxis, g);
        const a = v3();
        expect(Math.abs(axisAngleFromQuat(a, g) - gAngle)).toBeLessThan(1e-14);
        expect(maxDifference(a, gAxis)).toBeLessThan(1e-14);
      }), seeded());
    });
  });

  describe('mat3FromQuat, quatFromMat3', () => {
    it('mat3FromQuat is gl-matrix\'s mat3.fromQuat and three.js\'s rotation matrix, and turns vectors as q v q^-1 (property)', () => {
      fc.assert(fc.property(unitQuat, (q) => {
        const m = mat3FromQuat(new Float64Array(9), q);
        const g = new Float64Array(9);
        mat3.fromQuat(g, q);
        expect(maxDifference(m, g)).toBe(0);
        const three = new Matrix4().makeRotationFromQuaternion(new Quaternion(q[0], q[1], q[2], q[3]));
        expect(maxDifference(m, mat3Of(three))).toBeLessThan(5e-16);
        // column j is the image of basis vector j
        for (let j = 0; j < 3; j++) {
          const e = [0, 0, 0];
          e[j] = 1;
          expect(maxDifference(m.slice(3 * j, 3 * j + 3), rotate(q, e))).toBeLessThan(5e-16);
        }
      }), seeded());
    });

    it('round-trip: quatFromMat3(mat3FromQuat(q)) is q to 2e-15 rad, and agrees with three.js setFromRotationMatrix (property)', () => {
      fc.assert(fc.property(unitQuat, (q) => {
        const m = mat3FromQuat(new Float64Array(9), q);
        const back = quatFromMat3(q4(), m);
        expect(rotationAngleDD(back, q)).toBeLessThan(2e-15);
        expect(unitError(back)).toBeLessThan(4e-16);
        const e = new Matrix4().set(m[0]!, m[3]!, m[6]!, 0, m[1]!, m[4]!, m[7]!, 0, m[2]!, m[5]!, m[8]!, 0, 0, 0, 0, 1);
        const t = new Quaternion().setFromRotationMatrix(e);
        expect(rotationAngleDD(back, [t.x, t.y, t.z, t.w])).toBeLessThan(2e-15);
      }), seeded());
    });

    it('reads a rotation about z by 90 degrees: columns (0, 1, 0), (-1, 0, 0), (0, 0, 1)', () => {
      // x -> y, y -> -x: [0, 0, sin 45, cos 45]
      expect(rotationAngleDD(quatFromMat3(q4(), [0, 1, 0, -1, 0, 0, 0, 0, 1]), axisAngle([0, 0, 1], Math.PI / 2))).toBeLessThan(2e-16);
    });

    it('refuses matrices that are not rotations: not orthonormal, a reflection, NaN, the wrong size', () => {
      const r = Array.from(mat3FromQuat(new Float64Array(9), qnormalize([1, 2, 3, 4])));
      expectInvalidInput(() => quatFromMat3(q4(), r.map((x) => 1.01 * x)), 'matrix'); // scaled
      const sheared = r.slice();
      sheared[3] = sheared[3]! + 0.01;
      expectInvalidInput(() => quatFromMat3(q4(), sheared), 'matrix');
      // a reflection: one column negated (determinant -1), still orthonormal
      const reflected = r.slice();
      for (let k = 6; k < 9; k++) reflected[k] = -reflected[k]!;
      expect(expectInvalidInput(() => quatFromMat3(q4(), reflected), 'matrix').message).toContain('reflection');
      expectInvalidInput(() => quatFromMat3(q4(), [-1, 0, 0, 0, 1, 0, 0, 0, 1]), 'matrix');
      const withNaN = r.slice();
      withNaN[4] = NaN;
      expectInvalidInput(() => quatFromMat3(q4(), withNaN), 'matrix');
      expectInvalidInput(() => quatFromMat3(q4(), r.slice(0, 8)), 'matrix');
      // but rounding is fine: 1e-9 off orthonormal
      expect(() => quatFromMat3(q4(), r.map((x) => x * (1 + 1e-9)))).not.toThrow();
    });
  });

  describe('bad input', () => {
    const unit: Quat = [0, 0, 0, 1];
    it('quatFromEuler and eulerFromQuat refuse an unknown order and non-finite angles', () => {
      for (const order of ['xyz', 'XXY', 'XYZX', ''] as unknown as EulerOrder[]) {
        expectInvalidInput(() => quatFromEuler(q4(), [0, 0, 0], order), 'order');
        expectInvalidInput(() => eulerFromQuat(v3(), unit, order), 'order');
      }
      expectInvalidInput(() => quatFromEuler(q4(), [0, NaN, 0]), 'angles[1]');
      expectInvalidInput(() => quatFromEuler(q4(), [Infinity, 0, 0]), 'angles[0]');
      expectInvalidInput(() => quatFromEuler(q4(), [0, 0]), 'angles[2]');
    });

    it('functions of a rotation refuse NaN and non-unit quaternions, naming q', () => {
      for (const bad of [[0, 0, 0, 2], [0, NaN, 0, 1], [1, 2, 3, 4], [0, 0, 1]]) {
        expectInvalidInput(() => eulerFromQuat(v3(), bad), 'q');
        expectInvalidInput(() => axisAngleFromQuat(v3(), bad), 'q');
        expectInvalidInput(() => mat3FromQuat(new Float64Array(9), bad), 'q');
      }
    });

    it('quatFromAxisAngle refuses NaN, and a zero axis for a non-zero angle', () => {
      expectInvalidInput(() => quatFromAxisAngle(q4(), [0, 0, 1], NaN), 'angle');
      expectInvalidInput(() => quatFromAxisAngle(q4(), [0, NaN, 1], 1), 'axis[1]');
      expectInvalidInput(() => quatFromAxisAngle(q4(), [0, 0, 0], 1), 'axis');
    });
  });
});
