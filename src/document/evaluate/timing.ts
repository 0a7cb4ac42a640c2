import {
  createPathMotion, distanceTimeCurve, easeConstantAcceleration, easeCubic, easeLinear, easeSine, easeSinePiecewise, velocityTimeCurve,
  type InvalidInputError, type PathMotion, type SpeedCurve,
} from '../../engine/index';
import type { TimingDoc } from '../schema/index';
import { attempt, type Built } from './built';
import { memoize } from './memo';
import type { EvaluatedPath } from './path';

/** The speed control the timing describes, as an ease with its velocity; memoized on the timing record. */
export const buildEase = memoize((timing: TimingDoc): Built<SpeedCurve> => attempt(() => {
  const { preset } = timing;
  switch (timing.mode) {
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

/** How an object moves along its path: the ease, and p = P(U(S(t))) once both path and ease work. */
export interface EvaluatedMotion {
  readonly ease: SpeedCurve | null;
  readonly easeError: InvalidInputError | null;
  readonly motion: PathMotion | null;
}

/** The motion along `path` with `timing` over durationSec; memoized on all three. */
export const evaluateMotion = memoize((path: EvaluatedPath | null, timing: TimingDoc, durationSec: number): EvaluatedMotion => {
  const built = buildEase(timing);
  if (!built.ok) return { ease: null, easeError: built.error, motion: null };
  if (!path?.curve || !path.arcLength) return { ease: built.value, easeError: null, motion: null };
  const motion = createPathMotion(path.curve, built.value, { durationSec, parameterization: path.arcLength });
  return { ease: built.value, easeError: null, motion };
});
