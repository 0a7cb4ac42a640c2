import { describe, expect, it } from 'vitest';
import { computeFrames, createCurve } from '../../../src/engine/index';
import { angleBetween, DEMO_CURVES, dot, helix, largestStep, orthonormalityError, vec } from './paths';

const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.max(...[0, 1, 2].map((k) => Math.abs(a[k]! - b[k]!)));

/** kR for a quarter circle of radius 5 as a cubic Bezier: 4/3 (sqrt 2 - 1) R. */
const K5 = ((4 / 3) * (Math.SQRT2 - 1)) * 5;

/**
 * In the ground plane: a left quarter turn (centre (0, 0, -5)), a straight of 10 along -z,
 * a right quarter turn (centre (10, 0, -15)). Frenet's N points at each centre: -x at the
 * end of the first turn, +x at the start of the second; on the straight it is undefined.
 */
const zCurve = createCurve({
  kind: 'bezier',
  points: [
    [0, 0, 0], [K5, 0, 0], [5, 0, -5 + K5], [5, 0, -5],
    [5, 0, -5 - 10 / 3], [5, 0, -5 - 20 / 3], [5, 0, -15],
    [5, 0, -15 - K5], [10 - K5, 0, -20], [10, 0, -20],
  ],
});

describe('orientation/frenet', () => {
  describe('computeFrames (frenet)', () => {
    it('matches the helix\'s closed form T, N, B to 1e-14', () => {
      // T = (-r sin, r cos, c) / a, N = (-cos, -sin, 0), B = (c sin, -c cos, r) / a, a = sqrt(r^2 + c^2)
      for (const [r, c, turns] of [[2, 0.5, 2], [1, 3, 0.75], [3, -1, 1.5]] as const) {
        const h = helix(r, c, turns);
        const f = computeFrames(h.curve, 120, { method: 'frenet' });
        let worst = 0;
        for (let i = 0; i <= 120; i++) {
          const theta = h.theta(i / 120);
          worst = Math.max(worst,
            maxDiff(vec(f.tangents, i), h.tangent(theta)),
            maxDiff(vec(f.normals, i), h.normal(theta)),
            maxDiff(vec(f.binormals, i), h.binormal(theta)));
        }
        // measured: 2e-16 to 3.3e-16
        expect(worst, `r ${r}, c ${c}`).toBeLessThan(1e-14);
      }
    });

    it('points N at the centre of each turn and interpolates across the straight between them (the chapter\'s remedy)', () => {
      const count = 300; // u = 1/3 and 2/3 are the ends of the straight: samples 100 and 200
      const f = computeFrames(zCurve, count, { method: 'frenet' });
      expect(orthonormalityError(f)).toBeLessThan(1e-12);
      // on the turns the normal is the Frenet normal: at u = 0 it points at the centre (0, 0, -5)
      expect(maxDiff(vec(f.normals, 0), [0, 0, -1])).toBeLessThan(1e-12);
      expect(maxDiff(vec(f.normals, 99), [-1, 0, 0])).toBeLessThan(0.05);
      expect(maxDiff(vec(f.normals, count), [0, 0, 1])).toBeLessThan(1e-12);
      // across the straight (T = -z) N turns from -x to +x, evenly with distance: the straight
      // has 100 equal steps (uniform speed: its Bezier points are evenly spaced), so the turn
      // of pi is spread as 100 steps of pi/100 each; nowhere does it flip in one step
      let firstStraight = -1, lastStraight = -1;
      for (let i = 0; i <= count; i++) {
        const t = vec(f.tangents, i);
        if (maxDiff(t, [0, 0, -1]) < 1e-12 && i > 50 && i < 250) {
          if (firstStraight < 0) firstStraight = i;
          lastStraight = i;
        }
      }
      expect(firstStraight).toBe(100);
      expect(lastStraight).toBe(200);
      for (let i = 101; i < 200; i++) {
        const step = angleBetween(vec(f.normals, i - 1), vec(f.normals, i));
        expect(Math.abs(step - Math.PI / 100), `step ${i}`).toBeLessThan(0.02 * Math.PI / 100);
      }
      expect(largestStep(f.normals)).toBeLessThan(0.04);
      // halfway along the straight N is perpendicular to both turn normals: +-y
      expect(Math.abs(Math.abs(f.normals[3 * 150 + 1]!) - 1)).toBeLessThan(1e-3);
    });

    it('flips at the inflection of a planar S-curve: the failure the chapter warns about', () => {
      const { curve } = DEMO_CURVES[1]!; // inflection at u = 1/2 exactly
      // with no sample on the inflection, N turns round between the two samples either side
      const odd = computeFrames(curve, 401, { method: 'frenet' });
      const step = (f: typeof odd, i: number) => angleBetween(vec(f.normals, i), vec(f.normals, i + 1));
      expect(step(odd, 200)).toBeGreaterThan(Math.PI - 1e-6);
      expect(largestStep(odd.tangents)).toBeLessThan(0.05);
      // with a sample on it, P'' = 0 there and the remedy fills it: half of the turn on each side
      const even = computeFrames(curve, 400, { method: 'frenet' });
      expect(Math.abs(step(even, 199) - Math.PI / 2)).toBeLessThan(0.01);
      expect(Math.abs(step(even, 200) - Math.PI / 2)).toBeLessThan(0.01);
      // either side N lies in the ground plane, towards each bend's centre
      expect(Math.abs(even.normals[3 * 100 + 1]!)).toBeLessThan(1e-12);
      expect(dot(vec(even.normals, 100), vec(even.normals, 300))).toBeLessThan(-0.9);
    });

    it('gives rotation-minimizing frames from `up` on a path with no curvature at all', () => {
      const line = createCurve({ kind: 'polyline', points: [[0, 0, 0], [3, 0, 4], [6, 0, 8]] });
      const f = computeFrames(line, 10, { method: 'frenet' });
      // T = (0.6, 0, 0.8); up = y is already perpendicular: N = y, B = T x N = (-0.8, 0, 0.6)
      for (let i = 0; i <= 10; i++) {
        expect(maxDiff(vec(f.normals, i), [0, 1, 0])).toBeLessThan(1e-15);
        expect(maxDiff(vec(f.binormals, i), [-0.8, 0, 0.6])).toBeLessThan(1e-15);
      }
    });

    it('fills a straight run across the seam of a closed path from both sides', () => {
      // a racetrack, two left half-turns of radius 5 joined by straights of 10, starting halfway
      // along the bottom straight: the run over the seam is filled from the last turn to the first
      const track = createCurve({
        kind: 'bezier',
        points: [
          [5, 0, 0], [20 / 3, 0, 0], [25 / 3, 0, 0], [10, 0, 0],
          [10 + K5, 0, 0], [15, 0, -5 + K5], [15, 0, -5],
          [15, 0, -5 - K5], [10 + K5, 0, -10], [10, 0, -10],
          [20 / 3, 0, -10], [10 / 3, 0, -10], [0, 0, -10],
          [-K5, 0, -10], [-5, 0, -5 - K5], [-5, 0, -5],
          [-5, 0, -5 + K5], [-K5, 0, 0], [0, 0, 0],
          [5 / 3, 0, 0], [10 / 3, 0, 0], [5, 0, 0],
        ],
      });
      const f = computeFrames(track, 280, { method: 'frenet', closed: true });
      expect(orthonormalityError(f)).toBeLessThan(1e-12);
      // both turns are left turns: N points inwards, -z on the bottom straight, at both ends
      expect(maxDiff(vec(f.normals, 0), [0, 0, -1])).toBeLessThan(1e-12);
      expect(maxDiff(vec(f.normals, 280), [0, 0, -1])).toBeLessThan(1e-12);
      // N in the ground plane turns with T on the bends, never more
      expect(largestStep(f.normals)).toBeLessThanOrEqual(largestStep(f.tangents) + 1e-12);
    });
  });
});
