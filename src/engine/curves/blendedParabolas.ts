import { InvalidInputError } from '../errors';
import { flattenPoints, type Vec3Like } from '../validate';
import { PiecewiseCubicCurve } from './curve';

export interface BlendedParabolasSpec {
  kind: 'blended-parabolas';
  points: ReadonlyArray<Vec3Like>;
  /** Knots at equal steps (uniform) or at the cumulative chord length (chordal). */
  parameterization?: 'uniform' | 'chordal';
}

/**
 * Blended parabolas (Overhauser; Rogers & Adams): between P_i and P_{i+1} the parabola
 * q1 through P_{i-1}, P_i, P_{i+1} and the parabola q2 through P_i, P_{i+1}, P_{i+2} are
 * blended linearly in the knot parameter, C(t) = ((t_{i+1} - t) q1 + (t - t_i) q2) / h.
 * In the segment's local v = (t - t_i) / h, with q1 = P_i + (P_{i+1} - P_i) v + a v(v - 1)
 * and q2 = P_i + (P_{i+1} - P_i) v + b v(v - 1), the blend is the cubic
 *   C(v) = P_i + (P_{i+1} - P_i - a) v + (2a - b) v^2 + (b - a) v^3.
 * The two end segments have only one parabola and use it alone.
 */
export function createBlendedParabolas(spec: BlendedParabolasSpec): PiecewiseCubicCurve {
  const p = flattenPoints(spec.points, 3, 'points');
  const count = p.length / 3;
  const parameterization = spec.parameterization ?? 'uniform';
  if (parameterization !== 'uniform' && parameterization !== 'chordal') {
    throw new InvalidInputError('parameterization', `blended parabolas take 'uniform' or 'chordal', got ${String(parameterization)}`);
  }
  const knots = knotsFor(p, parameterization);
  const n = count - 1;
  const c = new Float64Array(n * 12);
  for (let i = 0; i < n; i++) {
    const h = knots[i + 1]! - knots[i]!;
    const before = i > 0 ? i - 1 : -1;
    const after = i + 2 < count ? i + 2 : -1;
    const vBefore = before >= 0 ? (knots[before]! - knots[i]!) / h : 0;
    const vAfter = after >= 0 ? (knots[after]! - knots[i]!) / h : 0;
    for (let d = 0; d < 3; d++) {
      const pi = p[i * 3 + d]!, pj = p[i * 3 + 3 + d]!;
      const a = before >= 0 ? parabolaCurvature(pi, pj, p[before * 3 + d]!, vBefore) : NaN;
      const b = after >= 0 ? parabolaCurvature(pi, pj, p[after * 3 + d]!, vAfter) : NaN;
      const o = i * 12 + d;
      c[o] = pi;
      if (before < 0 || after < 0) {
        // end segment: the one parabola, P_i + (P_{i+1} - P_i - k) v + k v^2
        const k = before < 0 ? b : a;
        c[o + 3] = pj - pi - k;
        c[o + 6] = k;
        c[o + 9] = 0;
      } else {
        c[o + 3] = pj - pi - a;
        c[o + 6] = 2 * a - b;
        c[o + 9] = b - a;
      }
    }
  }
  return new PiecewiseCubicCurve('blended-parabolas', true, c);
}

/**
 * The coefficient k of v(v - 1) in the parabola through (0, x0), (1, x1), (w, xw):
 * the second divided difference f[0, 1, w] = (f[1, w] - f[0, 1]) / w.
 */
function parabolaCurvature(x0: number, x1: number, xw: number, w: number): number {
  return ((xw - x1) / (w - 1) - (x1 - x0)) / w;
}

function knotsFor(p: Float64Array, parameterization: 'uniform' | 'chordal'): Float64Array {
  const count = p.length / 3;
  const knots = new Float64Array(count);
  for (let i = 1; i < count; i++) {
    if (parameterization === 'uniform') {
      knots[i] = i;
      continue;
    }
    const dx = p[i * 3]! - p[i * 3 - 3]!, dy = p[i * 3 + 1]! - p[i * 3 - 2]!, dz = p[i * 3 + 2]! - p[i * 3 - 1]!;
    const chord = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (chord === 0) {
      throw new InvalidInputError(`points[${i}]`, `coincides with points[${i - 1}]; chordal knots need distinct consecutive points`, 'coincident-points', { index: i, previous: i - 1 });
    }
    knots[i] = knots[i - 1]! + chord;
  }
  return knots;
}
