import fc from 'fast-check';
import { CatmullRomCurve3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { createCurve, type CatmullRomParameterization, type Curve } from '../../../src/engine/index';
import { cross, expectVecClose, grid, joinLimits, maxDifference, norm, scale, scaleOf, sub } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { pointSet, seeded, walk, type Point3 } from '../../helpers/seeded';

const PARAMETERIZATIONS: CatmullRomParameterization[] = ['uniform', 'centripetal', 'chordal'];
const threeType = (p: CatmullRomParameterization): 'catmullrom' | 'centripetal' | 'chordal' => (p === 'uniform' ? 'catmullrom' : p);

function threeCurve(points: ReadonlyArray<Point3>, parameterization: CatmullRomParameterization, closed: boolean): CatmullRomCurve3 {
  // three.js's uniform Catmull-Rom is its 'catmullrom' type with tension 0.5
  return new CatmullRomCurve3(points.map(([x, y, z]) => new Vector3(x, y, z)), closed, threeType(parameterization), 0.5);
}

/** Largest difference from three.js over `count + 1` evenly spaced u and a few awkward ones. */
function worstAgainstThree(curve: Curve, reference: CatmullRomCurve3, count: number): number {
  const target = new Vector3();
  let worst = 0;
  for (const u of [...grid(count), 1e-12, 0.5 - 1e-13, 1 - 1e-12, 0.3141592653589793]) {
    reference.getPoint(u, target);
    worst = Math.max(worst, maxDifference(curve.point(u), [target.x, target.y, target.z]));
  }
  return worst;
}

describe('curves/catmullRom', () => {
  describe('createCurve({ kind: "catmull-rom" })', () => {
    // P0 = (0,0,0), P1 = (1,0,0), P2 = (2,1,0), P3 = (4,1,0), three segments
    const points: Point3[] = [[0, 0, 0], [1, 0, 0], [2, 1, 0], [4, 1, 0]];
    const uniform = createCurve({ kind: 'catmull-rom', points, parameterization: 'uniform' });

    it('interpolates and has one segment between each pair of points', () => {
      expect(uniform.kind).toBe('catmull-rom');
      expect(uniform.interpolating).toBe(true);
      expect(uniform.segmentCount).toBe(3);
      points.forEach((p, i) => expectVecClose(uniform.point(i / 3), p, 1e-15, `P(${i}/3)`));
    });

    it('uniform: tangent (P_{i+1} - P_{i-1}) / 2 at each key, midpoint (-P0 + 9P1 + 9P2 - P3) / 16', () => {
      // m1 = (P2 - P0)/2 = (1, 1/2, 0); dP/du = 3 m1 = (3, 3/2, 0)
      expectVecClose(uniform.derivative(1 / 3), [3, 1.5, 0], 1e-14, "P'(1/3)");
      // m2 = (P3 - P1)/2 = (3/2, 1/2, 0); 3 m2 = (9/2, 3/2, 0), from the left (end of segment 1)
      expectVecClose(joinLimits(uniform, 'derivative', 2).left, [4.5, 1.5, 0], 1e-12, "P'(2/3-)");
      // midpoint of segment 1: x = (0 + 9 + 18 - 4)/16 = 23/16, y = (0 + 0 + 9 - 1)/16 = 1/2
      expectVecClose(uniform.point(0.5), [23 / 16, 0.5, 0], 1e-15, 'P(1/2)');
      // P''(v) at v = 0 on segment 1: 2 c2 = 2 (-3P1 + 3P2 - 2m1 - m2)
      //   = 2 (-3 + 6 - 2 - 3/2, 3 - 1 - 1/2, 0) = (-1, 3, 0); times n^2 = 9: (-9, 27, 0)
      expectVecClose(joinLimits(uniform, 'secondDerivative', 1).right, [-9, 27, 0], 1e-12, "P''(1/3+)");
    });

    it('open ends reflect a phantom point: the end tangent is the end chord', () => {
      // phantom P_{-1} = 2 P0 - P1, so m0 = (P1 - P_{-1})/2 = P1 - P0 = (1,0,0); 3 m0 = (3,0,0)
      expectVecClose(uniform.derivative(0), [3, 0, 0], 1e-14, "P'(0)");
      // phantom P4 = 2 P3 - P2, m3 = P3 - P2 = (2,0,0); 3 m3 = (6,0,0)
      expectVecClose(uniform.derivative(1), [6, 0, 0], 1e-14, "P'(1)");
    });

    it('centripetal and chordal: tangents of the non-uniform (Barry-Goldman) Catmull-Rom', () => {
      // P0 = (0,0,0), P1 = (1,0,0), P2 = (1,4,0): |P0P1| = 1, |P1P2| = 4, two segments
      const bend: Point3[] = [[0, 0, 0], [1, 0, 0], [1, 4, 0]];
      // centripetal knot gaps sqrt|chord|: dt0 = 1, dt1 = 2. At P1, for segment 1:
      //   m = ((P1-P0)/dt0 - (P2-P0)/(dt0+dt1) + (P2-P1)/dt1) dt1
      //     = ((1,0,0) - (1,4,0)/3 + (0,2,0)) * 2 = (2/3, 2/3, 0) * 2 = (4/3, 4/3, 0); times n = 2
      const centripetal = createCurve({ kind: 'catmull-rom', points: bend, parameterization: 'centripetal' });
      expectVecClose(joinLimits(centripetal, 'derivative', 1).right, [8 / 3, 8 / 3, 0], 1e-12, "centripetal P'(1/2+)");
      // chordal gaps |chord|: dt0 = 1, dt1 = 4: ((1,0,0) - (1,4,0)/5 + (0,1,0)) * 4 = (4/5, 1/5, 0) * 4
      //   = (16/5, 4/5, 0); times n = 2: (32/5, 8/5, 0)
      const chordal = createCurve({ kind: 'catmull-rom', points: bend, parameterization: 'chordal' });
      expectVecClose(joinLimits(chordal, 'derivative', 1).right, [32 / 5, 8 / 5, 0], 1e-12, "chordal P'(1/2+)");
      // the uniform tangent would be (P2 - P0)/2 * 2 = (1, 4, 0): the three differ
      const uniformBend = createCurve({ kind: 'catmull-rom', points: bend, parameterization: 'uniform' });
      expectVecClose(joinLimits(uniformBend, 'derivative', 1).right, [1, 4, 0], 1e-12, "uniform P'(1/2+)");
    });

    it('defaults to centripetal, like three.js', () => {
      const byDefault = createCurve({ kind: 'catmull-rom', points });
      const centripetal = createCurve({ kind: 'catmull-rom', points, parameterization: 'centripetal' });
      for (const u of grid(30)) expect(maxDifference(byDefault.point(u), centripetal.point(u))).toBe(0);
      expect(worstAgainstThree(byDefault, new CatmullRomCurve3(points.map((p) => new Vector3(...p))), 100)).toBeLessThan(1e-14);
    });

    it('reproduces a straight line at constant speed from equally spaced collinear points', () => {
      // P_i = (1,2,3) + i (2,-1,1/2): every construction gives P(u) = P0 + 3u (2,-1,1/2)
      const line: Point3[] = [0, 1, 2, 3].map((i) => [1 + 2 * i, 2 - i, 3 + 0.5 * i]);
      for (const parameterization of PARAMETERIZATIONS) {
        const curve = createCurve({ kind: 'catmull-rom', points: line, parameterization });
        for (const u of grid(24)) {
          expectVecClose(curve.point(u), [1 + 6 * u, 2 - 3 * u, 3 + 1.5 * u], 1e-14, `${parameterization} P(${u})`);
          expectVecClose(curve.derivative(u), [6, -3, 1.5], 1e-13, `${parameterization} P'(${u})`);
        }
      }
    });

    describe('equals three.js CatmullRomCurve3 of the same type', () => {
      it.each(PARAMETERIZATIONS.flatMap((p) => [[p, false], [p, true]] as const))('%s, closed: %s (seeded)', (parameterization, closed) => {
        // repeated points included: both sides share the guard for knot gaps under 1e-4
        fc.assert(fc.property(pointSet({ minLength: closed ? 3 : 2, maxLength: 9 }), (ps) => {
          const curve = createCurve({ kind: 'catmull-rom', points: ps, parameterization, closed });
          const worst = worstAgainstThree(curve, threeCurve(ps, parameterization, closed), 64);
          // same coefficients; three.js evaluates c0 + c1 v + c2 v^2 + c3 v^3 and we use Horner,
          // so only rounding differs: 1e-12 relative to the size of the points
          expect(worst).toBeLessThanOrEqual(1e-12 * scaleOf(ps));
        }), seeded());
      });

      it('on a hand-picked path with a repeated point, open and closed', () => {
        const path: Point3[] = [[0, 0, 0], [1, 2, 0.5], [1, 2, 0.5], [3, 1, -1], [4, -1, 0], [6, 0, 2], [5, 3, 1]];
        for (const parameterization of PARAMETERIZATIONS) {
          for (const closed of [false, true]) {
            const curve = createCurve({ kind: 'catmull-rom', points: path, parameterization, closed });
            expect(worstAgainstThree(curve, threeCurve(path, parameterization, closed), 500)).toBeLessThan(1e-13);
          }
        }
      });
    });

    it('uniform is C1 at every join, open and closed, with the closed curve C1 across its seam (seeded)', () => {
      fc.assert(fc.property(pointSet({ minLength: 3, maxLength: 8 }), fc.boolean(), (ps, closed) => {
        const curve = createCurve({ kind: 'catmull-rom', points: ps, parameterization: 'uniform', closed });
        const n = curve.segmentCount;
        const S = scaleOf(ps);
        for (let j = 1; j < n; j++) {
          const p = joinLimits(curve, 'point', j), d = joinLimits(curve, 'derivative', j);
          expectVecClose(p.left, p.right, 1e-12 * S, `C0 at ${j}/${n}`);
          // 1e-11 S n: rounding of the extrapolated one-sided limits
          expectVecClose(d.left, d.right, 1e-11 * S * n, `C1 at ${j}/${n}`);
          // and the tangent is n (P_{j+1} - P_{j-1}) / 2
          expectVecClose(d.right, scale(sub(ps[(j + 1) % ps.length]!, ps[j - 1]!), n / 2), 1e-11 * S * n, `tangent at ${j}/${n}`);
        }
        if (closed) {
          expectVecClose(curve.point(1), curve.point(0), 1e-13 * S, 'closed: P(1) = P(0)');
          expectVecClose(curve.derivative(1), curve.derivative(0), 1e-12 * S * n, "closed: P'(1) = P'(0)");
          // across the seam the tangent at P0 is n (P1 - P_{N-1}) / 2
          expectVecClose(curve.derivative(0), scale(sub(ps[1]!, ps[ps.length - 1]!), n / 2), 1e-12 * S * n, "closed: P'(0)");
        }
      }), seeded());
    });

    it('centripetal and chordal are C1 in their knots but only G1 in u: tangents at a join point the same way, scaled by dt_j / dt_{j-1} (seeded)', () => {
      // Each segment is rescaled from its knot interval [t_j, t_{j+1}] to its own [0, 1], so
      // dP/du = n dt_j dP/dt: equal directions, lengths in the ratio of the knot gaps.
      // three.js (whose curve this must equal) does the same.
      fc.assert(fc.property(walk({ minLength: 3, maxLength: 8 }), fc.constantFrom<CatmullRomParameterization>('centripetal', 'chordal'), (ps, parameterization) => {
        const curve = createCurve({ kind: 'catmull-rom', points: ps, parameterization });
        const power = parameterization === 'chordal' ? 1 : 0.5;
        const n = curve.segmentCount;
        const S = scaleOf(ps);
        for (let j = 1; j < n; j++) {
          const { left, right } = joinLimits(curve, 'derivative', j);
          const ratio = norm(sub(ps[j + 1]!, ps[j]!)) ** power / norm(sub(ps[j]!, ps[j - 1]!)) ** power;
          expectVecClose(right, scale(left, ratio), 1e-10 * S * n, `dP/du(${j}/${n}+) = ratio * dP/du(${j}/${n}-)`);
          expect(norm(cross(left, right))).toBeLessThanOrEqual(1e-9 * norm(left) * norm(right) + 1e-12);
        }
      }), seeded());
    });

    it('refuses too few points (2 open, 3 closed) and an unknown parameterization', () => {
      expectInvalidInput(() => createCurve({ kind: 'catmull-rom', points: [[0, 0, 0]] }), 'points');
      expectInvalidInput(() => createCurve({ kind: 'catmull-rom', points: [[0, 0, 0], [1, 0, 0]], closed: true }), 'points');
      expect(createCurve({ kind: 'catmull-rom', points: [[0, 0, 0], [1, 0, 0]] }).segmentCount).toBe(1);
      expect(createCurve({ kind: 'catmull-rom', points: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], closed: true }).segmentCount).toBe(3);
      for (const bad of ['centripedal', 'catmullrom', 'Uniform', '']) {
        expectInvalidInput(() => createCurve({ kind: 'catmull-rom', points, parameterization: bad as CatmullRomParameterization }), 'parameterization');
      }
    });
  });
});
