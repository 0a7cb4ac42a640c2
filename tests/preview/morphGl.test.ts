import { describe, expect, it } from 'vitest';
import { featureSourcePoint, uniformMeshGrid, type FeatureLine } from '../../src/engine/index';
import { comparePictures, scaleSetup } from '../../src/preview/layers/morph';
import { gridSurface, packGpuLines, SUB } from '../../src/preview/morphGl';

const line = (px: number, py: number, qx: number, qy: number): FeatureLine => ({ p: [px, py], q: [qx, qy] });

describe('preview/morphGl', () => {
  describe('gridSurface', () => {
    it('passes through every grid point, and an evenly spaced grid gives an evenly spaced lattice', () => {
      const g = uniformMeshGrid([3, 2], 60, 40), moved = Float64Array.from(g);
      moved[2 * (4 + 1)] += 5; moved[2 * (4 + 1) + 1] -= 3;                     // point (1, 1)
      const s = gridSurface(moved, 3, 2), W = 3 * SUB + 1;
      for (let j = 0; j <= 2; j++) for (let i = 0; i <= 3; i++) {
        const k = 2 * (j * SUB * W + i * SUB);
        expect([s[k], s[k + 1]]).toEqual([Math.fround(moved[2 * (j * 4 + i)]!), Math.fround(moved[2 * (j * 4 + i) + 1]!)]);
      }
      const flat = gridSurface(g, 3, 2);
      for (let v = 0; v < flat.length / 2; v++) {
        const I = v % W, J = Math.floor(v / W);
        expect(flat[2 * v]).toBeCloseTo((60 * I) / (3 * SUB), 4);
        expect(flat[2 * v + 1]).toBeCloseTo((40 * J) / (2 * SUB), 4);
      }
    });
  });

  describe('packGpuLines', () => {
    it('lays out each pair as the shader reads it; the sum it makes is featureSourcePoint', () => {
      const mid = [line(10, 10, 30, 12), line(5, 40, 5, 20)], la = [line(12, 8, 33, 15), line(7, 38, 4, 18)], lb = [line(9, 11, 28, 10), line(6, 42, 8, 22)];
      const out = new Float32Array(40), n = packGpuLines(mid, la, lb, 0.5, out);
      expect(n).toBe(2);
      // the shader's sum (morphGl.ts featureFragment), written here in doubles from the packed numbers, at a few points
      const a = 2, b = 1.5;
      for (const [x, y] of [[15.5, 20.5], [2.5, 2.5], [40.5, 30.5]] as const) {
        let ws = 0, ax = 0, ay = 0;
        for (let i = 0; i < n; i++) {
          const o = 20 * i, [px, py, dx, dy, inv2, inv1, lenP] = Array.from(out.subarray(o, o + 7)), sa = out.subarray(o + 8, o + 12), nA = out.subarray(o + 16, o + 18);
          const ex = x - px!, ey = y - py!, u = (ex * dx! + ey * dy!) * inv2!, v = (ey * dx! - ex * dy!) * inv1!;
          const dist = u < 0 ? Math.hypot(ex, ey) : u > 1 ? Math.hypot(ex - dx!, ey - dy!) : Math.abs(v);
          const w = Math.pow(lenP! / (a + dist), b);
          ws += w; ax += w * (sa[0]! + u * sa[2]! + v * nA[0]! - x); ay += w * (sa[1]! + u * sa[3]! + v * nA[1]! - y);
        }
        const want = featureSourcePoint(x, y, mid, la, { a, b, p: 0.5 });
        expect(x + ax / ws).toBeCloseTo(want[0]!, 3);                              // Float32 numbers: 1e-3 of a pixel
        expect(y + ay / ws).toBeCloseTo(want[1]!, 3);
      }
    });
  });
});

describe('preview/layers/morph', () => {
  describe('comparePictures', () => {
    it('counts levels per channel, the share over one level, and that share away from edges', () => {
      const W = 4, H = 4, cpu = new Uint8Array(4 * W * H).fill(100), gpu = Uint8Array.from(cpu);
      gpu[4 * (1 * W + 1)] = 103;                                                // an interior pixel 3 levels off, in a flat area
      gpu[4 * (3 * W + 3) + 1] = 101;                                            // a corner pixel 1 level off
      const c = comparePictures(gpu, cpu, W, H);
      expect([c.maxDiff, c.overOne, c.overOneSmooth]).toEqual([3, 1 / 16, 1 / 4]);   // 4 interior pixels, flat
      expect(c.meanDiff).toBeCloseTo(4 / 64, 12);
    });
  });

  describe('scaleSetup', () => {
    it('scales grid points and line ends by (sx, sy)', () => {
      const s = scaleSetup({ kind: 'features', linesA: [line(1, 2, 3, 4)], linesB: [line(5, 6, 7, 8)], a: 1, b: 1, p: 0 }, 2, 3);
      expect(s.kind === 'features' && [s.linesA[0], s.linesB[0]]).toEqual([line(2, 6, 6, 12), line(10, 18, 14, 24)]);
      const m = scaleSetup({ kind: 'mesh', grid: [1, 1], gridA: Float64Array.from([0, 0, 4, 0, 0, 4, 4, 4]), gridB: Float64Array.from([0, 0, 4, 0, 0, 4, 4, 4]) }, 2, 3);
      expect(m.kind === 'mesh' && Array.from(m.gridA)).toEqual([0, 0, 8, 0, 0, 12, 8, 12]);
    });
  });
});
