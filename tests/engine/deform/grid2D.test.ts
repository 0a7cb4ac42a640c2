import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createGrid2D, deformByGrid2D, type Grid2D } from '../../../src/engine/index';
import { expectVecClose, maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { uniform } from './meshes';

const coordinate = (bound: number) => uniform(-bound, bound);

/** A random grid: origin in [-5, 5]^2, sizes 0.5..8, 1..6 cells a side. */
const gridArb = fc.record({
  origin: fc.tuple(coordinate(5), coordinate(5)),
  size: fc.tuple(uniform(0.5, 8), uniform(0.5, 8)),
  divisions: fc.tuple(fc.integer({ min: 1, max: 6 }), fc.integer({ min: 1, max: 6 })),
}).map((o) => createGrid2D(o));

/** `count` points inside the grid, from fractions (0..1 of each side, both edges included). */
function pointsIn(grid: Grid2D, fractions: Array<[number, number]>): Float64Array {
  const out = new Float64Array(fractions.length * 2);
  fractions.forEach(([a, b], k) => {
    out[2 * k] = grid.origin[0] + a * grid.size[0];
    out[2 * k + 1] = grid.origin[1] + b * grid.size[1];
  });
  return out;
}
const fractions = fc.array(fc.tuple(uniform(0, 1), uniform(0, 1)), { minLength: 1, maxLength: 20 });

describe('deform/grid2D', () => {
  describe('createGrid2D', () => {
    it('lays the rest points out row by row, point (i, j) at index j (nx + 1) + i', () => {
      // origin (1, 2), size (4, 6), 2 x 3 cells: cells 2 wide and 2 high
      const g = createGrid2D({ origin: [1, 2], size: [4, 6], divisions: [2, 3] });
      expect(g.restPoints.length).toBe(3 * 4 * 2);
      expect(Array.from(g.restPoints.subarray(0, 6))).toEqual([1, 2, 3, 2, 5, 2]);
      // (i, j) = (1, 2) at index 2 * 3 + 1 = 7: (1 + 2, 2 + 4)
      expect(Array.from(g.restPoints.subarray(14, 16))).toEqual([3, 6]);
      // the far corner lands exactly on origin + size
      expect(Array.from(g.restPoints.subarray(22, 24))).toEqual([5, 8]);
      expect(g.divisions).toEqual([2, 3]);
    });

    it('refuses sizes that are not positive, divisions that are not whole numbers >= 1, a non-finite origin', () => {
      const ok = { origin: [0, 0] as [number, number], size: [1, 1] as [number, number], divisions: [2, 2] as [number, number] };
      expect(expectInvalidInput(() => createGrid2D({ ...ok, size: [0, 1] }), 'size[0]').code).toBe('zero-length');
      expectInvalidInput(() => createGrid2D({ ...ok, size: [1, -2] }), 'size[1]');
      expectInvalidInput(() => createGrid2D({ ...ok, size: [1, NaN] }), 'size[1]');
      expectInvalidInput(() => createGrid2D({ ...ok, divisions: [0, 2] }), 'divisions[0]');
      expectInvalidInput(() => createGrid2D({ ...ok, divisions: [2, 1.5] }), 'divisions[1]');
      expectInvalidInput(() => createGrid2D({ ...ok, origin: [Infinity, 0] }), 'origin[0]');
      expectInvalidInput(() => createGrid2D({ ...ok, origin: [0] as unknown as [number, number] }), 'origin');
    });
  });

  describe('deformByGrid2D', () => {
    it('is bilinear in the moved cell: one cell with one corner moved', () => {
      // unit square; corner (1, 1) moved to (2, 2). At (s, t): (1-s)(1-t) P00 + s(1-t) P10 + (1-s)t P01 + st P11
      const g = createGrid2D({ origin: [0, 0], size: [1, 1], divisions: [1, 1] });
      const moved = Float64Array.of(0, 0, 1, 0, 0, 1, 2, 2);
      const out = deformByGrid2D(g, moved, Float64Array.of(0.5, 0.5, 1, 0.5, 0.25, 1, 0, 0), new Float64Array(8));
      expectVecClose(out.subarray(0, 2), [0.75, 0.75], 1e-15, '(1/2, 1/2): (1,0)/4 + (0,1)/4 + (2,2)/4');
      expectVecClose(out.subarray(2, 4), [1.5, 1], 1e-15, '(1, 1/2): ((1,0) + (2,2)) / 2');
      expectVecClose(out.subarray(4, 6), [0.5, 1.25], 1e-15, '(1/4, 1): (0,1) 3/4 + (2,2) 1/4');
      expectVecClose(out.subarray(6, 8), [0, 0], 0, 'the fixed corner');
    });

    it('finds the right cell of a larger grid and leaves points outside where they are', () => {
      // 2 x 2 cells over [0, 2]^2; only the middle point (1, 1) moves, to (1.5, 1)
      const g = createGrid2D({ origin: [0, 0], size: [2, 2], divisions: [2, 2] });
      const moved = g.restPoints.slice();
      moved[2 * 4] = 1.5;
      const pts = Float64Array.of(0.5, 0.5, 1.5, 1.5, 1, 1, 2, 2, 2.0000001, 1, -1e-6, 0.5, 3, -4);
      const out = deformByGrid2D(g, moved, pts, new Float64Array(pts.length));
      // (0.5, 0.5) is the middle of cell (0, 0): its far corner moved by (0.5, 0), weight 1/4
      expectVecClose(out.subarray(0, 2), [0.625, 0.5], 1e-15, 'cell (0, 0)');
      expectVecClose(out.subarray(2, 4), [1.625, 1.5], 1e-15, 'cell (1, 1): its near corner, weight 1/4');
      expectVecClose(out.subarray(4, 6), [1.5, 1], 1e-15, 'the moved grid point itself');
      expectVecClose(out.subarray(6, 8), [2, 2], 0, 'the far corner, on the edge: inside, unmoved');
      expect(Array.from(out.subarray(8))).toEqual(Array.from(pts.subarray(8)));
    });

    it('is the identity at rest (seeded)', () => {
      fc.assert(fc.property(gridArb, fractions, (g, f) => {
        const pts = pointsIn(g, f);
        const out = deformByGrid2D(g, g.restPoints, pts, new Float64Array(pts.length));
        expect(maxDifference(out, pts)).toBeLessThanOrEqual(1e-14 * 16);
      }), seeded());
    });

    it('maps points affinely when the whole grid is moved by one affine map (bilinear is exact on affine) (seeded)', () => {
      const affine = fc.tuple(coordinate(2), coordinate(2), coordinate(2), coordinate(2), coordinate(5), coordinate(5));
      fc.assert(fc.property(gridArb, fractions, affine, (g, f, [a, b, c, d, e, h]) => {
        const map = (x: number, y: number): [number, number] => [a * x + b * y + e, c * x + d * y + h];
        const moved = new Float64Array(g.restPoints.length);
        for (let k = 0; k < moved.length; k += 2) [moved[k], moved[k + 1]] = map(g.restPoints[k]!, g.restPoints[k + 1]!);
        const pts = pointsIn(g, f);
        const out = deformByGrid2D(g, moved, pts, new Float64Array(pts.length));
        for (let k = 0; k < pts.length; k += 2) expectVecClose(out.subarray(k, k + 2), map(pts[k]!, pts[k + 1]!), 1e-12 * 64, `point ${k / 2}`);
      }), seeded());
    });

    it('is continuous across cell edges, where each side is linear between the two shared grid points (seeded)', () => {
      fc.assert(fc.property(gridArb.filter((g) => g.divisions[0] > 1), uniform(0, 1),
        fc.array(coordinate(0.4), { minLength: 50, maxLength: 50 }), (g, t, jitter) => {
          const moved = g.restPoints.map((v, k) => v + jitter[k % 50]!);
          const [nx] = g.divisions;
          const cw = g.size[0] / nx, ch = g.size[1] / g.divisions[1];
          // on the vertical line between cell columns 0 and 1, a fraction t up cell row 0
          const x = g.origin[0] + cw, y = g.origin[1] + t * ch;
          const eps = 1e-9 * cw;
          const pts = Float64Array.of(x - eps, y, x, y, x + eps, y);
          const out = deformByGrid2D(g, moved, pts, new Float64Array(6));
          // both sides agree with the edge's own interpolation (1 - t) P_1,0 + t P_1,1
          const p10 = [moved[2]!, moved[3]!], p11 = [moved[2 * (nx + 2)]!, moved[2 * (nx + 2) + 1]!];
          const edge = [(1 - t) * p10[0]! + t * p11[0]!, (1 - t) * p10[1]! + t * p11[1]!];
          for (let k = 0; k < 3; k++) expectVecClose(out.subarray(2 * k, 2 * k + 2), edge, 1e-7, `side ${k}`);
        }), seeded());
    });

    it('may write over its input (out === points)', () => {
      const g = createGrid2D({ origin: [-1, -1], size: [2, 2], divisions: [3, 2] });
      const moved = g.restPoints.map((v, k) => v + 0.1 * Math.sin(k));
      const pts = Float64Array.of(0, 0, 0.3, -0.7, 5, 5, -1, 1);
      const separate = deformByGrid2D(g, moved, pts, new Float64Array(pts.length));
      expect(deformByGrid2D(g, moved, pts, pts)).toBe(pts);
      expect(Array.from(pts)).toEqual(Array.from(separate));
    });

    it('refuses moved grid points, points or out of the wrong shape or not finite', () => {
      const g = createGrid2D({ origin: [0, 0], size: [1, 1], divisions: [1, 1] });
      const pts = Float64Array.of(0.5, 0.5);
      expectInvalidInput(() => deformByGrid2D(g, new Float64Array(6), pts, new Float64Array(2)), 'gridPoints');
      expectInvalidInput(() => deformByGrid2D(g, Float64Array.of(0, 0, 1, 0, 0, 1, 1, NaN), pts, new Float64Array(2)), 'gridPoints');
      expectInvalidInput(() => deformByGrid2D(g, g.restPoints, Float64Array.of(0.5, 0.5, 1), new Float64Array(3)), 'points');
      expectInvalidInput(() => deformByGrid2D(g, g.restPoints, Float64Array.of(0.5, Infinity), new Float64Array(2)), 'points');
      expectInvalidInput(() => deformByGrid2D(g, g.restPoints, pts, new Float64Array(4)), 'out');
      expectInvalidInput(() => deformByGrid2D({ ...g, divisions: [2, 1] }, g.restPoints, pts, new Float64Array(2)), 'grid');
    });
  });
});
