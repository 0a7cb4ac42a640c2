import { nextId, type Id } from '../ids';
import type { CameraDoc, Project, Vec3 } from '../schema/index';
import { updateItem, updateRecord } from './records';
import { pruneTracks } from './track';

/** Applies `edit` to camera `cameraId`'s settings (each panel field is one such edit). */
export function updateCamera(project: Project, cameraId: Id, edit: (camera: CameraDoc) => CameraDoc): Project {
  return updateRecord(project, 'cameras', cameraId, edit);
}

export function setLookAt(project: Project, cameraId: Id, change: Partial<Omit<CameraDoc['lookAt'], 'path'>>): Project {
  return updateCamera(project, cameraId, (c) => ({ ...c, lookAt: { ...c.lookAt, ...change } }));
}

export function setBank(project: Project, cameraId: Id, change: Partial<CameraDoc['bank']>): Project {
  return updateCamera(project, cameraId, (c) => ({ ...c, bank: { ...c.bank, ...change } }));
}

/** Moves the look-at point ('point') or key `keyId` of the target's path. */
export function moveCameraTarget(project: Project, cameraId: Id, keyId: Id | null, position: Vec3): Project {
  return updateCamera(project, cameraId, (c) => {
    if (keyId === null) return { ...c, lookAt: { ...c.lookAt, point: position } };
    const path = updateItem(c.lookAt.path, keyId, (k) => ({ ...k, position }));
    return path === c.lookAt.path ? c : { ...c, lookAt: { ...c.lookAt, path } };
  });
}

/** Adds a key at the end of the target's path, continuing its last step; returns its id. */
export function appendCameraTargetKey(project: Project, cameraId: Id): { project: Project; keyId: Id | null } {
  const camera = project.cameras[cameraId];
  if (!camera) return { project, keyId: null };
  const keys = camera.lookAt.path;
  const last = keys[keys.length - 1]?.position ?? [0, 0, 0];
  const before = keys[keys.length - 2]?.position ?? [last[0] - 1, last[1], last[2]];
  const keyId = nextId('t', keys);
  const position: Vec3 = [2 * last[0] - before[0], 2 * last[1] - before[1], 2 * last[2] - before[2]];
  return { project: updateCamera(project, cameraId, (c) => ({ ...c, lookAt: { ...c.lookAt, path: [...keys, { id: keyId, position }] } })), keyId };
}

/** Removes a key of the target's path; its path keeps at least two. */
export function removeCameraTargetKey(project: Project, cameraId: Id, keyId: Id): Project {
  return pruneTracks(updateCamera(project, cameraId, (c) => {
    if (c.lookAt.path.length <= 2) return c;
    const path = c.lookAt.path.filter((k) => k.id !== keyId);
    return path.length === c.lookAt.path.length ? c : { ...c, lookAt: { ...c.lookAt, path } };
  }));
}
