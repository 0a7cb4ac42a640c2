import { trackCurve } from '../evaluate/track';
import type { Id } from '../ids';
import type { Project, TrackKeyDoc } from '../schema/index';
import { updateRecord } from './records';
import { TRACK_KEY_MERGE_SEC } from './track';

/** A key of a track, as the graph editor selects it. */
export interface KeyRef {
  readonly trackId: Id;
  readonly keyId: Id;
}

type Handle = [dt: number, dv: number];

/** Edits key `keyId` of track `trackId` with `edit`, given its index and the engine's resolved keys. */
function editKey(project: Project, trackId: Id, keyId: Id, edit: (key: TrackKeyDoc, index: number) => TrackKeyDoc): Project {
  return updateRecord(project, 'tracks', trackId, (t) => {
    const i = t.keys.findIndex((k) => k.id === keyId);
    if (i < 0) return t;
    const next = edit(t.keys[i]!, i);
    return next === t.keys[i] ? t : { ...t, keys: t.keys.map((k, j) => (j === i ? next : k)) };
  });
}

/**
 * Moves a key in the graph editor: to `timeSec` (kept between its neighbours, at or after 0)
 * and `value`. Its handles are offsets, so they come along.
 */
export function moveGraphKey(project: Project, trackId: Id, keyId: Id, timeSec: number, value: number): Project {
  if (!Number.isFinite(timeSec) || !Number.isFinite(value)) return project;
  const keys = project.tracks[trackId]?.keys ?? [];
  return editKey(project, trackId, keyId, (key, i) => {
    const earliest = i > 0 ? keys[i - 1]!.timeSec + 2 * TRACK_KEY_MERGE_SEC : 0;
    const latest = i + 1 < keys.length ? keys[i + 1]!.timeSec - 2 * TRACK_KEY_MERGE_SEC : Infinity;
    const t = Math.min(latest, Math.max(earliest, timeSec));
    return t === key.timeSec && value === key.value ? key : { ...key, timeSec: t, value };
  });
}

/**
 * Drags a handle of a key to the offset `handle` (dt, dv from the key), as Blender does: the
 * in handle never reaches forward in time nor the out handle back (time stays monotone); an
 * auto or auto-clamped key becomes aligned (the other handle turned to stay in line, its
 * length kept), a vector key free; an aligned key turns its other handle to stay in line; a
 * free key moves this handle alone.
 */
export function setKeyHandle(project: Project, trackId: Id, keyId: Id, side: 'in' | 'out', handle: readonly [number, number]): Project {
  const track = project.tracks[trackId];
  if (!track || !handle.every(Number.isFinite)) return project;
  const resolved = trackCurve(track).keys;
  return editKey(project, trackId, keyId, (key, i) => {
    const r = resolved[i]!;
    const dragged: Handle = side === 'in' ? [Math.min(0, handle[0]), handle[1]] : [Math.max(0, handle[0]), handle[1]];
    const type = key.handleType === 'auto' || key.handleType === 'auto-clamped' || key.handleType === 'aligned' ? 'aligned' : 'free';
    let other: Handle = side === 'in' ? [r.outHandle[0], r.outHandle[1]] : [r.inHandle[0], r.inHandle[1]];
    const length = Math.hypot(dragged[0], dragged[1]);
    if (type === 'aligned' && length > 0) {
      // the other handle on the line through the key, on its far side, as long as it was
      const keep = Math.hypot(other[0], other[1]);
      other = [(-dragged[0] / length) * keep, (-dragged[1] / length) * keep];
    }
    return side === 'in'
      ? { ...key, handleType: type, inHandle: dragged, outHandle: other }
      : { ...key, handleType: type, inHandle: other, outHandle: dragged };
  });
}

/** The interpolation of the segments that start at the selected keys. */
export function setKeysInterpolation(project: Project, refs: readonly KeyRef[], interpolation: TrackKeyDoc['interpolation']): Project {
  let next = project;
  for (const { trackId, keyId } of refs) next = editKey(next, trackId, keyId, (k) => (k.interpolation === interpolation ? k : { ...k, interpolation }));
  return next;
}

/**
 * The handle type of the selected keys. Auto, auto-clamped and vector handles are the
 * engine's to place (stored as null); free and aligned ones keep where they are now, written
 * out (aligned also turned into line, the out handle leading).
 */
export function setKeysHandleType(project: Project, refs: readonly KeyRef[], handleType: TrackKeyDoc['handleType']): Project {
  let next = project;
  for (const { trackId, keyId } of refs) {
    const track = next.tracks[trackId];
    if (!track) continue;
    const resolved = trackCurve(track).keys;
    next = editKey(next, trackId, keyId, (k, i) => {
      if (k.handleType === handleType) return k;
      if (handleType !== 'free' && handleType !== 'aligned') return { ...k, handleType, inHandle: null, outHandle: null };
      const r = resolved[i]!;
      const out: Handle = [r.outHandle[0], r.outHandle[1]];
      let inside: Handle = [r.inHandle[0], r.inHandle[1]];
      const length = Math.hypot(out[0], out[1]);
      if (handleType === 'aligned' && length > 0) {
        const keep = Math.hypot(inside[0], inside[1]);
        inside = [(-out[0] / length) * keep, (-out[1] / length) * keep];
      }
      return { ...k, handleType, inHandle: inside, outHandle: out };
    });
  }
  return next;
}
