import type { JoinContinuity, LatticeFace } from '../../engine/index';
import { joinFollowers } from '../evaluate/deformerAt';
import { isJoined } from '../evaluate/joined';
import { nextId, type Id } from '../ids';
import type { DeformerDoc, Project, Vec3 } from '../schema/index';
import { inJoin, latticeRestPoints, setDeformerNumbers } from './deform';
import { updateRecord } from './records';

type LatticeDoc = Extract<DeformerDoc, { kind: 'lattice' }>;

/** The faces of a lattice in words, for the editor's menus: s1 is the face at i = l, across S. */
export const LATTICE_FACE_LABELS: Record<LatticeFace, string> = {
  s0: 'S− (i = 0)', s1: 'S+ (i = l)', t0: 'T− (j = 0)', t1: 'T+ (j = m)', u0: 'U− (k = 0)', u1: 'U+ (k = n)',
};

/**
 * Why lattice `id` cannot take a joined lattice, in words, or null when it can: it must be a
 * lattice of its own (not nested, no lattice nested in it) and not yet one of a pair.
 */
export function joinRefusal(project: Project, id: Id): string | null {
  const d = project.deformers[id];
  if (d?.kind !== 'lattice') return 'only a box lattice can be joined';
  if (inJoin(project, id)) return 'it is joined already (a pair at most)';
  if (d.parentId !== null) return 'it is nested in another lattice (take it out first)';
  if (Object.values(project.deformers).some((x) => x.kind === 'lattice' && x.parentId === id)) return 'a lattice is nested in it (take that out first)';
  return null;
}

/**
 * Joins a new lattice to lattice `partnerId` across its face `partnerFace` (the chapter's
 * joined Bezier solids): the same frame and divisions, moved one lattice along the axis
 * across that face, so its opposite face lies on it; C0 shares the face's points, C1 also
 * keeps the layers beside it collinear and evenly spaced. It goes just after its partner in
 * the stack, and starts with its shared points where its partner's are.
 */
export function joinNewLattice(project: Project, partnerId: Id, partnerFace: LatticeFace, continuity: JoinContinuity, timeSec = 0): { project: Project; deformerId: Id | null } {
  const a = project.deformers[partnerId];
  const mesh = Object.values(project.meshes).find((m) => m.stack.includes(partnerId));
  if (a?.kind !== 'lattice' || !mesh || joinRefusal(project, partnerId) !== null) return { project, deformerId: null };
  const axis = 'stu'.indexOf(partnerFace[0]!), far = partnerFace[1] === '1';
  const step = a.axes[axis]!;
  const origin = a.origin.map((x, c) => x + (far ? 1 : -1) * step[c]!) as Vec3;
  const face = `${partnerFace[0]}${far ? '0' : '1'}` as LatticeFace;
  const deformerId = nextId('f', Object.keys(project.deformers));
  const b: LatticeDoc = {
    id: deformerId, kind: 'lattice', name: `${a.name} (joined ${LATTICE_FACE_LABELS[partnerFace].split(' ')[0]})`, enabled: true,
    origin, axes: a.axes, divisions: a.divisions, points: latticeRestPoints(origin, a.axes, a.divisions), parentId: null,
    join: { partnerId, partnerFace, face, continuity },
  };
  const stack = mesh.stack.slice();
  stack.splice(stack.indexOf(partnerId) + 1, 0, deformerId);
  let next: Project = { ...project, deformers: { ...project.deformers, [deformerId]: b } };
  next = updateRecord(next, 'meshes', mesh.id, (m) => ({ ...m, stack }));
  return { project: followPartner(next, partnerId, timeSec), deformerId };
}

/** The second lattice's shared points set where its partner's make them (after a join or a change of continuity). */
function followPartner(project: Project, partnerId: Id, timeSec: number): Project {
  const follow = joinFollowers(project, partnerId, timeSec);
  return follow ? setDeformerNumbers(project, follow.id, follow.changes, timeSec) : project;
}

/** Makes lattice `id` a lattice of its own again (its points stay where they are). */
export function unjoinLattice(project: Project, id: Id): Project {
  return updateRecord(project, 'deformers', id, (d) => (isJoined(d) ? { ...d, join: null } : d));
}

/** C0 or C1 across the join; C1 moves the second lattice's layer beside the face into line with its partner's. */
export function setJoinContinuity(project: Project, id: Id, continuity: JoinContinuity, timeSec = 0): Project {
  const d = project.deformers[id];
  if (!isJoined(d) || d.join.continuity === continuity) return project;
  const next = updateRecord(project, 'deformers', id, (x) => (isJoined(x) ? { ...x, join: { ...x.join, continuity } } : x));
  return followPartner(next, d.join.partnerId, timeSec);
}
