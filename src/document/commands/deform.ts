import { createCylindricalLattice, createGrid2D, createLattice } from '../../engine/index';
import { nextId, type Id } from '../ids';
import { deformerSchema, planeAxes, type Bounds, type DeformerDoc, type DeformerKind, type MeshDoc, type MeshSource, type Project, type Vec3 } from '../schema/index';
import { withFieldValue, withFieldValues } from '../schema/fields';
import { deformerAt, joinFollowers } from '../evaluate/deformerAt';
import { isJoined } from '../evaluate/joined';
import { updateRecord } from './records';
import { removeTracksOf, setAnimatedField } from './track';

/** A deformer as added, without its id (the command gives it one). */
export type NewDeformer = DeformerDoc extends infer D ? (D extends DeformerDoc ? Omit<D, 'id'> : never) : never;

/** Adds a mesh with an empty stack; returns its id (m1, m2, ...). */
export function addMesh(project: Project, name: string, source: MeshSource): { project: Project; meshId: Id } {
  const meshId = nextId('m', Object.keys(project.meshes));
  const mesh: MeshDoc = { id: meshId, name, source, stack: [], travel: null };
  return { project: { ...project, meshes: { ...project.meshes, [meshId]: mesh } }, meshId };
}

/**
 * Gives mesh `meshId` other vertices (another sample, an imported file). Its warps name
 * vertices by index, so they go with the old vertices: removed, with their tracks.
 */
export function setMeshSource(project: Project, meshId: Id, name: string, source: MeshSource): Project {
  const mesh = project.meshes[meshId];
  if (!mesh) return project;
  const warps = mesh.stack.filter((id) => project.deformers[id]?.kind === 'warp');
  let next = project;
  for (const id of warps) next = removeDeformer(next, id);
  return updateRecord(next, 'meshes', meshId, (m) => ({ ...m, name, source }));
}

/** Adds `deformer` at the top of mesh `meshId`'s stack (applied last); returns its id (f1, f2, ...). */
export function addDeformer(project: Project, meshId: Id, deformer: NewDeformer): { project: Project; deformerId: Id | null } {
  if (!project.meshes[meshId]) return { project, deformerId: null };
  const deformerId = nextId('f', Object.keys(project.deformers));
  const record = { ...deformer, id: deformerId } as DeformerDoc;
  const next = { ...project, deformers: { ...project.deformers, [deformerId]: record } };
  return { project: updateRecord(next, 'meshes', meshId, (m) => ({ ...m, stack: [...m.stack, deformerId] })), deformerId };
}

/** Removes a deformer from the project, its stack and its tracks. */
export function removeDeformer(project: Project, deformerId: Id): Project {
  if (!project.deformers[deformerId]) return project;
  const { [deformerId]: _, ...rest } = project.deformers;
  // the lattices nested in it are nested in nothing now, and one joined to it is joined to nothing
  const deformers = Object.fromEntries(Object.entries(rest).map(([id, d]) => [id, d.kind === 'lattice' && (d.parentId === deformerId || d.join?.partnerId === deformerId)
    ? { ...d, parentId: d.parentId === deformerId ? null : d.parentId, join: d.join?.partnerId === deformerId ? null : d.join } : d]));
  const meshes = Object.fromEntries(Object.entries(project.meshes).map(([id, m]) =>
    [id, m.stack.includes(deformerId) ? { ...m, stack: m.stack.filter((d) => d !== deformerId) } : m]));
  return removeTracksOf({ ...project, deformers, meshes }, 'deformers', deformerId);
}

/**
 * Moves a deformer to `toIndex` of its mesh's stack (0 is applied first), clamped into the
 * stack. Two joined lattices move together, the pair's first one to `toIndex`.
 */
