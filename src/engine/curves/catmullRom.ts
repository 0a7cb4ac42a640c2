import { InvalidInputError } from '../errors';
import { flattenPoints, type Vec3Like } from '../validate';
import { PiecewiseCubicCurve, writeHermiteSegment } from './curve';
import { segmentNeighbourhood, segmentsThrough } from './neighbourhood';

export type CatmullRomParameterization = 'uniform' | 'centripetal' | 'chordal';

export interface CatmullRomSpec {
  kind: 'catmull-rom';
  points: ReadonlyArray<Vec3Like>;
  /** Knot spacing: uniform, |chord|^0.5 (centripetal, Yuksel et al. 2011) or |chord| (chordal). */
  parameterization?: CatmullRomParameterization;
  closed?: boolean;
}

const scratchNeighbours = new Float64Array(12);
const scratchTangents = new Float64Array(6);

/**
 * Catmull-Rom spline through every point. Uniform: C1 at the joins, the tangent at P_i is
 * (P_{i+1} - P_{i-1}) / 2. Centripetal and chordal: the tangent of the non-uniform
 * Catmull-Rom (Barry-Goldman) with knot gaps dt = |chord|^alpha,
 *   m_1 = (P1 - P0)/dt0 - (P2 - P0)/(dt0 + dt1) + (P2 - P1)/dt1,
 * rescaled by dt1 to the segment's own [0, 1]. This is the construction of three.js's
 * CatmullRomCurve3, including its guard for repeated points (a gap under 1e-4 borrows its
 * neighbour's), so the two agree at every u. Centripetal and chordal curves are C1 in their
 * knot parameter; since each segment gets 1/n of u whatever its knot gap, in u they are G1:
 * at a join the tangent keeps its direction and its length scales by dt_i / dt_{i-1}.
 */
export function createCatmullRom(spec: CatmullRomSpec): PiecewiseCubicCurve {
  const closed = spec.closed ?? false;
  const p = flattenPoints(spec.points, closed ? 3 : 2, 'points');
  const parameterization = spec.parameterization ?? 'centripetal';
  if (parameterization !== 'uniform' && parameterization !== 'centripetal' && parameterization !== 'chordal') {
    throw new InvalidInputError('parameterization', `must be 'uniform', 'centripetal' or 'chordal', got ${String(parameterization)}`);
  }
  const n = segmentsThrough(p.length / 3, closed);
  const c = new Float64Array(n * 12);
  const q = scratchNeighbours;
  const m = scratchTangents;
  for (let i = 0; i < n; i++) {
    segmentNeighbourhood(p, closed, i, q);
    if (parameterization === 'uniform') {
      for (let d = 0; d < 3; d++) {
        m[d] = 0.5 * (q[6 + d]! - q[d]!);
        m[3 + d] = 0.5 * (q[9 + d]! - q[3 + d]!);
      }
    } else {
      const power = parameterization === 'chordal' ? 0.5 : 0.25;
      let dt0 = Math.pow(squaredDistance(q, 0, 3), power);
      let dt1 = Math.pow(squaredDistance(q, 3, 6), power);
      let dt2 = Math.pow(squaredDistance(q, 6, 9), power);
      if (dt1 < 1e-4) dt1 = 1;
      if (dt0 < 1e-4) dt0 = dt1;
      if (dt2 < 1e-4) dt2 = dt1;
      for (let d = 0; d < 3; d++) {
        const x0 = q[d]!, x1 = q[3 + d]!, x2 = q[6 + d]!, x3 = q[9 + d]!;
        m[d] = ((x1 - x0) / dt0 - (x2 - x0) / (dt0 + dt1) + (x2 - x1) / dt1) * dt1;
        m[3 + d] = ((x2 - x1) / dt1 - (x3 - x1) / (dt1 + dt2) + (x3 - x2) / dt2) * dt1;
      }
    }
    writeHermiteSegment(c, i, q, 3, q, 6, m, 0, m, 3);
  }
  return new PiecewiseCubicCurve('catmull-rom', true, c);
}

function squaredDistance(q: Float64Array, a: number, b: number): number {
  const dx = q[b]! - q[a]!, dy = q[b + 1]! - q[a + 1]!, dz = q[b + 2]! - q[a + 2]!;
  return dx * dx + dy * dy + dz * dz;
}
