import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ARC_LENGTH_METHODS, arcLength, defaultTolerance, type ArcLengthMethod, type Curve } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { ALL_SHAPES, CORE_SHAPES, catmullRom, referenceLength, relativeError, tightLoop } from './shapes';

describe('arclength/methods', () => {
  describe('ARC_LENGTH_METHODS', () => {
    it("lists the chapter's six methods", () => {
      expect([...ARC_LENGTH_METHODS]).toEqual(['analytic', 'forward-differencing', 'supersampling', 'adaptive', 'gauss', 'adaptive-gauss']);
    });
  });

  describe('defaultTolerance', () => {
    it("is 1e-8 for 'adaptive' (chords) and 1e-12 for every other method", () => {
      for (const method of ARC_LENGTH_METHODS) expect(defaultTolerance(method)).toBe(method === 'adaptive' ? 1e-8 : 1e-12);
    });
  });

  describe('arcLength', () => {
    it('is within 1e-12 relative of the reference by default, on every shape', () => {
      for (const shape of ALL_SHAPES) {
        expect(relativeError(arcLength(shape.curve), shape.length), shape.name).toBeLessThan(1e-12);
      }
    });

    it("defaults to 'adaptive-gauss' over u in [0, 1]", () => {
      for (const shape of CORE_SHAPES) {
        expect(arcLength(shape.curve)).toBe(arcLength(shape.curve, { method: 'adaptive-gauss', from: 0, to: 1 }));
      }
    });

    it('measures any part [from, to] to 1e-12 of the whole (property, against the reference)', () => {
      for (const shape of CORE_SHAPES) {
        fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), (a, b) => {
          const from = Math.min(a, b), to = Math.max(a, b);
          const part = arcLength(shape.curve, { from, to });
          expect(Math.abs(part - referenceLength(shape, from, to)) / shape.length).toBeLessThan(1e-12);
        }), { seed: 42, numRuns: 100 });
      }
    });

    it('adds up: length(0, a) + length(a, 1) = length, for a inside a segment and on a join', () => {
      for (const a of [0.3, 0.25, 0.5, 0.75, 1 / 3]) {
        const whole = arcLength(catmullRom.curve);
        const sum = arcLength(catmullRom.curve, { to: a }) + arcLength(catmullRom.curve, { from: a });
        expect(relativeError(sum, whole), `a = ${a}`).toBeLessThan(2e-12);
      }
    });

    it('is 0 for an empty range, at the ends and inside', () => {
      for (const method of ARC_LENGTH_METHODS.filter((m) => m !== 'analytic')) {
        for (const u of [0, 0.4, 0.5, 1]) expect(arcLength(catmullRom.curve, { method, from: u, to: u })).toBe(0);
      }
    });

    it("refuses an unknown method on 'method', listing the six", () => {
      const e = expectInvalidInput(() => arcLength(tightLoop.curve, { method: 'simpson' as ArcLengthMethod }), 'method');
      for (const method of ARC_LENGTH_METHODS) expect(e.message).toContain(method);
    });

    it('refuses from and to outside [0, 1], not finite, or reversed', () => {
      for (const bad of [-0.1, 1.1, Number.NaN, Number.POSITIVE_INFINITY]) {
        expectInvalidInput(() => arcLength(tightLoop.curve, { from: bad }), 'from');
        expectInvalidInput(() => arcLength(tightLoop.curve, { to: bad }), 'to');
      }
      expectInvalidInput(() => arcLength(tightLoop.curve, { from: 0.6, to: 0.4 }), 'to');
    });

    it('refuses a tolerance outside (0, 1) and bad samples, whatever the method', () => {
      for (const method of ARC_LENGTH_METHODS.filter((m) => m !== 'analytic')) {
        for (const tolerance of [0, -1e-9, 1, Number.NaN]) expectInvalidInput(() => arcLength(tightLoop.curve, { method, tolerance }), 'tolerance');
        for (const samples of [0, 0.5, Number.NaN]) expectInvalidInput(() => arcLength(tightLoop.curve, { method, samples }), 'samples');
      }
    });

    it('refuses something that is not a curve', () => {
      for (const notACurve of [null, undefined, {}, { derivative: 3 }]) {
        expectInvalidInput(() => arcLength(notACurve as unknown as Curve), 'curve');
      }
    });
  });
});