export function moveDeformer(project: Project, meshId: Id, deformerId: Id, toIndex: number): Project {
  const record = project.deformers[deformerId];
  // moving the second of a pair moves the pair: its first one a place before where it goes
  if (isJoined(record)) return moveDeformer(project, meshId, record.join.partnerId, toIndex - 1);
  const joined = Object.values(project.deformers).find((d) => isJoined(d) && d.join.partnerId === deformerId);
  const block = joined ? [deformerId, joined.id] : [deformerId];
  return updateRecord(project, 'meshes', meshId, (m) => {
    const from = m.stack.indexOf(deformerId);
    if (from < 0) return m;
    const stack = m.stack.filter((id) => !block.includes(id));
    let to = Math.max(0, Math.min(stack.length, Math.round(toIndex)));
    // never between the two of a pair: past it, the way it was moving
    const after = stack[to] === undefined ? undefined : project.deformers[stack[to]!];
    if (isJoined(after) && after.join.partnerId === stack[to - 1]) to += to > from ? 1 : -1;
    if (to === from) return m;
    stack.splice(to, 0, ...block);
    // a nested lattice stays before its parent (it deforms first): a move that breaks that is not made
    const position = new Map(stack.map((id, i) => [id, i]));
    for (const id of stack) {
      const d = project.deformers[id];
      if (d?.kind === 'lattice' && d.parentId !== null && (position.get(d.parentId) ?? -1) < position.get(id)!) return m;
    }
    return { ...m, stack };
  });
}

export function setDeformerEnabled(project: Project, deformerId: Id, enabled: boolean): Project {
  return updateRecord(project, 'deformers', deformerId, (d) => (d.enabled === enabled ? d : { ...d, enabled }));
}

export function renameDeformer(project: Project, deformerId: Id, name: string): Project {
  return updateRecord(project, 'deformers', deformerId, (d) => (d.name === name ? d : { ...d, name }));
}

/**
 * Sets a number of a deformer as the animator types or drags it. An animated number (one
 * with a track) is keyed at `timeSec` instead, as After Effects does once a property has
 * keys: the key there changes, or a new key is added there.
 */
export function setDeformerNumber(project: Project, deformerId: Id, field: string, value: number, timeSec: number): Project {
  const record = project.deformers[deformerId];
  if (!record) return project;
  const animated = setAnimatedField(project, { collection: 'deformers', recordId: deformerId, field }, value, timeSec);
  const next = animated ?? updateRecord(project, 'deformers', deformerId, (d) => withFieldValue(d, field, value));
  return field.startsWith('points.') ? withJoinKept(next, deformerId, timeSec) : next;
}

/** The project with the other lattice of `editedId`'s join (if any) following its edit at `timeSec` (keyed where animated). */
function withJoinKept(project: Project, editedId: Id, timeSec: number): Project {
  const follow = joinFollowers(project, editedId, timeSec);
  return follow ? writeNumbers(project, follow.id, follow.changes, timeSec) : project;
}

/**
 * Sets many numbers of one deformer at once (a drag of several lattice points): the ones
 * with tracks are keyed at `timeSec`, the rest written in one new record (one copy of each
 * list, however many of its numbers change).
 */
export function setDeformerNumbers(project: Project, deformerId: Id, changes: ReadonlyArray<readonly [field: string, value: number]>, timeSec: number): Project {
  return withJoinKept(writeNumbers(project, deformerId, changes, timeSec), deformerId, timeSec);
}

function writeNumbers(project: Project, deformerId: Id, changes: ReadonlyArray<readonly [field: string, value: number]>, timeSec: number): Project {
  const record = project.deformers[deformerId];
  if (!record) return project;
  let next = project;
  const plain: Array<readonly [string, number]> = [];
  for (const [field, value] of changes) {
    const keyed = setAnimatedField(next, { collection: 'deformers', recordId: deformerId, field }, value, timeSec);
    if (keyed) next = keyed;
    else plain.push([field, value]);
  }
  if (plain.length === 0) return next;
  return updateRecord(next, 'deformers', deformerId, (d) => withFieldValues(d, plain));
}

/** Changes fields of a deformer that are not animated (its axis, plane, seeds, divisions); the edit returns the record. */
export function updateDeformer(project: Project, deformerId: Id, edit: (deformer: DeformerDoc) => DeformerDoc): Project {
  return updateRecord(project, 'deformers', deformerId, edit);
}

