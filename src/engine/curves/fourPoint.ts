import { InvalidInputError } from '../errors';
import { flattenPoints, type Vec3Like } from '../validate';
import { PiecewiseCubicCurve } from './curve';

export interface FourPointSpec {
  kind: 'four-point';
  /** 3n + 1 points: segment i is the cubic through points 3i .. 3i + 3. */
  points: ReadonlyArray<Vec3Like>;
}

/**
 * The 4-point form: each cubic passes through its four points at v = 0, 1/3, 2/3, 1
 * (Lagrange on equal spacing). From the Lagrange basis on those nodes:
 * c0 = P0, c1 = -11/2 P0 + 9 P1 - 9/2 P2 + P3, c2 = 9 P0 - 45/2 P1 + 18 P2 - 9/2 P3,
 * c3 = -9/2 P0 + 27/2 P1 - 27/2 P2 + 9/2 P3. Neighbouring cubics share an end point
 * (C0) but not a tangent.
 */
export function createFourPoint(spec: FourPointSpec): PiecewiseCubicCurve {
  const p = flattenPoints(spec.points, 4, 'points');
  const count = p.length / 3;
  if ((count - 1) % 3 !== 0) {
    throw new InvalidInputError('points', `the 4-point form needs 3n + 1 points (4, 7, 10, ...), got ${count}`, 'point-count', { rule: '3n+1', got: count });
  }
  const n = (count - 1) / 3;
  const c = new Float64Array(n * 12);
  for (let i = 0; i < n; i++) {
    const o = i * 9;
    for (let d = 0; d < 3; d++) {
      const p0 = p[o + d]!, p1 = p[o + 3 + d]!, p2 = p[o + 6 + d]!, p3 = p[o + 9 + d]!;
      c[i * 12 + d] = p0;
      c[i * 12 + 3 + d] = -5.5 * p0 + 9 * p1 - 4.5 * p2 + p3;
      c[i * 12 + 6 + d] = 9 * p0 - 22.5 * p1 + 18 * p2 - 4.5 * p3;
      c[i * 12 + 9 + d] = -4.5 * p0 + 13.5 * p1 - 13.5 * p2 + 4.5 * p3;
    }
  }
  return new PiecewiseCubicCurve('four-point', true, c);
}
