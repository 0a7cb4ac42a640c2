import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bisect, double, slerp } from '../../../src/engine/index';
import { maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import {
  axisAngle, dd, ddAdd, ddDiv, ddMul, ddSqrt, ddSub, qconj, qdot, qmul, qnormalize, rotationAngleDD, toNumber,
  unitError, type Quat,
} from '../../reference/rotationReference';
import { unitQuat } from './cases';

const out = () => new Float64Array(4);

/** (p + q) / |p + q| in double-double, rounded. */
function bisectReference(p: Quat, q: Quat): number[] {
  const sum = [0, 1, 2, 3].map((i) => ddAdd(dd(p[i]!), dd(q[i]!)));
  const norm = ddSqrt(sum.reduce((s, x) => ddAdd(s, ddMul(x, x)), dd(0)));
  return sum.map((x) => toNumber(ddDiv(x, norm)));
}

/** 2 (p . q) q - p in double-double, rounded. */
function doubleReference(p: Quat, q: Quat): number[] {
  const k = ddMul(dd(2), [0, 1, 2, 3].reduce((s, i) => ddAdd(s, ddMul(dd(p[i]!), dd(q[i]!))), dd(0)));
  return [0, 1, 2, 3].map((i) => toNumber(ddSub(ddMul(k, dd(q[i]!)), dd(p[i]!))));
}

/** Pairs not (nearly) opposite, where bisect has one answer. */
const pair = fc.tuple(unitQuat, unitQuat).filter(([p, q]) => qdot(p, q) > -0.999);

describe('rotation/operators', () => {
  describe('bisect', () => {
    it('is (p + q) / |p + q| (property, to 2 ulp)', () => {
      fc.assert(fc.property(pair, ([p, q]) => {
        expect(maxDifference(bisect(out(), p, q), bisectReference(p, q))).toBeLessThan(3e-16);
      }), seeded());
    });

    it('halves the identity and 90 degrees about z: 45 degrees about z', () => {
      // [0, 0, sin 22.5, cos 22.5]; sin 22.5 = sqrt(2 - sqrt2)/2, cos 22.5 = sqrt(2 + sqrt2)/2
      const m = bisect(out(), [0, 0, 0, 1], [0, 0, Math.SQRT1_2, Math.SQRT1_2]);
      expect(maxDifference(m, [0, 0, Math.sqrt(2 - Math.SQRT2) / 2, Math.sqrt(2 + Math.SQRT2) / 2])).toBeLessThan(2e-16);
    });

    it('is the midpoint of the arc from p to q as given: equally far from both, slerp at 1/2 when p . q >= 0 (property)', () => {
      fc.assert(fc.property(pair, ([p, q]) => {
        const m = bisect(out(), p, q);
        expect(Math.abs(rotationAngleDD(p, m) - rotationAngleDD(m, q))).toBeLessThan(2e-15);
        expect(unitError(m)).toBeLessThan(4e-16);
        // along the arc as given (Shoemake's operator does not choose a sign): p . m = q . m > 0
        expect(qdot(p, m)).toBeGreaterThan(0);
        expect(Math.abs(qdot(p, m) - qdot(q, m))).toBeLessThan(1e-15);
        if (qdot(p, q) >= 0) expect(rotationAngleDD(m, slerp(out(), p, q, 0.5))).toBeLessThan(2e-15);
      }), seeded());
    });
  });

  describe('double', () => {
    it('is 2 (p . q) q - p (property, to 2 ulp)', () => {
      fc.assert(fc.property(unitQuat, unitQuat, (p, q) => {
        expect(maxDifference(double(out(), p, q), doubleReference(p, q))).toBeLessThan(5e-16);
      }), seeded());
    });

    it('doubles 90 degrees about z from the identity to 180 degrees about z', () => {
      // p = identity, q = [0, 0, s, s] with s = sqrt(1/2): p . q = s, 2 s q - p = [0, 0, 2s^2, 2s^2 - 1] = [0, 0, 1, 0]
      expect(maxDifference(double(out(), [0, 0, 0, 1], [0, 0, Math.SQRT1_2, Math.SQRT1_2]), [0, 0, 1, 0])).toBeLessThan(3e-16);
    });

    it('reflects p through q: q is halfway from p to double(p, q), rotationAngle(p, q) = rotationAngle(q, double(p, q)) (property)', () => {
      fc.assert(fc.property(unitQuat, unitQuat, (p, q) => {
        const r = double(out(), p, q);
        expect(unitError(r)).toBeLessThan(1e-15);
        expect(Math.abs(rotationAngleDD(p, q) - rotationAngleDD(q, r))).toBeLessThan(4e-15);
        // on the great circle through p and q, on the far side of q: q = bisect(p, r) unless p = -r
        if (qdot(p, r) > -0.999) expect(rotationAngleDD(bisect(out(), p, r), q)).toBeLessThan(4e-15);
        // as rotations: double(p, q) = q p^-1 q, the rotation from p to q applied once more
        expect(rotationAngleDD(r, qmul(q, qmul(qconj(p), q)))).toBeLessThan(4e-15);
        // and reflecting twice gives p back
        expect(maxDifference(double(out(), r, q), p)).toBeLessThan(2e-15);
      }), seeded());
    });

    it('is the Catmull-Rom step q + (q - p) on the sphere: double of rot_z(a) through rot_z(b) is rot_z(2b - a)', () => {
      const rz = (angle: number) => axisAngle([0, 0, 1], angle);
      for (const [a, b] of [[0.1, 0.5], [-1, 0.7], [0.3, 2.9]] as const) {
        expect(rotationAngleDD(double(out(), rz(a), rz(b)), rz(2 * b - a))).toBeLessThan(2e-15);
      }
    });
  });

  describe('bad input', () => {
    const unit: Quat = [0, 0, 0, 1];
    const other = qnormalize([1, 2, 3, 4]);
    describe.each([{ name: 'bisect', fn: bisect }, { name: 'double', fn: double }])('$name', ({ fn }) => {
      it('refuses NaN and non-unit quaternions, naming p or q', () => {
        expectInvalidInput(() => fn(out(), [NaN, 0, 0, 1], other), 'p');
        expectInvalidInput(() => fn(out(), unit, [0, Infinity, 0, 1]), 'q');
        expectInvalidInput(() => fn(out(), [0, 0, 0, 2], other), 'p');
        expectInvalidInput(() => fn(out(), unit, [1, 2, 3, 4]), 'q');
        expectInvalidInput(() => fn(out(), [0, 0, 0], other), 'p');
      });
    });

    it('bisect refuses opposite quaternions: the arc between them has no one midpoint', () => {
      expectInvalidInput(() => bisect(out(), other, other.map((x) => -x)), 'q');
    });
  });
});
