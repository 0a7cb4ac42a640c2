import { InvalidInputError } from '../../engine/index';
import { withFieldValues } from '../schema/fields';
import type { DeformerDoc, Project, TrackDoc } from '../schema/index';
import { enforceJoin, isJoined } from './joined';
import { trackCurve, tracksOfRecord } from './track';

/**
 * The stack with each joined lattice's face (and for C1 its next layer) where its partner's
 * make them, at this time: the partner leads, so keys of either lattice agree at every time.
 * A join whose faces do not meet is left as it is (the stack reports it).
 */
export function withJoinsKept(stack: DeformerDoc[]): DeformerDoc[] {
  if (!stack.some(isJoined)) return stack;
  return stack.map((d) => {
    if (!isJoined(d)) return d;
    const partner = stack.find((x) => x.id === d.join.partnerId);
    if (partner?.kind !== 'lattice') return d;
    try {
      return { ...d, points: Array.from(enforceJoin(partner, d, 'a').b) };
    } catch (error) {
      if (error instanceof InvalidInputError) return d;
      throw error;
    }
  });
}

export function withTracks(deformer: DeformerDoc, tracks: ReadonlyMap<string, TrackDoc>, timeSec: number): DeformerDoc {
  if (tracks.size === 0) return deformer;
  // every animated number at once: one copy of a list however many of its numbers are keyed (a lattice's points)
  return withFieldValues(deformer, [...tracks].map(([field, track]) => [field, trackCurve(track).evaluate(timeSec)] as const));
}

/** Deformer `deformerId` with its own tracks applied at `timeSec` (a joined lattice's shared points not yet its partner's). */
export function deformerOwnAt(project: Project, deformerId: string, timeSec: number): DeformerDoc | undefined {
  const deformer = project.deformers[deformerId];
  return deformer && withTracks(deformer, tracksOfRecord(project.tracks, 'deformers', deformerId), timeSec);
}

/** Deformer `deformerId` as it is at `timeSec`: its numbers that have tracks set from them (and a joined lattice's shared points its partner's). */
export function deformerAt(project: Project, deformerId: string, timeSec: number): DeformerDoc | undefined {
  const deformer = deformerOwnAt(project, deformerId, timeSec);
  const partner = isJoined(deformer) ? deformerOwnAt(project, deformer.join.partnerId, timeSec) : undefined;
  return partner ? withJoinsKept([partner, deformer!])[1] : deformer;
}


/**
 * What keeps a join after lattice `editedId` changed at `timeSec`: the other lattice of its
 * pair and its numbers that must follow (the shared face, and for C1 the layer beside it), or
 * null when the lattice is joined to nothing, nothing has to follow, or the faces do not meet.
 */
export function joinFollowers(project: Project, editedId: string, timeSec: number): { id: string; changes: Array<readonly [string, number]> } | null {
  const edited = project.deformers[editedId];
  if (edited?.kind !== 'lattice') return null;
  const joined = isJoined(edited) ? edited : Object.values(project.deformers).find((d) => isJoined(d) && d.join.partnerId === editedId);
  if (!isJoined(joined)) return null;
  const a = deformerOwnAt(project, joined.join.partnerId, timeSec), b = deformerOwnAt(project, joined.id, timeSec);
  if (a?.kind !== 'lattice' || !isJoined(b)) return null;
  const leader = joined.id === editedId ? 'b' : 'a';
  let kept: { a: Float64Array; b: Float64Array };
  try {
    kept = enforceJoin(a, b, leader);
  } catch (error) {
    if (error instanceof InvalidInputError) return null;
    throw error;
  }
  const [follower, values] = leader === 'b' ? [a, kept.a] : [b, kept.b];
  const changes: Array<readonly [string, number]> = [];
  values.forEach((v, q) => { if (v !== follower.points[q]) changes.push([`points.${q}`, v]); });
  return changes.length > 0 ? { id: follower.id, changes } : null;
}
