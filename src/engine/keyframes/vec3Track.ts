import { InvalidInputError } from '../errors';
import type { Vec3Like } from '../validate';
import type { HandleType, KeyInterpolation, ScalarKey } from './keys';
import { createTrack, type Track } from './track';

/** A handle of a vec3 key: one time offset and a value offset per coordinate. */
export type Vec3Handle = readonly [dt: number, dx: number, dy: number, dz: number];

/** A key of a vec3 avar (a position, a colour): the scalar key's fields, with a vector value. */
export interface Vec3Key {
  time: number;
  value: Vec3Like;
  interpolation?: KeyInterpolation;
  handleType?: HandleType;
  inHandle?: Vec3Handle;
  outHandle?: Vec3Handle;
}

/** Three scalar tracks on the same keys, one a coordinate, sampled together. */
export interface Vec3Track {
  /** The x, y and z tracks (their `keys` report each coordinate's resolved handles). */
  readonly components: readonly [Track, Track, Track];
  readonly startTime: number;
  readonly endTime: number;
  /** The value at `time` into out[0..2]; the first / last key's value outside the keys. */
  evaluate(time: number, out?: Float64Array): Float64Array;
  /** d value / d time, each coordinate as Track.derivative. */
  derivative(time: number, out?: Float64Array): Float64Array;
  /** evaluate at every time of `times`, x y z of sample i at out[3i .. 3i + 2]; returns out. */
  sampleInto(times: ArrayLike<number>, out: Float64Array): Float64Array;
}

/**
 * A vec3 track: each coordinate is its own scalar track through the same key times, with
 * the same interpolation and handle type, as Blender keys a location as three F-curves
 * (x, y, z). A handle gives one dt for all three and a dv per coordinate; each coordinate
 * resolves its handles on its own (auto-clamped flat where that coordinate turns, aligned
 * in its own (time, value) plane), so the curve of each coordinate is what createTrack
 * makes of it. Refusals name the key's field as createTrack does (`keys[2].value`).
 */
export function createVec3Track(keys: ReadonlyArray<Vec3Key>): Vec3Track {
  if (!Array.isArray(keys)) throw new InvalidInputError('keys', `must be an array of keys, got ${String(keys)}`);
  const perCoordinate: ScalarKey[][] = [[], [], []];
  keys.forEach((key, i) => {
    if (typeof key !== 'object' || key === null) throw new InvalidInputError(`keys[${i}]`, `must be a key { time, value }, got ${String(key)}`);
    const { value, inHandle, outHandle } = key;
    if (!value || typeof value.length !== 'number' || value.length !== 3) {
      throw new InvalidInputError(`keys[${i}].value`, 'must have exactly 3 coordinates');
    }
    for (const [h, name] of [[inHandle, 'inHandle'], [outHandle, 'outHandle']] as const) {
      if (h !== undefined && (!h || typeof h !== 'object' || h.length !== 4)) {
        throw new InvalidInputError(`keys[${i}].${name}`, `must be an offset [dt, dx, dy, dz] from its key, got ${String(h)}`);
      }
    }
    for (let d = 0; d < 3; d++) {
      const k: ScalarKey = { time: key.time, value: value[d]!, interpolation: key.interpolation, handleType: key.handleType };
      if (inHandle) k.inHandle = [inHandle[0], inHandle[d + 1]!];
      if (outHandle) k.outHandle = [outHandle[0], outHandle[d + 1]!];
      perCoordinate[d]!.push(k);
    }
  });
  const components = [createTrack(perCoordinate[0]!), createTrack(perCoordinate[1]!), createTrack(perCoordinate[2]!)] as const;
  const [x, y, z] = components;
  const requireOut = (out: Float64Array, needed: number): Float64Array => {
    if (!(out instanceof Float64Array) || out.length < needed) {
      throw new InvalidInputError('out', `must be a Float64Array of at least ${needed} numbers`);
    }
    return out;
  };
  return {
    components,
    startTime: x.startTime,
    endTime: x.endTime,
    evaluate(time: number, out = new Float64Array(3)): Float64Array {
      requireOut(out, 3);
      out[0] = x.evaluate(time);
      out[1] = y.evaluate(time);
      out[2] = z.evaluate(time);
      return out;
    },
    derivative(time: number, out = new Float64Array(3)): Float64Array {
      requireOut(out, 3);
      out[0] = x.derivative(time);
      out[1] = y.derivative(time);
      out[2] = z.derivative(time);
      return out;
    },
    sampleInto(times: ArrayLike<number>, out: Float64Array): Float64Array {
      if (!times || typeof times.length !== 'number') throw new InvalidInputError('times', 'must be an array of times');
      requireOut(out, 3 * times.length);
      for (let i = 0; i < times.length; i++) {
        const time = times[i]!;
        if (!(time >= -Infinity)) throw new InvalidInputError(`times[${i}]`, `must be a number, got ${String(time)}`);
        out[3 * i] = x.evaluate(time);
        out[3 * i + 1] = y.evaluate(time);
        out[3 * i + 2] = z.evaluate(time);
      }
      return out;
    },
  };
}
