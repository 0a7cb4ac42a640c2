import { nextId, type Id } from '../ids';
import { fieldValue, withFieldValue, withFieldValues } from '../schema/fields';
import type { Project, TrackDoc, TrackKeyDoc, TrackTarget } from '../schema/index';
import { trackCurve } from '../evaluate/track';
import { updateItem, updateRecord } from './records';

/** Two keys closer than this (seconds) are one key: keying again there changes it. */
export const TRACK_KEY_MERGE_SEC = 1e-6;

/** The track that animates `target`, or undefined. */
export function trackOf(project: Project, target: TrackTarget): TrackDoc | undefined {
  for (const track of Object.values(project.tracks)) {
    const t = track.target;
    if (t.collection === target.collection && t.recordId === target.recordId && t.field === target.field) return track;
  }
  return undefined;
}

function newKey(id: Id, timeSec: number, value: number): TrackKeyDoc {
  return { id, timeSec, value, interpolation: 'bezier', handleType: 'auto-clamped', inHandle: null, outHandle: null };
}

/**
 * Keys `target` at `timeSec` with `value` (I over a field, as in Blender): the key there
 * changes, or a key is added in time order; the first key starts the track. The field's own
 * value is set too, so that removing the track later keeps what was keyed last.
 */
export function keyField(project: Project, target: TrackTarget, timeSec: number, value: number): { project: Project; keyId: Id | null } {
  const record = project[target.collection][target.recordId];
  if (!record || fieldValue(record, target.field) === undefined || !Number.isFinite(value) || !(timeSec >= 0)) return { project, keyId: null };
  const track = trackOf(project, target);
  if (!track) {
    const trackId = nextId('a', Object.keys(project.tracks));
    const created: TrackDoc = { id: trackId, target, keys: [newKey('a1', timeSec, value)] };
    return { project: { ...project, tracks: { ...project.tracks, [trackId]: created } }, keyId: 'a1' };
  }
  const at = track.keys.findIndex((k) => Math.abs(k.timeSec - timeSec) <= TRACK_KEY_MERGE_SEC);
  if (at >= 0) {
    const key = track.keys[at]!;
    if (key.value === value) return { project, keyId: key.id };
    return { project: updateRecord(project, 'tracks', track.id, (t) => ({ ...t, keys: updateItem(t.keys, key.id, (k) => ({ ...k, value })) })), keyId: key.id };
  }
  const keyId = nextId('a', track.keys);
  const keys = [...track.keys, newKey(keyId, timeSec, value)].sort((a, b) => a.timeSec - b.timeSec);
  return { project: updateRecord(project, 'tracks', track.id, (t) => ({ ...t, keys })), keyId };
}

/**
 * Where `target` is animated, keys it at `timeSec` (a typed or dragged value on an animated
 * field) and returns the project; null where it has no track, for the caller to set the value.
 */
export function setAnimatedField(project: Project, target: TrackTarget, value: number, timeSec: number): Project | null {
  if (!trackOf(project, target)) return null;
  return keyField(project, target, timeSec, value).project;
}

/**
 * Removes key `keyId`; removing the last key removes the track, and the field keeps the
 * value that key had (so the object looks the same at that time).
 */
export function removeTrackKey(project: Project, trackId: Id, keyId: Id): Project {
  const track = project.tracks[trackId];
  if (!track) return project;
  const key = track.keys.find((k) => k.id === keyId);
  if (!key) return project;
  if (track.keys.length > 1) return updateRecord(project, 'tracks', trackId, (t) => ({ ...t, keys: t.keys.filter((k) => k.id !== keyId) }));
  return stopAnimating(project, trackId, key.value);
}

/**
 * Stops animating: the track goes and the field keeps `value` (the value it had at the
 * playhead, as After Effects' stopwatch does).
 */
export function stopAnimating(project: Project, trackId: Id, value: number): Project {
  const track = project.tracks[trackId];
  if (!track) return project;
  const { [trackId]: _, ...tracks } = project.tracks;
  const { collection, recordId, field } = track.target;
  const next = { ...project, tracks };
  return updateRecord(next, collection, recordId, (r) => withFieldValue(r, field, value));
}

/** Moves a key in time, kept between its neighbours (TRACK_KEY_MERGE_SEC from each) and at or after 0. */
export function moveTrackKey(project: Project, trackId: Id, keyId: Id, timeSec: number): Project {
  return updateRecord(project, 'tracks', trackId, (t) => {
    const i = t.keys.findIndex((k) => k.id === keyId);
    if (i < 0 || !Number.isFinite(timeSec)) return t;
    const earliest = i > 0 ? t.keys[i - 1]!.timeSec + TRACK_KEY_MERGE_SEC * 2 : 0;
    const latest = i + 1 < t.keys.length ? t.keys[i + 1]!.timeSec - TRACK_KEY_MERGE_SEC * 2 : Infinity;
    const clamped = Math.min(latest, Math.max(earliest, timeSec));
    if (clamped === t.keys[i]!.timeSec || earliest > latest) return t;
    return { ...t, keys: updateItem(t.keys, keyId, (k) => ({ ...k, timeSec: clamped })) };
  });
}

/** Removes every track of record `recordId` (when the record goes). */
export function removeTracksOf(project: Project, collection: TrackTarget['collection'], recordId: Id): Project {
  const kept = Object.entries(project.tracks).filter(([, t]) => !(t.target.collection === collection && t.target.recordId === recordId));
  return kept.length === Object.keys(project.tracks).length ? project : { ...project, tracks: Object.fromEntries(kept) };
}

/**
 * Sets numbers of record `recordId` as an edit at `timeSec` does: an animated number is keyed
 * there (the track decides its value at every time) where it changes, the others are set on
 * the record.
 */
export function setNumbersAt(project: Project, collection: TrackTarget['collection'], recordId: Id, changes: ReadonlyArray<readonly [string, number]>, timeSec: number): Project {
  const still: Array<readonly [string, number]> = [];
  let next = project;
  for (const [field, value] of changes) {
    const target = { collection, recordId, field };
    const track = trackOf(next, target);
    // an edit that leaves an animated number as it is then (the other coordinates of a dragged key) adds no key to it
    if (!track) still.push([field, value]);
    else if (trackCurve(track).evaluate(timeSec) !== value) next = keyField(next, target, timeSec, value).project;
  }
  return still.length === 0 ? next : updateRecord(next, collection, recordId, (r) => withFieldValues(r, still));
}

/** The project without the tracks whose number is gone (a path key, a target key or a timing key removed). */
export function pruneTracks(project: Project): Project {
  const kept = Object.entries(project.tracks).filter(([, t]) => {
    const record = project[t.target.collection][t.target.recordId];
    return record !== undefined && fieldValue(record, t.target.field) !== undefined;
  });
  return kept.length === Object.keys(project.tracks).length ? project : { ...project, tracks: Object.fromEntries(kept) };
}
