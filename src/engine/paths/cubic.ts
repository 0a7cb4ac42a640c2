/**
 * Cubic smoothing of a digitized path (the chapter's "Smoothing data": a cubic through the
 * four surrounding points gives an estimate of P_i, averaged with P_i itself):
 *   E_i = (P_(i-1) + P_(i+1)) / 2 + (P_(i-1) - P_(i-2)) / 6 + (P_(i+1) - P_(i+2)) / 6,
 *   P'_i = (P_i + E_i) / 2,   2 <= i <= N-3.
 * E_i is the value at i of the cubic through P_(i-2), P_(i-1), P_(i+1), P_(i+2) (Lagrange on
 * the offsets -2, -1, 1, 2: weights -1/6, 2/3, 2/3, -1/6), so cubic data stays as it is.
 * At the ends the chapter fits a parabola through three points instead:
 *   E_1 = P_2 + (P_0 - P_3) / 3 (through P_0, P_2, P_3),  E_0 = P_3 + 3 (P_1 - P_2) (through P_1, P_2, P_3),
 * mirrored at the far end and averaged with their points the same way ('parabolic'); or the two
 * points at each end stay ('fixed'). Jacobi passes: every new point from the old points.
 */
import { InvalidInputError } from '../errors';
import type { Vec3Like } from '../validate';
import { checkedFlat, flatPoints, iterationsOf, jacobi, outFor, toPoints } from './smoothing';

export type CubicEnds = 'parabolic' | 'fixed';

export interface SmoothCubicOptions {
  /** Passes, each from the result of the one before (default 1; 0 returns a copy). */
  iterations?: number;
  /** 'parabolic' (default): the chapter's parabolic end estimates; 'fixed': two points at each end stay. */
  ends?: CubicEnds;
}

function endsOf(options: SmoothCubicOptions | undefined): CubicEnds {
  const ends = options?.ends ?? 'parabolic';
  if (ends !== 'parabolic' && ends !== 'fixed') {
    throw new InvalidInputError('ends', `must be 'parabolic' or 'fixed', got ${String(ends)}`);
  }
  return ends;
}

/**
 * The chapter's cubic smoothing, `iterations` times. Returns new points and never changes
 * `points`. Needs at least 5 points (field 'points').
 */
export function smoothCubic(points: ReadonlyArray<Vec3Like>, options?: SmoothCubicOptions): Float64Array[] {
  const flat = flatPoints(points, 5);
  const iterations = iterationsOf(options);
  const pass = endsOf(options) === 'parabolic' ? cubicPassParabolic : cubicPassFixed;
  return toPoints(jacobi(flat, flat, iterations, pass));
}

/** smoothCubic on flat positions (3 numbers a point, field 'positions'), into `out` (same length; may be `positions`; new when left out). */
export function smoothCubicFlat(positions: Float64Array, options?: SmoothCubicOptions, out?: Float64Array): Float64Array {
  checkedFlat(positions, 5);
  const iterations = iterationsOf(options);
  const pass = endsOf(options) === 'parabolic' ? cubicPassParabolic : cubicPassFixed;
  return jacobi(positions, outFor(positions, out), iterations, pass);
}

const SIXTH = 1 / 6;

/** The interior points, 2 <= i <= N-3; per coordinate d, with the five neighbours a..e = P_(i-2)..P_(i+2). */
function interior(p: Float64Array, q: Float64Array): void {
  const n = p.length;
  for (let d = 0; d < 3; d++) {
    let a = p[d]!, b = p[3 + d]!, c = p[6 + d]!, e1 = p[9 + d]!;
    for (let o = 6 + d; o < n - 6; o += 3) {
      const e2 = p[o + 6]!;
      // E = (b + e1)/2 + (b - a)/6 + (e1 - e2)/6; P' = (c + E)/2
      const estimate = 0.5 * (b + e1) + SIXTH * (b - a + e1 - e2);
      q[o] = 0.5 * (c + estimate);
      a = b; b = c; c = e1; e1 = e2;
    }
  }
}

function cubicPassFixed(p: Float64Array, q: Float64Array): void {
  const n = p.length;
  interior(p, q);
  for (let k = 0; k < 6; k++) {
    q[k] = p[k]!;
    q[n - 6 + k] = p[n - 6 + k]!;
  }
}

function cubicPassParabolic(p: Float64Array, q: Float64Array): void {
  const n = p.length;
  interior(p, q);
  for (let d = 0; d < 3; d++) {
    // the start: E_1 = P_2 + (P_0 - P_3)/3, E_0 = P_3 + 3 (P_1 - P_2)
    const p0 = p[d]!, p1 = p[3 + d]!, p2 = p[6 + d]!, p3 = p[9 + d]!;
    q[3 + d] = 0.5 * (p1 + p2 + (p0 - p3) / 3);
    q[d] = 0.5 * (p0 + p3 + 3 * (p1 - p2));
    // the end, mirrored: E_(N-2) = P_(N-3) + (P_(N-1) - P_(N-4))/3, E_(N-1) = P_(N-4) + 3 (P_(N-2) - P_(N-3))
    const z0 = p[n - 3 + d]!, z1 = p[n - 6 + d]!, z2 = p[n - 9 + d]!, z3 = p[n - 12 + d]!;
    q[n - 6 + d] = 0.5 * (z1 + z2 + (z0 - z3) / 3);
    q[n - 3 + d] = 0.5 * (z0 + z3 + 3 * (z1 - z2));
  }
}
