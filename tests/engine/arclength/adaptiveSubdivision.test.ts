import { describe, expect, it } from 'vitest';
import { arcLength, createCurve, defaultTolerance, parameterizeByArcLength } from '../../../src/engine/index';
import { bezierArcLength, type Point3 } from '../../reference/arcLengthReference';
import { expectInvalidInput } from '../../helpers/invalid';
import { ALL_SHAPES, nearCusp, relativeError, straightPolyline, tightLoop } from './shapes';

const method = 'adaptive' as const;

describe('arclength/adaptiveSubdivision', () => {
  describe("arcLength(curve, { method: 'adaptive' })", () => {
    it('meets its relative tolerance on every shape', () => {
      for (const shape of ALL_SHAPES) {
        for (const tolerance of [1e-4, 1e-6, 1e-8]) {
          const e = relativeError(arcLength(shape.curve, { method, tolerance }), shape.length);
          expect(e, `${shape.name} at ${tolerance}`).toBeLessThanOrEqual(tolerance);
        }
      }
    });

    it('gets more accurate as the tolerance tightens (on curved shapes)', () => {
      for (const shape of ALL_SHAPES.filter((s) => !s.polyline)) {
        const errors = [1e-4, 1e-6, 1e-8].map((tolerance) => relativeError(arcLength(shape.curve, { method, tolerance }), shape.length));
        expect(errors[1]!, shape.name).toBeLessThan(errors[0]! / 10);
        expect(errors[2]!, shape.name).toBeLessThan(errors[1]! / 10);
      }
    });

    it('defaults to a tolerance of 1e-8, since chords converge only as h^2', () => {
      expect(defaultTolerance('adaptive')).toBe(1e-8);
      for (const shape of ALL_SHAPES) {
        const length = arcLength(shape.curve, { method });
        expect(length).toBe(arcLength(shape.curve, { method, tolerance: 1e-8 }));
        expect(relativeError(length, shape.length)).toBeLessThanOrEqual(1e-8);
      }
    });

    it('is not fooled by an S-bend whose midpoint lies on its chord', () => {
      // B = (0,0), (1,1), (2,-1), (3,0): P(1/2) = (B0 + 3B1 + 3B2 + B3)/8 = (3/2, 0), on the chord,
      // so the first test (chord 3 = 3/2 + 3/2) agrees by accident; the curve is longer than 3
      const points: Point3[] = [[0, 0, 0], [1, 1, 0], [2, -1, 0], [3, 0, 0]];
      const curve = createCurve({ kind: 'bezier', points });
      const exact = bezierArcLength(points);
      expect(exact).toBeGreaterThan(3.1);
      for (const tolerance of [1e-3, 1e-6]) {
        expect(relativeError(arcLength(curve, { method, tolerance }), exact)).toBeLessThanOrEqual(tolerance);
      }
    });

    it('places its samples where the curve bends: densest at the near-cusp', () => {
      const { u } = parameterizeByArcLength(nearCusp.curve, { method, tolerance: 1e-6 }).table();
      let widest = 0, narrowestAt = 0, narrowest = Infinity;
      for (let k = 0; k + 1 < u.length; k++) {
        const width = u[k + 1]! - u[k]!;
        widest = Math.max(widest, width);
        if (width < narrowest) [narrowest, narrowestAt] = [width, u[k]!];
      }
      expect(Math.abs(narrowestAt - 0.5)).toBeLessThan(0.01);
      expect(widest / narrowest).toBeGreaterThan(64);
    });

    it('keeps a polyline to a few chords per piece (every later test passes at once)', () => {
      // the chapter: "subdivide to a predefined level, then start testing": 2^3 halvings, then
      // one test that every straight piece passes: 16 leaves per piece
      const { u } = parameterizeByArcLength(straightPolyline.curve, { method }).table();
      expect(u.length - 1).toBe(3 * 16);
    });

    it('refuses a tolerance outside (0, 1)', () => {
      for (const tolerance of [0, -1e-6, 1, 5, Number.NaN, Number.POSITIVE_INFINITY]) {
        expectInvalidInput(() => arcLength(tightLoop.curve, { method, tolerance }), 'tolerance');
      }
    });
  });
});
