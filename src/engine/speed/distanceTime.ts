import { InvalidInputError } from '../errors';
import { requireFinite } from '../validate';
import { requireTime, speedCurve, type SpeedCurve } from './ease';
import { MonotoneCubic, type InteriorSlopes } from './monotoneCubic';

/**
 * Reads (t, value) pairs into flat arrays, refusing NaN, fewer than two pairs, and time
 * that does not move forward; then scales time so the first pair is at 0 and the last at 1.
 */
export function readTimedPairs(pairs: ReadonlyArray<readonly [number, number]>, valueName: string): { t: Float64Array; value: Float64Array } {
  if (!Array.isArray(pairs) || pairs.length < 2) {
    throw new InvalidInputError('pairs', `needs at least 2 (t, ${valueName}) pairs, got ${Array.isArray(pairs) ? pairs.length : String(pairs)}`);
  }
  const count = pairs.length;
  const t = new Float64Array(count), value = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    const pair = pairs[i];
    if (!pair || pair.length !== 2) throw new InvalidInputError(`pairs[${i}]`, `must be a [t, ${valueName}] pair`);
    t[i] = requireFinite(pair[0], `pairs[${i}].t`);
    value[i] = requireFinite(pair[1], `pairs[${i}].${valueName}`);
    if (i > 0 && !(t[i]! > t[i - 1]!)) {
      throw new InvalidInputError(`pairs[${i}].t`, `goes back in time: ${t[i]} is not after ${t[i - 1]}`);
    }
  }
  const t0 = t[0]!, span = t[count - 1]! - t0;
  for (let i = 0; i < count; i++) {
    t[i] = i === count - 1 ? 1 : (t[i]! - t0) / span;
    if (i > 0 && !(t[i]! > t[i - 1]!)) {
      throw new InvalidInputError(`pairs[${i}].t`, `is too close to the pair before it to tell apart once time is scaled to [0, 1]`);
    }
  }
  return { t, value };
}

/** End speeds and the interior slope rule for distanceTimeCurve; speeds are ds/dt in normalized units (t and s both in [0, 1]). */
export interface DistanceTimeOptions {
  /** ds/dt at t = 0 (0: start from rest); the three-point end formula when left out. */
  readonly startSlope?: number;
  /** ds/dt at t = 1 (0: end at rest); the three-point end formula when left out. */
  readonly endSlope?: number;
  /** The slope rule at interior pairs (see InteriorSlopes); 'harmonic', pchip's, when left out. */
  readonly interiorSlopes?: InteriorSlopes;
}

/** An end slope as given: undefined stays undefined; otherwise a finite number >= 0, or refused. */
function readEndSlope(slope: number | undefined, field: string): number | undefined {
  if (slope === undefined) return undefined;
  requireFinite(slope, field);
  if (slope < 0) {
    throw new InvalidInputError(field, `is a negative speed (${slope}): the object would run backwards`, 'out-of-range', { min: 0, max: Infinity, value: slope });
  }
  return slope;
}

/** The interior slope rule as given: undefined stays undefined; otherwise one of InteriorSlopes, or refused. */
function readInteriorSlopes(rule: unknown): InteriorSlopes | undefined {
  if (rule === undefined || rule === 'harmonic' || rule === 'parabolic') return rule;
  throw new InvalidInputError('interiorSlopes', `must be 'harmonic' or 'parabolic', got ${String(rule)}`);
}

/**
 * A distance-time curve through (t, s) pairs an animator sets (the chapter's "curve fitting
 * to distance-time pairs"), normalized so the first pair maps to (0, 0) and the last to
 * (1, 1). The interpolant is monotone (Fritsch-Carlson), so the object never runs
 * backwards between pairs; pairs that go back in time or in distance are refused, since
 * they would need negative speed.
 *
 * `options.startSlope` / `options.endSlope` set the speed ds/dt at t = 0 / t = 1, in the
 * normalized units (so an ease's own `velocity(0)` and `velocity(1)` fit as they are), in
 * place of the three-point end formula. A negative or non-finite slope is refused; one the
 * end piece cannot hold without running backwards is limited to 3 times that piece's
 * secant (zero on a hold), as MonotoneCubic limits its own end slopes.
 * `options.interiorSlopes: 'parabolic'` takes the slope at interior pairs from the parabola
 * through each pair and its neighbours (Hyman 1983) instead of pchip's harmonic mean: still
 * monotone, and it follows a smooth ease with far fewer pairs (see distanceKeysFromEase).
 * Without options, or with every option left out, the curve is exactly as it always was.
 */
export function distanceTimeCurve(pairs: ReadonlyArray<readonly [t: number, s: number]>, options?: DistanceTimeOptions): SpeedCurve {
  const startSlope = readEndSlope(options?.startSlope, 'startSlope');
  const endSlope = readEndSlope(options?.endSlope, 'endSlope');
  const interior = readInteriorSlopes(options?.interiorSlopes);
  const { t, value: s } = readTimedPairs(pairs, 's');
  const count = s.length;
  for (let i = 1; i < count; i++) {
    if (s[i]! < s[i - 1]!) {
      throw new InvalidInputError(`pairs[${i}].s`, `goes back in distance (${s[i]} after ${s[i - 1]}): that needs negative speed`);
    }
  }
  const s0 = s[0]!, span = s[count - 1]! - s0;
  if (!(span > 0)) throw new InvalidInputError('pairs', 'cover no distance: the last s must be greater than the first');
  for (let i = 0; i < count; i++) s[i] = i === count - 1 ? 1 : (s[i]! - s0) / span;
  const cubic = new MonotoneCubic(t, s, { start: startSlope, end: endSlope, interior });
  return speedCurve((time) => cubic.value(requireTime(time)), (time) => cubic.slope(requireTime(time)));
}
