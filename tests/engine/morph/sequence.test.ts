import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { gridAtTime, interpolateGrid, uniformMeshGrid, warpImageByMesh } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { blank, gradient, paint } from './images';

const values = (n: number) => fc.array(fc.double({ min: -50, max: 50, noNaN: true }), { minLength: n, maxLength: n }).map((a) => Float64Array.from(a));

describe('morph/sequence', () => {
  describe('gridAtTime', () => {
    it('passes through every key at its time, and holds the end keys outside (seeded)', () => {
      fc.assert(fc.property(fc.array(values(6), { minLength: 1, maxLength: 5 }), (grids) => {
        const keys = grids.map((points, k) => ({ time: 0.5 * k * k + k, points }));
        return keys.every((key) => gridAtTime(keys, key.time).every((v, i) => v === key.points[i]))
          && gridAtTime(keys, -3).every((v, i) => v === keys[0]!.points[i])
          && gridAtTime(keys, 1e3).every((v, i) => v === keys[keys.length - 1]!.points[i]);
      }), seeded());
    });

    it('is linear for two keys (the reflected ends make Catmull-Rom a line): as interpolateGrid', () => {
      // p0 = 2 p1 - p2, p3 = 2 p2 - p1: c2 = (4 p1 - 2 p2 - 5 p1 + 4 p2 - 2 p2 + p1) / 2 = 0, c3 = 0, c1 = p2 - p1
      const a = Float64Array.of(0, 1, 2, 3), b = Float64Array.of(4, -1, 2, 9);
      const keys = [{ time: 1, points: a }, { time: 3, points: b }];
      const got = gridAtTime(keys, 1.5);
      const expected = interpolateGrid(a, b, 0.25, new Float64Array(4));
      got.forEach((v, i) => expect(v).toBeCloseTo(expected[i]!, 14));
    });

    it('is the Catmull-Rom value between inner keys (by hand) and keeps coordinates all keys share exactly', () => {
      // keys 0, 1, 4, 9 (x = k^2) at times 0..3; between keys 1 and 2 at s = 1/2:
      // 1 + (1/2)(1/2)[(4 - 0) + (1/2)((0 - 5 + 16 - 9) + (1/2)(-0 + 3 - 12 + 9))] = 1 + (1/4)(4 + 1) = 2.25 = 1.5^2
      const keys = [0, 1, 4, 9].map((x, k) => ({ time: k, points: Float64Array.of(x, 0.1) }));
      const got = gridAtTime(keys, 1.5);
      expect(got[0]).toBeCloseTo(2.25, 14);
      expect(got[1]).toBe(0.1);
    });

    it('makes grids the mesh warp takes: border points stay on the border', () => {
      const W = 24, H = 16, g = uniformMeshGrid([2, 2], W, H);
      const keys = [0, 1, 2].map((k) => { const p = Float64Array.from(g); p[8] += 2 * k; p[9] -= k; return { time: k, points: p }; });
      const mid = gridAtTime(keys, 0.7);
      expect(() => warpImageByMesh(paint(W, H, gradient(W, H)), g, mid, [2, 2], blank(W, H))).not.toThrow();
      expect(mid[4]).toBe(W);                              // point (2, 0): x on the right border
    });

    it('refuses no keys, keys of other lengths, times not increasing, NaN, with the field named', () => {
      const p = Float64Array.of(1, 2);
      expectInvalidInput(() => gridAtTime([], 0), 'keys');
      expectInvalidInput(() => gridAtTime([{ time: 0, points: p }, { time: 1, points: Float64Array.of(1) }], 0), 'keys[1].points');
      expectInvalidInput(() => gridAtTime([{ time: 0, points: p }, { time: 0, points: p }], 0), 'keys[1].time');
      expectInvalidInput(() => gridAtTime([{ time: 0, points: Float64Array.of(NaN, 1) }], 0), 'keys[0].points');
      expectInvalidInput(() => gridAtTime([{ time: 0, points: p }], NaN), 'time');
      expectInvalidInput(() => gridAtTime([{ time: 0, points: p }], 0, new Float64Array(3)), 'out');
    });
  });
});
