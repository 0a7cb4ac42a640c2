import { z } from 'zod';
import { CURVE_KINDS, FRAME_METHODS, LOOK_AT_KINDS, QUATERNION_METHODS } from '../engine/index';

/** The version this editor writes. Older files are migrated on load (see migrations.ts). */
export const PROJECT_VERSION = 3;

const finite = z.number().refine(Number.isFinite, 'must be a finite number');
/** Scene coordinates stay within a million units: far beyond any shot, far below overflow. */
export const MAX_COORDINATE = 1e6;
const coordinate = finite.refine((x) => Math.abs(x) <= MAX_COORDINATE, `must lie within ±${MAX_COORDINATE}`);
const vec3 = z.tuple([coordinate, coordinate, coordinate]);
/** Kochanek-Bartels parameters live in [-1, 1]. */
const shape = finite.refine((x) => x >= -1 && x <= 1, 'must lie in [-1, 1]');

export const pathKeySchema = z.object({
  position: vec3,
  /** Hermite / Bezier tangent dP/dv at the key; null means automatic (the Catmull-Rom tangent). */
  tangent: vec3.nullable(),
  /** Kochanek-Bartels parameters of this key. */
  tension: shape,
  continuity: shape,
  bias: shape,
});

export const pathSchema = z.object({
  kind: z.enum(CURVE_KINDS as [typeof CURVE_KINDS[number], ...typeof CURVE_KINDS[number][]]),
  /** Knot spacing for Catmull-Rom (all three) and blended parabolas (uniform or chordal). */
  parameterization: z.enum(['uniform', 'centripetal', 'chordal']),
  /** Closes Catmull-Rom and Kochanek-Bartels paths into a loop. */
  closed: z.boolean(),
  keys: z.array(pathKeySchema),
});

export const EASE_PRESETS = ['linear', 'sine', 'sine-piecewise', 'cubic', 'constant-acceleration'] as const;

const unit = finite.refine((x) => x >= 0 && x <= 1, 'must lie in [0, 1]');
const pair = z.tuple([finite, finite]);

export const timingSchema = z.object({
  durationSec: finite.refine((x) => x > 0, 'must be positive'),
  /** Which of the three ways of controlling speed drives the motion. */
  mode: z.enum(['preset', 'distance-time', 'velocity-time']),
  preset: z.object({
    kind: z.enum(EASE_PRESETS),
    k1: unit, k2: unit, t1: unit, t2: unit,
  }),
  /** Normalized (t, s) keys of the distance-time curve, from (0, 0) to (1, 1). */
  distanceKeys: z.array(pair).min(2),
  /** Normalized (t, v) keys of the velocity-time curve; v is a relative speed. */
  velocityKeys: z.array(pair).min(2),
}).superRefine((timing, ctx) => {
  const { preset, distanceKeys, velocityKeys } = timing;
  // refinements run even when .min(2) failed: the lists may be empty here
  if (distanceKeys.length < 2 || velocityKeys.length < 2) return;
  if (preset.k2 < preset.k1) ctx.addIssue({ code: 'custom', path: ['preset', 'k2'], message: 'must not be less than k1' });
  if (preset.t2 < preset.t1) ctx.addIssue({ code: 'custom', path: ['preset', 't2'], message: 'must not be less than t1' });
  const first = distanceKeys[0]!, last = distanceKeys[distanceKeys.length - 1]!;
  if (first[0] !== 0 || first[1] !== 0) ctx.addIssue({ code: 'custom', path: ['distanceKeys', 0], message: 'must be [0, 0]' });
  if (last[0] !== 1 || last[1] !== 1) ctx.addIssue({ code: 'custom', path: ['distanceKeys', distanceKeys.length - 1], message: 'must be [1, 1]' });
  distanceKeys.forEach(([t, s], i) => {
    if (i === 0) return;
    const [tBefore, sBefore] = distanceKeys[i - 1]!;
    if (!(t > tBefore)) ctx.addIssue({ code: 'custom', path: ['distanceKeys', i, 0], message: 'goes back in time' });
    if (s < sBefore) ctx.addIssue({ code: 'custom', path: ['distanceKeys', i, 1], message: 'goes back in distance (needs negative speed)' });
  });
  velocityKeys.forEach(([t, v], i) => {
    if (t < 0 || t > 1) ctx.addIssue({ code: 'custom', path: ['velocityKeys', i, 0], message: 'must lie in [0, 1]' });
    if (i > 0 && !(t > velocityKeys[i - 1]![0])) ctx.addIssue({ code: 'custom', path: ['velocityKeys', i, 0], message: 'goes back in time' });
    if (v < 0) ctx.addIssue({ code: 'custom', path: ['velocityKeys', i, 1], message: 'is a negative speed' });
  });
  if (velocityKeys[0]![0] !== 0 || velocityKeys[velocityKeys.length - 1]![0] !== 1) {
    ctx.addIssue({ code: 'custom', path: ['velocityKeys'], message: 'must run from t = 0 to t = 1' });
  }
});

