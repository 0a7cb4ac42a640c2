import { describe, expect, it } from 'vitest';
import { meshPassCrossings, uniformMeshGrid, warpImageByMesh, type Image2D } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { blank, checker, paint } from './images';

/** A 3 x 3 grid over W x H with its interior points moved by the given offsets (pixels). */
function moved(W: number, H: number, offsets: Array<[number, number]>): Float64Array {
  const g = uniformMeshGrid([3, 3], W, H);
  [[1, 1], [2, 1], [1, 2], [2, 2]].forEach(([i, j], n) => { g[2 * (j! * 4 + i!)] += offsets[n]![0]; g[2 * (j! * 4 + i!) + 1] += offsets[n]![1]; });
  return g;
}

/**
 * The passes done from the tables alone, as the GPU's shaders do them (morphGlPasses.ts), written
 * apart from the engine: on a line with crossing pairs (input, output) the map from output to
 * input is the uniform Catmull-Rom curve through them in the curve index, ends reflected; the
 * output position is found by bisection (not Newton); the mean over the preimage is the
 * integral of the step function (border pixels continued) summed pixel by pixel, not a running sum.
 */
function lineMap(table: Float64Array, C: number, L: number, b: number): number {
  const inp = (c: number) => table[2 * (C * L + c)]!, out = (c: number) => table[2 * (C * L + c) + 1]!;
  let k = 0;
  while (k < C - 2 && out(k + 1) <= b) k++;
  const cr = (f: (c: number) => number, s: number) => {
    const p1 = f(k), p2 = f(k + 1), p0 = k > 0 ? f(k - 1) : 2 * p1 - p2, p3 = k + 1 < C - 1 ? f(k + 2) : 2 * p2 - p1;
    // Catmull-Rom in its cardinal form: P(s) = p1 + s m1 + ... through the tangents (p2 - p0) / 2, (p3 - p1) / 2 (Hermite)
    const m1 = (p2 - p0) / 2, m2 = (p3 - p1) / 2, s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p1 + (s3 - 2 * s2 + s) * m1 + (-2 * s3 + 3 * s2) * p2 + (s3 - s2) * m2;
  };
  let lo = 0, hi = 1;
  if (cr(out, 0) >= b) hi = 0;
  else if (cr(out, 1) <= b) lo = 1;
  else for (let it = 0; it < 80; it++) { const m = (lo + hi) / 2; if (cr(out, m) < b) lo = m; else hi = m; }
  return cr(inp, (lo + hi) / 2);
}

function integral(value: (q: number) => number, n: number, x: number): number {
  // the step function's integral from 0 to x: pixel q covers [q, q + 1), pixel 0 continues left, n - 1 right
  if (x <= 0) return x * value(0);
  let sum = 0;
  for (let q = 0; q < n; q++) sum += value(q) * Math.max(0, Math.min(q + 1, x) - q);
  return sum + Math.max(0, x - n) * value(n - 1);
}

function passFromTable(src: Image2D, table: Float64Array, C: number, alongX: boolean): Image2D {
  const { width: W, height: H } = src, out = blank(W, H);
  const lines = alongX ? H : W, n = alongX ? W : H;
  for (let L = 0; L < lines; L++) {
    for (let b = 0; b < n; b++) {
      const x0 = lineMap(table, C, L, b), x1 = lineMap(table, C, L, b + 1);
      for (let c = 0; c < 4; c++) {
        const value = (q: number) => src.data[4 * (alongX ? L * W + q : q * W + L) + c]!;
        const mean = (integral(value, n, x1) - integral(value, n, x0)) / (x1 - x0);
        out.data[4 * (alongX ? L * W + b : b * W + L) + c] = Math.min(1, Math.max(0, mean));
      }
    }
  }
  return out;
}

describe('morph/mesh', () => {
  describe('meshPassCrossings', () => {
    it('for equal uniform grids, every crossing is where it was: input = output, on the grid lines', () => {
      const W = 40, H = 30, g = uniformMeshGrid([4, 3], W, H), { x, y } = meshPassCrossings(g, g, [4, 3], W, H);
      expect(x.length).toBe(2 * 5 * H);
      expect(y.length).toBe(2 * 4 * W);
      for (let L = 0; L < H; L++) for (let c = 0; c <= 4; c++) { expect(x[2 * (5 * L + c)]).toBeCloseTo(10 * c, 9); expect(x[2 * (5 * L + c) + 1]).toBeCloseTo(10 * c, 9); }
      for (let L = 0; L < W; L++) for (let c = 0; c <= 3; c++) { expect(y[2 * (4 * L + c)]).toBeCloseTo(10 * c, 9); expect(y[2 * (4 * L + c) + 1]).toBeCloseTo(10 * c, 9); }
    });

    it('holds all the two passes need: resampling from the tables alone gives warpImageByMesh to 1e-6', () => {
      const W = 48, H = 40, from = moved(W, H, [[3, -2], [-2, 3], [2, 2], [-3, -2]]), to = moved(W, H, [[-3, 2], [2, -3], [-2, -1], [3, 3]]);
      for (const img of [paint(W, H, checker(3)), paint(W, H, (px, py) => [px / W, py / H, Math.sin(px / 4) * 0.5 + 0.5, 1])]) {
        const want = warpImageByMesh(img, from, to, [3, 3], blank(W, H));
        const { x, y } = meshPassCrossings(from, to, [3, 3], W, H);
        const got = passFromTable(passFromTable(img, x, 4, true), y, 4, false);
        let worst = 0, moves = 0;
        for (let k = 0; k < got.data.length; k++) { worst = Math.max(worst, Math.abs(got.data[k]! - want.data[k]!)); moves = Math.max(moves, Math.abs(want.data[k]! - img.data[k]!)); }
        expect(moves).toBeGreaterThan(0.3);        // the warp changes the picture
        expect(worst).toBeLessThan(1e-6);
      }
    });

    it('refuses bad grids with the field named', () => {
      const g = uniformMeshGrid([2, 2], 10, 10);
      expectInvalidInput(() => meshPassCrossings(g, uniformMeshGrid([2, 2], 11, 10), [2, 2], 10, 10), 'to');
      expectInvalidInput(() => meshPassCrossings(Float64Array.from(g).fill(Number.NaN, 8, 9), g, [2, 2], 10, 10), 'from');
      expectInvalidInput(() => meshPassCrossings(g, g, [2, 0] as [number, number], 10, 10), 'grid[1]');
    });
  });
});
