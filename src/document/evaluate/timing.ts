import {
  createPathMotion, distanceTimeCurve, easeConstantAcceleration, easeCubic, easeLinear, easeSine, easeSinePiecewise, InvalidInputError, velocityTimeCurve,
  type PathMotion, type SpeedCurve,
} from '../../engine/index';
import type { TimingDoc } from '../schema/index';
import { attempt, type Built } from './built';
import { memoize } from './memo';
import { keyParameter, type EvaluatedPath } from './path';

/** The speed control the timing describes, as an ease with its velocity; memoized on the timing record. */
export const buildEase = memoize((timing: TimingDoc): Built<SpeedCurve> => attempt(() => {
  const { preset } = timing;
  switch (timing.mode) {
    case 'key-times':
      throw new InvalidInputError('mode', '\'key-times\' needs the path: see keyTimesEase');
    case 'distance-time':
      return distanceTimeCurve(timing.distanceKeys.map((k) => [k.t, k.s] as const), {
        interiorSlopes: timing.distanceSlopes.interior,
        startSlope: timing.distanceSlopes.start ?? undefined,
        endSlope: timing.distanceSlopes.end ?? undefined,
      });
    case 'velocity-time':
      return velocityTimeCurve(timing.velocityKeys.map((k) => [k.t, k.v] as const));
    case 'preset':
      switch (preset.kind) {
        case 'linear': return easeLinear();
        case 'sine': return easeSine();
        case 'sine-piecewise': return easeSinePiecewise(preset.k1, preset.k2);
        case 'cubic': return easeCubic();
        case 'constant-acceleration': return easeConstantAcceleration(preset.t1, preset.t2);
      }
  }
}));

/**
 * Where each key of the path sits along it, as a fraction of its length (s / L at the key's
 * u: passed there, or pulled hardest there for a B-spline); null when the path cannot be
 * measured. Memoized on the evaluated path.
 */
export const keyDistances = memoize((path: EvaluatedPath): number[] | null => {
  const byLength = path.arcLength;
  if (!byLength) return null;
  return path.path.keys.map((_, i) => Math.min(1, Math.max(0, byLength.distanceAt(keyParameter(path.path, i)) / byLength.length)));
});

/**
 * The distance-time curve through the path's timed keys (the chapter's distance-time
 * function from key frames): (0, 0), then (t_i / duration, s_i / L) for each key with a
 * time, then (1, 1); monotone, with the timing's slope rule. A key timed at the very start
 * must be where the path starts, and no key may be timed after the end.
 */
export function keyTimesEase(path: EvaluatedPath, timing: TimingDoc, durationSec: number): Built<SpeedCurve> {
  return attempt(() => {
    const distances = keyDistances(path);
    if (!distances) throw new InvalidInputError('path', 'cannot be measured, so its keys have no place along it');
    const pairs: [number, number][] = [[0, 0]];
    path.path.keys.forEach((key, i) => {
      if (key.timeSec === null) return;
      const t = key.timeSec / durationSec, s = distances[i]!;
      if (t > 1 + 1e-12) throw new InvalidInputError(`keys[${i}].timeSec`, `key ${i + 1} is timed at ${key.timeSec} s, after the end (${durationSec} s)`, 'out-of-range', { index: i, max: durationSec, value: key.timeSec });
      if (t <= 0) {
        if (s > 1e-12) throw new InvalidInputError(`keys[${i}].timeSec`, `key ${i + 1} is timed at the start, but the motion starts at key 1`, 'invalid', { index: i });
        return;
      }
      if (t >= 1) {
        if (s < 1 - 1e-12) throw new InvalidInputError(`keys[${i}].timeSec`, `key ${i + 1} is timed at the end, but the motion ends at the last key`, 'invalid', { index: i });
        return;
      }
      pairs.push([t, s]);
    });
    pairs.push([1, 1]);
    return distanceTimeCurve(pairs, {
      interiorSlopes: timing.distanceSlopes.interior,
      startSlope: timing.distanceSlopes.start ?? undefined,
      endSlope: timing.distanceSlopes.end ?? undefined,
    });
  });
}

/** How an object moves along its path: the ease, and p = P(U(S(t))) once both path and ease work. */
export interface EvaluatedMotion {
  readonly ease: SpeedCurve | null;
  readonly easeError: InvalidInputError | null;
  readonly motion: PathMotion | null;
}

/** The motion along `path` with `timing` over durationSec; memoized on all three. */
export const evaluateMotion = memoize((path: EvaluatedPath | null, timing: TimingDoc, durationSec: number): EvaluatedMotion => {
  if (timing.mode === 'key-times' && !path?.arcLength) return { ease: null, easeError: null, motion: null };
  const built = timing.mode === 'key-times' ? keyTimesEase(path!, timing, durationSec) : buildEase(timing);
  if (!built.ok) return { ease: null, easeError: built.error, motion: null };
  if (!path?.curve || !path.arcLength) return { ease: built.value, easeError: null, motion: null };
  const motion = createPathMotion(path.curve, built.value, { durationSec, parameterization: path.arcLength });
  return { ease: built.value, easeError: null, motion };
});
