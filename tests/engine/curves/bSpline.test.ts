import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve } from '../../../src/engine/index';
import { expectVecClose, grid, joinLimits, scaleOf } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { parameter, pointSet, seeded, type Point3 } from '../../helpers/seeded';

/**
 * Cox-de Boor recursion for the uniform B-spline basis of degree k on integer knots:
 * N_{j,0}(t) = [j <= t < j + 1], N_{j,k}(t) = (t - j)/k N_{j,k-1}(t) + (j + k + 1 - t)/k N_{j+1,k-1}(t).
 * An evaluation independent of the engine's matrix form.
 */
function basis(j: number, k: number, t: number): number {
  if (k === 0) return j <= t && t < j + 1 ? 1 : 0;
  return ((t - j) / k) * basis(j, k - 1, t) + ((j + k + 1 - t) / k) * basis(j + 1, k - 1, t);
}

/** The cubic B-spline with control points P_0..P_{N-1} on knots 0..N+3, over its full-support range t in [3, N]. */
function coxDeBoor(points: ReadonlyArray<Point3>, u: number): number[] {
  const N = points.length;
  // u in [0, 1] -> t in [3, N]; at u = 1 stay just inside the last interval (the basis is right-open)
  const t = Math.min(3 + u * (N - 3), N - 1e-12);
  const out = [0, 0, 0];
  for (let j = 0; j < N; j++) {
    const b = basis(j, 3, t);
    for (let d = 0; d < 3; d++) out[d]! += b * points[j]![d]!;
  }
  return out;
}

describe('curves/bSpline', () => {
  describe('createCurve({ kind: "b-spline" })', () => {
    // P0..P4 = (0,0,0), (1,2,0), (2,0,0), (3,2,0), (4,0,0): N - 3 = 2 segments
    const points: Point3[] = [[0, 0, 0], [1, 2, 0], [2, 0, 0], [3, 2, 0], [4, 0, 0]];
    const curve = createCurve({ kind: 'b-spline', points });

    it('is approximating with N - 3 segments', () => {
      expect(curve.kind).toBe('b-spline');
      expect(curve.interpolating).toBe(false);
      expect(curve.segmentCount).toBe(2);
      // the control values of y are 0 and 2, and every point of the curve is a blend of four
      // of them with weights that are never all on one point: y stays well inside (0, 2), so
      // the curve never reaches P1 or P3
      const ys = grid(400).map((u) => curve.point(u)[1]!);
      expect(Math.max(...ys)).toBeLessThan(1.5);
      expect(Math.min(...ys)).toBeGreaterThan(0.5);
    });

    it('matches the basis matrix at the segment ends', () => {
      // start of segment 0: (P0 + 4P1 + P2)/6 = ((0 + 4 + 2)/6, (0 + 8 + 0)/6, 0) = (1, 4/3, 0)
      expectVecClose(curve.point(0), [1, 4 / 3, 0], 1e-15, 'P(0)');
      // join: (P1 + 4P2 + P3)/6 = ((1 + 8 + 3)/6, (2 + 0 + 2)/6, 0) = (2, 2/3, 0)
      expectVecClose(curve.point(0.5), [2, 2 / 3, 0], 1e-15, 'P(1/2)');
      // end: (P2 + 4P3 + P4)/6 = ((2 + 12 + 4)/6, 8/6, 0) = (3, 4/3, 0)
      expectVecClose(curve.point(1), [3, 4 / 3, 0], 1e-15, 'P(1)');
      // P'(0) = n (P2 - P0)/2 = 2 (1, 0, 0); P''(0) = n^2 (P0 - 2P1 + P2) = 4 (0, -4, 0)
      expectVecClose(curve.derivative(0), [2, 0, 0], 1e-15, "P'(0)");
      expectVecClose(curve.secondDerivative(0), [0, -16, 0], 1e-14, "P''(0)");
      // at the join, P'' = 4 (P1 - 2P2 + P3) = 4 (0, 4, 0)
      expectVecClose(joinLimits(curve, 'secondDerivative', 1).left, [0, 16, 0], 1e-12, "P''(1/2-)");
    });

    it('equals the Cox-de Boor evaluation on uniform knots (seeded)', () => {
      fc.assert(fc.property(pointSet({ minLength: 4, maxLength: 10 }), parameter, (ps, u) => {
        const c = createCurve({ kind: 'b-spline', points: ps });
        // the recursion's rounding is a few ulp of the point size; at u = 1 it is evaluated
        // 1e-12 inside, so allow that much movement along the curve too
        expectVecClose(c.point(u), coxDeBoor(ps, u), 1e-11 * scaleOf(ps), `P(${u})`);
      }), seeded());
    });

    it('is C2 at every join (seeded)', () => {
      fc.assert(fc.property(pointSet({ minLength: 5, maxLength: 10 }), (ps) => {
        const c = createCurve({ kind: 'b-spline', points: ps });
        const n = c.segmentCount, S = scaleOf(ps);
        for (let j = 1; j < n; j++) {
          // tolerances: the extrapolated one-sided limits amplify rounding ~15 times
          const p = joinLimits(c, 'point', j), d1 = joinLimits(c, 'derivative', j), d2 = joinLimits(c, 'secondDerivative', j);
          expectVecClose(p.left, p.right, 1e-13 * S, `C0 at ${j}/${n}`);
          expectVecClose(d1.left, d1.right, 1e-12 * S * n, `C1 at ${j}/${n}`);
          expectVecClose(d2.left, d2.right, 1e-11 * S * n * n, `C2 at ${j}/${n}`);
          // and the join lies at (P_{j} + 4 P_{j+1} + P_{j+2}) / 6
          const expected = [0, 1, 2].map((k) => (ps[j]![k]! + 4 * ps[j + 1]![k]! + ps[j + 2]![k]!) / 6);
          expectVecClose(p.right, expected, 1e-13 * S, `join ${j}`);
        }
      }), seeded());
    });

    it('is a straight line at constant speed for equally spaced collinear points', () => {
      // P_i = (i, 2i, -i): segment i starts at P_{i+1}, the curve is P1 + u (N - 3) (1, 2, -1)
      const line: Point3[] = [0, 1, 2, 3, 4, 5].map((i) => [i, 2 * i, -i]);
      const c = createCurve({ kind: 'b-spline', points: line });
      for (const u of grid(30)) {
        expectVecClose(c.point(u), [1 + 3 * u, 2 + 6 * u, -1 - 3 * u], 1e-14, `P(${u})`);
        expectVecClose(c.derivative(u), [3, 6, -3], 1e-13, `P'(${u})`);
      }
    });

    it('refuses fewer than 4 control points', () => {
      expectInvalidInput(() => createCurve({ kind: 'b-spline', points: points.slice(0, 3) }), 'points');
      expect(createCurve({ kind: 'b-spline', points: points.slice(0, 4) }).segmentCount).toBe(1);
    });
  });
});
