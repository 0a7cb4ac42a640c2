import type { Curve } from '../curves/curve';
import { forEachPiece, LengthTableBuilder, type LengthTable } from './lengthTable';
import { segmentPoint } from './segmentSpeed';

const scratch = new Float64Array(6);

/**
 * The chapter's supersampling: evaluate the curve at many equally spaced u (about
 * `samples` in all, each point computed directly), sum the linear distances between
 * neighbours, and keep the (u, s) pairs as a table to interpolate; normalized to a total
 * of 1 by the parameterization that reads it. Chord sums converge as h^2.
 */
export function supersamplingTable(curve: Curve, from: number, to: number, samples: number): LengthTable {
  const point = segmentPoint(curve);
  const builder = new LengthTableBuilder();
  forEachPiece(curve.segmentCount, from, to, (segment, va, vb, share) => {
    const steps = Math.max(1, Math.round(samples * share));
    point(segment, va, scratch, 0);
    for (let step = 1; step <= steps; step++) {
      const v = step === steps ? vb : va + ((vb - va) * step) / steps;
      point(segment, v, scratch, 3);
      const dx = scratch[3]! - scratch[0]!, dy = scratch[4]! - scratch[1]!, dz = scratch[5]! - scratch[2]!;
      builder.add(segment, va + ((vb - va) * (step - 1)) / steps, v, Math.sqrt(dx * dx + dy * dy + dz * dz));
      scratch.copyWithin(0, 3, 6);
    }
  });
  return builder.build('supersampling', curve.segmentCount, 'linear');
}
