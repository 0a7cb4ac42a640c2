import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { computeBankAngles, computeFrames, createCurve, FRAME_METHODS } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded, walk } from '../../helpers/seeded';
import { DEMO_CURVES, dot, groundCircle, vec } from './paths';

const QUARTER = Math.PI / 4;
const road = DEMO_CURVES[2]!.curve;

/** Largest jump between successive values. */
function largestJump(values: Float64Array): number {
  let worst = 0;
  for (let i = 1; i < values.length; i++) worst = Math.max(worst, Math.abs(values[i]! - values[i - 1]!));
  return worst;
}

describe('orientation/banking', () => {
  describe('computeBankAngles', () => {
    it('banks left into a left turn and right into a right turn, by limit tanh(scale kappa / limit)', () => {
      // radius 5: kappa = 1/5. Left turn (towards -z): the centre is on the -B side (B = T x y = +z
      // at the start), so (dT/ds) . B = -1/5 and the roll about T is negative: up tilts to the left.
      //   scale 2, limit pi/4: roll = (pi/4) tanh(2 (-0.2) / (pi/4)) = -0.785398 tanh(0.509296)
      //   = -0.785398 * 0.469397 = -0.368663
      const expected = QUARTER * Math.tanh((2 * -0.2) / QUARTER);
      expect(expected).toBeCloseTo(-0.368663, 6);
      for (const method of ['world-up', 'rotation-minimizing', 'incremental-up'] as const) {
        const left = computeBankAngles(groundCircle(5, 1), 64, { scale: 2 }, { method });
        const right = computeBankAngles(groundCircle(5, -1), 64, { scale: 2 }, { method });
        for (let i = 0; i <= 64; i++) {
          expect(Math.abs(left[i]! - expected), `${method} left ${i}`).toBeLessThan(1e-12);
          expect(Math.abs(right[i]! + expected), `${method} right ${i}`).toBeLessThan(1e-12);
        }
      }
    });

    it('turns the camera\'s up towards the inside of the turn (the sign convention, worked through)', () => {
      const circle = groundCircle(5, 1); // left turn: centre at (0, 0, -5)
      const f = computeFrames(circle, 8, { method: 'world-up' });
      const bank = computeBankAngles(circle, 8, { scale: 2 }, { method: 'world-up' });
      // rolled by angle a about T: N' = cos(a) N + sin(a) B; at the start N = y, B = +z, centre -z
      const a = bank[0]!, n = vec(f.normals, 0), b = vec(f.binormals, 0);
      const rolled = n.map((x, k) => Math.cos(a) * x + Math.sin(a) * b[k]!);
      expect(dot(rolled, [0, 0, -1])).toBeGreaterThan(0.3);
    });

    it('respects the limit, however sharp the turn, with and without smoothing (property)', () => {
      fc.assert(fc.property(
        walk({ minLength: 4, maxLength: 8 }), fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: 0.01, max: Math.PI / 2, noNaN: true }), fc.constantFrom(0, 0.5, 5),
        (points, scale, limit, smoothing) => {
          const bank = computeBankAngles(createCurve({ kind: 'catmull-rom', points }), 80, { scale, limit, smoothing });
          for (const a of bank) expect(Math.abs(a)).toBeLessThanOrEqual(limit);
        },
      ), seeded(100));
      // and it gets there: a radius-5 turn at scale 1e6 banks by the limit to 1e-12
      const hard = computeBankAngles(groundCircle(5, 1), 16, { scale: 1e6, limit: 0.5 });
      for (const a of hard) expect(Math.abs(a + 0.5)).toBeLessThan(1e-12);
    });

    it('is zero on a straight, and with smoothing farther than three widths from any turn', () => {
      const line = createCurve({ kind: 'polyline', points: [[0, 0, 0], [5, 1, 2], [10, 2, 4]] });
      for (const method of FRAME_METHODS) {
        for (const a of computeBankAngles(line, 20, { scale: 3, smoothing: 2 }, { method })) expect(a).toBe(0);
      }
      // the road is straight from x = -20 to x = -5 (its Catmull-Rom segments there have 4 collinear keys)
      const count = 1200;
      const raw = computeBankAngles(road, count, { scale: 2 });
      const smooth = computeBankAngles(road, count, { scale: 2, smoothing: 1 });
      let checked = 0;
      for (let i = 0; i <= count; i++) {
        const p = road.point(i / count);
        if (p[0]! < -5 && p[2] === 0 && p[1] === 0) expect(raw[i], `raw ${i}`).toBe(0);
        if (p[0]! < -8.5 && p[2] === 0 && p[1] === 0) { expect(smooth[i], `smoothed ${i}`).toBe(0); checked++; }
      }
      expect(checked).toBeGreaterThan(100);
      // nearer the turn the smoothing anticipates it: the bank starts on the straight, before the curve
      const start = Math.round(count * (2.5 / 15)); // about x = -7.5, 2.5 widths from the turn (the keys sit at u = k/15)
      expect(raw[start]).toBe(0);
      expect(smooth[start]!).not.toBe(0);
    });

    it('smooths by a weighted average over distance: constants stay, jumps shrink, the loop wraps', () => {
      // on a circle the bank is constant, and an average of a constant is the constant
      const circle = computeBankAngles(groundCircle(5, -1), 90, { scale: 2, smoothing: 3 }, { closed: true });
      const constant = -QUARTER * Math.tanh((2 * -0.2) / QUARTER);
      for (const a of circle) expect(Math.abs(a - constant)).toBeLessThan(1e-12);
      // Catmull-Rom curvature jumps at the keys; the smoothed bank jumps far less (measured 88x less)
      const raw = computeBankAngles(road, 1500, { scale: 2 });
      const smooth = computeBankAngles(road, 1500, { scale: 2, smoothing: 1.5 });
      expect(largestJump(smooth)).toBeLessThan(largestJump(raw) / 20);
      // within the range of the raw values
      const lo = Math.min(...raw), hi = Math.max(...raw);
      for (const a of smooth) { expect(a).toBeGreaterThanOrEqual(lo - 1e-15); expect(a).toBeLessThanOrEqual(hi + 1e-15); }
      // on a closed path the window wraps round the seam: the first and last banks agree
      const loop = createCurve({ kind: 'catmull-rom', closed: true, points: [[0, 0, 0], [6, 0, -1], [8, 0, -6], [2, 0, -7], [-2, 0, -3]] });
      const wrapped = computeBankAngles(loop, 250, { scale: 2, smoothing: 2 }, { closed: true });
      expect(wrapped[0]).toBe(wrapped[250]);
      const unwrapped = computeBankAngles(loop, 250, { scale: 2, smoothing: 2 });
      expect(Math.abs(wrapped[0]! - unwrapped[0]!)).toBeGreaterThan(1e-6);
    });

    it('is zero with Frenet frames, which already lean fully into every turn (B is perpendicular to the curvature)', () => {
      for (const a of computeBankAngles(DEMO_CURVES[0]!.curve, 100, { scale: 5 }, { method: 'frenet' })) {
        expect(Math.abs(a)).toBeLessThan(1e-12);
      }
    });

    it('refuses a scale, limit or smoothing that is not a finite number in range', () => {
      const curve = DEMO_CURVES[0]!.curve;
      expectInvalidInput(() => computeBankAngles(curve, 10, { scale: Number.NaN }), 'scale');
      expectInvalidInput(() => computeBankAngles(curve, 10, {} as never), 'scale');
      expectInvalidInput(() => computeBankAngles(curve, 10, { scale: 1, limit: 0 }), 'limit');
      expectInvalidInput(() => computeBankAngles(curve, 10, { scale: 1, limit: 2 }), 'limit');
      expectInvalidInput(() => computeBankAngles(curve, 10, { scale: 1, smoothing: -1 }), 'smoothing');
      expectInvalidInput(() => computeBankAngles(curve, 10, { scale: 1, smoothing: Number.POSITIVE_INFINITY }), 'smoothing');
      expectInvalidInput(() => computeBankAngles(curve, 10, null as never), 'bank');
      expectInvalidInput(() => computeBankAngles(curve, 0, { scale: 1 }), 'count');
      expectInvalidInput(() => computeBankAngles(curve, 10, { scale: 1 }, { method: 'level' as never }), 'method');
    });
  });
});
