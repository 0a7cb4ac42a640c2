import { describe, expect, it } from 'vitest';
import { meshSourcePoints, uniformMeshGrid, warpImageByMesh } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { blank, paint } from './images';

/** A 3 x 3 grid over W x H with its interior points moved by the given offsets (pixels). */
function moved(W: number, H: number, offsets: Array<[number, number]>): Float64Array {
  const g = uniformMeshGrid([3, 3], W, H);
  [[1, 1], [2, 1], [1, 2], [2, 2]].forEach(([i, j], n) => { g[2 * (j! * 4 + i!)] += offsets[n]![0]; g[2 * (j! * 4 + i!) + 1] += offsets[n]![1]; });
  return g;
}

describe('morph/meshMap', () => {
  describe('meshSourcePoints', () => {
    it('is the identity for equal grids', () => {
      const W = 60, H = 45, g = moved(W, H, [[4, -3], [-2, 2], [3, 3], [-4, -1]]);
      const points = Float64Array.from([0.5, 0.5, 12.25, 30.75, 59.5, 44.5, 30, 22]);
      const out = meshSourcePoints(g, g, [3, 3], W, H, points, new Float64Array(points.length));
      for (let k = 0; k < points.length; k++) expect(Math.abs(out[k]! - points[k]!)).toBeLessThan(1e-9);
    });

    it('is where warpImageByMesh takes each pixel from: a picture of its own coordinates warped reads them back to 0.3 px', () => {
      // R = x / W and G = y / H: the warped picture's pixel holds the input point it came from, to within what area
      // resampling a step function does: where the map stretches (scale w < 1) an output pixel inside one input pixel takes
      // that pixel's value, which is up to (1 - w) / 2 pixels from the point's own (here w >= 0.6 or so)
      const W = 96, H = 72, from = moved(W, H, [[5, -4], [-3, 3], [4, 2], [-5, -3]]), to = moved(W, H, [[-4, 3], [2, -4], [-3, -2], [5, 4]]);
      const img = paint(W, H, (x, y) => [x / W, y / H, 0, 1]);
      const out = warpImageByMesh(img, from, to, [3, 3], blank(W, H));
      const centres: number[] = [];
      for (let j = 4; j < H - 4; j += 3) for (let i = 4; i < W - 4; i += 3) centres.push(i + 0.5, j + 0.5);
      const source = meshSourcePoints(from, to, [3, 3], W, H, Float64Array.from(centres), new Float64Array(centres.length));
      let worst = 0, moves = 0;
      for (let k = 0; k < centres.length; k += 2) {
        const i = centres[k]! - 0.5, j = centres[k + 1]! - 0.5, p = 4 * (j * W + i);
        worst = Math.max(worst, Math.abs(out.data[p]! * W - source[k]!), Math.abs(out.data[p + 1]! * H - source[k + 1]!));
        moves = Math.max(moves, Math.hypot(source[k]! - centres[k]!, source[k + 1]! - centres[k + 1]!));
      }
      expect(moves).toBeGreaterThan(4);          // the map moves points by pixels
      expect(worst).toBeLessThan(0.3);           // and the warp agrees with it to a part of one
    });

    it('refuses bad grids and points with the field named', () => {
      const g = uniformMeshGrid([2, 2], 10, 10);
      expectInvalidInput(() => meshSourcePoints(g, uniformMeshGrid([2, 2], 11, 10), [2, 2], 10, 10, new Float64Array(2), new Float64Array(2)), 'to');
      expectInvalidInput(() => meshSourcePoints(g, g, [2, 2], 10, 10, Float64Array.from([1, Number.NaN]), new Float64Array(2)), 'points');
      expectInvalidInput(() => meshSourcePoints(g, g, [2, 2], 10, 10, new Float64Array(2), new Float64Array(4)), 'out');
    });
  });
});
