import { addDeformer, addMesh, defaultDeformer, latticeRestPoints, setDeformerNumbers } from './commands/deform';
import { joinNewLattice } from './commands/join';
import { keyField } from './commands/track';
import { addTravelPath } from './commands/travel';
import { baseMesh, boundsOf } from './evaluate/mesh';
import { PROJECT_VERSION, type DeformerDoc, type MeshSource, type Project, type Vec3 } from './schema/index';

/** A project with nothing but a mesh to deform (the deform workspace's New). */
export function meshProject(name: string, source: MeshSource = { kind: 'sample', sample: 'tube', detail: 2 }): Project {
  const empty: Project = {
    version: PROJECT_VERSION, name, fps: 24, durationSec: 4,
    objects: {}, paths: {}, cameras: {}, meshes: {}, deformers: {}, tracks: {}, strokes: {}, shapes: {}, lattices: {}, morphs: {}, solids: {},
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

type LatticeDoc = Extract<DeformerDoc, { kind: 'lattice' }>;

/** The lattice `id` of `project` (refused in words if it is not one: a sample built wrong). */
function latticeOf(project: Project, id: string): LatticeDoc {
  const d = project.deformers[id];
  if (d?.kind !== 'lattice') throw new Error(`${id} is not a lattice`);
  return d;
}

/** Index of control point (i, j, k) of a lattice of `divisions`. */
const pointIndex = ([, m, n]: readonly number[], i: number, j: number, k: number) => (i * (m! + 1) + j) * (n! + 1) + k;

/**
 * Keys lattice `id` through `poses`: each pose a time and the moves of some points from rest
 * ([point index, dx, dy, dz]); every coordinate a pose moves is keyed at every pose's time
 * (at rest where that pose leaves it), so the expressions follow each other.
 */
function keyPoses(project: Project, id: string, poses: ReadonlyArray<readonly [timeSec: number, moves: ReadonlyArray<readonly [number, number, number, number]>]>): Project {
  const rest = latticeOf(project, id).points;
  const fields = new Set<number>();
  for (const [, moves] of poses) for (const [q, ...d] of moves) d.forEach((x, c) => { if (x !== 0) fields.add(3 * q + c); });
  for (const [timeSec, moves] of poses) {
    for (const f of fields) {
      const move = moves.find(([q]) => q === Math.floor(f / 3));
      const value = rest[f]! + (move ? move[1 + (f % 3)]! : 0);
      project = keyField(project, { collection: 'deformers', recordId: id, field: `points.${f}` }, timeSec, value).project;
    }
  }
  return project;
}

/**
 * A face keyed by an FFD over time (the chapter's animated FFD, control points keyed): a
 * 4 x 4 x 4 point lattice round the head; the jaw drops at 1 s, the mouth's corners lift
 * into a smile at 2 s, the brows rise at 3 s, and the face is at rest again at 4 s.
 */
export function faceProject(): Project {
  let project = meshProject('Face keyed by a lattice', { kind: 'sample', sample: 'face', detail: 2 });
  const meshId = Object.keys(project.meshes)[0]!;
  project = updateName(project, meshId, 'Face');
  const bounds = boundsOf(baseMesh(project.meshes[meshId]!.source).positions);
  const added = addDeformer(project, meshId, { ...defaultDeformer('lattice', bounds), name: 'Expression' } as ReturnType<typeof defaultDeformer>);
  project = added.project;
  const id = added.deformerId!, divisions = latticeOf(project, id).divisions;
  const at = (i: number, j: number, k: number) => pointIndex(divisions, i, j, k);
  // i runs along x (left to right), j up, k to the front (+z, where the face looks)
  const jaw = [0, 1, 2, 3].flatMap((i) => [[at(i, 0, 3), 0, -0.8, 0.15], [at(i, 0, 2), 0, -0.6, 0], [at(i, 1, 3), 0, -0.3, 0], [at(i, 1, 2), 0, -0.15, 0]] as const);
  const smile = [[at(0, 1, 3), -0.25, 0.5, 0], [at(3, 1, 3), 0.25, 0.5, 0], [at(1, 1, 3), 0, 0.2, 0.1], [at(2, 1, 3), 0, 0.2, 0.1]] as const;
  const brows = [0, 1, 2, 3].flatMap((i) => [[at(i, 2, 3), 0, 0.45, 0.05], [at(i, 2, 2), 0, 0.2, 0], [at(i, 3, 3), 0, 0.2, 0]] as const);
  return keyPoses(project, id, [[0, []], [1, jaw], [2, smile], [3, brows], [4, []]]);
}

function updateName(project: Project, meshId: string, name: string): Project {
  return { ...project, meshes: { ...project.meshes, [meshId]: { ...project.meshes[meshId]!, name } } };
}

/**
 * The chapter's other animated FFD, an object travelling through a fixed, deformed lattice:
 * the tube rides a path along +x through a lattice standing beside it whose middle is
 * pinched in height and swollen in depth, so it squashes and bulges as it passes and comes
 * out as it went in. The path and its speed are the path workspace's (Path and Speed tabs).
 */
export function travelProject(): Project {
  let project = meshProject('Through a pinched lattice');
  const meshId = Object.keys(project.meshes)[0]!;
  const bounds = boundsOf(baseMesh(project.meshes[meshId]!.source).positions);
  const height = bounds.max[1] - bounds.min[1];
  const origin: Vec3 = [2, bounds.min[1] - 0.1 * height, bounds.min[2] - 0.6];
  const axes: [Vec3, Vec3, Vec3] = [[3, 0, 0], [0, 1.2 * height, 0], [0, 0, bounds.max[2] - bounds.min[2] + 1.2]];
  const divisions: [number, number, number] = [3, 3, 3];
  const added = addDeformer(project, meshId, { kind: 'lattice', name: 'Pinch', enabled: true, origin, axes, divisions, points: latticeRestPoints(origin, axes, divisions), parentId: null, join: null });
  project = added.project;
  const id = added.deformerId!, d = latticeOf(project, id);
  const mid = origin[1] + axes[1][1] / 2, front = origin[2] + axes[2][2] / 2;
  const changes: Array<readonly [string, number]> = [];
  for (const i of [1, 2]) {
    for (let j = 0; j <= 3; j++) {
      for (let k = 0; k <= 3; k++) {
        const q = pointIndex(divisions, i, j, k);
        changes.push([`points.${3 * q + 1}`, mid + 0.55 * (d.points[3 * q + 1]! - mid)], [`points.${3 * q + 2}`, front + 1.6 * (d.points[3 * q + 2]! - front)]);
      }
    }
  }
  project = setDeformerNumbers(project, id, changes, 0);
  const lattice = { min: origin, max: [origin[0] + 3, origin[1] + axes[1][1], origin[2] + axes[2][2]] as const };
  return addTravelPath(project, meshId, bounds, lattice, axes[0]).project;
}

/**
 * Joined lattices (the chapter's joined Bezier solids), C1: a lattice round the tube's lower
 * half and one joined on its top face round the upper half; the upper one's top points swung
 * sideways, its lower layers held by the join, so the tube bends smoothly across the seam.
 */
export function joinedProject(): Project {
  let project = meshProject('Joined lattices (C1)');
  const meshId = Object.keys(project.meshes)[0]!;
  // the lower lattice from just under the tube to its middle, the joined one as tall again above
  const origin: Vec3 = [-0.55, -0.1, -0.55];
  const axes: [Vec3, Vec3, Vec3] = [[1.1, 0, 0], [0, 2.1, 0], [0, 0, 1.1]];
  const divisions: [number, number, number] = [3, 3, 3];
  const added = addDeformer(project, meshId, { kind: 'lattice', name: 'Lower', enabled: true, origin, axes, divisions, points: latticeRestPoints(origin, axes, divisions), parentId: null, join: null });
  project = added.project;
  const joined = joinNewLattice(project, added.deformerId!, 't1', 'C1');
  project = joined.project;
  const b = latticeOf(project, joined.deformerId!);
  const changes: Array<readonly [string, number]> = [];
  for (let i = 0; i <= 3; i++) {
    for (let k = 0; k <= 3; k++) {
      for (const [j, dx] of [[2, 0.5], [3, 1.4]] as const) changes.push([`points.${3 * pointIndex(b.divisions, i, j, k)}`, b.points[3 * pointIndex(b.divisions, i, j, k)]! + dx]);
    }
  }
  return setDeformerNumbers({ ...project, deformers: { ...project.deformers, [b.id]: { ...b, name: 'Upper' } } }, b.id, changes, 0);
}

/** A project of the deform and FFD workspaces' demos menu (and a file in public/samples: `${id}.inbetween.json`). */
export interface MeshDemo {
  readonly id: string;
  readonly name: string;
  /** What to look for. */
  readonly about: string;
  /** Whether it needs the Path and Speed panels (a mesh travelling along a path). */
  readonly travels?: boolean;
  project(): Project;
}

export const MESH_DEMOS: readonly MeshDemo[] = [
  { id: 'bending-tube', name: 'Bending tube', about: 'Barr\'s taper, twist and bend in one stack; the twist winds up over 2 s, the bend grows over 4 s.', project: deformSampleProject },
  { id: 'bulge-then-bend', name: 'Bulge then bend', about: 'The chapter\'s sequential FFD: a keyed lattice bulges the middle, then a bend curls the top.', project: ffdSampleProject },
  { id: 'cylindrical-twist', name: 'Cylindrical twist', about: 'A cylindrical lattice, each level\'s ring turned further: no seam where the angle closes.', project: cylinderTwistProject },
  { id: 'hinge', name: 'Hinge past 120°', about: 'The exo-muscular hinge: three lattices driven by one keyed angle, bending to 150° without folding the skin.', project: hingeProject },
  { id: 'joined-lattices', name: 'Joined lattices (C1)', about: 'Two lattices joined on a face, C1: the upper one swung sideways, the tube bends smoothly across the seam.', project: joinedProject },
  { id: 'through-a-pinch', name: 'Through a pinched lattice', about: 'The tube rides a path (Path and Speed tabs) through a fixed, pinched lattice and deforms as it passes.', project: travelProject, travels: true },
  { id: 'face', name: 'Face keyed by a lattice', about: 'A head keyed by an FFD: the jaw drops at 1 s, a smile at 2 s, the brows rise at 3 s.', project: faceProject },
];
