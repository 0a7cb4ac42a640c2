import { describe, expect, it } from 'vitest';
import { MAX_GAUSS_ORDER, gaussLegendre } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';

/** integral over [-1, 1] of x^k: 2 / (k + 1) for even k, 0 for odd. */
const moment = (k: number) => (k % 2 === 0 ? 2 / (k + 1) : 0);
const rule = (n: number, k: number) => {
  const { nodes, weights } = gaussLegendre(n);
  let sum = 0;
  for (let i = 0; i < n; i++) sum += weights[i]! * nodes[i]! ** k;
  return sum;
};

describe('arclength/gaussLegendre', () => {
  describe('gaussLegendre', () => {
    it('gives the textbook rules for n = 1, 2, 3 and 5', () => {
      expect(Array.from(gaussLegendre(1).nodes)).toEqual([0]);
      expect(gaussLegendre(1).weights[0]).toBeCloseTo(2, 15);
      // n = 2: +-1/sqrt(3), weights 1
      const two = gaussLegendre(2);
      expect(Math.abs(two.nodes[1]! - 1 / Math.sqrt(3))).toBeLessThan(2.3e-16); // 2 ulp
      expect(Math.abs(two.weights[0]! - 1)).toBeLessThan(1e-15);
      // n = 3: 0, +-sqrt(3/5); weights 8/9, 5/9
      const three = gaussLegendre(3);
      expect(three.nodes[1]).toBe(0);
      expect(Math.abs(three.nodes[2]! - Math.sqrt(0.6))).toBeLessThan(2.3e-16);
      expect(Math.abs(three.weights[1]! - 8 / 9)).toBeLessThan(1e-15);
      expect(Math.abs(three.weights[2]! - 5 / 9)).toBeLessThan(1e-15);
      // n = 5: 0, +-sqrt(5 -+ 2 sqrt(10/7)) / 3; weights 128/225, (322 +- 13 sqrt 70) / 900
      const five = gaussLegendre(5);
      const r = 2 * Math.sqrt(10 / 7);
      expect(Math.abs(five.nodes[3]! - Math.sqrt(5 - r) / 3)).toBeLessThan(1e-15);
      expect(Math.abs(five.nodes[4]! - Math.sqrt(5 + r) / 3)).toBeLessThan(1e-15);
      expect(Math.abs(five.weights[2]! - 128 / 225)).toBeLessThan(1e-15);
      expect(Math.abs(five.weights[3]! - (322 + 13 * Math.sqrt(70)) / 900)).toBeLessThan(1e-15);
      expect(Math.abs(five.weights[4]! - (322 - 13 * Math.sqrt(70)) / 900)).toBeLessThan(1e-15);
    });

    it('has ascending, symmetric nodes in (-1, 1) and positive weights summing to 2, for every n', () => {
      for (let n = 1; n <= MAX_GAUSS_ORDER; n++) {
        const { nodes, weights } = gaussLegendre(n);
        expect(nodes.length).toBe(n);
        let sum = 0, bad = 0;
        for (let i = 0; i < n; i++) {
          const x = nodes[i]!, w = weights[i]!;
          if (!(x > -1 && x < 1) || (i > 0 && !(x > nodes[i - 1]!)) || x + nodes[n - 1 - i]! !== 0) bad++;
          if (!(w > 0) || w !== weights[n - 1 - i]) bad++;
          sum += w;
        }
        expect(bad, `n = ${n}`).toBe(0);
        expect(Math.abs(sum - 2)).toBeLessThan(1e-14);
      }
    });

    it('integrates every polynomial of degree 2n - 1 exactly, and not x^(2n)', () => {
      for (let n = 1; n <= MAX_GAUSS_ORDER; n++) {
        let worst = 0;
        for (let k = 0; k <= 2 * n - 1; k++) worst = Math.max(worst, Math.abs(rule(n, k) - moment(k)));
        expect(worst, `n = ${n}`).toBeLessThan(2e-15);
        // the error for x^(2n) is 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^3) * (2n)!, far above rounding for small n
        if (n <= 12) expect(Math.abs(rule(n, 2 * n) - moment(2 * n))).toBeGreaterThan(1e-10);
      }
    });

    it('computes each rule once and keeps it', () => {
      expect(gaussLegendre(7)).toBe(gaussLegendre(7));
    });

    it('refuses an order that is not a whole number in [1, 64]', () => {
      expect(MAX_GAUSS_ORDER).toBe(64);
      for (const n of [0, -2, 65, 2.5, Number.NaN, Number.POSITIVE_INFINITY]) expectInvalidInput(() => gaussLegendre(n), 'order');
    });
  });
});
