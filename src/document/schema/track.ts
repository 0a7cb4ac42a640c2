import { z } from 'zod';
import { finite, idSchema, refineUniqueIds } from './common';
import { FIELD_PATH } from './fields';

/**
 * The records whose numbers can be animated: a deformer's, a morph's and a solid's (applied by
 * their own evaluation: a mesh keeps its binding across time, a morph its pictures, a solid its
 * correspondence), a path's and a camera's (applied to the whole record at a time by
 * `projectAt`). An object's speed and orientation are not: their keys are keys in time already
 * (a distance-time key, an orientation key).
 */
export const TRACK_COLLECTIONS = ['deformers', 'paths', 'cameras', 'morphs', 'solids'] as const;

/** The collections whose own evaluation applies their tracks (the rest `projectAt` applies): one list, so a new family says it once. */
export const SELF_APPLIED_COLLECTIONS = ['deformers', 'morphs', 'solids'] as const satisfies readonly (typeof TRACK_COLLECTIONS)[number][];

export const KEY_INTERPOLATIONS = ['constant', 'linear', 'bezier'] as const;
export const HANDLE_TYPES = ['free', 'aligned', 'vector', 'auto', 'auto-clamped'] as const;

const handle = z.tuple([finite, finite]).nullable();

/** A key of an avar: its time and value, how the segment after it interpolates, and its handles (Blender's F-curve keys). */
export const trackKeySchema = z.object({
  id: idSchema,
  timeSec: finite.refine((t) => t >= 0, 'must not be negative'),
  value: finite,
  interpolation: z.enum(KEY_INTERPOLATIONS),
  handleType: z.enum(HANDLE_TYPES),
  /** Offsets (dt in seconds, dv in the value's unit) from the key; null: resolved from the handle type. */
  inHandle: handle,
  outHandle: handle,
});

/**
 * An avar: one number of one record (`field` names it, `points.12` the 13th of a list),
 * keyed over time. Where a track exists the field's own value is what it holds with no
 * track; the track decides the value at every time.
 */
export const trackSchema = z.object({
  id: idSchema,
  target: z.object({
    collection: z.enum(TRACK_COLLECTIONS),
    recordId: idSchema,
    field: z.string().regex(FIELD_PATH, 'must name a number of the record (scaleMax, points.4, keys.k3.position.1)'),
  }),
  keys: z.array(trackKeySchema).min(1, 'must have at least one key'),
}).superRefine((track, ctx) => {
  refineUniqueIds(track.keys, ctx, ['keys']);
  track.keys.forEach((key, i) => {
    if (i > 0 && !(key.timeSec > track.keys[i - 1]!.timeSec)) ctx.addIssue({ code: 'custom', path: ['keys', i, 'timeSec'], message: 'must be later than the key before it' });
  });
});

export type TrackKeyDoc = z.infer<typeof trackKeySchema>;
export type TrackDoc = z.infer<typeof trackSchema>;
export type TrackTarget = TrackDoc['target'];
