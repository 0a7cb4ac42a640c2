import { InvalidInputError } from '../errors';
import { normalizeQuat, type QuatLike } from './quaternion';

/**
 * The keys of a quaternion spline as one flat array, each normalized and each given the
 * sign (q or -q, the same rotation) nearer to the key before it, so that every segment
 * takes the shorter way round (the chapter: "select representation to use from duals").
 */
export function prepareKeys(keys: ReadonlyArray<QuatLike>, minCount: number): Float64Array {
  if (!Array.isArray(keys) || keys.length < minCount) {
    throw new InvalidInputError('keys', `needs at least ${minCount} quaternion keys, got ${Array.isArray(keys) ? keys.length : String(keys)}`);
  }
  const flat = new Float64Array(keys.length * 4);
  for (let i = 0; i < keys.length; i++) {
    const q = normalizeQuat(flat.subarray(i * 4, i * 4 + 4), keys[i]!, `keys[${i}]`);
    if (i > 0) {
      const d = q[0]! * flat[i * 4 - 4]! + q[1]! * flat[i * 4 - 3]! + q[2]! * flat[i * 4 - 2]! + q[3]! * flat[i * 4 - 1]!;
      if (d < 0) for (let k = 0; k < 4; k++) q[k] = -q[k]!;
    }
  }
  return flat;
}

/** Key i of a flat key array, as a view (no copy). */
export function keyAt(keys: Float64Array, i: number): Float64Array {
  return keys.subarray(i * 4, i * 4 + 4);
}
