import { z } from 'zod';
import { idSchema } from './common';
import { rotationSchema } from './rotation';
import { timingSchema } from './timing';

export const OBJECT_KINDS = ['plane'] as const;

/**
 * Something animated: today the plane that flies a path, with its speed along it and its
 * orientation keys (meshes and images join as their families land).
 */
export const objectSchema = z.object({
  id: idSchema,
  name: z.string().max(200),
  kind: z.enum(OBJECT_KINDS),
  /** The path it travels (a key of `paths`), or null: it stays at the origin. */
  pathId: idSchema.nullable(),
  timing: timingSchema,
  rotation: rotationSchema,
});

export type ObjectDoc = z.infer<typeof objectSchema>;
export type ObjectKind = (typeof OBJECT_KINDS)[number];
