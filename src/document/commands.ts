import { buildEase, CLOSABLE_KINDS, PARAMETERIZATIONS } from './derive';
import { pathKey } from './sample';
import type { CameraDoc, EasePreset, PathDoc, PathKey, Project, Quat, RotationDoc, TimingDoc, Vec3 } from './schema';

/**
 * Edits of the project, each a pure function returning a new project that shares every
 * part it did not change (so the history's diff is small and undo is exact). Each keeps
 * the project valid by its schema; engine-level limits (a B-spline needs 4 keys) are left
 * to the engine, whose message the editor shows.
 */

function withPath(project: Project, edit: (path: PathDoc) => PathDoc): Project {
  return { ...project, path: edit(project.path) };
}
function withKey(project: Project, index: number, edit: (key: PathKey) => PathKey): Project {
  return withPath(project, (path) => ({ ...path, keys: path.keys.map((k, i) => (i === index ? edit(k) : k)) }));
}
function withTiming(project: Project, edit: (timing: TimingDoc) => TimingDoc): Project {
  return { ...project, timing: edit(project.timing) };
}

export function insertKey(project: Project, index: number, position: Vec3): Project {
  return withPath(project, (path) => {
    const keys = path.keys.slice();
    keys.splice(Math.max(0, Math.min(index, keys.length)), 0, pathKey(position));
    return { ...path, keys };
  });
}

export function moveKey(project: Project, index: number, position: Vec3): Project {
  return withKey(project, index, (key) => ({ ...key, position }));
}

export function removeKey(project: Project, index: number): Project {
  return withPath(project, (path) => ({ ...path, keys: path.keys.filter((_, i) => i !== index) }));
}

/** Sets a key's tangent; null returns it to automatic. */
export function setKeyTangent(project: Project, index: number, tangent: Vec3 | null): Project {
  return withKey(project, index, (key) => ({ ...key, tangent }));
}

export function setKeyShape(project: Project, index: number, shape: Partial<Pick<PathKey, 'tension' | 'continuity' | 'bias'>>): Project {
  return withKey(project, index, (key) => ({ ...key, ...shape }));
}

/**
 * Changes the curve kind; where the new kind cannot use the current knot spacing
 * (blended parabolas have no centripetal form), the nearest one it has is chosen.
 */
export function setPathKind(project: Project, kind: PathDoc['kind']): Project {
  return withPath(project, (path) => {
    const allowed = PARAMETERIZATIONS[kind];
    const parameterization = allowed && !allowed.includes(path.parameterization) ? 'chordal' : path.parameterization;
    return { ...path, kind, parameterization, closed: CLOSABLE_KINDS.has(kind) ? path.closed : false };
  });
}

export function setParameterization(project: Project, parameterization: PathDoc['parameterization']): Project {
  return withPath(project, (path) => ({ ...path, parameterization }));
}

export function setClosed(project: Project, closed: boolean): Project {
  return withPath(project, (path) => ({ ...path, closed: CLOSABLE_KINDS.has(path.kind) && closed }));
}

export function setName(project: Project, name: string): Project {
  return { ...project, name: name.slice(0, 200) };
}

export function setFps(project: Project, fps: number): Project {
  return { ...project, fps: Math.round(Math.min(240, Math.max(1, fps)) * 1000) / 1000 };
}

export function setDuration(project: Project, durationSec: number): Project {
  return durationSec > 0 && Number.isFinite(durationSec) ? withTiming(project, (t) => ({ ...t, durationSec })) : project;
}

export function setTimingMode(project: Project, mode: TimingDoc['mode']): Project {
  return withTiming(project, (t) => ({ ...t, mode }));
}

/**
 * Sets preset parameters, keeping k1 <= k2 and t1 <= t2: moving one past the other
 * pushes the other along, as two range handles do.
 */
export function setPreset(project: Project, change: Partial<{ kind: EasePreset; k1: number; k2: number; t1: number; t2: number }>): Project {
  return withTiming(project, (timing) => {
    const preset = { ...timing.preset, ...change };
    for (const key of ['k1', 'k2', 't1', 't2'] as const) preset[key] = Math.min(1, Math.max(0, preset[key]));
    if (preset.k1 > preset.k2) {
      if ('k1' in change) preset.k2 = preset.k1;
      else preset.k1 = preset.k2;
    }
    if (preset.t1 > preset.t2) {
      if ('t1' in change) preset.t2 = preset.t1;
      else preset.t1 = preset.t2;
    }
    return { ...timing, preset };
  });
}

