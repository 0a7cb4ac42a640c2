import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { featureSourcePoint, sampleBilinear, warpImageByFeatures, type FeatureLine } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { blank, checker, gradient, maxPixelDifference, paint } from './images';

const line = (px: number, py: number, qx: number, qy: number): FeatureLine => ({ p: [px, py], q: [qx, qy] });
const coord = (bound: number) => fc.double({ min: -bound, max: bound, noNaN: true, noDefaultInfinity: true });
const lineArb = (bound: number) => fc.tuple(coord(bound), coord(bound), coord(bound), coord(bound))
  .filter(([a, b, c, d]) => Math.hypot(c - a, d - b) > 0.1).map(([a, b, c, d]) => line(a, b, c, d));
const OPTIONS = { a: 1, b: 2, p: 0.5 };

describe('morph/features', () => {
  describe('featureSourcePoint', () => {
    it('gives u, v about the target line and the same u, v about the source line (one pair, by hand)', () => {
      // target P (0, 0), Q (2, 0); X (1, 1): u = (1, 1).(2, 0) / 4 = 0.5, v = (1, 1).perp(2, 0) / 2 = (1, 1).(0, 2) / 2 = 1
      // source P' (1, 1), Q' (1, 5): X' = (1, 1) + 0.5 (0, 4) + 1 perp(0, 4) / 4 = (1, 1) + (0, 2) + (-1, 0) = (0, 3)
      const out = featureSourcePoint(1, 1, [line(0, 0, 2, 0)], [line(1, 1, 1, 5)], OPTIONS);
      expect(out[0]).toBeCloseTo(0, 14);
      expect(out[1]).toBeCloseTo(3, 14);
    });

    it('blends two pairs by (len^p / (a + dist))^b, dist = |v| beside a line (by hand)', () => {
      // a = 1, b = 1, p = 1: w = len / (1 + dist). X = (1, 1).
      // pair 1 as above: X1 = (0, 3), dist = |v| = 1, len 2: w1 = 2 / 2 = 1
      // pair 2: target (4, 0) -> (4, 1), the same as its source: u = (-3, 1).(0, 1) = 1 (inside [0, 1]),
      //   v = (-3, 1).(-1, 0) = 3 = dist, X2 = X; len 1: w2 = 1 / 4
      // X + (w1 (X1 - X) + w2 0) / (w1 + w2) = (1, 1) + (-1, 2) / 1.25 = (0.2, 2.6)
      const out = featureSourcePoint(1, 1, [line(0, 0, 2, 0), line(4, 0, 4, 1)], [line(1, 1, 1, 5), line(4, 0, 4, 1)], { a: 1, b: 1, p: 1 });
      expect(out[0]).toBeCloseTo(0.2, 14);
      expect(out[1]).toBeCloseTo(2.6, 14);
    });

    it('takes any b >= 0: the sqrt path (multiples of 1/2 to 4) and the general path agree with Math.pow', () => {
      // the two pairs above, a = 1, p = 0.5: w1 = (2^0.5 / (1 + 1))^b, w2 = (1 / (1 + 3))^b, source = (1, 1) + w1 / (w1 + w2) (-1, 2)
      for (const b of [0, 0.5, 1.5, 1.3, 2.7, 3.5, 4.5]) {
        const w1 = Math.pow(Math.SQRT2 / 2, b), w2 = Math.pow(0.25, b), f = w1 / (w1 + w2);
        const out = featureSourcePoint(1, 1, [line(0, 0, 2, 0), line(4, 0, 4, 1)], [line(1, 1, 1, 5), line(4, 0, 4, 1)], { a: 1, b, p: 0.5 });
        expect(out[0]).toBeCloseTo(1 - f, 13);
        expect(out[1]).toBeCloseTo(1 + 2 * f, 13);
      }
    });

    it('measures dist to the nearer end point beyond the ends of a line (by hand)', () => {
      // X = (-3, 4), a = b = p = 1. pair 1: X - P = (-3, 4): u = -6 / 4 = -1.5 < 0, so dist = |X - P| = 5,
      //   w1 = 2 / 6 = 1/3; v = (-3, 4).(0, 2) / 2 = 4: X1 = (1, 1) - 1.5 (0, 4) + 4 (-1, 0) = (-3, -5)
      // pair 2: target = source = (0, 8) -> (0, 9): X - P = (-3, -4): u = -4 < 0, dist = 5, w2 = 1 / 6, X2 = X
      // X + (1/3) (0, -9) / (1/3 + 1/6) = (-3, 4) + (0, -6) = (-3, -2)
      const out = featureSourcePoint(-3, 4, [line(0, 0, 2, 0), line(0, 8, 0, 9)], [line(1, 1, 1, 5), line(0, 8, 0, 9)], { a: 1, b: 1, p: 1 });
      expect(out[0]).toBeCloseTo(-3, 13);
      expect(out[1]).toBeCloseTo(-2, 13);
    });

    it('is the identity with no lines or with identical lines', () => {
      expect(Array.from(featureSourcePoint(3.25, -1, [], [], OPTIONS))).toEqual([3.25, -1]);
      fc.assert(fc.property(fc.array(lineArb(20), { minLength: 1, maxLength: 6 }), coord(30), coord(30), (lines, x, y) => {
        const out = featureSourcePoint(x, y, lines, lines, OPTIONS);
        return Math.abs(out[0]! - x) < 1e-11 && Math.abs(out[1]! - y) < 1e-11;
      }), seeded());
    });

    it('inverts a rigid motion of all the lines exactly: target = R source + d gives R^T (X - d) to 1e-12 (seeded)', () => {
      fc.assert(fc.property(fc.array(lineArb(10), { minLength: 1, maxLength: 6 }), fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        coord(10), coord(10), coord(10), coord(10), (source, angle, dx, dy, x, y) => {
          const c = Math.cos(angle), s = Math.sin(angle);
          const move = (px: number, py: number): [number, number] => [c * px - s * py + dx, s * px + c * py + dy];
          const target = source.map((l) => ({ p: move(l.p[0], l.p[1]), q: move(l.q[0], l.q[1]) }));
          const out = featureSourcePoint(x, y, target, source, OPTIONS);
          // R^T (X - d): u and v are unchanged by a rotation and a translation of both X and the line
          const ex = c * (x - dx) + s * (y - dy), ey = -s * (x - dx) + c * (y - dy);
          return Math.abs(out[0]! - ex) <= 1e-12 * 30 && Math.abs(out[1]! - ey) <= 1e-12 * 30;
        }), seeded());
    });

    it('refuses a zero-length line, NaN, line counts that differ and bad weights, with the field named', () => {
      const l = [line(0, 0, 1, 0)];
      expect(expectInvalidInput(() => featureSourcePoint(0, 0, [line(1, 1, 1, 1)], l, OPTIONS), 'target[0]').code).toBe('zero-length');
      expectInvalidInput(() => featureSourcePoint(0, 0, l, [line(0, NaN, 1, 0)], OPTIONS), 'source[0].p');
      expectInvalidInput(() => featureSourcePoint(0, 0, l, [], OPTIONS), 'source');
      expectInvalidInput(() => featureSourcePoint(NaN, 0, l, l, OPTIONS), 'x');
      expectInvalidInput(() => featureSourcePoint(0, 0, l, l, { a: 0, b: 1, p: 0 }), 'a');
      expectInvalidInput(() => featureSourcePoint(0, 0, l, l, { a: 1, b: -1, p: 0 }), 'b');
      expectInvalidInput(() => featureSourcePoint(0, 0, l, l, { a: 1, b: 1, p: NaN }), 'p');
      expectInvalidInput(() => featureSourcePoint(0, 0, [{ p: [0, 0] } as unknown as FeatureLine], l, OPTIONS), 'target[0].q');
    });
  });

  describe('warpImageByFeatures', () => {
    const W = 24, H = 16;
    const img = paint(W, H, gradient(W, H));

    it('gives the image back for identical lines (seeded)', () => {
      fc.assert(fc.property(fc.array(lineArb(30), { minLength: 1, maxLength: 5 }), (lines) => {
        const out = warpImageByFeatures(img, lines, lines, OPTIONS, blank(W, H));
        return maxPixelDifference(out, img) < 1e-6;
      }), seeded(30));
    });

    it('samples every pixel centre at featureSourcePoint, bilinearly (an independent composition; seeded)', () => {
      const board = paint(W, H, checker(3)), probe = new Float64Array(4);
      fc.assert(fc.property(fc.array(fc.tuple(lineArb(30), lineArb(30)), { minLength: 1, maxLength: 4 }), fc.constantFrom(0.5, 1.3, 2),
        (pairs, b) => {
          const source = pairs.map((p) => p[0]), target = pairs.map((p) => p[1]), options = { a: 0.7, b, p: 0.4 };
          const out = warpImageByFeatures(board, source, target, options, blank(W, H));
          for (let j = 0; j < H; j += 3) {
            for (let i = 0; i < W; i += 2) {
              const X = featureSourcePoint(i + 0.5, j + 0.5, target, source, options);
              sampleBilinear(board, X[0]!, X[1]!, probe);
              for (let c = 0; c < 4; c++) if (Math.abs(out.data[4 * (j * W + i) + c]! - probe[c]!) > 1e-5) return false;
            }
          }
          return true;
        }), seeded(30));
    });

    it('shifts the image by whole pixels for a translated pair: out(i, j) = image(i - 3, j - 2), clamped', () => {
      const source = [line(4, 4, 10, 5)], target = [line(7, 6, 13, 7)];   // + (3, 2)
      const out = warpImageByFeatures(img, source, target, OPTIONS, blank(W, H));
      let worst = 0;
      for (let j = 0; j < H; j++) {
        for (let i = 0; i < W; i++) {
          // the source point is the pixel centre (i - 3 + 0.5, j - 2 + 0.5), clamped to the first centre
          const r = (Math.max(i - 3, 0) + 0.5) / W, g = (Math.max(j - 2, 0) + 0.5) / H;
          const k = 4 * (j * W + i);
          worst = Math.max(worst, Math.abs(out.data[k]! - r), Math.abs(out.data[k + 1]! - g), Math.abs(out.data[k + 2]! - r * g));
        }
      }
      expect(worst).toBeLessThan(1e-6);
    });

    it('interpolates a half-pixel shift bilinearly: on a linear gradient, (x - 0.5) / W inside', () => {
      const out = warpImageByFeatures(img, [line(2, 2, 9, 2)], [line(2.5, 2, 9.5, 2)], OPTIONS, blank(W, H));
      for (let i = 1; i < W; i++) expect(out.data[4 * (5 * W + i)]).toBeCloseTo((i + 0.5 - 0.5) / W, 6);
    });

    it('rotates a checkerboard a quarter turn about the centre for a quarter-turned pair', () => {
      const n = 8, board = paint(n, n, checker(2)), c = n / 2;
      // a line turned 90 degrees about (4, 4): (x, y) -> (c - (y - c), c + (x - c))
      const turn = (x: number, y: number): [number, number] => [c - (y - c), c + (x - c)];
      const source = [line(1, 2, 6, 3), line(3, 6, 2, 1)];
      const target = source.map((l) => ({ p: turn(l.p[0], l.p[1]), q: turn(l.q[0], l.q[1]) }));
      const out = warpImageByFeatures(board, source, target, OPTIONS, blank(n, n));
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          // X = (i + 0.5, j + 0.5) comes from the inverse turn: (c + (y - c), c - (x - c)), a pixel centre
          const si = Math.floor(c + (j + 0.5 - c)), sj = Math.floor(c - (i + 0.5 - c));
          expect(out.data[4 * (j * n + i)]).toBeCloseTo(board.data[4 * (sj * n + si)]!, 6);
        }
      }
    });

    it('refuses an out of another size or the input itself, and a bad image', () => {
      const l = [line(0, 0, 1, 0)];
      expectInvalidInput(() => warpImageByFeatures(img, l, l, OPTIONS, blank(W, H + 1)), 'out');
      expectInvalidInput(() => warpImageByFeatures(img, l, l, OPTIONS, img), 'out');
      expectInvalidInput(() => warpImageByFeatures({ width: 2, height: 2, data: new Float32Array(3) }, l, l, OPTIONS, blank(2, 2)), 'image.data');
      expectInvalidInput(() => warpImageByFeatures(img, l, [], OPTIONS, blank(W, H)), 'target');
    });
  });
});
