import { flattenPoints, perPoint, type Vec3Like } from '../validate';
import { PiecewiseCubicCurve, writeHermiteSegment } from './curve';
import { segmentNeighbourhood, segmentsThrough } from './neighbourhood';

export interface KochanekBartelsSpec {
  kind: 'kochanek-bartels';
  points: ReadonlyArray<Vec3Like>;
  /** One number for all keys or one per key; 0 everywhere gives Catmull-Rom. */
  tension?: number | ReadonlyArray<number>;
  continuity?: number | ReadonlyArray<number>;
  bias?: number | ReadonlyArray<number>;
  closed?: boolean;
}

const scratchNeighbours = new Float64Array(12);
const scratchTangents = new Float64Array(6);

/**
 * Kochanek-Bartels (tension, continuity, bias) spline, Kochanek & Bartels 1984, eq. 8-9:
 * at key i, with incoming chord A = P_i - P_{i-1} and outgoing chord B = P_{i+1} - P_i,
 *   outgoing tangent  TS_i = (1-t)(1+c)(1+b)/2 A + (1-t)(1-c)(1-b)/2 B
 *   incoming tangent  TD_i = (1-t)(1-c)(1+b)/2 A + (1-t)(1+c)(1-b)/2 B
 * and segment i is the Hermite cubic from P_i (TS_i) to P_{i+1} (TD_{i+1}). Open ends use
 * the reflected phantom points of Catmull-Rom. The paper's adjustment for unequal time
 * between keys is left out: keys are equally spaced in u here.
 */
export function createKochanekBartels(spec: KochanekBartelsSpec): PiecewiseCubicCurve {
  const closed = spec.closed ?? false;
  const p = flattenPoints(spec.points, closed ? 3 : 2, 'points');
  const count = p.length / 3;
  const tension = perPoint(spec.tension, count, 0, 'tension');
  const continuity = perPoint(spec.continuity, count, 0, 'continuity');
  const bias = perPoint(spec.bias, count, 0, 'bias');
  const n = segmentsThrough(count, closed);
  const c = new Float64Array(n * 12);
  const q = scratchNeighbours;
  const m = scratchTangents;
  for (let i = 0; i < n; i++) {
    segmentNeighbourhood(p, closed, i, q);
    const k0 = i, k1 = (i + 1) % count;
    const t0 = tension[k0]!, c0 = continuity[k0]!, b0 = bias[k0]!;
    const t1 = tension[k1]!, c1 = continuity[k1]!, b1 = bias[k1]!;
    const outA = ((1 - t0) * (1 + c0) * (1 + b0)) / 2, outB = ((1 - t0) * (1 - c0) * (1 - b0)) / 2;
    const inA = ((1 - t1) * (1 - c1) * (1 + b1)) / 2, inB = ((1 - t1) * (1 + c1) * (1 - b1)) / 2;
    for (let d = 0; d < 3; d++) {
      const x0 = q[d]!, x1 = q[3 + d]!, x2 = q[6 + d]!, x3 = q[9 + d]!;
      m[d] = outA * (x1 - x0) + outB * (x2 - x1);
      m[3 + d] = inA * (x2 - x1) + inB * (x3 - x2);
    }
    writeHermiteSegment(c, i, q, 3, q, 6, m, 0, m, 3);
  }
  return new PiecewiseCubicCurve('kochanek-bartels', true, c);
}
