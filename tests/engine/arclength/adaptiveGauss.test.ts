import { describe, expect, it } from 'vitest';
import { arcLength, defaultTolerance, parameterizeByArcLength } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { ALL_SHAPES, nearCusp, phCubic, relativeError, tightLoop } from './shapes';

const method = 'adaptive-gauss' as const;

describe('arclength/adaptiveGauss', () => {
  describe("arcLength(curve, { method: 'adaptive-gauss' })", () => {
    it('meets its relative tolerance on every shape', () => {
      for (const shape of ALL_SHAPES) {
        for (const tolerance of [1e-6, 1e-9, 1e-12]) {
          const e = relativeError(arcLength(shape.curve, { method, tolerance }), shape.length);
          expect(e, `${shape.name} at ${tolerance}`).toBeLessThanOrEqual(tolerance);
        }
      }
    });

    it('meets it with other rule orders too', () => {
      for (const shape of ALL_SHAPES) {
        for (const order of [2, 3, 10]) {
          const e = relativeError(arcLength(shape.curve, { method, tolerance: 1e-10, order }), shape.length);
          expect(e, `${shape.name}, order ${order}`).toBeLessThanOrEqual(1e-10);
        }
      }
    });

    it('is the default, at 1e-12 relative with the 5-point rule', () => {
      expect(defaultTolerance(method)).toBe(1e-12);
      for (const shape of ALL_SHAPES) {
        expect(arcLength(shape.curve)).toBe(arcLength(shape.curve, { method, tolerance: 1e-12, order: 5 }));
      }
    });

    it('is exact on the PH cubic (speed 1 + 2u + 2u^2, L = 8/3), where every leaf passes at once', () => {
      expect(relativeError(arcLength(phCubic.curve, { method }), 8 / 3)).toBeLessThan(4e-16);
    });

    it('refines where the speed nearly vanishes, and little elsewhere', () => {
      const { u } = parameterizeByArcLength(nearCusp.curve, { method }).table();
      let near = 0, far = 0;
      for (let k = 0; k + 1 < u.length; k++) {
        if (Math.abs(u[k]! - 0.5) < 0.05) near++;
        else if (u[k]! < 0.3) far++;
      }
      // a tenth of the range holds most of the leaves; the first 0.3 needs only a few
      expect(near).toBeGreaterThan(2 * far);
      expect(u.length).toBeLessThan(500);
    });

    it('refuses a tolerance outside (0, 1) and a bad order', () => {
      for (const tolerance of [0, -1, 1, Number.NaN]) expectInvalidInput(() => arcLength(tightLoop.curve, { method, tolerance }), 'tolerance');
      for (const order of [0, 65, 4.5]) expectInvalidInput(() => arcLength(tightLoop.curve, { method, order }), 'order');
    });
  });
});
