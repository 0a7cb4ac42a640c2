import { InvalidInputError } from '../errors';
import { BezierSphere } from './bezierSphere';
import { CumulativeBSpline } from './cumulativeBSpline';
import { keyAt, prepareKeys } from './keys';
import type { QuatLike } from './quaternion';
import { nlerp, slerpFlat } from './slerp';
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
 */
export function createQuaternionSpline(keys: ReadonlyArray<QuatLike>, options: { method?: QuaternionMethod } = {}): QuaternionSpline {
  const method = options.method ?? 'bezier';
  if (!QUATERNION_METHODS.includes(method)) {
    throw new InvalidInputError('method', `must be one of ${QUATERNION_METHODS.join(', ')}, got ${String(method)}`);
  }
  const flat = prepareKeys(keys, 2);
  const segmentCount = flat.length / 4 - 1;
  let evaluator: SegmentEvaluator;
  switch (method) {
    case 'lerp':
      evaluator = { at: (i, v, out) => nlerp(out, keyAt(flat, i), keyAt(flat, i + 1), v) };
      break;
    case 'slerp':
      evaluator = { at: (i, v, out) => slerpFlat(out, 0, flat, i * 4, flat, i * 4 + 4, v, true) };
      break;
    case 'bezier':
      evaluator = new BezierSphere(flat);
      break;
    case 'squad':
      evaluator = new Squad(flat);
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
