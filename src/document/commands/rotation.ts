import { nextId, type Id } from '../ids';
import type { Project, Quat, RotationDoc } from '../schema/index';
import { indexOfId, updateItem, updateRecord } from './records';

function withRotation(project: Project, objectId: Id, edit: (rotation: RotationDoc) => RotationDoc): Project {
  return updateRecord(project, 'objects', objectId, (object) => {
    const rotation = edit(object.rotation);
    return rotation === object.rotation ? object : { ...object, rotation };
  });
}

export function setRotationMethod(project: Project, objectId: Id, method: RotationDoc['method']): Project {
  return withRotation(project, objectId, (r) => ({ ...r, method }));
}

export function setRotationTiming(project: Project, objectId: Id, timing: RotationDoc['timing']): Project {
  return withRotation(project, objectId, (r) => ({ ...r, timing }));
}

/** Keys closer in time than this are the same key: setting one there replaces it. */
export const ROTATION_KEY_MERGE_SEC = 1e-3;

/** Sets the orientation at timeSec: replaces a key there, or inserts one in time order; returns the key's id. */
export function setRotationKeyAt(project: Project, objectId: Id, timeSec: number, q: Quat): { project: Project; keyId: Id | null } {
  const keys = project.objects[objectId]?.rotation.keys;
  if (!keys) return { project, keyId: null };
  const t = Math.max(0, timeSec);
  const existing = keys.find((k) => Math.abs(k.timeSec - t) < ROTATION_KEY_MERGE_SEC);
  if (existing) return { project: setRotationKeyQuat(project, objectId, existing.id, q), keyId: existing.id };
  const keyId = nextId('r', keys);
  const next = keys.slice();
  next.splice(keys.filter((k) => k.timeSec < t).length, 0, { id: keyId, timeSec: t, q });
  return { project: withRotation(project, objectId, (r) => ({ ...r, keys: next })), keyId };
}

export function setRotationKeyQuat(project: Project, objectId: Id, keyId: Id, q: Quat): Project {
  return withRotation(project, objectId, (r) => {
    const keys = updateItem(r.keys, keyId, (k) => ({ ...k, q }));
    return keys === r.keys ? r : { ...r, keys };
  });
}

/**
 * The earliest and latest time key `keyId` may move to: `minGapSec` (one frame, from the
 * editor) from each neighbour, and not before 0. null for an id that is not there.
 */
export function rotationKeyTimeRange(rotation: RotationDoc, keyId: Id, minGapSec = ROTATION_KEY_MERGE_SEC): { earliest: number; latest: number } | null {
  const index = indexOfId(rotation.keys, keyId);
  if (index < 0) return null;
  const before = rotation.keys[index - 1]?.timeSec ?? -Infinity;
  const after = rotation.keys[index + 1]?.timeSec ?? Infinity;
  return { earliest: Math.max(before + minGapSec, 0), latest: after - minGapSec };
}

/** Moves a key in time, kept between its neighbours (so keys stay in order; see rotationKeyTimeRange). */
export function moveRotationKeyTime(project: Project, objectId: Id, keyId: Id, timeSec: number, minGapSec = ROTATION_KEY_MERGE_SEC): Project {
  return withRotation(project, objectId, (r) => {
    const range = rotationKeyTimeRange(r, keyId, minGapSec);
    if (!range) return r;
    // neighbours closer than two gaps (possible in a file): the key stays where it is
    const own = r.keys[indexOfId(r.keys, keyId)]!.timeSec;
    const t = range.earliest > range.latest ? own : Math.min(range.latest, Math.max(range.earliest, timeSec));
    return { ...r, keys: updateItem(r.keys, keyId, (k) => ({ ...k, timeSec: t })) };
  });
}

export function removeRotationKey(project: Project, objectId: Id, keyId: Id): Project {
  return withRotation(project, objectId, (r) => {
    const keys = r.keys.filter((k) => k.id !== keyId);
    return keys.length === r.keys.length ? r : { ...r, keys };
  });
}
