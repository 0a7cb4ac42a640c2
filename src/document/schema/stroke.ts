import { z } from 'zod';
import { coordinate, finite, idSchema } from './common';

/** How a drawn stroke is smoothed before keys are fitted to it (the engine's paths/ smoothers). */
export const SMOOTHING_METHODS = ['none', 'average', 'cubic', 'convolution'] as const;
export const SMOOTHING_KERNELS = ['box', 'tent', 'gaussian'] as const;
/** The most points a stroke keeps (a long drawing at the pointer's rate is a few thousand). */
export const MAX_STROKE_POINTS = 20_000;

const positive = finite.refine((x) => x > 0, 'must be positive');

export const smoothingSchema = z.object({
  method: z.enum(SMOOTHING_METHODS),
  /** For convolution: the kernel, and its half-width in scene units (along the stroke). */
  kernel: z.enum(SMOOTHING_KERNELS),
  width: positive.refine((x) => x <= 1e4, 'must be at most 10 000'),
  /** Passes of the smoother (each from the points the last one left). */
  iterations: z.number().int('must be a whole number').min(1).max(50),
  /** The cubic smoother's ends: the chapter's parabolic estimates, or kept where they are. */
  ends: z.enum(['parabolic', 'fixed']),
});

/**
 * A path drawn by hand (the chapter's digitized path): the pointer's points as recorded and
 * when (so the speed can come from the drawing too), how it is smoothed, and how closely
 * the keys fitted to it follow the smoothed points. The drawing stays as it was drawn; its
 * path's keys are what the animator edits afterwards.
 */
export const strokeSchema = z.object({
  id: idSchema,
  name: z.string().max(200),
  /** The path its keys were fitted into. */
  pathId: idSchema,
  /** 3 numbers a point, as drawn. */
  points: z.array(coordinate).max(3 * MAX_STROKE_POINTS, `must have at most ${MAX_STROKE_POINTS} points`)
    .refine((p) => p.length % 3 === 0 && p.length >= 6, 'must hold 3 numbers a point, at least 2 points'),
  /** Seconds from the first point, one a point, never decreasing. */
  timesSec: z.array(finite.refine((t) => t >= 0, 'must not be negative')),
  smoothing: smoothingSchema,
  /** The farthest the fitted curve may pass from a smoothed point, in scene units. */
  tolerance: positive,
  /** Key times from the drawing's timing (the motion keeps the speed it was drawn with). */
  speedFromDrawing: z.boolean(),
}).superRefine((s, ctx) => {
  if (s.timesSec.length !== s.points.length / 3) ctx.addIssue({ code: 'custom', path: ['timesSec'], message: `must hold one time a point (${s.points.length / 3}), got ${s.timesSec.length}` });
  const back = s.timesSec.findIndex((t, i) => i > 0 && t < s.timesSec[i - 1]!);
  if (back >= 0) ctx.addIssue({ code: 'custom', path: ['timesSec', back], message: 'must not be earlier than the time before it' });
});

export type StrokeDoc = z.infer<typeof strokeSchema>;
export type SmoothingDoc = z.infer<typeof smoothingSchema>;
export type SmoothingMethod = (typeof SMOOTHING_METHODS)[number];
