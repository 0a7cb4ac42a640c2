import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createQuaternionSpline, type QuaternionSpline } from '../../../src/engine/index';
import { BezierSphere } from '../../../src/engine/rotation/bezierSphere';
import { maxDifference } from '../../helpers/numeric';
import { parameter, seeded } from '../../helpers/seeded';
import {
  axisAngle, oneSidedRotationDerivatives, qconj, qdot, qmul, qnormalize, quatToNumbers, referenceSlerp,
  rotationAngleDD, rotationVector, unitError, vecDistance, vecNorm, type Quat,
} from '../../reference/rotationReference';
import { jumpsAtKeys, keyOf, keyWalk } from './cases';

// Shoemake's operators written again from their definitions, with the exact slerp
const dbl = (p: ArrayLike<number>, q: ArrayLike<number>): Quat => {
  const k = 2 * qdot(p, q);
  return [k * q[0]! - p[0]!, k * q[1]! - p[1]!, k * q[2]! - p[2]!, k * q[3]! - p[3]!];
};
const bis = (p: ArrayLike<number>, q: ArrayLike<number>): Quat => qnormalize([p[0]! + q[0]!, p[1]! + q[1]!, p[2]! + q[2]!, p[3]! + q[3]!]);
const exactSlerp = (a: ArrayLike<number>, b: ArrayLike<number>, u: number): Quat => quatToNumbers(referenceSlerp(a, b, u));

/** The chapter's control points of segment n: q_n, a_n, b_{n+1}, q_{n+1}, phantom keys reflected at the ends. */
function shoemakeControlPoints(spline: QuaternionSpline, n: number): Quat[] {
  const count = spline.segmentCount + 1;
  const q = (i: number): Quat => {
    if (i < 0) return dbl(keyOf(spline, 1), keyOf(spline, 0));
    if (i >= count) return dbl(keyOf(spline, count - 2), keyOf(spline, count - 1));
    return Array.from(keyOf(spline, i)) as unknown as Quat;
  };
  const a = (i: number): Quat => exactSlerp(q(i), bis(dbl(q(i - 1), q(i)), q(i + 1)), 1 / 3);
  const b = (i: number): Quat => dbl(a(i), q(i));
  return [q(n), a(n), b(n + 1), q(n + 1)];
}

/** de Casteljau's construction with the exact slerp on four control points. */
function deCasteljau(points: Quat[], v: number): Quat {
  let level = points;
  while (level.length > 1) level = level.slice(1).map((p, i) => exactSlerp(level[i]!, p, v));
  return level[0]!;
}

const walks = keyWalk({ minLength: 2, maxLength: 8 });
const bezier = (keys: ReadonlyArray<ArrayLike<number>>) => createQuaternionSpline(keys, { method: 'bezier' });
const rz = (angle: number) => axisAngle([0, 0, 1], angle);

// keys that turn about changing axes, so that no segment is a great arc
const bent: Quat[] = [[0, 0, 0, 1], axisAngle([1, 0, 0], 1), qmul(axisAngle([1, 0, 0], 1), axisAngle([0, 1, 0], 1.2)),
  qmul(qmul(axisAngle([1, 0, 0], 1), axisAngle([0, 1, 0], 1.2)), axisAngle([0, 0, 1], 0.8)), axisAngle([1, 1, 0], 2)];

