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

describe('speed/distanceTime (end slopes and interior slopes)', () => {
  describe('distanceTimeCurve', () => {
    it('takes end slopes 0 and 0 through two pairs as the Hermite cubic 3t^2 - 2t^3', () => {
      const e = distanceTimeCurve([[0, 0], [1, 1]], { startSlope: 0, endSlope: 0 });
      // t = 1/4: 3/16 - 2/64 = 0.15625, speed 6 t (1 - t) = 1.125; t = 1/2: 0.5, speed 1.5
      expect(Math.abs(e(0.25) - 0.15625)).toBeLessThan(1e-16);
      expect(Math.abs(e.velocity(0.25) - 1.125)).toBeLessThan(1e-15);
      expect(Math.abs(e(0.5) - 0.5)).toBeLessThan(1e-16);
      expect(Math.abs(e.velocity(0.5) - 1.5)).toBeLessThan(1e-15);
      expect([e.velocity(0), e.velocity(1)]).toEqual([0, 0]);
    });

    it('reads the slopes in normalized units: (2 s, 10 m) .. (6 s, 50 m) with slopes 0 is the same cubic', () => {
      const e = distanceTimeCurve([[2, 10], [6, 50]], { startSlope: 0, endSlope: 0 });
      for (const t of [0, 0.1, 0.25, 0.5, 0.9, 1]) expect(Math.abs(e(t) - t * t * (3 - 2 * t))).toBeLessThan(2e-16);
    });

    it('takes start slope 3, end slope 0 as 1 - (1 - t)^3, and limits a larger start slope to 3 (3 times the secant)', () => {
      // Hermite: 3 (t - 2t^2 + t^3) + (3t^2 - 2t^3) = 3t - 3t^2 + t^3 = 1 - (1 - t)^3, speed 3 (1 - t)^2
      for (const startSlope of [3, 5, 1e6]) {
        const e = distanceTimeCurve([[0, 0], [1, 1]], { startSlope, endSlope: 0 });
        expect(e.velocity(0)).toBe(3);
        for (const t of [0.2, 0.5, 0.7]) {
          expect(Math.abs(e(t) - (1 - (1 - t) ** 3))).toBeLessThan(1e-15);
          expect(Math.abs(e.velocity(t) - 3 * (1 - t) ** 2)).toBeLessThan(1e-15);
        }
      }
    });

    it('keeps a start slope on a hold at zero: the object holds still', () => {
      const e = distanceTimeCurve([[0, 0], [1, 0], [2, 1]], { startSlope: 2 });
      for (const t of [0, 0.1, 0.3, 0.5]) {
        expect(e(t)).toBe(0);
        expect(e.velocity(t)).toBe(0);
      }
    });

    it('changes nothing when the options are left out: the same numbers as without options', () => {
      const plain = distanceTimeCurve(DISTANCE_PAIRS);
      for (const options of [{}, { startSlope: undefined, endSlope: undefined, interiorSlopes: undefined }, { interiorSlopes: 'harmonic' as const }]) {
        const e = distanceTimeCurve(DISTANCE_PAIRS, options);
        for (let i = 0; i <= 200; i++) {
          expect(e(i / 200)).toBe(plain(i / 200));
          expect(e.velocity(i / 200)).toBe(plain.velocity(i / 200));
        }
      }
    });

    it("reproduces s = t^2 through (0, 0), (1/2, 1/4), (1, 1) with the parabolic slopes, where pchip's harmonic mean gets 3/4 of the speed", () => {
      // secants 1/2 and 3/2; parabolic slope at 1/2: (h1 a + h0 b) / (h0 + h1) = (1/4 + 3/4) / 1 = 1 = 2 t,
      // within 3 min(a, b) = 3/2; harmonic: 2 a b / (a + b) = (3/2) / 2 = 3/4
      const pairs: [number, number][] = [[0, 0], [0.5, 0.25], [1, 1]];
      const parabolic = distanceTimeCurve(pairs, { startSlope: 0, endSlope: 2, interiorSlopes: 'parabolic' });
      for (const t of [0, 0.1, 0.3, 0.5, 0.6, 0.9, 1]) {
        expect(Math.abs(parabolic(t) - t * t)).toBeLessThan(2e-16);
        expect(Math.abs(parabolic.velocity(t) - 2 * t)).toBeLessThan(1e-15);
      }
      const harmonic = distanceTimeCurve(pairs, { startSlope: 0, endSlope: 2 });
      expect(Math.abs(harmonic.velocity(0.5) - 0.75)).toBeLessThan(1e-15);
    });

    it('passes through its pairs, never goes back, and starts and ends at the given slopes where the end pieces allow (property)', () => {
      const slope = fc.oneof(fc.constant(0), fc.double({ min: 0, max: 10, noNaN: true }));
      const rule = fc.constantFrom('harmonic' as const, 'parabolic' as const);
      fc.assert(fc.property(forwardPairs, slope, slope, rule, (pairs, startSlope, endSlope, interiorSlopes) => {
        const e = distanceTimeCurve(pairs, { startSlope, endSlope, interiorSlopes });
        const unit = normalized(pairs);
        for (const [t, s] of unit) expect(Math.abs(e(t) - s)).toBeLessThan(1e-15);
        let previous = 0, backwards = 0;
        for (let i = 0; i <= 2000; i++) {
          const s = e(i / 2000);
          if (s < previous || s > 1 || !(e.velocity(i / 2000) >= 0)) backwards++;
          previous = s;
        }
        expect(backwards).toBe(0);
        // an end slope is kept unless it is over 3 times its piece's secant (then 3 times the secant) or the piece holds
        const first = (unit[1]![1] - unit[0]![1]) / (unit[1]![0] - unit[0]![0]);
        const n = unit.length;
        const last = (unit[n - 1]![1] - unit[n - 2]![1]) / (unit[n - 1]![0] - unit[n - 2]![0]);
        expect(Math.abs(e.velocity(0) - (first > 0 ? Math.min(startSlope, 3 * first) : 0))).toBeLessThan(1e-9 * (1 + startSlope));
        expect(Math.abs(e.velocity(1) - (last > 0 ? Math.min(endSlope, 3 * last) : 0))).toBeLessThan(1e-9 * (1 + endSlope));
      }), { seed: 42, numRuns: 100 });
    });

    it("refuses end slopes that are negative or not finite, naming 'startSlope' or 'endSlope'", () => {
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [1, 1]], { startSlope: -0.1 }), 'startSlope');
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [1, 1]], { startSlope: Number.NaN }), 'startSlope');
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [1, 1]], { endSlope: Number.POSITIVE_INFINITY }), 'endSlope');
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [1, 1]], { endSlope: -1 }), 'endSlope');
    });

    it("refuses an unknown interior slope rule, naming 'interiorSlopes'", () => {
      expectInvalidInput(() => distanceTimeCurve([[0, 0], [1, 1]], { interiorSlopes: 'akima' as 'harmonic' }), 'interiorSlopes');
    });
  });
});
