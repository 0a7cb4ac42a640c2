import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve, type CurveSpec } from '../../../src/engine/index';
import { expectVecClose, joinLimits, scale, scaleOf } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { coordinate, parameter, pointSet, seeded } from '../../helpers/seeded';

describe('curves/hermite', () => {
  describe('createCurve({ kind: "hermite" })', () => {
    it('matches the Hermite cubic of one segment', () => {
      // p0 = (0,0,0), p1 = (1,0,0), m0 = (1,1,0), m1 = (1,-1,0):
      //   c2 = -3p0 + 3p1 - 2m0 - m1 = (3 - 2 - 1, -2 + 1, 0) = (0, -1, 0)
      //   c3 = 2p0 - 2p1 + m0 + m1 = (-2 + 1 + 1, 1 - 1, 0) = (0, 0, 0)
      // so P(v) = (v, v - v^2, 0): P(1/2) = (1/2, 1/4, 0), P'(1/4) = (1, 1/2, 0), P'' = (0, -2, 0)
      const curve = createCurve({ kind: 'hermite', points: [[0, 0, 0], [1, 0, 0]], tangents: [[1, 1, 0], [1, -1, 0]] });
      expect(curve.kind).toBe('hermite');
      expect(curve.segmentCount).toBe(1);
      expect(curve.interpolating).toBe(true);
      expectVecClose(curve.point(0.5), [0.5, 0.25, 0], 1e-15, 'P(1/2)');
      expectVecClose(curve.derivative(0.25), [1, 0.5, 0], 1e-15, "P'(1/4)");
      expectVecClose(curve.secondDerivative(0.8), [0, -2, 0], 1e-15, "P''");
      expectVecClose(curve.derivative(0), [1, 1, 0], 1e-15, "P'(0) = m0");
      expectVecClose(curve.derivative(1), [1, -1, 0], 1e-15, "P'(1) = m1");
    });

    it('takes tangents per segment: dP/du at a key is n times the given tangent', () => {
      // three segments, so dP/du = 3 dP/dv; P'(1/3) = 3 (0, 2, 0) = (0, 6, 0) on both sides
      const curve = createCurve({
        kind: 'hermite',
        points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [2, 2, 2]],
        tangents: [[1, 0, 0], [0, 2, 0], [1, 1, 1], [0, 0, -1]],
      });
      expect(curve.segmentCount).toBe(3);
      expectVecClose(curve.derivative(0), [3, 0, 0], 1e-14, "P'(0) = 3 m0");
      const { left, right } = joinLimits(curve, 'derivative', 1);
      expectVecClose(left, [0, 6, 0], 1e-12, "P'(1/3-) = 3 m1");
      expectVecClose(right, [0, 6, 0], 1e-12, "P'(1/3+) = 3 m1");
      expectVecClose(curve.derivative(1), [0, 0, -3], 1e-14, "P'(1) = 3 m3");
    });

    it('passes through its points with the given tangents, C1 at every join (seeded)', () => {
      const spec = fc.integer({ min: 2, max: 8 }).chain((count) =>
        fc.tuple(pointSet({ minLength: count, maxLength: count }), pointSet({ minLength: count, maxLength: count })));
      fc.assert(fc.property(spec, ([points, tangents]) => {
        const curve = createCurve({ kind: 'hermite', points, tangents });
        const n = points.length - 1;
        const S = scaleOf([...points, ...tangents]);
        points.forEach((p, i) => expectVecClose(curve.point(i / n), p, 1e-13 * S, `P(${i}/${n})`));
        expectVecClose(curve.derivative(0), scale(tangents[0]!, n), 1e-13 * S * n, "P'(0)");
        expectVecClose(curve.derivative(1), scale(tangents[n]!, n), 1e-13 * S * n, "P'(1)");
        for (let j = 1; j < n; j++) {
          const d = joinLimits(curve, 'derivative', j);
          // 1e-12 S n: the extrapolated one-sided limits amplify rounding about 15 times
          expectVecClose(d.left, scale(tangents[j]!, n), 1e-12 * S * n, `P'(${j}/${n}-)`);
          expectVecClose(d.right, scale(tangents[j]!, n), 1e-12 * S * n, `P'(${j}/${n}+)`);
        }
      }), seeded());
    });

    it('reproduces any cubic from its values and slopes (seeded)', () => {
      // f(t) = a + b t + c t^2 + d t^3 on t in [0, 3] with keys at t = 0, 1, 2, 3: each
      // segment spans one unit of t, so the per-segment tangent is f'(t) and P(u) = f(3u)
      const coefficients = fc.array(fc.tuple(coordinate(), coordinate(), coordinate()), { minLength: 4, maxLength: 4 });
      fc.assert(fc.property(coefficients, parameter, (c, u) => {
        const f = (t: number): number[] => [0, 1, 2].map((d) => c[0]![d]! + t * (c[1]![d]! + t * (c[2]![d]! + t * c[3]![d]!)));
        const df = (t: number): number[] => [0, 1, 2].map((d) => c[1]![d]! + t * (2 * c[2]![d]! + t * 3 * c[3]![d]!));
        const d2f = (t: number): number[] => [0, 1, 2].map((d) => 2 * c[2]![d]! + 6 * t * c[3]![d]!);
        const spec: CurveSpec = { kind: 'hermite', points: [0, 1, 2, 3].map(f), tangents: [0, 1, 2, 3].map(df) };
        const curve = createCurve(spec);
        // values reach ~400 (10 * 3^3 + ...), so 1e-12 of that
        expectVecClose(curve.point(u), f(3 * u), 1e-12 * 400, `P(${u})`);
        expectVecClose(curve.derivative(u), scale(df(3 * u), 3), 1e-12 * 1200, `P'(${u}) = 3 f'(3u)`);
        expectVecClose(curve.secondDerivative(u), scale(d2f(3 * u), 9), 1e-12 * 3600, `P''(${u}) = 9 f''(3u)`);
      }), seeded());
    });

    it('refuses missing tangents, one tangent per point otherwise, and bad tangent coordinates', () => {
      const points = [[0, 0, 0], [1, 0, 0], [2, 1, 0]];
      expectInvalidInput(() => createCurve({ kind: 'hermite', points } as unknown as CurveSpec), 'tangents');
      expectInvalidInput(() => createCurve({ kind: 'hermite', points, tangents: [[1, 0, 0], [1, 0, 0]] }), 'tangents');
      expectInvalidInput(() => createCurve({ kind: 'hermite', points, tangents: [[1, 0, 0], [1, 0, 0], [1, 0, 0], [1, 0, 0]] }), 'tangents');
      expectInvalidInput(() => createCurve({ kind: 'hermite', points, tangents: [[1, 0, 0], [1, NaN, 0], [1, 0, 0]] }), 'tangents[1]');
      expectInvalidInput(() => createCurve({ kind: 'hermite', points, tangents: [[1, 0, 0], [1, 0, 0], [1, 0, -Infinity]] }), 'tangents[2]');
      expectInvalidInput(() => createCurve({ kind: 'hermite', points, tangents: [[1, 0, 0], [1, 0], [1, 0, 0]] }), 'tangents[1]');
    });
  });
});
