import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { asinTail, sinCos } from '../../../src/engine/rotation/trig';
import { dd, ddAdd, ddAtan2, ddDiv, ddSinCos, ddSqrt, type DD } from '../../reference/rotationReference';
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

describe('rotation/trig (the inline polynomials slerp and the deformers use in place of Math.asin, Math.sin and Math.cos)', () => {
  it('1 + X asinTail(X) is within one ulp of asin(sqrt X) / sqrt X on [1/64, 1/2], the wide arcs\' X', () => {
    // the exact: atan2(sqrt X, sqrt(1 - X)) / sqrt X in double-double (1 - X exact in it)
    const exact = (X: number): DD => {
      const r = ddSqrt(dd(X));
      return ddDiv(ddAtan2(r, ddSqrt(ddAdd(dd(1), dd(-X)))), r);
    };
    let worst = 0;
    // a hair past both ends too: X from slerp's d^2 / (2 n) rounds
    for (const X of [...sample(1 / 64, 0.5, 3000), (1 / 64) * (1 - 1e-15), 0.5 * (1 + 1e-15)]) {
      worst = Math.max(worst, ulps(1 + X * asinTail(X), exact(X)));
    }
    // measured 0.64 ulp over 20001 points; the second coefficient off by 1e-14 of itself, or the
    // last by 1e-3, fails here (tried)
    expect(worst).toBeLessThan(1);
  });

  describe('sinCos (sine, cosine and 1 - cosine of one angle together, for the deformers)', () => {
    const out = new Float64Array(3);
    const absError = (y: number, exact: DD): number => Math.abs((y - exact[0]) - exact[1]);

    it('is within an ulp of 1 (2.2e-16) of the exact sine and cosine on [-4, 4], every quadrant', () => {
      let worst = 0;
      for (const x of [...sample(-4, 4, 4000), -Math.PI / 4, Math.PI / 4, Math.PI / 2, Math.PI, -Math.PI, 3 * Math.PI / 4]) {
        sinCos(x, out);
        const exact = ddSinCos(dd(x));
        worst = Math.max(worst, absError(out[0]!, exact.sin), absError(out[1]!, exact.cos));
      }
      // 1.1e-16 at worst over 4000 points (0.5 ulp of values in [0.5, 1])
      expect(worst).toBeLessThanOrEqual(2 ** -52);
    });

    it('agrees with Math.sin and Math.cos to 2.3e-16 out to 1e6, and is theirs beyond', () => {
      let worst = 0;
      for (const x of sample(-1e6, 1e6, 4000)) {
        sinCos(x, out);
        worst = Math.max(worst, Math.abs(out[0]! - Math.sin(x)), Math.abs(out[1]! - Math.cos(x)));
      }
      expect(worst).toBeLessThanOrEqual(2.3e-16);
      for (const x of [1e6 + 0.5, -3e7, 1e300]) {
        sinCos(x, out);
        expect([out[0], out[1], out[2]]).toEqual([Math.sin(x), Math.cos(x), 1 - Math.cos(x)]);
      }
      sinCos(NaN, out);
      expect(Number.isNaN(out[0]!) && Number.isNaN(out[1]!)).toBe(true);
    });

    it('gives 1 - cos x without cancellation near 0 (and near every multiple of 2 pi)', () => {
      // 1 - cos x = 2 sin^2(x / 2), exact in double-double: relative error near machine epsilon,
      // where 1 - Math.cos(x) loses everything below x ~ 1e-8
      let worst = 0;
      for (const x of [1e-100, 1e-20, 1e-9, 1e-5, 0.001, 0.1, 0.5, -0.3, 0.78]) {
        sinCos(x, out);
        const h = ddSinCos(dd(x / 2)).sin;
        const exact = 2 * (h[0] + h[1]) ** 2;
        worst = Math.max(worst, Math.abs(out[2]! - exact) / exact);
      }
      expect(worst).toBeLessThan(4e-16);
      // away from 0 (mod 2 pi) it is 1 - cos x as it stands
      for (const x of [1, 2, 3, -2.5]) {
        sinCos(x, out);
        expect(out[2]).toBe(1 - out[1]!);
      }
      sinCos(0, out);
      expect([out[0], out[1], out[2]]).toEqual([0, 1, 0]);
    });
  });
});

