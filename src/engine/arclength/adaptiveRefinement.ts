import { InvalidInputError } from '../errors';
import { forEachPiece, LengthTableBuilder } from './lengthTable';

/** A length estimate for [va, vb] of one segment: a chord, or a Gauss-Legendre sum. */
export type IntervalMeasure = (segment: number, va: number, vb: number) => number;

export interface RefinementOptions {
  /** Relative to the whole length. */
  tolerance: number;
  /** Halvings every segment gets before the test starts. */
  minLevel: number;
  /** Halvings after which an interval is kept whatever the test says (rounding territory). */
  maxLevel: number;
  /** Leaves a segment may have in all (see leafBudget). */
  leavesPerSegment: number;
}

/**
 * Leaves at most in one table: `leavesPerSegment` a segment, and at least ten segments'
 * worth. A curve whose evaluation is noisier than the tolerance (a Lagrange polynomial
 * through many keys) would otherwise fail the test at random and halve down to maxLevel
 * everywhere: 2^40 intervals. Past the budget intervals are kept as they are.
 */
export function leafBudget(segmentCount: number, leavesPerSegment: number): number {
  return leavesPerSegment * Math.max(10, segmentCount);
}

/**
 * The adaptive scheme both adaptive methods share (the chapter's "compare successive
 * approximations and see if they agree within some tolerance"): an interval's estimate is
 * compared with the sum of its halves' estimates; where they agree within the interval's
 * share of the tolerance the halves become table leaves, otherwise each half is refined.
 * Testing starts only after `minLevel` halvings, since an interval can agree with its
 * halves by accident (an S-bend whose midpoint lies on the chord). The tolerance is made
 * absolute with a first estimate of the length at that minimum level.
 */
export function refineAdaptively(
  segmentCount: number, from: number, to: number, measure: IntervalMeasure, options: RefinementOptions,
): LengthTableBuilder {
  const { minLevel, maxLevel } = options;
  const pieces = 1 << minLevel;
  let estimate = 0;
  forEachPiece(segmentCount, from, to, (segment, va, vb) => {
    for (let k = 0; k < pieces; k++) estimate += measure(segment, va + ((vb - va) * k) / pieces, va + ((vb - va) * (k + 1)) / pieces);
  });
  if (!Number.isFinite(estimate)) {
    throw new InvalidInputError('curve', 'is too large to measure: its length overflows a double');
  }
  const absolute = options.tolerance * estimate;
  const builder = new LengthTableBuilder();
  const budget = leafBudget(segmentCount, options.leavesPerSegment);
  const width = to - from;
  const refine = (segment: number, va: number, vb: number, whole: number, level: number): void => {
    const vm = (va + vb) / 2;
    const left = measure(segment, va, vm);
    const right = measure(segment, vm, vb);
    const share = width > 0 ? (vb - va) / segmentCount / width : 1;
    const difference = Math.abs(left + right - whole);
    // below 64 ulps of the halves the difference is rounding, not error
    const agreed = difference <= absolute * share || difference <= 64 * Number.EPSILON * (Math.abs(left) + Math.abs(right));
    if (level >= maxLevel || builder.count >= budget || (level >= minLevel && agreed)) {
      builder.add(segment, va, vm, left);
      builder.add(segment, vm, vb, right);
      return;
    }
    refine(segment, va, vm, left, level + 1);
    refine(segment, vm, vb, right, level + 1);
  };
  forEachPiece(segmentCount, from, to, (segment, va, vb) => refine(segment, va, vb, measure(segment, va, vb), 0));
  return builder;
}
