import { InvalidInputError } from '../errors';
import { readTimedPairs } from './distanceTime';
import { requireTime, speedCurve, type SpeedCurve } from './ease';
import { MonotoneCubic } from './monotoneCubic';

/**
 * A velocity-time curve an animator draws as (t, v) pairs: the speed is interpolated
 * (monotone cubic, so it never dips below zero between non-negative keys), integrated
 * exactly, and scaled so the whole distance is covered in the whole time; only the shape
 * of v matters, not its units. Negative speed is refused, and so is a curve with no area.
 */
export function velocityTimeCurve(pairs: ReadonlyArray<readonly [t: number, v: number]>): SpeedCurve {
  const { t, value: v } = readTimedPairs(pairs, 'v');
  for (let i = 0; i < v.length; i++) {
    if (v[i]! < 0) throw new InvalidInputError(`pairs[${i}].v`, `is a negative speed (${v[i]}): the object would run backwards`);
  }
  const cubic = new MonotoneCubic(t, v);
  const area = cubic.totalIntegral;
  if (!(area > 0)) throw new InvalidInputError('pairs', 'have zero speed everywhere, so the object never moves', 'zero-speed');
  return speedCurve(
    (time) => cubic.integral(requireTime(time)) / area,
    (time) => cubic.value(requireTime(time)) / area,
  );
}
