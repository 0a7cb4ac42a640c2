import { describe, expect, it } from 'vitest';
import { computeFrames, createCurve } from '../../../src/engine/index';
import { parameterizeByArcLength } from '../../../src/engine/index';
import type { Point3 } from '../../helpers/seeded';
import { DEMO_CURVES, dot, helix, orthonormalityError, vec, type Helix } from './paths';

const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.max(...[0, 1, 2].map((k) => Math.abs(a[k]! - b[k]!)));

/**
 * The exact rotation-minimizing normal of the helix. Writing R = cos(phi) N + sin(phi) B in
 * the Frenet frame, dR/ds = -phi' sin N + cos (-kappa T + tau B) + phi' cos B - sin tau N
 * must be along T, so phi' = -tau: phi(theta) = phi0 - tau s = phi0 - c theta / a (s = a theta).
 * Starting from up = x: T(0) = (0, r, c)/a is perpendicular to x, so R(0) = x = -N(0): phi0 = pi.
 */
function helixRmfNormal(h: Helix, theta: number): number[] {
  const phi = Math.PI - (h.c * theta) / h.a;
  const n = h.normal(theta), b = h.binormal(theta);
  return [0, 1, 2].map((k) => Math.cos(phi) * n[k]! + Math.sin(phi) * b[k]!);
}

function helixError(h: Helix, count: number): number {
  const f = computeFrames(h.curve, count, { method: 'rotation-minimizing', up: [1, 0, 0] });
  let worst = 0;
  for (let i = 0; i <= count; i++) worst = Math.max(worst, maxDiff(vec(f.normals, i), helixRmfNormal(h, h.theta(i / count))));
  return worst;
}

/** A closed trefoil knot through 12 keys: non-planar, so a frame carried once round comes back turned. */
const TREFOIL: Point3[] = Array.from({ length: 12 }, (_, k) => {
  const t = (k * 2 * Math.PI) / 12;
  return [Math.sin(t) + 2 * Math.sin(2 * t), Math.cos(t) - 2 * Math.cos(2 * t), -Math.sin(3 * t)];
});
const trefoil = createCurve({ kind: 'catmull-rom', points: TREFOIL, closed: true, parameterization: 'centripetal' });

