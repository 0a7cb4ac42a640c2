import { distanceKeysFromEase } from '../../engine/index';
import { nextId, type Id } from '../ids';
import { buildEase } from '../evaluate/timing';
import type { DistanceKey, EasePreset, Project, TimingDoc, TimingKeyList, VelocityKey } from '../schema/index';
import { indexOfId, updateRecord } from './records';
import { pruneTracks } from './track';

function withTiming(project: Project, objectId: Id, edit: (timing: TimingDoc) => TimingDoc): Project {
  return updateRecord(project, 'objects', objectId, (object) => {
    const timing = edit(object.timing);
    return timing === object.timing ? object : { ...object, timing };
  });
}

/** A timing key's value: distance s for distance keys, relative speed v for velocity keys. */
export function timingKeyValue(key: DistanceKey | VelocityKey): number {
  return 's' in key ? key.s : key.v;
}

function withValue(list: TimingKeyList, id: Id, t: number, value: number): DistanceKey | VelocityKey {
  return list === 'distanceKeys' ? { id, t, s: value } : { id, t, v: value };
}

function keysOf(timing: TimingDoc, list: TimingKeyList): readonly (DistanceKey | VelocityKey)[] {
  return timing[list];
}

export function setTimingMode(project: Project, objectId: Id, mode: TimingDoc['mode']): Project {
  return withTiming(project, objectId, (t) => ({ ...t, mode }));
}

/**
 * Sets preset parameters, keeping k1 <= k2 and t1 <= t2: moving one past the other
 * pushes the other along, as two range handles do.
 */
export function setPreset(project: Project, objectId: Id, change: Partial<{ kind: EasePreset; k1: number; k2: number; t1: number; t2: number }>): Project {
  return withTiming(project, objectId, (timing) => {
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

/** Smallest time between two keys of a timing curve. */
export const MIN_KEY_GAP = 1e-3;

/**
 * Where a key of a timing curve may go: strictly between its neighbours in time; in
 * distance no lower than the key before and no higher than the key after (anything else
 * needs negative speed); velocity never below zero. End keys stay at t = 0 and t = 1,
 * and the distance curve's ends stay at (0, 0) and (1, 1). null for an id that is not there.
 */
export function timingKeyBounds(timing: TimingDoc, list: TimingKeyList, keyId: Id): { tMin: number; tMax: number; yMin: number; yMax: number } | null {
  const keys = keysOf(timing, list);
  const index = indexOfId(keys, keyId);
  if (index < 0) return null;
  const key = keys[index]!;
  const last = keys.length - 1;
  const fixedTime = index === 0 || index === last;
  let tMin = fixedTime ? key.t : keys[index - 1]!.t + MIN_KEY_GAP;
  let tMax = fixedTime ? key.t : keys[index + 1]!.t - MIN_KEY_GAP;
  // neighbours closer than two gaps (possible in a file): the key stays where it is in time
  if (tMin > tMax) tMin = tMax = key.t;
  if (list === 'distanceKeys') {
    if (fixedTime) return { tMin, tMax, yMin: timingKeyValue(key), yMax: timingKeyValue(key) };
    return { tMin, tMax, yMin: timingKeyValue(keys[index - 1]!), yMax: timingKeyValue(keys[index + 1]!) };
  }
  return { tMin, tMax, yMin: 0, yMax: Infinity };
}

export function moveTimingKey(project: Project, objectId: Id, list: TimingKeyList, keyId: Id, t: number, value: number): Project {
  return withTiming(project, objectId, (timing) => {
    const b = timingKeyBounds(timing, list, keyId);
    if (!b) return timing;
    const key = withValue(list, keyId, Math.min(b.tMax, Math.max(b.tMin, t)), Math.min(b.yMax, Math.max(b.yMin, value)));
    return { ...timing, [list]: keysOf(timing, list).map((k) => (k.id === keyId ? key : k)) };
  });
}

/** Inserts a key at time t (between existing keys), at a value clamped to stay valid; keyId null when t has no room. */
export function insertTimingKey(project: Project, objectId: Id, list: TimingKeyList, t: number, value: number): { project: Project; keyId: Id | null } {
  const timing = project.objects[objectId]?.timing;
  if (!timing) return { project, keyId: null };
  const keys = keysOf(timing, list);
  const index = keys.findIndex((k) => k.t > t);
  if (index <= 0) return { project, keyId: null };
  const before = keys[index - 1]!, after = keys[index]!;
  if (t - before.t < MIN_KEY_GAP || after.t - t < MIN_KEY_GAP) return { project, keyId: null };
  const clamped = list === 'distanceKeys' ? Math.min(timingKeyValue(after), Math.max(timingKeyValue(before), value)) : Math.max(0, value);
  const keyId = nextId(list === 'distanceKeys' ? 'd' : 'v', keys);
  const next = keys.slice();
  next.splice(index, 0, withValue(list, keyId, t, clamped));
  return { project: withTiming(project, objectId, (tm) => ({ ...tm, [list]: next })), keyId };
}

/** Removes an interior key; the two end keys stay. */
export function removeTimingKey(project: Project, objectId: Id, list: TimingKeyList, keyId: Id): Project {
  return pruneTracks(withTiming(project, objectId, (timing) => {
    const keys = keysOf(timing, list);
    const index = indexOfId(keys, keyId);
    if (index <= 0 || index >= keys.length - 1) return timing;
    return { ...timing, [list]: keys.filter((k) => k.id !== keyId) };
  }));
}

/**
 * Replaces the keys of `list` by keys that give back the ease preset, so switching from an
 * ease to keys starts from the motion the animator had: distance keys placed where the
 * ease needs them (the engine's distanceKeysFromEase: speed within 1 % of the ease's,
 * its end speeds, the parabolic slope rule, keys at least a frame apart), velocity keys
 * (t, ease'(t)) at `count` + 1 equal times. The preset is left as it was.
 */
export function timingKeysFromPreset(project: Project, objectId: Id, list: TimingKeyList, count = 8): Project {
  const timing = project.objects[objectId]?.timing;
  if (!timing) return project;
  const built = buildEase({ ...timing, mode: 'preset' });
  if (!built.ok) return project;
  const ease = built.value;
  if (list === 'distanceKeys') {
    const keys = distanceKeysFromEase(ease, { minGap: Math.max(1 / 64, 1 / Math.max(1, project.fps * project.durationSec)) });
    return withTiming(project, objectId, (tm) => ({
      ...tm,
      distanceKeys: keys.pairs.map(([t, s], i) => ({ id: `d${i + 1}`, t, s })),
      distanceSlopes: { interior: keys.interiorSlopes, start: keys.startSlope, end: keys.endSlope },
    }));
  }
  const keys = Array.from({ length: count + 1 }, (_, i) => ({ id: `v${i + 1}`, t: i / count, v: Math.max(0, ease.velocity(i / count)) }));
  if (keys.every((k) => k.v === 0)) return project;
  return withTiming(project, objectId, (tm) => ({ ...tm, velocityKeys: keys }));
}

/** Sets how the distance curve is sloped at its keys (see TimingDoc.distanceSlopes). */
export function setDistanceSlopes(project: Project, objectId: Id, change: Partial<TimingDoc['distanceSlopes']>): Project {
  return withTiming(project, objectId, (timing) => ({ ...timing, distanceSlopes: { ...timing.distanceSlopes, ...change } }));
}
