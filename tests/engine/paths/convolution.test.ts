import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  areaWeight, CONVOLUTION_KERNELS, erf, erfc, smoothConvolution, smoothPathByConvolution, smoothPathByConvolutionFlat,
  type ConvolutionKernel,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { maxDifference } from '../../helpers/numeric';
import { seeded } from '../../helpers/seeded';

/** The kernels' formulas inside [-w, w] as the contract gives them (g(0) = 1; 0 outside, which bruteWeight sees to). */
function g(kernel: ConvolutionKernel, w: number, s: number): number {
  if (kernel === 'box') return 1;
  if (kernel === 'tent') return 1 - Math.abs(s) / w;
  const sigma = w / 3;
  return Math.exp(-(s * s) / (2 * sigma * sigma));
}

/**
 * integral_a^b g(x - tau) dtau by brute force: composite Simpson on 4000 panels between each
 * pair of the kernel's breakpoints (x - w, x, x + w, where the box jumps and the tent bends),
 * so every piece is smooth: exact for box and tent, ~1e-15 for the Gaussian. No erf.
 */
function bruteWeight(kernel: ConvolutionKernel, w: number, x: number, a: number, b: number): number {
  const cuts = [a, b, x - w, x, x + w].filter((c) => c >= a && c <= b).sort((p, q) => p - q);
  let total = 0;
  for (let k = 0; k + 1 < cuts.length; k++) {
    const lo = cuts[k]!, hi = cuts[k + 1]!, panels = 4000, h = (hi - lo) / panels;
    if (h === 0) continue;
    // the midpoint of each piece says whether it lies inside the support, so the jumps of the box
    // and of the cut Gaussian at its ends are never sampled (rounding would put them either side)
    if (!(Math.abs(x - (lo + hi) / 2) < w)) continue;
    let sum = 0;
    for (let i = 0; i <= panels; i++) {
      const value = g(kernel, w, x - Math.min(hi, lo + i * h));
      sum += (i === 0 || i === panels ? 1 : i % 2 ? 4 : 2) * value;
    }
    total += (sum * h) / 3;
  }
  return total;
}

/** Cells of the contract: m_0 = x_0 - (x_1 - x_0)/2, m_j = (x_(j-1) + x_j)/2, m_N = x_(N-1) + (x_(N-1) - x_(N-2))/2. */
function cells(xs: number[]): number[] {
  const n = xs.length;
  return [xs[0]! - (xs[1]! - xs[0]!) / 2, ...xs.slice(1).map((x, j) => (xs[j]! + x) / 2), xs[n - 1]! + (xs[n - 1]! - xs[n - 2]!) / 2];
}

const increasing = fc.array(fc.double({ min: 0.05, max: 2, noNaN: true }), { minLength: 1, maxLength: 25 })
  .chain((gaps) => fc.double({ min: -10, max: 10, noNaN: true }).map((x0) => {
    const xs = [x0];
    for (const gap of gaps) xs.push(xs[xs.length - 1]! + gap);
    return xs;
  }));

describe('paths/erf', () => {
  describe('erf', () => {
    it('gives the tabulated values (Abramowitz and Stegun 7.1), odd, erfc in the tail without cancellation', () => {
      expect(erf(0)).toBe(0);
      expect(erf(0.1)).toBeCloseTo(0.1124629160182849, 15);
      expect(erf(0.5)).toBeCloseTo(0.5204998778130465, 15);
      expect(erf(1)).toBeCloseTo(0.8427007929497149, 15);
      expect(erf(2)).toBeCloseTo(0.9953222650189527, 15);
      expect(erf(-1)).toBe(-erf(1));
      expect(erfc(3)).toBeCloseTo(2.209049699858544e-5, 18);
      expect(Math.abs(erfc(5) / 1.5374597944280349e-12 - 1)).toBeLessThan(1e-13);
      expect(erf(30)).toBe(1);
      expect(erfc(-30)).toBe(2);
      expect(erf(NaN)).toBeNaN();
    });

    it('matches 2/sqrt(pi) integral_0^x e^(-t^2) by Simpson on 20000 panels within 1e-13, on both sides of the switch at 2.5 (seeded)', () => {
      fc.assert(fc.property(fc.double({ min: -6, max: 6, noNaN: true }), (x) => {
        const panels = 20000, h = x / panels;
        let sum = 0;
        for (let i = 0; i <= panels; i++) sum += (i === 0 || i === panels ? 1 : i % 2 ? 4 : 2) * Math.exp(-((i * h) ** 2));
        const reference = ((2 / Math.sqrt(Math.PI)) * sum * h) / 3;
        expect(Math.abs(erf(x) - reference)).toBeLessThan(1e-13);
        expect(Math.abs(erfc(x) - (1 - reference))).toBeLessThan(1e-13);
      }), seeded(100));
    });
  });
});

