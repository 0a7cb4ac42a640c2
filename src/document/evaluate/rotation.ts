import {
  createEulerSpline, createKeyedRotation, createQuaternionSpline, createRotationMotion, easeLinear, eulerFromQuat, eulerNear, parameterizeByAngle,
  rotateVector, rotationAngle,
  type InvalidInputError, type OrientationCurve, type SpeedCurve,
} from '../../engine/index';
import { ROTATION_METHODS, type RotationDoc, type RotationMethod } from '../schema/index';
import { attempt, type Built } from './built';
import { memoize } from './memo';

/** The orientation track as the engine sees it: the curve through the keys and orientation over time. */
export interface RotationBuild {
  /** null with fewer than two keys. */
  readonly spline: OrientationCurve | null;
  /** When the motion reaches each key: the keys' own times, or where the pace puts them. */
  readonly keyTimesSec: readonly number[];
  /** Orientation at any time of the motion: held before the first key and after the last. */
  orientationAt(timeSec: number, out: Float64Array): Float64Array;
}

/** The t in [0, 1] where the increasing function `f` reaches `value`, by bisection (to 1e-12). */
function invertMonotone(f: (t: number) => number, value: number): number {
  let lo = 0, hi = 1;
  for (let i = 0; i < 45; i++) {
    const mid = (lo + hi) / 2;
    if (f(mid) < value) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

const DEG = Math.PI / 180;

/**
 * Each key's Euler angles, radians, in the track's order: the typed ones, or for a key
 * without, the angles of its orientation nearest the key before (so channels run on
 * rather than jump back a turn).
 */
export function keyEulerAngles(rotation: RotationDoc): [number, number, number][] {
  const out: [number, number, number][] = [];
  const scratch = new Float64Array(3);
  for (const key of rotation.keys) {
    if (key.euler) out.push([key.euler[0] * DEG, key.euler[1] * DEG, key.euler[2] * DEG]);
    else if (out.length === 0) out.push(Array.from(eulerFromQuat(scratch, key.q, rotation.eulerOrder)) as [number, number, number]);
    else out.push(Array.from(eulerNear(scratch, key.q, rotation.eulerOrder, out[out.length - 1]!)) as [number, number, number]);
  }
  return out;
}

/** The curve through the keys for the track's method; key times scale the tangents when given. */
function curveOf(rotation: RotationDoc, keyTimesSec?: number[]): OrientationCurve {
  if (rotation.method === 'euler') return createEulerSpline(keyEulerAngles(rotation), { order: rotation.eulerOrder, keyTimesSec });
  return createQuaternionSpline(rotation.keys.map((k) => k.q), { method: rotation.method, keyTimesSec });
}

/**
 * Orientation over [0, durationSec] from the keys: with 'keys' timing each key is reached at
 * its time; 'even' turns at constant angular speed over the whole motion; 'path-ease' turns
 * by the fraction of the path covered (the speed control's ease). null without keys (the
 * object then faces along the path).
 */
export function buildRotation(rotation: RotationDoc, durationSec: number, ease: SpeedCurve | null): Built<RotationBuild | null> {
  return attempt(() => {
    const keys = rotation.keys;
    if (keys.length === 0) return null;
    if (keys.length === 1) {
      const q = keys[0]!.q;
      return { spline: null, keyTimesSec: [keys[0]!.timeSec], orientationAt: (_t: number, out: Float64Array) => (out.set(q), out) };
    }
    const times = keys.map((k) => k.timeSec);
    if (rotation.timing === 'keys') {
      // tangents scaled by the key spacing: smooth in time, not only from key to key
      const spline = curveOf(rotation, times);
      const keyed = createKeyedRotation(spline, times);
      const first = times[0]!, last = times[times.length - 1]!;
      return { spline, keyTimesSec: times, orientationAt: (t: number, out: Float64Array) => keyed.orientationAt(Math.min(last, Math.max(first, t)), out) };
    }
    const spline = curveOf(rotation);
    const byAngle = parameterizeByAngle(spline);
    const paced = createRotationMotion(spline, rotation.timing === 'even' || !ease ? easeLinear() : ease, { durationSec, byAngle });
    // when each key is reached: where the angle turned so far equals the key's share of the whole
    const paceOf = rotation.timing === 'even' || !ease ? (t: number) => t : ease;
    const reached = keys.map((_, i) => durationSec * invertMonotone(paceOf, byAngle.angleAt(i / (keys.length - 1)) / byAngle.totalAngle));
    return { spline, keyTimesSec: reached, orientationAt: (t: number, out: Float64Array) => paced.orientationAt(Math.min(durationSec, Math.max(0, t)), out) };
  });
}

export interface EvaluatedRotation {
  /** null when there are no keys (the object faces along the path) or they cannot be used. */
  readonly build: RotationBuild | null;
  readonly error: InvalidInputError | null;
}

/** The orientation track evaluated; memoized on the track, the duration and the ease. */
export const evaluateRotation = memoize((rotation: RotationDoc, durationSec: number, ease: SpeedCurve | null): EvaluatedRotation => {
  const built = buildRotation(rotation, durationSec, ease);
  return built.ok ? { build: built.value, error: null } : { build: null, error: built.error };
});

/** One method's orientation sampled at equal times, what the sphere view and the speed plot draw. */
export interface MethodSamples {
  readonly method: RotationMethod;
  /** The local +z (the nose) turned by each sample, 3 numbers each. */
  readonly forward: Float64Array;
  /** Angular speed between successive samples, in degrees per second (samples - 1 values). */
  readonly speedDegPerSec: Float64Array;
}

const NOSE = Float64Array.of(0, 0, 1);

/** Samples every method on the same keys and timing, at count + 1 equal times over the motion; memoized. */
export const sampleMethods = memoize((rotation: RotationDoc, durationSec: number, ease: SpeedCurve | null, count: number): MethodSamples[] => {
  if (rotation.keys.length < 2) return [];
  const q = new Float64Array(4), previous = new Float64Array(4);
  const out: MethodSamples[] = [];
  for (const method of ROTATION_METHODS) {
    const built = buildRotation({ ...rotation, method }, durationSec, ease);
    if (!built.ok || !built.value) continue;
    const forward = new Float64Array((count + 1) * 3);
    const speed = new Float64Array(count);
    const dt = durationSec / count;
    for (let i = 0; i <= count; i++) {
      built.value.orientationAt(Math.min(durationSec, i * dt), q);
      rotateVector(forward.subarray(i * 3, i * 3 + 3), q, NOSE);
      if (i > 0) speed[i - 1] = (rotationAngle(previous, q) / dt) * (180 / Math.PI);
      previous.set(q);
    }
    out.push({ method, forward, speedDegPerSec: speed });
  }
  return out;
});
