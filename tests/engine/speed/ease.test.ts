import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  easeConstantAcceleration, easeCubic, easeInOut, easeLinear, easeReverse, easeSine, easeSinePiecewise, speedCurve,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { derivative } from '../../reference/numeric';

const PI = Math.PI;
const time = fc.double({ min: 0, max: 1, noNaN: true });
/** A join time: the ends and the middle exactly, or well inside (so that 1 - t2 is not all rounding). */
const knot = fc.oneof(fc.constantFrom(0, 0.5, 1), fc.double({ min: 0.001, max: 0.999, noNaN: true }));

describe('speed/ease', () => {
  describe('easeLinear', () => {
    it('is s = t with velocity 1', () => {
      const e = easeLinear();
      for (const t of [0, 0.1, 1 / 3, 0.5, 0.9, 1]) {
        expect(e(t)).toBe(t);
        expect(e.velocity(t)).toBe(1);
      }
    });
  });

  describe('easeSine', () => {
    const e = easeSine();

    it("is the chapter's (sin(t pi - pi/2) + 1) / 2", () => {
      // t = 1/4: (sin(-pi/4) + 1)/2 = (1 - sqrt(2)/2)/2 = 0.14644660940672624
      expect(Math.abs(e(0.25) - (1 - Math.SQRT1_2) / 2)).toBeLessThan(1e-16);
      expect(e(0.5)).toBe(0.5); // (sin 0 + 1)/2
      // t = 3/4: (sin(pi/4) + 1)/2 = (1 + sqrt(2)/2)/2
      expect(Math.abs(e(0.75) - (1 + Math.SQRT1_2) / 2)).toBeLessThan(1e-16);
    });

    it('has velocity (pi/2) sin(t pi): 0 at the ends, pi/2 in the middle', () => {
      expect(e.velocity(0)).toBe(0);
      expect(Math.abs(e.velocity(1))).toBeLessThan(1e-15); // (pi/2) sin(pi) = 1.9e-16
      expect(e.velocity(0.5)).toBe(PI / 2);
      // t = 1/6: (pi/2) sin(pi/6) = pi/4
      expect(Math.abs(e.velocity(1 / 6) - PI / 4)).toBeLessThan(1e-15);
    });

    it('is symmetric: e(t) + e(1 - t) = 1 (property)', () => {
      fc.assert(fc.property(time, (t) => {
        expect(Math.abs(e(t) + e(1 - t) - 1)).toBeLessThan(4e-16);
      }), { seed: 42, numRuns: 100 });
    });
  });

  describe('easeSinePiecewise', () => {
    /** The chapter's three pieces, written from the seed (with its "+ 1" in the first piece). */
    function seedFormula(k1: number, k2: number, t: number): number {
      const f = k1 / (PI / 2) + k2 - k1 + (1 - k2) * (2 / PI);
      if (t <= k1) return (k1 * (2 / PI) * (Math.sin((t * PI) / (2 * k1) - PI / 2) + 1)) / f;
      if (t <= k2) return (k1 / (PI / 2) + t - k1) / f;
      return (k1 / (PI / 2) + k2 - k1 + (1 - k2) * (2 / PI) * Math.sin((PI * (t - k2)) / (2 * (1 - k2)))) / f;
    }

    it("agrees with the chapter's formula, whose last piece it writes as 1 - (distance still to go)", () => {
      fc.assert(fc.property(knot, knot, time, (a, b, t) => {
        // the seed's form divides by k1 and 1 - k2 even where those pieces are empty
        const k1 = 1e-3 + 0.998 * Math.min(a, b), k2 = 1e-3 + 0.998 * Math.max(a, b);
        expect(Math.abs(easeSinePiecewise(k1, k2)(t) - seedFormula(k1, k2, t))).toBeLessThan(1e-14);
      }), { seed: 42, numRuns: 100 });
    });

    it('has the closed-form values of k1 = 1/4, k2 = 3/4', () => {
      const e = easeSinePiecewise(0.25, 0.75);
      // f = 2 k1/pi + k2 - k1 + 2 (1 - k2)/pi = 1/pi + 1/2
      const f = 1 / PI + 0.5;
      // t = 1/8: k1 (2/pi) (sin(pi/4 - pi/2) + 1) / f = (1 - sqrt(2)/2) / (2 + pi)
      expect(Math.abs(e(0.125) - (1 - Math.SQRT1_2) / (2 + PI))).toBeLessThan(1e-16);
      // t = k1: (2 k1 / pi) / f = 1 / (2 + pi)
      expect(Math.abs(e(0.25) - 1 / (2 + PI))).toBeLessThan(1e-16);
      // t = 1/2: (1/(2 pi) + 1/4) / f = 1/2, by symmetry
      expect(Math.abs(e(0.5) - 0.5)).toBeLessThan(1e-16);
      // cruising speed 1/f = 2 pi / (2 + pi) on [k1, k2]; t = 1/8: sin(pi/4) / f
      expect(Math.abs(e.velocity(0.6) - 1 / f)).toBeLessThan(1e-15);
      expect(Math.abs(e.velocity(0.125) - Math.SQRT1_2 / f)).toBeLessThan(1e-15);
    });

    it('cruises at constant speed 1/f between k1 and k2, with velocity continuous at both', () => {
      fc.assert(fc.property(time, time, (a, b) => {
        const k1 = Math.min(a, b) * 0.9 + 0.05, k2 = Math.max(a, b) * 0.9 + 0.05; // in [0.05, 0.95]
        const e = easeSinePiecewise(k1, k2);
        const f = (2 * k1) / PI + k2 - k1 + (2 * (1 - k2)) / PI;
        for (const t of [k1, (k1 + k2) / 2, k2]) expect(Math.abs(e.velocity(t) - 1 / f)).toBeLessThan(1e-14);
        // just outside the cruise, the sine pieces arrive at the same speed
        expect(Math.abs(e.velocity(k1 - 1e-9) - 1 / f)).toBeLessThan(1e-7);
        expect(Math.abs(e.velocity(k2 + 1e-9) - 1 / f)).toBeLessThan(1e-7);
        // and the distance is continuous there too
        expect(Math.abs(e(k1 - 1e-12) - e(k1))).toBeLessThan(1e-11);
        expect(Math.abs(e(k2 + 1e-12) - e(k2))).toBeLessThan(1e-11);
        expect(e(1)).toBe(1);
      }), { seed: 42, numRuns: 100 });
    });

    it('reduces to s = t for k1 = 0, k2 = 1, to sin(pi t / 2) for k1 = k2 = 0, and to 1 - cos(pi t / 2) for k1 = k2 = 1', () => {
      const linear = easeSinePiecewise(0, 1), out = easeSinePiecewise(0, 0), into = easeSinePiecewise(1, 1);
      for (const t of [0, 0.2, 0.5, 0.7, 1]) {
        expect(Math.abs(linear(t) - t)).toBeLessThan(1e-16);
        expect(Math.abs(out(t) - Math.sin((PI * t) / 2))).toBeLessThan(1e-15);
        expect(Math.abs(into(t) - (1 - Math.cos((PI * t) / 2)))).toBeLessThan(1e-15);
      }
    });

    it('refuses k1 and k2 outside [0, 1], not finite, or k2 < k1', () => {
      for (const bad of [-0.1, 1.1, Number.NaN, Number.POSITIVE_INFINITY]) {
        expectInvalidInput(() => easeSinePiecewise(bad, 0.8), 'k1');
        expectInvalidInput(() => easeSinePiecewise(0.2, bad), 'k2');
      }
      expectInvalidInput(() => easeSinePiecewise(0.6, 0.4), 'k2');
    });
  });

  describe('easeCubic', () => {
    const e = easeCubic();

    it('is -2t^3 + 3t^2 with velocity 6t(1 - t)', () => {
      expect(e(0.25)).toBe(0.15625); // -2/64 + 3/16 = 10/64
      expect(e(0.5)).toBe(0.5); // -1/4 + 3/4
      expect(e(0.75)).toBe(0.84375); // -54/64 + 27/16 = 54/64
      expect(e.velocity(0.25)).toBe(1.125); // 6 * 1/4 * 3/4
      expect(e.velocity(0.5)).toBe(1.5);
      expect(e.velocity(0)).toBe(0);
      expect(e.velocity(1)).toBe(0);
    });

    it('has no stretch of constant speed: its acceleration 6 - 12t vanishes only at t = 1/2', () => {
      for (const t of [0.1, 0.3, 0.45, 0.55, 0.8]) {
        expect(Math.abs(derivative(e.velocity, t) - (6 - 12 * t))).toBeLessThan(1e-10);
      }
    });
  });

  describe('easeConstantAcceleration', () => {
    it('has the closed-form values of t1 = 0.2, t2 = 0.6', () => {
      const e = easeConstantAcceleration(0.2, 0.6);
      const v0 = 10 / 7; // 2 / (t2 - t1 + 1) = 2 / 1.4
      const close = (a: number, b: number) => expect(Math.abs(a - b)).toBeLessThan(4.5e-16); // 2 ulp of 1
      close(e(0.1), 1 / 28); // v0 t^2 / (2 t1) = (10/7)(0.01)/(0.4)
      close(e(0.2), 1 / 7); // v0 t1 / 2
      close(e(0.4), 3 / 7); // v0 t1 / 2 + v0 (t - t1) = 1/7 + 2/7
      close(e(0.6), 5 / 7); // 1/7 + 4/7
      close(e(0.8), 13 / 14); // 1 - v0 (1 - t)^2 / (2 (1 - t2)) = 1 - (10/7)(0.04)/(0.8)
      close(e.velocity(0.1), 5 / 7); // v0 t / t1
      close(e.velocity(0.3), v0);
      close(e.velocity(0.8), 5 / 7); // v0 (1 - t) / (1 - t2)
    });

    it('has a velocity trapezoid of area 1: linear up to v0 at t1, constant to t2, linear down to 0 (property)', () => {
      fc.assert(fc.property(knot, knot, (a, b) => {
        const t1 = Math.min(a, b), t2 = Math.max(a, b);
        const e = easeConstantAcceleration(t1, t2);
        const v0 = 2 / (t2 - t1 + 1);
        // constant between t1 and t2
        for (const t of [t1, t1 + (t2 - t1) / 3, t2]) expect(Math.abs(e.velocity(t) - v0)).toBeLessThan(1e-15);
        // linear on each ramp: the midpoint speed is the mean of the ends, 0 at rest (the
        // rounding of (1 + t2) / 2 is amplified by 1 / (1 - t2) <= 1000)
        expect(e.velocity(0)).toBe(t1 > 0 ? 0 : v0);
        if (t1 > 0) expect(Math.abs(e.velocity(t1 / 2) - v0 / 2)).toBeLessThan(1e-15);
        if (t2 < 1) expect(Math.abs(e.velocity((1 + t2) / 2) - v0 / 2)).toBeLessThan(1e-12);
        // area of the trapezoid: v0 t1 / 2 + v0 (t2 - t1) + v0 (1 - t2) / 2 = v0 (t2 - t1 + 1) / 2 = 1
        const area = (e.velocity(t1) * t1) / 2 + v0 * (t2 - t1) + (e.velocity(t2) * (1 - t2)) / 2;
        expect(Math.abs(area - 1)).toBeLessThan(1e-15);
        // distance at the corners: the areas so far
        expect(Math.abs(e(t1) - (v0 * t1) / 2)).toBeLessThan(1e-15);
        expect(Math.abs(e(t2) - (1 - (v0 * (1 - t2)) / 2))).toBeLessThan(1e-15);
        expect(e(0)).toBe(0);
        expect(e(1)).toBe(1);
      }), { seed: 42, numRuns: 100 });
    });

    it('is s = t for t1 = 0, t2 = 1 and s = 2t^2 then 1 - 2(1-t)^2 for t1 = t2 = 1/2', () => {
      const linear = easeConstantAcceleration(0, 1), triangle = easeConstantAcceleration(0.5, 0.5);
      for (const t of [0, 0.25, 0.5, 0.8, 1]) {
        expect(Math.abs(linear(t) - t)).toBeLessThan(1e-16);
        expect(Math.abs(triangle(t) - (t <= 0.5 ? 2 * t * t : 1 - 2 * (1 - t) ** 2))).toBeLessThan(1e-16);
      }
      expect(triangle.velocity(0.5)).toBe(2); // the peak of a triangle of base 1 and area 1
    });

    it('refuses t1 and t2 outside [0, 1], not finite, or t2 < t1', () => {
      for (const bad of [-0.5, 1.5, Number.NaN, Number.NEGATIVE_INFINITY]) {
        expectInvalidInput(() => easeConstantAcceleration(bad, 0.8), 't1');
        expectInvalidInput(() => easeConstantAcceleration(0.2, bad), 't2');
      }
      expectInvalidInput(() => easeConstantAcceleration(0.7, 0.3), 't2');
    });
  });

  describe('easeReverse', () => {
    const eases = [easeCubic(), easeSine(), easeConstantAcceleration(0.1, 0.5), easeSinePiecewise(0.3, 0.9)];

    it('is 1 - e(1 - t) with velocity e\'(1 - t): an ease-in becomes an ease-out', () => {
      // accelerate to 1/2, then cruise: reversed, it cruises, then brakes from 1/2
      const e = easeConstantAcceleration(0.5, 1), r = easeReverse(e);
      expect(r(0.25)).toBe(1 - e(0.75));
      expect(r.velocity(0.25)).toBe(e.velocity(0.75));
      expect(r.velocity(0)).toBe(e.velocity(1)); // cruising speed 4/3 = 2 / 1.5
      expect(r.velocity(1)).toBe(0);
    });

    it('undoes itself: easeReverse(easeReverse(e)) = e, to rounding (property)', () => {
      fc.assert(fc.property(time, fc.integer({ min: 0, max: eases.length - 1 }), (t, i) => {
        const e = eases[i]!, twice = easeReverse(easeReverse(e));
        expect(Math.abs(twice(t) - e(t))).toBeLessThan(1e-15);
        expect(Math.abs(twice.velocity(t) - e.velocity(t))).toBeLessThan(1e-14);
      }), { seed: 42, numRuns: 100 });
    });

    it('leaves a symmetric ease alone', () => {
      fc.assert(fc.property(time, (t) => {
        expect(Math.abs(easeReverse(easeCubic())(t) - easeCubic()(t))).toBeLessThan(1e-15);
      }), { seed: 42, numRuns: 100 });
    });
  });

  describe('easeInOut', () => {
    const eases = [easeCubic(), easeSine(), easeConstantAcceleration(0.1, 0.5), easeReverse(easeSinePiecewise(0.3, 0.9))];

    it('runs the ease over the first half in time and distance, and its reverse over the second', () => {
      const e = easeConstantAcceleration(0.4, 1), io = easeInOut(e);
      expect(io(0.2)).toBe(e(0.4) / 2);
      expect(io(0.5)).toBe(0.5);
      expect(Math.abs(io(0.8) - (1 - e(0.4) / 2))).toBeLessThan(2.3e-16); // 2 - 2(0.8) rounds to 0.4 - 1 ulp
      expect(io.velocity(0.2)).toBe(e.velocity(0.4)); // d/dt e(2t)/2 = e'(2t)
      // easeInOut of s = t is s = t
      for (const t of [0, 0.3, 0.5, 0.9, 1]) expect(Math.abs(easeInOut(easeLinear())(t) - t)).toBeLessThan(1e-16);
    });

    it('is point-symmetric: easeInOut(e)(t) + easeInOut(e)(1 - t) = 1, with equal velocities (property)', () => {
      fc.assert(fc.property(time, fc.integer({ min: 0, max: eases.length - 1 }), (t, i) => {
        const io = easeInOut(eases[i]!);
        expect(Math.abs(io(t) + io(1 - t) - 1)).toBeLessThan(1e-15);
        expect(Math.abs(io.velocity(t) - io.velocity(1 - t))).toBeLessThan(1e-13);
      }), { seed: 42, numRuns: 100 });
    });

    it('has a velocity continuous at t = 1/2 for a C1 ease', () => {
      // both halves arrive with e'(1): 4/3 for constant acceleration (0.4, 1), 0 for the cubic
      for (const [e, middle] of [[easeConstantAcceleration(0.4, 1), 2 / 1.6], [easeCubic(), 0]] as const) {
        const io = easeInOut(e);
        expect(Math.abs(io.velocity(0.5) - middle)).toBeLessThan(1e-15);
        expect(Math.abs(io.velocity(0.5 - 1e-9) - middle)).toBeLessThan(1e-7);
        expect(Math.abs(io.velocity(0.5 + 1e-9) - middle)).toBeLessThan(1e-7);
        // one-sided difference quotients of the distance (the cubic's velocity has a corner here)
        const h = 1e-6;
        expect(Math.abs((io(0.5) - io(0.5 - h)) / h - middle)).toBeLessThan(1e-5);
        expect(Math.abs((io(0.5 + h) - io(0.5)) / h - middle)).toBeLessThan(1e-5);
      }
    });
  });

  describe('speedCurve', () => {
    it('pairs a distance with its velocity', () => {
      const c = speedCurve((t) => t * t, (t) => 2 * t);
      expect(c(0.3)).toBe(0.09);
      expect(c.velocity(0.3)).toBe(0.6);
    });
  });
});