describe('paths/convolution', () => {
  describe('areaWeight', () => {
    it('is the integral of the kernel over the cell, in closed form (hand examples)', () => {
      // box, width 1: the overlap of [a, b] with [x - 1, x + 1]
      expect(areaWeight('box', 1, 2, 1.5, 2.5)).toBe(1);
      expect(areaWeight('box', 1, 2, 2.5, 3.5)).toBe(0.5);
      expect(areaWeight('box', 1, 2, 3.5, 4.5)).toBe(0);
      // tent, width 1: over s in [-0.5, 0.5], 2 (0.5 - 0.125) = 0.75; over s in [0.5, 1], 1/8
      expect(areaWeight('tent', 1, 2, 1.5, 2.5)).toBe(0.75);
      expect(areaWeight('tent', 1, 2, 0.5, 1.5)).toBe(0.125);
      // gaussian, width 3 (sigma 1): over [-3, 3] the whole of sqrt(2 pi) erf(3 / sqrt 2)
      expect(areaWeight('gaussian', 3, 0, -3, 3)).toBeCloseTo(Math.sqrt(2 * Math.PI) * erf(3 / Math.SQRT2), 14);
      expect(areaWeight('gaussian', 3, 0, -10, 10)).toBe(areaWeight('gaussian', 3, 0, -3, 3));
    });

    it('matches a fine brute-force integral within 1e-12 (seeded)', () => {
      fc.assert(fc.property(fc.constantFrom(...CONVOLUTION_KERNELS), fc.double({ min: 0.1, max: 5, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -6, max: 6, noNaN: true }), fc.double({ min: 0, max: 4, noNaN: true }),
        (kernel, w, x, a, length) => {
          const expected = bruteWeight(kernel, w, x, a, a + length);
          expect(Math.abs(areaWeight(kernel, w, x, a, a + length) - expected)).toBeLessThanOrEqual(1e-12 * Math.max(1, w));
        }), seeded());
    });
  });

  describe('smoothConvolution', () => {
    it('is the area-weighted mean of the step function (box and tent by hand)', () => {
      // box, width 1, cells [-0.5, 0.5), [0.5, 1.5), ...: at x = 2 the weights 0.5, 1, 0.5 -> 3 / 2;
      // at x = 1 (0.5, 1, 0.5 on cells 0..2) -> 1.5 / 2; at x = 0 (1 and 0.5 on cells 0, 1) -> 0
      expect(Array.from(smoothConvolution([0, 1, 2, 3, 4], [0, 0, 3, 0, 0], { kernel: 'box', width: 1 }))).toEqual([0, 0.75, 1.5, 0.75, 0]);
      // tent, width 1: at x = 2 the weights 1/8, 3/4, 1/8 (sum 1) -> 2.25
      expect(smoothConvolution([0, 1, 2, 3, 4], [0, 0, 3, 0, 0], { kernel: 'tent', width: 1 })[2]).toBe(2.25);
      // two passes: the second from the first's result
      const once = smoothConvolution([0, 1, 2, 3, 4], [0, 0, 3, 0, 0], { kernel: 'box', width: 1 });
      expect(Array.from(smoothConvolution([0, 1, 2, 3, 4], [0, 0, 3, 0, 0], { kernel: 'box', width: 1, iterations: 2 })))
        .toEqual(Array.from(smoothConvolution([0, 1, 2, 3, 4], once, { kernel: 'box', width: 1 })));
    });

    it('leaves constant data constant, ends included, for every kernel and width (seeded)', () => {
      fc.assert(fc.property(increasing, fc.constantFrom(...CONVOLUTION_KERNELS), fc.double({ min: 0.01, max: 20, noNaN: true }),
        fc.double({ min: -100, max: 100, noNaN: true }), (xs, kernel, width, c) => {
          const out = smoothConvolution(xs, xs.map(() => c), { kernel, width });
          for (const y of out) expect(Math.abs(y - c)).toBeLessThanOrEqual(1e-13 * Math.max(1, Math.abs(c)));
        }), seeded());
    });

    it('equals sum_j y_j A_j / sum_j A_j with brute-force weights over the contract\'s cells (seeded)', () => {
      fc.assert(fc.property(increasing, fc.constantFrom(...CONVOLUTION_KERNELS), fc.double({ min: 0.05, max: 5, noNaN: true }),
        (xs, kernel, width) => {
          const ys = xs.map((x, i) => Math.sin(3 * x) + (i % 3));
          const m = cells(xs);
          const expected = xs.map((x) => {
            let num = 0, den = 0;
            for (let j = 0; j < xs.length; j++) {
              const a = bruteWeight(kernel, width, x, m[j]!, m[j + 1]!);
              num += a * ys[j]!; den += a;
            }
            return num / den;
          });
          expect(maxDifference(smoothConvolution(xs, ys, { kernel, width }), expected)).toBeLessThanOrEqual(1e-11);
        }), seeded(60));
    });

    it('refuses xs not increasing, too few, ys of another length or not finite, width <= 0, an unknown kernel', () => {
      const opts = { kernel: 'box' as const, width: 1 };
      expectInvalidInput(() => smoothConvolution([0, 1, 1], [0, 0, 0], opts), 'xs[2]');
      expectInvalidInput(() => smoothConvolution([0, 2, 1], [0, 0, 0], opts), 'xs[2]');
      expectInvalidInput(() => smoothConvolution([0], [0], opts), 'xs');
      expectInvalidInput(() => smoothConvolution([0, 1], [0], opts), 'ys');
      expectInvalidInput(() => smoothConvolution([0, 1], [0, NaN], opts), 'ys[1]');
      expectInvalidInput(() => smoothConvolution([0, NaN], [0, 0], opts), 'xs[1]');
      expectInvalidInput(() => smoothConvolution([0, 1], [0, 0], { kernel: 'box', width: 0 }), 'width');
      expectInvalidInput(() => smoothConvolution([0, 1], [0, 0], { kernel: 'box', width: -1 }), 'width');
      expectInvalidInput(() => smoothConvolution([0, 1], [0, 0], { kernel: 'hat' as 'box', width: 1 }), 'kernel');
      expectInvalidInput(() => areaWeight('tent', NaN, 0, 0, 1), 'width');
    });
  });

  describe('smoothPathByConvolution', () => {
    it('smooths each coordinate against the cumulative chord length', () => {
      // chords 3, 4 (xs = 0, 3, 7, 12... ) the y of each point smoothed as smoothConvolution would
      const points = [[0, 0, 0], [3, 1, 0], [3, 5, 3], [6, 9, 3], [6, 9, 8]];
      const xs = [0, Math.hypot(3, 1), 0, 0, 0];
      xs[2] = xs[1]! + 5; xs[3] = xs[2]! + 5; xs[4] = xs[3]! + 5;
      const out = smoothPathByConvolution(points, { kernel: 'tent', width: 4 });
      for (let d = 0; d < 3; d++) {
        const expected = smoothConvolution(xs, points.map((p) => p[d]!), { kernel: 'tent', width: 4 });
        expect(maxDifference(out.map((p) => p[d]!), expected)).toBeLessThanOrEqual(1e-14);
      }
      expect(Array.from(smoothPathByConvolutionFlat(Float64Array.from(points.flat()), { kernel: 'tent', width: 4 })))
        .toEqual(out.flatMap((p) => Array.from(p)));
    });

    it('refuses a point repeating the one before, and fewer than 2', () => {
      expectInvalidInput(() => smoothPathByConvolution([[0, 0, 0], [1, 0, 0], [1, 0, 0]], { kernel: 'box', width: 1 }), 'points[2]');
      expectInvalidInput(() => smoothPathByConvolution([[0, 0, 0]], { kernel: 'box', width: 1 }), 'points');
      expectInvalidInput(() => smoothPathByConvolutionFlat(Float64Array.of(0, 0, 0, 0, 0, 0), { kernel: 'box', width: 1 }), 'positions[1]');
    });
  });
});
