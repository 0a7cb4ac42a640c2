/**
 * Shared input for the rotation tests: seeded fast-check arbitraries for unit quaternions,
 * axes and walks of keys, and the numerical smoothness measurements at a spline's keys
 * (one-sided angular velocity and acceleration left and right of each key).
 */
import fc from 'fast-check';
import type { QuaternionSpline } from '../../../src/engine/index';
import {
  axisAngle, oneSidedRotationDerivatives, qmul, qneg, qnormalize, vecDistance, vecNorm, type Quat,
} from '../../reference/rotationReference';

/** A unit quaternion, any orientation and either sign (normalized in double). */
export const unitQuat: fc.Arbitrary<Quat> = fc
  .tuple(...[0, 1, 2, 3].map(() => fc.double({ min: -1, max: 1, noNaN: true })))
  .filter((c) => Math.hypot(...c) > 0.1)
  .map((c) => qnormalize(c));

/** A rotation axis (not normalized; at least 0.1 long). */
export const axis: fc.Arbitrary<[number, number, number]> = fc
  .tuple(...[0, 1, 2].map(() => fc.double({ min: -1, max: 1, noNaN: true })))
  .filter((c) => Math.hypot(...c) > 0.1)
  .map((c) => [c[0]!, c[1]!, c[2]!]);

export interface KeyWalkOptions {
  minLength: number;
  maxLength: number;
  /** Rotation angle of each step from one key to the next, in radians. */
  minStep?: number;
  maxStep?: number;
  /** Give each key a random sign (q or -q, the same rotation). */
  randomSigns?: boolean;
}

/** Keys as a walk: each key is the one before turned by minStep..maxStep rad about a random axis. */
export function keyWalk(options: KeyWalkOptions): fc.Arbitrary<Quat[]> {
  const { minLength, maxLength, minStep = 0.2, maxStep = 1.5, randomSigns = false } = options;
  const step = fc.tuple(axis, fc.double({ min: minStep, max: maxStep, noNaN: true }), fc.boolean());
  // size 'max': every length up to maxLength is drawn (fast-check's default stops near 10)
  return fc.tuple(unitQuat, fc.array(step, { minLength: minLength - 1, maxLength: maxLength - 1, size: 'max' })).map(([start, steps]) => {
    const keys: Quat[] = [start];
    let q = start;
    for (const [a, angle] of steps) {
      q = qnormalize(qmul(q, axisAngle(a, angle)));
      keys.push(q);
    }
    return randomSigns ? keys.map((k, i) => (steps[i - 1]?.[2] ? qneg(k) : k)) : keys;
  });
}

/** Key i of a spline as used (normalized, sign chosen), a copy. */
export function keyOf(spline: QuaternionSpline, i: number): Float64Array {
  return spline.keys.slice(i * 4, i * 4 + 4);
}

export interface KeyJumps {
  /** Largest |omega_left - omega_right| / |omega| over the interior keys (angular velocity vectors). */
  velocity: number;
  /** Largest | |omega_left| - |omega_right| | / |omega| (angular speeds). */
  speed: number;
  /** Largest |alpha_left - alpha_right| / max(|alpha|, |omega|^2) (second derivatives). */
  acceleration: number;
}

/**
 * One-sided angular velocity and acceleration left and right of every interior key of
 * `spline`, from samples u_key -+ k h / segmentCount (k = 0..4, never across the key);
 * h is the step as a fraction of one segment. A C1 curve gives velocity and speed jumps
 * that vanish as h -> 0 (the stencils err by O(h^4)); a corner gives an O(1) jump at any h.
 */
export function jumpsAtKeys(spline: QuaternionSpline, h: number): KeyJumps {
  const n = spline.segmentCount;
  const f = (u: number) => spline.at(u);
  let velocity = 0, speed = 0, acceleration = 0;
  for (let i = 1; i < n; i++) {
    const left = oneSidedRotationDerivatives(f, i / n, h / n, -1);
    const right = oneSidedRotationDerivatives(f, i / n, h / n, 1);
    const omega = Math.max(vecNorm(left.first), vecNorm(right.first));
    velocity = Math.max(velocity, vecDistance(left.first, right.first) / omega);
    speed = Math.max(speed, Math.abs(vecNorm(left.first) - vecNorm(right.first)) / omega);
    const alphaScale = Math.max(vecNorm(left.second), vecNorm(right.second), omega * omega);
    acceleration = Math.max(acceleration, vecDistance(left.second, right.second) / alphaScale);
  }
  return { velocity, speed, acceleration };
}
