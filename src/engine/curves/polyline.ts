import { flattenPoints, type Vec3Like } from '../validate';
import { PiecewiseCubicCurve } from './curve';

export interface PolylineSpec {
  kind: 'polyline';
  points: ReadonlyArray<Vec3Like>;
}

/** Straight segments between consecutive points: P_i(v) = P_i + v (P_{i+1} - P_i). */
export function createPolyline(spec: PolylineSpec): PiecewiseCubicCurve {
  const p = flattenPoints(spec.points, 2, 'points');
  const n = p.length / 3 - 1;
  const c = new Float64Array(n * 12);
  for (let i = 0; i < n; i++) {
    for (let d = 0; d < 3; d++) {
      c[i * 12 + d] = p[i * 3 + d]!;
      c[i * 12 + 3 + d] = p[i * 3 + 3 + d]! - p[i * 3 + d]!;
    }
  }
  return new PiecewiseCubicCurve('polyline', true, c);
}