/** Human names of the kinds, for the add menu and the stack. */
export const DEFORMER_LABELS: Record<DeformerKind, string> = {
  taper: 'Taper', twist: 'Twist', bend: 'Bend', warp: 'Warp', grid: '2D grid', polyline: 'Polyline (skeleton)', lattice: 'Lattice (FFD)', cylinder: 'Cylindrical lattice (FFD)', hinge: 'Hinge (three lattices)',
};

/**
 * A new deformer of `kind` fitted to `bounds`, doing something visible at once: a taper to
 * half at the top, a quarter turn of twist, a bend of a quarter turn over the upper half, a
 * 3 x 3 grid and a 3-point skeleton over the front view, all along or about y (the samples
 * stand on the ground); a warp of vertex `seed`.
 */
export function defaultDeformer(kind: DeformerKind, bounds: Bounds, seed = 0): NewDeformer {
  const axis = 'y' as const;
  // the samples stand along y: regions run over their height
  const a = 1;
  const lo = bounds.min[a], hi = bounds.max[a] > lo ? bounds.max[a] : lo + 1;
  const name = DEFORMER_LABELS[kind];
  const enabled = true;
  switch (kind) {
    case 'taper': return { kind, name, enabled, axis, zMin: lo, zMax: hi, scaleMin: 1, scaleMax: 0.5 };
    case 'twist': return { kind, name, enabled, axis, zMin: lo, zMax: hi, angleMinDeg: 0, angleMaxDeg: 90 };
    case 'bend': {
      const y0 = (lo + hi) / 2;
      return { kind, name, enabled, axis, yMin: y0, yMax: hi, y0, rate: Math.PI / 2 / (hi - y0) };
    }
    case 'warp': {
      const size = Math.max(...[0, 1, 2].map((i) => bounds.max[i]! - bounds.min[i]!), 1e-6);
      return { kind, name, enabled, seeds: [seed], displacement: [0, 0, 0.25 * size], edges: 8, power: 0 };
    }
    case 'grid': {
      const [ax, ay] = planeAxes('xy');
      const origin: [number, number] = [bounds.min[ax]! - 0.05, bounds.min[ay]! - 0.05];
      const size: [number, number] = [bounds.max[ax]! - bounds.min[ax]! + 0.1, bounds.max[ay]! - bounds.min[ay]! + 0.1];
      const divisions: [number, number] = [3, 3];
      return { kind, name, enabled, plane: 'xy', origin, size, divisions, points: gridRestPoints(origin, size, divisions) };
    }
    case 'lattice': {
      // a box a little larger than the mesh, 3 x 3 x 3 cells (4 x 4 x 4 points, cubic Bernstein)
      const pad = [0, 1, 2].map((i) => 0.05 * Math.max(1e-3, bounds.max[i]! - bounds.min[i]!));
      const origin: Vec3 = [0, 1, 2].map((i) => bounds.min[i]! - pad[i]!) as Vec3;
      const size = [0, 1, 2].map((i) => bounds.max[i]! - bounds.min[i]! + 2 * pad[i]!);
      const axes: [Vec3, Vec3, Vec3] = [[size[0]!, 0, 0], [0, size[1]!, 0], [0, 0, size[2]!]];
      const divisions: [number, number, number] = [3, 3, 3];
      return { kind, name, enabled, origin, axes, divisions, points: latticeRestPoints(origin, axes, divisions), parentId: null, join: null };
    }
    case 'cylinder': {
      // round the vertical through the mesh's centre, a little wider and taller than it
      const cx = (bounds.min[0] + bounds.max[0]) / 2, cz = (bounds.min[2] + bounds.max[2]) / 2;
      const height = Math.max(1e-3, bounds.max[1] - bounds.min[1]);
      const radius = 1.1 * Math.max(1e-3, (bounds.max[0] - bounds.min[0]) / 2, (bounds.max[2] - bounds.min[2]) / 2);
      const origin: Vec3 = [cx, bounds.min[1] - 0.05 * height, cz];
      const axis: Vec3 = [0, 1.1 * height, 0];
      const reference: Vec3 = [1, 0, 0];
      const divisions: [number, number, number] = [1, 8, 3];
      return { kind, name, enabled, origin, axis, reference, radius, divisions, points: cylinderRestPoints({ origin, axis, reference, radius, divisions }) };
    }
    case 'hinge': {
      // the joint at mid height, a quarter of the height long; the links fill the rest
      const height = Math.max(1e-3, bounds.max[1] - bounds.min[1]);
      const center = (bounds.min[1] + bounds.max[1]) / 2, jointLength = height / 4;
      const radius = Math.max(1e-3, (bounds.max[0] - bounds.min[0]) / 2, (bounds.max[2] - bounds.min[2]) / 2);
      const link = (height - jointLength) / 2 + 0.02 * height;
      return { kind, name, enabled, center, radius, upperLength: link, lowerLength: link, jointLength, angleDeg: 45, muscleUpper: 0.3, muscleLower: 0.15 };
    }
    case 'polyline': {
      const [, ay] = planeAxes('xy');
      const x = (bounds.min[0] + bounds.max[0]) / 2;
      const rest = [x, bounds.min[ay]!, x, (bounds.min[ay]! + bounds.max[ay]!) / 2, x, bounds.max[ay]!];
      return { kind, name, enabled, plane: 'xy', rest, points: rest.slice() };
    }
  }
}

