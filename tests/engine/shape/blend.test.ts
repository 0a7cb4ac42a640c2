import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { blendShapes, interpolateVertices } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';

/** n vertices of random coordinates in [-10, 10], as a Float64Array. */
const shape = (n: number) => fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 3 * n, maxLength: 3 * n })
  .map((values) => Float64Array.from(values));

describe('shape/blend', () => {
  describe('interpolateVertices', () => {
    it('moves each vertex along the line between its two positions, in closed form', () => {
      const a = new Float64Array([0, 0, 0, 1, 2, 3]);
      const b = new Float64Array([2, 4, -2, 1, 0, 7]);
      const out = new Float64Array(6);
      // a + t (b - a) at t = 1/4: (0.5, 1, -0.5), (1, 1.5, 4)
      expect(Array.from(interpolateVertices(a, b, 0.25, out))).toEqual([0.5, 1, -0.5, 1, 1.5, 4]);
      expect(Array.from(interpolateVertices(a, b, 0, out))).toEqual(Array.from(a));
      expect(Array.from(interpolateVertices(a, b, 1, out))).toEqual(Array.from(b));
      // t = 2 extrapolates: a + 2 (b - a) = 2 b - a = (4, 8, -4), (1, -2, 11)
      expect(Array.from(interpolateVertices(a, b, 2, out))).toEqual([4, 8, -4, 1, -2, 11]);
    });

    it('writes into a or b when asked to (each coordinate read before it is written)', () => {
      const a = new Float64Array([0, 0, 0]);
      const b = new Float64Array([4, 8, 12]);
      expect(interpolateVertices(a, b, 0.5, a)).toBe(a);
      expect(Array.from(a)).toEqual([2, 4, 6]);
    });

    it('refuses mismatched lengths and non-finite input, naming the field', () => {
      const a = new Float64Array(6), out = new Float64Array(6);
      expectInvalidInput(() => interpolateVertices(a, new Float64Array(3), 0.5, out), 'b');
      expectInvalidInput(() => interpolateVertices(a, new Float64Array(6), 0.5, new Float64Array(9)), 'out');
      expectInvalidInput(() => interpolateVertices(new Float64Array(5), new Float64Array(5), 0.5, new Float64Array(5)), 'a');
      expectInvalidInput(() => interpolateVertices(a, new Float64Array([0, 0, 0, 0, NaN, 0]), 0.5, out), 'b');
      expectInvalidInput(() => interpolateVertices(new Float64Array([Infinity, 0, 0]), new Float64Array(3), 0.5, new Float64Array(3)), 'a');
      expectInvalidInput(() => interpolateVertices(a, a, NaN, out), 't');
    });

    it('is the two-target blend with weight t, and symmetric: lerp(a, b, t) = lerp(b, a, 1 - t) (seeded)', () => {
      fc.assert(fc.property(fc.integer({ min: 1, max: 8 }).chain((n) => fc.tuple(shape(n), shape(n))), fc.double({ min: 0, max: 1, noNaN: true }),
        ([a, b], t) => {
          const lerp = interpolateVertices(a, b, t, new Float64Array(a.length));
          const back = interpolateVertices(b, a, 1 - t, new Float64Array(a.length));
          const blend = blendShapes(a, [b], [t], new Float64Array(a.length));
          for (let i = 0; i < a.length; i++) {
            // |lerp - back| is rounding of coordinates up to 10 (about 2e-15) plus 1 - t's rounding times |b - a| <= 20
            expect(Math.abs(lerp[i]! - back[i]!)).toBeLessThan(1e-13);
            expect(Math.abs(lerp[i]! - blend[i]!)).toBeLessThan(1e-13);
            // between the two ends, coordinate by coordinate
            expect(lerp[i]!).toBeGreaterThanOrEqual(Math.min(a[i]!, b[i]!) - 1e-14);
            expect(lerp[i]!).toBeLessThanOrEqual(Math.max(a[i]!, b[i]!) + 1e-14);
          }
        }), seeded());
    });
  });

  describe('blendShapes', () => {
    it('adds each weighted difference from the base, in closed form', () => {
      const base = new Float64Array([1, 1, 1]);
      const smile = new Float64Array([1, 3, 1]);    // +2 in y
      const blink = new Float64Array([0, 1, 5]);    // -1 in x, +4 in z
      const out = new Float64Array(3);
      // base + 0.5 (0, 2, 0) + 0.25 (-1, 0, 4) = (1 - 0.25, 1 + 1, 1 + 1) = (0.75, 2, 2)
      expect(Array.from(blendShapes(base, [smile, blink], [0.5, 0.25], out))).toEqual([0.75, 2, 2]);
      // both at full weight: (1 - 1, 1 + 2, 1 + 4) = (0, 3, 5): the deltas add, not average
      expect(Array.from(blendShapes(base, [smile, blink], [1, 1], out))).toEqual([0, 3, 5]);
      // no targets: the base; a negative weight pushes the other way: 1 - 1 (2) = -1 in y
      expect(Array.from(blendShapes(base, [], [], out))).toEqual([1, 1, 1]);
      expect(Array.from(blendShapes(base, [smile], [-1], out))).toEqual([1, -1, 1]);
    });

    it('may write into the base or a target', () => {
      const base = new Float64Array([0, 0, 0]);
      const target = new Float64Array([2, 2, 2]);
      blendShapes(base, [target], [0.5], target);
      expect(Array.from(target)).toEqual([1, 1, 1]);
      blendShapes(base, [new Float64Array([4, 4, 4])], [0.25], base);
      expect(Array.from(base)).toEqual([1, 1, 1]);
    });

    it('rounds alike whether out is a new array or the base (seeded)', () => {
      const setup = fc.integer({ min: 1, max: 5 }).chain((n) => fc.tuple(shape(n), fc.array(shape(n), { minLength: 1, maxLength: 4 })))
        .chain(([base, targets]) => fc.tuple(fc.constant(base), fc.constant(targets),
          fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: targets.length, maxLength: targets.length })));
      fc.assert(fc.property(setup, ([base, targets, weights]) => {
        const fresh = blendShapes(base, targets, weights, new Float64Array(base.length));
        const copy = base.slice();
        blendShapes(copy, targets, weights, copy);
        expect(Array.from(copy)).toEqual(Array.from(fresh));
        // and into the first target (a copy of it), coordinate by coordinate too
        const first = targets[0]!.slice();
        blendShapes(base, [first, ...targets.slice(1)], weights, first);
        expect(Array.from(first)).toEqual(Array.from(fresh));
      }), seeded());
    });

    it('refuses mismatched lengths, missing weights and non-finite values, naming the field', () => {
      const base = new Float64Array(6), out = new Float64Array(6), t = new Float64Array(6);
      expectInvalidInput(() => blendShapes(base, [t, new Float64Array(3)], [1, 1], out), 'targets[1]');
      expectInvalidInput(() => blendShapes(base, [t, t], [1], out), 'weights');
      expectInvalidInput(() => blendShapes(base, [t], [NaN], out), 'weights[0]');
      expectInvalidInput(() => blendShapes(base, [t, new Float64Array([0, 0, 0, 0, 0, NaN])], [1, 1], out), 'targets[1]');
      expectInvalidInput(() => blendShapes(new Float64Array([NaN, 0, 0]), [], [], new Float64Array(3)), 'base');
      expectInvalidInput(() => blendShapes(base, [t], [1], new Float64Array(3)), 'out');
    });

    it('is linear in the weights and reproduces each target at its unit weight (seeded)', () => {
      const setup = fc.record({ n: fc.integer({ min: 1, max: 6 }), m: fc.integer({ min: 1, max: 5 }) })
        .chain(({ n, m }) => fc.tuple(shape(n), fc.array(shape(n), { minLength: m, maxLength: m }),
          fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: m, maxLength: m }),
          fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: m, maxLength: m })));
      fc.assert(fc.property(setup, ([base, targets, w1, w2]) => {
        const n = base.length, m = targets.length;
        const b1 = blendShapes(base, targets, w1, new Float64Array(n));
        const b2 = blendShapes(base, targets, w2, new Float64Array(n));
        const sum = blendShapes(base, targets, w1.map((w, k) => w + w2[k]!), new Float64Array(n));
        for (let i = 0; i < n; i++) {
          // B(w1 + w2) - base = (B(w1) - base) + (B(w2) - base); deltas up to 20, weights up to 4, m <= 5 terms
          expect(Math.abs(sum[i]! - base[i]! - (b1[i]! - base[i]!) - (b2[i]! - base[i]!))).toBeLessThan(1e-12);
        }
        for (let k = 0; k < m; k++) {
          const unit = targets.map((_, j) => (j === k ? 1 : 0));
          const only = blendShapes(base, targets, unit, new Float64Array(n));
          // base + 1 (target - base): the target to rounding
          for (let i = 0; i < n; i++) expect(Math.abs(only[i]! - targets[k]![i]!)).toBeLessThan(1e-14 * 16);
        }
      }), seeded());
    });
  });
});
