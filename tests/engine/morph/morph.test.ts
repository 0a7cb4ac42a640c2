import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  interpolateLines, morphImages, uniformMeshGrid, warpImageByFeatures, warpImageByMesh, type FeatureLine, type MorphSetup,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { blank, checker, disc, gradient, maxPixelDifference, meanChannel, paint } from './images';

const line = (px: number, py: number, qx: number, qy: number): FeatureLine => ({ p: [px, py], q: [qx, qy] });
const W = 32, H = 24;
const A = paint(W, H, disc(10, 12, 5)), B = paint(W, H, disc(20, 12, 5));
const linesA = [line(10, 7, 10, 17), line(5, 12, 15, 12)];
const linesB = linesA.map((l) => line(l.p[0] + 10, l.p[1], l.q[0] + 10, l.q[1]));     // the same, 10 to the right
const features: MorphSetup = { kind: 'features', linesA, linesB, a: 1, b: 2, p: 0.5 };

describe('morph/morph', () => {
  describe('morphImages', () => {
    it('gives A at t = 0 and B at t = 1, for lines and for meshes', () => {
      const g = uniformMeshGrid([3, 2], W, H), moved = Float64Array.from(g);
      moved[2 * (4 + 1)] += 3; moved[2 * (4 + 1) + 1] -= 2;                      // point (1, 1) moved
      const mesh: MorphSetup = { kind: 'mesh', grid: [3, 2], gridA: g, gridB: moved };
      for (const setup of [features, mesh]) {
        expect(maxPixelDifference(morphImages(A, B, setup, 0, blank(W, H)), A)).toBe(0);
        expect(maxPixelDifference(morphImages(A, B, setup, 1, blank(W, H)), B)).toBe(0);
      }
    });

    it('meets halfway: a disc at x = 10 and one at x = 20, lines 10 apart, make a disc at x = 15 at t = 1/2', () => {
      // the lines at t = 1/2 are A's moved by (5, 0): A is shifted right by 5 whole pixels, B left by 5, both
      // are the disc at (15, 12), and (1/2) D + (1/2) D = D
      const out = morphImages(A, B, features, 0.5, blank(W, H));
      expect(maxPixelDifference(out, paint(W, H, disc(15, 12, 5)))).toBeLessThan(1e-6);
    });

    it('is the two feature warps to the interpolated lines, cross-dissolved (shared weights change nothing; seeded)', () => {
      const a = paint(W, H, gradient(W, H)), b = paint(W, H, checker(4));
      const c = (bound: number) => fc.double({ min: 0, max: bound, noNaN: true });
      const lineArb = fc.tuple(c(W), c(H), c(W), c(H)).filter(([x, y, u, v]) => Math.hypot(u - x, v - y) > 1).map(([x, y, u, v]) => line(x, y, u, v));
      fc.assert(fc.property(fc.array(fc.tuple(lineArb, lineArb), { minLength: 1, maxLength: 4 }), fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        (pairs, t) => {
          const la = pairs.map((p) => p[0]), lb = pairs.map((p) => p[1]), mid = interpolateLines(la, lb, t);
          if (mid.some((l) => Math.hypot(l.q[0] - l.p[0], l.q[1] - l.p[1]) < 1e-3)) return true;
          const options = { a: 0.5, b: 1.5, p: 0.7 };
          const wa = warpImageByFeatures(a, la, mid, options, blank(W, H)), wb = warpImageByFeatures(b, lb, mid, options, blank(W, H));
          const expected = blank(W, H);
          for (let k = 0; k < expected.data.length; k++) expected.data[k] = (1 - t) * wa.data[k]! + t * wb.data[k]!;
          const out = morphImages(a, b, { kind: 'features', linesA: la, linesB: lb, ...options }, t, blank(W, H));
          return maxPixelDifference(out, expected) < 1e-6;
        }), seeded(25));
    });

    it('leaves out, at that t only, a pair whose interpolated line has no length', () => {
      // a line turned end for end: at t = 1/2 both ends are at (16, 12)
      const setup: MorphSetup = { kind: 'features', linesA: [line(8, 12, 24, 12)], linesB: [line(24, 12, 8, 12)], a: 1, b: 2, p: 0 };
      // no pair left: both warps are the identity, the result the plain dissolve (A + B) / 2
      const out = morphImages(A, B, setup, 0.5, blank(W, H));
      const dissolve = blank(W, H);
      for (let k = 0; k < dissolve.data.length; k++) dissolve.data[k] = (A.data[k]! + B.data[k]!) / 2;
      expect(maxPixelDifference(out, dissolve)).toBeLessThan(1e-7);
    });

    it('with meshes, warps both to the interpolated grid and dissolves; equal grids are a plain dissolve; the mean is kept', () => {
      const g = uniformMeshGrid([4, 3], W, H);
      const a = paint(W, H, gradient(W, H)), b = paint(W, H, checker(3));
      const out = morphImages(a, b, { kind: 'mesh', grid: [4, 3], gridA: g, gridB: g }, 0.25, blank(W, H));
      const dissolve = blank(W, H);
      for (let k = 0; k < dissolve.data.length; k++) dissolve.data[k] = 0.75 * a.data[k]! + 0.25 * b.data[k]!;
      expect(maxPixelDifference(out, dissolve)).toBeLessThan(1e-6);
      // a grid point moved: the same as the two mesh warps to the grid halfway, dissolved
      const moved = Float64Array.from(g);
      moved[2 * (5 + 1)] += 4; moved[2 * (5 + 1) + 1] += 2;                     // point (1, 1) of a 4 x 3 grid
      const half = Float64Array.from(g, (v, k) => (v + moved[k]!) / 2);
      const wa = warpImageByMesh(a, g, half, [4, 3], blank(W, H)), wb = warpImageByMesh(b, moved, half, [4, 3], blank(W, H));
      const m = morphImages(a, b, { kind: 'mesh', grid: [4, 3], gridA: g, gridB: moved }, 0.5, blank(W, H));
      for (let k = 0; k < m.data.length; k++) expect(Math.abs(m.data[k]! - (wa.data[k]! + wb.data[k]!) / 2)).toBeLessThan(1e-6);
      // a flat image morphed to itself by any grids stays flat: its mean is kept
      const flat = paint(W, H, () => [0.3, 0.3, 0.3, 1]);
      expect(meanChannel(morphImages(flat, flat, { kind: 'mesh', grid: [4, 3], gridA: g, gridB: moved }, 0.4, blank(W, H)), 0)).toBeCloseTo(0.3, 6);
    });

    it('may write the mesh morph over either input', () => {
      const g = uniformMeshGrid([2, 2], W, H), moved = Float64Array.from(g);
      moved[8] += 3;
      const setup: MorphSetup = { kind: 'mesh', grid: [2, 2], gridA: g, gridB: moved };
      const expected = morphImages(A, B, setup, 0.3, blank(W, H));
      const a2 = paint(W, H, disc(10, 12, 5)), b2 = paint(W, H, disc(20, 12, 5));
      expect(maxPixelDifference(morphImages(a2, B, setup, 0.3, a2), expected)).toBe(0);
      expect(maxPixelDifference(morphImages(A, b2, setup, 0.3, b2), expected)).toBe(0);
    });

    it('refuses images of other sizes, a bad t, unmatched lines or grids, a zero-length line, with the field named', () => {
      expectInvalidInput(() => morphImages(A, blank(W, H + 1), features, 0.5, blank(W, H)), 'b');
      expect(expectInvalidInput(() => morphImages(A, B, features, NaN, blank(W, H)), 't').code).toBe('not-finite');
      expectInvalidInput(() => morphImages(A, B, features, 1.5, blank(W, H)), 't');
      expectInvalidInput(() => morphImages(A, B, { ...features, linesB: linesB.slice(1) } as MorphSetup, 0.5, blank(W, H)), 'linesB');
      expect(expectInvalidInput(() => morphImages(A, B, { ...features, linesA: [line(1, 1, 1, 1), linesA[1]!] } as MorphSetup, 0.5, blank(W, H)),
        'linesA[0]').code).toBe('zero-length');
      expectInvalidInput(() => morphImages(A, B, { ...features, a: -1 } as MorphSetup, 0.5, blank(W, H)), 'a');
      expectInvalidInput(() => morphImages(A, B, features, 0.5, A), 'out');
      const g = uniformMeshGrid([2, 2], W, H);
      expectInvalidInput(() => morphImages(A, B, { kind: 'mesh', grid: [2, 2], gridA: g, gridB: uniformMeshGrid([2, 3], W, H) }, 0.5, blank(W, H)), 'gridB');
      expectInvalidInput(() => morphImages(A, B, { kind: 'mesh', grid: [2, 2], gridA: uniformMeshGrid([2, 2], W + 1, H), gridB: g }, 0.5, blank(W, H)), 'gridA');
      expectInvalidInput(() => morphImages(A, B, { kind: 'warp' } as unknown as MorphSetup, 0.5, blank(W, H)), 'setup.kind');
    });

    it('takes the dissolve apart from t: dissolve 0 is A warped to the in-between, 1 is B warped, for lines and meshes', () => {
      // at t = 1/2 A's features move 5 right and B's 5 left: either warp alone is the disc at x = 15
      const mid = paint(W, H, disc(15, 12, 5));
      for (const dissolve of [0, 1, 0.3]) expect(maxPixelDifference(morphImages(A, B, features, 0.5, blank(W, H), { dissolve }), mid)).toBeLessThan(1e-6);
      // t = 0 with dissolve 1: B warped onto A's lines is A's disc
      expect(maxPixelDifference(morphImages(A, B, features, 0, blank(W, H), { dissolve: 1 }), A)).toBeLessThan(1e-6);
      const g = uniformMeshGrid([2, 2], W, H);
      const plain = morphImages(A, B, { kind: 'mesh', grid: [2, 2], gridA: g, gridB: g }, 0.5, blank(W, H), { dissolve: 0.25 });
      // equal grids: a plain dissolve, 3/4 A + 1/4 B at the middle of A's disc
      expect(plain.data[4 * (12 * W + 10)]!).toBeCloseTo(0.75, 6);
      expectInvalidInput(() => morphImages(A, B, features, 0.5, blank(W, H), { dissolve: 1.5 }), 'dissolve');
      expectInvalidInput(() => morphImages(A, B, features, 0.5, blank(W, H), { dissolve: Number.NaN }), 'dissolve');
    });
  });
});
