import { InvalidInputError } from '../errors';
import { requireFinite } from '../validate';
import { requireTime, speedCurve, type SpeedCurve } from './ease';
import { MonotoneCubic } from './monotoneCubic';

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

/**
 * A distance-time curve through (t, s) pairs an animator sets (the chapter's "curve fitting
 * to distance-time pairs"), normalized so the first pair maps to (0, 0) and the last to
 * (1, 1). The interpolant is monotone (Fritsch-Carlson), so the object never runs
 * backwards between pairs; pairs that go back in time or in distance are refused, since
 * they would need negative speed.
 */
export function distanceTimeCurve(pairs: ReadonlyArray<readonly [t: number, s: number]>): SpeedCurve {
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
  const cubic = new MonotoneCubic(t, s);
  return speedCurve((time) => cubic.value(requireTime(time)), (time) => cubic.slope(requireTime(time)));
}
