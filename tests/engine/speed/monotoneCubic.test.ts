import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MonotoneCubic } from '../../../src/engine/speed/monotoneCubic';
import { derivative, integrate } from '../../reference/numeric';

/** Random keys: increasing x, any y (turning, flat, or monotone). */
const keys = fc.array(fc.tuple(fc.double({ min: 0.1, max: 3, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true })), { minLength: 2, maxLength: 9 })
  .map((steps) => {
    let x = -1;
    const xs = new Float64Array(steps.length), ys = new Float64Array(steps.length);
    steps.forEach(([dx, y], i) => {
      xs[i] = x += dx;
      ys[i] = Math.abs(y) < 1 ? 0 : y; // plenty of repeated values (flat stretches)
    });
    return { xs, ys };
  });

describe('speed/monotoneCubic', () => {
  describe('MonotoneCubic', () => {
    it('interpolates its keys (property)', () => {
      fc.assert(fc.property(keys, ({ xs, ys }) => {
        const c = new MonotoneCubic(xs, ys);
        for (let i = 0; i < xs.length; i++) expect(Math.abs(c.value(xs[i]!) - ys[i]!)).toBeLessThan(1e-14);
      }), { seed: 42, numRuns: 100 });
    });

    it('never leaves the range of a piece\'s end values, so it keeps monotone data monotone (property)', () => {
      fc.assert(fc.property(keys, ({ xs, ys }) => {
        const c = new MonotoneCubic(xs, ys);
        let outside = 0;
        for (let k = 0; k + 1 < xs.length; k++) {
          const lo = Math.min(ys[k]!, ys[k + 1]!), hi = Math.max(ys[k]!, ys[k + 1]!);
          const rising = ys[k + 1]! >= ys[k]!;
          let previous = ys[k]!;
          for (let j = 0; j <= 50; j++) {
            const y = c.value(xs[k]! + ((xs[k + 1]! - xs[k]!) * j) / 50);
            if (y < lo || y > hi || (rising ? y < previous : y > previous)) outside++;
            previous = y;
          }
        }
        expect(outside).toBe(0);
      }), { seed: 42, numRuns: 100 });
    });

    it('is the straight line through two keys', () => {
      const c = new MonotoneCubic(new Float64Array([0, 2]), new Float64Array([1, 5]));
      for (const x of [0, 0.5, 1.5, 2]) {
        expect(Math.abs(c.value(x) - (1 + 2 * x))).toBeLessThan(1e-15);
        expect(Math.abs(c.slope(x) - 2)).toBeLessThan(1e-15);
      }
    });

    it('has slope = d value / dx, continuous at the keys (C1) (property)', () => {
      fc.assert(fc.property(keys, fc.double({ min: 0, max: 1, noNaN: true }), ({ xs, ys }, f) => {
        const c = new MonotoneCubic(xs, ys);
        for (let i = 1; i + 1 < xs.length; i++) {
          expect(Math.abs(c.slope(xs[i]! - 1e-12) - c.slope(xs[i]! + 1e-12))).toBeLessThan(1e-6);
        }
        const k = Math.min(xs.length - 2, Math.floor(f * (xs.length - 1)));
        const x = xs[k]! + (xs[k + 1]! - xs[k]!) * (0.1 + 0.8 * (f * (xs.length - 1) - k));
        const h = (xs[k + 1]! - xs[k]!) / 40;
        expect(Math.abs(c.slope(x) - derivative((z) => c.value(z), x, h))).toBeLessThan(1e-8);
      }), { seed: 42, numRuns: 100 });
    });

    it('integrates exactly: integral(x) matches 5-point Gauss on every piece (property)', () => {
      fc.assert(fc.property(keys, fc.double({ min: 0, max: 1, noNaN: true }), ({ xs, ys }, f) => {
        const c = new MonotoneCubic(xs, ys);
        const first = xs[0]!, last = xs[xs.length - 1]!;
        const x = first + (last - first) * f;
        // a cubic per piece: 5-point Gauss (exact to degree 9) with the keys as breakpoints is exact
        expect(Math.abs(c.integral(x) - integrate((z) => c.value(z), first, x, Array.from(xs), 1))).toBeLessThan(1e-12);
        expect(Math.abs(c.totalIntegral - integrate((z) => c.value(z), first, last, Array.from(xs), 1))).toBeLessThan(1e-12);
      }), { seed: 42, numRuns: 100 });
    });
  });
});

describe('speed/monotoneCubic (parabolic interior slopes)', () => {
  describe('MonotoneCubic', () => {
    it('interpolates its keys and never leaves the range of a piece\'s end values (property)', () => {
      fc.assert(fc.property(keys, ({ xs, ys }) => {
        const c = new MonotoneCubic(xs, ys, { interior: 'parabolic' });
        let outside = 0;
        for (let k = 0; k + 1 < xs.length; k++) {
          expect(Math.abs(c.value(xs[k]!) - ys[k]!)).toBeLessThan(1e-14);
          const lo = Math.min(ys[k]!, ys[k + 1]!), hi = Math.max(ys[k]!, ys[k + 1]!);
          const rising = ys[k + 1]! >= ys[k]!;
          let previous = ys[k]!;
          for (let j = 0; j <= 50; j++) {
            const y = c.value(xs[k]! + ((xs[k + 1]! - xs[k]!) * j) / 50);
            if (y < lo || y > hi || (rising ? y < previous : y > previous)) outside++;
            previous = y;
          }
        }
        expect(outside).toBe(0);
      }), { seed: 42, numRuns: 100 });
    });

    it('is exact on a rising parabola at uneven keys, slopes and all', () => {
      // y = x^2 at x = 0.5, 0.7, 1.2, 2, 3: the parabolic slope is the parabola's own, 2 x,
      // under 3 times either secant (x_k-1 + x_k and x_k + x_k+1); the three-point end
      // formula is exact on a parabola too
      const xs = new Float64Array([0.5, 0.7, 1.2, 2, 3]), ys = xs.map((x) => x * x);
      const c = new MonotoneCubic(xs, ys, { interior: 'parabolic' });
      for (const x of [0.5, 0.6, 0.9, 1.2, 1.7, 2.5, 3]) {
        expect(Math.abs(c.value(x) - x * x)).toBeLessThan(1e-14);
        expect(Math.abs(c.slope(x) - 2 * x)).toBeLessThan(1e-13);
      }
    });

    it('limits a steep parabolic slope to 3 times the smaller secant, and is zero where the data holds: y = 0, 0, 1, 1.01 at x = 0, 1, 1.01, 1.02', () => {
      // secants 0 and 100: the key at x = 1 turns (a flat piece), so its slope is 0
      const c = new MonotoneCubic(new Float64Array([0, 1, 1.01, 1.02]), new Float64Array([0, 0, 1, 1.01]), { interior: 'parabolic' });
      for (let j = 0; j <= 100; j++) expect(c.value(j / 100)).toBe(0);
      // secants 100 and 1 at x = 1.01: parabolic (0.01 * 100 + 0.01 * 1) / 0.02 = 50.5, cut to 3
      expect(Math.abs(c.slope(1.01) - 3)).toBeLessThan(1e-12);
    });
  });
});
