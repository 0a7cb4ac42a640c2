import { describe, expect, it } from 'vitest';
import { arcLength, parameterizeByArcLength } from '../../../src/engine/index';
import { bezierPoint, type Point3 } from '../../reference/arcLengthReference';
import { expectInvalidInput } from '../../helpers/invalid';
import {
  catmullRom, gentleParabola, helix, lagrangeQuartic, nearCusp, expectSecondOrder, relativeError, straightCubic,
  straightPolyline, tightLoop, type Shape,
} from './shapes';

const method = 'supersampling' as const;

/** The chapter's sum of chords between N + 1 equally spaced points, computed by de Casteljau. */
function chordSum(points: readonly Point3[], steps: number): number[] {
  const sums = [0];
  let previous = bezierPoint(points, 0);
  for (let i = 1; i <= steps; i++) {
    const p = bezierPoint(points, i / steps);
    sums.push(sums[i - 1]! + Math.hypot(p[0] - previous[0], p[1] - previous[1], p[2] - previous[2]));
    previous = p;
  }
  return sums;
}

/** Signed relative error against the shape's reference length. */
const error = (shape: Shape, samples: number) => (arcLength(shape.curve, { method, samples }) - shape.length) / shape.length;

describe('arclength/supersampling', () => {
  describe("arcLength(curve, { method: 'supersampling' })", () => {
    it('sums the chords between equally spaced points, as the chapter does', () => {
      for (const shape of [gentleParabola, tightLoop, nearCusp]) {
        const sums = chordSum(shape.points!, 40);
        expect(relativeError(arcLength(shape.curve, { method, samples: 40 }), sums[40]!)).toBeLessThan(1e-14);
      }
    });

    it('has the closed form N * sqrt((2 sin(2 pi / N))^2 + (3 / N)^2) on the helix', () => {
      // a chord spans 4 pi / N of the circle of radius 1 and rises 3 / N
      for (const n of [10, 100, 1000]) {
        const exact = n * Math.hypot(2 * Math.sin((2 * Math.PI) / n), 3 / n);
        expect(relativeError(arcLength(helix.curve, { method, samples: n }), exact)).toBeLessThan(1e-13);
      }
    });

    it('is exact on straight shapes at any sample count', () => {
      for (const samples of [1, 3, 30, 1000]) {
        expect(relativeError(arcLength(straightPolyline.curve, { method, samples }), 24)).toBeLessThan(1e-14);
        expect(relativeError(arcLength(straightCubic.curve, { method, samples }), 9)).toBeLessThan(1e-14);
      }
    });

    it('never exceeds the true length (a chord is never longer than its arc)', () => {
      for (const shape of [gentleParabola, tightLoop, nearCusp, catmullRom, lagrangeQuartic, helix]) {
        for (const samples of [7, 100, 1000]) expect(error(shape, samples)).toBeLessThan(1e-15);
      }
    });

    it('converges as h^2: doubling the samples cuts the error by 4 on smooth shapes', () => {
      expectSecondOrder(error, [gentleParabola, tightLoop, catmullRom, lagrangeQuartic, helix], [250, 500, 1000, 2000]);
    });

    it('converges as h^2 on the near-cusp once h is below the scale of the cusp (eps = 1e-3)', () => {
      expectSecondOrder(error, [nearCusp], [16000, 32000]);
    });

    it('has the leading error h^2 / 24 * integral(kappa^2 |P\'|^3) = h^2 / (6 sqrt 5) on the parabola', () => {
      // y = x^2, x = u: |P'| = sqrt(1 + 4u^2), kappa = 2 / (1 + 4u^2)^(3/2);
      // integral of 4 / (1 + 4u^2)^(3/2) over [0, 1] = 4 / sqrt 5
      const n = 1000, h = 1 / n;
      const missing = gentleParabola.length - arcLength(gentleParabola.curve, { method, samples: n });
      expect(relativeError(missing, (h * h) / (6 * Math.sqrt(5)))).toBeLessThan(1e-4);
    });

    it('shares the samples between segments by their width in u', () => {
      const p = parameterizeByArcLength(straightPolyline.curve, { method, samples: 300 });
      expect(p.table().u.length).toBe(301); // 100 chords per segment
    });

    it('refuses samples that are not a whole number >= 1', () => {
      for (const samples of [0, -1, 1.5, Number.NaN, Number.POSITIVE_INFINITY, 1e9]) {
        expectInvalidInput(() => arcLength(gentleParabola.curve, { method, samples }), 'samples');
      }
    });
  });

  describe("parameterizeByArcLength(curve, { method: 'supersampling' })", () => {
    it("keeps the chapter's table of (u, s) pairs, normalized to 1", () => {
      const p = parameterizeByArcLength(tightLoop.curve, { method, samples: 20 });
      const sums = chordSum(tightLoop.points!, 20);
      const { u, s } = p.table();
      expect(u.length).toBe(21);
      for (let i = 0; i <= 20; i++) {
        expect(Math.abs(u[i]! - i / 20)).toBeLessThan(1e-15);
        expect(Math.abs(s[i]! - sums[i]! / sums[20]!)).toBeLessThan(1e-15);
      }
    });

    it('reads the table by linear interpolation between its entries', () => {
      const p = parameterizeByArcLength(tightLoop.curve, { method, samples: 20 });
      const sums = chordSum(tightLoop.points!, 20);
      // a quarter of the way from entry 7 to entry 8
      const s = sums[7]! + 0.25 * (sums[8]! - sums[7]!);
      expect(Math.abs(p.parameterAt(s) - (7.25 / 20))).toBeLessThan(1e-14);
      expect(Math.abs(p.distanceAt(7.25 / 20) - s)).toBeLessThan(1e-13);
    });
  });
});
