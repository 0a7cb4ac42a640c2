import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bernsteinDerivatives, bernsteinWeights, MAX_DEGREE } from '../../../../src/engine/index';
import { expectInvalidInput } from '../../../helpers/invalid';
import { expectVecClose } from '../../../helpers/numeric';
import { seeded } from '../../../helpers/seeded';
import { uniform } from '../meshes';
import { naiveBernstein } from './helpers';

describe('deform/ffd/bernstein', () => {
  describe('bernsteinWeights', () => {
    it('gives the closed forms', () => {
      // degree 3 at 1/2: C(3, i) / 8 = 1/8, 3/8, 3/8, 1/8 (each exact in binary)
      expect(Array.from(bernsteinWeights(3, 0.5))).toEqual([0.125, 0.375, 0.375, 0.125]);
      // degree 2 at 1/4: (3/4)^2, 2 (3/4)(1/4), (1/4)^2 = 9/16, 6/16, 1/16
      expect(Array.from(bernsteinWeights(2, 0.25))).toEqual([0.5625, 0.375, 0.0625]);
      // the ends: B_0(0) = 1, B_d(1) = 1, all others 0
      expect(Array.from(bernsteinWeights(4, 0))).toEqual([1, 0, 0, 0, 0]);
      expect(Array.from(bernsteinWeights(4, 1))).toEqual([0, 0, 0, 0, 1]);
      expect(Array.from(bernsteinWeights(0, 0.3))).toEqual([1]);
    });

    it('agrees with C(d, i) (1 - t)^(d - i) t^i, sums to 1 and reproduces t (sum i/d B_i = t) (seeded)', () => {
      fc.assert(fc.property(fc.integer({ min: 1, max: MAX_DEGREE }), uniform(0, 1), (d, t) => {
        const w = bernsteinWeights(d, t);
        expectVecClose(w, Array.from({ length: d + 1 }, (_, i) => naiveBernstein(d, i, t)), 1e-14, `degree ${d}, t ${t}`);
        const sum = w.reduce((a, b) => a + b, 0);
        const mean = w.reduce((a, b, i) => a + (b * i) / d, 0);
        expect(Math.abs(sum - 1)).toBeLessThanOrEqual(4e-16 * (d + 1));
        expect(Math.abs(mean - t)).toBeLessThanOrEqual(4e-16 * (d + 1));
        for (const x of w) expect(x).toBeGreaterThanOrEqual(0);
      }), seeded());
    });

    it('writes into out and refuses degrees outside 0..16, a non-finite t, a short out', () => {
      const out = new Float64Array(5);
      expect(bernsteinWeights(3, 0.5, out)).toBe(out);
      expectInvalidInput(() => bernsteinWeights(17, 0.5), 'degree');
      expectInvalidInput(() => bernsteinWeights(2.5, 0.5), 'degree');
      expectInvalidInput(() => bernsteinWeights(-1, 0.5), 'degree');
      expectInvalidInput(() => bernsteinWeights(3, NaN), 't');
      expectInvalidInput(() => bernsteinWeights(3, 0.5, new Float64Array(3)), 'out');
    });
  });

  describe('bernsteinDerivatives', () => {
    it('gives d (B_(i-1)^(d-1) - B_i^(d-1)): degree 2 at t is (-2(1-t), 2(1-2t), 2t)', () => {
      // at t = 1/4: -3/2, 1, 1/2
      expect(Array.from(bernsteinDerivatives(2, 0.25))).toEqual([-1.5, 1, 0.5]);
      expect(Array.from(bernsteinDerivatives(0, 0.25))).toEqual([0]);
    });

    it('matches central differences of the weights and sums to 0 (seeded)', () => {
      fc.assert(fc.property(fc.integer({ min: 1, max: 10 }), uniform(0.01, 0.99), (d, t) => {
        const h = 1e-5, a = bernsteinWeights(d, t + h), b = bernsteinWeights(d, t - h);
        const numeric = Array.from(a, (x, i) => (x - b[i]!) / (2 * h));
        const exact = bernsteinDerivatives(d, t);
        // truncation h^2 B''' / 6: B''' <= d^3 2^d / 4 or so; 1e-10 d^3 is generous and still catches a wrong sign or index
        expectVecClose(exact, numeric, 1e-9 * d * d * d, `degree ${d} at ${t}`);
        expect(Math.abs(exact.reduce((x, y) => x + y, 0))).toBeLessThan(1e-12 * d);
      }), seeded());
    });
  });
});