describe('rotation/bezierSphere', () => {
  describe('createQuaternionSpline({ method: "bezier" })', () => {
    it('builds the chapter\'s control points: a_n = slerp(q_n, bisect(double(q_{n-1}, q_n), q_{n+1}), 1/3), b_n = double(a_n, q_n) (property)', () => {
      fc.assert(fc.property(walks, (keys) => {
        const spline = bezier(keys);
        const construction = new BezierSphere(spline.keys);
        for (let n = 0; n < spline.segmentCount; n++) {
          const got = construction.controlPoints(n), expected = shoemakeControlPoints(spline, n);
          for (let k = 0; k < 4; k++) expect(rotationAngleDD(got[k]!, expected[k]!)).toBeLessThan(4e-15);
        }
      }), seeded());
    });

    it('starts and ends as the chapter does: the first arc aims a third of the way to q_1, the last comes from a third of the way back from q_{N-2}', () => {
      // with the phantom q_{-1} = double(q_1, q_0): double(q_{-1}, q_0) = q_1, so a_0 = slerp(q_0, q_1, 1/3)
      const spline = bezier(bent);
      const construction = new BezierSphere(spline.keys);
      expect(rotationAngleDD(construction.controlPoints(0)[1]!, exactSlerp(bent[0]!, bent[1]!, 1 / 3))).toBeLessThan(2e-15);
      // and mirrored: b_{N-1} = double(a_{N-1}, q_{N-1}) = slerp(q_{N-1}, q_{N-2}, 1/3)
      const last = spline.segmentCount - 1;
      expect(rotationAngleDD(construction.controlPoints(last)[2]!, exactSlerp(bent[4]!, bent[3]!, 1 / 3))).toBeLessThan(2e-15);
    });

    it('is evaluated by de Casteljau\'s construction with slerp (property, to 4e-15 rad)', () => {
      fc.assert(fc.property(walks, parameter, (keys, u) => {
        const spline = bezier(keys);
        const n = spline.segmentCount;
        const segment = Math.min(n - 1, Math.floor(u * n));
        const expected = deCasteljau(shoemakeControlPoints(spline, segment), u * n - segment);
        expect(rotationAngleDD(spline.at(u), expected)).toBeLessThan(4e-15);
      }), seeded());
    });

    it('is slerp at constant speed for evenly spaced keys on one great circle: rot_z(0), rot_z(pi/3), rot_z(2pi/3), rot_z(pi)', () => {
      // double(q_{n-1}, q_n) = q_{n+1}, so a_n = slerp(q_n, q_{n+1}, 1/3) and b_{n+1} = slerp(q_n, q_{n+1}, 2/3):
      // the control points are evenly spaced on the arc and the curve is rot_z(u pi)
      const spline = bezier([rz(0), rz(Math.PI / 3), rz((2 * Math.PI) / 3), rz(Math.PI)]);
      expect(rotationAngleDD(new BezierSphere(spline.keys).controlPoints(0)[1]!, rz(Math.PI / 9))).toBeLessThan(1e-15);
      for (let k = 0; k <= 60; k++) expect(rotationAngleDD(spline.at(k / 60), rz((k / 60) * Math.PI))).toBeLessThan(2e-15);
    });

    it('passes through every key exactly, for any number of keys (property)', () => {
      // 2 to 60 keys: u = i/(N-1) is rounded, and for N = 23, i = 15, (15/22) * 22 < 15 in doubles
      fc.assert(fc.property(keyWalk({ minLength: 2, maxLength: 60 }), (keys) => {
        const spline = bezier(keys);
        const n = keys.length - 1;
        for (let i = 0; i <= n; i++) {
          const q = spline.at(i / n);
          expect(maxDifference(q, keyOf(spline, i))).toBe(0);
          // the key as given, up to its normalization and sign
          expect(rotationAngleDD(q, keys[i]!)).toBeLessThan(3e-16);
        }
      }), seeded(50)); // up to 60 keys per run
    });

    it('stays on the unit sphere (property, 4e-15)', () => {
      fc.assert(fc.property(walks, parameter, (keys, u) => {
        expect(unitError(bezier(keys).at(u))).toBeLessThan(4e-15);
      }), seeded());
    });

    it('leaves each key with angular velocity 3 (N-1) log(a_n q_n^-1), towards its control point a_n', () => {
      // de Casteljau: q'(0) = 3 (the arc q_n -> a_n) per unit v; times N - 1 segments per unit u
      const spline = bezier(bent);
      const construction = new BezierSphere(spline.keys);
      const n = spline.segmentCount;
      for (let i = 0; i < n; i++) {
        const expected = rotationVector(qmul(construction.controlPoints(i)[1]!, qconj(keyOf(spline, i)))).map((x) => 3 * n * x);
        const measured = oneSidedRotationDerivatives((u) => spline.at(u), i / n, 1e-4, 1).first;
        expect(vecDistance(measured, expected) / vecNorm(expected)).toBeLessThan(1e-8);
      }
    });

    describe('continuity at the keys', () => {
      it('has continuous angular velocity: one-sided speeds and vectors agree to h^2 with h = 1e-3 of a segment (property)', () => {
        // the one-sided stencils err by O(h^4) = 1e-12 on each side; a corner would leave an O(1) jump
        const h = 1e-3;
        fc.assert(fc.property(keyWalk({ minLength: 3, maxLength: 8 }), (keys) => {
          const jumps = jumpsAtKeys(bezier(keys), h);
          expect(jumps.velocity).toBeLessThan(h * h);
          expect(jumps.speed).toBeLessThan(h * h);
        }), seeded());
      });

      it('slerp through the same keys has corners: the same check fails for it (property)', () => {
        fc.assert(fc.property(keyWalk({ minLength: 3, maxLength: 8 }), (keys) => {
          // consecutive arcs about different axes: the velocity turns by a finite angle at the key
          expect(jumpsAtKeys(createQuaternionSpline(keys, { method: 'slerp' }), 1e-3).velocity).toBeGreaterThan(1e-3);
        }), seeded(50));
      });

      it('is not C2 in general: its angular acceleration jumps at the keys (which the C2 method\'s test would catch)', () => {
        const jumps = jumpsAtKeys(bezier(bent), 1e-3);
        expect(jumps.velocity).toBeLessThan(1e-6);
        // measured 0.54 of the acceleration scale here (0.1 to 1.4 on random walks); 'c2' gives 1.6e-8
        expect(jumps.acceleration).toBeGreaterThan(0.05);
        expect(jumpsAtKeys(createQuaternionSpline(bent, { method: 'c2' }), 1e-3).acceleration).toBeLessThan(1e-5);
      });
    });
  });
});
