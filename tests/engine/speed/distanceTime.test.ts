import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { distanceTimeCurve } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { derivative } from '../../reference/numeric';
import { DISTANCE_PAIRS } from './easeCases';

/** Random (t, s) pairs going forward in time and never back in distance, covering some distance. */
const forwardPairs = fc.array(
  fc.tuple(fc.double({ min: 0.05, max: 10, noNaN: true }), fc.oneof(fc.constant(0), fc.double({ min: 0.01, max: 10, noNaN: true }))),
  { minLength: 1, maxLength: 8 },
).filter((steps) => steps.some(([, ds]) => ds > 0)).map((steps) => {
  const pairs: [number, number][] = [[-3, 7]];
  for (const [dt, ds] of steps) {
    const [t, s] = pairs[pairs.length - 1]!;
    pairs.push([t + dt, s + ds]);
  }
  return pairs;
});

/** The pairs scaled to t and s in [0, 1], as the curve reads them. */
function normalized(pairs: readonly (readonly [number, number])[]): [number, number][] {
  const [t0, s0] = pairs[0]!, [t1, s1] = pairs[pairs.length - 1]!;
  return pairs.map(([t, s]) => [(t - t0) / (t1 - t0), (s - s0) / (s1 - s0)]);
}

describe('speed/distanceTime', () => {
  describe('distanceTimeCurve', () => {
    it('passes through its pairs, normalized: (2 s, 10 m) .. (6 s, 50 m) become (0, 0) .. (1, 1)', () => {
      const e = distanceTimeCurve(DISTANCE_PAIRS);
      // t' = (t - 2) / 4, s' = (s - 10) / 40: (3, 14) -> (0.25, 0.1), (4, 14) -> (0.5, 0.1), (5, 40) -> (0.75, 0.75)
      expect(e(0)).toBe(0);
      expect(Math.abs(e(0.25) - 0.1)).toBeLessThan(1e-16);
      expect(Math.abs(e(0.5) - 0.1)).toBeLessThan(1e-16);
      expect(Math.abs(e(0.75) - 0.75)).toBeLessThan(1e-16);
      expect(e(1)).toBe(1);
    });

    it('holds still where the distance does: constant and at zero speed from 3 s to 4 s', () => {
      const e = distanceTimeCurve(DISTANCE_PAIRS);
      for (const t of [0.25, 0.3, 0.4, 0.5]) {
        expect(e(t)).toBe(e(0.25));
        expect(e.velocity(t)).toBe(0);
      }
    });

    it('is the straight line s = t through two pairs', () => {
      const e = distanceTimeCurve([[1, 2], [3, 6]]);
      for (const t of [0, 0.2, 0.5, 0.9, 1]) {
        expect(Math.abs(e(t) - t)).toBeLessThan(2e-16);
        expect(Math.abs(e.velocity(t) - 1)).toBeLessThan(1e-15);
      }
    });

    it('passes through random forward pairs, never goes back, and has velocity >= 0 (property)', () => {
      fc.assert(fc.property(forwardPairs, (pairs) => {
        const e = distanceTimeCurve(pairs);
        for (const [t, s] of normalized(pairs)) expect(Math.abs(e(t) - s)).toBeLessThan(1e-15);
        let previous = 0, backwards = 0, negative = 0;
        for (let i = 0; i <= 2000; i++) {
          const s = e(i / 2000);
          if (s < previous || s > 1) backwards++;
          if (!(e.velocity(i / 2000) >= 0)) negative++;
          previous = s;
        }
        expect(backwards).toBe(0);
        expect(negative).toBe(0);
        expect([e(0), e(1)]).toEqual([0, 1]);
      }), { seed: 42, numRuns: 100 });
    });

    it('has a velocity continuous at its pairs and equal to the derivative between them (property)', () => {
      fc.assert(fc.property(forwardPairs, fc.double({ min: 0.01, max: 0.99, noNaN: true }), (pairs, t) => {
        const e = distanceTimeCurve(pairs);
        const knots = normalized(pairs).map(([tk]) => tk);
        for (const tk of knots.slice(1, -1)) {
          const scale = 1 + Math.abs(e.velocity(tk));
          expect(Math.abs(e.velocity(tk - 1e-13) - e.velocity(tk + 1e-13)) / scale).toBeLessThan(1e-6);
        }
        const gap = Math.min(...knots.map((tk) => Math.abs(tk - t)));
        fc.pre(gap > 1e-3);
        const h = gap / 4;
        expect(Math.abs(e.velocity(t) - derivative(e, t, h))).toBeLessThan(1e-7 * (1 + Math.abs(e.velocity(t))));
      }), { seed: 42, numRuns: 100 });
    });

    it("refuses pairs that go back in distance, naming the pair: 'pairs[2].s'", () => {
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [1, 0.5], [2, 0.4], [3, 1]]), 'pairs[2].s');
    });

    it("refuses pairs that go back in time or stand still in it: 'pairs[i].t'", () => {
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [2, 0.5], [1, 0.7], [3, 1]]), 'pairs[2].t');
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [0, 0.5], [3, 1]]), 'pairs[1].t');
    });

    it('refuses numbers that are not finite, naming the pair and coordinate', () => {
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [Number.NaN, 0.5], [3, 1]]), 'pairs[1].t');
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [1, 0.5], [3, Number.POSITIVE_INFINITY]]), 'pairs[2].s');
    });

    it('refuses fewer than two pairs, malformed pairs, and pairs that cover no distance', () => {
      expectInvalidInput(() => distanceTimeCurve([[0, 0]]), 'pairs');
      expectInvalidInput(() => distanceTimeCurve([]), 'pairs');
      expectInvalidInput(() => distanceTimeCurve(null as unknown as [number, number][]), 'pairs');
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [1, 2, 3] as unknown as [number, number]]), 'pairs[1]');
      expectInvalidInput(() => distanceTimeCurve([[0, 5], [1, 5], [2, 5]]), 'pairs');
    });
  });
});

describe('speed/distanceTime (scaled times)', () => {
  describe('distanceTimeCurve', () => {
    it('refuses times that become equal once scaled to [0, 1], rather than returning NaN', () => {
      // (5e-324 - 0) / 3 underflows to 0: the first two times merge
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [5e-324, 0.5], [3, 1]]), 'pairs[1].t');
    });
  });
});
