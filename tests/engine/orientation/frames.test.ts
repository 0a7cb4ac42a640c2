import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  computeFrames, createCurve, createFrameField, FRAME_METHODS, type CurveSpec, type FrameMethod,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded, walk } from '../../helpers/seeded';
import {
  angleBetween, DEMO_CURVES, expectFrameCount, helix, largestStep, orthonormalityError, unitTangent, vec,
} from './paths';

/** Seeded random paths of every piecewise kind that has a smooth tangent. */
const randomSpec: fc.Arbitrary<CurveSpec> = fc.tuple(
  walk({ minLength: 4, maxLength: 9 }),
  fc.constantFrom('catmull-rom-uniform', 'catmull-rom-centripetal', 'b-spline', 'kochanek-bartels', 'bezier'),
).map(([points, kind]): CurveSpec => {
  switch (kind) {
    case 'catmull-rom-uniform': return { kind: 'catmull-rom', points };
    case 'catmull-rom-centripetal': return { kind: 'catmull-rom', points, parameterization: 'centripetal' };
    case 'b-spline': return { kind: 'b-spline', points };
    case 'kochanek-bartels': return { kind: 'kochanek-bartels', points, tension: 0.3, continuity: -0.2, bias: 0.1 };
    default: return { kind: 'bezier', points: points.slice(0, 1 + 3 * Math.floor((points.length - 1) / 3)) };
  }
});

