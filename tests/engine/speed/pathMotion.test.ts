import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  arcLength, createCurve, createPathMotion, easeConstantAcceleration, easeLinear, easeSine, parameterizeByArcLength,
  type Ease,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { nearCusp, referenceLength, tightLoop } from '../arclength/shapes';

describe('speed/pathMotion', () => {
  describe('createPathMotion', () => {
    it('is p = P(U(S(t))): curve.point(parameterAt(ease(t / duration) * length)) (property)', () => {
      const ease = easeConstantAcceleration(0.2, 0.7);
      const motion = createPathMotion(tightLoop.curve, ease, { durationSec: 2.5 });
      const p = parameterizeByArcLength(tightLoop.curve);
      fc.assert(fc.property(fc.double({ min: 0, max: 2.5, noNaN: true }), (timeSec) => {
        const distance = ease(timeSec / 2.5) * p.length;
        expect(motion.distanceAt(timeSec)).toBe(distance);
        expect(motion.parameterAt(timeSec)).toBe(p.parameterAt(distance));
        expect(Array.from(motion.positionAt(timeSec))).toEqual(Array.from(tightLoop.curve.point(p.parameterAt(distance))));
      }), { seed: 42, numRuns: 100 });
    });

    it('covers the distance the ease asks for, measured by the reference, to 1e-10 of the length (property)', () => {
      const ease = easeSine();
      for (const shape of [tightLoop, nearCusp]) {
        const motion = createPathMotion(shape.curve, ease, { durationSec: 3 });
        fc.assert(fc.property(fc.double({ min: 0, max: 3, noNaN: true }), (timeSec) => {
          const travelled = referenceLength(shape, 0, motion.parameterAt(timeSec));
          expect(Math.abs(travelled - ease(timeSec / 3) * shape.length) / shape.length).toBeLessThan(1e-10);
        }), { seed: 42, numRuns: 100 });
      }
      // a quarter of the way through the time, easeSine has covered (1 - sqrt(2)/2) / 2 of the path
      const motion = createPathMotion(tightLoop.curve, ease, { durationSec: 3 });
      const quarter = referenceLength(tightLoop, 0, motion.parameterAt(0.75));
      expect(Math.abs(quarter / tightLoop.length - (1 - Math.SQRT1_2) / 2)).toBeLessThan(1e-10);
    });

    it('moves equal arc lengths in equal times under easeLinear', () => {
      for (const shape of [tightLoop, nearCusp]) {
        const motion = createPathMotion(shape.curve, easeLinear(), { durationSec: 4 });
        const n = 100, step = shape.length / n;
        let previous = 0, worst = 0;
        for (let i = 1; i <= n; i++) {
          const u = motion.parameterAt((4 * i) / n);
          worst = Math.max(worst, Math.abs(referenceLength(shape, previous, u) - step) / step);
          previous = u;
        }
        expect(worst, shape.name).toBeLessThan(1e-9);
      }
    });

    it('starts at P(0), ends at P(1), has the curve\'s length and a default duration of 1 s', () => {
      const motion = createPathMotion(tightLoop.curve, easeSine());
      expect(motion.durationSec).toBe(1);
      expect(motion.length).toBe(arcLength(tightLoop.curve));
      expect(motion.parameterization.length).toBe(motion.length);
      expect(Array.from(motion.positionAt(0))).toEqual(Array.from(tightLoop.curve.point(0)));
      expect(Array.from(motion.positionAt(1))).toEqual(Array.from(tightLoop.curve.point(1)));
    });

    it('writes into `out` and returns it', () => {
      const motion = createPathMotion(tightLoop.curve, easeSine(), { durationSec: 2 });
      const out = new Float64Array(3);
      expect(motion.positionAt(0.7, out)).toBe(out);
      expect(Array.from(out)).toEqual(Array.from(motion.positionAt(0.7)));
    });

    it('passes its arcLength options on', () => {
      const polyline = createCurve({ kind: 'polyline', points: [[0, 0, 0], [3, 4, 0], [3, 4, 12]] });
      const motion = createPathMotion(polyline, easeLinear(), { arcLength: { method: 'analytic' } });
      expect(motion.parameterization.method).toBe('analytic');
      expect(motion.length).toBe(17); // 5 + 12
      // halfway in time is 8.5 along: 3.5 up the second piece
      const p = motion.positionAt(0.5);
      expect(Math.hypot(p[0]! - 3, p[1]! - 4, p[2]! - 3.5)).toBeLessThan(1e-14);
      expectInvalidInput(() => createPathMotion(tightLoop.curve, easeLinear(), { arcLength: { method: 'analytic' } }), 'method');
    });

    it('refuses a duration that is not a positive finite number', () => {
      for (const durationSec of [0, -1, Number.NaN, Number.POSITIVE_INFINITY]) {
        expectInvalidInput(() => createPathMotion(tightLoop.curve, easeLinear(), { durationSec }), 'durationSec');
      }
    });

    it('refuses a time outside [0, duration]', () => {
      const motion = createPathMotion(tightLoop.curve, easeLinear(), { durationSec: 2 });
      for (const timeSec of [-0.001, 2.001, Number.NaN, Number.NEGATIVE_INFINITY]) {
        expectInvalidInput(() => motion.positionAt(timeSec), 'timeSec');
        expectInvalidInput(() => motion.distanceAt(timeSec), 'timeSec');
        expectInvalidInput(() => motion.parameterAt(timeSec), 'timeSec');
      }
    });

    it('takes a time an ulp past the end, as duration * i / n can land, as the end itself', () => {
      // 1.6 * 48 / 48 = 1.6000000000000003 in doubles: the last of 48 equal steps over 1.6 s
      const motion = createPathMotion(tightLoop.curve, easeLinear(), { durationSec: 1.6 });
      const last = (1.6 * 48) / 48;
      expect(last).toBeGreaterThan(1.6);
      expect(motion.distanceAt(last)).toBe(motion.length);
      expect(Array.from(motion.positionAt(last))).toEqual(Array.from(motion.positionAt(1.6)));
      expect(motion.parameterAt(-1e-16)).toBe(0);
      // and still refuses what is past the end by more than rounding
      expectInvalidInput(() => motion.distanceAt(1.6 * (1 + 1e-9)), 'timeSec');
    });

    it('refuses an ease that is not a function, and one that leaves [0, 1]', () => {
      expectInvalidInput(() => createPathMotion(tightLoop.curve, 0.5 as unknown as Ease), 'ease');
      expectInvalidInput(() => createPathMotion(tightLoop.curve, undefined as unknown as Ease), 'ease');
      const overshoot = createPathMotion(tightLoop.curve, (t) => 1.2 * t);
      expect(overshoot.distanceAt(0.5)).toBe(0.6 * overshoot.length); // fine while inside [0, 1]
      expectInvalidInput(() => overshoot.positionAt(1), 'ease');
      expectInvalidInput(() => createPathMotion(tightLoop.curve, (t) => t - 0.1).positionAt(0), 'ease');
      expectInvalidInput(() => createPathMotion(tightLoop.curve, () => Number.NaN).distanceAt(0.3), 'ease');
    });

    it('accepts an ease that misses [0, 1] only by rounding, and keeps the position on the curve', () => {
      const motion = createPathMotion(tightLoop.curve, (t) => t * (1 + 1e-14));
      expect(motion.distanceAt(1)).toBe(motion.length);
      expect(motion.parameterAt(1)).toBe(1);
    });

    it('refuses a curve of zero length', () => {
      const dot = createCurve({ kind: 'polyline', points: [[1, 1, 1], [1, 1, 1]] });
      expectInvalidInput(() => createPathMotion(dot, easeLinear()), 'curve');
    });
  });
});
