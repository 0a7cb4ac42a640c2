import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createQuaternionSpline, parameterizeByAngle, QUATERNION_METHODS, type QuaternionMethod, type QuaternionSpline,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { parameter, seeded } from '../../helpers/seeded';
import { axisAngle, qmul, rotationAngleDD, turnedAngle, type Quat } from '../../reference/rotationReference';
import { keyOf, keyWalk } from './cases';

const rz = (angle: number) => axisAngle([0, 0, 1], angle);

/** The keys' u values, where a curve may be only C0 or C1: the reference's piece ends. */
const keyBreaks = (spline: QuaternionSpline) => Array.from({ length: spline.segmentCount + 1 }, (_, i) => i / spline.segmentCount);

/** The true angle turned between u0 and u1, by fine subdivision (never a single chord). */
const turned = (spline: QuaternionSpline, u0: number, u1: number) => turnedAngle((u) => spline.at(u), u0, u1, { pieces: 64, breaks: keyBreaks(spline) });

// keys that turn about changing axes, 0.6 to 1.6 rad apart
const bent: Quat[] = [[0, 0, 0, 1], axisAngle([1, 0, 0], 1.2)];
bent.push(qmul(bent[1]!, axisAngle([0, 1, 0], 1.6)), qmul(qmul(bent[1]!, axisAngle([0, 1, 0], 1.6)), axisAngle([1, 0, 1], 0.6)));

