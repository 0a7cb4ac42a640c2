import { createShapeKeys, InvalidInputError, type ShapeKeys } from '../../engine/index';
import type { ShapeDoc } from '../schema/index';
import { memoize } from './memo';

/** A shape's keys put in correspondence (the engine's createShapeKeys), or why not. */
export interface EvaluatedShape {
  readonly shape: ShapeDoc;
  /** Null with fewer than two keys (one key is simply its outline) or when the engine refuses. */
  readonly keys: ShapeKeys | null;
  /** The engine's refusal in words, or null. */
  readonly error: string | null;
  /** The outline at `timeSec`, 2 numbers a point: the in-between, the only key's outline, or null with no keys. */
  at(timeSec: number): Float64Array | null;
}

/** Shape `shape` evaluated; memoized on its record. */
export const evaluateShape = memoize((shape: ShapeDoc): EvaluatedShape => {
  const only = shape.keys.length === 1 ? Float64Array.from(shape.keys[0]!.points) : null;
  let keys: ShapeKeys | null = null, error: string | null = null;
  if (shape.keys.length >= 2) {
    try {
      keys = createShapeKeys(shape.keys.map((k) => ({
        time: k.timeSec, closed: shape.closed,
        points: Array.from({ length: k.points.length / 2 }, (_, i) => [k.points[2 * i]!, k.points[2 * i + 1]!]),
      })), { temporal: shape.temporal, samples: Math.max(64, ...shape.keys.map((k) => k.points.length / 2)) });
    } catch (e) {
      if (!(e instanceof InvalidInputError)) throw e;
      error = e.message;
    }
  }
  const flat = keys ? new Float64Array(3 * keys.samples) : null;
  return {
    shape, keys, error,
    at(timeSec) {
      if (only) return only;
      if (!keys || !flat) return null;
      keys.at(timeSec, flat);
      const out = new Float64Array(2 * keys.samples);
      for (let j = 0; j < keys.samples; j++) { out[2 * j] = flat[3 * j]!; out[2 * j + 1] = flat[3 * j + 1]!; }
      return out;
    },
  };
});
