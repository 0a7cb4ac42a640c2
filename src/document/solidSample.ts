import { addSolid } from './commands/solid';
import { PROJECT_VERSION, type Project } from './schema/index';

/** A project with no records, 4 seconds at 24 fps, for the #/shape workspace. */
const emptyOne = (name: string): Project => ({
  version: PROJECT_VERSION, name, fps: 24, durationSec: 4,
  objects: {}, paths: {}, cameras: {}, meshes: {}, deformers: {}, tracks: {}, strokes: {}, shapes: {}, lattices: {}, morphs: {}, solids: {},
});

/**
 * The shape workspace's sample: the lumpy blob turning into the cube by radial rays (both
 * star-shaped from their centers), t keyed 0 -> 1 over the 4 seconds; the face's blend shapes,
 * the vase's slices, the mug's sphere merge are a pick of shapes and method away.
 */
export function solidSampleProject(): Project {
  return addSolid(emptyOne('Blob into cube'), {
    name: 'Blob into cube', method: 'radial', keyT: true,
    sources: [{ kind: 'sample', sample: 'blob', detail: 2 }, { kind: 'sample', sample: 'cube', detail: 2 }],
  }).project;
}

/** What New opens in #/shape: the same two shapes, t unkeyed at 1/2 (a solid to start from, none of its keys). */
export function emptySolidProject(): Project {
  return addSolid(emptyOne('Untitled'), {
    name: 'Untitled', method: 'radial', keyT: false,
    sources: [{ kind: 'sample', sample: 'sphere', detail: 2 }, { kind: 'sample', sample: 'cube', detail: 2 }],
  }).project;
}
