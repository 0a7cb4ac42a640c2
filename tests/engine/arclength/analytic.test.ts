import { describe, expect, it } from 'vitest';
import { arcLength, createCurve, parameterizeByArcLength } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import {
  catmullRom, gentleParabola, helix, lagrangeQuartic, nearCusp, relativeError, straightCubic,
  straightPolyline, tightLoop,
} from './shapes';

describe('arclength/analytic', () => {
  describe("arcLength(curve, { method: 'analytic' })", () => {
    it('is exact on a polyline: 5 + 12 + 7 = 24', () => {
      expect(relativeError(arcLength(straightPolyline.curve, { method: 'analytic' }), 24)).toBeLessThan(4e-16);
    });

    it('is exact on partial ranges of a polyline', () => {
      const curve = straightPolyline.curve;
      // u = 1/6 is halfway along the first piece: 5/2
      expect(relativeError(arcLength(curve, { method: 'analytic', to: 1 / 6 }), 2.5)).toBeLessThan(4e-16);
      // u = 1/2 is halfway along the second piece: 5 + 6 = 11
      expect(relativeError(arcLength(curve, { method: 'analytic', to: 0.5 }), 11)).toBeLessThan(4e-16);
      // from the middle of piece 2 to the end: 6 + 7 = 13
      expect(relativeError(arcLength(curve, { method: 'analytic', from: 0.5 }), 13)).toBeLessThan(4e-16);
      // within the last piece: u in [0.75, 0.9] is 0.15 * 3 = 0.45 of the 7-long piece = 3.15
      expect(relativeError(arcLength(curve, { method: 'analytic', from: 0.75, to: 0.9 }), 3.15)).toBeLessThan(1e-14);
    });

    it('counts a polyline piece of zero length as zero', () => {
      const curve = createCurve({ kind: 'polyline', points: [[0, 0, 0], [3, 4, 0], [3, 4, 0], [3, 4, 12]] });
      expect(relativeError(arcLength(curve, { method: 'analytic' }), 17)).toBeLessThan(4e-16); // 5 + 0 + 12
    });

    it('is exact on a cubic whose segments are straight (c2 = c3 = 0): |(3, 6, 6)| = 9', () => {
      expect(relativeError(arcLength(straightCubic.curve, { method: 'analytic' }), 9)).toBeLessThan(4e-16);
    });

    it("refuses a curved cubic with InvalidInputError on 'method', naming the methods that apply", () => {
      for (const shape of [gentleParabola, tightLoop, nearCusp, catmullRom, lagrangeQuartic, helix]) {
        const error = expectInvalidInput(() => arcLength(shape.curve, { method: 'analytic' }), 'method');
        for (const name of ["'adaptive-gauss'", "'gauss'", "'adaptive'", "'supersampling'", "'forward-differencing'"]) {
          expect(error.message).toContain(name);
        }
      }
    });

    it('refuses a curve that is curved only after a straight segment', () => {
      // piece 1 straight, piece 2 a curved Bezier: the refusal names segment 1
      const curve = createCurve({ kind: 'bezier', points: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 1, 0], [5, -1, 0], [6, 0, 0]] });
      expect(relativeError(arcLength(curve, { method: 'analytic', to: 0.5 }), 3)).toBeLessThan(4e-16);
      expect(expectInvalidInput(() => arcLength(curve, { method: 'analytic' }), 'method').message).toContain('segment 1');
    });
  });

  describe("parameterizeByArcLength(curve, { method: 'analytic' })", () => {
    it('inverts distance exactly on a polyline', () => {
      const p = parameterizeByArcLength(straightPolyline.curve, { method: 'analytic' });
      expect(p.length).toBe(arcLength(straightPolyline.curve, { method: 'analytic' }));
      // s = 2.5 is halfway along piece 0 (u = 1/6); s = 11 is halfway along piece 1 (u = 1/2); s = 20.5 is 3.5/7 along piece 2 (u = 5/6)
      expect(Math.abs(p.parameterAt(2.5) - 1 / 6)).toBeLessThan(1e-15);
      expect(Math.abs(p.parameterAt(11) - 0.5)).toBeLessThan(1e-15);
      expect(Math.abs(p.parameterAt(20.5) - 5 / 6)).toBeLessThan(1e-15);
      const point = straightPolyline.curve.point(p.parameterAt(11));
      // halfway between (3, 4, 0) and (3, 4, 12)
      expect(Math.hypot(point[0]! - 3, point[1]! - 4, point[2]! - 6)).toBeLessThan(1e-14);
    });
  });
});
