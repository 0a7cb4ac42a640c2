import { nextId, type Id } from '../ids';
import type { Project, TrackKeyDoc } from '../schema/index';
import { removeTrackKey, TRACK_KEY_MERGE_SEC } from './track';
import { updateRecord } from './records';

/** A key of a track, as the dope sheet selects it. */
export interface KeyRef {
  readonly trackId: Id;
  readonly keyId: Id;
}

/** A copied key: its track, its time from the earliest copied key, and the rest of it. */
export interface CopiedKey {
  readonly trackId: Id;
  readonly offsetSec: number;
  readonly key: Omit<TrackKeyDoc, 'id' | 'timeSec'>;
}

const snap = (timeSec: number, fps: number) => Math.max(0, Math.round(timeSec * fps) / fps);

/** The selected keys grouped by track (unknown tracks and keys left out). */
function byTrack(project: Project, refs: readonly KeyRef[]): Map<Id, Set<Id>> {
  const out = new Map<Id, Set<Id>>();
  const ids = new Map<Id, Set<Id>>();
  for (const { trackId, keyId } of refs) {
    const track = project.tracks[trackId];
    if (!track) continue;
    if (!ids.has(trackId)) ids.set(trackId, new Set(track.keys.map((k) => k.id)));
    if (!ids.get(trackId)!.has(keyId)) continue;
    if (!out.has(trackId)) out.set(trackId, new Set());
    out.get(trackId)!.add(keyId);
  }
  return out;
}

/**
 * The selected keys retimed by `map` and snapped to frames. Where two keys of one track
 * would fall on one frame the change is not made (the project is returned as it was), so a
 * drag stops at the frame before; keys may pass the others of their track, which stay in time
 * order.
 */
function retime(project: Project, refs: readonly KeyRef[], map: (timeSec: number) => number, fps: number): Project {
  let next = project;
  for (const [trackId, ids] of byTrack(project, refs)) {
    const track = project.tracks[trackId]!;
    const keys = track.keys.map((k) => (ids.has(k.id) ? { ...k, timeSec: snap(map(k.timeSec), fps) } : k)).sort((a, b) => a.timeSec - b.timeSec);
    if (keys.some((k, i) => !Number.isFinite(k.timeSec) || (i > 0 && !(k.timeSec - keys[i - 1]!.timeSec > TRACK_KEY_MERGE_SEC)))) return project;
    if (keys.every((k, i) => k === track.keys[i])) continue;
    next = updateRecord(next, 'tracks', trackId, (t) => ({ ...t, keys }));
  }
  return next;
}

/** The selected keys moved by `deltaSec` (snapped to frames, never before 0). */
export function shiftKeys(project: Project, refs: readonly KeyRef[], deltaSec: number, fps: number): Project {
  if (!Number.isFinite(deltaSec)) return project;
  return retime(project, refs, (t) => t + deltaSec, fps);
}

/** The selected keys scaled in time by `factor` about `pivotSec` (the playhead), snapped to frames; factor > 0. */
export function scaleKeys(project: Project, refs: readonly KeyRef[], factor: number, pivotSec: number, fps: number): Project {
  if (!(factor > 0) || !Number.isFinite(factor) || !Number.isFinite(pivotSec)) return project;
  return retime(project, refs, (t) => pivotSec + (t - pivotSec) * factor, fps);
}

/** The selected keys removed; a track that loses its last key stops animating, its field keeping that key's value. */
export function deleteKeys(project: Project, refs: readonly KeyRef[]): Project {
  let next = project;
  for (const { trackId, keyId } of refs) next = removeTrackKey(next, trackId, keyId);
  return next;
}

/** The selected keys as copied: their times from the earliest of them. */
export function copyKeys(project: Project, refs: readonly KeyRef[]): CopiedKey[] {
  const found = refs.flatMap(({ trackId, keyId }) => {
    const key = project.tracks[trackId]?.keys.find((k) => k.id === keyId);
    return key ? [{ trackId, key }] : [];
  });
  const earliest = Math.min(...found.map((f) => f.key.timeSec));
  return found.map(({ trackId, key: { id: _, timeSec, ...rest } }) => ({ trackId, offsetSec: timeSec - earliest, key: rest }));
}

/**
 * The copied keys pasted with the earliest at `atSec` (snapped to frames), each into its own
 * track (a track since removed is skipped); a key already at that frame is replaced. Returns
 * the pasted keys, to select them.
 */
export function pasteKeys(project: Project, copied: readonly CopiedKey[], atSec: number, fps: number): { project: Project; refs: KeyRef[] } {
  let next = project;
  const refs: KeyRef[] = [];
  for (const { trackId, offsetSec, key } of copied) {
    const track = next.tracks[trackId];
    if (!track || !Number.isFinite(atSec)) continue;
    const timeSec = snap(atSec + offsetSec, fps);
    const same = track.keys.find((k) => Math.abs(k.timeSec - timeSec) <= TRACK_KEY_MERGE_SEC);
    const keyId = same?.id ?? nextId('a', track.keys);
    const pasted: TrackKeyDoc = { ...key, id: keyId, timeSec };
    const keys = [...track.keys.filter((k) => k.id !== keyId), pasted].sort((a, b) => a.timeSec - b.timeSec);
    next = updateRecord(next, 'tracks', trackId, (t) => ({ ...t, keys }));
    refs.push({ trackId, keyId });
  }
  return { project: next, refs };
}