/** A unit quaternion [x, y, z, w]; files may carry rounding, so within 1e-6 of unit length. */
const unitQuat = z.tuple([finite, finite, finite, finite])
  .refine((q) => Math.abs(Math.hypot(...q) - 1) <= 1e-6, 'must be a unit quaternion [x, y, z, w]');

export const ROTATION_TIMINGS = ['keys', 'even', 'path-ease'] as const;

export const rotationSchema = z.object({
  /** How orientation moves between keys (the engine's createQuaternionSpline methods). */
  method: z.enum(QUATERNION_METHODS as [typeof QUATERNION_METHODS[number], ...typeof QUATERNION_METHODS[number][]]),
  /** 'keys': each key at its time; 'even': constant angular speed over the motion; 'path-ease': the angle turned follows the speed control's ease. */
  timing: z.enum(ROTATION_TIMINGS),
  /** Orientation keys in time; none means the object faces along the path. */
  keys: z.array(z.object({ timeSec: finite.refine((t) => t >= 0, 'must not be negative'), q: unitQuat })),
}).superRefine((rotation, ctx) => {
  rotation.keys.forEach((key, i) => {
    if (i > 0 && !(key.timeSec > rotation.keys[i - 1]!.timeSec)) {
      ctx.addIssue({ code: 'custom', path: ['keys', i, 'timeSec'], message: 'must be later than the key before' });
    }
  });
});

const nonZero = vec3.refine((v) => Math.hypot(...v) > 0, 'must not be the zero vector');

export const cameraSchema = z.object({
  /** How the camera's up turns along the path (the engine's frame methods). */
  orientation: z.enum(FRAME_METHODS as [typeof FRAME_METHODS[number], ...typeof FRAME_METHODS[number][]]),
  /** Where it looks: along the path, at a point, at a target moving along a second path, or a distance ahead. */
  lookAt: z.object({
    kind: z.enum(LOOK_AT_KINDS as [typeof LOOK_AT_KINDS[number], ...typeof LOOK_AT_KINDS[number][]]),
    point: vec3,
    /** For 'ahead': how far ahead along the path, in scene units. */
    distance: finite.refine((d) => d > 0, 'must be a positive distance'),
    /** For 'path': the keys of the path the target travels, in the same time and with the same ease. */
    path: z.array(vec3),
  }),
  /** World up for 'world-up' and 'incremental-up', and where every method starts its up. */
  up: nonZero,
  /** Roll into turns: scale times curvature, kept under the limit, smoothed over a distance. */
  bank: z.object({
    scale: finite.refine((x) => x >= 0 && x <= 1000, 'must lie in [0, 1000]'),
    limitDeg: finite.refine((x) => x > 0 && x <= 90, 'must lie in (0, 90]'),
    smoothing: finite.refine((x) => x >= 0, 'must not be negative'),
  }),
  /** Vertical field of view, degrees. */
  fovDeg: finite.refine((x) => x >= 5 && x <= 150, 'must lie in [5, 150]'),
});

export const projectSchema = z.object({
  version: z.literal(PROJECT_VERSION),
  name: z.string().max(200),
  /** Frames per second; fractional rates (23.976, 29.97) are allowed. */
  fps: finite.refine((x) => x >= 1 && x <= 240, 'must lie in [1, 240]'),
  path: pathSchema,
  timing: timingSchema,
  rotation: rotationSchema,
  camera: cameraSchema,
});

export type Vec3 = [number, number, number];
export type PathKey = z.infer<typeof pathKeySchema>;
export type PathDoc = z.infer<typeof pathSchema>;
export type TimingDoc = z.infer<typeof timingSchema>;
export type EasePreset = (typeof EASE_PRESETS)[number];
export type RotationDoc = z.infer<typeof rotationSchema>;
export type RotationKey = RotationDoc['keys'][number];
export type Quat = [number, number, number, number];
export type CameraDoc = z.infer<typeof cameraSchema>;
export type Project = z.infer<typeof projectSchema>;
