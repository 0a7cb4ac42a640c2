import { InvalidInputError } from '../errors';
import { flattenPoints, type Vec3Like } from '../validate';
import { PiecewiseCubicCurve } from './curve';

export interface BezierSpec {
  kind: 'bezier';
  /** 3n + 1 control points: segment i uses points 3i .. 3i + 3. */
  points: ReadonlyArray<Vec3Like>;
}

/**
 * Piecewise cubic Bezier. In Bernstein form P(v) = (1-v)^3 B0 + 3v(1-v)^2 B1 + 3v^2(1-v) B2
 * + v^3 B3; expanded to monomials: c0 = B0, c1 = 3(B1 - B0), c2 = 3(B0 - 2B1 + B2),
 * c3 = -B0 + 3B1 - 3B2 + B3. The interior control points play the role of the Hermite
 * tangents: P'(0) = 3(B1 - B0), P'(1) = 3(B3 - B2).
 */
export function createBezier(spec: BezierSpec): PiecewiseCubicCurve {
  const p = flattenPoints(spec.points, 4, 'points');
  const count = p.length / 3;
  if ((count - 1) % 3 !== 0) {
    throw new InvalidInputError('points', `a piecewise cubic Bezier needs 3n + 1 control points (4, 7, 10, ...), got ${count}`, 'point-count', { rule: '3n+1', got: count });
  }
  const n = (count - 1) / 3;
  const c = new Float64Array(n * 12);
  for (let i = 0; i < n; i++) {
    const o = i * 9;
    for (let d = 0; d < 3; d++) {
      const b0 = p[o + d]!, b1 = p[o + 3 + d]!, b2 = p[o + 6 + d]!, b3 = p[o + 9 + d]!;
      c[i * 12 + d] = b0;
      c[i * 12 + 3 + d] = 3 * (b1 - b0);
      c[i * 12 + 6 + d] = 3 * (b0 - 2 * b1 + b2);
      c[i * 12 + 9 + d] = -b0 + 3 * b1 - 3 * b2 + b3;
    }
  }
  return new PiecewiseCubicCurve('bezier', false, c);
}
