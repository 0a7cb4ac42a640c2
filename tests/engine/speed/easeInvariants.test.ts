/**
 * The shared invariant check run over every ease and speed curve: it maps [0, 1] onto
 * [0, 1] with the ends exact, never goes back, its `velocity` is the derivative of its
 * distance, never negative, continuous where the pieces join, and integrates to 1; time
 * outside [0, 1] is refused.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { expectInvalidInput } from '../../helpers/invalid';
import { derivative, integrate } from '../../reference/numeric';
import { EASE_CASES } from './easeCases';

const H = 1e-3;

describe('speed (every ease and speed curve)', () => {
  for (const { name, ease, joins } of EASE_CASES) {
    describe(name, () => {
      it('maps 0 to exactly 0 and 1 to exactly 1', () => {
        expect(ease(0)).toBe(0);
        expect(ease(1)).toBe(1);
      });

      it('never goes back and stays in [0, 1], also an ulp either side of every join', () => {
        const ts: number[] = [];
        for (let i = 0; i <= 10000; i++) ts.push(i / 10000);
        for (const j of joins) ts.push(j * (1 - 2 ** -52), j, Math.min(1, j * (1 + 2 ** -52) + 2 ** -1074));
        ts.sort((a, b) => a - b);
        let previous = 0, backwards = 0, outside = 0;
        for (const t of ts) {
          const s = ease(t);
          if (s < previous) backwards++;
          if (!(s >= 0 && s <= 1)) outside++;
          previous = s;
        }
        expect(backwards).toBe(0);
        expect(outside).toBe(0);
      });

      it('has a velocity that is the derivative of its distance (property, away from joins)', () => {
        fc.assert(fc.property(fc.double({ min: 2 * H, max: 1 - 2 * H, noNaN: true }), (t) => {
          fc.pre(joins.every((j) => Math.abs(t - j) > 2 * H));
          expect(Math.abs(ease.velocity(t) - derivative(ease, t, H))).toBeLessThan(1e-9);
        }), { seed: 42, numRuns: 100 });
      });

      it('has a velocity that is never negative', () => {
        let negative = 0;
        for (let i = 0; i <= 10000; i++) if (!(ease.velocity(i / 10000) >= 0)) negative++;
        for (const j of joins) if (!(ease.velocity(j) >= 0)) negative++;
        expect(negative).toBe(0);
      });

      // (an ease in one piece is continuous by its formula; the derivative check above covers it)
      if (joins.length > 0) it('has a velocity that is continuous where its pieces join', () => {
        for (const j of joins) {
          // 1e-12 either side: the steepest ramp here accelerates at 2000 / unit time
          const before = ease.velocity(j - 1e-12), at = ease.velocity(j), after = ease.velocity(Math.min(1, j + 1e-12));
          expect(Math.abs(before - at), `at ${j}`).toBeLessThan(1e-7);
          expect(Math.abs(after - at), `at ${j}`).toBeLessThan(1e-7);
        }
      });

      it('covers the whole distance: the integral of velocity over [0, 1] is 1, and over [0, t] is ease(t)', () => {
        expect(Math.abs(integrate(ease.velocity, 0, 1, joins) - 1)).toBeLessThan(1e-12);
        fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (t) => {
          expect(Math.abs(integrate(ease.velocity, 0, t, joins) - ease(t))).toBeLessThan(1e-12);
        }), { seed: 42, numRuns: 100 });
      });

      it("refuses time outside [0, 1] on 't', for distance and velocity", () => {
        for (const t of [-1e-9, 1 + 1e-9, -1, 2, Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY]) {
          expectInvalidInput(() => ease(t), 't');
          expectInvalidInput(() => ease.velocity(t), 't');
        }
      });
    });
  }
});
