import { describe, expect, it } from 'vitest';
import { arcLength, parameterizeByArcLength } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import {
  catmullRom, gentleParabola, helix, lagrangeQuartic, nearCusp, expectSecondOrder, relativeError, straightCubic, straightPolyline,
  tightLoop, type Shape,
} from './shapes';

const method = 'forward-differencing' as const;

/** Signed relative error against the shape's reference length. */
const error = (shape: Shape, samples: number) => (arcLength(shape.curve, { method, samples }) - shape.length) / shape.length;

describe('arclength/forwardDifferencing', () => {
  describe("arcLength(curve, { method: 'forward-differencing' })", () => {
    it('steps to the same points as direct evaluation: its chord sum equals supersampling', () => {
      // in exact arithmetic the two visit the same points; any gap is rounding in the differences
      for (const shape of [gentleParabola, tightLoop, nearCusp, catmullRom, lagrangeQuartic]) {
        for (const samples of [10, 1000, 100000]) {
          const direct = arcLength(shape.curve, { method: 'supersampling', samples });
          expect(relativeError(arcLength(shape.curve, { method, samples }), direct), `${shape.name}, ${samples}`).toBeLessThan(1e-12);
        }
      }
    });

    it('is exact on straight shapes at any sample count, up to the rounding of the running sum', () => {
      for (const samples of [1, 3, 30, 1000, 100000]) {
        // adding `samples` chords one by one rounds by at most samples * 2^-53 relative
        const rounding = Math.max(1e-15, samples * 2 ** -53);
        expect(relativeError(arcLength(straightPolyline.curve, { method, samples }), 24)).toBeLessThan(rounding);
        expect(relativeError(arcLength(straightCubic.curve, { method, samples }), 9)).toBeLessThan(rounding);
      }
    });

    it('never exceeds the true length (a chord is never longer than its arc)', () => {
      for (const shape of [gentleParabola, tightLoop, nearCusp, catmullRom, lagrangeQuartic]) {
        for (const samples of [7, 100, 1000]) expect(error(shape, samples)).toBeLessThan(1e-15);
      }
    });

    it('converges as h^2: doubling the samples cuts the error by 4 (cubics and the quartic)', () => {
      expectSecondOrder(error, [gentleParabola, tightLoop, catmullRom, lagrangeQuartic], [250, 1000, 4000, 16000]);
    });

    it('converges as h^2 on the near-cusp once h is below the scale of the cusp (eps = 1e-3)', () => {
      expectSecondOrder(error, [nearCusp], [16000, 32000]);
    });

    it("refuses a curve without polynomial segments, pointing to 'supersampling'", () => {
      const e = expectInvalidInput(() => arcLength(helix.curve, { method }), 'method');
      expect(e.message).toContain("'supersampling'");
    });

    it('refuses samples that are not a whole number >= 1', () => {
      for (const samples of [0, -3, 2.5, Number.NaN, Number.NEGATIVE_INFINITY]) {
        expectInvalidInput(() => arcLength(tightLoop.curve, { method, samples }), 'samples');
      }
    });
  });

  describe("parameterizeByArcLength(curve, { method: 'forward-differencing' })", () => {
    it('builds the same (u, s) table as supersampling', () => {
      const a = parameterizeByArcLength(tightLoop.curve, { method, samples: 64 }).table();
      const b = parameterizeByArcLength(tightLoop.curve, { method: 'supersampling', samples: 64 }).table();
      expect(a.u.length).toBe(65);
      for (let i = 0; i <= 64; i++) {
        expect(Math.abs(a.u[i]! - b.u[i]!)).toBeLessThan(1e-15);
        expect(Math.abs(a.s[i]! - b.s[i]!)).toBeLessThan(1e-14);
      }
    });
  });
});
