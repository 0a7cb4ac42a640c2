import { z } from 'zod';
import { SHAPE_SAMPLES } from '../meshes/shapeSamples';
import { idSchema, nonZeroVec3, unit, vec3 } from './common';
import { importedMeshSchema } from './mesh';

/**
 * How a solid's shapes are given one topology (the chapter's "Object Interpolation"):
 * 'blend' for shapes that share one already (vertex by vertex, blend-shape targets by
 * weight), 'radial' rays from a kernel point, 'axial' slices along an axis, 'sphere' the
 * Kent-Carlson-Parent merge on the sphere, 'sheets' recursive sheets.
 */
export const SOLID_METHODS = ['blend', 'radial', 'axial', 'sphere', 'sheets'] as const;
export type SolidMethod = (typeof SOLID_METHODS)[number];
/** The most shapes a solid interpolates through, and the most blend-shape weights. */
export const MAX_SOLID_SOURCES = 8;
export const MAX_SOLID_WEIGHTS = 16;
/** How the in-between runs through three or more key shapes (createShapeSequence's temporal). */
export const SOLID_TEMPORALS = ['linear', 'catmull-rom'] as const;
export type SolidTemporal = (typeof SOLID_TEMPORALS)[number];

/**
 * Where each shape is a key along t: entry k is shape k's (null or missing: automatic, the
 * first at 0, the last at 1, the ones between evenly between their set neighbours).
 */
export function resolveKeyTimes(keyTimes: ReadonlyArray<number | null>, count: number): number[] {
  const times: Array<number | null> = Array.from({ length: count }, (_, k) => keyTimes[k] ?? null);
  if (count === 1) return [times[0] ?? 0];
  if (times[0] === null) times[0] = 0;
  if (times[count - 1] === null) times[count - 1] = 1;
  for (let k = 1; k < count; k++) {
    if (times[k] !== null) continue;
    let j = k;
    while (times[j] === null) j++;
    const from = times[k - 1]!, to = times[j]!;
    for (let i = k; i < j; i++) times[i] = from + ((to - from) * (i - k + 1)) / (j - k + 1);
  }
  return times as number[];
}

const whole = (min: number, max: number) => z.number().int('must be a whole number').min(min, `must be at least ${min}`).max(max, `must be at most ${max}`);

/** Where a shape comes from, with its kernel point and axis (null: the sample's own, or found). */
export const solidSourceSchema = z.discriminatedUnion('kind', [
  /** One of the shape samples (meshes/shapeSamples.ts), rebuilt from its name and detail. */
  z.object({ kind: z.literal('sample'), sample: z.enum(SHAPE_SAMPLES), detail: whole(1, 6) }),
  importedMeshSchema,
]);

/** A shape of the solid: its mesh, and the center and axis the radial, axial and sphere methods use (null: automatic). */
export const solidShapeSchema = z.object({
  source: solidSourceSchema,
  center: vec3.nullable(),
  axis: z.array(vec3).min(2, 'must have at least 2 points').max(64, 'must have at most 64 points').nullable(),
  /** Where the axial slices' ray 0 points (made perpendicular to the axis); null: the chapter's default direction. */
  orientation: nonZeroVec3.nullable().default(null),
});

/**
 * A 3D shape interpolation: two or more shapes (one for blend shapes alone), the method that
 * gives them one topology and its options (rays for radial, slices and rays a slice for
 * axial), `t` the place along the shapes (0 the first, 1 the last; keyable), and `weights` of
 * the first shape's blend-shape targets (keyable, `weights.0`).
 */
export const solidSchema = z.object({
  id: idSchema,
  name: z.string().max(200),
  shapes: z.array(solidShapeSchema).min(1, 'must hold at least one shape').max(MAX_SOLID_SOURCES, `must hold at most ${MAX_SOLID_SOURCES} shapes`),
  method: z.enum(SOLID_METHODS),
  latitudes: whole(2, 256),
  longitudes: whole(3, 512),
  slices: whole(2, 256),
  rays: whole(3, 512),
  t: unit,
  weights: z.array(unit).max(MAX_SOLID_WEIGHTS, `must have at most ${MAX_SOLID_WEIGHTS} weights`),
  /** Shape k's place along t (resolveKeyTimes; null: automatic); files before key times have none, all automatic. */
  keyTimes: z.array(unit.nullable()).max(MAX_SOLID_SOURCES, `must have at most ${MAX_SOLID_SOURCES} key times`).default([]),
  /** Through three or more keys: 'catmull-rom' (C1 in t) or 'linear' (key to key). */
  temporal: z.enum(SOLID_TEMPORALS).default('catmull-rom'),
}).superRefine((solid, ctx) => {
  if (solid.keyTimes.length > solid.shapes.length) {
    ctx.addIssue({ code: 'custom', path: ['keyTimes'], message: `must have at most one key time a shape (${solid.shapes.length})` });
  } else {
    const times = resolveKeyTimes(solid.keyTimes, solid.shapes.length);
    for (let k = 1; k < times.length; k++) {
      if (!(times[k]! > times[k - 1]!)) {
        ctx.addIssue({ code: 'custom', path: ['keyTimes', k], message: `(${+times[k]!.toFixed(3)}) must come after shape ${k}'s (${+times[k - 1]!.toFixed(3)}): the keys run in their order along t` });
        break;
      }
    }
  }
  if (solid.method !== 'blend' && solid.shapes.length < 2) {
    ctx.addIssue({ code: 'custom', path: ['shapes'], message: `must hold two shapes or more for the ${solid.method} method (one is enough for blend shapes alone)` });
  }
  if ((solid.method === 'sphere' || solid.method === 'sheets') && solid.shapes.length > 2) {
    ctx.addIssue({ code: 'custom', path: ['shapes'], message: `must hold exactly two shapes for the ${solid.method} method (it merges a pair)` });
  }
});

export type SolidSource = z.infer<typeof solidSourceSchema>;
export type SolidShapeDoc = z.infer<typeof solidShapeSchema>;
export type SolidDoc = z.infer<typeof solidSchema>;
