import { z } from 'zod';
import { EULER_ORDERS, QUATERNION_METHODS, type QuaternionMethod } from '../../engine/index';
import { finite, idSchema, refineUniqueIds } from './common';

/** How orientation moves between keys: a quaternion spline, or the Euler channels each on its own. */
export const ROTATION_METHODS = [...QUATERNION_METHODS, 'euler'] as const satisfies readonly (QuaternionMethod | 'euler')[];
export type RotationMethod = QuaternionMethod | 'euler';

/** A unit quaternion [x, y, z, w]; files may carry rounding, so within 1e-6 of unit length. */
const unitQuat = z.tuple([finite, finite, finite, finite])
  .refine((q) => Math.abs(Math.hypot(...q) - 1) <= 1e-6, 'must be a unit quaternion [x, y, z, w]');

export const ROTATION_TIMINGS = ['keys', 'even', 'path-ease'] as const;

const degrees = finite.refine((x) => Math.abs(x) <= 36000, 'must lie within ±36000 degrees');

export const rotationKeySchema = z.object({
  id: idSchema,
  timeSec: finite.refine((t) => t >= 0, 'must not be negative'),
  q: unitQuat,
  /**
   * The Euler angles typed for this key, degrees in the track's order, or null: the 'euler'
   * method interpolates these (so 0 to 360 spins once), and a null key reads its angles from
   * q nearest the key before. q is always the orientation they give.
   */
  euler: z.tuple([degrees, degrees, degrees]).nullable(),
});

/** Orientation keys of an object in time, and how it turns between them. */
export const rotationSchema = z.object({
  /** How orientation moves between keys (the engine's createQuaternionSpline methods). */
  method: z.enum(ROTATION_METHODS),
  /** The order the keys' Euler angles are in (what 'euler' interpolates, and what the panel types). */
  eulerOrder: z.enum(EULER_ORDERS as [typeof EULER_ORDERS[number], ...typeof EULER_ORDERS[number][]]),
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
