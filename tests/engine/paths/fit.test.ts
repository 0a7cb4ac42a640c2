import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fitPathKeys, PATH_FIT_KINDS, smoothAverage, type Curve } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded, walk } from '../../helpers/seeded';

/** A circle of radius 10 digitized at `count` points with seeded jitter of +-amount (a hand's noise). */
function noisyCircle(count: number, amount: number, seed = 7): number[][] {
  let s = seed;
  const random = () => { s = (s * 16807) % 2147483647; return s / 2147483647 - 0.5; };
  return Array.from({ length: count }, (_, i) => {
    const a = (2 * Math.PI * i) / count;
    return [10 * Math.cos(a) + amount * random(), 10 * Math.sin(a) + amount * random(), 0.3 * Math.sin(3 * a)];
  });
}

/**
 * The distance from every sample to the curve, measured on its own: the curve sampled at
 * `dense` parameters into a polyline, each sample's nearest point on the polyline. The polyline
 * lies within its sagitta of the curve, so this is the true distance to within that.
 */
function independentErrors(curve: Curve, samples: ArrayLike<number>[], dense = 8000): number[] {
  const us = Float64Array.from({ length: dense + 1 }, (_, i) => i / dense);
  const line = curve.pointsInto(us, new Float64Array(3 * (dense + 1)));
  return samples.map((q) => {
    let best = Infinity;
    for (let o = 0; o < 3 * dense; o += 3) {
      const ax = line[o]!, ay = line[o + 1]!, az = line[o + 2]!;
      const ux = line[o + 3]! - ax, uy = line[o + 4]! - ay, uz = line[o + 5]! - az;
      const wx = q[0]! - ax, wy = q[1]! - ay, wz = q[2]! - az, uu = ux * ux + uy * uy + uz * uz;
      const t = uu > 0 ? Math.min(1, Math.max(0, (ux * wx + uy * wy + uz * wz) / uu)) : 0;
      best = Math.min(best, (wx - t * ux) ** 2 + (wy - t * uy) ** 2 + (wz - t * uz) ** 2);
    }
    return Math.sqrt(best);
  });
}

