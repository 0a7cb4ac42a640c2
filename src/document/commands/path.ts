import { curveDescriptor, type CurveKind } from '../../engine/index';
import { nextId, type Id } from '../ids';
import { pathKey } from '../sample';
import type { PathDoc, PathKey, Project, Vec3 } from '../schema/index';
import { updateItem, updateRecord } from './records';
import { pruneTracks, setNumbersAt } from './track';

function withPath(project: Project, pathId: Id, edit: (path: PathDoc) => PathDoc): Project {
  return updateRecord(project, 'paths', pathId, edit);
}
function withKey(project: Project, pathId: Id, keyId: Id, edit: (key: PathKey) => PathKey): Project {
  return withPath(project, pathId, (path) => {
    const keys = updateItem(path.keys, keyId, edit);
    return keys === path.keys ? path : { ...path, keys };
  });
}

/** Inserts a key at `index` along the path (clamped to the ends); returns its new id too. */
export function insertPathKey(project: Project, pathId: Id, index: number, position: Vec3): { project: Project; keyId: Id | null } {
  const path = project.paths[pathId];
  if (!path) return { project, keyId: null };
  const keyId = nextId('k', path.keys);
  const keys = path.keys.slice();
  keys.splice(Math.max(0, Math.min(index, keys.length)), 0, pathKey(keyId, position));
  return { project: withPath(project, pathId, (p) => ({ ...p, keys })), keyId };
}

/** Moves a key; where its position is animated, the move keys it at `timeSec`. */
export function movePathKey(project: Project, pathId: Id, keyId: Id, position: Vec3, timeSec = 0): Project {
  return setNumbersAt(project, 'paths', pathId, position.map((v, d) => [`keys.${keyId}.position.${d}`, v] as const), timeSec);
}

/** Removes a key, and the tracks that animated its numbers. */
export function removePathKey(project: Project, pathId: Id, keyId: Id): Project {
  return pruneTracks(withPath(project, pathId, (path) => {
    const keys = path.keys.filter((k) => k.id !== keyId);
    return keys.length === path.keys.length ? path : { ...path, keys };
  }));
}

/** Sets a key's tangent; null returns it to automatic. */
export function setPathKeyTangent(project: Project, pathId: Id, keyId: Id, tangent: Vec3 | null): Project {
  // automatic again: tracks that animated the tangent's numbers go
  return pruneTracks(withKey(project, pathId, keyId, (key) => ({ ...key, tangent })));
}

/** Sets a key's Kochanek-Bartels parameters; where one is animated, it is keyed at `timeSec`. */
export function setPathKeyShape(project: Project, pathId: Id, keyId: Id, shape: Partial<Pick<PathKey, 'tension' | 'continuity' | 'bias'>>, timeSec = 0): Project {
  return setNumbersAt(project, 'paths', pathId, Object.entries(shape).map(([name, v]) => [`keys.${keyId}.${name}`, v] as const), timeSec);
}

/**
 * Changes the curve kind. The knot spacing and Closed are kept as they were, so switching
 * to another kind and back gives the same curve; a kind uses the nearest spacing it has
 * (effectiveParameterization) and closes only if it can.
 */
export function setPathKind(project: Project, pathId: Id, kind: CurveKind): Project {
  return withPath(project, pathId, (path) => ({ ...path, kind }));
}

export function setParameterization(project: Project, pathId: Id, parameterization: PathDoc['parameterization']): Project {
  return withPath(project, pathId, (path) => ({ ...path, parameterization }));
}

export function setClosed(project: Project, pathId: Id, closed: boolean): Project {
  return withPath(project, pathId, (path) => ({ ...path, closed: curveDescriptor(path.kind).closable && closed }));
}

/** Smallest time between two timed keys of a path. */
export const MIN_KEY_TIME_GAP_SEC = 1e-3;

/**
 * Times key `keyId` (null: no time), kept after the timed key before it and before the
 * timed key after it (timed keys are reached in path order), at least `minGapSec` (a frame,
 * from the editor) from each, and within [0, durationSec].
 */
export function setPathKeyTime(project: Project, pathId: Id, keyId: Id, timeSec: number | null, minGapSec = MIN_KEY_TIME_GAP_SEC): Project {
  const path = project.paths[pathId];
  const index = path?.keys.findIndex((k) => k.id === keyId) ?? -1;
  if (!path || index < 0) return project;
  if (timeSec === null) return withKey(project, pathId, keyId, (key) => ({ ...key, timeSec: null }));
  const before = path.keys.slice(0, index).reverse().find((k) => k.timeSec !== null)?.timeSec ?? null;
  const after = path.keys.slice(index + 1).find((k) => k.timeSec !== null)?.timeSec ?? null;
  // and within the scene: a key timed after the end could never be reached
  const low = before === null ? 0 : before + minGapSec, high = Math.min(project.durationSec, after === null ? Infinity : after - minGapSec);
  // neighbours closer than two gaps: the key keeps its time (or cannot be timed between them)
  if (low > high) return project;
  return withKey(project, pathId, keyId, (key) => ({ ...key, timeSec: Math.min(high, Math.max(low, timeSec)) }));
}
