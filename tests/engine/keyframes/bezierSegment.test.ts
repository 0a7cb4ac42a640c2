import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  endSlope, RECORD, SOLVE, solveTime, TABLE_PENDING, timeSlope, U1, U2, writeSegment,
} from '../../../src/engine/keyframes/bezierSegment';
import { TABLE_SIZE, tableTime } from '../../../src/engine/keyframes/inverseTable';
import { seeded } from '../../helpers/seeded';
import { bezier, bisectTime } from './reference';

/** X(s) of a segment with time control points 0, u1, u2, 1, as the reference writes it. */
const timeOf = (u1: number, u2: number, s: number) => bezier(0, u1, u2, 1, s);

/** A handle pair that may be overlong (dt sum up to 10 spans) or of dt 0 (fast-check likes the ends). */
const overlong = fc.tuple(fc.double({ min: 0, max: 10, noNaN: true }), fc.double({ min: 0, max: 10, noNaN: true }),
  fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }));

function segmentOf(outDt: number, inDt: number, outDv: number, inDv: number, span = 1): Float64Array {
  const seg = new Float64Array(RECORD + TABLE_SIZE);
  expect(writeSegment(seg, 0, true, 'bezier', 2, 2 + span, 0, 1, outDt * span, outDv, -inDt * span, inDv)).toBe(true);
  return seg;
}

