/**
 * Smoothing a digitized path by averaging adjacent points (the chapter's "Working with
 * paths: Smoothing data", averaging adjacent points):
 *   P'_i = (P_i + (P_(i-1) + P_(i+1)) / 2) / 2 = 1/4 P_(i-1) + 1/2 P_i + 1/4 P_(i+1),
 * the two end points kept. A Jacobi pass: every new point from the old points.
 */
import type { Vec3Like } from '../validate';
import { checkedFlat, flatPoints, iterationsOf, jacobi, outFor, toPoints } from './smoothing';

export interface SmoothAverageOptions {
  /** Passes, each from the result of the one before (default 1; 0 returns a copy). */
  iterations?: number;
}

/**
 * The chapter's averaging of adjacent points, `iterations` times; the two end points stay.
 * Returns new points and never changes `points`. Needs at least 3 points (field 'points').
 */
export function smoothAverage(points: ReadonlyArray<Vec3Like>, options?: SmoothAverageOptions): Float64Array[] {
  const flat = flatPoints(points, 3);
  const iterations = iterationsOf(options);
  return toPoints(jacobi(flat, flat, iterations, averagePass));
}

/**
 * smoothAverage on flat positions (3 numbers a point, field 'positions'), into `out`
 * (same length; may be `positions` itself; new when left out). For long paths: no
 * per-point arrays.
 */
export function smoothAverageFlat(positions: Float64Array, options?: SmoothAverageOptions, out?: Float64Array): Float64Array {
  checkedFlat(positions, 3);
  const iterations = iterationsOf(options);
  return jacobi(positions, outFor(positions, out), iterations, averagePass);
}

function averagePass(p: Float64Array, q: Float64Array): void {
  const n = p.length;
  q[0] = p[0]!; q[1] = p[1]!; q[2] = p[2]!;
  // the three neighbours of each coordinate carried along in registers: one load a number
  let ax = p[0]!, ay = p[1]!, az = p[2]!, bx = p[3]!, by = p[4]!, bz = p[5]!;
  for (let o = 3; o < n - 3; o += 3) {
    const cx = p[o + 3]!, cy = p[o + 4]!, cz = p[o + 5]!;
    q[o] = 0.25 * (ax + cx) + 0.5 * bx;
    q[o + 1] = 0.25 * (ay + cy) + 0.5 * by;
    q[o + 2] = 0.25 * (az + cz) + 0.5 * bz;
    ax = bx; ay = by; az = bz; bx = cx; by = cy; bz = cz;
  }
  q[n - 3] = p[n - 3]!; q[n - 2] = p[n - 2]!; q[n - 1] = p[n - 1]!;
}
