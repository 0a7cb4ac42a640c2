import { InvalidInputError } from '../errors';
import { BezierSphere } from './bezierSphere';
import { CumulativeBSpline } from './cumulativeBSpline';
import { keyAt, prepareKeys } from './keys';
import type { QuatLike } from './quaternion';
import { nlerp, slerp } from './slerp';
import { Squad } from './squad';

export type QuaternionMethod = 'lerp' | 'slerp' | 'bezier' | 'squad' | 'c2';
export const QUATERNION_METHODS: readonly QuaternionMethod[] = ['lerp', 'slerp', 'bezier', 'squad', 'c2'];

/** An orientation curve through keys; key i at u = i / (N - 1). */
export interface QuaternionSpline {
  readonly method: QuaternionMethod;
  readonly segmentCount: number;
  /** The keys as used: normalized, each with the sign nearer the key before it (4 numbers each). */
  readonly keys: Float64Array;
  /** The unit quaternion at u in [0, 1]. */
  at(u: number, out?: Float64Array): Float64Array;
}

interface SegmentEvaluator {
  at(segment: number, v: number, out: Float64Array): Float64Array;
}

/**
 * An orientation curve through quaternion keys (the chapter's "Orientation interpolation"):
 * 'lerp' (normalized linear, unevenly paced), 'slerp' (great arcs at constant angular speed
 * per segment, with corners at the keys), 'bezier' (Shoemake's Bezier on the sphere, C1),
 * 'squad' (Shoemake's spherical quadrangle, C1) or 'c2' (Kim, Kim and Shin's cumulative
 * B-spline fitted through the keys, C2). Default 'bezier'.
 *
 * With `keyTimesSec` (when key i is reached at time t_i, as createKeyedRotation plays it),
 * Bezier and squad scale each key's outgoing and incoming tangent by 2 dt_out / (dt_in + dt_out)
 * and 2 dt_in / (dt_in + dt_out) (Kochanek and Bartels' adjustment for unequal key spacing),
 * so that angular velocity is continuous in time, not only in u; evenly spaced keys give the
 * plain construction. C2 stays uniform in u: with uneven key times it is C2 in u only.
 */
export function createQuaternionSpline(
  keys: ReadonlyArray<QuatLike>,
  options: { method?: QuaternionMethod; keyTimesSec?: ReadonlyArray<number> } = {},
): QuaternionSpline {
  const method = options.method ?? 'bezier';
  if (!QUATERNION_METHODS.includes(method)) {
    throw new InvalidInputError('method', `must be one of ${QUATERNION_METHODS.join(', ')}, got ${String(method)}`);
  }
  const flat = prepareKeys(keys, 2);
  const segmentCount = flat.length / 4 - 1;
  const spacing = tangentScales(options.keyTimesSec, segmentCount + 1);
  let evaluator: SegmentEvaluator;
  switch (method) {
    case 'lerp':
      evaluator = { at: (i, v, out) => nlerp(out, keyAt(flat, i), keyAt(flat, i + 1), v) };
      break;
    case 'slerp': {
      // the keys as views made once, so that a sample makes none
      const views = Array.from({ length: segmentCount + 1 }, (_, i) => keyAt(flat, i));
      evaluator = { at: (i, v, out) => slerp(out, views[i]!, views[i + 1]!, v) };
      break;
    }
    case 'bezier':
      evaluator = new BezierSphere(flat, spacing);
      break;
    case 'squad':
      evaluator = new Squad(flat, spacing);
      break;
    case 'c2':
      evaluator = new CumulativeBSpline(flat);
      break;
  }
  return {
    method,
    segmentCount,
    keys: flat,
    at(u: number, out: Float64Array = new Float64Array(4)): Float64Array {
      if (!(u >= 0 && u <= 1)) throw new InvalidInputError('u', `must be a number in [0, 1], got ${String(u)}`);
      const x = u * segmentCount;
      // u = i / (N - 1) is rounded to a double and u (N - 1) rounded again: within
      // (N - 1) eps of i, where floor() may land one segment early (15/22 * 22 < 15). That
      // is key i, and the curve meets it exactly; the shift is at most eps in u.
      const key = Math.round(x);
      if (Math.abs(x - key) <= segmentCount * Number.EPSILON) {
        return key >= segmentCount ? evaluator.at(segmentCount - 1, 1, out) : evaluator.at(key, 0, out);
      }
      const i = Math.min(segmentCount - 1, Math.floor(x));
      return evaluator.at(i, x - i, out);
    },
  };
}

/**
 * Per key, the outgoing and incoming tangent scales for keys reached at `keyTimesSec`
 * (2 numbers a key), or null for evenly spaced keys.
 */
function tangentScales(keyTimesSec: ReadonlyArray<number> | undefined, count: number): Float64Array | null {
  if (keyTimesSec === undefined) return null;
  if (!Array.isArray(keyTimesSec) || keyTimesSec.length !== count) {
    throw new InvalidInputError('keyTimesSec', `needs one time per key (${count}), got ${Array.isArray(keyTimesSec) ? keyTimesSec.length : String(keyTimesSec)}`);
  }
  for (let i = 0; i < count; i++) {
    if (!Number.isFinite(keyTimesSec[i])) throw new InvalidInputError(`keyTimesSec[${i}]`, `must be a finite number, got ${String(keyTimesSec[i])}`);
    if (i > 0 && !(keyTimesSec[i]! > keyTimesSec[i - 1]!)) {
      throw new InvalidInputError(`keyTimesSec[${i}]`, `must be later than the key before (${keyTimesSec[i - 1]}), got ${keyTimesSec[i]}`);
    }
  }
  const scales = new Float64Array(count * 2).fill(1);
  for (let n = 1; n < count - 1; n++) {
    const before = keyTimesSec[n]! - keyTimesSec[n - 1]!, after = keyTimesSec[n + 1]! - keyTimesSec[n]!;
    scales[n * 2] = (2 * after) / (before + after);
    scales[n * 2 + 1] = (2 * before) / (before + after);
  }
  return scales;
}