describe('keyframes/bezierSegment', () => {
  describe('writeSegment', () => {
    it('keeps time monotone however long the handles: 0 <= u1 <= u2 <= 1 (property)', () => {
      fc.assert(fc.property(overlong, fc.double({ min: 0.01, max: 100, noNaN: true }), ([a, c, dvA, dvC], span) => {
        const seg = segmentOf(a, c, dvA, dvC, span);
        const u1 = seg[U1]!, u2 = seg[U2]!;
        expect(0 <= u1 && u1 <= u2 && u2 <= 1, `u1 ${u1}, u2 ${u2}`).toBe(true);
        // dense X(s) never decreases
        let previous = 0, backwards = 0;
        for (let j = 1; j <= 400; j++) {
          const x = timeOf(u1, u2, j / 400);
          if (x < previous) backwards++;
          previous = x;
        }
        expect(backwards).toBe(0);
      }), seeded());
    });

    it('scales an overlong pair by span / (dt sum), as correct_bezpart: u1 = u2 = a / (a + c)', () => {
      const seg = segmentOf(3, 1, 3, 0);
      expect(seg[U1]).toBe(0.75);
      expect(seg[U2]).toBe(0.75);
      expect(seg[SOLVE]).toBe(TABLE_PENDING);
    });

    it('refuses to write a segment off the thirds into a record without room for its table (the track makes room)', () => {
      expect(() => writeSegment(new Float64Array(RECORD), 0, false, 'bezier', 0, 1, 0, 1, 0.3, 0, -0.5, 0)).toThrow(/without room for tables/);
      expect(writeSegment(new Float64Array(RECORD), 0, false, 'bezier', 0, 3, 0, 1, 1, 0.2, -1, 0.4)).toBe(true);
    });

    it('needs no time solve with handles at a third, nor on constant and linear segments', () => {
      expect(segmentOf(1 / 3, 1 / 3, 0.2, -0.4)[SOLVE]).toBe(0);
      for (const ipo of ['constant', 'linear'] as const) {
        const seg = new Float64Array(RECORD);
        writeSegment(seg, 0, false, ipo, 0, 1, 0, 1, 0.9, 5, -0.01, 5);
        expect(seg[SOLVE]).toBe(0);
      }
      expect(segmentOf(0.3, 1 / 3, 0, 0)[SOLVE]).toBe(TABLE_PENDING);
    });
  });

  describe('solveTime', () => {
    const handlePair = fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))
      .map(([a, b]) => [Math.min(a, b), Math.max(a, b)] as const);

    it('finds s with X(s) = tau to rounding, the same s as bisection where X is not flat (property)', () => {
      fc.assert(fc.property(handlePair, fc.double({ min: 0, max: 1, noNaN: true }), ([u1, u2], tau) => {
        const s = solveTime(tau, u1, u2);
        expect(s).toBeGreaterThanOrEqual(0);
        expect(s).toBeLessThanOrEqual(1);
        // time residual: X is computed with a few roundings of numbers <= 1
        expect(Math.abs(timeOf(u1, u2, s) - tau)).toBeLessThanOrEqual(4e-16);
        const reference = bisectTime([0, u1, u2, 1], tau);
        const slope = timeSlope(reference, u1, u2);
        // |ds| <= |dX| / X': the two differ by the time rounding over the slope
        expect(Math.abs(s - reference)).toBeLessThanOrEqual(1e-15 + 1e-15 / slope);
      }), seeded(1000));
    });

    it('is increasing in tau on every segment of random overlong handles, from the segment\'s table start (property)', () => {
      fc.assert(fc.property(overlong, ([a, c, dvA, dvC]) => {
        const seg = segmentOf(a, c, dvA, dvC);
        const u1 = seg[U1]!, u2 = seg[U2]!;
        let previous = -1, backwards = 0, residual = 0;
        for (let j = 0; j <= 1000; j++) {
          const tau = j / 1000;
          // what evaluate uses: s = tau at thirds, else the solve from the inverse table's Hermite start
          const s = seg[SOLVE] === 0 ? tau : tableTime(seg, 0, tau);
          if (!(s > previous)) backwards++;
          residual = Math.max(residual, Math.abs(timeOf(u1, u2, s) - tau));
          previous = s;
        }
        expect(backwards).toBe(0);
        // a few ulp: de Casteljau's own rounding near tau = 1 is that large
        expect(residual).toBeLessThanOrEqual(1e-15);
      }), seeded());
    });

    it('is exact at the ends and at handles of a third', () => {
      expect(solveTime(0, 0.2, 0.9)).toBe(0);
      expect(solveTime(1, 0.2, 0.9)).toBe(1);
      expect(Math.abs(solveTime(0.3, 1 / 3, 2 / 3) - 0.3)).toBeLessThanOrEqual(1e-16);
    });

    it('solves a steep corner: handles of dt 0 make X(s) = 3 s^2 - 2 s^3, so X = 1e-12 at s = 5.7735e-7', () => {
      // 3 s^2 - 2 s^3 = 1e-12: s = sqrt(1e-12 / 3) (1 + s / 3 + ...), s^3 term below 1e-19
      const s = solveTime(1e-12, 0, 1);
      const expected = Math.sqrt(1e-12 / 3) * (1 + Math.sqrt(1e-12 / 3) / 3);
      expect(Math.abs(s - expected) / expected).toBeLessThan(1e-12);
    });
  });

  describe('endSlope', () => {
    it('is the limit of dV/dX where X\' = 0 at an end', () => {
      // a = 0, d = 0, b = 0.5, e = 1: e / b = 2; a vertical handle (d != 0): +-Infinity
      expect(endSlope(true, 0, 0.5, 0, 1, 0)).toBe(2);
      expect(endSlope(true, 0, 0.5, -0.5, 1, 0)).toBe(-Infinity);
      // b = 0 too: X = s^3, the limit f / c unless e != 0
      expect(endSlope(true, 0, 0, 0, 0, 3)).toBe(3);
      expect(endSlope(true, 0, 0, 0, 2, 3)).toBe(Infinity);
      // the end s = 1 mirrors it: c = 0, f = 0, b = 0.25, e = -1: -4
      expect(endSlope(false, 0.75, 1, 0, -1, 0)).toBe(-4);
      expect(endSlope(false, 1, 1, 6, 0, 0)).toBe(6);
    });

    it('agrees with V\'(s) / X\'(s) just inside the end (property)', () => {
      const diff = fc.double({ min: -3, max: 3, noNaN: true });
      fc.assert(fc.property(fc.double({ min: 0.01, max: 1, noNaN: true }), diff, diff, (u2, e, f) => {
        // start end with u1 = 0 and d = 0: V'(s) = 3 (2 s (1-s) e + s^2 f)
        const s = 1e-7;
        const ratio = (2 * s * (1 - s) * e + s * s * f) / (timeSlope(s, 0, u2) / 3);
        expect(Math.abs(endSlope(true, 0, u2, 0, e, f) - ratio)).toBeLessThan(1e-5 * (1 + Math.abs(ratio)) / u2);
      }), seeded());
    });
  });
});
