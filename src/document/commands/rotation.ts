import { eulerNear, quatFromEuler, type EulerOrder } from '../../engine/index';
import { nextId, type Id } from '../ids';
import type { Project, Quat, RotationDoc, Vec3 } from '../schema/index';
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
  next.splice(keys.filter((k) => k.timeSec < t).length, 0, { id: keyId, timeSec: t, q, euler: null });
  return { project: withRotation(project, objectId, (r) => ({ ...r, keys: next })), keyId };
}

const DEG = Math.PI / 180;

/**
 * Sets a key's orientation (a gizmo, typed axis and angle). Typed Euler angles it had are
 * kept as the nearest angles of the new orientation, so a spin the key carried carries on.
 */
export function setRotationKeyQuat(project: Project, objectId: Id, keyId: Id, q: Quat): Project {
  return withRotation(project, objectId, (r) => {
    const keys = updateItem(r.keys, keyId, (k) => {
      if (!k.euler) return { ...k, q };
      const near = eulerNear(new Float64Array(3), q, r.eulerOrder, k.euler.map((x) => x * DEG));
      return { ...k, q, euler: Array.from(near, (x) => Math.round((x / DEG) * 1e9) / 1e9) as Vec3 };
    });
    return keys === r.keys ? r : { ...r, keys };
  });
}

/** Sets a key's Euler angles (degrees, in the track's order) and the orientation they give: 0 to 360 is a spin. */
export function setRotationKeyEuler(project: Project, objectId: Id, keyId: Id, degrees: Vec3): Project {
  return withRotation(project, objectId, (r) => {
    const q = Array.from(quatFromEuler(new Float64Array(4), degrees.map((x) => x * DEG), r.eulerOrder)) as Quat;
    const keys = updateItem(r.keys, keyId, (k) => ({ ...k, q, euler: degrees }));
    return keys === r.keys ? r : { ...r, keys };
  });
}

/**
 * The order the track's Euler angles are in. Typed angles stay as typed and the
 * orientations they give follow the new order (as changing an Euler mode reinterprets the
 * channels); keys without typed angles keep their orientation.
 */
export function setRotationEulerOrder(project: Project, objectId: Id, eulerOrder: EulerOrder): Project {
  return withRotation(project, objectId, (r) => ({
    ...r, eulerOrder,
    keys: r.keys.map((k) => (k.euler ? { ...k, q: Array.from(quatFromEuler(new Float64Array(4), k.euler.map((x) => x * DEG), eulerOrder)) as Quat } : k)),
  }));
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
