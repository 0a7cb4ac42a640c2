import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  smoothAverage, smoothAverageFlat, smoothCubic, smoothCubicFlat, smoothPathByConvolution, CONVOLUTION_KERNELS,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { maxDifference } from '../../helpers/numeric';
import { coordinate, seeded } from '../../helpers/seeded';

const flat = (points: ArrayLike<number>[]): number[] => points.flatMap((p) => Array.from(p));

/** Straight, equally spaced: P_i = a + i b. */
function line(a: number[], b: number[], n: number): number[][] {
  return Array.from({ length: n }, (_, i) => [a[0]! + i * b[0]!, a[1]! + i * b[1]!, a[2]! + i * b[2]!]);
}

/** Sum of squared second differences |P_(i-1) - 2 P_i + P_(i+1)|^2: how wiggly a path is. */
function wiggle(points: ArrayLike<number>[]): number {
  let sum = 0;
  for (let i = 1; i + 1 < points.length; i++) {
    for (let d = 0; d < 3; d++) sum += (points[i - 1]![d]! - 2 * points[i]![d]! + points[i + 1]![d]!) ** 2;
  }
  return sum;
}

const vec = fc.tuple(coordinate(5), coordinate(5), coordinate(5)).map((v) => [...v]);

describe('paths/average', () => {
  describe('smoothAverage', () => {
    it("is the chapter's 1/4, 1/2, 1/4 on a hand example, ends kept, passes from the old points (Jacobi)", () => {
      const points = [[0, 0, 0], [4, 8, 0], [0, 4, 4], [2, 2, 2]];
      // P1' = (0,0,0)/4 + (4,8,0)/2 + (0,4,4)/4 = (2, 5, 1); P2' = (4,8,0)/4 + (0,4,4)/2 + (2,2,2)/4 = (1.5, 4.5, 2.5)
      expect(flat(smoothAverage(points))).toEqual([0, 0, 0, 2, 5, 1, 1.5, 4.5, 2.5, 2, 2, 2]);
      // a second pass from those: P1'' = (2,5,1)/2 + (1.5,4.5,2.5)/4 = (1.375, 3.625, 1.125);
      // P2'' = (2,5,1)/4 + (1.5,4.5,2.5)/2 + (2,2,2)/4 = (1.75, 4, 2) (Gauss-Seidel would give P2' = (1, 3.75, 2.75))
      expect(flat(smoothAverage(points, { iterations: 2 }))).toEqual([0, 0, 0, 1.375, 3.625, 1.125, 1.75, 4, 2, 2, 2, 2]);
      expect(flat(smoothAverage(points, { iterations: 0 }))).toEqual(flat(points));
      expect(points).toEqual([[0, 0, 0], [4, 8, 0], [0, 4, 4], [2, 2, 2]]);
    });

    it('leaves straight equally spaced data as it is, and makes noisy data less wiggly (seeded)', () => {
      fc.assert(fc.property(vec, vec, fc.integer({ min: 3, max: 40 }), fc.integer({ min: 1, max: 5 }), (a, b, n, iterations) => {
        const points = line(a, b, n);
        expect(maxDifference(flat(smoothAverage(points, { iterations })), flat(points))).toBeLessThanOrEqual(1e-12 * 200);
      }), seeded());
      fc.assert(fc.property(fc.array(vec, { minLength: 5, maxLength: 60 }), (points) => {
        fc.pre(wiggle(points) > 1e-6);
        expect(wiggle(smoothAverage(points))).toBeLessThan(wiggle(points));
      }), seeded());
    });

    it('flat: the same numbers, into out or in place', () => {
      const points = [[0, 0, 0], [4, 8, 0], [0, 4, 4], [2, 2, 2], [7, 1, -3]];
      const positions = Float64Array.from(flat(points));
      const expected = flat(smoothAverage(points, { iterations: 3 }));
      expect(Array.from(smoothAverageFlat(positions, { iterations: 3 }))).toEqual(expected);
      const out = new Float64Array(positions.length);
      expect(smoothAverageFlat(positions, { iterations: 3 }, out)).toBe(out);
      expect(Array.from(out)).toEqual(expected);
      for (const iterations of [1, 2, 3]) {
        const inPlace = Float64Array.from(positions);
        smoothAverageFlat(inPlace, { iterations }, inPlace);
        expect(Array.from(inPlace)).toEqual(flat(smoothAverage(points, { iterations })));
      }
    });

    it('refuses too few points, points that are not finite, bad iterations and outs', () => {
      expectInvalidInput(() => smoothAverage([[0, 0, 0], [1, 1, 1]]), 'points');
      expectInvalidInput(() => smoothAverage([[0, 0, 0], [1, NaN, 1], [2, 2, 2]]), 'points[1]');
      expectInvalidInput(() => smoothAverage([[0, 0, 0], [1, 1, 1], [2, 2, 2]], { iterations: 1.5 }), 'iterations');
      expectInvalidInput(() => smoothAverage([[0, 0, 0], [1, 1, 1], [2, 2, 2]], { iterations: -1 }), 'iterations');
      expectInvalidInput(() => smoothAverageFlat(new Float64Array(6)), 'positions');
      expectInvalidInput(() => smoothAverageFlat(Float64Array.of(0, 0, 0, 1, 1, Infinity, 2, 2, 2)), 'positions');
      expectInvalidInput(() => smoothAverageFlat(new Float64Array(9), {}, new Float64Array(8)), 'out');
    });
  });
});