export type TimingKeyList = 'distanceKeys' | 'velocityKeys';

/** Smallest time between two keys of a timing curve. */
export const MIN_KEY_GAP = 1e-3;

/**
 * Where a key of a timing curve may go: strictly between its neighbours in time; in
 * distance no lower than the key before and no higher than the key after (anything else
 * needs negative speed); velocity never below zero. End keys stay at t = 0 and t = 1,
 * and the distance curve's ends stay at (0, 0) and (1, 1).
 */
export function timingKeyBounds(timing: TimingDoc, list: TimingKeyList, index: number): { tMin: number; tMax: number; yMin: number; yMax: number } {
  const keys = timing[list];
  const last = keys.length - 1;
  const fixedTime = index === 0 || index === last;
  let tMin = fixedTime ? keys[index]![0] : keys[index - 1]![0] + MIN_KEY_GAP;
  let tMax = fixedTime ? keys[index]![0] : keys[index + 1]![0] - MIN_KEY_GAP;
  // neighbours closer than two gaps (possible in a file): the key stays where it is in time
  if (tMin > tMax) tMin = tMax = keys[index]![0];
  if (list === 'distanceKeys') {
    if (fixedTime) return { tMin, tMax, yMin: keys[index]![1], yMax: keys[index]![1] };
    return { tMin, tMax, yMin: keys[index - 1]![1], yMax: keys[index + 1]![1] };
  }
  return { tMin, tMax, yMin: 0, yMax: Infinity };
}

export function moveTimingKey(project: Project, list: TimingKeyList, index: number, t: number, y: number): Project {
  return withTiming(project, (timing) => {
    const b = timingKeyBounds(timing, list, index);
    const key: [number, number] = [Math.min(b.tMax, Math.max(b.tMin, t)), Math.min(b.yMax, Math.max(b.yMin, y))];
    return { ...timing, [list]: timing[list].map((k, i) => (i === index ? key : k)) };
  });
}

/** Inserts a key at time t (between existing keys), at value y clamped to stay valid. */
export function insertTimingKey(project: Project, list: TimingKeyList, t: number, y: number): { project: Project; index: number } {
  const keys = project.timing[list];
  let index = keys.findIndex((k) => k[0] > t);
  if (index <= 0) return { project, index: -1 };
  const before = keys[index - 1]!, after = keys[index]!;
  if (t - before[0] < MIN_KEY_GAP || after[0] - t < MIN_KEY_GAP) return { project, index: -1 };
  const value = list === 'distanceKeys' ? Math.min(after[1], Math.max(before[1], y)) : Math.max(0, y);
  const next = keys.slice();
  next.splice(index, 0, [t, value]);
  return { project: withTiming(project, (timing) => ({ ...timing, [list]: next })), index };
}

/** Removes an interior key; the two end keys stay. */
export function removeTimingKey(project: Project, list: TimingKeyList, index: number): Project {
  const keys = project.timing[list];
  if (index <= 0 || index >= keys.length - 1) return project;
  return withTiming(project, (timing) => ({ ...timing, [list]: keys.filter((_, i) => i !== index) }));
}

/** Replaces the whole project (opening a file), as one undoable step. */
export function replaceProject(_: Project, next: Project): Project {
  return next;
}

// orientation keys

function withRotation(project: Project, edit: (rotation: RotationDoc) => RotationDoc): Project {
  return { ...project, rotation: edit(project.rotation) };
}

export function setRotationMethod(project: Project, method: RotationDoc['method']): Project {
  return withRotation(project, (r) => ({ ...r, method }));
}

export function setRotationTiming(project: Project, timing: RotationDoc['timing']): Project {
  return withRotation(project, (r) => ({ ...r, timing }));
}

/** Keys closer in time than this are the same key: setting one there replaces it. */
export const ROTATION_KEY_MERGE_SEC = 1e-3;

