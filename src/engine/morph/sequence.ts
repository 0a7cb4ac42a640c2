/**
 * Grid sequences (the chapter's "Morphing": "This interpolation can be done linearly, or grid
 * from adjacent key frames can be used to perform higher-order interpolation", and "By
 * specifying grid sequences for both the source and the destination images, animations can be
 * generated"). A grid (or any flat array of feature coordinates: line end points too) keyed at
 * increasing times; between keys k and k+1 every coordinate follows the uniform Catmull-Rom
 * curve through the keyed values in the key index (the same curves as the mesh's grid lines,
 * mesh.ts), end keys reflected (V_-1 = 2 V_0 - V_1), local parameter (time - t_k) / (t_k+1 - t_k).
 * Two keys give the linear interpolation; a coordinate equal in all keys (a border point's) stays
 * exactly. Catmull-Rom can overshoot, so a grid so made is checked by the warp like any other.
 * morphImages then takes gridA(time) and gridB(time), with its t the cross-dissolve at that time.
 */
import { InvalidInputError } from '../errors';

export interface KeyedGrid {
  time: number;
  points: Float64Array;
}

/** The keyed coordinates at `time` (clamped to the first and last key's), written to out and returned. */
export function gridAtTime(keys: ReadonlyArray<KeyedGrid>, time: number, out?: Float64Array): Float64Array {
  if (!Array.isArray(keys) || keys.length === 0) throw new InvalidInputError('keys', 'must be a non-empty array of { time, points }', 'too-few-points', { needed: 1, got: 0 });
  const length = keys[0]!.points instanceof Float64Array ? keys[0]!.points.length : -1;
  keys.forEach((key, k) => {
    if (!(key.points instanceof Float64Array) || key.points.length !== length) {
      throw new InvalidInputError(`keys[${k}].points`, `must be a Float64Array of ${length} numbers (as keys[0]'s)`);
    }
    for (let i = 0; i < length; i++) {
      if (!Number.isFinite(key.points[i]!)) throw new InvalidInputError(`keys[${k}].points`, `number ${i} must be finite, got ${key.points[i]}`, 'not-finite', { index: i });
    }
    if (typeof key.time !== 'number' || !Number.isFinite(key.time)) throw new InvalidInputError(`keys[${k}].time`, `must be a finite number, got ${String(key.time)}`, 'not-finite');
    if (k > 0 && !(key.time > keys[k - 1]!.time)) throw new InvalidInputError(`keys[${k}].time`, `must come after keys[${k - 1}].time (${keys[k - 1]!.time}), got ${key.time}`);
  });
  if (typeof time !== 'number' || Number.isNaN(time)) throw new InvalidInputError('time', `must be a number, got ${String(time)}`, 'not-finite');
  const target = out ?? new Float64Array(length);
  if (!(target instanceof Float64Array) || target.length !== length) throw new InvalidInputError('out', `must be a Float64Array of ${length} numbers`);
  const n = keys.length - 1;
  if (n === 0 || time <= keys[0]!.time) { target.set(keys[0]!.points); return target; }
  if (time >= keys[n]!.time) { target.set(keys[n]!.points); return target; }
  let k = 0;
  while (keys[k + 1]!.time <= time) k++;
  const s = (time - keys[k]!.time) / (keys[k + 1]!.time - keys[k]!.time);
  const V1 = keys[k]!.points, V2 = keys[k + 1]!.points;
  const V0 = k > 0 ? keys[k - 1]!.points : null, V3 = k + 1 < n ? keys[k + 2]!.points : null;
  for (let i = 0; i < length; i++) {
    const p1 = V1[i]!, p2 = V2[i]!;
    if (p1 === p2 && (V0 === null || V0[i] === p1) && (V3 === null || V3[i] === p1)) { target[i] = p1; continue; }
    const p0 = V0 !== null ? V0[i]! : 2 * p1 - p2, p3 = V3 !== null ? V3[i]! : 2 * p2 - p1;
    // 1/2 [1 s s^2 s^3] M_CR [p0 p1 p2 p3]^T, as crCoefficients in mesh.ts
    target[i] = p1 + 0.5 * s * ((p2 - p0) + s * ((2 * p0 - 5 * p1 + 4 * p2 - p3) + s * (-p0 + 3 * p1 - 3 * p2 + p3)));
  }
  return target;
}
