import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve } from '../../../src/engine/index';
import { expectVecClose, grid, joinLimits, maxAbs, scaleOf, sub } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { parameter, pointSet, seeded, type Point3 } from '../../helpers/seeded';

/** de Casteljau: repeated linear interpolation of the control polygon, an independent evaluation. */
function deCasteljau(control: ReadonlyArray<ArrayLike<number>>, v: number): number[] {
  let level = control.map((p) => [p[0]!, p[1]!, p[2]!]);
  while (level.length > 1) {
    level = level.slice(1).map((q, k) => q.map((x, d) => (1 - v) * level[k]![d]! + v * x));
  }
  return level[0]!;
}

/** Forward differences of a control polygon: the control points of the hodograph, up to a factor. */
const differences = (control: ReadonlyArray<ArrayLike<number>>): number[][] => control.slice(1).map((p, k) => sub(p, control[k]!));

/** 3n + 1 random control points. */
const controlPoints = fc.integer({ min: 1, max: 4 }).chain((n) => pointSet({ minLength: 3 * n + 1, maxLength: 3 * n + 1 }));

describe('curves/bezier', () => {
  describe('createCurve({ kind: "bezier" })', () => {
    // B0 = (0,0,0), B1 = (0,1,0), B2 = (1,1,0), B3 = (1,0,0): x = 3v^2 - 2v^3, y = 3v(1 - v)
    const arch = createCurve({ kind: 'bezier', points: [[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]] });

    it('is approximating: starts and ends on the end points, only near the inner ones', () => {
      expect(arch.kind).toBe('bezier');
      expect(arch.interpolating).toBe(false);
      expect(arch.segmentCount).toBe(1);
      expectVecClose(arch.point(0), [0, 0, 0], 0, 'P(0) = B0');
      expectVecClose(arch.point(1), [1, 0, 0], 1e-15, 'P(1) = B3');
      // y = 3v(1 - v) <= 3/4 < 1: the curve never reaches B1 or B2 (both at y = 1)
      const highest = Math.max(...grid(1000).map((u) => arch.point(u)[1]!));
      expect(highest).toBeLessThanOrEqual(0.75 + 1e-15);
      expect(highest).toBeGreaterThan(0.75 - 1e-15); // reached at v = 1/2
    });

    it('matches the Bernstein form and its derivatives', () => {
      // P(1/2) = (B0 + 3B1 + 3B2 + B3)/8 = ((0 + 0 + 3 + 1)/8, (0 + 3 + 3 + 0)/8, 0) = (1/2, 3/4, 0)
      expectVecClose(arch.point(0.5), [0.5, 0.75, 0], 1e-15, 'P(1/2)');
      // P'(0) = 3(B1 - B0) = (0, 3, 0), P'(1) = 3(B3 - B2) = (0, -3, 0)
      expectVecClose(arch.derivative(0), [0, 3, 0], 1e-15, "P'(0)");
      expectVecClose(arch.derivative(1), [0, -3, 0], 1e-15, "P'(1)");
      // P''(0) = 6(B0 - 2B1 + B2) = 6 (1, -1, 0); P''(1) = 6(B1 - 2B2 + B3) = 6 (-1, -1, 0)
      expectVecClose(arch.secondDerivative(0), [6, -6, 0], 1e-14, "P''(0)");
      expectVecClose(arch.secondDerivative(1), [-6, -6, 0], 1e-14, "P''(1)");
      // and from x = 3v^2 - 2v^3, y = 3v - 3v^2 at v = 1/4: x' = 6v - 6v^2 = 9/8, y' = 3 - 6v = 3/2
      expectVecClose(arch.derivative(0.25), [9 / 8, 1.5, 0], 1e-15, "P'(1/4)");
    });

    it('segment i uses control points 3i .. 3i + 3 and passes through every third point', () => {
      const points: Point3[] = [[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0], [1, -2, 0], [3, -2, 1], [3, 0, 1]];
      const curve = createCurve({ kind: 'bezier', points });
      expect(curve.segmentCount).toBe(2);
      [0, 3, 6].forEach((k, i) => expectVecClose(curve.point(i / 2), points[k]!, 1e-15, `P(${i}/2) = B${k}`));
      // second segment midpoint: (B3 + 3B4 + 3B5 + B6)/8 = ((1 + 3 + 9 + 3)/8, (0 - 6 - 6 + 0)/8, (0 + 0 + 3 + 1)/8)
      expectVecClose(curve.point(0.75), [2, -1.5, 0.5], 1e-15, 'P(3/4)');
      // P'(u) = n P'(v): on segment 1 at v = 0, 2 * 3(B4 - B3) = 6 (0, -2, 0)
      expectVecClose(joinLimits(curve, 'derivative', 1).right, [0, -12, 0], 1e-12, "P'(1/2+)");
      // on segment 0 at v = 1, 2 * 3(B3 - B2) = 6 (0, -1, 0): the same direction, another length
      expectVecClose(joinLimits(curve, 'derivative', 1).left, [0, -6, 0], 1e-12, "P'(1/2-)");
    });

    it('is C1 at a join exactly when B_{3i} is the midpoint of B_{3i-1} and B_{3i+1}', () => {
      const smooth = createCurve({ kind: 'bezier', points: [[0, 0, 0], [1, 2, 0], [2, 2, 0], [3, 1, 0], [4, 0, 0], [5, 0, 1], [6, 1, 1]] });
      const d = joinLimits(smooth, 'derivative', 1);
      // both 2 * 3 (1, -1, 0)
      expectVecClose(d.left, [6, -6, 0], 1e-12, "P'(1/2-)");
      expectVecClose(d.right, [6, -6, 0], 1e-12, "P'(1/2+)");
    });

    it('equals de Casteljau, with the hodographs as derivatives (seeded)', () => {
      fc.assert(fc.property(controlPoints, parameter, (points, u) => {
        const curve = createCurve({ kind: 'bezier', points });
        const n = (points.length - 1) / 3;
        const i = Math.min(n - 1, Math.floor(u * n));
        const v = u * n - i;
        const control = points.slice(3 * i, 3 * i + 4);
        const S = scaleOf(points);
        expectVecClose(curve.point(u), deCasteljau(control, v), 1e-13 * S, `P(${u})`);
        // dP/du = n * 3 * (Bezier of the first differences); d2P/du2 = n^2 * 6 * (of the second differences)
        const first = deCasteljau(differences(control), v).map((x) => 3 * n * x);
        const second = deCasteljau(differences(differences(control)), v).map((x) => 6 * n * n * x);
        expectVecClose(curve.derivative(u), first, 1e-13 * S * n, `P'(${u})`);
        expectVecClose(curve.secondDerivative(u), second, 1e-13 * S * n * n, `P''(${u})`);
      }), seeded());
    });

    it('stays inside the bounding box of each segment\'s four control points (seeded)', () => {
      fc.assert(fc.property(controlPoints, parameter, (points, u) => {
        const curve = createCurve({ kind: 'bezier', points });
        const n = (points.length - 1) / 3;
        const i = Math.min(n - 1, Math.floor(u * n));
        const control = points.slice(3 * i, 3 * i + 4);
        const p = curve.point(u);
        const slack = 1e-13 * scaleOf(points);
        for (let d = 0; d < 3; d++) {
          expect(p[d]!).toBeGreaterThanOrEqual(Math.min(...control.map((q) => q[d])) - slack);
          expect(p[d]!).toBeLessThanOrEqual(Math.max(...control.map((q) => q[d])) + slack);
        }
      }), seeded());
    });

    it('refuses a control point count that is not 3n + 1', () => {
      const points = (count: number): Point3[] => Array.from({ length: count }, (_, i) => [i, i % 2, 0]);
      for (const count of [0, 1, 2, 3, 5, 6, 8, 9, 11]) {
        const error = expectInvalidInput(() => createCurve({ kind: 'bezier', points: points(count) }), 'points');
        expect(error.message).toContain(String(count));
      }
      for (const count of [4, 7, 10, 13]) expect(createCurve({ kind: 'bezier', points: points(count) }).segmentCount).toBe((count - 1) / 3);
      expect(maxAbs(createCurve({ kind: 'bezier', points: points(13) }).point(1))).toBe(12);
    });
  });
});
