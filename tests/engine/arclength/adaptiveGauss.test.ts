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

describe('arclength/adaptiveRefinement', () => {
  describe('refineAdaptively (through parameterizeByArcLength)', () => {
    it('stays within its leaf budget on a curve noisier than the tolerance (Lagrange through 30 keys)', async () => {
      const { createCurve } = await import('../../../src/engine/index');
      const { leafBudget } = await import('../../../src/engine/arclength/adaptiveRefinement');
      const { GAUSS_LEAVES_PER_SEGMENT } = await import('../../../src/engine/arclength/adaptiveGauss');
      // Newton-form evaluation of a degree-29 polynomial on equal knots is noisy to ~1e-9:
      // the halves-versus-whole test would fail at random and halve to 2^40 intervals
      const points = Array.from({ length: 30 }, (_, i) => [i, Math.sin(i * 0.7) * 2, Math.cos(i * 0.3)]);
      const map = parameterizeByArcLength(createCurve({ kind: 'lagrange', points }));
      // once the budget is reached, each interval still on the recursion stack (at most one per
      // level, 40 levels) closes with its two halves: at most 80 leaves over
      expect(map.table().u.length - 1).toBeLessThanOrEqual(leafBudget(1, GAUSS_LEAVES_PER_SEGMENT) + 80);
      expect(Number.isFinite(map.length)).toBe(true);
    });
  });
});
