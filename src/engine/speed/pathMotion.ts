import { parameterizeByArcLength, type ArcLengthParameterization, type ParameterizeOptions } from '../arclength/parameterize';
import type { Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import { requireFinite, requireTimeIn } from '../validate';
import type { Ease } from './ease';

/** Motion along a path over time: p = P(U(S(t))), the chapter's three steps composed. */
export interface PathMotion {
  readonly durationSec: number;
  /** Arc length of the path. */
  readonly length: number;
  readonly parameterization: ArcLengthParameterization;
  /** s = S(t): distance travelled at timeSec. */
  distanceAt(timeSec: number): number;
  /** u = U(S(t)): curve parameter at timeSec. */
  parameterAt(timeSec: number): number;
  /** p = P(U(S(t))). */
  positionAt(timeSec: number, out?: Float64Array): Float64Array;
}

export interface PathMotionOptions {
  /** Default 1. */
  durationSec?: number;
  /** How arc length is computed; default adaptive Gauss at 1e-12. */
  arcLength?: ParameterizeOptions;
  /** A u(s) map of this same curve to reuse instead of building one. */
  parameterization?: ArcLengthParameterization;
}

const EASE_SLACK = 1e-12;

/**
 * Moves along `curve` over `durationSec` so that the fraction of the path covered at
 * normalized time t is ease(t): distance S(t) = ease(t) * length, parameter U(s) by arc
 * length, position P(u).
 */
export function createPathMotion(curve: Curve, ease: Ease, options: PathMotionOptions = {}): PathMotion {
  if (typeof ease !== 'function') throw new InvalidInputError('ease', 'must be a function from normalized time to normalized distance');
  const durationSec = requireFinite(options.durationSec ?? 1, 'durationSec');
  if (!(durationSec > 0)) throw new InvalidInputError('durationSec', `must be positive, got ${durationSec}`);
  const parameterization = options.parameterization ?? parameterizeByArcLength(curve, options.arcLength);
  const length = parameterization.length;

  const distanceAt = (time: number): number => {
    const timeSec = requireTimeIn(time, 0, durationSec);
    const fraction = ease(timeSec / durationSec);
    if (!(fraction >= -EASE_SLACK && fraction <= 1 + EASE_SLACK)) {
      throw new InvalidInputError('ease', `must map [0, 1] into [0, 1]; at t = ${timeSec / durationSec} it gave ${String(fraction)}`);
    }
    return Math.min(1, Math.max(0, fraction)) * length;
  };
  const parameterAt = (timeSec: number): number => parameterization.parameterAt(distanceAt(timeSec));
  return {
    durationSec,
    length,
    parameterization,
    distanceAt,
    parameterAt,
    positionAt: (timeSec, out = new Float64Array(3)) => curve.point(parameterAt(timeSec), out),
  };
}
