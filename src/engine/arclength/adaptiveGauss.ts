import type { Curve } from '../curves/curve';
import { refineAdaptively } from './adaptiveRefinement';
import { gaussLegendre } from './gaussLegendre';
import type { LengthTable } from './lengthTable';
import { gaussSegmentLength } from './quadrature';
import { segmentSpeed } from './segmentSpeed';

const MIN_LEVEL = 1;
const MAX_LEVEL = 40;
/** A smooth segment needs tens of Gauss leaves at 1e-12; 2000 leaves room for near-cusps. */
export const GAUSS_LEAVES_PER_SEGMENT = 2_000;

/**
 * Adaptive Gaussian integration (Guenter and Parent 1990, "Computing the arc length of
 * parametric curves"): an interval's n-point Gauss estimate is compared with the sum of
 * the estimates on its halves and refined until they agree (see refineAdaptively). The
 * leaves double as the table the inverse u(s) searches. Tolerance relative to the length.
 */
export function adaptiveGaussTable(curve: Curve, from: number, to: number, tolerance: number, order: number): LengthTable {
  const speed = segmentSpeed(curve);
  const rule = gaussLegendre(order);
  const measure = (segment: number, va: number, vb: number) => gaussSegmentLength(speed, segment, va, vb, rule);
  const builder = refineAdaptively(curve.segmentCount, from, to, measure, { tolerance, minLevel: MIN_LEVEL, maxLevel: MAX_LEVEL, leavesPerSegment: GAUSS_LEAVES_PER_SEGMENT });
  return builder.build('adaptive-gauss', curve.segmentCount, 'quadrature', order);
}
