/**
 * What the path smoothers share: the points in and out (a list of [x, y, z] for the
 * contract's functions, flat Float64Arrays of 3 numbers a point for the flat ones), the
 * iteration count, and the ping-pong of Jacobi passes (every new point from the old points).
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints, requireOut } from '../mesh';
import { flattenPoints, requireInteger, type Vec3Like } from '../validate';

/** The most passes a smoother takes in one call (a guard against a typo of 1e9, not a limit of the method). */
export const MAX_ITERATIONS = 100_000;

/** The iteration count of `options`, default 1; refused (field 'iterations') unless a whole number in [0, MAX_ITERATIONS]. */
export function iterationsOf(options: { iterations?: number } | undefined): number {
  const iterations = options?.iterations ?? 1;
  return requireInteger(iterations, 0, MAX_ITERATIONS, 'iterations');
}

/** One flat Float64Array (3 numbers a point) of a list of points, at least `minCount` of them (field 'points'). */
export function flatPoints(points: ReadonlyArray<Vec3Like>, minCount: number): Float64Array {
  return flattenPoints(points, minCount, 'points');
}

/** The flat positions checked: finite, 3 numbers a point, at least `minCount` points (field 'positions'). */
export function checkedFlat(positions: Float64Array, minCount: number): number {
  const count = requireFlatPoints(positions, 3, 'positions');
  if (count < minCount) {
    throw new InvalidInputError('positions', `needs at least ${minCount} points, got ${count}`, 'too-few-points', { needed: minCount, got: count });
  }
  return count;
}

/** The flat `out` of a flat smoother: given (same length as the input; may be the input) or new. */
export function outFor(positions: Float64Array, out: Float64Array | undefined): Float64Array {
  return out === undefined ? new Float64Array(positions.length) : requireOut(out, positions.length);
}

/**
 * A list of 3-number points of flat positions (the contract's return shape): views of 3 into
 * `flat`, which the caller made for this result alone (a view costs a third of a copy's time).
 */
export function toPoints(flat: Float64Array): Float64Array[] {
  const points: Float64Array[] = new Array(flat.length / 3);
  for (let i = 0, o = 0; o < flat.length; i++, o += 3) points[i] = flat.subarray(o, o + 3);
  return points;
}

/**
 * Runs `iterations` Jacobi passes of `pass(from, to)` over flat positions into `out`.
 * `pass` reads only `from` and writes every number of `to`. A scratch array of the same
 * length is made when more than one pass is asked for or `out` is the input itself.
 */
export function jacobi(positions: Float64Array, out: Float64Array, iterations: number,
  pass: (from: Float64Array, to: Float64Array) => void): Float64Array {
  if (iterations === 0) {
    if (out !== positions) out.set(positions);
    return out;
  }
  if (iterations === 1 && out !== positions) {
    pass(positions, out);
    return out;
  }
  // passes alternate between out and scratch so that the last one lands in out
  const scratch = new Float64Array(positions.length);
  let from = positions;
  for (let k = 0; k < iterations; k++) {
    const to = (iterations - 1 - k) % 2 === 0 ? out : scratch;
    if (to === from) {
      scratch.set(from);
      from = scratch;
    }
    pass(from, to);
    from = to;
  }
  return out;
}
