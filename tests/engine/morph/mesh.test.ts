import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { uniformMeshGrid, warpImageByMesh, type Image2D } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { blank, checker, disc, gradient, maxPixelDifference, paint } from './images';

/** A uniform grid with its interior points moved by fractions in (-0.4, 0.4) of a cell: still increasing. */
function jittered(cols: number, rows: number, W: number, H: number, jitter: number[]): Float64Array {
  const g = uniformMeshGrid([cols, rows], W, H);
  let n = 0;
  for (let j = 1; j < rows; j++) {
    for (let i = 1; i < cols; i++) {
      const k = 2 * (j * (cols + 1) + i);
      g[k] += jitter[n++ % jitter.length]! * (W / cols);
      g[k + 1] += jitter[n++ % jitter.length]! * (H / rows);
    }
  }
  return g;
}
const jitterArb = fc.array(fc.double({ min: -0.4, max: 0.4, noNaN: true }), { minLength: 1, maxLength: 40 });

function channelAt(img: Image2D, i: number, j: number, c = 0): number {
  return img.data[4 * (j * img.width + i) + c]!;
}

describe('morph/mesh', () => {
  describe('warpImageByMesh', () => {
    it('gives the image back unchanged for equal grids, uniform or not, to 1e-6 (seeded)', () => {
      const W = 40, H = 30, img = paint(W, H, gradient(W, H)), board = paint(W, H, checker(3));
      const g = uniformMeshGrid([4, 3], W, H);
      expect(maxPixelDifference(warpImageByMesh(img, g, g, [4, 3], blank(W, H)), img)).toBeLessThan(1e-6);
      fc.assert(fc.property(fc.integer({ min: 1, max: 6 }), fc.integer({ min: 1, max: 6 }), jitterArb, (cols, rows, jitter) => {
        const grid = jittered(cols, rows, W, H, jitter);
        return maxPixelDifference(warpImageByMesh(board, grid, grid, [cols, rows], blank(W, H)), board) < 1e-6;
      }), seeded(40));
    });

    it('compresses by 2 by area: a box filter of pixel pairs, the mean kept, a 1-pixel checkerboard grey (no aliasing)', () => {
      // x: from 0, 16, 32, 48, 64 and to 0, 8, 16, 24, 64. Catmull-Rom segments 0 and 1 of `to` use the points
      // (-8), 0, 8, 16, 24 (reflected end), evenly spaced: x_to(k) = 8 k there, and x_from(k) = 16 k, so output
      // [0, 16) comes from [0, 32) at twice the rate: out(c) = (in(2c) + in(2c + 1)) / 2. y: the grids agree.
      const W = 64, H = 6, cols = 4, rows = 1;
      const from = uniformMeshGrid([cols, rows], W, H), to = Float64Array.from(from);
      [0, 8, 16, 24, 64].forEach((x, i) => { to[2 * i] = x; to[2 * (cols + 1 + i)] = x; });
      const img = paint(W, H, (x, y) => [(Math.sin(x * 1.7) + 1) / 2, x / W, y / H, 1]);
      const out = warpImageByMesh(img, from, to, [cols, rows], blank(W, H));
      let worst = 0;
      for (let j = 0; j < H; j++) {
        let meanOut = 0, meanIn = 0;
        for (let c = 0; c < 16; c++) {
          for (let ch = 0; ch < 4; ch++) {
            const box = (channelAt(img, 2 * c, j, ch) + channelAt(img, 2 * c + 1, j, ch)) / 2;   // brute-force box filter
            worst = Math.max(worst, Math.abs(channelAt(out, c, j, ch) - box));
          }
          meanOut += channelAt(out, c, j) / 16;
        }
        for (let c = 0; c < 32; c++) meanIn += channelAt(img, c, j) / 32;
        expect(meanOut).toBeCloseTo(meanIn, 6);
      }
      expect(worst).toBeLessThan(1e-6);
      const board = paint(W, H, checker(1));
      const grey = warpImageByMesh(board, from, to, [cols, rows], blank(W, H));
      for (let c = 0; c < 16; c++) expect(channelAt(grey, c, 2)).toBeCloseTo(0.5, 6);
    });

    it('compresses down the columns the same way (the y pass)', () => {
      const W = 5, H = 64, cols = 1, rows = 4;
      const from = uniformMeshGrid([cols, rows], W, H), to = Float64Array.from(from);
      [0, 8, 16, 24, 64].forEach((y, j) => { to[2 * (j * 2) + 1] = y; to[2 * (j * 2 + 1) + 1] = y; });
      const img = paint(W, H, (x, y) => [(Math.cos(y * 2.3) + 1) / 2, y / H, x / W, 1]);
      const out = warpImageByMesh(img, from, to, [cols, rows], blank(W, H));
      for (let i = 0; i < W; i++) {
        for (let r = 0; r < 16; r++) {
          const box = (channelAt(img, i, 2 * r) + channelAt(img, i, 2 * r + 1)) / 2;
          expect(Math.abs(channelAt(out, i, r) - box)).toBeLessThan(1e-6);
        }
      }
    });

    it('leaves no holes: a constant image stays constant under any grid pair (seeded)', () => {
      const W = 32, H = 24;
      const flat = paint(W, H, () => [0.25, 0.5, 0.75, 1]);
      fc.assert(fc.property(fc.integer({ min: 1, max: 5 }), fc.integer({ min: 1, max: 5 }), jitterArb, jitterArb, (cols, rows, ja, jb) => {
        const out = warpImageByMesh(flat, jittered(cols, rows, W, H, ja), jittered(cols, rows, W, H, jb), [cols, rows], blank(W, H));
        return maxPixelDifference(out, flat) < 1e-6;
      }), seeded(40));
    });

    it('moves content at `from` to `to`: a disc at the moved grid point follows it', () => {
      // 2 x 2 grid over 64 x 64; the centre point moves from (32, 32) to (40, 26)
      const W = 64, H = 64, from = uniformMeshGrid([2, 2], W, H), to = Float64Array.from(from);
      to[8] = 40; to[9] = 26;                                   // point (1, 1) at 2 (1 x 3 + 1) = 8
      const out = warpImageByMesh(paint(W, H, disc(32, 32, 4)), from, to, [2, 2], blank(W, H));
      let m = 0, mx = 0, my = 0;
      for (let j = 0; j < H; j++) for (let i = 0; i < W; i++) { const v = channelAt(out, i, j); m += v; mx += v * (i + 0.5); my += v * (j + 0.5); }
      expect(Math.abs(mx / m - 40)).toBeLessThan(1);
      expect(Math.abs(my / m - 26)).toBeLessThan(1);
      expect(channelAt(out, 40, 26)).toBeGreaterThan(0.99);      // the pixel at the new centre is inside the disc
      expect(channelAt(out, 32, 33)).toBeLessThan(0.01);         // and the old centre is empty
    });

    it('may write over its input', () => {
      const W = 16, H = 16, g = uniformMeshGrid([2, 2], W, H), to = Float64Array.from(g);
      to[8] = 10; to[9] = 7;
      const img = paint(W, H, gradient(W, H)), copy = paint(W, H, gradient(W, H));
      const expected = warpImageByMesh(img, g, to, [2, 2], blank(W, H));
      warpImageByMesh(copy, g, to, [2, 2], copy);
      expect(maxPixelDifference(copy, expected)).toBe(0);
    });

    it('refuses grids of another size, off the border, not increasing, NaN, and bad grid sizes, with the field named', () => {
      const W = 16, H = 16, img = paint(W, H, gradient(W, H)), g = uniformMeshGrid([2, 2], W, H);
      expectInvalidInput(() => warpImageByMesh(img, g, uniformMeshGrid([3, 2], W, H), [2, 2], blank(W, H)), 'to');
      expectInvalidInput(() => warpImageByMesh(img, g, g, [0, 2], blank(W, H)), 'grid[0]');
      expectInvalidInput(() => warpImageByMesh(img, g, g, [2, 2.5], blank(W, H)), 'grid[1]');
      const off = Float64Array.from(g); off[3] = 3;              // point (1, 0): y = 3, not on the top border
      expect(expectInvalidInput(() => warpImageByMesh(img, off, g, [2, 2], blank(W, H)), 'from').message).toContain('top border');
      const fold = Float64Array.from(g); fold[8] = 17;           // point (1, 1) right of the right border
      expect(expectInvalidInput(() => warpImageByMesh(img, g, fold, [2, 2], blank(W, H)), 'to').message).toContain('increase');
      const nan = Float64Array.from(g); nan[9] = NaN;
      expect(expectInvalidInput(() => warpImageByMesh(img, g, nan, [2, 2], blank(W, H)), 'to').code).toBe('not-finite');
      expectInvalidInput(() => warpImageByMesh(img, g, g, [2, 2], blank(W, 3)), 'out');
      expectInvalidInput(() => warpImageByMesh(img, Array.from(g) as unknown as Float64Array, g, [2, 2], blank(W, H)), 'from');
    });
  });
});