/** A lattice's rest points P0 + i/l S + j/m T + k/n U, 3 numbers each, in the contract's order, as the engine lays them. */
export function latticeRestPoints(origin: readonly number[], axes: readonly (readonly number[])[], divisions: readonly [number, number, number]): number[] {
  return Array.from(createLattice({ origin, axes: [axes[0]!, axes[1]!, axes[2]!], divisions: [...divisions] }).restPoints);
}

/** A cylindrical lattice's rest points, as the engine lays them (the axis first, then ring by ring). */
export function cylinderRestPoints(d: { origin: readonly number[]; axis: readonly number[]; reference: readonly number[]; radius: number; divisions: readonly [number, number, number] }): number[] {
  return Array.from(createCylindricalLattice({ origin: d.origin, axis: d.axis, reference: d.reference, radius: d.radius, divisions: [...d.divisions] }).restPoints);
}

/** The rest points of any lattice deformer (box or cylinder). */
export function latticeRest(d: Extract<DeformerDoc, { kind: 'lattice' | 'cylinder' }>): number[] {
  return d.kind === 'lattice' ? latticeRestPoints(d.origin, d.axes, d.divisions) : cylinderRestPoints(d);
}

/** The rest points of a grid (row by row, 2 numbers each), as createGrid2D lays them. */
export function gridRestPoints(origin: readonly [number, number], size: readonly [number, number], divisions: readonly [number, number]): number[] {
  return Array.from(createGrid2D({ origin: [...origin], size: [...size], divisions: [...divisions] }).restPoints);
}

type LatticeDoc = Extract<DeformerDoc, { kind: 'lattice' }>;
type AnyLatticeDoc = Extract<DeformerDoc, { kind: 'lattice' | 'cylinder' }>;

/** The session view setting that turns mirror editing of lattice points on. */
export const LATTICE_MIRROR_VIEW = 'lattice.mirror';

/** Edits a lattice deformer; any other record stays as it is. */
function updateLattice(project: Project, deformerId: Id, edit: (d: LatticeDoc) => LatticeDoc): Project {
  return updateRecord(project, 'deformers', deformerId, (d) => (d.kind === 'lattice' ? edit(d) : d));
}

/**
 * Binds the lattice anew with l, m, n divisions (its control points back at rest: the
 * moves of the old lattice have no meaning on the new one), as Blender's lattice resolution.
 */
