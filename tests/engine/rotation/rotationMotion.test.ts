import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createKeyedRotation, createQuaternionSpline, createRotationMotion, easeLinear, easeSine, parameterizeByAngle,
  type Ease, type QuaternionSpline,
} from '../../../src/engine/index';
import { maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { axisAngle, qmul, turnedAngle, type Quat } from '../../reference/rotationReference';
import { keyOf } from './cases';

const keyBreaks = (spline: QuaternionSpline) => Array.from({ length: spline.segmentCount + 1 }, (_, i) => i / spline.segmentCount);
const turned = (spline: QuaternionSpline, u0: number, u1: number) => turnedAngle((u) => spline.at(u), u0, u1, { pieces: 64, breaks: keyBreaks(spline) });

// keys about changing axes, unevenly far apart (0.4 to 2 rad)
const keys: Quat[] = [[0, 0, 0, 1], axisAngle([1, 0, 0], 2)];
keys.push(qmul(keys[1]!, axisAngle([0, 1, 0], 0.4)), qmul(qmul(keys[1]!, axisAngle([0, 1, 0], 0.4)), axisAngle([0, 0, 1], 1.3)));

describe('rotation/rotationMotion', () => {
  describe('createRotationMotion', () => {
    describe.each(['lerp', 'bezier', 'c2'] as const)('%s', (method) => {
      const spline = createQuaternionSpline(keys, { method });

      it('turns at constant angular speed under easeLinear: 20 equal time steps turn equal angles', () => {
        const motion = createRotationMotion(spline, easeLinear(), { durationSec: 4 });
        const step = motion.totalAngle / 20;
        let previous = 0, worst = 0;
        for (let i = 1; i <= 20; i++) {
          const u = motion.parameterAt((4 * i) / 20);
          worst = Math.max(worst, Math.abs(turned(spline, previous, u) - step) / step);
          previous = u;
        }
        // the angle table's tolerance, 1e-10 of the total, is 2e-9 of a step
        expect(worst).toBeLessThan(4e-9);
      });

      it('the curve alone does not: equal u steps turn unequal angles (so the test above can fail)', () => {
        const angles = Array.from({ length: 12 }, (_, i) => turned(spline, i / 12, (i + 1) / 12));
        expect(Math.max(...angles) / Math.min(...angles)).toBeGreaterThan(1.5);
      });
    });

    it('follows an ease in angle: by time t it has turned easeSine(t / duration) of the total (property)', () => {
      const spline = createQuaternionSpline(keys, { method: 'bezier' });
      const ease = easeSine();
      const motion = createRotationMotion(spline, ease, { durationSec: 2 });
      fc.assert(fc.property(fc.double({ min: 0, max: 2, noNaN: true }), (timeSec) => {
        const u = motion.parameterAt(timeSec);
        expect(Math.abs(turned(spline, 0, u) - ease(timeSec / 2) * motion.totalAngle)).toBeLessThan(1e-9 * motion.totalAngle);
        expect(maxDifference(motion.orientationAt(timeSec), spline.at(u))).toBe(0);
      }), seeded(50)); // each sample measures the angle by subdivision
    });

    it('starts at the first key, ends at the last, lasts 1 s by default, and reuses a given angle table', () => {
      const spline = createQuaternionSpline(keys, { method: 'squad' });
      const byAngle = parameterizeByAngle(spline);
      const motion = createRotationMotion(spline, easeLinear(), { byAngle });
      expect(motion.durationSec).toBe(1);
      expect(motion.totalAngle).toBe(byAngle.totalAngle);
      expect(maxDifference(motion.orientationAt(0), keyOf(spline, 0))).toBe(0);
      expect(maxDifference(motion.orientationAt(1), keyOf(spline, 3))).toBe(0);
      const out = new Float64Array(4);
      expect(motion.orientationAt(0.4, out)).toBe(out);
      expect(motion.parameterAt(0.4)).toBe(byAngle.parameterAt(0.4 * byAngle.totalAngle));
    });

    describe('bad input', () => {
      const spline = createQuaternionSpline(keys, { method: 'slerp' });
      it('refuses an ease that is not a function', () => {
        expectInvalidInput(() => createRotationMotion(spline, 0.5 as unknown as Ease), 'ease');
      });

      it('refuses a duration that is not a positive finite number', () => {
        for (const durationSec of [0, -1, NaN, Infinity]) expectInvalidInput(() => createRotationMotion(spline, easeLinear(), { durationSec }), 'durationSec');
      });

      it('refuses times outside [0, durationSec] and NaN', () => {
        const motion = createRotationMotion(spline, easeLinear(), { durationSec: 3 });
        for (const t of [-1e-9, 3 + 1e-9, NaN]) {
          expectInvalidInput(() => motion.parameterAt(t), 'timeSec');
          expectInvalidInput(() => motion.orientationAt(t), 'timeSec');
        }
      });

      it('takes a time an ulp past either end as that end (duration * i / n rounding)', () => {
        const motion = createRotationMotion(spline, easeLinear(), { durationSec: 1.6 });
        expect((1.6 * 48) / 48).toBeGreaterThan(1.6);
        expect(motion.parameterAt((1.6 * 48) / 48)).toBe(motion.parameterAt(1.6));
        const keyed = createKeyedRotation(spline, [0.5, 1.25, 3, 3.1]);
        expect(keyed.parameterAt(3.1 * (1 + 2 ** -52))).toBe(keyed.parameterAt(3.1));
        expect(keyed.parameterAt(0.5 * (1 - 2 ** -52))).toBe(keyed.parameterAt(0.5));
      });

      it('refuses an ease that leaves [0, 1]', () => {
        const motion = createRotationMotion(spline, (t) => 1.5 * t, { durationSec: 1 });
        expect(() => motion.parameterAt(0.5)).not.toThrow(); // 0.75: inside
        expectInvalidInput(() => motion.parameterAt(0.9), 'ease'); // 1.35
        expectInvalidInput(() => createRotationMotion(spline, () => NaN).parameterAt(0.5), 'ease');
      });
    });
  });

  describe('createKeyedRotation', () => {
    const times = [0.5, 1.25, 3, 3.1];

    it('reaches each key exactly at its time, for every method', () => {
      for (const method of ['lerp', 'slerp', 'bezier', 'squad', 'c2'] as const) {
        const spline = createQuaternionSpline(keys, { method });
        const keyed = createKeyedRotation(spline, times);
        times.forEach((t, i) => {
          expect(keyed.parameterAt(t)).toBe(i / 3);
          expect(maxDifference(keyed.orientationAt(t), spline.at(i / 3))).toBe(0);
        });
        expect(keyed.durationSec).toBeCloseTo(2.6, 15); // 3.1 - 0.5
      }
    });

    it('advances u linearly in time between keys, each segment at the curve\'s own pace', () => {
      const keyed = createKeyedRotation(createQuaternionSpline(keys, { method: 'bezier' }), times);
      // a quarter of the way from 1.25 s to 3 s is 1.6875 s: u = (1 + 1/4) / 3
      expect(Math.abs(keyed.parameterAt(1.6875) - 1.25 / 3)).toBeLessThan(1e-15);
      // back and forth in time gives the same answers (the segment hint is only a hint)
      for (const t of [3.05, 0.6, 2.9, 0.5, 3.1, 1.3]) {
        const i = t < 1.25 ? 0 : t < 3 ? 1 : 2;
        expect(Math.abs(keyed.parameterAt(t) - (i + (t - times[i]!) / (times[i + 1]! - times[i]!)) / 3)).toBeLessThan(1e-15);
      }
    });

    describe('bad input', () => {
      const spline = createQuaternionSpline(keys, { method: 'slerp' });
      it('refuses a list of times that is not one per key', () => {
        expectInvalidInput(() => createKeyedRotation(spline, [0, 1, 2]), 'keyTimesSec');
        expectInvalidInput(() => createKeyedRotation(spline, [0, 1, 2, 3, 4]), 'keyTimesSec');
        expectInvalidInput(() => createKeyedRotation(spline, undefined as never), 'keyTimesSec');
      });

      it('refuses times that are not finite or not increasing, naming the first bad one', () => {
        expectInvalidInput(() => createKeyedRotation(spline, [0, NaN, 2, 3]), 'keyTimesSec[1]');
        expectInvalidInput(() => createKeyedRotation(spline, [0, 1, 2, Infinity]), 'keyTimesSec[3]');
        expectInvalidInput(() => createKeyedRotation(spline, [0, 1, 1, 3]), 'keyTimesSec[2]');
        expectInvalidInput(() => createKeyedRotation(spline, [0, 2, 1, 3]), 'keyTimesSec[2]');
      });

      it('refuses a time before the first key or after the last', () => {
        const keyed = createKeyedRotation(spline, times);
        for (const t of [0.5 - 1e-9, 3.1 + 1e-9, NaN]) {
          expectInvalidInput(() => keyed.parameterAt(t), 'timeSec');
          expectInvalidInput(() => keyed.orientationAt(t), 'timeSec');
        }
      });
    });
  });
});
