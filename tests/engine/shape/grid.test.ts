import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { axialResample, InvalidInputError, radialResample, type TriangleMesh } from '../../../src/engine/index';
import { buildTriangleGrid, castRayGrid } from '../../../src/engine/shape/grid';
import { castRay, prepareTriangles } from '../../../src/engine/shape/rays';
import { seeded } from '../../helpers/seeded';
import { cube, lathe, radialMesh, torus } from './meshes';

/** The result or the refusal's field and details, to compare the two ways of casting. */
function outcome(f: () => TriangleMesh): Float64Array | string {
  try {
    return f().positions;
  } catch (e) {
    if (!(e instanceof InvalidInputError)) throw e;
    return `${e.field} ${JSON.stringify(e.details)}`;
  }
}

describe('shape/grid', () => {
  describe('castRayGrid', () => {
    it('finds the brute force crossings of random rays through a torus, from inside and outside its box (seeded)', () => {
      const triangles = prepareTriangles(torus(2, 0.7, 40, 20).positions, torus(2, 0.7, 40, 20).indices);
      const grid = buildTriangleGrid(triangles);
      const a = new Float64Array(16), b = new Float64Array(16);
      const coordinate = fc.double({ min: -5, max: 5, noNaN: true });
      fc.assert(fc.property(fc.tuple(coordinate, coordinate, coordinate, coordinate, coordinate, coordinate), ([ox, oy, oz, dx, dy, dz]) => {
        if (Math.hypot(dx, dy, dz) < 1e-3) return;
        const n = castRay(triangles, ox, oy, oz, dx, dy, dz, 1e-12, 1e-9, a);
        const m = castRayGrid(grid, ox, oy, oz, dx, dy, dz, 1e-12, 1e-9, b);
        expect(m).toBe(n);
        // the same crossings; the one kept of a merged pair may differ by the merge distance
        for (let i = 0; i < Math.min(n, 16); i++) expect(Math.abs(a[i]! - b[i]!)).toBeLessThanOrEqual(1e-9);
      }), seeded(300));
    });

    it('casts axis-aligned rays (a zero direction component) through a cube the same way', () => {
      const triangles = prepareTriangles(cube(1).positions, cube(1).indices);
      const grid = buildTriangleGrid(triangles);
      const hits = new Float64Array(4);
      // from (0.25, 0, 0) along +x: the face x = 1 at 0.75; along -y from (0, 3, 0): y = 1 at 2, y = -1 at 4
      expect(castRayGrid(grid, 0.25, 0, 0, 1, 0, 0, 1e-12, 1e-9, hits)).toBe(1);
      expect(hits[0]).toBeCloseTo(0.75, 15);
      expect(castRayGrid(grid, 0, 3, 0, 0, -1, 0, 1e-12, 1e-9, hits)).toBe(2);
      expect(Array.from(hits.subarray(0, 2))).toEqual([2, 4]);
      expect(castRayGrid(grid, 0, 3, 0, 0, 1, 0, 1e-12, 1e-9, hits)).toBe(0);
    });
  });

  describe('radialResample and axialResample with and without the grid', () => {
    it('agree on results and refusals for random centers in random blobs (seeded)', () => {
      const c = fc.double({ min: -0.8, max: 0.8, noNaN: true });
      fc.assert(fc.property(fc.tuple(c, c, c), fc.double({ min: -0.5, max: 0.5, noNaN: true }), ([x, y, z], a) => {
        const mesh = radialMesh((u, v, w) => 1 + a * Math.sin(3 * u + 2 * w) * v, 16, 24);
        const options = { latitudes: 7, longitudes: 11 };
        const grid = outcome(() => radialResample(mesh, [x, y, z], options));
        const brute = outcome(() => radialResample(mesh, [x, y, z], { ...options, spatialIndex: false }));
        if (typeof grid === 'string' || typeof brute === 'string') expect(grid).toEqual(brute);
        else for (let i = 0; i < grid.length; i++) expect(Math.abs(grid[i]! - brute[i]!)).toBeLessThanOrEqual(1e-8);
        const vase = lathe([0, 1, 2], [1, 1.5 + a, 1], 12);
        const axial = { axis: [[x, y, 0.2], [0, 0, 1.8]], orientation: [1, 0, 0], slices: 4, rays: 7 };
        const g2 = outcome(() => axialResample(vase, axial));
        const b2 = outcome(() => axialResample(vase, { ...axial, spatialIndex: false }));
        if (typeof g2 === 'string' || typeof b2 === 'string') expect(g2).toEqual(b2);
        else for (let i = 0; i < g2.length; i++) expect(Math.abs(g2[i]! - b2[i]!)).toBeLessThanOrEqual(1e-8);
      }), seeded(60));
    });
  });
});
