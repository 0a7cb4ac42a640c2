import type { Curve } from '../curves/curve';
import { forEachPiece, LengthTableBuilder, type LengthTable } from './lengthTable';
import { gaussLegendre } from './gaussLegendre';
import { gaussSegmentLength } from './quadrature';
import { segmentSpeed } from './segmentSpeed';

/**
 * Gaussian quadrature with tables: on each segment, integral |dP/dv| dv by the n-point
 * Gauss-Legendre rule, exact for polynomials of degree 2n - 1; |P'| = sqrt(quartic) is
 * not a polynomial, so the error falls fast with n on smooth segments and slowly where
 * the speed nearly vanishes (a near-cusp).
 */
export function gaussTable(curve: Curve, from: number, to: number, order: number): LengthTable {
  const speed = segmentSpeed(curve);
  const rule = gaussLegendre(order);
  const builder = new LengthTableBuilder();
  forEachPiece(curve.segmentCount, from, to, (segment, va, vb) => {
    builder.add(segment, va, vb, gaussSegmentLength(speed, segment, va, vb, rule));
  });
  return builder.build('gauss', curve.segmentCount, 'quadrature', order);
}
