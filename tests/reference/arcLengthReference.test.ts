import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve } from '../../src/engine/index';
import {
  KRONROD_15, arcLengthReference, bezierArcLength, bezierPoint, bezierSpeed, localMinima, polylineLength,
  referenceIntegral, rombergIntegral, type Point3,
} from './arcLengthReference';

// The reference has to be trusted before it judges the engine: its rules are checked on
// monomials, and its lengths against closed forms and against an unrelated rule (Romberg).

const PARABOLA: Point3[] = [[0, 0, 0], [1 / 3, 0, 0], [2 / 3, 1 / 3, 0], [1, 1, 0]];
const CUSP: Point3[] = [[0, 0, 0], [1, 1, 0], [0, 1, 0], [1, 0, 0]];
const NEAR_CUSP: Point3[] = [[0, 0, 0], [1, 1, 0], [0, 1, 1e-3], [1, 0, 0]];
const LOOP: Point3[] = [[0, 0, 0], [5, 4, 1], [-5, 4, -1], [0.2, 0, 0]];

describe('tests/reference/arcLengthReference', () => {
  describe('the G7/K15 rule', () => {
    const { nodes, kronrodWeights, gaussWeights } = KRONROD_15;
    // integral over [-1, 1] of x^k: 2 / (k + 1) for even k, 0 for odd k
    const moment = (k: number) => (k % 2 === 0 ? 2 / (k + 1) : 0);
    const kronrod = (k: number) =>
      kronrodWeights[7]! * 0 ** k + nodes.slice(0, 7).reduce((sum, x, j) => sum + kronrodWeights[j]! * (x ** k + (-x) ** k), 0);
    const gauss = (k: number) =>
      gaussWeights[3]! * 0 ** k + [1, 3, 5].reduce((sum, j, i) => sum + gaussWeights[i]! * (nodes[j]! ** k + (-nodes[j]!) ** k), 0);

    it('K15 integrates x^k exactly up to degree 22 (3n + 1 for n = 7)', () => {
      for (let k = 0; k <= 22; k++) expect(Math.abs(kronrod(k) - moment(k))).toBeLessThan(2e-16 * 8);
      expect(Math.abs(kronrod(24) - moment(24))).toBeGreaterThan(1e-12);
    });

    it('G7 integrates x^k exactly up to degree 13 and not 14', () => {
      for (let k = 0; k <= 13; k++) expect(Math.abs(gauss(k) - moment(k))).toBeLessThan(2e-16 * 8);
      expect(Math.abs(gauss(14) - moment(14))).toBeGreaterThan(1e-6);
    });
  });

  describe('referenceIntegral', () => {
    it('integrates a kink in the middle of a panel to 1e-15: |u - 1/3| over [0, 1] = 1/18 + 4/18 = 5/18', () => {
      const r = referenceIntegral((u) => Math.abs(u - 1 / 3), 0, 1);
      expect(Math.abs(r.value - 5 / 18)).toBeLessThan(1e-15);
    });

    it('integrates an endpoint singularity of the derivative: sqrt(u) over [0, 1] = 2/3', () => {
      expect(Math.abs(referenceIntegral(Math.sqrt, 0, 1).value - 2 / 3)).toBeLessThan(1e-15);
    });

    it('is 0 on an empty interval and refuses a reversed one', () => {
      expect(referenceIntegral(() => 1, 0.3, 0.3).value).toBe(0);
      expect(() => referenceIntegral(() => 1, 0.5, 0.2)).toThrow();
    });
  });

  describe('localMinima', () => {
    it('finds a kink, a smooth minimum and a minimum at an end', () => {
      const [kink] = localMinima((u) => Math.abs(u - 0.3141592653589793), 0, 1);
      expect(Math.abs(kink! - 0.3141592653589793)).toBeLessThan(1e-15);
      const [smooth] = localMinima((u) => Math.sqrt((u - 0.7) ** 2 + 1e-8), 0, 1);
      expect(Math.abs(smooth! - 0.7)).toBeLessThan(1e-7);
      expect(localMinima((u) => u * u + 1, 0, 1)).toEqual([0]);
      expect(localMinima(() => 5, 0, 1)).toEqual([]);
    });
  });

  describe('arcLengthReference', () => {
    it('measures any [0, u] of the exact cusp to its closed form (property)', () => {
      // w = 1 - 2u: s(u) = L/2 -+ ((1 + w^2)^(3/2) - 1) / 2 before / after the cusp, L = 2 sqrt 2 - 1.
      // A lone G7/K15 panel ending 2.5e-4 past the cusp has no node beyond it and is 2e-7 wrong.
      const length = arcLengthReference(bezierSpeed(CUSP));
      const exact = (u: number) => {
        const w = 1 - 2 * u, half = (2 * Math.SQRT2 - 1) / 2, part = ((1 + w * w) ** 1.5 - 1) / 2;
        return u <= 0.5 ? half - part : half + part;
      };
      for (const u of [0.5002468756611999, 0.4997531243388, 0.5 + 1e-9, 0.5]) expect(Math.abs(length(0, u) - exact(u))).toBeLessThan(1e-15);
      fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (u) => {
        expect(Math.abs(length(0, u) - exact(u))).toBeLessThan(1e-15);
      }), { seed: 42, numRuns: 100 });
    });

    it('integrates a kink anywhere in any interval: |u - c| over [a, b] (property)', () => {
      // closed form: ((b - c)|b - c| - (a - c)|a - c|) / 2
      fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }), (c, x, y) => {
          const a = Math.min(x, y), b = Math.max(x, y);
          const value = arcLengthReference((u) => Math.abs(u - c))(a, b);
          expect(Math.abs(value - ((b - c) * Math.abs(b - c) - (a - c) * Math.abs(a - c)) / 2)).toBeLessThan(1e-16);
        }), { seed: 42, numRuns: 100 });
    });
  });

  describe('rombergIntegral', () => {
    it('integrates e^u over [0, 1] to e - 1', () => {
      expect(Math.abs(rombergIntegral(Math.exp, 0, 1, 8) - (Math.E - 1))).toBeLessThan(1e-15);
    });
  });

  describe('bezierArcLength', () => {
    it('gives the parabola y = x^2 on [0, 1] its closed form sqrt(5)/2 + asinh(2)/4', () => {
      const exact = Math.sqrt(5) / 2 + Math.asinh(2) / 4; // 1.4789428575445974
      expect(Math.abs(bezierArcLength(PARABOLA) - exact) / exact).toBeLessThan(1e-15);
      // partial: length of y = x^2 on [0, a] is (a/2) sqrt(1 + 4a^2) + asinh(2a)/4
      const a = 0.37;
      const partial = (a / 2) * Math.sqrt(1 + 4 * a * a) + Math.asinh(2 * a) / 4;
      expect(Math.abs(bezierArcLength(PARABOLA, 0, a) - partial) / partial).toBeLessThan(1e-15);
    });

    it('gives the exact cusp its closed form 2 sqrt(2) - 1', () => {
      // speed 3|w| sqrt(1 + w^2), w = 1 - 2u; integral = 2 * (3/2) * (2^(3/2) - 1) / 3 = 2 sqrt 2 - 1
      const exact = 2 * Math.SQRT2 - 1;
      expect(Math.abs(bezierArcLength(CUSP) - exact) / exact).toBeLessThan(1e-15);
    });

    it('agrees with Romberg on 2^18 panels, and with itself started off the near-cusp, for the hard shapes', () => {
      for (const points of [NEAR_CUSP, LOOP]) {
        const value = bezierArcLength(points);
        expect(Math.abs(rombergIntegral(bezierSpeed(points), 0, 1, 18) - value) / value).toBeLessThan(1e-13);
        // 7 initial panels put u = 1/2 (the near-cusp) inside a panel rather than on an edge
        const shifted = referenceIntegral(bezierSpeed(points), 0, 1, { initialPanels: 7, relativeTolerance: 1e-16 }).value;
        expect(Math.abs(shifted - value) / value).toBeLessThan(1e-15);
      }
    });

    it('is the curve the engine builds from the same control points (point and speed)', () => {
      const curve = createCurve({ kind: 'bezier', points: NEAR_CUSP });
      const speed = bezierSpeed(NEAR_CUSP);
      const d = new Float64Array(3), p = new Float64Array(3);
      fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (u) => {
        curve.derivative(u, d);
        const engineSpeed = Math.hypot(d[0]!, d[1]!, d[2]!);
        expect(Math.abs(engineSpeed - speed(u))).toBeLessThan(1e-13 * (1 + engineSpeed));
        curve.point(u, p);
        const q = bezierPoint(NEAR_CUSP, u);
        expect(Math.hypot(p[0]! - q[0], p[1]! - q[1], p[2]! - q[2])).toBeLessThan(1e-14);
      }), { seed: 42, numRuns: 100 });
    });
  });

  describe('polylineLength', () => {
    it('sums the pieces: 5 + 12 + 7 = 24', () => {
      expect(polylineLength([[0, 0, 0], [3, 4, 0], [3, 4, 12], [5, 7, 18]])).toBe(24);
    });
  });
});