/** Sets the orientation at timeSec: replaces a key there, or inserts one in time order. */
export function setRotationKeyAt(project: Project, timeSec: number, q: Quat): { project: Project; index: number } {
  const keys = project.rotation.keys;
  const t = Math.max(0, timeSec);
  const existing = keys.findIndex((k) => Math.abs(k.timeSec - t) < ROTATION_KEY_MERGE_SEC);
  if (existing >= 0) {
    return { project: withRotation(project, (r) => ({ ...r, keys: keys.map((k, i) => (i === existing ? { ...k, q } : k)) })), index: existing };
  }
  const index = keys.filter((k) => k.timeSec < t).length;
  const next = keys.slice();
  next.splice(index, 0, { timeSec: t, q });
  return { project: withRotation(project, (r) => ({ ...r, keys: next })), index };
}

export function setRotationKeyQuat(project: Project, index: number, q: Quat): Project {
  return withRotation(project, (r) => ({ ...r, keys: r.keys.map((k, i) => (i === index ? { ...k, q } : k)) }));
}

/**
 * Moves a key in time, kept between its neighbours (so keys stay in order), at least
 * `minGapSec` from each (one frame, from the editor) and at or after 0.
 */
export function moveRotationKeyTime(project: Project, index: number, timeSec: number, minGapSec = ROTATION_KEY_MERGE_SEC): Project {
  return withRotation(project, (r) => {
    const own = r.keys[index]!.timeSec;
    const before = r.keys[index - 1]?.timeSec ?? -Infinity;
    const after = r.keys[index + 1]?.timeSec ?? Infinity;
    const low = Math.max(before + minGapSec, 0), high = after - minGapSec;
    // neighbours closer than two gaps (possible in a file): the key stays where it is
    const t = low > high ? own : Math.min(high, Math.max(low, timeSec));
    return { ...r, keys: r.keys.map((k, i) => (i === index ? { ...k, timeSec: t } : k)) };
  });
}

export function removeRotationKey(project: Project, index: number): Project {
  return withRotation(project, (r) => ({ ...r, keys: r.keys.filter((_, i) => i !== index) }));
}

// the camera flying the path

/** Applies `edit` to the camera settings (each panel field is one such edit). */
export function updateCamera(project: Project, edit: (camera: CameraDoc) => CameraDoc): Project {
  return { ...project, camera: edit(project.camera) };
}

export function setLookAt(project: Project, change: Partial<CameraDoc['lookAt']>): Project {
  return updateCamera(project, (c) => ({ ...c, lookAt: { ...c.lookAt, ...change } }));
}

export function setBank(project: Project, change: Partial<CameraDoc['bank']>): Project {
  return updateCamera(project, (c) => ({ ...c, bank: { ...c.bank, ...change } }));
}

/** Replaces the path and sets the camera for it: a demo from the camera demo set. */
export function applyDemo(project: Project, demo: { name: string; path: PathDoc; camera: CameraDoc; durationSec: number }): Project {
  return {
    ...project,
    name: demo.name,
    path: demo.path,
    camera: demo.camera,
    timing: { ...project.timing, durationSec: demo.durationSec },
  };
}

/**
 * Replaces the keys of `list` by samples of the ease preset at `count` + 1 equal times, so
 * switching from an ease to keys starts from the motion the animator had rather than from
 * unrelated keys: distance keys (t, ease(t)), velocity keys (t, ease'(t)). Ends are exact
 * ((0, 0) and (1, 1) for distance); the preset is left as it was.
 */
export function timingKeysFromPreset(project: Project, list: 'distanceKeys' | 'velocityKeys', count = 8): Project {
  const built = buildEase({ ...project.timing, mode: 'preset' });
  if (!built.ok) return project;
  const ease = built.value;
  const keys = Array.from({ length: count + 1 }, (_, i): [number, number] => {
    const t = i / count;
    if (list === 'distanceKeys') return [t, i === 0 ? 0 : i === count ? 1 : Math.min(1, Math.max(0, ease(t)))];
    return [t, Math.max(0, ease.velocity(t))];
  });
  if (list === 'velocityKeys' && keys.every(([, v]) => v === 0)) return project;
  return withTiming(project, (timing) => ({ ...timing, [list]: keys }));
}
