import { z } from 'zod';
import { cameraSchema } from './camera';
import { finite, idSchema, recordsOf } from './common';
import { objectSchema } from './object';
import { pathSchema } from './path';

/** The version this editor writes. Older files are migrated on load (see migrations/). */
export const PROJECT_VERSION = 4;

/**
 * A family whose records have not landed yet (avars, deformers, lattices, morphs): an empty
 * collection now, so files written today already have the place where they will go.
 */
const reserved = z.record(idSchema, z.never());

export const projectSchema = z.object({
  version: z.literal(PROJECT_VERSION),
  name: z.string().max(200),
  /** Frames per second; fractional rates (23.976, 29.97) are allowed. */
  fps: finite.refine((x) => x >= 1 && x <= 240, 'must lie in [1, 240]'),
  /** How long the scene plays; every motion spans it. */
  durationSec: finite.refine((x) => x > 0, 'must be positive'),
  objects: recordsOf(objectSchema),
  paths: recordsOf(pathSchema),
  cameras: recordsOf(cameraSchema),
  tracks: reserved,
  deformers: reserved,
  lattices: reserved,
  morphs: reserved,
}).superRefine((project, ctx) => {
  for (const object of Object.values(project.objects)) {
    if (object.pathId !== null && !project.paths[object.pathId]) {
      ctx.addIssue({ code: 'custom', path: ['objects', object.id, 'pathId'], message: `names no path ("${object.pathId}")` });
    }
  }
  for (const camera of Object.values(project.cameras)) {
    if (!project.objects[camera.rides]) ctx.addIssue({ code: 'custom', path: ['cameras', camera.id, 'rides'], message: `names no object ("${camera.rides}")` });
  }
});

export type Project = z.infer<typeof projectSchema>;