describe('paths/cubic', () => {
  describe('smoothCubic', () => {
    it("is the chapter's estimate averaged with the point, parabolic ends by their formulas (hand example)", () => {
      // x = i^3 for i = 0..4. Inside, E_2 = (1 + 27)/2 + (1 - 0)/6 + (27 - 64)/6 = 14 - 6 = 8: kept.
      // E_1 = P_2 + (P_0 - P_3)/3 = 8 - 9 = -1 -> (1 - 1)/2 = 0;  E_0 = P_3 + 3 (P_1 - P_2) = 27 - 21 = 6 -> (0 + 6)/2 = 3;
      // E_3 = P_2 + (P_4 - P_1)/3 = 8 + 21 = 29 -> (27 + 29)/2 = 28;  E_4 = P_1 + 3 (P_3 - P_2) = 1 + 57 = 58 -> (64 + 58)/2 = 61
      const points = [0, 1, 2, 3, 4].map((i) => [i ** 3, 0, 0]);
      expect(smoothCubic(points).map((p) => p[0])).toEqual([3, 0, 8, 28, 61]);
      expect(smoothCubic(points, { ends: 'fixed' }).map((p) => p[0])).toEqual([0, 1, 8, 27, 64]);
      // y = i^2 + 1: the parabolas through three points are exact, so nothing moves
      expect(smoothCubic([0, 1, 2, 3, 4].map((i) => [0, i * i + 1, 0])).map((p) => p[1])).toEqual([1, 2, 5, 10, 17]);
    });

    it('leaves cubic data unchanged inside (2 <= i <= N-3), and quadratic data everywhere with parabolic ends (seeded)', () => {
      const cubic = fc.tuple(vec, vec, vec, vec);
      fc.assert(fc.property(cubic, fc.integer({ min: 5, max: 30 }), fc.boolean(), ([c0, c1, c2, c3], n, quadratic) => {
        const t = (i: number) => (i - n / 2) / n;
        const points = Array.from({ length: n }, (_, i) => [0, 1, 2].map((d) => c0[d]! + t(i) * (c1[d]! + t(i) * (c2[d]! + (quadratic ? 0 : t(i) * c3[d]!)))));
        const smoothed = smoothCubic(points);
        const lo = quadratic ? 0 : 2, hi = quadratic ? n - 1 : n - 3;
        for (let i = lo; i <= hi; i++) expect(maxDifference(smoothed[i]!, points[i]!)).toBeLessThanOrEqual(1e-12 * 100);
        // fixed ends: the two at each end exactly as they were
        const fixed = smoothCubic(points, { ends: 'fixed' });
        for (const i of [0, 1, n - 2, n - 1]) expect(Array.from(fixed[i]!)).toEqual(points[i]);
      }), seeded());
    });

    it('leaves straight equally spaced data as it is, both end rules, any iterations (seeded)', () => {
      fc.assert(fc.property(vec, vec, fc.integer({ min: 5, max: 40 }), fc.integer({ min: 1, max: 4 }), (a, b, n, iterations) => {
        const points = line(a, b, n);
        for (const ends of ['parabolic', 'fixed'] as const) {
          expect(maxDifference(flat(smoothCubic(points, { iterations, ends })), flat(points))).toBeLessThanOrEqual(1e-12 * 400);
        }
      }), seeded());
    });

    it('flat: the same numbers, into out or in place', () => {
      const points = [[0, 0, 0], [4, 8, 0], [0, 4, 4], [2, 2, 2], [7, 1, -3], [1, 1, 1], [0, 5, 2]];
      const positions = Float64Array.from(flat(points));
      for (const ends of ['parabolic', 'fixed'] as const) {
        for (const iterations of [1, 2, 3]) {
          const expected = flat(smoothCubic(points, { iterations, ends }));
          expect(Array.from(smoothCubicFlat(positions, { iterations, ends }))).toEqual(expected);
          const inPlace = Float64Array.from(positions);
          smoothCubicFlat(inPlace, { iterations, ends }, inPlace);
          expect(Array.from(inPlace)).toEqual(expected);
        }
      }
    });

    it('refuses fewer than 5 points, bad ends and iterations', () => {
      expectInvalidInput(() => smoothCubic([[0, 0, 0], [1, 1, 1], [2, 2, 2], [3, 3, 3]]), 'points');
      expectInvalidInput(() => smoothCubic(line([0, 0, 0], [1, 0, 0], 5), { ends: 'clamped' as 'fixed' }), 'ends');
      expectInvalidInput(() => smoothCubic(line([0, 0, 0], [1, 0, 0], 5), { iterations: NaN }), 'iterations');
      expectInvalidInput(() => smoothCubicFlat(new Float64Array(12)), 'positions');
    });
  });
});

