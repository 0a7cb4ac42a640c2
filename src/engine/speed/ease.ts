import { InvalidInputError } from '../errors';
import { requireInRange } from '../validate';

/** Normalized time t in [0, 1] to normalized distance in [0, 1] (the chapter's s = ease(t)). */
export type Ease = (t: number) => number;

/** An ease that also knows its velocity ds/dt, analytically, for graphs and speed checks. */
export interface SpeedCurve extends Ease {
  readonly velocity: (t: number) => number;
}

/** Pairs a distance function with its analytic velocity. */
export function speedCurve(distance: Ease, velocity: (t: number) => number): SpeedCurve {
  return Object.assign((t: number) => distance(t), { velocity });
}

/** Throws unless t is a normalized time in [0, 1]: what every ease accepts. */
export function requireTime(t: number): number {
  if (!(t >= 0 && t <= 1)) throw new InvalidInputError('t', `must be a normalized time in [0, 1], got ${String(t)}`);
  return t;
}

/** Constant speed: s = t. */
export function easeLinear(): SpeedCurve {
  return speedCurve((t) => requireTime(t), (t) => (requireTime(t), 1));
}

/**
 * The chapter's sinusoidal ease-in/ease-out, s = (sin(t pi - pi/2) + 1) / 2: the segment
 * of a sine from trough to crest. Velocity (pi/2) sin(t pi), zero at both ends, and no
 * stretch of constant speed.
 */
export function easeSine(): SpeedCurve {
  return speedCurve(
    (t) => (Math.sin(requireTime(t) * Math.PI - Math.PI / 2) + 1) / 2,
    (t) => (Math.PI / 2) * Math.sin(requireTime(t) * Math.PI),
  );
}

/**
 * Piecewise sinusoidal ease (Parent, Computer Animation, 3.2): a quarter sine accelerates
 * to k1, constant speed to k2, a quarter sine decelerates to 1; divided by
 * f = 2 k1 / pi + k2 - k1 + 2 (1 - k2) / pi so distance reaches 1. Velocity is continuous
 * at k1 and k2 (both sides 1/f). The last piece is written as 1 - (distance still to go)
 * so that s(1) is exactly 1.
 */
export function easeSinePiecewise(k1: number, k2: number): SpeedCurve {
  requireInRange(k1, 0, 1, 'k1');
  requireInRange(k2, 0, 1, 'k2');
  if (k2 < k1) throw new InvalidInputError('k2', `must not come before k1 (${k1}), got ${k2}`);
  const f = (2 * k1) / Math.PI + k2 - k1 + (2 * (1 - k2)) / Math.PI;
  return speedCurve(
    (t) => {
      requireTime(t);
      if (t < k1) return (k1 * (2 / Math.PI) * (Math.sin((t * Math.PI) / (2 * k1) - Math.PI / 2) + 1)) / f;
      if (t <= k2) return ((2 * k1) / Math.PI + t - k1) / f;
      return 1 - ((1 - k2) * (2 / Math.PI) * (1 - Math.sin((Math.PI * (t - k2)) / (2 * (1 - k2))))) / f;
    },
    (t) => {
      requireTime(t);
      if (t < k1) return Math.sin((t * Math.PI) / (2 * k1)) / f;
      if (t <= k2) return 1 / f;
      return Math.cos((Math.PI * (t - k2)) / (2 * (1 - k2))) / f;
    },
  );
}

/** The single cubic ease, s = -2t^3 + 3t^2: zero speed at both ends, none constant between. */
export function easeCubic(): SpeedCurve {
  return speedCurve(
    (t) => (requireTime(t), t * t * (3 - 2 * t)),
    (t) => (requireTime(t), 6 * t * (1 - t)),
  );
}

/**
 * Constant acceleration (Parent 3.2): accelerate uniformly to t1, cruise at v0 to t2,
 * decelerate uniformly to rest at 1, with v0 = 2 / (t2 - t1 + 1) so the area under the
 * trapezoid of velocity is 1. Distance is the integral: v0 t^2 / (2 t1), then
 * v0 t1 / 2 + v0 (t - t1), then (by symmetry from the end) 1 - v0 (1 - t)^2 / (2 (1 - t2)),
 * which makes s(1) exactly 1 (and so does the cruise when t2 = 1). Velocity is continuous everywhere.
 */
export function easeConstantAcceleration(t1: number, t2: number): SpeedCurve {
  requireInRange(t1, 0, 1, 't1');
  requireInRange(t2, 0, 1, 't2');
  if (t2 < t1) throw new InvalidInputError('t2', `must not come before t1 (${t1}), got ${t2}`);
  const v0 = 2 / (t2 - t1 + 1);
  return speedCurve(
    (t) => {
      requireTime(t);
      if (t < t1) return (v0 * t * t) / (2 * t1);
      if (t <= t2) {
        const s = (v0 * t1) / 2 + v0 * (t - t1);
        // with t2 = 1 the cruise runs to the end, where v0 (1 - t1/2) rounds near 1, not to it
        return t2 === 1 ? (t === 1 ? 1 : Math.min(1, s)) : s;
      }
      return 1 - (v0 * (1 - t) * (1 - t)) / (2 * (1 - t2));
    },
    (t) => {
      requireTime(t);
      if (t < t1) return (v0 * t) / t1;
      if (t <= t2) return v0;
      return (v0 * (1 - t)) / (1 - t2);
    },
  );
}

/** The ease run backwards in time and distance, 1 - e(1 - t): an ease-in becomes an ease-out. */
export function easeReverse(ease: SpeedCurve): SpeedCurve {
  return speedCurve((t) => 1 - ease(1 - requireTime(t)), (t) => ease.velocity(1 - requireTime(t)));
}

/**
 * The ease in the first half and its reverse in the second, each over half the time and
 * half the distance: any ease-in becomes a symmetric ease-in/ease-out (as d3-ease builds
 * its InOut variants). Velocity stays continuous at t = 1/2 when the ease is C1.
 */
export function easeInOut(ease: SpeedCurve): SpeedCurve {
  return speedCurve(
    (t) => (requireTime(t) <= 0.5 ? ease(2 * t) / 2 : 1 - ease(2 - 2 * t) / 2),
    (t) => (requireTime(t) <= 0.5 ? ease.velocity(2 * t) : ease.velocity(2 - 2 * t)),
  );
}