/** The angle about the unit t that turns a into b (both perpendicular to t). */
function angleAbout(a: number[], b: number[], t: number[]): number {
  const c = [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
  return Math.atan2(dot(c, t), dot(a, b));
}

describe('orientation/rotationMinimizing', () => {
  describe('computeFrames (rotation-minimizing)', () => {
    it('converges at fourth order on the helix: halving the step cuts the error about 16 times', () => {
      // measured (r 2, c 0.5, two turns): 9.0e-5, 5.6e-6, 3.5e-7, 2.2e-8, 1.4e-9 at 16 .. 256 steps;
      // ratios 16.15, 16.04, 16.01, 16.00 (a second-order method, like three.js's, would give 4)
      const h = helix(2, 0.5, 2);
      const errors = [16, 32, 64, 128, 256].map((n) => helixError(h, n));
      for (let i = 1; i < errors.length; i++) {
        const ratio = errors[i - 1]! / errors[i]!;
        expect(ratio, `${16 << (i - 1)} -> ${16 << i} steps`).toBeGreaterThan(15);
        expect(ratio).toBeLessThan(17.5);
      }
      expect(errors[4]!).toBeLessThan(2e-9);
    });

    it('converges at fourth order on a Catmull-Rom spline, against a run 16 times finer', () => {
      // the demo helix (24 segments); steps stay inside segments (counts are multiples of 24),
      // where the curve is one cubic. measured: 1.1e-3, 6.3e-5, 3.9e-6, 2.4e-7 at 48 .. 384 steps,
      // ratios 17.3, 16.4, 16.1
      const curve = DEMO_CURVES[0]!.curve;
      const fine = 24 * 256;
      const reference = computeFrames(curve, fine);
      const errorAt = (n: number) => {
        const f = computeFrames(curve, n), stride = fine / n;
        let worst = 0;
        for (let i = 0; i <= n; i++) worst = Math.max(worst, maxDiff(vec(f.normals, i), vec(reference.normals, i * stride)));
        return worst;
      };
      const errors = [48, 96, 192, 384].map(errorAt);
      for (let i = 1; i < errors.length; i++) {
        const ratio = errors[i - 1]! / errors[i]!;
        expect(ratio, `${48 << (i - 1)} -> ${48 << i} steps`).toBeGreaterThan(14);
        expect(ratio).toBeLessThan(19);
      }
    });

    it('turns against the Frenet frame by minus the integral of torsion on a helix', () => {
      // tau = c / a^2 and ds = a dtheta, so the integral of tau from 0 to theta is c theta / a
      for (const [r, c] of [[2, 0.5], [1, 2], [1.5, -1]] as const) {
        const h = helix(r, c, 1.5);
        const count = 512;
        const rmf = computeFrames(h.curve, count, { up: [1, 0, 0] });
        const frenet = computeFrames(h.curve, count, { method: 'frenet' });
        let worst = 0;
        for (let i = 0; i <= count; i++) {
          const theta = h.theta(i / count);
          // phi = the angle of the RMF normal in the Frenet (N, B) plane, unwrapped against the expectation
          const phi = Math.atan2(dot(vec(rmf.normals, i), vec(frenet.binormals, i)), dot(vec(rmf.normals, i), vec(frenet.normals, i)));
          const expected = Math.PI - (c * theta) / h.a;
          const wrapped = Math.atan2(Math.sin(phi - expected), Math.cos(phi - expected));
          worst = Math.max(worst, Math.abs(wrapped));
        }
        // measured: 2.0e-11, 2.2e-10, 1.8e-10 rad at 512 steps
        expect(worst, `r ${r}, c ${c}`).toBeLessThan(1e-8);
      }
    });

    it('starts head up: N(0) is the part of up perpendicular to T(0)', () => {
      const { curve } = DEMO_CURVES[0]!;
      const f = computeFrames(curve, 100, { up: [0, 1, 0] });
      const t = vec(f.tangents, 0);
      const part = [0 - t[1]! * t[0]!, 1 - t[1]! * t[1]!, 0 - t[1]! * t[2]!];
      const n = Math.hypot(...part);
      expect(maxDiff(vec(f.normals, 0), part.map((x) => x / n))).toBeLessThan(1e-15);
    });

    it('closes up on a closed path: the leftover twist is spread evenly by distance', () => {
      const count = 600;
      const open = computeFrames(trefoil, count);
      const closed = computeFrames(trefoil, count, { closed: true });
      expect(orthonormalityError(closed)).toBeLessThan(1e-12);
      // carried once round the knot the frame comes back turned by phi (measured 2.17 rad)
      // carried once round the knot the frame comes back turned by phi about T(0) = T(1)
      const phi = angleAbout(vec(open.normals, 0), vec(open.normals, count), vec(open.tangents, 0));
      expect(Math.abs(phi)).toBeGreaterThan(1); // measured 2.17 rad
      // closed: the first and last frames agree (measured 3e-16)
      expect(maxDiff(vec(closed.normals, 0), vec(closed.normals, count))).toBeLessThan(1e-12);
      expect(maxDiff(vec(closed.binormals, 0), vec(closed.binormals, count))).toBeLessThan(1e-12);
      // the correction at sample i is -phi s_i / L, s_i the arc length covered: measured here
      // independently, by the engine's arc-length map (adaptive Gauss to 1e-12); the frames
      // measure each step by 2-point Gauss, fourth order, ~1e-11 off at 600 steps
      const byLength = parameterizeByArcLength(trefoil);
      for (const i of [0, 100, 250, 599, 600]) {
        const correction = angleAbout(vec(open.normals, i), vec(closed.normals, i), vec(open.tangents, i));
        const share = byLength.distanceAt(i / count) / byLength.length;
        expect(Math.abs(correction + phi * share), `sample ${i}`).toBeLessThan(1e-9);
      }
    });

    it('starts from the world axis least aligned with a straight path along up', () => {
      const shaft = createCurve({ kind: 'polyline', points: [[0, 0, 0], [0, 5, 0]] });
      const f = computeFrames(shaft, 4);
      // T = y, up = y: no head-up part; x is the least aligned axis, so N = x, B = y x x = -z
      for (let i = 0; i <= 4; i++) {
        expect(maxDiff(vec(f.normals, i), [1, 0, 0])).toBeLessThan(1e-15);
        expect(maxDiff(vec(f.binormals, i), [0, 0, -1])).toBeLessThan(1e-15);
      }
    });

    it('keeps its frame through a corner and over repeated points', () => {
      // polyline: straight pieces, a corner at (4, 0, 0), and a repeated point (a piece of length 0)
      const bent = createCurve({ kind: 'polyline', points: [[0, 0, 0], [4, 0, 0], [4, 0, 0], [4, 3, 4]] });
      const f = computeFrames(bent, 30, { up: [0, 0, 1] });
      expect(orthonormalityError(f)).toBeLessThan(1e-12);
      // first piece: T = x, N = z. At the repeated point the samples share a point and the frame
      // turns by the smallest rotation taking x to T2 = (0, 3, 4)/5:
      //   N2 = z - (z . T2) / (1 + x . T2) (x + T2) = (0, 0, 1) - (4/5) (1, 3/5, 4/5) = (-0.8, -0.48, 0.36)
      const n2 = [-0.8, -0.48, 1 - 0.64];
      expect(maxDiff(vec(f.normals, 30), n2)).toBeLessThan(1e-12);
      expect(maxDiff(vec(f.normals, 5), [0, 0, 1])).toBeLessThan(1e-15);
    });
  });
});
