import { nextId, type Id } from '../ids';
import type { Project, TrackDoc } from '../schema/index';
import { laneOf, type LaneId, type LaneKey } from './lanes';
import { TRACK_KEY_MERGE_SEC } from './track';

/** A key of a lane (a track's, an object's orientation keys, a shape's outlines), as the dope sheet selects it. */
export interface LaneKeyRef {
  readonly laneId: LaneId;
  readonly keyId: Id;
}

/** A copied key: its lane, its time from the earliest copied key, and the rest of it (a value and handles, a quaternion, an outline). */
export interface CopiedKey {
  readonly laneId: LaneId;
  readonly offsetSec: number;
  readonly key: Readonly<Record<string, unknown>>;
}

const snap = (timeSec: number, fps: number) => Math.max(0, Math.round(timeSec * fps) / fps);

/** byLane's last answer for a selection: a drag retimes the same keys of the same project every step. */
const grouped = new WeakMap<readonly LaneKeyRef[], { project: Project; byLane: Map<LaneId, Set<Id>> }>();

/** The selected keys grouped by lane (unknown lanes and keys left out). */
function byLane(project: Project, refs: readonly LaneKeyRef[]): Map<LaneId, Set<Id>> {
  const last = grouped.get(refs);
  if (last?.project === project) return last.byLane;
  const out = new Map<LaneId, Set<Id>>();
  const ids = new Map<LaneId, Set<Id> | null>();
  for (const { laneId, keyId } of refs) {
    if (!ids.has(laneId)) ids.set(laneId, new Set(laneOf(project, laneId)?.keys.map((k) => k.id) ?? []));
    if (!ids.get(laneId)!.has(keyId)) continue;
    if (!out.has(laneId)) out.set(laneId, new Set());
    out.get(laneId)!.add(keyId);
  }
  grouped.set(refs, { project, byLane: out });
  return out;
}

const byTime = (a: { timeSec: number }, b: { timeSec: number }) => a.timeSec - b.timeSec;

/**
 * The selected keys retimed by `map` and snapped to frames. Where two keys of one lane
 * would fall on one frame the change is not made (the project is returned as it was), so a
 * drag stops at the frame before; keys may pass the others of their lane, which stay in time
 * order.
 */
function retime(project: Project, refs: readonly LaneKeyRef[], map: (timeSec: number) => number, fps: number): Project {
  let next = project;
  // the tracks retimed, put in with one copy of the project's tracks (a copy a lane is quadratic in the lanes)
  const tracks: Record<Id, TrackDoc> = {};
  let trackCount = 0;
  for (const [laneId, ids] of byLane(project, refs)) {
    const lane = laneOf(project, laneId)!;
    const keys = lane.keys.map((k) => (ids.has(k.id) ? { ...k, timeSec: snap(map(k.timeSec), fps) } : k));
    // a shift of a whole lane keeps its order: sorted only where keys passed others
    if (keys.some((k, i) => i > 0 && k.timeSec < keys[i - 1]!.timeSec)) keys.sort(byTime);
    if (keys.some((k, i) => !Number.isFinite(k.timeSec) || (i > 0 && !(k.timeSec - keys[i - 1]!.timeSec > TRACK_KEY_MERGE_SEC)))) return project;
    if (keys.every((k, i) => k === lane.keys[i])) continue;
    const track = project.tracks[laneId];
    if (track && track.keys === lane.keys) {
      tracks[laneId] = { ...track, keys: keys as TrackDoc['keys'] };
      trackCount++;
    } else next = lane.withKeys(next, keys);
  }
  return trackCount === 0 ? next : { ...next, tracks: { ...next.tracks, ...tracks } };
}

/** The selected keys moved by `deltaSec` (snapped to frames, never before 0). */
export function shiftKeys(project: Project, refs: readonly LaneKeyRef[], deltaSec: number, fps: number): Project {
  if (!Number.isFinite(deltaSec)) return project;
  return retime(project, refs, (t) => t + deltaSec, fps);
}

/** The selected keys scaled in time by `factor` about `pivotSec` (the playhead), snapped to frames; factor > 0. */
export function scaleKeys(project: Project, refs: readonly LaneKeyRef[], factor: number, pivotSec: number, fps: number): Project {
  if (!(factor > 0) || !Number.isFinite(factor) || !Number.isFinite(pivotSec)) return project;
  return retime(project, refs, (t) => pivotSec + (t - pivotSec) * factor, fps);
}

/** The selected keys removed; a track that loses its last key stops animating, its field keeping that key's value. */
export function deleteKeys(project: Project, refs: readonly LaneKeyRef[]): Project {
  let next = project;
  for (const { laneId, keyId } of refs) next = laneOf(next, laneId)?.remove(next, keyId) ?? next;
  return next;
}

/** The selected keys as copied: their times from the earliest of them. */
export function copyKeys(project: Project, refs: readonly LaneKeyRef[]): CopiedKey[] {
  const found = refs.flatMap(({ laneId, keyId }) => {
    const key = laneOf(project, laneId)?.keys.find((k) => k.id === keyId);
    return key ? [{ laneId, key }] : [];
  });
  const earliest = Math.min(...found.map((f) => f.key.timeSec));
  return found.map(({ laneId, key: { id: _, timeSec, ...rest } }) => ({ laneId, offsetSec: timeSec - earliest, key: rest }));
}

/**
 * The copied keys pasted with the earliest at `atSec` (snapped to frames), each into its own
 * lane (a lane since removed is skipped); a key already at that frame is replaced. Returns
 * the pasted keys, to select them.
 */
export function pasteKeys(project: Project, copied: readonly CopiedKey[], atSec: number, fps: number): { project: Project; refs: LaneKeyRef[] } {
  let next = project;
  const refs: LaneKeyRef[] = [];
  for (const { laneId, offsetSec, key } of copied) {
    const lane = laneOf(next, laneId);
    if (!lane || !Number.isFinite(atSec)) continue;
    const timeSec = snap(atSec + offsetSec, fps);
    const same = lane.keys.find((k) => Math.abs(k.timeSec - timeSec) <= TRACK_KEY_MERGE_SEC);
    const keyId = same?.id ?? nextId(lane.idPrefix, lane.keys);
    const pasted = { ...key, id: keyId, timeSec } as LaneKey;
    next = lane.withKeys(next, [...lane.keys.filter((k) => k.id !== keyId), pasted].sort((a, b) => a.timeSec - b.timeSec));
    refs.push({ laneId, keyId });
  }
  return { project: next, refs };
}
