import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { P1, P2, P3, RECORD, SOLVE, TABLE_PENDING, timeSlope, U1, U2, writeSegment } from '../../../src/engine/keyframes/bezierSegment';
import {
  BREAKS, certifyPiece, oneStepTime, pieceCertified, PIECES, TABLE, TABLE_SIZE, tableTime,
} from '../../../src/engine/keyframes/inverseTable';
import { seeded } from '../../helpers/seeded';
import { bisectTime } from './reference';

/** A segment on [0, 1] from value 0 to 1 with handles outDt, inDt (fractions of the span; overlong pairs are scaled). */
function segmentOf(outDt: number, inDt: number, outDv: number, inDv: number): Float64Array {
  const seg = new Float64Array(RECORD + TABLE_SIZE);
  expect(writeSegment(seg, 0, true, 'bezier', 0, 1, 0, 1, outDt, outDv, -inDt, inDv)).toBe(true);
  return seg;
}

const handle = fc.double({ min: 0, max: 1.5, noNaN: true });
const slope = fc.double({ min: -3, max: 3, noNaN: true });
/** Handles of 0.1 to 0.5 of the span, as an animator drags them (and the bench's). */
const ordinary = fc.tuple(fc.double({ min: 0.1, max: 0.5, noNaN: true }), fc.double({ min: 0.1, max: 0.5, noNaN: true }), slope, slope);

describe('keyframes/inverseTable', () => {
  describe('oneStepTime', () => {
    it('declines (NaN) until the table is written, and answers once tableTime has written it', () => {
      const seg = segmentOf(0.3, 0.2, 0.5, 0.5);
      expect(seg[SOLVE]).toBe(TABLE_PENDING);
      expect(oneStepTime(seg, 0, 0.4)).toBeNaN();
      const s = tableTime(seg, 0, 0.4);
      expect(seg[SOLVE]).not.toBe(TABLE_PENDING);
      expect(oneStepTime(seg, 0, 0.4)).toBe(s);
    });

    it('is the root to rounding wherever it answers, for any handles, overlong and of dt 0 included (property)', () => {
      fc.assert(fc.property(handle, handle, slope, slope, fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 20, maxLength: 20 }),
        (a, c, dvA, dvC, taus) => {
          const seg = segmentOf(a, c, dvA, dvC);
          if (seg[SOLVE] === 0) return;
          tableTime(seg, 0, 0.5);
          const u1 = seg[U1]!, u2 = seg[U2]!;
          for (const tau of taus) {
            const s = oneStepTime(seg, 0, tau);
            if (Number.isNaN(s)) continue;
            const reference = bisectTime([0, u1, u2, 1], tau);
            // as solveTime's own property: the time's rounding over the slope
            expect(Math.abs(s - reference), `tau ${tau}, u1 ${u1}, u2 ${u2}`).toBeLessThanOrEqual(1e-15 + 1e-15 / timeSlope(reference, u1, u2));
          }
        }), seeded(300));
    });

    it('answers for all but a sliver of tau on handles 0.1 to 0.5 of the span long', () => {
      let answered = 0, samples = 0;
      fc.assert(fc.property(ordinary, ([a, c, dvA, dvC]) => {
        const seg = segmentOf(a, c, dvA, dvC);
        tableTime(seg, 0, 0.5);
        for (let i = 0; i < 100; i++, samples++) if (!Number.isNaN(oneStepTime(seg, 0, (i + 0.5) / 100))) answered++;
      }), seeded());
      // measured 0.9997 over random taus (the pieces the certificate leaves out are at the very ends)
      expect(answered / samples).toBeGreaterThanOrEqual(0.995);
    });
  });

  describe('certifyPiece', () => {
    /** Piece j of a written table as the certificate reads it: q_k of w in [0, 1], from the table's coefficients of dt. */
    function pieceOf(seg: Float64Array, j: number): { q: number[]; width: number } {
      const width = BREAKS[j + 1]! - BREAKS[j]!;
      return { q: Array.from({ length: 6 }, (_, k) => seg[TABLE + 6 * j + k]! * width ** k), width };
    }

    it('certifies the pieces it certified when the table was written, and refuses one whose start is 1e-4 off', () => {
      const seg = segmentOf(0.25, 0.4, 1, -0.5);
      tableTime(seg, 0, 0.5);
      const u1 = seg[U1]!, u2 = seg[U2]!, p1 = seg[P1]!, p2 = seg[P2]!, p3 = seg[P3]!;
      for (const j of [0, 5, 12, PIECES - 1]) {
        expect(pieceCertified(seg, 0, j), `piece ${j}`).toBe(true);
        const { q, width } = pieceOf(seg, j);
        const sA = bisectTime([0, u1, u2, 1], BREAKS[j]!), sB = bisectTime([0, u1, u2, 1], BREAKS[j + 1]!);
        expect(certifyPiece(q, BREAKS[j]!, width, j === 0 ? 0 : sA, sB, p1, p2, p3)).toBe(true);
        // a start 1e-4 off leaves about 1e-12 after one step: far beyond half an ulp
        const off = q.slice();
        off[0] = off[0]! + (j === 0 ? 0 : 1e-4);
        off[3] = off[3]! + 1e-4;
        expect(certifyPiece(off, BREAKS[j]!, width, j === 0 ? 0 : sA, sB, p1, p2, p3), `piece ${j} off`).toBe(false);
      }
    });

    it('certifies nothing where X\' vanishes on the piece (a handle of dt 0 at the start)', () => {
      const seg = segmentOf(0, 0.3, 0, 0.5);
      tableTime(seg, 0, 0.5);
      expect(pieceCertified(seg, 0, 0)).toBe(false);
      expect(oneStepTime(seg, 0, 1e-3)).toBeNaN();
      // and the solve still finds the root there: X(s) ~ p2 s^2 near 0
      const s = tableTime(seg, 0, 1e-3);
      expect(Math.abs(s - bisectTime([0, seg[U1]!, seg[U2]!, 1], 1e-3))).toBeLessThan(1e-15);
    });
  });
});
