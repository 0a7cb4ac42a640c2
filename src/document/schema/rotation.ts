import { z } from 'zod';
import { QUATERNION_METHODS } from '../../engine/index';
import { finite, idSchema, refineUniqueIds } from './common';

/** A unit quaternion [x, y, z, w]; files may carry rounding, so within 1e-6 of unit length. */
const unitQuat = z.tuple([finite, finite, finite, finite])
  .refine((q) => Math.abs(Math.hypot(...q) - 1) <= 1e-6, 'must be a unit quaternion [x, y, z, w]');

export const ROTATION_TIMINGS = ['keys', 'even', 'path-ease'] as const;

export const rotationKeySchema = z.object({ id: idSchema, timeSec: finite.refine((t) => t >= 0, 'must not be negative'), q: unitQuat });

/** Orientation keys of an object in time, and how it turns between them. */
export const rotationSchema = z.object({
  /** How orientation moves between keys (the engine's createQuaternionSpline methods). */
  method: z.enum(QUATERNION_METHODS as [typeof QUATERNION_METHODS[number], ...typeof QUATERNION_METHODS[number][]]),
  /** 'keys': each key at its time; 'even': constant angular speed over the motion; 'path-ease': the angle turned follows the speed control's ease. */
  timing: z.enum(ROTATION_TIMINGS),
  /** Orientation keys in time; none means the object faces along the path. */
  keys: z.array(rotationKeySchema),
}).superRefine((rotation, ctx) => {
  refineUniqueIds(rotation.keys, ctx, ['keys']);
  rotation.keys.forEach((key, i) => {
    if (i > 0 && !(key.timeSec > rotation.keys[i - 1]!.timeSec)) {
      ctx.addIssue({ code: 'custom', path: ['keys', i, 'timeSec'], message: 'must be later than the key before' });
    }
  });
});

export type RotationDoc = z.infer<typeof rotationSchema>;
export type RotationKey = RotationDoc['keys'][number];
