import { z } from 'zod';
import { FRAME_METHODS, LOOK_AT_KINDS } from '../../engine/index';
import { finite, idSchema, nonZeroVec3, refineUniqueIds, vec3 } from './common';

export const targetKeySchema = z.object({ id: idSchema, position: vec3 });

/** A camera flying the path of the object it rides, with that object's timing. */
export const cameraSchema = z.object({
  id: idSchema,
  name: z.string().max(200),
  /** The object whose path and speed the camera flies. */
  rides: idSchema,
  /** How the camera's up turns along the path (the engine's frame methods). */
  orientation: z.enum(FRAME_METHODS as [typeof FRAME_METHODS[number], ...typeof FRAME_METHODS[number][]]),
  /** Where it looks: along the path, at a point, at a target moving along a second path, or a distance ahead. */
  lookAt: z.object({
    kind: z.enum(LOOK_AT_KINDS as [typeof LOOK_AT_KINDS[number], ...typeof LOOK_AT_KINDS[number][]]),
    point: vec3,
    /** For 'ahead': how far ahead along the path, in scene units. */
    distance: finite.refine((d) => d > 0, 'must be a positive distance'),
    /** For 'path': the keys of the path the target travels, in the same time and with the same ease. */
    path: z.array(targetKeySchema),
  }).superRefine((look, ctx) => refineUniqueIds(look.path, ctx, ['path'])),
  /** World up for 'world-up' and 'incremental-up', and where every method starts its up. */
  up: nonZeroVec3,
  /** Roll into turns: scale times curvature, kept under the limit, smoothed over a distance. */
  bank: z.object({
    scale: finite.refine((x) => x >= 0 && x <= 1000, 'must lie in [0, 1000]'),
    limitDeg: finite.refine((x) => x > 0 && x <= 90, 'must lie in (0, 90]'),
    smoothing: finite.refine((x) => x >= 0, 'must not be negative'),
  }),
  /** Vertical field of view, degrees. */
  fovDeg: finite.refine((x) => x >= 5 && x <= 150, 'must lie in [5, 150]'),
});

export type CameraDoc = z.infer<typeof cameraSchema>;
export type TargetKey = z.infer<typeof targetKeySchema>;
