import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve, type BlendedParabolasSpec, type Curve } from '../../../src/engine/index';
import { expectVecClose, grid, joinLimits, maxDifference, norm, scale, scaleOf, sub } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { pointSet, seeded, walk, type Point3 } from '../../helpers/seeded';

/** The parabola through (t0, a), (t1, b), (t2, c), evaluated at t (Lagrange form, per coordinate). */
function parabola(t: [number, number, number], p: [Point3, Point3, Point3], x: number): number[] {
  const [t0, t1, t2] = t;
  const l0 = ((x - t1) * (x - t2)) / ((t0 - t1) * (t0 - t2));
  const l1 = ((x - t0) * (x - t2)) / ((t1 - t0) * (t1 - t2));
  const l2 = ((x - t0) * (x - t1)) / ((t2 - t0) * (t2 - t1));
  return [0, 1, 2].map((d) => l0 * p[0][d]! + l1 * p[1][d]! + l2 * p[2][d]!);
}

/** u in segment `segment` of an n-segment curve, at local v. */
const uAt = (segment: number, v: number, n: number): number => (segment + v) / n;

/** Local v in (0, 1) at which segments are compared: not at the ends, so no join ambiguity. */
const V = [0.05, 0.25, 0.5, 0.75, 0.95];

function chordKnots(points: ReadonlyArray<Point3>): number[] {
  const knots = [0];
  for (let i = 1; i < points.length; i++) knots.push(knots[i - 1]! + norm(sub(points[i]!, points[i - 1]!)));
  return knots;
}

function interiorSegmentsAgree(a: Curve, b: Curve, points: ReadonlyArray<Point3>, tolerance: number): void {
  const n = points.length - 1;
  for (let i = 1; i < n - 1; i++) {
    for (const v of V) {
      const u = uAt(i, v, n);
      expectVecClose(a.point(u), b.point(u), tolerance, `segment ${i}, v = ${v}`);
    }
  }
}

