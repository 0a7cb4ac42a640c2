import fc from 'fast-check';
import { quat } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { createQuaternionSpline, type QuaternionSpline } from '../../../src/engine/index';
import { Squad } from '../../../src/engine/rotation/squad';
import { maxDifference } from '../../helpers/numeric';
import { parameter, seeded } from '../../helpers/seeded';
import {
  angleBetween, axisAngle, qconj, qdot, qmul, quatToNumbers, referenceSlerp, rotationAngleDD, rotationVector,
  unitError, type Quat,
} from '../../reference/rotationReference';
import { jumpsAtKeys, keyOf, keyWalk } from './cases';

const squad = (keys: ReadonlyArray<ArrayLike<number>>) => createQuaternionSpline(keys, { method: 'squad' });

/** Squad's inner point from the formula: s_n = q_n exp(-(log(q_n^-1 q_{n+1}) + log(q_n^-1 q_{n-1})) / 4). */
function innerPointReference(spline: QuaternionSpline, n: number): Quat {
  const count = spline.segmentCount + 1;
  const q = keyOf(spline, n);
  if (n === 0 || n === count - 1) return Array.from(q) as unknown as Quat;
  // log = half the rotation vector; the exponent -(log + log)/4 is the rotation vector -(r1 + r2)/4
  const r1 = rotationVector(qmul(qconj(q), keyOf(spline, n + 1)));
  const r2 = rotationVector(qmul(qconj(q), keyOf(spline, n - 1)));
  const v = [0, 1, 2].map((i) => -(r1[i]! + r2[i]!) / 4);
  const angle = Math.hypot(...v);
  return angle === 0 ? (Array.from(q) as unknown as Quat) : qmul(q, axisAngle(v, angle));
}

/** gl-matrix's sqlerp in doubles: its own three quat.slerp calls with Float64Array temporaries. */
function sqlerp64(a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>, d: ArrayLike<number>, t: number): Float64Array {
  const t1 = new Float64Array(4), t2 = new Float64Array(4), o = new Float64Array(4);
  quat.slerp(t1, a as quat, d as quat, t);
  quat.slerp(t2, b as quat, c as quat, t);
  return quat.slerp(o, t1, t2, 2 * t * (1 - t)) as Float64Array;
}

/** The exact squad on given inner points (exact slerps, ends as given). */
function squadReference(a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>, d: ArrayLike<number>, t: number): Quat {
  const along = quatToNumbers(referenceSlerp(a, d, t)), inner = quatToNumbers(referenceSlerp(b, c, t));
  return quatToNumbers(referenceSlerp(along, inner, 2 * t * (1 - t)));
}

/** Moderate keys (0.2 to 1.2 rad apart), where no slerp of sqlerp's has to choose a sign: both constructions apply. */
const moderate = keyWalk({ minLength: 3, maxLength: 7, minStep: 0.2, maxStep: 1.2 });

// widely spaced keys: 90 degrees about x, 170 about y, 90 about x (each in the turned frame)
const x90 = axisAngle([1, 0, 0], Math.PI / 2), y170 = axisAngle([0, 1, 0], (170 * Math.PI) / 180);
const wide: Quat[] = [[0, 0, 0, 1], x90, qmul(x90, y170), qmul(qmul(x90, y170), x90)];