describe('orientation/frames', () => {
  describe('computeFrames', () => {
    it('gives count + 1 frames at u = i / count with T = P\'/|P\'|, for every method', () => {
      const curve = DEMO_CURVES[0]!.curve;
      for (const method of FRAME_METHODS) {
        const f = computeFrames(curve, 40, { method });
        expectFrameCount(f, 40);
        for (const i of [0, 7, 40]) {
          const t = unitTangent(curve, i / 40);
          expect(Math.max(...vec(f.tangents, i).map((x, k) => Math.abs(x - t[k]!))), method).toBeLessThan(1e-15);
        }
      }
    });

    it('is rotation-minimizing by default', () => {
      const curve = DEMO_CURVES[2]!.curve;
      expect(Array.from(computeFrames(curve, 50).normals)).toEqual(Array.from(computeFrames(curve, 50, { method: 'rotation-minimizing' }).normals));
    });

    it('gives orthonormal right-handed frames to 1e-12 at every sample, for every method, on seeded random curves (property)', () => {
      let worst = 0;
      fc.assert(fc.property(randomSpec, fc.integer({ min: 1, max: 300 }), fc.constantFrom(...FRAME_METHODS), (spec, count, method) => {
        const f = computeFrames(createCurve(spec), count, { method });
        expectFrameCount(f, count);
        const e = orthonormalityError(f);
        worst = Math.max(worst, e);
        expect(e).toBeLessThan(1e-12);
      }), seeded(200));
      // measured: below 8e-16 (a few roundings); 1e-14 would still catch a skipped re-orthogonalization
      expect(worst).toBeLessThan(1e-14);
    });

    it('keeps frames orthonormal with a tilted up vector and a stop on the path', () => {
      // a Bezier whose first handle sits on its first point: P'(0) = 0, the tangent comes from P''
      const stop = createCurve({ kind: 'bezier', points: [[0, 0, 0], [0, 0, 0], [4, 1, 2], [6, 3, -1]] });
      for (const method of FRAME_METHODS) {
        const f = computeFrames(stop, 64, { method, up: [0.3, 1, -0.2] });
        expect(orthonormalityError(f), method).toBeLessThan(1e-12);
        // P(v) = 3 v^2 (1 - v) P2 + v^3 P3 near 0: P'' (0) = 6 P2, so T(0) = P2 / |P2|
        const t0 = vec(f.tangents, 0), p2 = [4, 1, 2], n2 = Math.hypot(4, 1, 2);
        expect(Math.max(...t0.map((x, k) => Math.abs(x - p2[k]! / n2)))).toBeLessThan(1e-15);
      }
    });

    it('never flips with any method but frenet on the demo curves: the largest normal step stays below the tangent\'s turn', () => {
      // measured at 400 steps, degrees (largest normal step; the largest tangent step after the slash):
      //   helix   RMF 3.52, world-up 0.74, incremental-up 3.67, frenet 179.98 / 4.98
      //   S-curve RMF 0, world-up 0, incremental-up 0 (up stays +y on the ground), frenet 90.00 (a sample
      //           sits on the inflection: the remedy splits the flip in two) / 0.57
      //   road    RMF 0.95, world-up 0.30, incremental-up 0.92, frenet 179.98 / 2.53
      const count = 400;
      for (const { name, curve } of DEMO_CURVES) {
        for (const method of FRAME_METHODS) {
          const f = computeFrames(curve, count, { method });
          const normalStep = largestStep(f.normals), tangentStep = largestStep(f.tangents);
          if (method === 'frenet') {
            // the method flips: somewhere N turns by a right angle or more in one step while T
            // barely moves (on the helix and the road where a spline end or a join bends the other way)
            expect(normalStep, `${name} frenet`).toBeGreaterThan(Math.PI / 2 - 0.01);
            expect(normalStep, `${name} frenet`).toBeGreaterThan(20 * tangentStep);
            continue;
          }
          expect(normalStep, `${name} ${method}`).toBeLessThan(tangentStep);
          // and step by step: N never turns more than T does (up to rounding)
          for (let i = 0; i < count; i++) {
            const dn = angleBetween(vec(f.normals, i), vec(f.normals, i + 1));
            const dt = angleBetween(vec(f.tangents, i), vec(f.tangents, i + 1));
            expect(dn, `${name} ${method} step ${i}`).toBeLessThanOrEqual(dt + 1e-12);
          }
        }
      }
    });

    it('accepts closed on a closed path and refuses it on an open one', () => {
      const loop = createCurve({ kind: 'catmull-rom', points: [[0, 0, 0], [4, 1, 0], [4, 2, 4], [0, 1, 4]], closed: true });
      for (const method of FRAME_METHODS) expectFrameCount(computeFrames(loop, 20, { method, closed: true }), 20);
      const open = DEMO_CURVES[1]!.curve;
      const error = expectInvalidInput(() => computeFrames(open, 20, { closed: true }), 'closed');
      expect(error.message).toMatch(/does not close/);
    });

    it('refuses a count that is not a whole number in [1, 1e6]', () => {
      const curve = DEMO_CURVES[0]!.curve;
      for (const count of [0, -1, 2.5, Number.NaN, Number.POSITIVE_INFINITY, 1e6 + 1]) {
        expectInvalidInput(() => computeFrames(curve, count), 'count');
      }
      expectFrameCount(computeFrames(curve, 1), 1);
    });

    it('refuses an unknown method, a bad up vector, a non-boolean closed and a non-curve', () => {
      const curve = DEMO_CURVES[0]!.curve;
      expectInvalidInput(() => computeFrames(curve, 10, { method: 'bishop' as FrameMethod }), 'method');
      expectInvalidInput(() => computeFrames(curve, 10, { up: [0, 0, 0] }), 'up');
      expectInvalidInput(() => computeFrames(curve, 10, { up: [0, Number.NaN, 1] }), 'up');
      expectInvalidInput(() => computeFrames(curve, 10, { up: [0, 1] }), 'up');
      expectInvalidInput(() => computeFrames(curve, 10, { closed: 'yes' as unknown as boolean }), 'closed');
      expectInvalidInput(() => computeFrames({} as never, 10), 'curve');
      expectInvalidInput(() => computeFrames(curve, 10, null as never), 'options');
    });

    it('refuses a curve that never moves or gives NaN', () => {
      const still = createCurve({ kind: 'catmull-rom', points: [[1, 2, 3], [1, 2, 3]] });
      expectInvalidInput(() => computeFrames(still, 10), 'curve');
      const h = helix(1, 1, 1).curve;
      const broken = { ...h, derivative: (u: number, out = new Float64Array(3)) => { h.derivative(u, out); if (u > 0.5) out[1] = Number.NaN; return out; } };
      expectInvalidInput(() => computeFrames(broken, 10), 'curve');
    });
  });

  describe('createFrameField', () => {
    it('passes through the sampled frames and is continuous between them, for every method', () => {
      for (const { name, curve } of DEMO_CURVES) {
        for (const method of FRAME_METHODS) {
          const field = createFrameField(curve, { method, samples: 200 });
          expect(field.sampleCount).toBe(200);
          const f = computeFrames(curve, 200, { method });
          const out = new Float64Array(9);
          for (const i of [0, 37, 200]) {
            expect(field.frameAt(i / 200, out)).toBe(out);
            for (let k = 0; k < 3; k++) {
              expect(Math.abs(out[3 + k]! - f.normals[3 * i + k]!), `${name} ${method} N at sample ${i}`).toBeLessThan(1e-12);
            }
          }
          if (method === 'frenet') continue;
          // 2000 points between the samples: no step turns N noticeably more than T (incremental-up
          // twists against the rotation-minimizing carry between its samples: up to 7e-7 rad a step here)
          let previous = field.frameAt(0), worst = 0;
          for (let j = 1; j <= 2000; j++) {
            const next = field.frameAt(j / 2000);
            const dn = angleBetween(previous.subarray(3, 6), next.subarray(3, 6));
            const dt = angleBetween(previous.subarray(0, 3), next.subarray(0, 3));
            worst = Math.max(worst, dn - dt);
            previous = next;
          }
          expect(worst, `${name} ${method}`).toBeLessThan(method === 'incremental-up' ? 1e-5 : 1e-9);
        }
      }
    });

    it('is orthonormal and right-handed at any u (property)', () => {
      const field = createFrameField(DEMO_CURVES[2]!.curve, { method: 'incremental-up' });
      fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (u) => {
        const m = field.frameAt(u);
        const f = { tangents: m.subarray(0, 3), normals: m.subarray(3, 6), binormals: m.subarray(6, 9) };
        expect(orthonormalityError(f)).toBeLessThan(1e-12);
      }), seeded(200));
    });

    it('refuses a u outside [0, 1], a short out and a bad sample count', () => {
      const field = createFrameField(DEMO_CURVES[0]!.curve);
      expectInvalidInput(() => field.frameAt(1.5), 'u');
      expectInvalidInput(() => field.frameAt(Number.NaN), 'u');
      expectInvalidInput(() => field.frameAt(0.5, new Float64Array(6)), 'out');
      expectInvalidInput(() => createFrameField(DEMO_CURVES[0]!.curve, { samples: 0 }), 'samples');
    });
  });
});
