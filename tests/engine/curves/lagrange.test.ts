import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve, type Curve } from '../../../src/engine/index';
import { expectVecClose, grid, maxAbs } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { coordinate, parameter, seeded } from '../../helpers/seeded';

/** A polynomial in u per coordinate, monomial coefficients a[d][k] of u^k. */
type Poly3 = number[][];

const evaluate = (a: Poly3, u: number): number[] => a.map((c) => c.reduce((sum, ck, k) => sum + ck * u ** k, 0));
const evaluateDerivative = (a: Poly3, u: number): number[] => a.map((c) => c.reduce((sum, ck, k) => (k > 0 ? sum + k * ck * u ** (k - 1) : sum), 0));
const evaluateSecond = (a: Poly3, u: number): number[] =>
  a.map((c) => c.reduce((sum, ck, k) => (k > 1 ? sum + k * (k - 1) * ck * u ** (k - 2) : sum), 0));

describe('curves/lagrange', () => {
  describe('createCurve({ kind: "lagrange" })', () => {
    // P(u) = (u^3, 2u^2 - u, 1 - 3u) sampled at the default knots 0, 1/3, 2/3, 1:
    //   P0 = (0, 0, 1), P1 = (1/27, -1/9, 0), P2 = (8/27, 2/9, -1), P3 = (1, 1, -2)
    const cubic: Poly3 = [[0, 0, 0, 1], [0, -1, 2, 0], [1, -3, 0, 0]];
    const points = [0, 1 / 3, 2 / 3, 1].map((u) => evaluate(cubic, u));
    const curve = createCurve({ kind: 'lagrange', points });

    it('is one polynomial segment through all its points', () => {
      expect(curve.kind).toBe('lagrange');
      expect(curve.segmentCount).toBe(1);
      expect(curve.interpolating).toBe(true);
      expectVecClose(points[1]!, [1 / 27, -1 / 9, 0], 1e-16, 'sample P1');
      [0, 1 / 3, 2 / 3, 1].forEach((u, i) => expectVecClose(curve.point(u), points[i]!, 1e-15, `P(${u}) = P${i}`));
    });

    it('reproduces the cubic its points came from, with its derivatives', () => {
      // P(1/2) = (1/8, 0, -1/2); P'(u) = (3u^2, 4u - 1, -3), P'(1/2) = (3/4, 1, -3); P''(u) = (6u, 4, 0)
      expectVecClose(curve.point(0.5), [0.125, 0, -0.5], 1e-15, 'P(1/2)');
      expectVecClose(curve.derivative(0.5), [0.75, 1, -3], 1e-14, "P'(1/2)");
      expectVecClose(curve.secondDerivative(0.5), [3, 4, 0], 1e-13, "P''(1/2)");
      for (const u of grid(20)) {
        expectVecClose(curve.point(u), evaluate(cubic, u), 1e-15, `P(${u})`);
        expectVecClose(curve.derivative(u), evaluateDerivative(cubic, u), 1e-14, `P'(${u})`);
        expectVecClose(curve.secondDerivative(u), evaluateSecond(cubic, u), 1e-13, `P''(${u})`);
      }
    });

    it('is the line through two points', () => {
      const line = createCurve({ kind: 'lagrange', points: [[0, 1, 2], [4, 1, -2]] });
      // P(u) = (4u, 1, 2 - 4u): P(0.25) = (1, 1, 1), P' = (4, 0, -4), P'' = 0
      expectVecClose(line.point(0.25), [1, 1, 1], 1e-15, 'P(0.25)');
      expectVecClose(line.derivative(0.6), [4, 0, -4], 1e-15, "P'");
      expectVecClose(line.secondDerivative(0.6), [0, 0, 0], 0, "P''");
    });

    it('passes through its points at custom knots', () => {
      const knots = [0, 0.1, 0.5, 0.55, 1];
      const ps = [[0, 0, 0], [1, 3, -1], [2, -1, 4], [0, 0, 2], [5, 5, 5]];
      const custom = createCurve({ kind: 'lagrange', points: ps, knots });
      // 1e-12: the close knots 0.5 and 0.55 make the divided differences large
      knots.forEach((u, i) => expectVecClose(custom.point(u), ps[i]!, 1e-12, `P(${u}) = P${i}`));
      // and these knots change the curve: at u = 0.25 it is not the default-knot polynomial
      const uniform = createCurve({ kind: 'lagrange', points: ps });
      expect(maxAbs(custom.point(0.25).map((x, d) => x - uniform.point(0.25)[d]!))).toBeGreaterThan(0.1);
    });

    it('reproduces any polynomial of degree N - 1 exactly, at random knots (seeded)', () => {
      const spec = fc.integer({ min: 2, max: 7 }).chain((count) => fc.record({
        coefficients: fc.array(fc.array(coordinate(5), { minLength: count, maxLength: count }), { minLength: 3, maxLength: 3 }),
        gaps: fc.array(fc.double({ min: 1, max: 3, noNaN: true }), { minLength: count - 1, maxLength: count - 1 }),
      }));
      fc.assert(fc.property(spec, parameter, ({ coefficients, gaps }, u) => {
        const total = gaps.reduce((a, b) => a + b, 0);
        const knots = [0];
        for (let i = 0; i < gaps.length - 1; i++) knots.push(knots[i]! + gaps[i]! / total);
        knots.push(1);
        const curve: Curve = createCurve({ kind: 'lagrange', points: knots.map((k) => evaluate(coefficients, k)), knots });
        // coefficients up to 5 and gaps at least 1/19 of [0, 1]: the Newton form loses a few
        // digits to divided differences, so the tolerances grow with the derivative order
        expectVecClose(curve.point(u), evaluate(coefficients, u), 1e-11, `P(${u})`);
        expectVecClose(curve.derivative(u), evaluateDerivative(coefficients, u), 1e-9, `P'(${u})`);
        expectVecClose(curve.secondDerivative(u), evaluateSecond(coefficients, u), 1e-7, `P''(${u})`);
      }), seeded());
    });

    it('refuses knots of the wrong count, out of order, not spanning [0, 1], or not finite', () => {
      const ps = [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 0, 1]];
      expectInvalidInput(() => createCurve({ kind: 'lagrange', points: ps, knots: [0, 0.5, 1] }), 'knots');
      expectInvalidInput(() => createCurve({ kind: 'lagrange', points: ps, knots: [0, 0.2, 0.4, 0.6, 1] }), 'knots');
      expectInvalidInput(() => createCurve({ kind: 'lagrange', points: ps, knots: [0, 0.6, 0.4, 1] }), 'knots[2]');
      expectInvalidInput(() => createCurve({ kind: 'lagrange', points: ps, knots: [0, 0.5, 0.5, 1] }), 'knots[2]');
      expectInvalidInput(() => createCurve({ kind: 'lagrange', points: ps, knots: [0.1, 0.2, 0.4, 1] }), 'knots');
      expectInvalidInput(() => createCurve({ kind: 'lagrange', points: ps, knots: [0, 0.2, 0.4, 0.9] }), 'knots');
      expectInvalidInput(() => createCurve({ kind: 'lagrange', points: ps, knots: [0, NaN, 0.4, 1] }), 'knots[1]');
      expectInvalidInput(() => createCurve({ kind: 'lagrange', points: ps, knots: [0, 0.2, Infinity, 1] }), 'knots[2]');
    });
  });
});
