import { hasPolynomialSegments, type Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import { forEachPiece, LengthTableBuilder, type LengthTable } from './lengthTable';

/**
 * Arc length by forward differencing: step each segment's polynomial at equal dv with
 * additions only (the degree + 1 differences f, Df, D2f, ... updated in turn; exact in
 * exact arithmetic, with rounding that grows with the number of steps), summing the
 * chords between successive points into a (u, s) table. About `samples` steps in all,
 * shared between segments by their width in u. Chord sums converge as h^2.
 */
export function forwardDifferencingTable(curve: Curve, from: number, to: number, samples: number): LengthTable {
  if (!hasPolynomialSegments(curve)) {
    throw new InvalidInputError('method', `'forward-differencing' needs a polynomial curve; use 'supersampling'`);
  }
  const degree = curve.degree;
  const stride = (degree + 1) * 3;
  const c = curve.coefficients;
  const differences = new Float64Array((degree + 1) * 3);
  const builder = new LengthTableBuilder();
  forEachPiece(curve.segmentCount, from, to, (segment, va, vb, share) => {
    const steps = Math.max(1, Math.round(samples * share));
    const h = (vb - va) / steps;
    const o = segment * stride;
    // f(va + j h) for j = 0..degree, then the forward-difference table in place
    for (let j = 0; j <= degree; j++) {
      const v = va + j * h;
      for (let d = 0; d < 3; d++) {
        let value = c[o + degree * 3 + d]!;
        for (let k = degree - 1; k >= 0; k--) value = value * v + c[o + k * 3 + d]!;
        differences[j * 3 + d] = value;
      }
    }
    for (let level = 1; level <= degree; level++) {
      for (let j = degree; j >= level; j--) {
        for (let d = 0; d < 3; d++) differences[j * 3 + d] = differences[j * 3 + d]! - differences[(j - 1) * 3 + d]!;
      }
    }
    for (let step = 0; step < steps; step++) {
      const dx = differences[3]!, dy = differences[4]!, dz = differences[5]!;
      builder.add(segment, va + step * h, step === steps - 1 ? vb : va + (step + 1) * h, Math.sqrt(dx * dx + dy * dy + dz * dz));
      for (let j = 0; j < degree; j++) {
        for (let d = 0; d < 3; d++) differences[j * 3 + d] = differences[j * 3 + d]! + differences[(j + 1) * 3 + d]!;
      }
    }
  });
  return builder.build('forward-differencing', curve.segmentCount, 'linear');
}