export function setLatticeDivisions(project: Project, deformerId: Id, divisions: readonly [number, number, number]): Project {
  const record = project.deformers[deformerId];
  if (inJoin(project, deformerId)) return project;
  if ((record?.kind === 'lattice' || record?.kind === 'cylinder') && divisions.every((x, i) => x === record.divisions[i])) return project;
  return updateRecord(withoutPointTracks(project, deformerId), 'deformers', deformerId, (d) => {
    if (d.kind !== 'lattice' && d.kind !== 'cylinder') return d;
    const next: [number, number, number] = [divisions[0], divisions[1], divisions[2]];
    if (next.every((x, i) => x === d.divisions[i])) return d;
    const rebound = { ...d, divisions: next } as AnyLatticeDoc;
    return { ...rebound, points: latticeRest(rebound) };
  });
}

/** Fits the lattice around `bounds` (5 % larger), turned `turnDeg` about the vertical through their centre, its points at rest. */
export function fitLattice(project: Project, deformerId: Id, bounds: Bounds, turnDeg = 0): Project {
  const record = project.deformers[deformerId];
  if (inJoin(project, deformerId)) return project;
  if (record?.kind !== 'lattice' && record?.kind !== 'cylinder') return project;
  project = withoutPointTracks(project, deformerId);
  if (record?.kind === 'cylinder') {
    return updateRecord(project, 'deformers', deformerId, (d) => {
      if (d.kind !== 'cylinder') return d;
      const fitted = defaultDeformer('cylinder', bounds) as Omit<Extract<DeformerDoc, { kind: 'cylinder' }>, 'id'>;
      const a = (turnDeg * Math.PI) / 180;
      const refitted = { ...d, origin: fitted.origin, axis: fitted.axis, radius: fitted.radius, reference: [Math.cos(a), 0, -Math.sin(a)] as Vec3 };
      return { ...refitted, points: cylinderRestPoints(refitted) };
    });
  }
  return updateLattice(project, deformerId, (d) => {
    const fitted = defaultDeformer('lattice', bounds) as Omit<LatticeDoc, 'id'>;
    const a = (turnDeg * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
    const center = [0, 1, 2].map((i) => (bounds.min[i]! + bounds.max[i]!) / 2);
    // x and z turned about +y (right-handed), about the centre
    const turn = (v: readonly number[], point: boolean): Vec3 => {
      const x = v[0]! - (point ? center[0]! : 0), z = v[2]! - (point ? center[2]! : 0);
      return [c * x + s * z + (point ? center[0]! : 0), v[1]!, -s * x + c * z + (point ? center[2]! : 0)];
    };
    const origin = turn(fitted.origin, true);
    const axes = fitted.axes.map((axis) => turn(axis, false)) as [Vec3, Vec3, Vec3];
    return { ...d, origin, axes, points: latticeRestPoints(origin, axes, d.divisions) };
  });
}

/** Whether lattice `id` is one of a joined pair: its frame and divisions are then the pair's (unjoin to change them). */
export function inJoin(project: Project, id: Id): boolean {
  return isJoined(project.deformers[id]) || Object.values(project.deformers).some((d) => isJoined(d) && d.join.partnerId === id);
}

/**
 * The project without the tracks of a lattice's control points: binding it anew (other
 * divisions, fitted again) gives every index another point, where the old keys mean nothing.
 */
function withoutPointTracks(project: Project, deformerId: Id): Project {
  const kept = Object.entries(project.tracks).filter(([, t]) => !(t.target.recordId === deformerId && t.target.field.startsWith('points.')));
  return kept.length === Object.keys(project.tracks).length ? project : { ...project, tracks: Object.fromEntries(kept) };
}

/** The lattice's control points `indices` back at rest (keyed where animated). */
export function resetLatticePoints(project: Project, deformerId: Id, indices: readonly number[], timeSec: number): Project {
  const d = project.deformers[deformerId];
  if (d?.kind !== 'lattice' && d?.kind !== 'cylinder') return project;
  const rest = latticeRest(d);
  return setDeformerNumbers(project, deformerId, indices.flatMap((i) => [0, 1, 2].map((c) => [`points.${3 * i + c}`, rest[3 * i + c]!] as const)), timeSec);
}

/**
 * The control point mirrored across the lattice's middle plane in its first axis (i <-> l - i),
 * for mirror editing: moving point (i, j, k) by (dx, dy, dz) along the lattice's own frame
 * moves (l - i, j, k) by (-dx, dy, dz).
 */
export function mirroredLatticePoint(divisions: readonly [number, number, number], index: number): number {
  const [l, m, n] = divisions;
  const k = index % (n + 1), j = Math.floor(index / (n + 1)) % (m + 1), i = Math.floor(index / ((n + 1) * (m + 1)));
  return ((l - i) * (m + 1) + j) * (n + 1) + k;
}

/**
 * Nests lattice `childId` in lattice `parentId` (null: takes it out): the child goes just
 * before its parent in the stack, so it deforms first and the parent carries it. Its own
 * points stay as they are, in the parent's rest space. A parent nested in the child (a
 * loop) is refused: the project stays as it is.
 */
export function nestLattice(project: Project, childId: Id, parentId: Id | null): Project {
  const child = project.deformers[childId];
  // joined lattices are one volume of their own: nesting either one is not made
  if (child?.kind !== 'lattice' || parentId === childId || inJoin(project, childId) || (parentId !== null && inJoin(project, parentId))) return project;
  const mesh = Object.values(project.meshes).find((m) => m.stack.includes(childId));
  if (!mesh) return project;
  if (parentId === null) return updateLattice(project, childId, (d) => (d.parentId === null ? d : { ...d, parentId: null }));
  const parent = project.deformers[parentId];
  if (parent?.kind !== 'lattice' || !mesh.stack.includes(parentId)) return project;
  // no loops: the parent's chain of parents must not reach the child
  for (let up: Id | null = parent.parentId; up !== null; up = (project.deformers[up] as LatticeDoc | undefined)?.parentId ?? null) {
    if (up === childId) return project;
  }
  const stack = mesh.stack.filter((id) => id !== childId);
  stack.splice(stack.indexOf(parentId), 0, childId);
  // children of the child come along: each stays before the child it is nested in
  const ordered = keepChildrenBeforeParents(stack, (id) => {
    const d = id === childId ? { ...child, parentId } : project.deformers[id];
    return d?.kind === 'lattice' ? d.parentId : null;
  });
  const next = updateRecord(project, 'meshes', mesh.id, (m) => ({ ...m, stack: ordered }));
  return updateLattice(next, childId, (d) => ({ ...d, parentId }));
}

/** The stack with every nested lattice moved just before its parent where it came after it. */
function keepChildrenBeforeParents(stack: readonly Id[], parentOf: (id: Id) => Id | null): Id[] {
  const out = stack.slice();
  for (let pass = 0; pass < out.length; pass++) {
    let moved = false;
    for (const id of out.slice()) {
      const parent = parentOf(id);
      if (parent === null) continue;
      const i = out.indexOf(id), p = out.indexOf(parent);
      if (p >= 0 && i > p) {
        out.splice(i, 1);
        out.splice(out.indexOf(parent), 0, id);
        moved = true;
      }
    }
    if (!moved) break;
  }
  return out;
}

/** A zod issue path and message as a sentence for the field it names. */
function refusalOf(issues: ReadonlyArray<{ path: PropertyKey[]; message: string }>): string {
  const issue = issues[0]!;
  return `${issue.path.map(String).join('.') || 'value'} ${issue.message}`;
}

/**
 * The project with a deformer's number set (keyed at `timeSec` when animated), or the reason
 * it is refused: a value the deformer cannot take (a region with its end before its start,
 * a bend past a full turn) is said at the field, and the project keeps the value it had.
 */
export function tryDeformerNumber(project: Project, deformerId: Id, field: string, value: number, timeSec: number): { project: Project } | { refusal: string } {
  if (!Number.isFinite(value)) return { refusal: 'must be a finite number' };
  const next = setDeformerNumber(project, deformerId, field, value, timeSec);
  // checked as it will be seen at this time (an animated number was keyed, not set)
  const record = deformerAt(next, deformerId, timeSec);
  if (!record) return { project };
  const checked = deformerSchema.safeParse(record);
  if (!checked.success) return { refusal: refusalOf(checked.error.issues) };
  return { project: next };
}
