import { z } from 'zod';
import { cameraSchema } from './camera';
import { deformerSchema } from './deformer';
import { meshSchema } from './mesh';
import { morphSchema } from './morph';
import { finite, idSchema, recordsOf } from './common';
import { objectSchema } from './object';
import { pathSchema } from './path';
import { shapeSchema } from './shape';
import { solidSchema } from './solid';
import { strokeSchema } from './stroke';
import { trackSchema } from './track';
import { fieldValue } from './fields';

/** The version this editor writes. Older files are migrated on load (see migrations/). */
export const PROJECT_VERSION = 8;

/**
 * A family whose records have not landed yet (lattices): an empty collection now, so files
 * written today already have the place where they will go.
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
  meshes: recordsOf(meshSchema),
  deformers: recordsOf(deformerSchema),
  tracks: recordsOf(trackSchema),
  /** Paths drawn by hand, as drawn (their paths hold the keys fitted to them). */
  strokes: recordsOf(strokeSchema),
  /** 2D shapes keyed as outlines (curve-to-curve keys). */
  shapes: recordsOf(shapeSchema),
  lattices: reserved,
  /** Image morphs: two pictures, a mesh or feature lines, t (issue 13). */
  morphs: recordsOf(morphSchema),
  /** 3D shape interpolations: shapes given one topology by a method, t, blend-shape weights (issue 12). */
  solids: recordsOf(solidSchema),
}).superRefine((project, ctx) => {
  for (const object of Object.values(project.objects)) {
    if (object.pathId !== null && !project.paths[object.pathId]) {
      ctx.addIssue({ code: 'custom', path: ['objects', object.id, 'pathId'], message: `names no path ("${object.pathId}")` });
    }
  }
  for (const camera of Object.values(project.cameras)) {
    if (!project.objects[camera.rides]) ctx.addIssue({ code: 'custom', path: ['cameras', camera.id, 'rides'], message: `names no object ("${camera.rides}")` });
  }
  for (const stroke of Object.values(project.strokes)) {
    if (!project.paths[stroke.pathId]) ctx.addIssue({ code: 'custom', path: ['strokes', stroke.id, 'pathId'], message: `names no path ("${stroke.pathId}")` });
  }
  // every deformer in exactly one mesh's stack
  const owner = new Map<string, string>();
  for (const mesh of Object.values(project.meshes)) {
    mesh.stack.forEach((id, i) => {
      if (!project.deformers[id]) ctx.addIssue({ code: 'custom', path: ['meshes', mesh.id, 'stack', i], message: `names no deformer ("${id}")` });
      else if (owner.has(id)) ctx.addIssue({ code: 'custom', path: ['meshes', mesh.id, 'stack', i], message: `is already in the stack of mesh "${owner.get(id)}"` });
      owner.set(id, mesh.id);
    });
  }
  for (const id of Object.keys(project.deformers)) {
    if (!owner.has(id)) ctx.addIssue({ code: 'custom', path: ['deformers', id], message: 'is in no mesh\'s stack' });
  }
  // a nested lattice's parent is a lattice later in the same stack (children deform first)
  for (const mesh of Object.values(project.meshes)) {
    mesh.stack.forEach((id, i) => {
      const d = project.deformers[id];
      if (d?.kind !== 'lattice' || d.parentId === null) return;
      const at = mesh.stack.indexOf(d.parentId);
      if (at <= i || project.deformers[d.parentId]?.kind !== 'lattice') {
        ctx.addIssue({ code: 'custom', path: ['deformers', id, 'parentId'], message: `must name a lattice after it in its mesh's stack ("${d.parentId}")` });
      }
    });
  }
  // a joined lattice comes just after its partner, a lattice of its own (neither nested nor a parent, joined to nothing else)
  for (const mesh of Object.values(project.meshes)) {
    if (mesh.travel && !project.objects[mesh.travel.objectId]) {
      ctx.addIssue({ code: 'custom', path: ['meshes', mesh.id, 'travel', 'objectId'], message: `names no object ("${mesh.travel.objectId}")` });
    }
    mesh.stack.forEach((id, i) => {
      const d = project.deformers[id];
      if (d?.kind !== 'lattice' || d.join === null) return;
      const partner = project.deformers[d.join.partnerId];
      const where = ['deformers', id, 'join', 'partnerId'];
      const isParent = (x: string) => mesh.stack.some((other) => { const o = project.deformers[other]; return o?.kind === 'lattice' && o.parentId === x; });
      if (mesh.stack[i - 1] !== d.join.partnerId || partner?.kind !== 'lattice') {
        ctx.addIssue({ code: 'custom', path: where, message: `must name the lattice just before it in its mesh's stack ("${d.join.partnerId}")` });
      } else if (partner.join !== null || d.parentId !== null || partner.parentId !== null || isParent(id) || isParent(partner.id)) {
        ctx.addIssue({ code: 'custom', path: where, message: 'must join two lattices of their own (neither nested, nor a parent, nor joined to a third)' });
      }
    });
  }
  // a track animates a number that is there, and no number has two tracks
  const animated = new Set<string>();
  for (const track of Object.values(project.tracks)) {
    const { collection, recordId, field } = track.target;
    const record = project[collection][recordId];
    const where = ['tracks', track.id, 'target'];
    if (!record) ctx.addIssue({ code: 'custom', path: [...where, 'recordId'], message: `names no record of ${collection} ("${recordId}")` });
    else if (typeof fieldValue(record, field) !== 'number') ctx.addIssue({ code: 'custom', path: [...where, 'field'], message: `names no number of ${collection} "${recordId}" ("${field}")` });
    const key = `${collection}/${recordId}/${field}`;
    if (animated.has(key)) ctx.addIssue({ code: 'custom', path: [...where, 'field'], message: `is animated by another track too ("${field}")` });
    animated.add(key);
  }
});

export type Project = z.infer<typeof projectSchema>;
