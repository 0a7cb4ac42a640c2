import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { atanKernel, sinQuadrant } from '../../../src/engine/rotation/trig';
import { dd, ddAtan2, ddSinCos, type DD } from '../../reference/rotationReference';
import { SEED } from '../../helpers/seeded';

/** |y - exact| in units in the last place of the exact value (a double-double). */
function ulps(y: number, exact: DD): number {
  const e = exact[0] + exact[1];
  if (e === 0) return y === 0 ? 0 : Infinity;
  const ulp = 2 ** (Math.floor(Math.log2(Math.abs(e))) - 52);
  return Math.abs((y - exact[0]) - exact[1]) / ulp;
}

/** The ends of [lo, hi], points just inside them, and `count` seeded points spread evenly over it. */
function sample(lo: number, hi: number, count: number): number[] {
  const steps = fc.sample(fc.integer({ min: 0, max: 2 ** 30 }), { seed: SEED, numRuns: count });
  return [lo, hi, lo + (hi - lo) * 1e-9, hi * (1 - 1e-15), ...steps.map((k) => lo + ((hi - lo) * k) / 2 ** 30)];
}

describe('rotation/trig (the inline polynomials slerp uses in place of Math.atan and Math.sin)', () => {
  it('atanKernel is within one ulp of atan on [0, 7/16] (fdlibm is under one there too)', () => {
    let worst = 0;
    for (const x of sample(0, 7 / 16, 3000)) worst = Math.max(worst, x === 0 ? Math.abs(atanKernel(x)) : ulps(atanKernel(x), ddAtan2(dd(x), dd(1))));
    // 0.69 ulp at worst over 2e5 points, where Math.atan reaches 0.64
    expect(worst).toBeLessThan(1);
  });

  it('atanKernel keeps tiny arguments exact: atan(x) = x below 2^-27', () => {
    for (const x of [5e-324, 1e-300, 1e-20, 2 ** -28]) expect(atanKernel(x)).toBe(x);
    expect(atanKernel(0)).toBe(0);
  });

  it('sinQuadrant is within one ulp of sin on [0, pi/2], on both sides of pi/4', () => {
    let worst = 0;
    for (const [lo, hi] of [[0, Math.PI / 4], [Math.PI / 4, Math.PI / 2]] as const) {
      for (const x of sample(lo, hi, 3000)) {
        if (x === 0) continue;
        worst = Math.max(worst, ulps(sinQuadrant(x), ddSinCos(dd(x)).sin));
      }
    }
    // 0.77 ulp at worst over 2e5 points, where Math.sin reaches 0.83
    expect(worst).toBeLessThan(1);
  });

  it('sinQuadrant is exact where sin is: sin 0 = 0, sin x = x for tiny x, sin of the double pi/2 = 1', () => {
    expect(sinQuadrant(0)).toBe(0);
    for (const x of [5e-324, 1e-300, 1e-12]) expect(sinQuadrant(x)).toBe(x);
    expect(sinQuadrant(Math.PI / 2)).toBe(1);
    // continuous across pi/4, where it changes from one kernel to the other
    const below = sinQuadrant(Math.PI / 4), above = sinQuadrant(Math.PI / 4 + 2 ** -53);
    expect(Math.abs(above - below)).toBeLessThan(4e-16);
  });
});
