import type { Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import type { PathMotion } from '../speed/pathMotion';
import { requireFinite, type Vec3Like } from '../validate';

/**
 * Where the camera looks (the chapter's center of interest):
 * - 'along-path': down the path's tangent;
 * - 'point': at a fixed point;
 * - 'path': at a point moving along a second path, at the same time as the camera;
 * - 'ahead': at the point `distance` farther along the camera's own path, by arc length
 *   (the chapter's road example: look farther ahead on the curve).
 */
export type LookAt =
  | { kind: 'along-path' }
  | { kind: 'point'; point: Vec3Like }
  | { kind: 'path'; motion: PathMotion }
  | { kind: 'ahead'; distance: number };
export type LookAtKind = LookAt['kind'];
export const LOOK_AT_KINDS: readonly LookAtKind[] = ['along-path', 'point', 'path', 'ahead'];

/** The state of the camera a target is found from: its time, distance along the path, position and tangent. */
export interface CameraState {
  readonly timeSec: number;
  readonly distance: number;
  readonly position: Float64Array;
  readonly tangent: Float64Array;
}

/** A center of interest: the point the camera looks at, given where the camera is. */
export interface CenterOfInterest {
  readonly kind: LookAtKind;
  /** Writes the target for the camera state `at` into `out` and returns it. */
  targetAt(at: CameraState, out: Float64Array): Float64Array;
}

/** Throws unless `motion` is a PathMotion (from createPathMotion); `field` names it. */
export function requireMotion(motion: PathMotion, field: string): PathMotion {
  const m = motion as Partial<PathMotion> | null | undefined;
  if (!m || typeof m.positionAt !== 'function' || typeof m.parameterAt !== 'function' || typeof m.distanceAt !== 'function'
    || !(typeof m.durationSec === 'number' && m.durationSec > 0) || !m.parameterization || typeof m.parameterization.parameterAt !== 'function') {
    throw new InvalidInputError(field, 'must be a PathMotion (from createPathMotion)');
  }
  return motion;
}

/**
 * The center of interest `lookAt` for a camera moving by `motion` along `curve`. 'ahead'
 * measures the distance by the motion's arc-length parameterization (parameterizeByArcLength,
 * inside createPathMotion); past the end of an open path the target runs on along the end
 * tangent, so the camera keeps looking the way it goes; on a closed path it wraps round.
 * 'path' evaluates the other motion at the camera's time, so that motion must last at
 * least as long. Refuses an unknown kind, a point that is not 3 finite numbers, a distance
 * that is not positive, and a target motion that is too short or not a PathMotion.
 */
export function createCenterOfInterest(motion: PathMotion, curve: Curve, lookAt: LookAt | undefined, closed: boolean): CenterOfInterest {
  const spec = lookAt ?? { kind: 'along-path' as const };
  if (!spec || typeof spec !== 'object') throw new InvalidInputError('lookAt', 'must be an object with a kind');
  switch (spec.kind) {
    case 'along-path':
      return {
        kind: 'along-path',
        targetAt: (at, out) => {
          for (let k = 0; k < 3; k++) out[k] = at.position[k]! + at.tangent[k]!;
          return out;
        },
      };
    case 'point': {
      const q = spec.point;
      if (!q || typeof q !== 'object' || q.length !== 3) throw new InvalidInputError('lookAt.point', 'must be a point [x, y, z]');
      const point = Float64Array.from([0, 1, 2], (k) => requireFinite(q[k]!, 'lookAt.point'));
      return { kind: 'point', targetAt: (_, out) => { out.set(point); return out; } };
    }
    case 'path': {
      const other = requireMotion(spec.motion, 'lookAt.motion');
      if (!(other.durationSec >= motion.durationSec)) {
        throw new InvalidInputError('lookAt.motion', `must last at least as long as the camera's motion (${motion.durationSec} s), got ${other.durationSec} s`);
      }
      return { kind: 'path', targetAt: (at, out) => other.positionAt(at.timeSec, out) };
    }
    case 'ahead': {
      const distance = requireFinite(spec.distance, 'lookAt.distance');
      if (!(distance > 0)) throw new InvalidInputError('lookAt.distance', `must be a positive distance along the path, got ${distance}`);
      const byLength = motion.parameterization, length = motion.length;
      const end = curve.point(1, new Float64Array(3)), endDerivative = curve.derivative(1, new Float64Array(3));
      const speed = Math.hypot(endDerivative[0]!, endDerivative[1]!, endDerivative[2]!);
      return {
        kind: 'ahead',
        targetAt: (at, out) => {
          let s = at.distance + distance;
          if (closed) s %= length;
          if (s <= length) return curve.point(byLength.parameterAt(s), out);
          // past the end of an open path: straight on along the end tangent
          const over = (s - length) / (speed > 0 ? speed : 1);
          const t = speed > 0 ? endDerivative : at.tangent;
          for (let k = 0; k < 3; k++) out[k] = end[k]! + over * t[k]!;
          return out;
        },
      };
    }
    default:
      throw new InvalidInputError('lookAt.kind', `must be one of ${LOOK_AT_KINDS.join(', ')}, got ${String((spec as { kind?: unknown }).kind)}`);
  }
}
