import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { velocityTimeCurve } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { integrate } from '../../reference/numeric';
import { VELOCITY_PAIRS } from './easeCases';

/** Random (t, v) pairs going forward in time with speeds >= 0, not all zero. */
const speedPairs = fc.array(
  fc.tuple(fc.double({ min: 0.05, max: 5, noNaN: true }), fc.oneof(fc.constant(0), fc.double({ min: 0.01, max: 20, noNaN: true }))),
  { minLength: 2, maxLength: 8 },
).filter((keys) => keys.some(([, v]) => v > 0)).map((keys) => {
  let t = 10;
  return keys.map(([dt, v]) => [(t += dt), v] as [number, number]);
});

describe('speed/velocityTime', () => {
  describe('velocityTimeCurve', () => {
    it('integrates to exactly 1 at t = 1 (and 0 at t = 0)', () => {
      const e = velocityTimeCurve(VELOCITY_PAIRS);
      expect(e(0)).toBe(0);
      expect(e(1)).toBe(1);
    });

    it('has the closed form of a triangle of speed: (0, 0), (1/2, 1), (1, 0)', () => {
      // the monotone cubic on [0, 1/2] has end slopes 4 and 0: v = 2x - x^2 with x = 2t,
      // area 2 * (1/2) * integral_0^1 (2x - x^2) dx = 2/3, so the ease is v / (2/3)
      const e = velocityTimeCurve([[0, 0], [0.5, 1], [1, 0]]);
      expect(Math.abs(e.velocity(0.5) - 1.5)).toBeLessThan(1e-15); // 1 / (2/3)
      expect(Math.abs(e.velocity(0.25) - 1.125)).toBeLessThan(1e-15); // (1 - 1/4) * 3/2
      // e(1/4) = (1/2) integral_0^(1/2) (2x - x^2) dx / (2/3) = (1/2)(1/4 - 1/24)(3/2) = 5/32
      expect(Math.abs(e(0.25) - 5 / 32)).toBeLessThan(1e-15);
      expect(Math.abs(e(0.5) - 0.5)).toBeLessThan(1e-15);
    });

    it('is s = t for a constant speed, whatever its units', () => {
      for (const pairs of [[[0, 3], [1, 3]], [[5, 0.2], [6, 0.2], [9, 0.2]]] as [number, number][][]) {
        const e = velocityTimeCurve(pairs);
        for (const t of [0, 0.3, 0.5, 1]) {
          expect(Math.abs(e(t) - t)).toBeLessThan(1e-15);
          expect(Math.abs(e.velocity(t) - 1)).toBeLessThan(1e-15);
        }
      }
    });

    it('scales a ramp of speed 1 -> 3 by its area 2: velocity (1 + 2t) / 2, distance (t + t^2) / 2', () => {
      const e = velocityTimeCurve([[0, 1], [1, 3]]);
      for (const t of [0, 0.25, 0.5, 0.8, 1]) {
        expect(Math.abs(e.velocity(t) - (1 + 2 * t) / 2)).toBeLessThan(1e-15);
        expect(Math.abs(e(t) - (t + t * t) / 2)).toBeLessThan(1e-15);
      }
    });

    it('follows the drawn shape scaled by its area: velocity / v is one constant at every pair (property)', () => {
      fc.assert(fc.property(speedPairs, (pairs) => {
        const e = velocityTimeCurve(pairs);
        const t0 = pairs[0]![0], span = pairs[pairs.length - 1]![0] - t0;
        const knots = pairs.map(([t, v]) => [(t - t0) / span, v] as const);
        // one scale for every pair (with the next test's integral of 1, it is 1 / the drawn area)
        const [tMax, vMax] = knots.reduce((a, b) => (b[1] > a[1] ? b : a));
        const scale = e.velocity(tMax) / vMax;
        expect(scale).toBeGreaterThan(0);
        for (const [t, v] of knots) expect(Math.abs(e.velocity(t) - v * scale)).toBeLessThan(1e-12 * (1 + v * scale));
        // and between pairs the speed stays within its ends' range (shape preserving)
        for (let k = 0; k + 1 < knots.length; k++) {
          const [ta, va] = knots[k]!, [tb, vb] = knots[k + 1]!;
          for (let j = 1; j < 8; j++) {
            const v = e.velocity(ta + ((tb - ta) * j) / 8);
            expect(v).toBeGreaterThanOrEqual(Math.min(va, vb) * scale * (1 - 1e-12));
            expect(v).toBeLessThanOrEqual(Math.max(va, vb) * scale * (1 + 1e-12));
          }
        }
        expect(e(1)).toBe(1);
      }), { seed: 42, numRuns: 100 });
    });

    it('scales the speed so the drawn area is covered: its velocity integrates to 1 (property)', () => {
      fc.assert(fc.property(speedPairs, (pairs) => {
        const e = velocityTimeCurve(pairs);
        const t0 = pairs[0]![0], span = pairs[pairs.length - 1]![0] - t0;
        const knots = pairs.map(([t]) => (t - t0) / span);
        expect(Math.abs(integrate(e.velocity, 0, 1, knots) - 1)).toBeLessThan(1e-12);
        expect(Math.abs(integrate(e.velocity, 0, 0.4, knots) - e(0.4))).toBeLessThan(1e-12);
      }), { seed: 42, numRuns: 100 });
    });

    it("refuses a negative speed, naming the pair: 'pairs[1].v'", () => {
      expectInvalidInput(() => velocityTimeCurve([[0, 1], [1, -0.5], [2, 1]]), 'pairs[1].v');
    });

    it('refuses a speed that is zero everywhere', () => {
      expectInvalidInput(() => velocityTimeCurve([[0, 0], [1, 0], [2, 0]]), 'pairs');
    });

    it('refuses time that goes back, numbers that are not finite, and fewer than two pairs', () => {
      expectInvalidInput(() => velocityTimeCurve([[0, 1], [2, 1], [1, 1]]), 'pairs[2].t');
      expectInvalidInput(() => velocityTimeCurve([[0, Number.NaN], [1, 1]]), 'pairs[0].v');
      expectInvalidInput(() => velocityTimeCurve([[0, 1], [Number.POSITIVE_INFINITY, 1]]), 'pairs[1].t');
      expectInvalidInput(() => velocityTimeCurve([[0, 1]]), 'pairs');
    });
  });
});
