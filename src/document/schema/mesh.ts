import { z } from 'zod';
import { MAX_DETAIL, MESH_SAMPLES } from '../meshes/samples';
import { coordinate, idSchema } from './common';

/**
 * The most vertices a mesh kept in the project may have: its positions are saved with the
 * project (plain JSON, about 25 bytes a number), and every edit of the stack deforms all of
 * them again. A larger file is refused at import, in words, before it is parsed in full.
 */
export const MAX_MESH_VERTICES = 150_000;

const vertexIndex = z.number().int('must be a whole number').nonnegative('must not be negative');

/** A mesh the user imported (OBJ or glTF), kept in the project: 3 numbers a vertex, 3 indices a triangle. */
export const importedMeshSchema = z.object({
  kind: z.literal('imported'),
  fileName: z.string().max(200),
  positions: z.array(coordinate).max(3 * MAX_MESH_VERTICES, `must have at most ${MAX_MESH_VERTICES} vertices`)
    .refine((p) => p.length % 3 === 0 && p.length >= 9, 'must hold 3 numbers a vertex, at least 3 vertices'),
  indices: z.array(vertexIndex).refine((i) => i.length % 3 === 0 && i.length >= 3, 'must hold 3 vertex indices a triangle, at least one triangle'),
}).superRefine((source, ctx) => {
  const count = source.positions.length / 3;
  const bad = source.indices.findIndex((i) => i >= count);
  if (bad >= 0) ctx.addIssue({ code: 'custom', path: ['indices', bad], message: `names vertex ${source.indices[bad]}, but there are ${count}` });
});

export const meshSourceSchema = z.discriminatedUnion('kind', [
  /** One of the project's own procedural meshes (meshes/samples.ts), rebuilt from its name. */
  z.object({
    kind: z.literal('sample'),
    sample: z.enum(MESH_SAMPLES),
    detail: z.number().int('must be a whole number').min(1).max(MAX_DETAIL),
  }),
  importedMeshSchema,
]);

/** A mesh to deform: where its vertices come from, and its deformer stack (ids of `deformers`, applied in this order). */
export const meshSchema = z.object({
  id: idSchema,
  name: z.string().max(200),
  source: meshSourceSchema,
  stack: z.array(idSchema).refine((ids) => new Set(ids).size === ids.length, 'names a deformer twice'),
  /**
   * The chapter's other animated FFD: the mesh carried rigidly along an object's path (its
   * speed control included) through lattices that stay where they are, deforming as it goes;
   * null: the mesh stays where it is made.
   */
  travel: z.object({ objectId: idSchema }).nullable().default(null),
});

export type MeshSource = z.infer<typeof meshSourceSchema>;
export type MeshDoc = z.infer<typeof meshSchema>;