describe('rotation/squad', () => {
  describe('Squad.innerPoint', () => {
    it('is q_n exp(-(log(q_n^-1 q_{n+1}) + log(q_n^-1 q_{n-1})) / 4), and q itself at the ends (property)', () => {
      fc.assert(fc.property(keyWalk({ minLength: 2, maxLength: 7 }), (keys) => {
        const spline = squad(keys);
        const construction = new Squad(spline.keys);
        for (let n = 0; n <= spline.segmentCount; n++) {
          expect(rotationAngleDD(construction.innerPoint(n), innerPointReference(spline, n))).toBeLessThan(4e-15);
        }
      }), seeded());
    });

    it('is the key itself where the keys on either side are symmetric about it (rot_z(-1), rot_z(0), rot_z(1))', () => {
      // log(q^-1 q_{n+1}) = -log(q^-1 q_{n-1}): the exponent is 0
      const construction = new Squad(squad([axisAngle([0, 0, 1], -1), [0, 0, 0, 1], axisAngle([0, 0, 1], 1)]).keys);
      expect(maxDifference(construction.innerPoint(1), [0, 0, 0, 1])).toBeLessThan(1e-16);
    });
  });

  describe('createQuaternionSpline({ method: "squad" })', () => {
    it('is slerp(slerp(q_n, q_{n+1}, v), slerp(s_n, s_{n+1}, v), 2v(1 - v)): the exact construction to 2e-15 rad (property)', () => {
      fc.assert(fc.property(moderate, parameter, (keys, u) => {
        const spline = squad(keys);
        const construction = new Squad(spline.keys);
        const n = spline.segmentCount, i = Math.min(n - 1, Math.floor(u * n)), v = u * n - i;
        const expected = squadReference(keyOf(spline, i), construction.innerPoint(i), construction.innerPoint(i + 1), keyOf(spline, i + 1), v);
        expect(rotationAngleDD(spline.at(u), expected)).toBeLessThan(2e-15);
      }), seeded());
    });

    it('agrees with gl-matrix\'s quat.sqlerp on the same inner points, for moderate keys (property)', () => {
      fc.assert(fc.property(moderate, fc.integer({ min: 1, max: 39 }), (keys, k) => {
        const spline = squad(keys);
        const construction = new Squad(spline.keys);
        for (let i = 0; i < spline.segmentCount; i++) {
          const a = keyOf(spline, i), b = construction.innerPoint(i), c = construction.innerPoint(i + 1), d = keyOf(spline, i + 1);
          // where both apply: sqlerp's slerps need no sign flip
          fc.pre(qdot(b, c) > 0 && qdot(a, d) > 0);
          const v = k / 40;
          const ours = spline.at((i + v) / spline.segmentCount);
          // gl-matrix's slerp takes acos and falls back to lerp below 1.4e-3 rad: ~1e-10 rad
          expect(rotationAngleDD(ours, sqlerp64(a, b, c, d, v))).toBeLessThan(1e-9);
          // quat.sqlerp itself keeps its temporaries in Float32Arrays (glMatrix.ARRAY_TYPE): ~6e-8 rad
          const gl = new Float64Array(4);
          quat.sqlerp(gl, a, b, c, d, v);
          expect(rotationAngleDD(ours, gl)).toBeLessThan(5e-7);
        }
      }), seeded(100)); // every segment of each run
    });

    it('passes through every key exactly and stays unit length (property)', () => {
      fc.assert(fc.property(keyWalk({ minLength: 2, maxLength: 16 }), parameter, (keys, u) => {
        const spline = squad(keys);
        const n = keys.length - 1;
        for (let i = 0; i <= n; i++) expect(maxDifference(spline.at(i / n), keyOf(spline, i))).toBe(0);
        expect(unitError(spline.at(u))).toBeLessThan(3e-15);
      }), seeded());
    });

    it('has continuous angular velocity at the keys (one-sided vectors agree to h^2, h = 1e-3), unlike slerp (property)', () => {
      fc.assert(fc.property(keyWalk({ minLength: 3, maxLength: 8 }), (keys) => {
        const jumps = jumpsAtKeys(squad(keys), 1e-3);
        expect(jumps.velocity).toBeLessThan(1e-6);
        expect(jumps.speed).toBeLessThan(1e-6);
      }), seeded());
    });

    describe('widely spaced keys (90 deg about x, 170 about y, 90 about x)', () => {
      const spline = squad(wide);
      const construction = new Squad(spline.keys);
      const [a, b, c, d] = [keyOf(spline, 1), construction.innerPoint(1), construction.innerPoint(2), keyOf(spline, 2)];

      it('put the inner points of the middle segment on opposite sides of the 4D sphere', () => {
        // sqlerp's inner slerp(s_1, s_2) then takes -s_2, the shorter way, and its outer slerp
        // must change sides somewhere inside the segment
        expect(qdot(b, c)).toBeLessThan(-0.5);
      });

      it('stay continuous over the middle segment, where sqlerp jumps: no step of 2000 turns more than 3 times the mean step', () => {
        const steps = 2000;
        let ours = 0, total = 0, theirs = 0;
        let previous = spline.at(1 / 3), previousGl = sqlerp64(a, b, c, d, 0);
        for (let k = 1; k <= steps; k++) {
          const v = k / steps;
          const q = spline.at((1 + v) / 3), g = sqlerp64(a, b, c, d, v);
          const step = angleBetween(previous, q);
          ours = Math.max(ours, step);
          total += step;
          theirs = Math.max(theirs, angleBetween(previousGl, g));
          previous = q;
          previousGl = g;
        }
        // the segment turns ~3 rad: a mean step of ~1.5e-3 rad
        expect(ours).toBeLessThan((3 * total) / steps);
        expect(theirs).toBeGreaterThan(1); // measured 3.1 rad in one step
      });

      it('still meet the keys exactly and keep the angular velocity continuous', () => {
        for (let i = 0; i <= 3; i++) expect(maxDifference(spline.at(i / 3), keyOf(spline, i))).toBe(0);
        expect(jumpsAtKeys(spline, 1e-3).velocity).toBeLessThan(1e-6);
      });
    });
  });
});
