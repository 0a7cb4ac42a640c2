import { InvalidInputError } from '../errors';
import { flattenPoints, type Vec3Like } from '../validate';
import { PiecewiseCubicCurve, writeHermiteSegment } from './curve';

export interface HermiteSpec {
  kind: 'hermite';
  points: ReadonlyArray<Vec3Like>;
  /** One tangent per point, dP/dv with respect to each segment's own v in [0, 1]. */
  tangents: ReadonlyArray<Vec3Like>;
}

/**
 * Piecewise cubic Hermite: each segment matches the positions and tangents at its two
 * ends, so the curve is C1 wherever neighbouring segments share a tangent (always, here).
 */
export function createHermite(spec: HermiteSpec): PiecewiseCubicCurve {
  const p = flattenPoints(spec.points, 2, 'points');
  const count = p.length / 3;
  if (!spec.tangents || spec.tangents.length !== count) {
    throw new InvalidInputError('tangents', `needs one tangent per point (${count}), got ${spec.tangents?.length ?? 0}`);
  }
  const m = flattenPoints(spec.tangents, count, 'tangents');
  const n = count - 1;
  const c = new Float64Array(n * 12);
  for (let i = 0; i < n; i++) writeHermiteSegment(c, i, p, i * 3, p, i * 3 + 3, m, i * 3, m, i * 3 + 3);
  return new PiecewiseCubicCurve('hermite', true, c);
}
