import { addDeformer, addMesh, defaultDeformer } from './commands/deform';
import { keyField } from './commands/track';
import { baseMesh, boundsOf } from './evaluate/mesh';
import { PROJECT_VERSION, type MeshSource, type Project } from './schema/index';

/** A project with nothing but a mesh to deform (the deform workspace's New). */
export function meshProject(name: string, source: MeshSource = { kind: 'sample', sample: 'tube', detail: 2 }): Project {
  const empty: Project = {
    version: PROJECT_VERSION, name, fps: 24, durationSec: 4,
    objects: {}, paths: {}, cameras: {}, meshes: {}, deformers: {}, tracks: {}, lattices: {}, morphs: {},
  };
  return addMesh(empty, source.kind === 'sample' ? 'Tube' : source.fileName, source).project;
}

/**
 * The deform workspace's sample: the tube, tapered to 60 % at the top, twisted half a turn
 * that winds up over the first two seconds, and bent a quarter turn over its upper half that
 * grows over the four: a stack of Barr's three, two of them keyed.
 */
export function deformSampleProject(): Project {
  let project = meshProject('Bending tube');
  const meshId = Object.keys(project.meshes)[0]!;
  const bounds = boundsOf(baseMesh(project.meshes[meshId]!.source).positions);
  const add = (deformer: ReturnType<typeof defaultDeformer>) => {
    const result = addDeformer(project, meshId, deformer);
    project = result.project;
    return result.deformerId!;
  };
  const taper = defaultDeformer('taper', bounds);
  add({ ...taper, kind: 'taper', name: 'Taper', scaleMax: 0.6 } as typeof taper);
  const twistId = add(defaultDeformer('twist', bounds));
  const bendId = add(defaultDeformer('bend', bounds));
  const bend = project.deformers[bendId]!;
  const rate = bend.kind === 'bend' ? bend.rate : 0;
  for (const [timeSec, value] of [[0, 0], [2, 180]] as const) project = keyField(project, { collection: 'deformers', recordId: twistId, field: 'angleMaxDeg' }, timeSec, value).project;
  for (const [timeSec, value] of [[0, 0], [4, rate]] as const) project = keyField(project, { collection: 'deformers', recordId: bendId, field: 'rate' }, timeSec, value).project;
  return project;
}
