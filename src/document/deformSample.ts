import { addDeformer, addMesh, defaultDeformer, setDeformerNumbers } from './commands/deform';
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

/**
 * The FFD workspace's sample, the chapter's sequential example: a lattice bulges the middle
 * of the tube (its inner points pushed out from the axis, the bulge growing over the first
 * two seconds), then a bend curls the top: two deformations, one after the other.
 */
export function ffdSampleProject(): Project {
  let project = meshProject('Bulge then bend');
  const meshId = Object.keys(project.meshes)[0]!;
  const bounds = boundsOf(baseMesh(project.meshes[meshId]!.source).positions);
  const lattice = addDeformer(project, meshId, { ...defaultDeformer('lattice', bounds), name: 'Bulge' } as ReturnType<typeof defaultDeformer>);
  project = lattice.project;
  const id = lattice.deformerId!;
  const d = project.deformers[id]!;
  if (d.kind !== 'lattice') throw new Error('not a lattice');
  const [l, m, n] = d.divisions;
  const centre = [(bounds.min[0] + bounds.max[0]) / 2, 0, (bounds.min[2] + bounds.max[2]) / 2];
  // the points of the two middle layers along y pushed out to 1.8 times their distance from the axis
  const bulge: Array<readonly [string, number]> = [];
  for (let i = 0; i <= l; i++) {
    for (let j = 1; j < m; j++) {
      for (let k = 0; k <= n; k++) {
        const index = (i * (m + 1) + j) * (n + 1) + k;
        for (const c of [0, 2]) bulge.push([`points.${3 * index + c}`, centre[c]! + 1.8 * (d.points[3 * index + c]! - centre[c]!)]);
      }
    }
  }
  // keyed: at rest at 0 s, bulged at 2 s
  for (const [field] of bulge) project = keyField(project, { collection: 'deformers', recordId: id, field }, 0, (project.deformers[id] as typeof d).points[Number(field.split('.')[1])]!).project;
  project = setDeformerNumbers(project, id, bulge, 2);
  const bend = defaultDeformer('bend', bounds);
  project = addDeformer(project, meshId, bend).project;
  return project;
}

/**
 * A cylindrical twist (the chapter's cylindrical lattice): a lattice of 8 control angles
 * round the tube, each level's ring turned further about the axis, 0 at the bottom to 90
 * degrees at the top; the angular basis closes on itself, so there is no seam.
 */
export function cylinderTwistProject(): Project {
  let project = meshProject('Cylindrical twist');
  const meshId = Object.keys(project.meshes)[0]!;
  const bounds = boundsOf(baseMesh(project.meshes[meshId]!.source).positions);
  const added = addDeformer(project, meshId, { ...defaultDeformer('cylinder', bounds), name: 'Twist lattice' } as ReturnType<typeof defaultDeformer>);
  project = added.project;
  const d = project.deformers[added.deformerId!]!;
  if (d.kind !== 'cylinder') throw new Error('not a cylindrical lattice');
  const [r, a, h] = d.divisions;
  const changes: Array<readonly [string, number]> = [];
  for (let k = 0; k <= h; k++) {
    const turn = (Math.PI / 2) * (k / h);
    const c = Math.cos(turn), s = Math.sin(turn);
    for (let i = 1; i <= r; i++) {
      for (let j = 0; j < a; j++) {
        const index = (h + 1) * (1 + (i - 1) * a + j) + k;
        const x = d.points[3 * index]! - d.origin[0], z = d.points[3 * index + 2]! - d.origin[2];
        // turned about +y (the axis), right-handed: x' = c x + s z, z' = -s x + c z
        changes.push([`points.${3 * index}`, d.origin[0] + c * x + s * z], [`points.${3 * index + 2}`, d.origin[2] - s * x + c * z]);
      }
    }
  }
  return setDeformerNumbers(project, d.id, changes, 0);
}

/**
 * The exo-muscular hinge: the tube bent at its middle from straight to 150 degrees over four
 * seconds, past where a single lattice would fold the skin into itself; the muscles swell.
 */
export function hingeProject(): Project {
  let project = meshProject('Hinge past 120 degrees');
  const meshId = Object.keys(project.meshes)[0]!;
  const bounds = boundsOf(baseMesh(project.meshes[meshId]!.source).positions);
  const added = addDeformer(project, meshId, defaultDeformer('hinge', bounds));
  project = added.project;
  const target = { collection: 'deformers' as const, recordId: added.deformerId!, field: 'angleDeg' };
  project = keyField(project, target, 0, 0).project;
  return keyField(project, target, 4, 150).project;
}
