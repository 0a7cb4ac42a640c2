import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createShapeSequence, interpolateVertices, radialResample, shapeSequenceAt } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { radialMesh } from './meshes';

/** A shape whose every coordinate is a + b t + c t^2 in time (per-coordinate a, b, c from a seeded list). */
function quadraticShape(coefficients: number[][], t: number): Float64Array {
  return Float64Array.from(coefficients, ([a, b, c]) => a! + b! * t + c! * t * t);
}

describe('shape/sequence', () => {
  describe('createShapeSequence', () => {
    it('passes through every key shape at its time, both temporals, and holds the end keys outside', () => {
      const keys = [new Float64Array([0, 0, 0, 1, 0, 0]), new Float64Array([0, 2, 0, 1, 3, 0]), new Float64Array([1, 1, 1, 2, 2, 2])];
      for (const temporal of ['linear', 'catmull-rom'] as const) {
        const s = createShapeSequence(keys, [0, 0.5, 2], { temporal });
        expect(s.vertices).toBe(2);
        [0, 0.5, 2].forEach((t, k) => expect(Array.from(s.at(t))).toEqual(Array.from(keys[k]!)));
        expect(Array.from(s.at(-3))).toEqual(Array.from(keys[0]!));
        expect(Array.from(s.at(9))).toEqual(Array.from(keys[2]!));
      }
    });

    it('is the linear interpolation with two keys (Catmull-Rom too) and between neighbours with linear', () => {
      const a = new Float64Array([0, 1, 2, -1, 4, 0.5]), b = new Float64Array([3, -1, 2, 0, 0, 7]);
      const s = createShapeSequence([a, b], [1, 3]);
      const c = createShapeSequence([a, b, a], [1, 3, 4], { temporal: 'linear' });
      for (const t of [1.25, 2, 2.9]) {
        const want = interpolateVertices(a, b, (t - 1) / 2, new Float64Array(6));
        s.at(t).forEach((x, i) => expect(x).toBeCloseTo(want[i]!, 14));
        c.at(t).forEach((x, i) => expect(x).toBeCloseTo(want[i]!, 14));
      }
    });

    it('seeded: Catmull-Rom in time follows a quadratic motion exactly between inner keys (its tangents are the parabola\'s)', () => {
      fc.assert(fc.property(
        fc.array(fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true })), { minLength: 6, maxLength: 6 }),
        fc.array(fc.double({ min: 0.2, max: 2, noNaN: true }), { minLength: 4, maxLength: 4 }),
        fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        (coefficients, gaps, u) => {
          // five keys at uneven times; the segments between keys 1-2 and 2-3 have exact tangents at both ends
          const times = [0];
          for (const g of gaps) times.push(times[times.length - 1]! + g);
          const s = createShapeSequence(times.map((t) => quadraticShape(coefficients, t)), times);
          for (const k of [1, 2]) {
            const t = times[k]! + u * (times[k + 1]! - times[k]!);
            const want = quadraticShape(coefficients, t);
            s.at(t).forEach((x, i) => expect(Math.abs(x - want[i]!)).toBeLessThan(1e-10));
          }
        }), seeded(100));
    });

    it('is C1 in time at an inner key (its velocity the same from both sides) and not with linear', () => {
      const keys = [0, 1, 3, 4].map((t) => Float64Array.from([Math.sin(t), t * t, Math.cos(2 * t)]));
      const times = [0, 1, 3, 4];
      const velocity = (s: ReturnType<typeof createShapeSequence>, t: number, h: number) => s.at(t + h).map((x, i) => (x - s.at(t)[i]!) / h);
      const smooth = createShapeSequence(keys, times), kinked = createShapeSequence(keys, times, { temporal: 'linear' });
      const left = velocity(smooth, 1, -1e-6), right = velocity(smooth, 1, 1e-6);
      left.forEach((v, i) => expect(Math.abs(v - right[i]!)).toBeLessThan(1e-4));
      const kl = velocity(kinked, 1, -1e-6), kr = velocity(kinked, 1, 1e-6);
      expect(Math.max(...kl.map((v, i) => Math.abs(v - kr[i]!)))).toBeGreaterThan(0.1);
    });

    it('animates three star-shaped objects resampled alike (one topology from radialResample), writing into the array it is given', () => {
      const options = { latitudes: 6, longitudes: 12 };
      const shapes = [() => 1, (x: number) => 1.5 + 0.3 * x, (_x: number, _y: number, z: number) => 0.8 + 0.4 * z * z]
        .map((r) => radialResample(radialMesh(r, 12, 24), [0, 0, 0], options).positions);
      const s = createShapeSequence(shapes, [0, 1, 2.5]);
      const out = new Float64Array(shapes[0]!.length);
      expect(s.at(1.7, out)).toBe(out);
      expect(Array.from(s.at(2.5, out))).toEqual(Array.from(shapes[2]!));
      expect(Array.from(shapeSequenceAt(shapes, [0, 1, 2.5], 1.7, new Float64Array(out.length)))).toEqual(Array.from(s.at(1.7)));
    });

    it('refuses keys of other lengths, times not one a key or not increasing, an unknown temporal, a bad time or out', () => {
      const a = new Float64Array(6), b = new Float64Array(9);
      expectInvalidInput(() => createShapeSequence([], []), 'keys');
      expectInvalidInput(() => createShapeSequence([a, b], [0, 1]), 'keys[1]');
      expectInvalidInput(() => createShapeSequence([a, new Float64Array([0, 0, Number.NaN, 0, 0, 0])], [0, 1]), 'keys[1]');
      expectInvalidInput(() => createShapeSequence([a, a], [0]), 'times');
      expectInvalidInput(() => createShapeSequence([a, a, a], [0, 1, 1]), 'times[2]');
      expectInvalidInput(() => createShapeSequence([a, a], [0, Number.POSITIVE_INFINITY]), 'times[1]');
      expectInvalidInput(() => createShapeSequence([a, a], [0, 1], { temporal: 'cubic' as never }), 'temporal');
      expectInvalidInput(() => createShapeSequence([a, a], [0, 1]).at(Number.NaN), 'time');
      expectInvalidInput(() => shapeSequenceAt([a, a], [0, 1], 0.5, new Float64Array(3)), 'out');
    });
  });
});
