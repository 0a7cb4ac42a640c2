import { z } from 'zod';
import { finite, idSchema, refineUniqueIds, unit } from './common';

export const EASE_PRESETS = ['linear', 'sine', 'sine-piecewise', 'cubic', 'constant-acceleration'] as const;

const distanceKey = z.object({ id: idSchema, t: finite, s: finite });
const velocityKey = z.object({ id: idSchema, t: finite, v: finite });

/**
 * How fast an object travels its path (the chapter's speed control): an ease preset, a
 * distance-time curve through (t, s) keys, or a velocity-time curve through (t, v) keys,
 * all in normalized time over the project's duration.
 */
export const timingSchema = z.object({
  /**
   * Which way of controlling speed drives the motion: an ease, distance keys, velocity keys,
   * or the times on the path's own keys (as position keys with times in Blender or After Effects).
   */
  mode: z.enum(['preset', 'distance-time', 'velocity-time', 'key-times']),
  preset: z.object({
    kind: z.enum(EASE_PRESETS),
    k1: unit, k2: unit, t1: unit, t2: unit,
  }),
  /** Normalized (t, s) keys of the distance-time curve, from (0, 0) to (1, 1). */
  distanceKeys: z.array(distanceKey).min(2),
  /**
   * How the distance curve is sloped at its keys: 'harmonic' (Fritsch-Carlson / Butland,
   * the monotone default) or 'parabolic' (the parabola through each key and its neighbours,
   * limited as Hyman 1983 does, exact on an ease from rest); the speeds at t = 0 and t = 1
   * (ds/dt, normalized) or null for the rule's own.
   */
  distanceSlopes: z.object({
    interior: z.enum(['harmonic', 'parabolic']),
    start: finite.refine((x) => x >= 0, 'must not be negative').nullable(),
    end: finite.refine((x) => x >= 0, 'must not be negative').nullable(),
  }),
  /** Normalized (t, v) keys of the velocity-time curve; v is a relative speed. */
  velocityKeys: z.array(velocityKey).min(2),
}).superRefine((timing, ctx) => {
  const { preset, distanceKeys, velocityKeys } = timing;
  // refinements run even when .min(2) failed: the lists may be empty here
  if (distanceKeys.length < 2 || velocityKeys.length < 2) return;
  refineUniqueIds(distanceKeys, ctx, ['distanceKeys']);
  refineUniqueIds(velocityKeys, ctx, ['velocityKeys']);
  if (preset.k2 < preset.k1) ctx.addIssue({ code: 'custom', path: ['preset', 'k2'], message: 'must not be less than k1' });
  if (preset.t2 < preset.t1) ctx.addIssue({ code: 'custom', path: ['preset', 't2'], message: 'must not be less than t1' });
  const first = distanceKeys[0]!, last = distanceKeys[distanceKeys.length - 1]!;
  if (first.t !== 0 || first.s !== 0) ctx.addIssue({ code: 'custom', path: ['distanceKeys', 0], message: 'must be at t = 0, s = 0' });
  if (last.t !== 1 || last.s !== 1) ctx.addIssue({ code: 'custom', path: ['distanceKeys', distanceKeys.length - 1], message: 'must be at t = 1, s = 1' });
  distanceKeys.forEach(({ t, s }, i) => {
    if (i === 0) return;
    const before = distanceKeys[i - 1]!;
    if (!(t > before.t)) ctx.addIssue({ code: 'custom', path: ['distanceKeys', i, 't'], message: 'goes back in time' });
    if (s < before.s) ctx.addIssue({ code: 'custom', path: ['distanceKeys', i, 's'], message: 'goes back in distance (needs negative speed)' });
  });
  velocityKeys.forEach(({ t, v }, i) => {
    if (t < 0 || t > 1) ctx.addIssue({ code: 'custom', path: ['velocityKeys', i, 't'], message: 'must lie in [0, 1]' });
    if (i > 0 && !(t > velocityKeys[i - 1]!.t)) ctx.addIssue({ code: 'custom', path: ['velocityKeys', i, 't'], message: 'goes back in time' });
    if (v < 0) ctx.addIssue({ code: 'custom', path: ['velocityKeys', i, 'v'], message: 'is a negative speed' });
  });
  if (velocityKeys[0]!.t !== 0 || velocityKeys[velocityKeys.length - 1]!.t !== 1) {
    ctx.addIssue({ code: 'custom', path: ['velocityKeys'], message: 'must run from t = 0 to t = 1' });
  }
});

export type TimingDoc = z.infer<typeof timingSchema>;
export type EasePreset = (typeof EASE_PRESETS)[number];
export type DistanceKey = z.infer<typeof distanceKey>;
export type VelocityKey = z.infer<typeof velocityKey>;
export type TimingKeyList = 'distanceKeys' | 'velocityKeys';
