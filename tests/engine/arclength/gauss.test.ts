import { describe, expect, it } from 'vitest';
import { arcLength } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import {
  catmullRom, gentleParabola, helix, lagrangeQuartic, nearCusp, phCubic, relativeError, straightCubic,
  straightPolyline, tightLoop, type Shape,
} from './shapes';

const method = 'gauss' as const;
const error = (shape: Shape, order: number) => relativeError(arcLength(shape.curve, { method, order }), shape.length);

describe('arclength/gauss', () => {
  describe("arcLength(curve, { method: 'gauss' })", () => {
    it('is exact with one point where the speed is constant on each segment', () => {
      expect(error(straightPolyline, 1)).toBeLessThan(4e-16); // 5 + 12 + 7
      expect(error(straightCubic, 1)).toBeLessThan(4e-16);
      expect(error(helix, 1)).toBeLessThan(4e-16); // sqrt(16 pi^2 + 9)
    });

    it('is exact to degree 2n - 1: two points integrate the PH cubic\'s quadratic speed, one does not', () => {
      // |P'| = 1 + 2u + 2u^2: the midpoint rule gives 1 + 1 + 1/2 = 5/2 instead of 8/3
      expect(relativeError(arcLength(phCubic.curve, { method, order: 1 }), 2.5)).toBeLessThan(4e-16);
      expect(error(phCubic, 2)).toBeLessThan(4e-16);
    });

    it('converges fast with the order on smooth segments', () => {
      // measured: parabola 1.6e-3, 3.8e-6, 3.7e-10, 3e-16 at n = 2, 4, 8, 16
      expect(error(gentleParabola, 4)).toBeLessThan(error(gentleParabola, 2) / 100);
      expect(error(gentleParabola, 8)).toBeLessThan(error(gentleParabola, 4) / 1000);
      expect(error(gentleParabola, 16)).toBeLessThan(1e-14);
      // the loop turns sharply: 1.1e-6, 5.9e-12, 4e-16 at n = 16, 32, 64
      expect(error(tightLoop, 32)).toBeLessThan(error(tightLoop, 16) / 1e4);
      expect(error(tightLoop, 64)).toBeLessThan(1e-14);
      // four short C1 pieces: 1.4e-4, 4.1e-7, 9.4e-12 at n = 4, 8, 16
      expect(error(catmullRom, 16)).toBeLessThan(1e-10);
      // the quartic's speed swings from 51 to 4.3 over one polynomial: 3.0e-4, 3.3e-7 at n = 16, 64
      expect(error(lagrangeQuartic, 64)).toBeLessThan(error(lagrangeQuartic, 16) / 300);
    });

    it('converges only algebraically where the speed nearly vanishes (the near-cusp)', () => {
      // |P'| ~ 3 sqrt(w^2 + (eps/4)^2) near w = 1 - 2u = 0: a kink at the rule's scale, so
      // doubling n only quarters the error (2.5e-3, 6.4e-4, 1.6e-4 at n = 16, 32, 64)
      for (const n of [16, 32]) {
        const ratio = error(nearCusp, n) / error(nearCusp, 2 * n);
        expect(ratio).toBeGreaterThan(3);
        expect(ratio).toBeLessThan(5);
      }
      expect(error(nearCusp, 64)).toBeGreaterThan(1e-5);
      // which is what the adaptive version is for
      expect(relativeError(arcLength(nearCusp.curve, { method: 'adaptive-gauss' }), nearCusp.length)).toBeLessThan(1e-12);
    });

    it('uses 16 points by default', () => {
      for (const shape of [gentleParabola, tightLoop, nearCusp]) {
        expect(arcLength(shape.curve, { method })).toBe(arcLength(shape.curve, { method, order: 16 }));
      }
    });

    it('refuses an order that is not a whole number in [1, 64]', () => {
      for (const order of [0, 65, 1.5, Number.NaN]) expectInvalidInput(() => arcLength(tightLoop.curve, { method, order }), 'order');
    });
  });
});