describe('rotation/angularParameterization', () => {
  describe('parameterizeByAngle', () => {
    describe.each(QUATERNION_METHODS.map((method) => ({ method })))('$method', ({ method }: { method: QuaternionMethod }) => {
      const spline = createQuaternionSpline(bent, { method });
      const byAngle = parameterizeByAngle(spline);

      it('measures the angle the curve turns through: totalAngle and angleAt against fine subdivision, to 1e-10 relative', () => {
        const total = turned(spline, 0, 1);
        expect(Math.abs(byAngle.totalAngle - total) / total).toBeLessThan(1e-10);
        for (const u of [0.1, 0.37, 0.5, 0.81]) expect(Math.abs(byAngle.angleAt(u) - turned(spline, 0, u)) / total).toBeLessThan(1e-10);
      });

      it('gives u values 1/24 of the total angle apart that turn by equal angles (each step measured by subdivision)', () => {
        const steps = 24, step = byAngle.totalAngle / steps;
        let previous = 0, worst = 0;
        for (let i = 1; i <= steps; i++) {
          const u = byAngle.parameterAt(i * step);
          worst = Math.max(worst, Math.abs(turned(spline, previous, u) - step) / step);
          previous = u;
        }
        // default tolerance 1e-10 of the total: 2.4e-9 of one step; measured ~1e-9
        expect(worst).toBeLessThan(5e-9);
        // the last step ends at u = 1 (24 (total / 24) may round below total)
        expect(Math.abs(previous - 1)).toBeLessThan(1e-12);
      });

      it('angleAt and parameterAt invert each other (property)', () => {
        fc.assert(fc.property(parameter, (t) => {
          const angle = t * byAngle.totalAngle;
          // parameterAt stops its secant steps within 1e-10 of the total
          expect(Math.abs(byAngle.angleAt(byAngle.parameterAt(angle)) - angle)).toBeLessThan(2e-10 * byAngle.totalAngle);
          const u = t;
          expect(Math.abs(byAngle.parameterAt(byAngle.angleAt(u)) - u)).toBeLessThan(1e-9);
        }), seeded());
      });

      it('runs from 0 at u = 0 to totalAngle at u = 1, never backwards', () => {
        expect(byAngle.angleAt(0)).toBe(0);
        expect(Math.abs(byAngle.angleAt(1) - byAngle.totalAngle)).toBeLessThan(1e-15 * byAngle.totalAngle);
        expect(byAngle.parameterAt(0)).toBe(0);
        expect(byAngle.parameterAt(byAngle.totalAngle)).toBe(1);
        let previous = 0;
        for (let k = 1; k <= 200; k++) {
          const a = byAngle.angleAt(k / 200);
          expect(a).toBeGreaterThanOrEqual(previous);
          previous = a;
        }
      });
    });

    it('for slerp, totalAngle is the sum of the key-to-key rotation angles (property)', () => {
      fc.assert(fc.property(keyWalk({ minLength: 2, maxLength: 8, minStep: 0.05, maxStep: 3 }), (keys) => {
        const spline = createQuaternionSpline(keys, { method: 'slerp' });
        let sum = 0;
        for (let i = 1; i < keys.length; i++) sum += rotationAngleDD(keyOf(spline, i - 1), keyOf(spline, i));
        expect(Math.abs(parameterizeByAngle(spline).totalAngle - sum) / sum).toBeLessThan(1e-13);
      }), seeded(50)); // each builds an adaptive table
    });

    it('for slerp through rot_z(0), rot_z(pi/2), rot_z(2pi/3): total 2pi/3, the first key at pi/2', () => {
      // pi/2 + (2pi/3 - pi/2) = 2pi/3; constant speed in each segment, so angleAt(1/4) = pi/4
      // and angleAt(3/4) = pi/2 + pi/12 = 7pi/12
      const p = parameterizeByAngle(createQuaternionSpline([rz(0), rz(Math.PI / 2), rz((2 * Math.PI) / 3)], { method: 'slerp' }));
      expect(Math.abs(p.totalAngle - (2 * Math.PI) / 3)).toBeLessThan(1e-14);
      expect(Math.abs(p.parameterAt(Math.PI / 2) - 0.5)).toBeLessThan(1e-12);
      expect(Math.abs(p.angleAt(0.25) - Math.PI / 4)).toBeLessThan(1e-14);
      expect(Math.abs(p.angleAt(0.75) - (7 * Math.PI) / 12)).toBeLessThan(1e-14);
    });

    it('evens out lerp: equal u steps turn unevenly (2 atan(1/3), then more), equal angle steps turn pi/4 each', () => {
      // from the identity to 180 degrees about z: nlerp turns 2 atan(1/3) = 0.6435 in its first quarter, pi/4 = 0.7854 evenly
      const spline = createQuaternionSpline([[0, 0, 0, 1], [0, 0, 1, 0]], { method: 'lerp' });
      const p = parameterizeByAngle(spline);
      expect(Math.abs(p.totalAngle - Math.PI)).toBeLessThan(1e-13);
      expect(Math.abs(turned(spline, 0, 0.25) - 2 * Math.atan(1 / 3))).toBeLessThan(1e-12);
      // nlerp(u) is rot_z(2 atan(u / (1 - u))): the angle pi/4 is reached at u = tan(pi/8) / (1 + tan(pi/8)) = 0.2929
      const u = p.parameterAt(Math.PI / 4);
      expect(Math.abs(u - Math.tan(Math.PI / 8) / (1 + Math.tan(Math.PI / 8)))).toBeLessThan(1e-10);
      for (let i = 1; i <= 4; i++) {
        expect(Math.abs(turned(spline, p.parameterAt(((i - 1) * Math.PI) / 4), p.parameterAt((i * Math.PI) / 4)) - Math.PI / 4)).toBeLessThan(1e-9);
      }
    });

    it('takes a tolerance: 1e-13 gives steps equal to 1e-11 of a step', () => {
      const spline = createQuaternionSpline(bent, { method: 'bezier' });
      const p = parameterizeByAngle(spline, { tolerance: 1e-13 });
      const step = p.totalAngle / 8;
      let previous = 0, worst = 0;
      for (let i = 1; i <= 8; i++) {
        const u = p.parameterAt(i * step);
        worst = Math.max(worst, Math.abs(turnedAngle((x) => spline.at(x), previous, u, { pieces: 64, breaks: keyBreaks(spline) }) - step) / step);
        previous = u;
      }
      expect(worst).toBeLessThan(1e-11);
    });

    describe('bad input', () => {
      const spline = createQuaternionSpline(bent, { method: 'bezier' });
      it('refuses a tolerance that is not in (0, 1)', () => {
        for (const tolerance of [0, -1e-10, 1, NaN, Infinity]) expectInvalidInput(() => parameterizeByAngle(spline, { tolerance }), 'tolerance');
      });

      it('refuses a curve that does not turn (every key the same rotation, either sign)', () => {
        const still = createQuaternionSpline([rz(0.3), rz(0.3), rz(0.3).map((x) => -x)], { method: 'bezier' });
        expectInvalidInput(() => parameterizeByAngle(still), 'keys');
      });

      it('refuses u outside [0, 1] and angles outside [0, totalAngle]', () => {
        const p = parameterizeByAngle(spline);
        for (const u of [-1e-9, 1 + 1e-9, NaN]) expectInvalidInput(() => p.angleAt(u), 'u');
        for (const angle of [-1e-6, p.totalAngle * (1 + 1e-9), NaN, Infinity]) expectInvalidInput(() => p.parameterAt(angle), 'angle');
      });
    });
  });
});
