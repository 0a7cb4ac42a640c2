import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve } from '../../../src/engine/index';
import { expectVecClose, joinLimits, norm, scaleOf, sub } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { coordinate, parameter, pointSet, seeded, type Point3 } from '../../helpers/seeded';

const fourN = fc.integer({ min: 1, max: 4 }).chain((n) => pointSet({ minLength: 3 * n + 1, maxLength: 3 * n + 1 }));

describe('curves/fourPoint', () => {
  describe('createCurve({ kind: "four-point" })', () => {
    // (0,0,0), (1,1,0), (2,1,0), (3,0,0) at v = 0, 1/3, 2/3, 1: x = 3v, and y is the cubic with
    // y(0) = y(1) = 0, y(1/3) = y(2/3) = 1, i.e. y = (9/2) v (1 - v) (then y(1/3) = (9/2)(2/9) = 1)
    const arch = createCurve({ kind: 'four-point', points: [[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, 0, 0]] });

    it('is the cubic through its four points at 0, 1/3, 2/3, 1', () => {
      expect(arch.kind).toBe('four-point');
      expect(arch.interpolating).toBe(true);
      expect(arch.segmentCount).toBe(1);
      // P(1/2) = (3/2, (9/2)(1/4), 0) = (3/2, 9/8, 0)
      expectVecClose(arch.point(0.5), [1.5, 1.125, 0], 1e-15, 'P(1/2)');
      expectVecClose(arch.point(1 / 3), [1, 1, 0], 1e-15, 'P(1/3)');
      expectVecClose(arch.point(2 / 3), [2, 1, 0], 1e-15, 'P(2/3)');
      // P'(v) = (3, 9/2 - 9v, 0): P'(0) = (3, 9/2, 0), P'(1) = (3, -9/2, 0); P'' = (0, -9, 0)
      expectVecClose(arch.derivative(0), [3, 4.5, 0], 1e-14, "P'(0)");
      expectVecClose(arch.derivative(1), [3, -4.5, 0], 1e-14, "P'(1)");
      expectVecClose(arch.secondDerivative(0.2), [0, -9, 0], 1e-13, "P''");
    });

    it('segment i passes through points 3i .. 3i + 3 at v = 0, 1/3, 2/3, 1 (seeded)', () => {
      fc.assert(fc.property(fourN, (ps) => {
        const curve = createCurve({ kind: 'four-point', points: ps });
        const n = (ps.length - 1) / 3;
        expect(curve.segmentCount).toBe(n);
        for (let i = 0; i < n; i++) {
          for (let k = 0; k <= 3; k++) {
            // 1e-13 S: the basis weights reach 27/2, so rounding is a few ulp of ~30 S
            expectVecClose(curve.point((i + k / 3) / n), ps[3 * i + k]!, 1e-13 * scaleOf(ps), `segment ${i}, v = ${k}/3`);
          }
        }
      }), seeded());
    });

    it('reproduces any cubic sampled at its four nodes (seeded)', () => {
      const cubic = fc.array(fc.tuple(coordinate(), coordinate(), coordinate()), { minLength: 4, maxLength: 4 });
      fc.assert(fc.property(cubic, parameter, (c, u) => {
        const f = (v: number): Point3 => [0, 1, 2].map((d) => c[0]![d]! + v * (c[1]![d]! + v * (c[2]![d]! + v * c[3]![d]!))) as Point3;
        const df = (v: number): number[] => [0, 1, 2].map((d) => c[1]![d]! + v * (2 * c[2]![d]! + v * 3 * c[3]![d]!));
        const curve = createCurve({ kind: 'four-point', points: [0, 1 / 3, 2 / 3, 1].map(f) });
        // |f| <= 40 on [0, 1]; the basis weights reach 27/2, so 1e-13 of ~40 * 30
        expectVecClose(curve.point(u), f(u), 1e-10, `P(${u})`);
        expectVecClose(curve.derivative(u), df(u), 1e-9, `P'(${u})`);
      }), seeded());
    });

    it('equals, segment by segment, the Lagrange polynomial through the same four points (seeded)', () => {
      fc.assert(fc.property(fourN, fc.nat(), parameter, (ps, k, v) => {
        const curve = createCurve({ kind: 'four-point', points: ps });
        const n = (ps.length - 1) / 3;
        const i = k % n;
        const lagrange = createCurve({ kind: 'lagrange', points: ps.slice(3 * i, 3 * i + 4) });
        // at v = 1 the curve may answer from segment i + 1, which starts at the same point
        expectVecClose(curve.point((i + v) / n), lagrange.point(v), 1e-12 * scaleOf(ps), `segment ${i}, v = ${v}`);
      }), seeded());
    });

    it('is only C0: neighbouring cubics share an end point but not a tangent', () => {
      // two arches: segment 0 ends going (3, -9/2, 0), segment 1 starts going (3, 9/2, 0)
      const points: Point3[] = [[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, 0, 0], [4, 1, 0], [5, 1, 0], [6, 0, 0]];
      const curve = createCurve({ kind: 'four-point', points });
      const p = joinLimits(curve, 'point', 1), d = joinLimits(curve, 'derivative', 1);
      expectVecClose(p.left, [3, 0, 0], 1e-12, 'P(1/2-)');
      expectVecClose(p.right, [3, 0, 0], 1e-12, 'P(1/2+)');
      // in global u, n = 2: (6, -9, 0) and (6, 9, 0)
      expectVecClose(d.left, [6, -9, 0], 1e-11, "P'(1/2-)");
      expectVecClose(d.right, [6, 9, 0], 1e-11, "P'(1/2+)");
    });

    it('is C0 at every join of random points, and generally not C1 (seeded)', () => {
      let corners = 0;
      fc.assert(fc.property(fc.integer({ min: 2, max: 4 }).chain((n) => pointSet({ minLength: 3 * n + 1, maxLength: 3 * n + 1 })), (ps) => {
        const curve = createCurve({ kind: 'four-point', points: ps });
        const n = curve.segmentCount, S = scaleOf(ps);
        for (let j = 1; j < n; j++) {
          const p = joinLimits(curve, 'point', j), d = joinLimits(curve, 'derivative', j);
          expectVecClose(p.left, p.right, 1e-12 * S, `C0 at ${j}/${n}`);
          expectVecClose(p.right, ps[3 * j]!, 1e-12 * S, `join ${j} is point ${3 * j}`);
          if (norm(sub(d.left, d.right)) > 1e-3 * S) corners++;
        }
      }), seeded());
      // nothing ties the two sides' tangents together, so random points almost always kink
      expect(corners).toBeGreaterThan(150);
    });

    it('refuses a point count that is not 3n + 1', () => {
      const points = (count: number): Point3[] => Array.from({ length: count }, (_, i) => [i, (i * i) % 3, 0]);
      for (const count of [0, 1, 3, 5, 6, 8, 12]) expectInvalidInput(() => createCurve({ kind: 'four-point', points: points(count) }), 'points');
      for (const count of [4, 7, 10]) expect(createCurve({ kind: 'four-point', points: points(count) }).segmentCount).toBe((count - 1) / 3);
    });
  });
});
