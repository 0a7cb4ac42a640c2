import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { computeFrames, createCurve } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded, walk } from '../../helpers/seeded';
import { angleBetween, DEMO_CURVES, dot, helix, orthonormalityError, vec } from './paths';

const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.max(...[0, 1, 2].map((k) => Math.abs(a[k]! - b[k]!)));
const cross = (a: number[], b: number[]) => [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
const unit = (a: number[]) => { const n = Math.hypot(...a); return a.map((x) => x / n); };
/** The part of the unit `up` perpendicular to the unit t, unit length. */
const headUp = (up: number[], t: number[]) => unit(up.map((x, k) => x - dot(up, t) * t[k]!));

describe('orientation/upVector', () => {
  describe('computeFrames (world-up)', () => {
    it('makes N the part of up perpendicular to T at every sample, so B stays level (property)', () => {
      fc.assert(fc.property(walk({ minLength: 4, maxLength: 8 }), fc.constantFrom<number[]>([0, 1, 0], [0, 0, 1], [1, 2, -1]), (points, up) => {
        const f = computeFrames(createCurve({ kind: 'catmull-rom', points }), 60, { method: 'world-up', up });
        const u = unit(up);
        for (let i = 0; i <= 60; i++) {
          const t = vec(f.tangents, i);
          // (fast-check likes steps straight along an axis; where T is along up, see the next tests)
          const sine = Math.hypot(...cross(t, u));
          if (sine <= 1e-6) continue;
          // the part of up perpendicular to T carries the rounding of T divided by the sine between them
          expect(maxDiff(vec(f.normals, i), headUp(u, t))).toBeLessThan(1e-15 / sine + 1e-15);
          // "head up": the camera's right B = T x N is perpendicular to up, the horizon stays level
          expect(Math.abs(dot(vec(f.binormals, i), u))).toBeLessThan(1e-14);
        }
      }), seeded(100));
    });

    it('keeps the previous frame\'s normal where T is parallel to up (a climb straight up, then level)', () => {
      // up 5, then along +x: samples 0..4 climb (T = y = up), 5..10 are level (T = x, N = y)
      const crane = createCurve({ kind: 'polyline', points: [[0, 0, 0], [0, 5, 0], [5, 5, 0]] });
      const f = computeFrames(crane, 10, { method: 'world-up' });
      expect(orthonormalityError(f)).toBeLessThan(1e-12);
      for (let i = 5; i <= 10; i++) expect(maxDiff(vec(f.normals, i), [0, 1, 0])).toBeLessThan(1e-15);
      // the climb is carried back from the first level sample: the smallest rotation taking
      // T = x to T = y turns N = y to -x, and a straight carries it unchanged
      for (let i = 0; i < 5; i++) expect(maxDiff(vec(f.normals, i), [-1, 0, 0]), `sample ${i}`).toBeLessThan(1e-12);
    });

    it('carries the normal through an isolated sample where T is parallel to up', () => {
      // a vertical circle in the xy plane, starting at (1, 0, 0) heading +y: T(0) = y = up, and
      // T(1/2) = -y; both are such samples
      const h = helix(1, 0, 1);
      const f = computeFrames(h.curve, 64, { method: 'world-up', up: [0, 1, 0] });
      expect(orthonormalityError(f)).toBeLessThan(1e-12);
      for (const i of [0, 32]) {
        expect(Math.abs(dot(vec(f.tangents, i), [0, 1, 0]))).toBeCloseTo(1, 14);
        const neighbour = i === 0 ? 1 : 31;
        // the normal there is its neighbour's carried over: it turns by no more than T does
        const dn = angleBetween(vec(f.normals, i), vec(f.normals, neighbour));
        const dt = angleBetween(vec(f.tangents, i), vec(f.tangents, neighbour));
        expect(dn, `sample ${i}`).toBeLessThanOrEqual(dt + 1e-12);
      }
    });

    it('refuses an up vector along the whole path', () => {
      const shaft = createCurve({ kind: 'polyline', points: [[0, 0, 0], [0, 5, 0], [0, 9, 0]] });
      const error = expectInvalidInput(() => computeFrames(shaft, 10, { method: 'world-up' }), 'up');
      expect(error.message).toMatch(/parallel to the path/);
      expectInvalidInput(() => computeFrames(DEMO_CURVES[1]!.curve, 10, { method: 'world-up', up: [0, 0, 0] }), 'up');
      // along x for a path along x
      const line = createCurve({ kind: 'polyline', points: [[0, 0, 0], [4, 0, 0]] });
      expectInvalidInput(() => computeFrames(line, 3, { method: 'world-up', up: [2, 0, 0] }), 'up');
    });
  });

  describe('computeFrames (incremental-up)', () => {
    it('is the chapter\'s update u = w x v_old, v = u x w, from the up vector (property)', () => {
      fc.assert(fc.property(walk({ minLength: 4, maxLength: 8 }), fc.integer({ min: 2, max: 120 }), (points, count) => {
        const f = computeFrames(createCurve({ kind: 'catmull-rom', points, parameterization: 'centripetal' }), count, { method: 'incremental-up', up: [0, 1, 0] });
        // it starts at the first sample where T is not along up (fast-check likes steps along an axis)
        let start = 0;
        while (Math.hypot(...cross(vec(f.tangents, start), [0, 1, 0])) <= 1e-6) start++;
        const sine = Math.hypot(...cross(vec(f.tangents, start), [0, 1, 0]));
        expect(maxDiff(vec(f.normals, start), headUp([0, 1, 0], vec(f.tangents, start)))).toBeLessThan(1e-15 / sine + 1e-15);
        for (let i = start + 1; i <= count; i++) {
          const w = vec(f.tangents, i), vOld = vec(f.normals, i - 1);
          const u = unit(cross(w, vOld)), v = cross(u, w);
          expect(maxDiff(vec(f.normals, i), v)).toBeLessThan(1e-14);
          // and u is the frame's binormal B = T x N
          expect(maxDiff(vec(f.binormals, i), u)).toBeLessThan(1e-14);
        }
      }), seeded(100));
    });

    it('is first order: against the exact rotation-minimizing frame on a helix, halving the step halves the error', () => {
      // exact: N = cos(phi) N_F + sin(phi) B_F with phi = pi - c theta / a (see rotationMinimizing.test.ts).
      // measured: 0.168, 0.090, 0.046, 0.023 at 64 .. 512 steps; ratios 1.87, 1.94, 1.97
      const h = helix(2, 0.5, 2);
      const errorAt = (n: number) => {
        const f = computeFrames(h.curve, n, { method: 'incremental-up', up: [1, 0, 0] });
        let worst = 0;
        for (let i = 0; i <= n; i++) {
          const theta = h.theta(i / n), phi = Math.PI - (h.c * theta) / h.a;
          const exact = h.normal(theta).map((x, k) => Math.cos(phi) * x + Math.sin(phi) * h.binormal(theta)[k]!);
          worst = Math.max(worst, maxDiff(vec(f.normals, i), exact));
        }
        return worst;
      };
      const errors = [64, 128, 256, 512].map(errorAt);
      for (let i = 1; i < errors.length; i++) {
        const ratio = errors[i - 1]! / errors[i]!;
        expect(ratio).toBeGreaterThan(1.8);
        expect(ratio).toBeLessThan(2.2);
      }
    });

    it('closes up on a closed path with closed: true', () => {
      const loop = createCurve({
        kind: 'catmull-rom', closed: true, parameterization: 'centripetal',
        points: [[4, 0, 0], [0, 2, 4], [-4, -1, 0], [0, 3, -4], [2, 0, -1]],
      });
      const f = computeFrames(loop, 300, { method: 'incremental-up', closed: true });
      expect(maxDiff(vec(f.normals, 0), vec(f.normals, 300))).toBeLessThan(1e-12);
      expect(orthonormalityError(f)).toBeLessThan(1e-12);
    });

    it('refuses an up vector along the whole path', () => {
      const shaft = createCurve({ kind: 'polyline', points: [[0, 0, 0], [0, -5, 0]] });
      expectInvalidInput(() => computeFrames(shaft, 10, { method: 'incremental-up' }), 'up');
      expectInvalidInput(() => computeFrames(shaft, 10, { method: 'incremental-up', up: [Number.POSITIVE_INFINITY, 0, 0] }), 'up');
    });
  });
});
