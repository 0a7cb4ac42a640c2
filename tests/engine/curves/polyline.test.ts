import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve } from '../../../src/engine/index';
import { expectVecClose, joinLimits, maxDifference, scaleOf } from '../../helpers/numeric';
import { parameter, pointSet, seeded } from '../../helpers/seeded';

describe('curves/polyline', () => {
  describe('createCurve({ kind: "polyline" })', () => {
    // P0 = (0,0,0), P1 = (2,0,0), P2 = (2,4,0): two segments, each covering half of u
    const curve = createCurve({ kind: 'polyline', points: [[0, 0, 0], [2, 0, 0], [2, 4, 0]] });

    it('is two straight segments through the points', () => {
      expect(curve.kind).toBe('polyline');
      expect(curve.segmentCount).toBe(2);
      expect(curve.interpolating).toBe(true);
      expectVecClose(curve.point(0), [0, 0, 0], 0, 'P(0) = P0');
      expectVecClose(curve.point(0.25), [1, 0, 0], 1e-15, 'P(1/4): v = 0.5 on segment 0, (P0 + P1)/2');
      expectVecClose(curve.point(0.5), [2, 0, 0], 1e-15, 'P(1/2) = P1');
      expectVecClose(curve.point(0.625), [2, 1, 0], 1e-15, 'P(5/8): v = 0.25 on segment 1, P1 + 0.25 (0,4,0)');
      expectVecClose(curve.point(1), [2, 4, 0], 1e-15, 'P(1) = P2');
    });

    it('has derivative n (P_{i+1} - P_i) with respect to global u and no second derivative', () => {
      // segment 0: 2 * (2,0,0) = (4,0,0); segment 1: 2 * (0,4,0) = (0,8,0)
      expectVecClose(curve.derivative(0), [4, 0, 0], 1e-15, "P'(0)");
      expectVecClose(curve.derivative(0.3), [4, 0, 0], 1e-15, "P'(0.3)");
      expectVecClose(curve.derivative(0.7), [0, 8, 0], 1e-15, "P'(0.7)");
      expectVecClose(curve.derivative(1), [0, 8, 0], 1e-15, "P'(1)");
      for (const u of [0, 0.1, 0.5, 0.9, 1]) expectVecClose(curve.secondDerivative(u), [0, 0, 0], 0, `P''(${u})`);
    });

    it('is only C0: the two sides of a corner have different tangents', () => {
      const { left, right } = joinLimits(curve, 'derivative', 1);
      expectVecClose(left, [4, 0, 0], 1e-12, "P'(1/2-)");
      expectVecClose(right, [0, 8, 0], 1e-12, "P'(1/2+)");
      const position = joinLimits(curve, 'point', 1);
      expectVecClose(position.left, position.right, 1e-12, 'C0 at the join');
    });

    it('is a single line for two points', () => {
      const line = createCurve({ kind: 'polyline', points: [[1, 2, 3], [5, -2, 3]] });
      expect(line.segmentCount).toBe(1);
      // P(u) = (1,2,3) + u (4,-4,0): P(0.75) = (4,-1,3)
      expectVecClose(line.point(0.75), [4, -1, 3], 1e-15, 'P(0.75)');
      expectVecClose(line.derivative(0.75), [4, -4, 0], 1e-15, "P'(0.75)");
    });

    it('lies on the chord of its segment, at the linear position (seeded)', () => {
      fc.assert(fc.property(pointSet({ minLength: 2, maxLength: 10 }), parameter, (points, u) => {
        const curve = createCurve({ kind: 'polyline', points });
        const n = points.length - 1;
        const i = Math.min(n - 1, Math.floor(u * n));
        const v = u * n - i;
        const a = points[i]!, b = points[i + 1]!;
        const expected = [0, 1, 2].map((d) => a[d]! + v * (b[d]! - a[d]!)); // (1 - v) P_i + v P_{i+1}
        expect(maxDifference(curve.point(u), expected)).toBeLessThanOrEqual(1e-14 * scaleOf(points));
      }), seeded());
    });
  });
});
