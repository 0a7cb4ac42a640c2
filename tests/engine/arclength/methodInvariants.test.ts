/**
 * The shared invariant check run over every arc-length method: whatever the method, a
 * length matches the reference within the method's budget, adds up over parts, grows with
 * the range, is at least the chord, ignores rigid motion and direction, scales with the
 * curve; and its parameterization maps the ends exactly, is monotone, inverts itself and
 * keeps a normalized table.
 */
import { describe, expect, it } from 'vitest';
import {
  ARC_LENGTH_METHODS, arcLength, createCurve, parameterizeByArcLength, type ArcLengthMethod,
} from '../../../src/engine/index';
import { ALL_SHAPES, moved, referenceLength, relativeError, type Shape } from './shapes';

interface Budget {
  /** The shapes the method applies to. */
  applies: (shape: Shape) => boolean;
  /** Relative error of the whole length at default options. */
  length: number;
  /** |reference distance to u(s) - s| / length. */
  inverse: number;
}

// Measured errors are in the report: the budgets sit a few times above the worst of them.
const BUDGETS: Record<ArcLengthMethod, Budget> = {
  'analytic': { applies: (s) => s.polyline, length: 1e-15, inverse: 1e-15 },
  // 1000 samples: h^2 error up to 6.2e-6 (the helix), and linear interpolation between them
  'forward-differencing': { applies: (s) => s.polynomial, length: 1e-5, inverse: 1e-5 },
  'supersampling': { applies: () => true, length: 1e-5, inverse: 1e-5 },
  'adaptive': { applies: () => true, length: 1e-8, inverse: 1e-7 },
  // plain Gauss only where the speed is smooth and far from zero (see gauss.test.ts for the near-cusp)
  'gauss': { applies: (s) => s.smooth, length: 2e-6, inverse: 3e-6 },
  'adaptive-gauss': { applies: () => true, length: 1e-12, inverse: 1e-10 },
};

function reversed(shape: Shape) {
  const points = [...shape.points!].reverse();
  return shape.curve.kind === 'polyline' ? createCurve({ kind: 'polyline', points }) : createCurve({ kind: 'bezier', points });
}

describe('arclength (every method)', () => {
  for (const method of ARC_LENGTH_METHODS) {
    const budget = BUDGETS[method];
    describe(method, () => {
      for (const shape of ALL_SHAPES.filter(budget.applies)) {
        describe(shape.name, () => {
          const length = arcLength(shape.curve, { method });

          it('matches the reference within its budget', () => {
            expect(relativeError(length, shape.length)).toBeLessThanOrEqual(budget.length);
          });

          it('adds up over parts: length(0, a) + length(a, 1) = length', () => {
            for (const a of [0.3, 0.5, 0.6180339887498949]) {
              const sum = arcLength(shape.curve, { method, to: a }) + arcLength(shape.curve, { method, from: a });
              expect(relativeError(sum, length), `a = ${a}`).toBeLessThanOrEqual(2 * budget.length + 4e-16);
              expect(Math.abs(arcLength(shape.curve, { method, to: a }) - referenceLength(shape, 0, a)) / shape.length)
                .toBeLessThanOrEqual(budget.length + 4e-16);
            }
          });

          it('grows with the range, is 0 on an empty one, and is never shorter than the chord', () => {
            let previous = 0;
            const p = new Float64Array(3), q = shape.curve.point(0);
            for (let i = 0; i <= 16; i++) {
              const to = i / 16;
              const part = arcLength(shape.curve, { method, to });
              if (i === 0) expect(part).toBe(0);
              expect(part).toBeGreaterThanOrEqual(previous);
              shape.curve.point(to, p);
              expect(part).toBeGreaterThanOrEqual(Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, p[2]! - q[2]!) * (1 - 1e-14));
              previous = part;
            }
            expect(arcLength(shape.curve, { method, from: 0.37, to: 0.37 })).toBe(0);
          });

          // a rotated straight Bezier has c2, c3 ~ 1e-16 rather than 0, which 'analytic' refuses
          if (shape.points && (method !== 'analytic' || shape.curve.kind === 'polyline')) {
            it('ignores rigid motion and direction, and scales with the curve', () => {
              const slack = budget.length + 1e-14;
              expect(relativeError(arcLength(moved(shape), { method }), shape.length)).toBeLessThanOrEqual(slack);
              expect(relativeError(arcLength(moved(shape, 2.5), { method }), 2.5 * shape.length)).toBeLessThanOrEqual(slack);
              expect(relativeError(arcLength(reversed(shape), { method }), shape.length)).toBeLessThanOrEqual(slack);
            });
          }

          describe('parameterizeByArcLength', () => {
            const param = parameterizeByArcLength(shape.curve, { method });

            it('has the same length and method, and maps the ends exactly', () => {
              expect(param.length).toBe(length);
              expect(param.method).toBe(method);
              expect(param.parameterAt(0)).toBe(0);
              expect(param.parameterAt(param.length)).toBe(1);
              expect(param.distanceAt(0)).toBe(0);
              expect(param.distanceAt(1)).toBe(param.length);
            });

            it('is monotone: u(s) and s(u) never go back', () => {
              let lastU = 0, lastS = 0, backwards = 0;
              for (let i = 0; i <= 2000; i++) {
                const u = param.parameterAt((param.length * i) / 2000);
                const s = param.distanceAt(i / 2000);
                if (u < lastU || s < lastS) backwards++;
                lastU = u;
                lastS = s;
              }
              expect(backwards).toBe(0);
            });

            it('inverts itself and agrees with the reference within its budget', () => {
              let self = 0, reference = 0;
              for (let i = 0; i <= 30; i++) {
                const s = (param.length * i) / 30;
                const u = param.parameterAt(s);
                self = Math.max(self, Math.abs(param.distanceAt(u) - s) / param.length);
                reference = Math.max(reference, Math.abs(referenceLength(shape, 0, u) - s * (shape.length / param.length)) / shape.length);
              }
              expect(self).toBeLessThanOrEqual(Math.max(1e-12, budget.length));
              expect(reference).toBeLessThanOrEqual(budget.inverse);
            });

            it('keeps a normalized, increasing table', () => {
              const { u, s } = param.table();
              expect([u[0], s[0], u[u.length - 1], s[s.length - 1]]).toEqual([0, 0, 1, 1]);
              let bad = 0;
              for (let k = 1; k < u.length; k++) if (!(u[k]! > u[k - 1]! && s[k]! > s[k - 1]!)) bad++;
              expect(bad).toBe(0);
            });
          });
        });
      }
    });
  }
});
