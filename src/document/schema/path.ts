import { z } from 'zod';
import { CURVE_KINDS } from '../../engine/index';
import { finite, idSchema, refineUniqueIds, vec3 } from './common';

/** Kochanek-Bartels parameters live in [-1, 1]. */
const shape = finite.refine((x) => x >= -1 && x <= 1, 'must lie in [-1, 1]');

export const pathKeySchema = z.object({
  id: idSchema,
  position: vec3,
  /** Hermite / Bezier tangent dP/dv at the key; null means automatic (the Catmull-Rom tangent). */
  tangent: vec3.nullable(),
  /** Kochanek-Bartels parameters of this key. */
  tension: shape,
  continuity: shape,
  bias: shape,
  /**
   * When the object is at this key, or null: with the timing's 'key-times' mode the motion's
   * distance-time curve runs through (time, arc length at the key) for every timed key.
   */
  timeSec: finite.refine((t) => t >= 0, 'must not be negative').nullable(),
});

/** A motion path: its keys in order along it, and the curve kind through them. */
export const pathSchema = z.object({
  id: idSchema,
  name: z.string().max(200),
  kind: z.enum(CURVE_KINDS as [typeof CURVE_KINDS[number], ...typeof CURVE_KINDS[number][]]),
  /** Knot spacing for Catmull-Rom (all three) and blended parabolas (uniform or chordal). */
  parameterization: z.enum(['uniform', 'centripetal', 'chordal']),
  /** Closes Catmull-Rom and Kochanek-Bartels paths into a loop. */
  closed: z.boolean(),
  keys: z.array(pathKeySchema),
}).superRefine((path, ctx) => {
  refineUniqueIds(path.keys, ctx, ['keys']);
  // timed keys are reached in path order: a later key is never timed earlier
  let last = -Infinity;
  path.keys.forEach((key, i) => {
    if (key.timeSec === null) return;
    if (!(key.timeSec > last)) ctx.addIssue({ code: 'custom', path: ['keys', i, 'timeSec'], message: 'must be later than the timed key before it' });
    last = key.timeSec;
  });
});

export type PathKey = z.infer<typeof pathKeySchema>;
export type PathDoc = z.infer<typeof pathSchema>;
