import type { Curve } from '../curves/curve';
import { forEachPiece, LengthTableBuilder, type LengthTable } from './lengthTable';
import { gaussLegendre } from './gaussLegendre';
import { gaussSegmentLength } from './quadrature';
import { segmentSpeed } from './segmentSpeed';

const MIN_LEVEL = 1;
const MAX_LEVEL = 40;

/**
 * Adaptive Gaussian integration (Guenter and Parent 1990, "Computing the arc length of
 * parametric curves"): an interval's n-point Gauss estimate is compared with the sum of
 * the estimates on its halves; where they agree within the interval's share of the
 * tolerance the halves are kept as table entries, otherwise each half is refined. The
 * leaves double as the table the inverse u(s) searches. Tolerance relative to the length.
 */
export function adaptiveGaussTable(curve: Curve, from: number, to: number, tolerance: number, order: number): LengthTable {
  const speed = segmentSpeed(curve);
  const rule = gaussLegendre(order);
  let estimate = 0;
  forEachPiece(curve.segmentCount, from, to, (segment, va, vb) => {
    estimate += gaussSegmentLength(speed, segment, va, vb, rule);
  });
  const absolute = tolerance * estimate;
  const builder = new LengthTableBuilder();
  const n = curve.segmentCount;
  const width = to - from;
  const refine = (segment: number, va: number, vb: number, whole: number, level: number): void => {
    const vm = (va + vb) / 2;
    const left = gaussSegmentLength(speed, segment, va, vm, rule);
    const right = gaussSegmentLength(speed, segment, vm, vb, rule);
    const share = width > 0 ? (vb - va) / n / width : 1;
    if (level >= MAX_LEVEL || (level >= MIN_LEVEL && Math.abs(left + right - whole) <= absolute * share)) {
      builder.add(segment, va, vm, left);
      builder.add(segment, vm, vb, right);
      return;
    }
    refine(segment, va, vm, left, level + 1);
    refine(segment, vm, vb, right, level + 1);
  };
  forEachPiece(curve.segmentCount, from, to, (segment, va, vb) => {
    refine(segment, va, vb, gaussSegmentLength(speed, segment, va, vb, rule), 0);
  });
  return builder.build('adaptive-gauss', curve.segmentCount, 'quadrature', order);
}
