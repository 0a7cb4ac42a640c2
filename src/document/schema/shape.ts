import { z } from 'zod';
import { coordinate, finite, idSchema, refineUniqueIds } from './common';

/** The most points a shape key's outline keeps. */
export const MAX_SHAPE_POINTS = 5000;

export const shapeKeySchema = z.object({
  id: idSchema,
  timeSec: finite.refine((t) => t >= 0, 'must not be negative'),
  /** The outline drawn at this time: 2 numbers (x, y) a point. */
  points: z.array(coordinate).max(2 * MAX_SHAPE_POINTS, `must have at most ${MAX_SHAPE_POINTS} points`)
    .refine((p) => p.length % 2 === 0 && p.length >= 6, 'must hold 2 numbers a point, at least 3 points'),
});

/**
 * A 2D shape that changes outline over time (the chapter's keyframed curves, the egg that
 * splats against a wall): outlines drawn at key times, any number of points each, put in
 * correspondence by arc length and each corresponding point carried through the key times.
 */
export const shapeSchema = z.object({
  id: idSchema,
  name: z.string().max(200),
  /** Whether the outlines close on themselves (a blob) or are open lines (a tail, a hair). */
  closed: z.boolean(),
  /** How each corresponding point moves between the key times. */
  temporal: z.enum(['linear', 'catmull-rom']),
  keys: z.array(shapeKeySchema),
}).superRefine((shape, ctx) => {
  refineUniqueIds(shape.keys, ctx, ['keys']);
  shape.keys.forEach((key, i) => {
    if (i > 0 && !(key.timeSec > shape.keys[i - 1]!.timeSec)) ctx.addIssue({ code: 'custom', path: ['keys', i, 'timeSec'], message: 'must be later than the key before it' });
  });
});

export type ShapeDoc = z.infer<typeof shapeSchema>;
export type ShapeKeyDoc = z.infer<typeof shapeKeySchema>;
