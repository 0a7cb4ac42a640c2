import { nextId, type Id } from '../ids';
import { defaultTiming, pathKeys } from '../sample';
import type { Bounds, ObjectDoc, PathDoc, Project, Vec3 } from '../schema/index';
import { updateRecord } from './records';

/**
 * Makes mesh `meshId` travel with object `objectId` (null: stay where it is made): carried
 * rigidly along the object's path, with its speed, through lattices that stay in place.
 */
export function setMeshTravel(project: Project, meshId: Id, objectId: Id | null): Project {
  if (objectId !== null && !project.objects[objectId]) return project;
  return updateRecord(project, 'meshes', meshId, (m) => ((m.travel?.objectId ?? null) === objectId ? m : { ...m, travel: objectId === null ? null : { objectId } }));
}

const centreOf = (b: Bounds): Vec3 => [0, 1, 2].map((i) => (b.min[i]! + b.max[i]!) / 2) as Vec3;

/**
 * A path for mesh `meshId` to travel through the lattice whose box is `lattice` (its rest
 * corners), and an object moving along it with the editor's default ease, the mesh riding
 * it: three keys in a straight line from where the mesh is, through the lattice's centre,
 * to as far beyond it. When the lattice already holds the mesh's centre, the path leads out
 * along `exitAxis` (the lattice's first edge) by its length and a half.
 */
export function addTravelPath(project: Project, meshId: Id, mesh: Bounds, lattice: Bounds, exitAxis: readonly number[]): { project: Project; objectId: Id | null } {
  if (!project.meshes[meshId]) return { project, objectId: null };
  const from = centreOf(mesh), through = centreOf(lattice);
  let step = through.map((x, i) => x - from[i]!);
  const inside = [0, 1, 2].every((i) => from[i]! >= lattice.min[i]! && from[i]! <= lattice.max[i]!);
  if (inside) step = exitAxis.map((x) => 0.75 * x);
  const round = (v: number) => Math.round(v * 1000) / 1000;
  const points: Vec3[] = [0, 1, 2].map((k) => from.map((x, i) => round(x + k * step[i]!)) as Vec3);
  const pathId = nextId('p', Object.keys(project.paths));
  const objectId = nextId('o', Object.keys(project.objects));
  const path: PathDoc = { id: pathId, name: 'Through the lattice', kind: 'catmull-rom', parameterization: 'centripetal', closed: false, keys: pathKeys(points) };
  const object: ObjectDoc = {
    id: objectId, name: `${project.meshes[meshId]!.name} carrier`, kind: 'plane', pathId, timing: defaultTiming(),
    rotation: { method: 'bezier', eulerOrder: 'YXZ', timing: 'keys', keys: [] },
  };
  const next = { ...project, paths: { ...project.paths, [pathId]: path }, objects: { ...project.objects, [objectId]: object } };
  return { project: setMeshTravel(next, meshId, objectId), objectId };
}
