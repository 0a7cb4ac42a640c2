/**
 * Interpolation beyond the linear: shapes of one topology (what the correspondences make:
 * radial or axial resampling, the sphere merge, recursive sheets) keyed at several times, each
 * vertex following its own curve through the key times, by the engine's time-space patch of
 * the 2D shape keys (keyframes/shapeKeys.ts): 'linear' between neighbouring keys, or
 * 'catmull-rom', the cubic Hermite with the Catmull-Rom tangents of the non-uniform key times
 * (Barry and Goldman's: the slope of the parabola through three keys), C1 in time, through
 * every key, linear with two keys. Before the first key and after the last, the end keys.
 */
import { InvalidInputError } from '../errors';
import { catmullRomTangents, TimeSpacePatch, type ShapeTemporal } from '../keyframes/shapeKeys';
import { requireFlatPoints } from '../mesh';

export interface ShapeSequenceOptions {
  /** How each vertex runs through the key times; default 'catmull-rom'. */
  temporal?: ShapeTemporal;
}

export interface ShapeSequence {
  /** Vertices of every shape (3 numbers each). */
  readonly vertices: number;
  readonly times: Float64Array;
  readonly startTime: number;
  readonly endTime: number;
  /** The shape at `time` into out (3 vertices numbers; a new array when left out); no allocation when given. */
  at(time: number, out?: Float64Array): Float64Array;
}

/**
 * The sequence of key shapes `keys` (positions, 3 numbers a vertex, all of one length) at the
 * increasing `times`. Refused: no keys (field 'keys'), a key of another length or with a
 * number that is not finite ('keys[k]'), times not one a key ('times') or not increasing
 * ('times[k]'), an unknown temporal ('temporal').
 */
export function createShapeSequence(keys: ReadonlyArray<Float64Array>, times: ArrayLike<number>, options: ShapeSequenceOptions = {}): ShapeSequence {
  if (!Array.isArray(keys) || keys.length === 0) throw new InvalidInputError('keys', 'must be a non-empty array of Float64Array shapes', 'too-few-points', { needed: 1, got: 0 });
  const vertices = requireFlatPoints(keys[0], 3, 'keys[0]');
  keys.forEach((key, k) => {
    requireFlatPoints(key, 3, `keys[${k}]`);
    if (key.length !== 3 * vertices) {
      throw new InvalidInputError(`keys[${k}]`, `must have ${3 * vertices} numbers (one topology: as many vertices as keys[0]), got ${key.length}`, 'invalid', { needed: 3 * vertices, got: key.length });
    }
  });
  if (!times || times.length !== keys.length) throw new InvalidInputError('times', `needs one time a key (${keys.length}), got ${times ? times.length : 'none'}`);
  const t = new Float64Array(keys.length);
  for (let k = 0; k < keys.length; k++) {
    const time = times[k]!;
    if (typeof time !== 'number' || !Number.isFinite(time)) throw new InvalidInputError(`times[${k}]`, `must be a finite number, got ${String(time)}`, 'not-finite');
    if (k > 0 && !(time > t[k - 1]!)) throw new InvalidInputError(`times[${k}]`, `must come after times[${k - 1}] (${t[k - 1]}), got ${time}`);
    t[k] = time;
  }
  const temporal = options.temporal ?? 'catmull-rom';
  if (temporal !== 'linear' && temporal !== 'catmull-rom') throw new InvalidInputError('temporal', `must be 'linear' or 'catmull-rom', got ${String(temporal)}`);
  const stacked = new Float64Array(3 * vertices * keys.length);
  keys.forEach((key, k) => stacked.set(key, 3 * vertices * k));
  // one key has no interval to take a tangent over (and needs none: the sequence is that shape)
  const tangents = temporal === 'catmull-rom' && keys.length > 1 ? catmullRomTangents(stacked, t, 3 * vertices) : null;
  const patch = new TimeSpacePatch(vertices, false, t, stacked, tangents);
  return {
    vertices, times: t, startTime: patch.startTime, endTime: patch.endTime,
    at: (time: number, out?: Float64Array) => patch.at(time, out),
  };
}

/** The shape at `time` of the key shapes at `times`, into out (createShapeSequence once; build that for playback). */
export function shapeSequenceAt(keys: ReadonlyArray<Float64Array>, times: ArrayLike<number>, time: number, out: Float64Array,
  options: ShapeSequenceOptions = {}): Float64Array {
  const sequence = createShapeSequence(keys, times, options);
  if (!(out instanceof Float64Array) || out.length !== 3 * sequence.vertices) {
    throw new InvalidInputError('out', `must be a Float64Array of ${3 * sequence.vertices} numbers (as each key)`);
  }
  return sequence.at(time, out);
}