describe('curves/blendedParabolas', () => {
  describe('createCurve({ kind: "blended-parabolas" })', () => {
    // P0 = (0,0,0), P1 = (1,1,0), P2 = (2,0,0), P3 = (3,1,0), P4 = (4,0,1): four segments
    const points: Point3[] = [[0, 0, 0], [1, 1, 0], [2, 0, 0], [3, 1, 0], [4, 0, 1]];
    const curve = createCurve({ kind: 'blended-parabolas', points });

    it('interpolates, one segment between each pair of points', () => {
      expect(curve.kind).toBe('blended-parabolas');
      expect(curve.interpolating).toBe(true);
      expect(curve.segmentCount).toBe(4);
      points.forEach((p, i) => expectVecClose(curve.point(i / 4), p, 1e-15, `P(${i}/4)`));
    });

    it('end segments are the single parabola through the first / last three points', () => {
      // first: through (0,P0), (1,P1), (2,P2) in t; y(t) = 2t - t^2, x(t) = t. At v = 1/2 of
      // segment 0 (u = 1/8): (1/2, 3/4, 0). Slope at t = 0: (1, 2, 0), times n = 4: (4, 8, 0).
      // Curvature y'' = -2, times n^2 = 16: -32.
      expectVecClose(curve.point(1 / 8), [0.5, 0.75, 0], 1e-15, 'P(1/8)');
      expectVecClose(curve.derivative(0), [4, 8, 0], 1e-14, "P'(0)");
      expectVecClose(curve.secondDerivative(0.1), [0, -32, 0], 1e-13, "P''(0.1)");
      // last: through (0,P2), (1,P3), (2,P4) in t, segment 3 is t in [1, 2].
      // x = 2 + t, y = 2t - t^2, z = t(t - 1)/2. At t = 3/2 (u = 7/8): (7/2, 3/4, 3/8)
      expectVecClose(curve.point(7 / 8), [3.5, 0.75, 0.375], 1e-15, 'P(7/8)');
      // slope at t = 2: (1, -2, 3/2), times 4: (4, -8, 6)
      expectVecClose(curve.derivative(1), [4, -8, 6], 1e-14, "P'(1)");
    });

    it('uniform: the interior segment is the blend, equal to Catmull-Rom', () => {
      // segment 1 (P1 -> P2) blends q1 through P0, P1, P2 and q2 through P1, P2, P3; its tangents
      // are Catmull-Rom's: at P1 (P2 - P0)/2 = (1, 0, 0), at P2 (P3 - P1)/2 = (1, 0, 0).
      // Hermite midpoint (P1 + P2)/2 + (m1 - m2)/8 = (3/2, 1/2, 0)
      expectVecClose(curve.point(3 / 8), [1.5, 0.5, 0], 1e-15, 'P(3/8)');
      expectVecClose(joinLimits(curve, 'derivative', 1).right, [4, 0, 0], 1e-12, "P'(1/4+) = 4 (1, 0, 0)");
    });

    it('uniform: interior segments equal uniform Catmull-Rom (seeded)', () => {
      fc.assert(fc.property(pointSet({ minLength: 4, maxLength: 9 }), (ps) => {
        const a = createCurve({ kind: 'blended-parabolas', points: ps, parameterization: 'uniform' });
        const b = createCurve({ kind: 'catmull-rom', points: ps, parameterization: 'uniform' });
        interiorSegmentsAgree(a, b, ps, 1e-13 * scaleOf(ps));
      }), seeded());
    });

    it('uniform: end segments are the parabolas through the first and last three points (seeded)', () => {
      fc.assert(fc.property(pointSet({ minLength: 3, maxLength: 9 }), (ps) => {
        const curve = createCurve({ kind: 'blended-parabolas', points: ps });
        const n = ps.length - 1, N = ps.length;
        const S = scaleOf(ps);
        for (const v of [0, ...V]) {
          // the first segment is t = v on the parabola through the first three points at t = 0, 1, 2
          const first = parabola([0, 1, 2], [ps[0]!, ps[1]!, ps[2]!], v);
          expectVecClose(curve.point(uAt(0, v, n)), first, 1e-12 * S, `first segment at v = ${v}`);
        }
        for (const v of [...V, 1]) {
          // the last segment is t = 1 + v on the parabola through the last three points
          const last = parabola([0, 1, 2], [ps[N - 3]!, ps[N - 2]!, ps[N - 1]!], 1 + v);
          expectVecClose(curve.point(v === 1 ? 1 : uAt(n - 1, v, n)), last, 1e-12 * S, `last segment at v = ${v}`);
        }
      }), seeded());
    });

    it('three points make one parabola through all three', () => {
      // (0,0,0), (1,2,0), (2,0,4) at t = 0, 1, 2: x = t, y = 4t - 2t^2, z = 2t(t - 1); t = 2u.
      // At u = 0.3 (t = 0.6): (0.6, 2.4 - 0.72, -0.48) = (0.6, 1.68, -0.48); at u = 0.8 (t = 1.6):
      // (1.6, 6.4 - 5.12, 1.92) = (1.6, 1.28, 1.92)
      const three = createCurve({ kind: 'blended-parabolas', points: [[0, 0, 0], [1, 2, 0], [2, 0, 4]] });
      expect(three.segmentCount).toBe(2);
      expectVecClose(three.point(0.3), [0.6, 1.68, -0.48], 1e-15, 'P(0.3)');
      expectVecClose(three.point(0.8), [1.6, 1.28, 1.92], 1e-15, 'P(0.8)');
      // a parabola: constant second derivative (0, -4, 4) in t, times (dt/du)^2 = 4
      for (const u of [0.1, 0.4, 0.6, 0.9]) expectVecClose(three.secondDerivative(u), [0, -16, 16], 1e-13, `P''(${u})`);
    });

    it('chordal: interior segments equal chordal Catmull-Rom (seeded)', () => {
      fc.assert(fc.property(walk({ minLength: 4, maxLength: 9 }), (ps) => {
        const a = createCurve({ kind: 'blended-parabolas', points: ps, parameterization: 'chordal' });
        const b = createCurve({ kind: 'catmull-rom', points: ps, parameterization: 'chordal' });
        // two different constructions (divided differences vs. Barry-Goldman tangents) of
        // the same cubic: rounding only
        interiorSegmentsAgree(a, b, ps, 1e-12 * scaleOf(ps));
      }), seeded());
    });

    it('chordal: end segments are the parabola through the first / last three points at chord-length knots (seeded)', () => {
      fc.assert(fc.property(walk({ minLength: 3, maxLength: 9 }), (ps) => {
        const curve = createCurve({ kind: 'blended-parabolas', points: ps, parameterization: 'chordal' });
        const t = chordKnots(ps);
        const n = ps.length - 1, N = ps.length;
        const S = scaleOf(ps);
        for (const v of V) {
          // segment 0 covers t0..t1, the last segment t_{N-2}..t_{N-1}
          const first = parabola([t[0]!, t[1]!, t[2]!], [ps[0]!, ps[1]!, ps[2]!], t[0]! + v * (t[1]! - t[0]!));
          expectVecClose(curve.point(uAt(0, v, n)), first, 1e-12 * S, `first segment at v = ${v}`);
          const last = parabola([t[N - 3]!, t[N - 2]!, t[N - 1]!], [ps[N - 3]!, ps[N - 2]!, ps[N - 1]!], t[N - 2]! + v * (t[N - 1]! - t[N - 2]!));
          expectVecClose(curve.point(uAt(n - 1, v, n)), last, 1e-12 * S, `last segment at v = ${v}`);
        }
      }), seeded());
    });

    it('uniform is C1 at every join, end segments included (seeded)', () => {
      fc.assert(fc.property(pointSet({ minLength: 3, maxLength: 9 }), (ps) => {
        const c = createCurve({ kind: 'blended-parabolas', points: ps });
        const n = c.segmentCount, S = scaleOf(ps);
        for (let j = 1; j < n; j++) {
          const p = joinLimits(c, 'point', j), d = joinLimits(c, 'derivative', j);
          expectVecClose(p.left, p.right, 1e-12 * S, `C0 at ${j}/${n}`);
          expectVecClose(d.left, d.right, 1e-11 * S * n, `C1 at ${j}/${n}`);
        }
      }), seeded());
    });

    it('chordal is C1 in its knots, so in u the tangent at a join scales by h_j / h_{j-1} (seeded)', () => {
      // both sides follow the same parabola through P_{j-1}, P_j, P_{j+1}; each segment maps its
      // knot interval h_j onto 1/n of u, so dP/du = n h_j dP/dt
      fc.assert(fc.property(walk({ minLength: 3, maxLength: 9 }), (ps) => {
        const c = createCurve({ kind: 'blended-parabolas', points: ps, parameterization: 'chordal' });
        const n = c.segmentCount, S = scaleOf(ps);
        for (let j = 1; j < n; j++) {
          const { left, right } = joinLimits(c, 'derivative', j);
          const ratio = norm(sub(ps[j + 1]!, ps[j]!)) / norm(sub(ps[j]!, ps[j - 1]!));
          expectVecClose(right, scale(left, ratio), 1e-10 * S * n, `tangent ratio at ${j}/${n}`);
        }
      }), seeded());
    });

    it('chordal equals uniform when the points are equally far apart', () => {
      // |P_{i+1} - P_i| = sqrt(2) for all i: chord-length knots are uniform knots, scaled
      const zigzag: Point3[] = [[0, 0, 0], [1, 1, 0], [2, 0, 0], [3, 1, 0], [3, 2, 1]];
      const a = createCurve({ kind: 'blended-parabolas', points: zigzag, parameterization: 'chordal' });
      const b = createCurve({ kind: 'blended-parabolas', points: zigzag, parameterization: 'uniform' });
      for (const u of grid(40)) expect(maxDifference(a.point(u), b.point(u))).toBeLessThan(1e-14);
    });

    it('refuses fewer than 3 points, coincident points with chordal knots, and an unknown parameterization', () => {
      expectInvalidInput(() => createCurve({ kind: 'blended-parabolas', points: [[0, 0, 0], [1, 0, 0]] }), 'points');
      const repeated: Point3[] = [[0, 0, 0], [1, 0, 0], [1, 0, 0], [2, 1, 0]];
      expectInvalidInput(() => createCurve({ kind: 'blended-parabolas', points: repeated, parameterization: 'chordal' }), 'points[2]');
      // uniform knots do not divide by chord lengths, so repeats are fine there
      expect(() => createCurve({ kind: 'blended-parabolas', points: repeated })).not.toThrow();
      for (const bad of ['centripetal', 'Chordal', 'uniformly']) {
        expectInvalidInput(() => createCurve({ kind: 'blended-parabolas', points, parameterization: bad as BlendedParabolasSpec['parameterization'] }), 'parameterization');
      }
    });
  });
});
