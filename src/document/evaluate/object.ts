import { quatFromForwardUp, type InvalidInputError } from '../../engine/index';
import type { ObjectDoc, PathDoc } from '../schema/index';
import { memoize } from './memo';
import { evaluatePath, type EvaluatedPath } from './path';
import { evaluateRotation, type EvaluatedRotation } from './rotation';
import { evaluateMotion, type EvaluatedMotion } from './timing';

/** An animated object at any time: where its motion has it and how it is turned. */
export interface EvaluatedObject {
  readonly object: ObjectDoc;
  readonly path: EvaluatedPath | null;
  readonly motion: EvaluatedMotion;
  readonly rotation: EvaluatedRotation;
  /** Its position at timeSec (clamped to the motion), or null when it does not move (no working path or speed). */
  positionAt(timeSec: number, out?: Float64Array): Float64Array | null;
  /**
   * Its orientation [x, y, z, w] at timeSec: the keyed one, else nose along the path with
   * its head up; null where neither exists (no keys and no motion, or flying straight up).
   */
  orientationAt(timeSec: number, out?: Float64Array): Float64Array | null;
  /** Whether orientationAt comes from keys (what keying at the playhead would replace). */
  readonly keyed: boolean;
}

const UP = Float64Array.of(0, 1, 0);

/** An object of the project evaluated; memoized on its record, its path record and the duration. */
export const evaluateObject = memoize((object: ObjectDoc, pathDoc: PathDoc | null, durationSec: number): EvaluatedObject => {
  const path = pathDoc ? evaluatePath(pathDoc) : null;
  const motion = evaluateMotion(path, object.timing, durationSec);
  const rotation = evaluateRotation(object.rotation, durationSec, motion.ease);
  const tangent = new Float64Array(3);
  const clamp = (t: number) => Math.min(durationSec, Math.max(0, t));
  const positionAt = (timeSec: number, out = new Float64Array(3)) => (motion.motion ? motion.motion.positionAt(clamp(timeSec), out) : null);
  const facingAlongPath = (timeSec: number, out: Float64Array): Float64Array | null => {
    if (!motion.motion || !path?.curve) return null;
    path.curve.derivative(motion.motion.parameterAt(clamp(timeSec)), tangent);
    if (Math.hypot(tangent[0]!, tangent[1]!, tangent[2]!) === 0) return null;
    try {
      return quatFromForwardUp(out, tangent, UP);
    } catch (error) {
      // flying straight up or down: no heading to keep the head up against
      if ((error as InvalidInputError).name === 'InvalidInputError') return null;
      throw error;
    }
  };
  const orientationAt = (timeSec: number, out = new Float64Array(4)) =>
    rotation.build ? rotation.build.orientationAt(clamp(timeSec), out) : facingAlongPath(timeSec, out);
  return { object, path, motion, rotation, positionAt, orientationAt, keyed: rotation.build !== null };
});
