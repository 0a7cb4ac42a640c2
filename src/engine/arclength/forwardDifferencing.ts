import { hasPolynomialSegments, type Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import { forEachPiece, LengthTableBuilder, type LengthTable } from './lengthTable';

/**
 * Arc length by forward differencing: step each segment's polynomial at equal dv with
 * additions only (the degree + 1 differences f, Df, D2f, ... updated in turn), summing
 * the chords between successive points into a (u, s) table. About `samples` steps in
 * all, shared between segments by their width in u. Chord sums converge as h^2.
 *
 * The starting differences come from the segment's Taylor coefficients at its start,
 * a_k = h^k P^(k)(va) / k!, as D^m f = sum_k m! S(k, m) a_k (S: Stirling numbers of the
 * second kind), not by differencing f at degree + 1 points: that subtraction of nearly
 * equal values leaves D^3 f ~ h^3 with an absolute error ~ 1e-16 |P|, which the additions
 * then grow like steps^2 in the chords (a relative error of 1e-7 at 1e5 steps). Started
 * this way, each difference carries only its own rounding, and the chords stay as accurate
 * as direct evaluation.
 */
export function forwardDifferencingTable(curve: Curve, from: number, to: number, samples: number): LengthTable {
  if (!hasPolynomialSegments(curve)) {
    throw new InvalidInputError('method', `'forward-differencing' needs a polynomial curve; use 'supersampling'`);
  }
  const degree = curve.degree;
  const stride = (degree + 1) * 3;
  const c = curve.coefficients;
  const differences = new Float64Array((degree + 1) * 3);
  const taylor = new Float64Array((degree + 1) * 3);
  const surjections = surjectionTable(degree);
  const builder = new LengthTableBuilder();
  forEachPiece(curve.segmentCount, from, to, (segment, va, vb, share) => {
    const steps = Math.max(1, Math.round(samples * share));
    const h = (vb - va) / steps;
    const o = segment * stride;
    // Taylor coefficients at va (synthetic division), scaled to the step: a_k = b_k h^k
    for (let d = 0; d < 3; d++) {
      for (let k = 0; k <= degree; k++) taylor[k * 3 + d] = c[o + k * 3 + d]!;
      for (let k = 0; k < degree; k++) {
        for (let i = degree - 1; i >= k; i--) taylor[i * 3 + d] = taylor[i * 3 + d]! + va * taylor[(i + 1) * 3 + d]!;
      }
      let power = 1;
      for (let k = 0; k <= degree; k++, power *= h) taylor[k * 3 + d] = taylor[k * 3 + d]! * power;
    }
    // D^m f(va) = sum_{k >= m} m! S(k, m) a_k
    for (let m = 0; m <= degree; m++) {
      for (let d = 0; d < 3; d++) {
        let sum = 0;
        for (let k = m; k <= degree; k++) sum += surjections[k * (degree + 1) + m]! * taylor[k * 3 + d]!;
        differences[m * 3 + d] = sum;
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

/**
 * m! S(k, m) for 0 <= m, k <= degree (row k, column m): the forward differences of j^k at
 * j = 0, by T(k, m) = m (T(k - 1, m) + T(k - 1, m - 1)), T(0, 0) = 1.
 */
function surjectionTable(degree: number): Float64Array {
  const size = degree + 1;
  const t = new Float64Array(size * size);
  t[0] = 1;
  for (let k = 1; k <= degree; k++) {
    for (let m = 1; m <= k; m++) t[k * size + m] = m * (t[(k - 1) * size + m]! + t[(k - 1) * size + m - 1]!);
  }
  return t;
}
