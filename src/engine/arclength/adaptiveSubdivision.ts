import type { Curve } from '../curves/curve';
import { forEachPiece, LengthTableBuilder, type LengthTable } from './lengthTable';
import { segmentPoint } from './segmentSpeed';

/** Levels of halving every segment gets before the test starts (the chapter: "subdivide to a predefined level, then start testing"). */
export const ADAPTIVE_MIN_LEVEL = 3;
const MAX_LEVEL = 48;
const a = new Float64Array(3), m = new Float64Array(3), b = new Float64Array(3);

/**
 * Adaptive subdivision with chords: an interval's chord is compared with the two chords
 * of its halves; where they agree within its share of the tolerance the halves are kept,
 * otherwise each half is tested again. Testing starts only after ADAPTIVE_MIN_LEVEL
 * halvings, since a chord can agree with its halves by accident (an S-bend whose midpoint
 * lies on the chord). The tolerance is relative to the total length.
 */
export function adaptiveSubdivisionTable(curve: Curve, from: number, to: number, tolerance: number): LengthTable {
  const point = segmentPoint(curve);
  const chord = (segment: number, va: number, vb: number): number => {
    point(segment, va, a, 0);
    point(segment, vb, b, 0);
    return Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!);
  };
  const pieces = 1 << ADAPTIVE_MIN_LEVEL;
  let estimate = 0;
  forEachPiece(curve.segmentCount, from, to, (segment, va, vb) => {
    for (let k = 0; k < pieces; k++) estimate += chord(segment, va + ((vb - va) * k) / pieces, va + ((vb - va) * (k + 1)) / pieces);
  });
  const absolute = tolerance * estimate;
  const builder = new LengthTableBuilder();
  const n = curve.segmentCount;
  const width = to - from;
  const refine = (segment: number, va: number, vb: number, whole: number, level: number): void => {
    const vm = (va + vb) / 2;
    point(segment, va, a, 0);
    point(segment, vm, m, 0);
    point(segment, vb, b, 0);
    const left = Math.hypot(m[0]! - a[0]!, m[1]! - a[1]!, m[2]! - a[2]!);
    const right = Math.hypot(b[0]! - m[0]!, b[1]! - m[1]!, b[2]! - m[2]!);
    const share = width > 0 ? (vb - va) / n / width : 1;
    if (level >= MAX_LEVEL || (level >= ADAPTIVE_MIN_LEVEL && Math.abs(left + right - whole) <= absolute * share)) {
      builder.add(segment, va, vm, left);
      builder.add(segment, vm, vb, right);
      return;
    }
    refine(segment, va, vm, left, level + 1);
    refine(segment, vm, vb, right, level + 1);
  };
  forEachPiece(curve.segmentCount, from, to, (segment, va, vb) => refine(segment, va, vb, chord(segment, va, vb), 0));
  return builder.build('adaptive', curve.segmentCount, 'linear');
}
