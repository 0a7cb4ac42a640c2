import type { Id } from '../ids';
import type { Project } from '../schema/index';
import { removeRotationKey } from './rotation';
import { updateRecord } from './records';
import { removeShapeKey } from './shape';
import { removeTrackKey } from './track';

/**
 * A row of keys in time the dope sheet selects and moves: a track's (its id), an object's
 * orientation keys (`rotation/<objectId>`: quaternion keys) or a shape's key outlines
 * (`shape/<shapeId>`). Track ids never hold a slash, so the three never meet.
 */
export type LaneId = Id | `rotation/${Id}` | `shape/${Id}`;

/** A key of a lane: every kind has an id and a time; the rest (a value, a quaternion, an outline) travels with it. */
export interface LaneKey {
  readonly id: Id;
  readonly timeSec: number;
}

export interface Lane {
  readonly id: LaneId;
  readonly keys: readonly LaneKey[];
  /** The project with this lane's keys replaced (the same kind of keys, retimed, in time order). */
  withKeys(project: Project, keys: readonly LaneKey[]): Project;
  /** The project without key `keyId` (a track's last key stops the animation, its number keeping that key's value). */
  remove(project: Project, keyId: Id): Project;
  /** The prefix of the ids a new key of this lane takes. */
  readonly idPrefix: string;
}

export const rotationLaneId = (objectId: Id): LaneId => `rotation/${objectId}`;
export const shapeLaneId = (shapeId: Id): LaneId => `shape/${shapeId}`;

/** The lane `laneId` names, or null where it names nothing (a record since removed, an object with no orientation keys). */
export function laneOf(project: Project, laneId: LaneId): Lane | null {
  const slash = laneId.indexOf('/');
  if (slash < 0) {
    const track = project.tracks[laneId];
    return track ? {
      id: laneId, keys: track.keys, idPrefix: 'a',
      withKeys: (p, keys) => updateRecord(p, 'tracks', laneId, (t) => ({ ...t, keys: keys as typeof t.keys })),
      remove: (p, keyId) => removeTrackKey(p, laneId, keyId),
    } : null;
  }
  const kind = laneId.slice(0, slash), recordId = laneId.slice(slash + 1);
  if (kind === 'rotation') {
    const object = project.objects[recordId];
    return object && object.rotation.keys.length > 0 ? {
      id: laneId, keys: object.rotation.keys, idPrefix: 'r',
      withKeys: (p, keys) => updateRecord(p, 'objects', recordId, (o) => ({ ...o, rotation: { ...o.rotation, keys: keys as typeof o.rotation.keys } })),
      remove: (p, keyId) => removeRotationKey(p, recordId, keyId),
    } : null;
  }
  if (kind === 'shape') {
    const shape = project.shapes[recordId];
    return shape && shape.keys.length > 0 ? {
      id: laneId, keys: shape.keys, idPrefix: 'k',
      withKeys: (p, keys) => updateRecord(p, 'shapes', recordId, (s) => ({ ...s, keys: keys as typeof s.keys })),
      remove: (p, keyId) => removeShapeKey(p, recordId, keyId),
    } : null;
  }
  return null;
}

/** Every lane with keys: the tracks, then the objects' orientation keys, then the shapes' outlines. */
export function lanesOf(project: Project): Lane[] {
  const ids: LaneId[] = [
    ...Object.keys(project.tracks),
    ...Object.keys(project.objects).map(rotationLaneId),
    ...Object.keys(project.shapes).map(shapeLaneId),
  ];
  return ids.flatMap((id) => laneOf(project, id) ?? []);
}