describe('paths (every smoother)', () => {
  it('straight equally spaced data stays on its line, and inside the kernel unchanged by convolution (seeded)', () => {
    fc.assert(fc.property(vec, vec.filter((b) => Math.hypot(b[0]!, b[1]!, b[2]!) > 0.1), fc.integer({ min: 8, max: 40 }),
      fc.constantFrom(...CONVOLUTION_KERNELS), fc.double({ min: 0.3, max: 3, noNaN: true }), (a, b, n, kernel, k) => {
        const points = line(a, b, n), step = Math.hypot(b[0]!, b[1]!, b[2]!), width = k * step;
        const smoothed = smoothPathByConvolution(points, { kernel, width });
        const scale = 1e-11 * (n * step + Math.hypot(a[0]!, a[1]!, a[2]!));
        for (let i = 0; i < n; i++) {
          // (kernel inside the cells [x_0 - step/2, x_(N-1) + step/2]: the weights are symmetric about x_i)
          const inside = i * step - width >= -step / 2 && i * step + width <= (n - 1) * step + step / 2;
          if (inside) expect(maxDifference(smoothed[i]!, points[i]!)).toBeLessThanOrEqual(scale);
          // on the line: P' - a is parallel to b
          const r = [0, 1, 2].map((d) => smoothed[i]![d]! - a[d]!);
          const along = (r[0]! * b[0]! + r[1]! * b[1]! + r[2]! * b[2]!) / (step * step);
          expect(maxDifference(r, [0, 1, 2].map((d) => along * b[d]!))).toBeLessThanOrEqual(scale);
        }
      }), seeded());
  });
});
