import { flattenPoints, type Vec3Like } from '../validate';
import { PiecewiseCubicCurve } from './curve';

export interface BSplineSpec {
  kind: 'b-spline';
  /** N >= 4 control points; the curve has N - 3 segments and passes near, not through, them. */
  points: ReadonlyArray<Vec3Like>;
}

/**
 * Uniform cubic B-spline: segment i blends points i .. i + 3 with the basis
 * (1/6) [-1 3 -3 1; 3 -6 3 0; -3 0 3 0; 1 4 1 0]. C2 everywhere; approximating.
 */
export function createBSpline(spec: BSplineSpec): PiecewiseCubicCurve {
  const p = flattenPoints(spec.points, 4, 'points');
  const n = p.length / 3 - 3;
  const c = new Float64Array(n * 12);
  for (let i = 0; i < n; i++) {
    const o = i * 3;
    for (let d = 0; d < 3; d++) {
      const p0 = p[o + d]!, p1 = p[o + 3 + d]!, p2 = p[o + 6 + d]!, p3 = p[o + 9 + d]!;
      c[i * 12 + d] = (p0 + 4 * p1 + p2) / 6;
      c[i * 12 + 3 + d] = (p2 - p0) / 2;
      c[i * 12 + 6 + d] = (p0 - 2 * p1 + p2) / 2;
      c[i * 12 + 9 + d] = (-p0 + 3 * p1 - 3 * p2 + p3) / 6;
    }
  }
  return new PiecewiseCubicCurve('b-spline', false, c);
}