describe('paths/fit', () => {
  describe('fitPathKeys', () => {
    // a hand-drawn circle: jitter of +-0.1, ten passes of averaging (the two ends keep their jitter)
    const samples = smoothAverage(noisyCircle(800, 0.2), { iterations: 10 });

    it.each(PATH_FIT_KINDS)('fits %s keys within the tolerance of every sample, with far fewer keys than samples', (kind) => {
      const tolerance = 0.1;
      const fit = fitPathKeys(samples, { kind, tolerance });
      expect(fit.maxError).toBeLessThanOrEqual(tolerance);
      // a polyline within 0.1 of a radius-10 circle has chords of at most 2 sqrt(2 r e) ~ 2.8, so the
      // 63 around need at least 23 keys; the cubics need fewer; all far fewer than the 800 samples
      expect(fit.keys.length).toBeLessThan(800 / 20);
      if (kind === 'polyline') expect(fit.keys.length).toBeGreaterThanOrEqual(23);
      if (kind === 'bezier') expect(fit.keys.length).toBeLessThan(800 / 50);
      const measured = independentErrors(fit.curve, samples);
      expect(Math.max(...measured)).toBeLessThanOrEqual(tolerance + 1e-6);
      // and the reported error is no understatement of what the curve does
      expect(fit.maxError).toBeGreaterThanOrEqual(Math.max(...measured) - 1e-6);
    });

    it('keys are samples, in order, from the first to the last, on the curve; Bezier key j is control point 3j', () => {
      for (const kind of PATH_FIT_KINDS) {
        const fit = fitPathKeys(samples, { kind, tolerance: 0.1 });
        const idx = Array.from(fit.sampleIndices);
        expect(idx[0]).toBe(0);
        expect(idx[idx.length - 1]).toBe(samples.length - 1);
        for (let j = 1; j < idx.length; j++) expect(idx[j]).toBeGreaterThan(idx[j - 1]!);
        fit.keys.forEach((key, j) => expect(Array.from(key)).toEqual(Array.from(samples[idx[j]!]!)));
        const n = fit.curve.segmentCount;
        expect(n).toBe(idx.length - 1);
        fit.keys.forEach((key, j) => {
          const at = fit.curve.point(j / n);
          for (let d = 0; d < 3; d++) expect(at[d]).toBeCloseTo(key[d]!, 10);
        });
        if (kind === 'bezier') {
          expect(fit.points.length).toBe(3 * fit.keys.length - 2);
          fit.keys.forEach((key, j) => expect(Array.from(fit.points[3 * j]!)).toEqual(Array.from(key)));
        } else {
          expect(fit.points.map((p) => Array.from(p))).toEqual(fit.keys.map((p) => Array.from(p)));
        }
      }
    });

    it('gives each key the time of its sample, so the drawing keeps its timing', () => {
      const times = samples.map((_, i) => 0.01 * i * i);
      const fit = fitPathKeys(samples, { kind: 'catmull-rom', tolerance: 0.1, times });
      expect(Array.from(fit.keyTimes!)).toEqual(Array.from(fit.sampleIndices, (i) => times[i]!));
      expect(fitPathKeys(samples, { kind: 'catmull-rom', tolerance: 0.1 }).keyTimes).toBeNull();
    });

    it('takes a straight line as its two ends', () => {
      const line = Array.from({ length: 50 }, (_, i) => [i, 2 * i, -i]);
      for (const kind of PATH_FIT_KINDS) {
        const fit = fitPathKeys(line, { kind, tolerance: 1e-6 });
        expect(Array.from(fit.sampleIndices)).toEqual([0, 49]);
        expect(fit.maxError).toBeLessThan(1e-9);
      }
    });

    it('stays within any tolerance on random walks, smoothed (seeded)', () => {
      const arbitrary = fc.record({
        points: walk({ minLength: 5, maxLength: 80, minStep: 0.2, maxStep: 1.5 }),
        kind: fc.constantFrom(...PATH_FIT_KINDS),
        tolerance: fc.double({ min: 0.01, max: 2, noNaN: true }),
      });
      fc.assert(fc.property(arbitrary, ({ points, kind, tolerance }) => {
        const fit = fitPathKeys(smoothAverage(points), { kind, tolerance });
        expect(fit.maxError).toBeLessThanOrEqual(tolerance);
        const measured = independentErrors(fit.curve, smoothAverage(points), 2000);
        expect(Math.max(...measured)).toBeLessThanOrEqual(tolerance + 1e-3 * tolerance + 1e-9);
      }), seeded(60));
    });

    it('refuses kinds it cannot fit, a tolerance <= 0, too few samples, times of another count', () => {
      expectInvalidInput(() => fitPathKeys(samples, { kind: 'b-spline' as 'bezier', tolerance: 1 }), 'kind');
      expectInvalidInput(() => fitPathKeys(samples, { kind: 'lagrange' as 'bezier', tolerance: 1 }), 'kind');
      expectInvalidInput(() => fitPathKeys(samples, { kind: 'bezier', tolerance: 0 }), 'tolerance');
      expectInvalidInput(() => fitPathKeys(samples, { kind: 'bezier', tolerance: NaN }), 'tolerance');
      expectInvalidInput(() => fitPathKeys([[0, 0, 0]], { kind: 'polyline', tolerance: 1 }), 'points');
      expectInvalidInput(() => fitPathKeys([[0, 0, 0], [1, NaN, 0]], { kind: 'polyline', tolerance: 1 }), 'points[1]');
      expectInvalidInput(() => fitPathKeys(samples, { kind: 'polyline', tolerance: 1, times: [0, 1] }), 'times');
    });
  });
});
