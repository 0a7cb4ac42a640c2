import type { Curve } from '../curves/curve';
import { refineAdaptively } from './adaptiveRefinement';
import type { LengthTable } from './lengthTable';
import { segmentPoint } from './segmentSpeed';

/** Levels of halving every segment gets before the test starts (the chapter: "subdivide to a predefined level, then start testing"). */
export const ADAPTIVE_MIN_LEVEL = 3;
const MAX_LEVEL = 48;
/** Chords need many leaves (h^2): 1e-8 takes ~1e4 on a tight loop; the budget leaves room for 1e-10. */
export const CHORD_LEAVES_PER_SEGMENT = 50_000;
const a = new Float64Array(3), b = new Float64Array(3);

/**
 * Adaptive subdivision with chords: an interval's chord is compared with the two chords
 * of its halves and refined until they agree (see refineAdaptively). Chords converge as
 * h^2, so tight tolerances cost many leaves: the default for this method is 1e-8.
 */
export function adaptiveSubdivisionTable(curve: Curve, from: number, to: number, tolerance: number): LengthTable {
  const point = segmentPoint(curve);
  const chord = (segment: number, va: number, vb: number): number => {
    point(segment, va, a, 0);
    point(segment, vb, b, 0);
    return Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!);
  };
  const builder = refineAdaptively(curve.segmentCount, from, to, chord, { tolerance, minLevel: ADAPTIVE_MIN_LEVEL, maxLevel: MAX_LEVEL, leavesPerSegment: CHORD_LEAVES_PER_SEGMENT });
  return builder.build('adaptive', curve.segmentCount, 'linear');
}
